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

SpeedControlRun speedControlRunOf(const model::Rotor& rotor,
                                  const sim::SpeedControlledSystem& system,
                                  const sim::SpeedControlledRunResult& run,
                                  double sampleRateHz,
                                  double durationS,
                                  const JobControl& control)
{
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
  std::vector<std::vector<double>> traces;
  for (std::size_t j = 0; j < system.probeNames.size(); ++j)
  {
    traces.push_back(column(static_cast<Eigen::Index>(j)));
    data.probes.push_back({ system.probeNames[j], traces.back() });
  }
  data.shaftSpeedRpm = toRpm(run.shaftSpeedRadPerS);
  data.referenceRpm = toRpm(run.referenceRadPerS);
  data.motorTorqueNm.assign(run.motorTorqueNm.begin(), run.motorTorqueNm.end());
  data.controller = {
    run.controller.kp, run.controller.ki, run.controller.torqueLimitNm, system.driveInertiaKgM2()
  };
  data.finalSpeedRpm = data.shaftSpeedRpm.empty() ? 0.0 : data.shaftSpeedRpm.back();
  data.lateralBasisSize = static_cast<std::size_t>(run.lateralBasisSize);
  control.report(0.2);

  std::vector<double> shaftRad(run.shaftSpeedRadPerS.begin(), run.shaftSpeedRadPerS.end());
  const signal::KeyphasorPulses pulses = pulsesFromShaftSpeed(shaftRad, sampleRateHz);
  data.keyphasorTimesS = pulses.timesS;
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
  for (const ProbeStation& st : probeStations(rotor))
  {
    const auto a = indexOf(st.first);
    const auto b = indexOf(st.second);
    if (!a || !b)
      continue;
    for (RunOrbit& o : stationOrbits(st,
                                     traces[*a],
                                     traces[*b],
                                     sampleRateHz,
                                     profile ? &pulses : nullptr,
                                     st.first + "/" + st.second))
      data.orbits.push_back(std::move(o));
    data.waterfalls.push_back(
      runUpMap(traces[*a], sampleRateHz, profile ? &*profile : nullptr, st.first));
    control.checkCancel();
  }
  control.report(0.6);

  for (std::size_t j = 0; j < traces.size(); ++j)
  {
    signal::SpectrumOptions so;
    so.averages = traces[j].size() > 4096 ? 4 : 1;
    const signal::Spectrum s = signal::amplitudeSpectrum(traces[j], sampleRateHz, so, "m");
    data.spectra.push_back({ system.probeNames[j], s.frequencyHz, s.values });
  }
  control.report(1.0);
  return data;
}

} // namespace rotortwin::twin
