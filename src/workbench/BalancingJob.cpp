#include "workbench/BalancingJob.h"

#include "io/RigLogError.h"
#include "io/VectorTable.h"
#include "sim/balancing/BalancingCalibration.h"
#include "sim/balancing/BalancingInput.h"

#include <QCoreApplication>
#include <QFile>

#include <cmath>
#include <fstream>
#include <sstream>

namespace rotortwin::workbench
{

namespace
{
namespace sb = sim::balancing;

QString tr(const char* text)
{
  return QCoreApplication::translate("rotortwin::workbench::BalancingPanel", text);
}

struct Cancelled
{
};

std::vector<sb::VectorRecord> readRecords(const BalancingStep& step, const QString& what)
{
  if (step.path.trimmed().isEmpty())
    throw std::runtime_error(tr("%1: no vector file given").arg(what).toStdString());
  const std::string path = step.path.trimmed().toStdString();
  io::VectorTable table = io::readVectorTable(path);
  if (table.mappingName == "rk4-campaign-features")
    table = io::readVectorTable(path, io::shippedVectorMapping("rk4-campaign-response"));
  std::vector<sb::VectorRecord> out;
  const std::string prefix = step.run.trimmed().toStdString();
  for (const auto& v : table.vectors)
  {
    const std::string run = v.row < table.rowRuns.size() ? table.rowRuns[v.row] : std::string();
    if (v.order == 1 && (prefix.empty() || run.rfind(prefix, 0) == 0))
      out.push_back({ v.probe, v.speedRpm, v.phasorM, run });
  }
  if (out.empty())
    throw std::runtime_error(
      (prefix.empty()
         ? tr("%1: %2 holds no 1X vector").arg(what, step.path)
         : tr("%1: no row of %2 has a run name starting with '%3'").arg(what, step.path, step.run))
        .toStdString());
  return out;
}

void checkCancel(const std::atomic<bool>* cancel)
{
  if (cancel && cancel->load())
    throw Cancelled{};
}

QString num(double v, int decimals)
{
  return QString::number(v, 'f', decimals);
}
} // namespace

BalancingJobOutcome runBalancingJob(const BalancingJobInput& in, const std::atomic<bool>* cancel)
{
  BalancingJobOutcome out;
  out.methodUsed = in.method;
  try
  {
    std::vector<std::string> planes;
    for (const auto& p : in.planes)
      planes.push_back(p.toStdString());
    if (planes.empty())
      throw std::runtime_error(tr("Choose the plane(s) to balance on.").toStdString());
    const bool needTrials =
      in.method == QLatin1String("icm") || in.method == QLatin1String("hybrid");
    const auto refRecords = readRecords(in.reference, tr("Reference run"));
    checkCancel(cancel);
    const bool separateState = !in.state.path.trimmed().isEmpty();
    const auto stateRecords =
      separateState ? readRecords(in.state, tr("State to balance")) : refRecords;
    checkCancel(cancel);
    std::vector<sb::BalancingChannel> channels = sb::channelsOf(stateRecords);

    std::vector<sb::BalancingRun> runs;
    const auto added = sb::addedPerRun(in.trials, planes.size());
    if (needTrials || in.fitFrame)
    {
      runs.push_back(sb::runOf(refRecords, channels));
      runs.back().addedKgM = added[0];
      const BalancingStep* steps[] = { &in.trialOne, &in.trialTwo };
      for (std::size_t k = 0; k < in.trials.size() && k < 2; ++k)
      {
        const QString what = k == 0 ? tr("Trial on plane 1") : tr("Trial on plane 2");
        if (steps[k]->path.trimmed().isEmpty())
        {
          if (needTrials)
            throw std::runtime_error(tr("%1: no vector file given").arg(what).toStdString());
          continue;
        }
        runs.push_back(sb::runOf(readRecords(*steps[k], what), channels));
        runs.back().addedKgM = added[k + 1];
        checkCancel(cancel);
      }
    }

    out.frame = in.frame;
    out.frameSource = tr("as entered");
    const bool haveTrials = runs.size() > planes.size();
    sb::InfluenceMatrix matrix;
    std::optional<sb::BalancingCalibration> calibration;
    if (in.method == QLatin1String("calibration"))
    {
      const std::string path = sb::calibrationPathFor(in.modelPath.toStdString());
      std::ifstream file(path, std::ios::binary);
      if (in.modelPath.isEmpty() || !file)
        throw std::runtime_error(
          tr("No balancing calibration beside the model (%1): choose another method.")
            .arg(QString::fromStdString(path))
            .toStdString());
      std::ostringstream text;
      text << file.rdbuf();
      calibration = sb::readCalibrationJson(text.str(), path);
      out.frame = calibration->frame;
      out.frameSource =
        tr("from the calibration (%1)").arg(QString::fromStdString(calibration->source));
      out.methodUsed = QString::fromStdString(calibration->defaultMethod);
    }
    Eigen::MatrixXcd h;
    if (in.method != QLatin1String("icm") || in.fitFrame)
      h = sb::twinResponses(in.rotor, channels, planes);
    if (in.fitFrame && haveTrials && !calibration)
    {
      const auto f = sb::fitFrame(h, runs, channels, planes);
      out.frame = f.frame;
      out.frameSource = tr("fitted from the trial runs (twin gain %1)").arg(num(f.twinGain, 3));
    }
    checkCancel(cancel);

    if (calibration)
    {
      const auto it = calibration->matrices.find(calibration->defaultMethod);
      if (it == calibration->matrices.end())
        matrix = sb::twinInfluenceMatrix(h, channels, planes, out.frame);
      else
      {
        // The calibration's rows for the measured channels.
        const sb::InfluenceMatrix& cal = it->second;
        matrix = cal;
        matrix.channels.clear();
        std::vector<std::size_t> keep;
        std::vector<Eigen::Index> rows, cols;
        for (const auto& p : planes)
        {
          const auto pc = std::find(cal.planes.begin(), cal.planes.end(), p);
          if (pc == cal.planes.end())
            throw std::runtime_error(tr("The calibration has no plane '%1'.")
                                       .arg(QString::fromStdString(p))
                                       .toStdString());
          cols.push_back(pc - cal.planes.begin());
        }
        for (std::size_t i = 0; i < channels.size(); ++i)
          if (const int k = cal.findChannel(channels[i].probe, channels[i].speedRpm); k >= 0)
          {
            keep.push_back(i);
            rows.push_back(k);
            matrix.channels.push_back(channels[i]);
          }
        if (keep.empty())
          throw std::runtime_error(
            tr("No probe and speed of the measurement is in the calibration.").toStdString());
        const auto R = static_cast<Eigen::Index>(rows.size());
        const auto P = static_cast<Eigen::Index>(cols.size());
        matrix.planes = planes;
        matrix.coefficients.resize(R, P);
        matrix.referenceM.resize(R);
        matrix.sigmaM.resize(R);
        for (Eigen::Index r = 0; r < R; ++r)
        {
          for (Eigen::Index d = 0; d < P; ++d)
            matrix.coefficients(r, d) = cal.coefficients(rows[static_cast<std::size_t>(r)],
                                                         cols[static_cast<std::size_t>(d)]);
          matrix.referenceM(r) = cal.referenceM(rows[static_cast<std::size_t>(r)]);
          matrix.sigmaM(r) = cal.sigmaM(rows[static_cast<std::size_t>(r)]);
        }
        std::vector<sb::BalancingChannel> kept;
        for (auto i : keep)
          kept.push_back(channels[i]);
        channels = kept;
      }
    }
    else if (in.method == QLatin1String("model"))
      matrix = sb::twinInfluenceMatrix(h, channels, planes, out.frame);
    else
    {
      for (auto& r : runs)
        if (r.addedKgM.size() != static_cast<Eigen::Index>(planes.size()))
          r.addedKgM = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(planes.size()));
      matrix = sb::fitInfluenceMatrix(runs, channels, planes, out.frame);
      if (in.method == QLatin1String("hybrid"))
        matrix =
          sb::hybridInfluenceMatrix(sb::twinInfluenceMatrix(h, channels, planes, out.frame), runs);
    }
    checkCancel(cancel);

    sb::BalancingRun state = sb::runOf(stateRecords, channels);
    state.name = separateState ? in.state.path.toStdString() : in.reference.path.toStdString();
    sb::PlanOptions po;
    // The unbalance relative to a balanced rotor: y = H U, the reference vector of the trial fit
    // is the reference run itself, not an offset to remove. The shipped calibration was trained
    // on responses to added masses, whose reference vector corrects the baseline.
    po.estimate.subtractReference = static_cast<bool>(calibration);
    po.estimate.useChannel.resize(channels.size(), true);
    po.estimate.channelWeights.resize(channels.size(), 1.0);
    for (std::size_t i = 0; i < channels.size(); ++i)
    {
      const auto key = std::make_pair(QString::fromStdString(channels[i].probe),
                                      static_cast<int>(std::lround(channels[i].speedRpm)));
      if (const auto it = in.channelChoice.find(key); it != in.channelChoice.end())
      {
        po.estimate.useChannel[i] = it->second.first;
        po.estimate.channelWeights[i] = it->second.first ? std::max(it->second.second, 0.0) : 0.0;
      }
    }
    // Trials left on stay on for the correction when the state is the reference run (measured
    // before them); a state measured later already carries them.
    if (!separateState)
      po.leftOnKgM = sb::leftOnAfterTrials(in.trials, planes.size());
    po.holes = in.holes;
    po.screwMassesKg = in.screwMassesKg;
    po.maxHolesPerPlane = in.maxHolesPerPlane;
    const sb::RotorMass mass = sb::rotorMassOf(in.rotor);
    po.rotorMassKg = mass.massKg;
    po.centreOfMassM = mass.centreOfMassM;
    for (const auto& p : planes)
      for (const auto& d : in.rotor.disks)
        if (d.name == p)
          po.planePositionsM.push_back(d.positionM);
    out.plan = sb::planBalancing(matrix, state, po);
    out.channels = channels;
    out.rotorMassKg = mass.massKg;

    const double s = out.frame.keyphasorOffsetDeg;
    out.bookkeeping << tr("Angles are on the disk's hole scale, counted %1 from its 0 deg mark.")
                         .arg(out.frame.sense == sb::AngleSense::AgainstRotation
                                ? tr("against the rotation")
                                : tr("with the rotation"));
    out.bookkeeping << tr("The keyphasor sees the 0 deg mark at %1 deg (model frame), %2.")
                         .arg(num(s, 1), out.frameSource);
    for (std::size_t k = 0; k < in.trials.size(); ++k)
    {
      const auto& t = in.trials[k];
      out.bookkeeping << tr("Trial %1 on %2: %3 g at %4 mm, %5 deg, %6, %7.")
                           .arg(k + 1)
                           .arg(in.planes.value(static_cast<int>(t.plane)))
                           .arg(num(t.massKg * 1e3, 2), num(t.radiusM * 1e3, 1), num(t.angleDeg, 1))
                           .arg(t.action == sb::TrialAction::Added ? tr("added") : tr("removed"))
                           .arg(t.leftOn ? tr("left on for the correction")
                                         : tr("taken off after its run"));
    }
    out.bookkeeping << tr("The correction is added: screw the masses listed into the holes. To "
                          "remove material instead, remove the same mass 180 deg away.");
    if (!separateState && po.leftOnKgM.size() && po.leftOnKgM.norm() > 0.0)
      out.bookkeeping << tr(
        "Trial weights left on are part of the correction: do not take them off.");
  }
  catch (const Cancelled&)
  {
    out.cancelled = true;
  }
  catch (const std::exception& e)
  {
    out.error = QString::fromStdString(e.what());
  }
  return out;
}

} // namespace rotortwin::workbench
