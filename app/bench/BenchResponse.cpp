/// Forced-response benchmarks on models/rk4-two-disk.rotor.json meshed to 2 cm elements:
///   response_unbalance_1000: unbalance response at 1,000 speeds (0..10,000 rpm) on the reduced
///     basis (goal 20 ms), with the error against the full-model solve at the same speeds;
///   response_time_10s_10khz: 10 s of unbalance response at 1200 rpm sampled at 10 kHz on the
///     reduced basis by the exact state-space recursion (goal 100 ms), with the RMS difference
///     against the full-model run (Newmark on all DOFs);
///   twin_time_response_panel: the Simulation panel's "Time response at constant speed" with
///     its defaults (twin::runTimeResponse on models/rk4-thesis.rotor.json, 1200 rpm, 4 s at
///     2048 Hz, 8 modes) with what the views show (keyphasor, orbits, waterfalls, spectra);
///     goal 500 ms, a wait a user does not mind for a click;
///   twin_time_response_crack: the same with the weight and a breathing crack (a/D 0.3 at
///     0.28 m), the full system by Newmark with the crack's stiffness at every step; goal 2 s.
#include "BenchRegistry.h"

#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/RotorAssembler.h"
#include "sim/TimeResponse.h"
#include "sim/UnbalanceResponse.h"
#include "twin/ModelRuns.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>

namespace rotortwin::bench
{
namespace
{

model::Rotor benchRotor()
{
  model::Rotor rotor = model::readModelFile(sourcePath("models/rk4-two-disk.rotor.json"));
  rotor.maxElementLengthM = 0.02;
  return rotor;
}

/// Best-of-n thread CPU time [ms]: on a shared machine wall time includes other sessions' load.
template<class F>
double bestCpuMs(int repeats, F&& f)
{
  double best = 1e300;
  for (int i = 0; i < repeats; ++i)
  {
    timespec a{}, b{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    f();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    best = std::min(best, (b.tv_sec - a.tv_sec) * 1e3 + (b.tv_nsec - a.tv_nsec) * 1e-6);
  }
  return best;
}

double msSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json benchUnbalance()
{
  const model::Rotor rotor = benchRotor();
  sim::AssemblyOptions ao;
  ao.maxElementLengthM = 0.02;
  const sim::RotorAssembler assembler(rotor, ao);
  std::vector<double> speeds(1000);
  for (std::size_t i = 0; i < speeds.size(); ++i)
    speeds[i] = 10000.0 * static_cast<double>(i) / 999.0;
  const auto loads = sim::unbalanceLoads(rotor);

  sim::UnbalanceResponseOptions fixed;
  fixed.refine = false;
  const auto t0 = std::chrono::steady_clock::now();
  const sim::UnbalanceResponse reduced(assembler, loads, 10000.0, fixed);
  const double setupMs = msSince(t0);
  std::vector<sim::HarmonicSweep> r;
  const double sweepMs = bestOfMs(5, [&] { r = reduced.sweep(speeds); });
  const double sweepCpuMs = bestCpuMs(3, [&] { r = reduced.sweep(speeds); });

  sim::UnbalanceResponseOptions refinedOptions;
  const sim::UnbalanceResponse refinedSolver(assembler, loads, 10000.0, refinedOptions);
  std::vector<sim::HarmonicSweep> refined;
  const double refinedMs = bestOfMs(3, [&] { refined = refinedSolver.sweep(speeds); });

  sim::UnbalanceResponseOptions fullOptions;
  fullOptions.refine = false;
  fullOptions.reduced = false;
  const sim::UnbalanceResponse full(assembler, loads, 10000.0, fullOptions);
  std::vector<sim::HarmonicSweep> f;
  const double fullMs = bestOfMs(1, [&] { f = full.sweep(speeds); });

  // Errors: pointwise relative amplitude error where the full amplitude is above 1 % of that
  // probe's largest, and the largest error relative to the probe's peak.
  double pointwise = 0, ofPeak = 0, phase = 0;
  const auto& a = r.front().probePhasors;
  const auto& b = f.front().probePhasors;
  for (Eigen::Index j = 0; j < b.cols(); ++j)
  {
    const double peak = b.col(j).cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < b.rows(); ++i)
    {
      const double ab = std::abs(b(i, j)), aa = std::abs(a(i, j));
      ofPeak = std::max(ofPeak, std::abs(aa - ab) / peak);
      if (ab > 0.01 * peak)
      {
        pointwise = std::max(pointwise, std::abs(aa - ab) / ab);
        phase = std::max(phase, std::abs(std::arg(a(i, j) / b(i, j))) * 180.0 / std::numbers::pi);
      }
    }
  }
  nlohmann::json peaks = nlohmann::json::array();
  for (const auto& p : refined.front().peaks)
    peaks.push_back({ { "probe", refinedSolver.probeNames()[p.probe] },
                      { "speed_rpm", p.speedRpm },
                      { "amplitude_m", p.amplitudeM } });
  return { { "milliseconds", sweepMs },
           { "goal_ms", 20.0 },
           { "cpu_ms", sweepCpuMs },
           { "speeds", speeds.size() },
           { "system_dofs", assembler.layout().size() },
           { "basis_size", reduced.basisSize() },
           { "basis_modes", reduced.basis().modeCount() },
           { "setup_ms", setupMs },
           { "refined_sweep_ms", refinedMs },
           { "refined_points", refined.front().speedsRpm.size() },
           { "refined_peaks", peaks },
           { "full_model_sweep_ms", fullMs },
           { "max_relative_amplitude_error", pointwise },
           { "max_amplitude_error_of_peak", ofPeak },
           { "max_phase_error_deg", phase } };
}

nlohmann::json benchTime()
{
  const model::Rotor rotor = benchRotor();
  sim::AssemblyOptions ao;
  ao.maxElementLengthM = 0.02;
  const sim::RotorAssembler assembler(rotor, ao);
  sim::RotorSimulationOptions o;
  o.speedRpm = 1200.0;
  o.durationS = 10.0;
  o.sampleRateHz = 10000.0;
  sim::RotorSimulation reduced;
  const double ms = bestOfMs(3, [&] { reduced = sim::simulateUnbalance(assembler, o); });
  const double cpuMs = bestCpuMs(3, [&] { reduced = sim::simulateUnbalance(assembler, o); });
  // Reference: the full model by Newmark (unconditionally stable; its period error
  // (w h)^2 / 12 is 1e-5 at 1x). The exact discretisation of the full 2 cm model is not used:
  // its matrix exponential (|A h| ~ 140 from the 1e6 rad/s rotational modes) is not accurate
  // enough to stay bounded over 1e5 steps.
  sim::RotorSimulationOptions fo = o;
  fo.modeCount = 0;
  fo.method = sim::TimeIntegration::Newmark;
  sim::RotorSimulation full;
  const double fullMs = bestOfMs(1, [&] { full = sim::simulateUnbalance(assembler, fo); });
  const Eigen::MatrixXd d = reduced.traces.values - full.traces.values;
  const double rmsDiff = std::sqrt(d.squaredNorm() / static_cast<double>(d.size()));
  const double rms = std::sqrt(full.traces.values.squaredNorm() / static_cast<double>(d.size()));
  sim::RotorSimulationOptions no = o;
  no.method = sim::TimeIntegration::Newmark;
  sim::RotorSimulation newmark;
  const double newmarkMs = bestOfMs(1, [&] { newmark = sim::simulateUnbalance(assembler, no); });
  const Eigen::MatrixXd dn = newmark.traces.values - full.traces.values;
  return { { "milliseconds", ms },
           { "goal_ms", 100.0 },
           { "cpu_ms", cpuMs },
           { "samples", reduced.traces.timeS.size() },
           { "speed_rpm", o.speedRpm },
           { "system_dofs", reduced.systemSize },
           { "basis_size", reduced.basisSize },
           { "full_model_ms", fullMs },
           { "rms_signal_m", rms },
           { "rms_difference_m", rmsDiff },
           { "rms_difference_relative", rmsDiff / rms },
           { "newmark_reduced_ms", newmarkMs },
           { "newmark_rms_difference_relative",
             std::sqrt(dn.squaredNorm() / static_cast<double>(dn.size())) / rms } };
}

/// The panel's time response (see the top of the file), with or without the crack.
nlohmann::json benchPanelTimeResponse(bool crack)
{
  const model::Rotor rotor = model::readModelFile(sourcePath("models/rk4-thesis.rotor.json"));
  twin::TimeResponseOptions o;
  o.speedRpm = 1200.0;
  o.durationS = 4.0;
  o.sampleRateHz = 2048.0;
  o.modeCount = 8;
  if (crack)
  {
    o.gravity = true;
    sim::faults::BreathingCrackParameters c;
    c.positionM = 0.28;
    c.depthRatio = 0.3;
    o.crack = c;
  }
  twin::TimeResponseResult result;
  const double ms = bestOfMs(3, [&] { result = twin::runTimeResponse(rotor, o); });
  const double cpuMs = bestCpuMs(3, [&] { result = twin::runTimeResponse(rotor, o); });
  double meanOpen = 0.0;
  for (double f : result.run.crackOpenFraction)
    meanOpen += f / static_cast<double>(result.run.crackOpenFraction.size());
  return { { "milliseconds", ms },
           { "goal_ms", crack ? 2000.0 : 500.0 },
           { "cpu_ms", cpuMs },
           { "samples", result.traces.timeS.size() },
           { "basis_size", result.run.basisSize },
           { "orbits", result.run.orbits.size() },
           { "spectra", result.run.spectra.size() },
           { "mean_open_fraction", crack ? nlohmann::json(meanOpen) : nlohmann::json(nullptr) } };
}

const BenchRegistrar kPanelTime{ { "twin_time_response_panel",
                                   [] { return benchPanelTimeResponse(false); } } };
const BenchRegistrar kPanelCrack{ { "twin_time_response_crack",
                                    [] { return benchPanelTimeResponse(true); } } };
const BenchRegistrar kUnbalance{ { "response_unbalance_1000", &benchUnbalance } };
const BenchRegistrar kTime{ { "response_time_10s_10khz", &benchTime } };

} // namespace
} // namespace rotortwin::bench
