#include "workbench/AnalysisJobs.h"
#include "core/Conventions.h"

#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "sim/SpeedControlledRun.h"
#include "twin/ModelRuns.h"
#include "twin/RunFromSim.h"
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

/// The twin use case's view of a job's context: its cancel check, and its progress mapped
/// from [0, 1] onto [from, to] of the job's bar (a use case that is the last part of a job).
twin::JobControl jobControlOf(const AnalysisContext& ctx, double from = 0.0, double to = 1.0)
{
  twin::JobControl control;
  control.check = [&ctx] { ctx.check(); };
  if (ctx.progress)
    control.progress = [&ctx, from, to](double f) { ctx.progress(from + (to - from) * f); };
  return control;
}

double elapsedMs(const QElapsedTimer& timer)
{
  return static_cast<double>(timer.nsecsElapsed()) * 1e-6;
}

/// Unbalance sweep: the twin use case (twin::sweepUnbalance: sim::UnbalanceResponse with its
/// refined grid, the operating speed added to it), as `rotortwin-cli unbalance` runs it.
twin::RunResult runUnbalance(const model::Rotor& rotor,
                             const AnalysisParameters& p,
                             const AnalysisContext& ctx)
{
  QElapsedTimer timer;
  timer.start();
  // In the workbench's words (the CLI names the model file's field instead).
  if (rotor.unbalances.empty())
    throw std::runtime_error("the model has no unbalance: add one in the model editor");
  if (rotor.probes.empty())
    throw std::runtime_error("the model has no probes: add the rig's probes in the model editor");
  twin::UnbalanceSweepOptions options;
  options.speedsRpm = linearSpeeds(p.speedFromRpm, p.speedToRpm, p.speedCount);
  options.operatingSpeedRpm = p.operatingSpeedRpm;
  options.refine = true;
  const twin::JobControl control = jobControlOf(ctx);
  twin::UnbalanceRun run = twin::sweepUnbalance(rotor, options, control).run;
  run.computeMs = elapsedMs(timer);
  return run;
}

/// Complex modes at the operating speed (sim::ModalAnalysis), with their shapes per node.
twin::RunResult runModes(const model::Rotor& rotor,
                         const AnalysisParameters& p,
                         const AnalysisContext& ctx)
{
  QElapsedTimer timer;
  timer.start();
  sim::RotorAssembler assembler(rotor);
  ctx.check();
  sim::ModalAnalysis analysis(assembler);
  twin::ModesRun run =
    twin::modesRunOf(analysis, p.operatingSpeedRpm, static_cast<std::size_t>(p.modeCount), true);
  ctx.check();
  run.computeMs = elapsedMs(timer);
  if (ctx.progress)
    ctx.progress(1.0);
  return run;
}

/// The 1x and 2x critical speeds over the panel's speed range.
sim::CriticalSpeedOptions criticalSpeedOptions(const AnalysisParameters& p)
{
  sim::CriticalSpeedOptions o;
  o.minRpm = p.speedFromRpm;
  o.maxRpm = p.speedToRpm;
  o.orders = { 1, 2 };
  o.modeCount = static_cast<std::size_t>(p.modeCount);
  return o;
}

/// Campbell diagram over the speed range (MAC-tracked modes) with the 1x and 2x critical speeds.
twin::RunResult runCampbell(const model::Rotor& rotor,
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
  if (ctx.progress)
    ctx.progress(0.9);
  const sim::CriticalSpeedOptions o = criticalSpeedOptions(p);
  twin::CampbellRun run =
    twin::campbellRunOf(diagram, o.orders, sim::findCriticalSpeeds(analysis, o));
  run.computeMs = elapsedMs(timer);
  if (ctx.progress)
    ctx.progress(1.0);
  return run;
}

twin::RunResult runCriticalSpeeds(const model::Rotor& rotor,
                                  const AnalysisParameters& p,
                                  const AnalysisContext& ctx)
{
  QElapsedTimer timer;
  timer.start();
  sim::RotorAssembler assembler(rotor);
  sim::ModalAnalysis analysis(assembler);
  ctx.check();
  const sim::CriticalSpeedOptions o = criticalSpeedOptions(p);
  twin::CriticalSpeedsRun run;
  run.minRpm = o.minRpm;
  run.maxRpm = o.maxRpm;
  run.orders = o.orders;
  run.criticalSpeeds = twin::runCriticalSpeedsOf(sim::findCriticalSpeeds(analysis, o));
  run.computeMs = elapsedMs(timer);
  if (ctx.progress)
    ctx.progress(1.0);
  return run;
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
twin::RunResult runSpeedControl(const model::Rotor& rotor,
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
  const twin::JobControl control = jobControlOf(ctx, 0.92, 1.0);
  twin::SpeedControlRun data =
    twin::speedControlRunOf(rotor, system, run, p.sampleRateHz, p.durationS, control);
  data.computeMs = elapsedMs(timer);
  return data;
}

/// Time response at constant speed: the twin use case (twin::runTimeResponse), as
/// `rotortwin-cli simulate MODEL --speed-rpm S --modes N [--gravity] [--crack-position Z
/// --crack-depth A]` runs it.
twin::RunResult runTimeResponse(const model::Rotor& rotor,
                                const AnalysisParameters& p,
                                const AnalysisContext& ctx)
{
  QElapsedTimer timer;
  timer.start();
  if (rotor.probes.empty())
    throw std::runtime_error("the model has no probes: add the rig's probes in the model editor");
  twin::TimeResponseOptions o;
  o.speedRpm = p.operatingSpeedRpm;
  o.durationS = p.durationS;
  o.sampleRateHz = p.sampleRateHz;
  o.modeCount = p.modeCount;
  o.gravity = p.gravity;
  if (p.crack)
  {
    sim::faults::BreathingCrackParameters c;
    c.positionM = p.crackPositionM;
    c.depthRatio = p.crackDepthRatio;
    o.crack = c;
  }
  const twin::JobControl control = jobControlOf(ctx);
  twin::TimeResponseRun run = twin::runTimeResponse(rotor, o, control).run;
  run.computeMs = elapsedMs(timer);
  return run;
}

/// Why the duration and sample rate of a time response cannot run ("Duration must be above
/// 0 s ..."); empty when they can. At most 2e6 samples are kept (a run document of six probes
/// is then about 200 MB of JSON).
QString recordProblem(const AnalysisParameters& p)
{
  auto bad = [](double v) { return !std::isfinite(v); };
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
  return {};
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
  if (const QString problem = recordProblem(p); !problem.isEmpty())
    return problem;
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

QString timeResponseProblem(const AnalysisParameters& p, const model::Rotor& rotor)
{
  auto bad = [](double v) { return !std::isfinite(v); };
  if (bad(p.operatingSpeedRpm) || p.operatingSpeedRpm < 0)
    return QCoreApplication::translate("AnalysisJobs", "Operating speed must be zero or positive.");
  if (const QString problem = recordProblem(p); !problem.isEmpty())
    return problem;
  if (p.sampleRateHz < 4.0 * p.operatingSpeedRpm / 60.0)
    return QCoreApplication::translate(
             "AnalysisJobs",
             "Sample rate must give at least 4 samples per revolution: at %1 rpm at least %2 Hz.")
      .arg(p.operatingSpeedRpm, 0, 'f', 0)
      .arg(4.0 * p.operatingSpeedRpm / 60.0, 0, 'f', 0);
  if (p.crack)
  {
    if (bad(p.crackDepthRatio) || p.crackDepthRatio <= 0 || p.crackDepthRatio >= 1)
      return QCoreApplication::translate("AnalysisJobs",
                                         "Crack depth must be above 0 and below 1 (a/D, it is %1).")
        .arg(p.crackDepthRatio);
    const double length = rotor.shaftLengthM();
    if (bad(p.crackPositionM) || p.crackPositionM <= 0 || p.crackPositionM >= length)
      return QCoreApplication::translate(
               "AnalysisJobs", "Crack at must lie on the shaft, between 0 m and %1 m (it is %2 m).")
        .arg(length)
        .arg(p.crackPositionM);
  }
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
    { QStringLiteral("time-response"),
      QCoreApplication::translate("AnalysisJobs", "Time response at constant speed"),
      runTimeResponse },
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
  o[QStringLiteral("gravity")] = p.gravity;
  o[QStringLiteral("crack")] = p.crack;
  o[QStringLiteral("crack_position_m")] = p.crackPositionM;
  o[QStringLiteral("crack_depth_ratio")] = p.crackDepthRatio;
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
  p.gravity = o.value(QStringLiteral("gravity")).toBool(p.gravity);
  p.crack = o.value(QStringLiteral("crack")).toBool(p.crack);
  p.crackPositionM = number("crack_position_m", p.crackPositionM);
  p.crackDepthRatio = number("crack_depth_ratio", p.crackDepthRatio);
  return p;
}

} // namespace rotortwin::workbench
