#include "twin/ModelRuns.h"

#include "core/Conventions.h"
#include "signal/Spectrum.h"
#include "sim/HarmonicLoad.h"
#include "sim/RotorAssembler.h"
#include "twin/ProbeStations.h"
#include "twin/RunSignals.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace rotortwin::twin
{

UnbalanceSweepResult sweepUnbalance(const model::Rotor& rotor,
                                    const UnbalanceSweepOptions& options,
                                    const JobControl& control)
{
  if (rotor.probes.empty())
    throw std::runtime_error("the model has no probes (/probes is empty)");
  const auto loads = sim::unbalanceLoads(rotor);
  if (rotor.unbalances.empty() || loads.empty())
    throw std::runtime_error("the model has no unbalance (/unbalances is empty)");
  std::vector<double> speeds = options.speedsRpm;
  if (speeds.empty())
    throw std::invalid_argument("the sweep has no speeds");
  for (double s : speeds)
    if (!std::isfinite(s) || s < 0)
      throw std::invalid_argument("speeds must be finite and >= 0 rpm");
  const double top = *std::max_element(speeds.begin(), speeds.end());
  const double operating = std::isnan(options.operatingSpeedRpm) ? top : options.operatingSpeedRpm;
  if (!std::isfinite(operating) || operating < 0)
    throw std::invalid_argument("the operating speed must be finite and >= 0 rpm");
  speeds.push_back(operating);
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
  control.checkCancel();

  const sim::RotorAssembler assembler(rotor);
  sim::UnbalanceResponseOptions o;
  o.refine = options.refine;
  o.reduced = options.modeCount != 0;
  if (options.modeCount > 0)
    o.modeCount = options.modeCount;
  const sim::UnbalanceResponse response(assembler, loads, speeds.back(), o);
  control.report(0.1);
  control.checkCancel();

  UnbalanceSweepResult result;
  result.sweeps = response.sweep(speeds);
  result.probeNames = response.probeNames();
  result.systemDofs = assembler.layout().size();
  result.basisSize = static_cast<std::size_t>(response.basisSize());
  control.checkCancel();

  UnbalanceRun& run = result.run;
  for (const sim::HarmonicSweep& sweep : result.sweeps)
  {
    if (sweep.order != 1)
      continue;
    run.speedsRpm = sweep.speedsRpm;
    for (std::size_t k = 0; k < result.probeNames.size(); ++k)
    {
      RunProbeResponse probe;
      probe.name = result.probeNames[k];
      for (Eigen::Index s = 0; s < sweep.probePhasors.rows(); ++s)
      {
        const std::complex<double> p = sweep.probePhasors(s, static_cast<Eigen::Index>(k));
        probe.amplitudeM.push_back(std::abs(p));
        probe.phaseLagDeg.push_back(phaseLagDeg(p));
      }
      run.probes.push_back(std::move(probe));
    }
    for (const sim::ProbePeak& peak : sweep.peaks)
      run.peakSpeedsRpm.push_back(peak.speedRpm);
  }
  run.operatingSpeedRpm = operating;
  // Solved as the sweep's points are (a reduced solve with its residual correction step), so
  // the operating phasor is the sweep's point at the operating speed.
  const double omega = radPerSFromRpm(operating);
  double estimate = 0.0;
  const Eigen::VectorXcd outputs = response.solver().reduced()
                                     ? response.solver().correctedOutputsAt(omega, 1, &estimate)
                                     : response.solver().outputsAt(omega, 1);
  for (std::size_t k = 0; k < run.probes.size(); ++k)
    run.probes[k].operatingPhasorM = outputs(static_cast<Eigen::Index>(k));
  control.report(1.0);
  return result;
}

namespace
{

/// The keyphasor of a run from its shaft speed [rad/s] per sample, the orbits of every probe
/// station, a run-up map of each station's first probe and the amplitude spectrum of each
/// probe (4 averages above 4096 samples), from the run's probe traces (one clock at
/// sampleRateHz). Progress from 0.2 to 1.
template<class Run>
void addRunSignals(Run& data,
                   const model::Rotor& rotor,
                   const std::vector<double>& shaftRadPerS,
                   double sampleRateHz,
                   const JobControl& control)
{
  const signal::KeyphasorPulses pulses = pulsesFromShaftSpeed(shaftRadPerS, sampleRateHz);
  data.keyphasorTimesS = pulses.timesS;
  std::optional<signal::SpeedProfile> profile;
  if (pulses.timesS.size() >= 2)
    profile = signal::speedProfile(pulses);

  auto traceOf = [&](const std::string& name) -> const std::vector<double>*
  {
    for (const RunTrace& t : data.probes)
      if (t.name == name)
        return &t.values;
    return nullptr;
  };
  for (const ProbeStation& st : probeStations(rotor))
  {
    const auto* a = traceOf(st.first);
    const auto* b = traceOf(st.second);
    if (!a || !b)
      continue;
    for (RunOrbit& o : stationOrbits(
           st, *a, *b, sampleRateHz, profile ? &pulses : nullptr, st.first + "/" + st.second))
      data.orbits.push_back(std::move(o));
    data.waterfalls.push_back(runUpMap(*a, sampleRateHz, profile ? &*profile : nullptr, st.first));
    control.checkCancel();
  }
  control.report(0.6);

  for (const RunTrace& t : data.probes)
  {
    signal::SpectrumOptions so;
    so.averages = t.values.size() > 4096 ? 4 : 1;
    const signal::Spectrum s = signal::amplitudeSpectrum(t.values, sampleRateHz, so, "m");
    data.spectra.push_back({ t.name, s.frequencyHz, s.values });
  }
  control.report(1.0);
}

/// Column j of a samples x channels matrix.
std::vector<double> columnOf(const Eigen::MatrixXd& values, Eigen::Index j)
{
  std::vector<double> v(static_cast<std::size_t>(values.rows()));
  for (Eigen::Index i = 0; i < values.rows(); ++i)
    v[static_cast<std::size_t>(i)] = values(i, j);
  return v;
}

void requirePositive(double v, const char* what)
{
  if (!(std::isfinite(v) && v > 0))
    throw std::invalid_argument(std::string(what) + " must be a finite number above 0");
}

} // namespace

TimeResponseResult runTimeResponse(const model::Rotor& rotor,
                                   const TimeResponseOptions& options,
                                   const JobControl& control)
{
  if (!(std::isfinite(options.speedRpm) && options.speedRpm >= 0))
    throw std::invalid_argument("the speed must be a finite number of at least 0 rpm");
  requirePositive(options.durationS, "the duration");
  requirePositive(options.sampleRateHz, "the sample rate");
  if (rotor.probes.empty())
    throw std::runtime_error("the model has no probes (/probes is empty)");
  if (options.crack && !options.forces.empty())
    throw std::invalid_argument("a crack run takes no force from a rig log");
  if (options.crackSubsteps < 1 || options.crackSubsteps > 1000)
    throw std::invalid_argument("the integrator steps per sample must be 1..1000");

  TimeResponseResult result;
  TimeResponseRun& run = result.run;
  run.speedRpm = options.speedRpm;
  run.sampleRateHz = options.sampleRateHz;
  run.durationS = options.durationS;
  run.unbalance = options.includeUnbalance;
  run.gravity = options.gravity;
  std::vector<std::string> names;
  control.report(0.0);
  if (options.crack)
  {
    sim::faults::CrackRunOptions o;
    o.speedRpm = options.speedRpm;
    o.durationS = options.durationS;
    o.sampleRateHz = options.sampleRateHz;
    o.substeps = options.crackSubsteps;
    o.gravity = options.gravity;
    o.includeUnbalance = options.includeUnbalance;
    sim::faults::CrackRun crack = sim::faults::simulateBreathingCrack(rotor, *options.crack, o);
    names = crack.probes;
    result.traces.timeS = std::move(crack.timeS);
    result.traces.values = std::move(crack.probeSignals);
    run.method = "newmark";
    run.crack =
      RunCrack{ options.crack->positionM,
                options.crack->depthRatio,
                options.crack->angleDeg,
                options.crack->breathing == sim::faults::CrackBreathing::CosFunction ? "cos"
                                                                                     : "hinge",
                crack.loss.bendingXi,
                crack.loss.bendingEta,
                crack.elementStartM,
                crack.elementLengthM };
    run.crackOpenFraction.assign(crack.openFraction.begin(), crack.openFraction.end());
    result.staticHealthyM.assign(crack.staticHealthyM.begin(), crack.staticHealthyM.end());
  }
  else
  {
    const sim::RotorAssembler assembler(rotor);
    sim::RotorSimulation sim;
    if (options.gravity || !options.includeUnbalance || !options.forces.empty())
    {
      sim::faults::ForcedRunOptions o;
      o.speedRpm = options.speedRpm;
      o.durationS = options.durationS;
      o.sampleRateHz = options.sampleRateHz;
      o.modeCount = options.modeCount;
      o.method = options.method;
      o.includeUnbalance = options.includeUnbalance;
      o.gravity = options.gravity;
      sim = sim::faults::simulateWithForces(assembler, options.forces, o);
      if (!options.forces.empty())
        run.force = RunForce{ options.forces.front().source(), options.forces.front().positionM() };
    }
    else
    {
      sim::RotorSimulationOptions o;
      o.speedRpm = options.speedRpm;
      o.durationS = options.durationS;
      o.sampleRateHz = options.sampleRateHz;
      o.modeCount = options.modeCount;
      o.method = options.method;
      sim = sim::simulateUnbalance(assembler, o);
      if (sim.basisSize > 0)
        run.truncationErrorEstimate = sim.truncationErrorEstimate;
    }
    names = sim.probeNames;
    result.traces = std::move(sim.traces);
    run.method = options.method == sim::TimeIntegration::Newmark ? "newmark" : "state-space";
    run.systemDofs = static_cast<std::size_t>(sim.systemSize);
    run.basisSize = static_cast<std::size_t>(sim.basisSize);
  }
  control.checkCancel();
  if (!result.traces.values.allFinite())
    throw std::runtime_error(
      options.crack ? "the integration became unstable (non-finite response); try more "
                      "integrator steps per sample"
                    : "the integration became unstable (non-finite response); use Newmark "
                      "integration or a reduced basis");
  for (std::size_t j = 0; j < names.size(); ++j)
    run.probes.push_back(
      { names[j], columnOf(result.traces.values, static_cast<Eigen::Index>(j)) });
  control.report(0.2);
  if (options.withSignals)
  {
    const std::vector<double> shaft(static_cast<std::size_t>(result.traces.timeS.size()),
                                    radPerSFromRpm(options.speedRpm));
    addRunSignals(run, rotor, shaft, options.sampleRateHz, control);
  }
  control.report(1.0);
  return result;
}

SpeedControlRun speedControlRunOf(const model::Rotor& rotor,
                                  const sim::SpeedControlledSystem& system,
                                  const sim::SpeedControlledRunResult& run,
                                  double sampleRateHz,
                                  double durationS,
                                  const JobControl& control)
{
  if (!run.probes.values.allFinite())
    throw std::runtime_error("the speed-controlled run became non-finite");
  auto toRpm = [](const Eigen::VectorXd& w)
  {
    std::vector<double> v(static_cast<std::size_t>(w.size()));
    for (Eigen::Index i = 0; i < w.size(); ++i)
      v[static_cast<std::size_t>(i)] = rpmFromRadPerS(w[i]);
    return v;
  };
  SpeedControlRun data;
  data.sampleRateHz = sampleRateHz;
  data.durationS = durationS;
  for (std::size_t j = 0; j < system.probeNames.size(); ++j)
    data.probes.push_back(
      { system.probeNames[j], columnOf(run.probes.values, static_cast<Eigen::Index>(j)) });
  data.shaftSpeedRpm = toRpm(run.shaftSpeedRadPerS);
  data.referenceRpm = toRpm(run.referenceRadPerS);
  data.motorTorqueNm.assign(run.motorTorqueNm.begin(), run.motorTorqueNm.end());
  data.controller = {
    run.controller.kp, run.controller.ki, run.controller.torqueLimitNm, system.driveInertiaKgM2()
  };
  data.finalSpeedRpm = data.shaftSpeedRpm.empty() ? 0.0 : data.shaftSpeedRpm.back();
  data.lateralBasisSize = static_cast<std::size_t>(run.lateralBasisSize);
  control.report(0.2);
  const std::vector<double> shaftRad(run.shaftSpeedRadPerS.begin(), run.shaftSpeedRadPerS.end());
  addRunSignals(data, rotor, shaftRad, sampleRateHz, control);
  return data;
}

} // namespace rotortwin::twin
