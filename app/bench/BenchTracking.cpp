/// The tracking twin's Kalman step, one revolution-sized update, on the shipped RK 4 models
/// (models/rk4-two-disk.rotor.json: 2 planes, 4 probes; models/rk4-thesis.rotor.json: 3 planes,
/// 6 probes), goal 20 us per revolution (issue 14):
///   kalman_step_<model>: "milliseconds" is the median time of one revolution through
///     sim::estimation::UnbalanceTracker::add (influence at the measured speed from the table,
///     time and measurement update, CUSUM, residuals per probe and order, the estimate per plane
///     and the deflection at every disk and bearing with their standard deviations), over 20000
///     revolutions of a simulated run (1000-1400 rpm, 0.46 um noise) after the learning window;
///     "filter_update_us": the measurement update alone (UnbalanceKalmanFilter::update with H
///     from the table); "build_ms": building the twin (its influence table fills lazily: each
///     grid speed the first time a revolution needs it, counted in "grid_speeds_computed", the
///     first pass through them included in the step times); "precompute_ms": filling the whole
///     table for 0-2500 rpm at construction instead.
#include "BenchRegistry.h"

#include "model/ModelFile.h"
#include "sim/estimation/UnbalanceTracker.h"

#include <algorithm>
#include <chrono>
#include <random>

namespace rotortwin::bench
{
namespace
{

double nowUs()
{
  return std::chrono::duration<double, std::micro>(
           std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

nlohmann::json benchKalmanStep(const std::string& file)
{
  const model::Rotor rotor = model::readModelFile(sourcePath("models/" + file));
  sim::estimation::UnbalanceTrackerSettings settings;
  settings.maxSpeedRpm = 2500.0;
  settings.learningS = 2.0;
  const double b0 = nowUs();
  sim::estimation::UnbalanceTracker tracker(rotor, settings);
  const double buildMs = (nowUs() - b0) * 1e-3;

  const auto p = static_cast<Eigen::Index>(tracker.probeNames().size());
  const auto d = tracker.filter().planeCount();
  Eigen::VectorXcd truth(d);
  for (Eigen::Index j = 0; j < d; ++j)
    truth(j) = std::polar(20e-6, 0.7 * static_cast<double>(j));
  std::mt19937 rng(14);
  std::normal_distribution<double> noise(0.0, 0.456e-6 / std::sqrt(2.0));
  Eigen::MatrixXcd H;
  const int revolutions = 20000;
  std::vector<double> speeds, times;
  std::vector<Eigen::VectorXcd> oneX, twoX;
  double t = 0.0;
  for (int k = 0; k < revolutions + 200; ++k)
  {
    const double rpm = 1000.0 + 400.0 * (k % 4000) / 4000.0;
    tracker.influence().probesAt(rpm, H);
    Eigen::VectorXcd y = H * truth, y2(p);
    for (Eigen::Index i = 0; i < p; ++i)
    {
      y(i) += std::complex<double>(noise(rng), noise(rng));
      y2(i) = std::complex<double>(noise(rng), noise(rng));
    }
    speeds.push_back(rpm);
    times.push_back(t);
    oneX.push_back(y);
    twoX.push_back(y2);
    t += 60.0 / rpm;
  }
  // Learning window (2 s, about 40 revolutions) and warm-up first.
  std::size_t k = 0;
  for (; k < 200; ++k)
    tracker.add(times[k], speeds[k], oneX[k], twoX[k]);
  std::vector<double> stepUs;
  stepUs.reserve(revolutions);
  for (; k < oneX.size(); ++k)
  {
    const double s0 = nowUs();
    const auto step = tracker.add(times[k], speeds[k], oneX[k], twoX[k]);
    stepUs.push_back(nowUs() - s0);
    if (step.planes.empty())
      throw std::runtime_error("kalman step: no estimate");
  }
  // The measurement update alone.
  sim::estimation::UnbalanceKalmanFilter filter(Eigen::VectorXcd::Zero(d), 1e-4);
  const Eigen::VectorXd R = Eigen::VectorXd::Constant(p, 0.456e-6 * 0.456e-6);
  std::vector<double> updateUs;
  for (std::size_t j = 200; j < oneX.size(); ++j)
  {
    const double s0 = nowUs();
    tracker.influence().probesAt(speeds[j], H);
    filter.predict(1e-16, 0.05);
    filter.update(H, oneX[j], R);
    updateUs.push_back(nowUs() - s0);
  }
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  auto p99 = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() * 99 / 100];
  };
  const double err = std::abs(tracker.filter().estimateKgM()(0) - truth(0));
  nlohmann::json out;
  out["milliseconds"] = median(stepUs) * 1e-3;
  out["goal_ms"] = 0.020;
  out["step_median_us"] = median(stepUs);
  out["step_p99_us"] = p99(stepUs);
  out["filter_update_us"] = median(updateUs);
  out["revolutions"] = revolutions;
  out["planes"] = d;
  out["probes"] = p;
  out["build_ms"] = buildMs;
  out["grid_speeds_computed"] = tracker.influence().computedSpeeds();
  {
    sim::estimation::UnbalanceTrackerSettings full = settings;
    full.influence.precompute = true;
    const double p0 = nowUs();
    sim::estimation::UnbalanceTracker precomputed(rotor, full);
    out["precompute_ms"] = (nowUs() - p0) * 1e-3;
  }
  out["table_step_rpm"] = tracker.influence().speedStepRpm();
  out["plane1_error_g_mm"] = err * 1e6;
  return out;
}

const BenchRegistrar twoDisk{ { "kalman_step_rk4_two_disk",
                                [] { return benchKalmanStep("rk4-two-disk.rotor.json"); } } };
const BenchRegistrar thesis{ { "kalman_step_rk4_thesis",
                               [] { return benchKalmanStep("rk4-thesis.rotor.json"); } } };

} // namespace
} // namespace rotortwin::bench
