#include "workbench/AnalysisJobs.h"
#include "core/Conventions.h"

#include "signal/Spectrum.h"
#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "sim/SpeedControlledRun.h"
#include "workbench/ProbeStations.h"
#include "workbench/SteadyStateModel.h"

#include <QElapsedTimer>

#include <QCoreApplication>
#include <QJsonArray>

#include <cmath>
#include <memory>
#include <optional>

namespace rotortwin::workbench
{
namespace
{

QJsonArray toArray(const std::vector<double>& v)
{
  QJsonArray a;
  for (double x : v)
    a.append(x);
  return a;
}

/// Unbalance sweep: the sim library's 1x response at every probe over the speed range, in
/// chunks so the worker can report progress and honour Cancel between them.
QJsonObject runUnbalance(const model::Rotor& rotor,
                         const AnalysisParameters& p,
                         const AnalysisContext& ctx)
{
  SteadyStateRequest request;
  request.rotor = rotor;
  request.speedsRpm = linearSpeeds(p.speedFromRpm, p.speedToRpm, p.speedCount);
  request.operatingSpeedRpm = p.operatingSpeedRpm;
  request.refine = true;
  request.campbell = false;
  ctx.check();
  if (ctx.progress)
    ctx.progress(0.1);
  const SteadyStateResult r = computeSteadyState(request);
  ctx.check();
  if (!r.error.empty())
    throw std::runtime_error(r.error);
  QJsonObject data;
  data[QStringLiteral("speeds_rpm")] = toArray(r.speedsRpm);
  QJsonArray probes;
  for (std::size_t k = 0; k < r.probeNames.size(); ++k)
  {
    QJsonObject probe;
    probe[QStringLiteral("name")] = QString::fromStdString(r.probeNames[k]);
    std::vector<double> amplitude, phase;
    for (const auto& row : r.probePhasors)
    {
      amplitude.push_back(std::abs(row[k]));
      phase.push_back(phaseLagDeg(row[k]));
    }
    probe[QStringLiteral("amplitude_m")] = toArray(amplitude);
    probe[QStringLiteral("phase_lag_deg")] = toArray(phase);
    const auto op = r.operatingProbePhasors.at(k);
    probe[QStringLiteral("operating_re_m")] = op.real();
    probe[QStringLiteral("operating_im_m")] = op.imag();
    probes.append(probe);
  }
  data[QStringLiteral("probes")] = probes;
  data[QStringLiteral("peak_speeds_rpm")] = toArray(r.peakSpeedsRpm);
  data[QStringLiteral("operating_speed_rpm")] = r.operatingSpeedRpm;
  data[QStringLiteral("compute_ms")] = r.computeMs;
  if (ctx.progress)
    ctx.progress(1.0);
  return data;
}

QString whirlName(sim::Whirl w)
{
  return QString::fromStdString(sim::toString(w));
}

QJsonArray shapeArray(const Eigen::VectorXcd& shape, const sim::DofLayout& layout, sim::Dof dof)
{
  QJsonArray a;
  for (std::size_t n = 0; n < layout.nodeCount; ++n)
  {
    const auto i = static_cast<Eigen::Index>(layout.index(n, dof));
    const std::complex<double> v = i < shape.size() ? shape(i) : 0.0;
    a.append(QJsonArray{ v.real(), v.imag() });
  }
  return a;
}

/// Complex modes at the operating speed (sim::ModalAnalysis), with their shapes per node.
QJsonObject runModes(const model::Rotor& rotor,
                     const AnalysisParameters& p,
                     const AnalysisContext& ctx)
{
  QElapsedTimer timer;
  timer.start();
  sim::RotorAssembler assembler(rotor);
  ctx.check();
  sim::ModalAnalysis analysis(assembler);
  const auto modes =
    analysis.modesAt(p.operatingSpeedRpm, static_cast<std::size_t>(p.modeCount), true);
  ctx.check();
  QJsonObject data;
  QJsonArray nodes;
  for (double z : assembler.mesh().nodePositionsM)
    nodes.append(z);
  data[QStringLiteral("node_positions_m")] = nodes;
  QJsonArray list;
  for (const auto& m : modes)
  {
    QJsonObject o;
    o[QStringLiteral("natural_frequency_hz")] = m.naturalFrequencyHz;
    o[QStringLiteral("damped_frequency_hz")] = m.dampedFrequencyHz;
    o[QStringLiteral("damping_ratio")] = m.dampingRatio;
    o[QStringLiteral("whirl")] = whirlName(m.whirl);
    o[QStringLiteral("overdamped")] = m.overdamped;
    o[QStringLiteral("shape_x")] = shapeArray(m.shape, assembler.layout(), sim::Dof::X);
    o[QStringLiteral("shape_y")] = shapeArray(m.shape, assembler.layout(), sim::Dof::Y);
    list.append(o);
  }
  data[QStringLiteral("modes")] = list;
  data[QStringLiteral("speed_rpm")] = p.operatingSpeedRpm;
  data[QStringLiteral("compute_ms")] = timer.nsecsElapsed() * 1e-6;
  if (ctx.progress)
    ctx.progress(1.0);
  return data;
}

QJsonArray criticalSpeedArray(const sim::ModalAnalysis& analysis, const AnalysisParameters& p)
{
  sim::CriticalSpeedOptions o;
  o.minRpm = p.speedFromRpm;
  o.maxRpm = p.speedToRpm;
  o.orders = { 1, 2 };
  o.modeCount = static_cast<std::size_t>(p.modeCount);
  QJsonArray out;
  for (const auto& c : sim::findCriticalSpeeds(analysis, o))
    out.append(QJsonObject{ { QStringLiteral("label"),
                              QStringLiteral("%1x %2 %3 rpm")
                                .arg(c.order)
                                .arg(whirlName(c.whirl))
                                .arg(c.speedRpm, 0, 'f', 0) },
                            { QStringLiteral("speed_rpm"), c.speedRpm },
                            { QStringLiteral("frequency_hz"), c.frequencyHz },
                            { QStringLiteral("order"), c.order },
                            // 1-based Campbell track of the mode (sim::CriticalSpeed::track)
                            { QStringLiteral("mode"), static_cast<int>(c.track) + 1 },
                            { QStringLiteral("whirl"), whirlName(c.whirl) },
                            { QStringLiteral("damping_ratio"), c.dampingRatio } });
  return out;
}

/// Campbell diagram over the speed range (MAC-tracked modes) with the 1x and 2x critical speeds.
QJsonObject runCampbell(const model::Rotor& rotor,
                        const AnalysisParameters& p,
                        const AnalysisContext& ctx)
{
  QElapsedTimer timer;
  timer.start();
  sim::RotorAssembler assembler(rotor);
  sim::ModalAnalysis analysis(assembler);
  const auto speeds = linearSpeeds(p.speedFromRpm, p.speedToRpm, std::min(p.speedCount, 201));
  sim::CampbellOptions options;
  options.modeCount = static_cast<std::size_t>(p.modeCount);
  ctx.check();
  if (ctx.progress)
    ctx.progress(0.05);
  const sim::CampbellDiagram diagram = sim::computeCampbell(analysis, speeds, options);
  ctx.check();
  QJsonObject data;
  QJsonArray speedArray;
  for (double s : diagram.speedsRpm)
    speedArray.append(s);
  data[QStringLiteral("speeds_rpm")] = speedArray;
  QJsonArray curves;
  for (std::size_t t = 0; t < diagram.tracks.size(); ++t)
  {
    const auto& track = diagram.tracks[t];
    QJsonArray f;
    for (const auto& pt : track.points)
      f.append(pt.dampedFrequencyHz);
    curves.append(
      QJsonObject{ { QStringLiteral("name"),
                     QStringLiteral("mode %1 (%2)").arg(t + 1).arg(whirlName(track.whirl)) },
                   { QStringLiteral("whirl"), whirlName(track.whirl) },
                   { QStringLiteral("frequency_hz"), f } });
  }
  data[QStringLiteral("curves")] = curves;
  if (ctx.progress)
    ctx.progress(0.9);
  data[QStringLiteral("critical_speeds")] = criticalSpeedArray(analysis, p);
  data[QStringLiteral("compute_ms")] = timer.nsecsElapsed() * 1e-6;
  if (ctx.progress)
    ctx.progress(1.0);
  return data;
}

QJsonObject runCriticalSpeeds(const model::Rotor& rotor,
                              const AnalysisParameters& p,
                              const AnalysisContext& ctx)
{
  QElapsedTimer timer;
  timer.start();
  sim::RotorAssembler assembler(rotor);
  sim::ModalAnalysis analysis(assembler);
  ctx.check();
  QJsonObject data;
  data[QStringLiteral("critical_speeds")] = criticalSpeedArray(analysis, p);
  data[QStringLiteral("compute_ms")] = timer.nsecsElapsed() * 1e-6;
  if (ctx.progress)
    ctx.progress(1.0);
  return data;
}

constexpr double kRadPerSPerRpm = radPerSFromRpm(1.0);

/// Time response with PI speed control (sim::runSpeedControlled): the probe traces, shaft and
/// reference speed and motor torque, and from them (signal library) the keyphasor of the run,
/// the orbits at each probe station over the last revolutions, each probe's spectrum and a
/// run-up map of the first probe of each station. Values in SI (m, rpm, N m, Hz).
///
/// The library has no progress or cancel hook of its own; it calls the reference speed function
/// once per integration step (plus 102 times around the start), so the job counts those calls
/// for the progress bar and throws AnalysisCancelled from there, which unwinds the run.
QJsonObject runSpeedControl(const model::Rotor& rotor,
                            const AnalysisParameters& p,
                            const AnalysisContext& ctx)
{
  QElapsedTimer timer;
  timer.start();
  const QString problem = speedControlProblem(p, rotor);
  if (!problem.isEmpty())
    throw std::invalid_argument(problem.toStdString());
  const auto system = sim::SpeedControlledSystem::fromRotor(rotor);
  ctx.check();
  sim::SpeedControlledRunOptions o;
  const bool ramp = p.profile == ReferenceProfile::Ramp;
  const double from = (ramp ? p.rampFromRpm : p.constantSpeedRpm) * kRadPerSPerRpm;
  const double to = (ramp ? p.rampToRpm : p.constantSpeedRpm) * kRadPerSPerRpm;
  const double rampS = ramp ? p.rampDurationS : 0.0;
  auto reference = [from, to, rampS](double t)
  { return t >= rampS ? to : from + (to - from) * t / rampS; };
  const double steps = std::round(p.durationS * p.sampleRateHz);
  const double expectedCalls = 102.0 + 2.0 * steps + 1.0;
  const auto every = static_cast<long long>(std::max(1.0, expectedCalls / 200.0));
  auto calls = std::make_shared<long long>(0);
  o.referenceRadPerS = [reference, ctx, calls, every, expectedCalls](double t)
  {
    if (++*calls % every == 0)
    {
      ctx.check();
      if (ctx.progress)
        ctx.progress(std::min(0.9, 0.9 * static_cast<double>(*calls) / expectedCalls));
    }
    return reference(t);
  };
  o.initialSpeedRadPerS = from;
  o.durationS = p.durationS;
  o.sampleRateHz = p.sampleRateHz;
  o.controller.kp = p.kpNmsPerRad;
  o.controller.ki = p.kiNmPerRad;
  // Torque limit: three times the torque the ramp needs, and at least the torque for
  // 100 rad/s^2, so a sensible controller is not saturated by the profile itself.
  const double J = system.driveInertiaKgM2();
  const double rampAccel = rampS > 0.0 ? std::abs(to - from) / rampS : 0.0;
  o.controller.torqueLimitNm = J * std::max(100.0, 3.0 * rampAccel);
  o.torqueLimitNm = o.controller.torqueLimitNm;
  const sim::SpeedControlledRunResult run = sim::runSpeedControlled(system, o);
  ctx.check();
  if (!run.probes.values.allFinite())
    throw std::runtime_error("the speed-controlled run became non-finite");

  const auto samples = static_cast<std::size_t>(run.probes.timeS.size());
  auto column = [&](Eigen::Index j)
  {
    std::vector<double> v(samples);
    for (std::size_t i = 0; i < samples; ++i)
      v[i] = run.probes.values(static_cast<Eigen::Index>(i), j);
    return v;
  };
  auto toRpm = [&](const Eigen::VectorXd& w)
  {
    std::vector<double> v(static_cast<std::size_t>(w.size()));
    for (Eigen::Index i = 0; i < w.size(); ++i)
      v[static_cast<std::size_t>(i)] = w[i] / kRadPerSPerRpm;
    return v;
  };
  QJsonObject data;
  data[QStringLiteral("sample_rate_hz")] = p.sampleRateHz;
  data[QStringLiteral("duration_s")] = p.durationS;
  std::vector<std::vector<double>> traces;
  QJsonArray probes;
  for (std::size_t j = 0; j < system.probeNames.size(); ++j)
  {
    traces.push_back(column(static_cast<Eigen::Index>(j)));
    probes.append(
      QJsonObject{ { QStringLiteral("name"), QString::fromStdString(system.probeNames[j]) },
                   { QStringLiteral("samples_m"), toArray(traces.back()) } });
  }
  data[QStringLiteral("probes")] = probes;
  const std::vector<double> shaftRpm = toRpm(run.shaftSpeedRadPerS);
  data[QStringLiteral("shaft_speed_rpm")] = toArray(shaftRpm);
  data[QStringLiteral("reference_rpm")] = toArray(toRpm(run.referenceRadPerS));
  data[QStringLiteral("motor_torque_nm")] =
    toArray(std::vector<double>(run.motorTorqueNm.begin(), run.motorTorqueNm.end()));
  data[QStringLiteral("controller")] =
    QJsonObject{ { QStringLiteral("kp_nms_per_rad"), run.controller.kp },
                 { QStringLiteral("ki_nm_per_rad"), run.controller.ki },
                 { QStringLiteral("torque_limit_nm"), run.controller.torqueLimitNm },
                 { QStringLiteral("drive_inertia_kg_m2"), J } };
  data[QStringLiteral("final_speed_rpm")] = shaftRpm.empty() ? 0.0 : shaftRpm.back();
  data[QStringLiteral("lateral_basis_size")] = static_cast<qint64>(run.lateralBasisSize);
  if (ctx.progress)
    ctx.progress(0.92);

  std::vector<double> shaftRad(run.shaftSpeedRadPerS.begin(), run.shaftSpeedRadPerS.end());
  const signal::KeyphasorPulses pulses = pulsesFromShaftSpeed(shaftRad, p.sampleRateHz);
  data[QStringLiteral("keyphasor_times_s")] = toArray(pulses.timesS);
  std::optional<signal::SpeedProfile> profile;
  if (pulses.timesS.size() >= 2)
    profile = signal::speedProfile(pulses);

  auto indexOf = [&](const std::string& name) -> std::optional<std::size_t>
  {
    for (std::size_t j = 0; j < system.probeNames.size(); ++j)
      if (system.probeNames[j] == name)
        return j;
    return std::nullopt;
  };
  QJsonArray orbits, maps;
  for (const ProbeStation& st : probeStations(rotor))
  {
    const auto a = indexOf(st.first);
    const auto b = indexOf(st.second);
    if (!a || !b)
      continue;
    for (const auto& c : stationOrbits(st,
                                       traces[*a],
                                       traces[*b],
                                       p.sampleRateHz,
                                       profile ? &pulses : nullptr,
                                       QString::fromStdString(st.first + "/" + st.second),
                                       views::CurveOrigin::Model))
      orbits.append(orbitToJson(c));
    maps.append(waterfallToJson(runUpMap(traces[*a],
                                         p.sampleRateHz,
                                         profile ? &*profile : nullptr,
                                         QString::fromStdString(st.first),
                                         QStringLiteral("m"))));
    ctx.check();
  }
  data[QStringLiteral("orbits")] = orbits;
  data[QStringLiteral("waterfalls")] = maps;
  if (ctx.progress)
    ctx.progress(0.97);

  QJsonArray spectra;
  for (std::size_t j = 0; j < traces.size(); ++j)
  {
    signal::SpectrumOptions so;
    so.averages = traces[j].size() > 4096 ? 4 : 1;
    const signal::Spectrum s = signal::amplitudeSpectrum(traces[j], p.sampleRateHz, so, "m");
    spectra.append(
      QJsonObject{ { QStringLiteral("name"), QString::fromStdString(system.probeNames[j]) },
                   { QStringLiteral("frequency_hz"), toArray(s.frequencyHz) },
                   { QStringLiteral("amplitude_m"), toArray(s.values) } });
  }
  data[QStringLiteral("spectra")] = spectra;
  data[QStringLiteral("compute_ms")] = timer.nsecsElapsed() * 1e-6;
  if (ctx.progress)
    ctx.progress(1.0);
  return data;
}

QString referenceName(ReferenceProfile p)
{
  return p == ReferenceProfile::Ramp ? QStringLiteral("ramp") : QStringLiteral("constant");
}

} // namespace

QString speedControlProblem(const AnalysisParameters& p, const model::Rotor& rotor)
{
  auto bad = [](double v) { return !std::isfinite(v); };
  if (!rotor.drive)
    return QCoreApplication::translate(
      "AnalysisJobs",
      "The model has no drive (/drive: motor inertia and coupling): a time response "
      "with speed control needs one. Add it in the model file.");
  if (bad(p.kpNmsPerRad) || p.kpNmsPerRad < 0)
    return QCoreApplication::translate("AnalysisJobs",
                                       "Kp must be zero or positive (it is %1 N m s/rad).")
      .arg(p.kpNmsPerRad);
  if (bad(p.kiNmPerRad) || p.kiNmPerRad < 0)
    return QCoreApplication::translate("AnalysisJobs",
                                       "Ki must be zero or positive (it is %1 N m/rad).")
      .arg(p.kiNmPerRad);
  if (bad(p.durationS) || p.durationS <= 0)
    return QCoreApplication::translate("AnalysisJobs", "Duration must be above 0 s (it is %1 s).")
      .arg(p.durationS);
  if (bad(p.sampleRateHz) || p.sampleRateHz <= 0)
    return QCoreApplication::translate("AnalysisJobs",
                                       "Sample rate must be above 0 Hz (it is %1 Hz).")
      .arg(p.sampleRateHz);
  if (p.durationS * p.sampleRateHz > 2.0e6)
    return QCoreApplication::translate(
             "AnalysisJobs",
             "Duration times sample rate gives %1 samples; at most 2000000 are kept.")
      .arg(p.durationS * p.sampleRateHz, 0, 'f', 0);
  if (p.profile == ReferenceProfile::Ramp)
  {
    if (bad(p.rampDurationS) || p.rampDurationS <= 0)
      return QCoreApplication::translate("AnalysisJobs",
                                         "Ramp time must be above 0 s (it is %1 s).")
        .arg(p.rampDurationS);
    if (bad(p.rampFromRpm) || bad(p.rampToRpm) || p.rampFromRpm < 0 || p.rampToRpm < 0)
      return QCoreApplication::translate("AnalysisJobs",
                                         "Ramp from and Ramp to must be zero or positive speeds.");
  }
  else if (bad(p.constantSpeedRpm) || p.constantSpeedRpm < 0)
    return QCoreApplication::translate("AnalysisJobs", "Reference speed must be zero or positive.");
  return {};
}

const QVector<AnalysisKind>& analysisKinds()
{
  static const QVector<AnalysisKind> kinds = {
    { QStringLiteral("unbalance"),
      QCoreApplication::translate("AnalysisJobs", "Unbalance response sweep"),
      runUnbalance },
    { QStringLiteral("speed-control"),
      QCoreApplication::translate("AnalysisJobs", "Time response with speed control"),
      runSpeedControl },
    { QStringLiteral("modes"),
      QCoreApplication::translate("AnalysisJobs", "Modes at the operating speed"),
      runModes },
    { QStringLiteral("campbell"),
      QCoreApplication::translate("AnalysisJobs", "Campbell diagram"),
      runCampbell },
    { QStringLiteral("critical-speeds"),
      QCoreApplication::translate("AnalysisJobs", "Critical speeds"),
      runCriticalSpeeds },
  };
  return kinds;
}

const AnalysisKind* findAnalysis(const QString& id)
{
  for (const auto& k : analysisKinds())
    if (k.id == id)
      return &k;
  return nullptr;
}

QJsonObject parametersToJson(const AnalysisParameters& p)
{
  QJsonObject o;
  o[QStringLiteral("speed_from_rpm")] = p.speedFromRpm;
  o[QStringLiteral("speed_to_rpm")] = p.speedToRpm;
  o[QStringLiteral("speed_count")] = p.speedCount;
  o[QStringLiteral("operating_speed_rpm")] = p.operatingSpeedRpm;
  o[QStringLiteral("mode_count")] = p.modeCount;
  o[QStringLiteral("reference_profile")] = referenceName(p.profile);
  o[QStringLiteral("constant_speed_rpm")] = p.constantSpeedRpm;
  o[QStringLiteral("ramp_from_rpm")] = p.rampFromRpm;
  o[QStringLiteral("ramp_to_rpm")] = p.rampToRpm;
  o[QStringLiteral("ramp_duration_s")] = p.rampDurationS;
  o[QStringLiteral("kp_nms_per_rad")] = p.kpNmsPerRad;
  o[QStringLiteral("ki_nm_per_rad")] = p.kiNmPerRad;
  o[QStringLiteral("duration_s")] = p.durationS;
  o[QStringLiteral("sample_rate_hz")] = p.sampleRateHz;
  return o;
}

AnalysisParameters parametersFromJson(const QJsonObject& o)
{
  AnalysisParameters p;
  p.speedFromRpm = o.value(QStringLiteral("speed_from_rpm")).toDouble(p.speedFromRpm);
  p.speedToRpm = o.value(QStringLiteral("speed_to_rpm")).toDouble(p.speedToRpm);
  p.speedCount = o.value(QStringLiteral("speed_count")).toInt(p.speedCount);
  p.operatingSpeedRpm =
    o.value(QStringLiteral("operating_speed_rpm")).toDouble(p.operatingSpeedRpm);
  p.modeCount = o.value(QStringLiteral("mode_count")).toInt(p.modeCount);
  p.profile = o.value(QStringLiteral("reference_profile")).toString() == QLatin1String("constant")
                ? ReferenceProfile::Constant
                : ReferenceProfile::Ramp;
  auto number = [&o](const char* key, double fallback)
  { return o.value(QLatin1String(key)).toDouble(fallback); };
  p.constantSpeedRpm = number("constant_speed_rpm", p.constantSpeedRpm);
  p.rampFromRpm = number("ramp_from_rpm", p.rampFromRpm);
  p.rampToRpm = number("ramp_to_rpm", p.rampToRpm);
  p.rampDurationS = number("ramp_duration_s", p.rampDurationS);
  p.kpNmsPerRad = number("kp_nms_per_rad", p.kpNmsPerRad);
  p.kiNmPerRad = number("ki_nm_per_rad", p.kiNmPerRad);
  p.durationS = number("duration_s", p.durationS);
  p.sampleRateHz = number("sample_rate_hz", p.sampleRateHz);
  return p;
}

} // namespace rotortwin::workbench
