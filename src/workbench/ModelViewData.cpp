#include "workbench/ModelViewData.h"

#include "core/Conventions.h"
#include "model/Rotor.h"
#include "twin/RunDocument.h"
#include "workbench/AttachedMeasurements.h"
#include "workbench/MeasurementSummary.h"
#include "workbench/ProbeStations.h"
#include "workbench/Project.h"
#include "workbench/SteadyStateModel.h"

#include <cmath>

namespace rotortwin::workbench
{
namespace
{
/// One turn of the 1x orbit of node phasors (x, y) [m] in the display unit, 128 points.
void addOneTurn(views::OrbitCurve& c,
                std::complex<double> x,
                std::complex<double> y,
                double perMetre)
{
  const int points = 128;
  for (int i = 0; i <= points; ++i)
  {
    const double theta = 2.0 * M_PI * i / points;
    const std::complex<double> e(std::cos(theta), std::sin(theta));
    c.x.push_back((x * e).real() * perMetre);
    c.y.push_back((y * e).real() * perMetre);
  }
  c.keyphasorIndices = { 0 };
}

std::vector<double> scaled(const std::vector<double>& v, double factor)
{
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out[i] = v[i] * factor;
  return out;
}

/// Calls visit(result, run name) for each checked run whose result is a `Result`, in the order
/// of the checked runs.
template<class Result, class Visit>
void forEachCheckedRun(const ModelViewData::Sources& in, Visit visit)
{
  for (int index : in.checkedRuns)
    if (index < in.runs->size())
      if (const auto* result = runResultAs<Result>((*in.runs)[index]))
        visit(*result, (*in.runs)[index].name);
}
} // namespace

ModelViewData::ModelViewData(Sources sources)
  : m_in(std::move(sources))
{
}

views::VectorResponseData ModelViewData::vectorResponses() const
{
  const SteadyStateResult& live = *m_in.live;
  const double perMetre = m_in.unit.perMetre;
  views::VectorResponseData vectors;
  vectors.unit = m_in.unit.symbol;
  // The live response at probe k over the speeds, with a measured channel's runout [m] added
  // where one is given: what that channel would read.
  auto addLive = [&](const QString& name, std::size_t k, const std::complex<double>* runoutM)
  {
    views::VectorCurve c;
    c.name = name;
    c.origin = views::CurveOrigin::Model;
    for (std::size_t s = 0; s < live.speedsRpm.size(); ++s)
    {
      const std::complex<double> p =
        runoutM ? live.probePhasors[s][k] + *runoutM : live.probePhasors[s][k];
      c.speedRpm.push_back(live.speedsRpm[s]);
      c.amplitude.push_back(std::abs(p) * perMetre);
      c.phaseLagDeg.push_back(phaseLagDeg(p));
    }
    vectors.curves.push_back(std::move(c));
  };
  if (live.error.empty())
    for (std::size_t k = 0; k < live.probeNames.size(); ++k)
      addLive(tr("%1 model (live)").arg(QString::fromStdString(live.probeNames[k])), k, nullptr);
  if (live.error.empty())
    for (const auto& m : m_in.attached->runUps)
    {
      if (!m.runoutM)
        continue;
      const auto it =
        std::find(live.probeNames.begin(), live.probeNames.end(), m.probe.toStdString());
      if (it != live.probeNames.end())
        addLive(tr("%1 model + runout (live)").arg(m.probe),
                static_cast<std::size_t>(it - live.probeNames.begin()),
                &*m.runoutM);
    }
  for (const auto& m : m_in.attached->runUps)
  {
    views::VectorCurve c;
    c.name = m.name;
    c.origin = views::CurveOrigin::Measured;
    c.wrapPhase = true;
    c.speedRpm = m.speedRpm;
    for (const auto& p : m.phasorM)
    {
      c.amplitude.push_back(std::abs(p) * perMetre);
      c.phaseLagDeg.push_back(phaseLagDeg(p));
    }
    vectors.curves.push_back(std::move(c));
  }
  forEachCheckedRun<twin::UnbalanceRun>(m_in,
                                        [&](const twin::UnbalanceRun& d, const QString& run)
                                        {
                                          for (const twin::RunProbeResponse& p : d.probes)
                                          {
                                            views::VectorCurve c;
                                            c.name = QStringLiteral("%1 %2").arg(
                                              QString::fromStdString(p.name), run);
                                            c.origin = views::CurveOrigin::Model;
                                            // The document's reader checked one amplitude and one
                                            // phase per speed.
                                            c.speedRpm = d.speedsRpm;
                                            for (std::size_t s = 0; s < d.speedsRpm.size(); ++s)
                                            {
                                              c.amplitude.push_back(p.amplitudeM[s] * perMetre);
                                              c.phaseLagDeg.push_back(p.phaseLagDeg[s]);
                                            }
                                            vectors.curves.push_back(std::move(c));
                                          }
                                        });
  const MeasurementSummary& measured = *m_in.measured;
  if (measured.hasKeyphasor)
    for (const auto& p : measured.probes)
    {
      const double toM = metresPerUnit(p.unit);
      if (toM <= 0)
        continue;
      views::VectorCurve c;
      c.name = tr("%1 measured").arg(QString::fromStdString(p.probe));
      c.origin = views::CurveOrigin::Measured;
      c.speedRpm = { measured.speedRpm };
      c.amplitude = { std::abs(p.oneX) * toM * perMetre };
      c.phaseLagDeg = { phaseLagDeg(p.oneX) };
      vectors.curves.push_back(std::move(c));
    }
  return vectors;
}

views::OrbitData ModelViewData::orbits() const
{
  const SteadyStateResult& live = *m_in.live;
  const double perMetre = m_in.unit.perMetre;
  views::OrbitData orbits;
  orbits.unit = m_in.unit.symbol;
  // The model's 1x orbit at each probe station: the x, y phasors of the node nearest to it.
  if (live.error.empty() && !live.nodePositionsM.empty())
    for (const ProbeStation& st : probeStations(*m_in.rotor))
    {
      std::size_t node = 0;
      for (std::size_t n = 0; n < live.nodePositionsM.size(); ++n)
        if (std::abs(live.nodePositionsM[n] - st.positionM) <
            std::abs(live.nodePositionsM[node] - st.positionM))
          node = n;
      views::OrbitCurve c;
      c.name = tr("%1/%2 model 1x (live)")
                 .arg(QString::fromStdString(st.first), QString::fromStdString(st.second));
      c.group = st.label();
      c.origin = views::CurveOrigin::Model;
      c.filtered = true;
      addOneTurn(c, live.nodeX[node], live.nodeY[node], perMetre);
      orbits.curves.push_back(std::move(c));
    }
  for (const auto& c : *m_in.measuredOrbits)
    orbits.curves.push_back(c);
  // The model's measured 1X orbits (dwell tables).
  for (const auto& m : m_in.attached->orbits)
  {
    const twin::DwellOrbit& o = m.orbit;
    ProbeStation st;
    st.first = o.first;
    st.second = o.second;
    st.positionM = o.positionM;
    views::OrbitCurve c;
    c.name = tr("%1/%2 measured 1x at %3 rpm (%4, %n acquisition(s))", "", int(o.acquisitions))
               .arg(QString::fromStdString(o.first), QString::fromStdString(o.second))
               .arg(o.speedRpm, 0, 'f', 0)
               .arg(m.source);
    c.group = st.label();
    c.origin = views::CurveOrigin::Measured;
    c.filtered = true;
    addOneTurn(c, o.xM, o.yM, perMetre);
    orbits.curves.push_back(std::move(c));
  }
  // The orbits of time responses, at constant speed or with speed control.
  auto addRunOrbits = [&](const auto& d, const QString& run)
  {
    for (const twin::RunOrbit& ov : d.orbits)
    {
      views::OrbitCurve c = orbitOfRun(ov);
      c.name = QStringLiteral("%1 %2").arg(c.name, run);
      for (double& v : c.x)
        v *= perMetre;
      for (double& v : c.y)
        v *= perMetre;
      orbits.curves.push_back(std::move(c));
    }
  };
  forEachCheckedRun<twin::TimeResponseRun>(m_in, addRunOrbits);
  forEachCheckedRun<twin::SpeedControlRun>(m_in, addRunOrbits);
  return orbits;
}

views::ModeShapeData ModelViewData::modeShapes() const
{
  const SteadyStateResult& live = *m_in.live;
  views::ModeShapeData shape;
  shape.title = tr("Operating deflection at %1 rpm").arg(live.operatingSpeedRpm, 0, 'f', 0);
  shape.unit = m_in.unit.symbol;
  shape.nodePositionsM = live.nodePositionsM;
  if (live.error.empty() && !live.nodeX.empty())
  {
    views::ModeShapeCurve c;
    c.name = tr("1x unbalance response");
    for (std::size_t n = 0; n < live.nodeX.size(); ++n)
    {
      c.x.push_back(live.nodeX[n] * m_in.unit.perMetre);
      c.y.push_back(live.nodeY[n] * m_in.unit.perMetre);
    }
    shape.curves.push_back(std::move(c));
  }
  forEachCheckedRun<twin::ModesRun>(m_in,
                                    [&](const twin::ModesRun& d, const QString&)
                                    {
                                      // Mode shapes are normalised (largest translation 1): they
                                      // replace the live deflection.
                                      shape.curves.clear();
                                      shape.unit = tr("normalised");
                                      shape.title =
                                        tr("Modes at %1 rpm").arg(d.speedRpm, 0, 'f', 0);
                                      shape.nodePositionsM = d.nodePositionsM;
                                      int m = 0;
                                      for (const twin::RunMode& mo : d.modes)
                                      {
                                        if (++m > 4)
                                          break;
                                        views::ModeShapeCurve c;
                                        c.name =
                                          tr("mode %1: %2 Hz %3")
                                            .arg(m)
                                            .arg(mo.dampedFrequencyHz, 0, 'f', 2)
                                            .arg(QString::fromStdString(twin::whirlName(mo.whirl)));
                                        c.x = mo.shapeX;
                                        c.y = mo.shapeY;
                                        shape.curves.push_back(std::move(c));
                                      }
                                    });
  for (const auto& b : m_in.rotor->bearings)
    shape.markers.push_back({ QString::fromStdString(b.name), b.positionM });
  for (const auto& d : m_in.rotor->disks)
    shape.markers.push_back({ QString::fromStdString(d.name), d.positionM });
  return shape;
}

views::CampbellData ModelViewData::campbell(double minSpeedRpm, double maxSpeedRpm) const
{
  // Campbell data come from the modal runs (see AnalysisJobs); the live result adds the
  // critical speeds the unbalance sweep found as markers on the 1x line.
  const SteadyStateResult& live = *m_in.live;
  views::CampbellData data;
  const auto& runs = *m_in.runs;
  for (int index : m_in.checkedRuns)
  {
    if (index >= runs.size())
      continue;
    const auto* campbell = runResultAs<twin::CampbellRun>(runs[index]);
    const auto* crit = runResultAs<twin::CriticalSpeedsRun>(runs[index]);
    if (!campbell && !crit)
      continue;
    if (campbell)
      for (std::size_t t = 0; t < campbell->tracks.size(); ++t)
      {
        const twin::RunCampbellTrack& track = campbell->tracks[t];
        const QString whirl = QString::fromStdString(twin::whirlName(track.whirl));
        views::CampbellCurve curve;
        curve.name = QStringLiteral("mode %1 (%2)").arg(t + 1).arg(whirl);
        curve.whirl = track.whirl == sim::Whirl::Forward    ? views::WhirlDirection::Forward
                      : track.whirl == sim::Whirl::Backward ? views::WhirlDirection::Backward
                                                            : views::WhirlDirection::Unknown;
        curve.speedRpm = campbell->speedsRpm;
        curve.frequencyHz = track.dampedFrequencyHz;
        data.curves.push_back(std::move(curve));
      }
    for (const twin::RunCriticalSpeed& c :
         campbell ? campbell->criticalSpeeds : crit->criticalSpeeds)
      data.criticalSpeeds.push_back({ QStringLiteral("%1x %2 %3 rpm")
                                        .arg(c.order)
                                        .arg(QString::fromStdString(twin::whirlName(c.whirl)))
                                        .arg(c.speedRpm, 0, 'f', 0),
                                      c.speedRpm,
                                      c.dampedFrequencyHz });
  }
  if (live.error.empty())
  {
    for (std::size_t t = 0; t < live.campbellLines.size(); ++t)
    {
      const auto& line = live.campbellLines[t];
      views::CampbellCurve curve;
      curve.name = tr("mode %1 %2 (live)").arg(t + 1).arg(QString::fromStdString(line.whirl));
      curve.whirl = line.whirl == "forward"    ? views::WhirlDirection::Forward
                    : line.whirl == "backward" ? views::WhirlDirection::Backward
                                               : views::WhirlDirection::Unknown;
      curve.speedRpm = live.campbellSpeedsRpm;
      curve.frequencyHz = line.frequencyHz;
      data.curves.push_back(std::move(curve));
    }
    for (std::size_t c = 0; c < live.criticalSpeedsRpm.size(); ++c)
      data.criticalSpeeds.push_back(
        { QStringLiteral("1x"), live.criticalSpeedsRpm[c], live.criticalFrequenciesHz[c] });
  }
  data.orders = { 1.0, 2.0 };
  data.minSpeedRpm = minSpeedRpm;
  data.maxSpeedRpm = maxSpeedRpm;
  return data;
}

std::vector<CriticalSpeedRow> ModelViewData::criticalSpeedTableRows() const
{
  const SteadyStateResult& live = *m_in.live;
  std::vector<CriticalSpeedRow> rows;
  const auto& runs = *m_in.runs;
  for (int index : m_in.checkedRuns)
  {
    if (index >= runs.size())
      continue;
    const std::vector<twin::RunCriticalSpeed>* speeds = nullptr;
    if (const auto* c = runResultAs<twin::CampbellRun>(runs[index]))
      speeds = &c->criticalSpeeds;
    else if (const auto* c = runResultAs<twin::CriticalSpeedsRun>(runs[index]))
      speeds = &c->criticalSpeeds;
    if (speeds)
      for (auto& r : criticalSpeedRows(*speeds, runs[index].name))
        rows.push_back(std::move(r));
  }
  if (live.error.empty())
    for (std::size_t c = 0; c < live.criticalSpeedsRpm.size(); ++c)
    {
      CriticalSpeedRow r;
      r.speedRpm = live.criticalSpeedsRpm[c];
      r.frequencyHz = live.criticalFrequenciesHz[c];
      r.dampingRatio = std::nan("");
      r.source = tr("live model");
      rows.push_back(std::move(r));
    }
  return rows;
}

ModelViewData::SignalViews ModelViewData::withRunSignals(SignalViews out) const
{
  const DisplayUnit& unit = m_in.unit;
  // A file's own spectra (dB levels, FRF magnitudes) do not share an axis with a run's
  // displacement spectra: those show when the active log is a time-domain one.
  const bool fileSpectraShown = out.spectrum.decibel || !out.spectrum.amplitudeTitle.isEmpty();
  auto rightAxisChannel = [&](const std::vector<double>& values,
                              const QString& name,
                              const QString& unitSymbol,
                              double rate)
  {
    views::TraceChannel tc;
    tc.name = name;
    tc.unit = unitSymbol;
    tc.sampleRateHz = rate;
    tc.origin = views::CurveOrigin::Model;
    tc.rightAxis = true;
    tc.samples = values;
    out.trace.channels.push_back(std::move(tc));
  };
  // Traces, spectra and run-up maps of a time response, at constant speed or with speed control.
  auto addSignals = [&](const auto& d, const QString& run)
  {
    for (const twin::RunTrace& p : d.probes)
    {
      views::TraceChannel tc;
      tc.name = QStringLiteral("%1 %2").arg(QString::fromStdString(p.name), run);
      tc.unit = unit.symbol;
      tc.sampleRateHz = d.sampleRateHz;
      tc.origin = views::CurveOrigin::Model;
      tc.samples = scaled(p.values, unit.perMetre);
      out.trace.channels.push_back(std::move(tc));
    }
    if (!fileSpectraShown)
      for (const twin::RunSpectrum& so : d.spectra)
      {
        views::SpectrumCurve c;
        c.name = QStringLiteral("%1 %2").arg(QString::fromStdString(so.name), run);
        c.origin = views::CurveOrigin::Model;
        c.frequencyHz = so.frequencyHz;
        c.amplitude = scaled(so.amplitudeM, unit.perMetre);
        out.spectrum.unit = unit.symbol;
        out.spectrum.curves.push_back(std::move(c));
      }
    for (const twin::RunWaterfall& wv : d.waterfalls)
    {
      views::WaterfallData w = waterfallOfRun(wv);
      w.name = QStringLiteral("%1 %2").arg(w.name, run);
      w.unit = unit.symbol;
      for (auto& row : w.amplitude)
        for (double& v : row)
          v *= unit.perMetre;
      out.maps.push_back(std::move(w));
    }
  };
  forEachCheckedRun<twin::TimeResponseRun>(
    m_in,
    [&](const twin::TimeResponseRun& d, const QString& run)
    {
      addSignals(d, run);
      if (!d.crackOpenFraction.empty())
        rightAxisChannel(d.crackOpenFraction,
                         QStringLiteral("%1 %2").arg(tr("crack open fraction"), run),
                         QString(),
                         d.sampleRateHz);
    });
  forEachCheckedRun<twin::SpeedControlRun>(
    m_in,
    [&](const twin::SpeedControlRun& d, const QString& run)
    {
      addSignals(d, run);
      rightAxisChannel(d.shaftSpeedRpm,
                       QStringLiteral("%1 %2").arg(tr("shaft speed"), run),
                       QStringLiteral("rpm"),
                       d.sampleRateHz);
      rightAxisChannel(d.referenceRpm,
                       QStringLiteral("%1 %2").arg(tr("reference speed"), run),
                       QStringLiteral("rpm"),
                       d.sampleRateHz);
    });
  return out;
}

} // namespace rotortwin::workbench
