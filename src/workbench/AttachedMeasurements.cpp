#include "workbench/AttachedMeasurements.h"

#include "workbench/JobRunner.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace rotortwin::workbench
{

std::pair<double, double> AttachedMeasurementData::runUpSpanRpm() const
{
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const auto& r : runUps)
    if (!r.speedRpm.empty())
    {
      lo = any ? std::min(lo, r.speedRpm.front()) : r.speedRpm.front();
      hi = any ? std::max(hi, r.speedRpm.back()) : r.speedRpm.back();
      any = true;
    }
  return { lo, hi };
}

std::vector<double> AttachedMeasurementData::comparisonSpeedsRpm() const
{
  const auto [lo, hi] = runUpSpanRpm();
  std::vector<double> out;
  if (!(hi > lo))
    return out;
  for (double s = lo; s < hi; s += 50.0)
    out.push_back(s);
  out.push_back(hi);
  for (const auto& r : runUps)
  {
    double peak = 0.0;
    for (const auto& p : r.phasorM)
      peak = std::max(peak, std::abs(p));
    for (std::size_t k = 0; k < r.phasorM.size(); ++k)
      if (std::abs(r.phasorM[k]) >= 0.25 * peak)
        out.push_back(5.0 * std::round(r.speedRpm[k] / 5.0));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::optional<double> AttachedMeasurementData::dwellSpeedRpm() const
{
  std::optional<double> best;
  for (const auto& o : orbits)
    if (!best || o.orbit.speedRpm > *best)
      best = o.orbit.speedRpm;
  return best;
}

AttachedMeasurementData readAttachedMeasurements(const model::Rotor& rotor,
                                                 const QString& modelFilePath)
{
  AttachedMeasurementData out;
  const std::string modelFile = modelFilePath.toStdString();
  std::vector<model::MeasurementReference> refs;
  try
  {
    refs = model::readMeasurementReferences(modelFile);
  }
  catch (const std::exception& e)
  {
    out.problems << QString::fromUtf8(e.what());
  }
  for (std::size_t i = 0; i < refs.size(); ++i)
  {
    try
    {
      const twin::AttachedTable t = twin::readAttachedMeasurement(refs[i], i, modelFile);
      const QString file = QFileInfo(QString::fromStdString(t.path)).fileName();
      QStringList probes;
      for (const auto& c : twin::runUpCurves(t.table))
      {
        AttachedMeasurementData::RunUp r;
        r.probe = QString::fromStdString(c.probe);
        r.source = file;
        r.name = AttachedMeasurementLoader::tr("%1 measured (%2)").arg(r.probe, file);
        r.speedRpm = c.speedRpm;
        r.phasorM = c.phasorM;
        for (const auto& ro : t.reference.runout1x)
          if (ro.probe == c.probe)
            r.runoutM = twin::runoutPhasorM(ro);
        probes << r.probe;
        out.runUps.push_back(std::move(r));
      }
      for (const auto& o : twin::dwellOrbits(t.table, rotor))
      {
        out.orbits.push_back({ file, o });
        probes << QStringLiteral("%1/%2 at %3 rpm")
                    .arg(QString::fromStdString(o.first), QString::fromStdString(o.second))
                    .arg(o.speedRpm, 0, 'f', 0);
      }
      if (probes.isEmpty())
        out.problems << AttachedMeasurementLoader::tr(
                          "%1: no run-up and no probe pair of this model in it")
                          .arg(QString::fromStdString(t.path));
      else
        out.shown << AttachedMeasurementLoader::tr("%1 (%2 vectors: %3)")
                       .arg(file)
                       .arg(t.table.vectors.size())
                       .arg(probes.join(QStringLiteral(", ")));
    }
    catch (const std::exception& e)
    {
      out.problems << QString::fromUtf8(e.what());
    }
  }
  return out;
}

AttachedMeasurementLoader::AttachedMeasurementLoader(QObject* parent)
  : QObject(parent)
  , m_runner(new JobRunner(this))
{
}

AttachedMeasurementLoader::~AttachedMeasurementLoader() = default;

void AttachedMeasurementLoader::load(const model::Rotor& rotor, const QString& modelFilePath)
{
  if (modelFilePath.isEmpty())
  {
    m_runner->cancel();
    Q_EMIT loaded(AttachedMeasurementData{});
    return;
  }
  m_runner->start<AttachedMeasurementData>(
    [rotor, modelFilePath](const JobContext&)
    { return readAttachedMeasurements(rotor, modelFilePath); },
    [this](AttachedMeasurementData data) { Q_EMIT loaded(data); },
    [this](const QString& error)
    {
      AttachedMeasurementData data;
      data.problems << error;
      Q_EMIT loaded(data);
    });
}

bool AttachedMeasurementLoader::isLoading() const
{
  return m_runner->isRunning();
}

} // namespace rotortwin::workbench
