#include "sim/faults/TimeSeriesForce.h"
#include "core/Conventions.h"

#include "sim/HarmonicLoad.h"
#include "sim/ProbeReceptance.h"
#include "sim/ResponseBasis.h"
#include "sim/UnbalanceResponse.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace rotortwin::sim::faults
{

namespace
{

std::string num(double v)
{
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
} // namespace

TimeSeriesForce::TimeSeriesForce(std::string source,
                                 double positionM,
                                 std::vector<double> timeS,
                                 std::vector<double> fxN,
                                 std::vector<double> fyN)
  : m_source(std::move(source))
  , m_position(positionM)
  , m_t(std::move(timeS))
  , m_fx(std::move(fxN))
  , m_fy(std::move(fyN))
{
  if (!std::isfinite(positionM))
    throw std::invalid_argument(m_source + ": force position must be finite");
  if (m_t.size() != m_fx.size() || m_t.size() != m_fy.size())
    throw std::invalid_argument(m_source + ": time and force have different sample counts");
  if (m_t.size() < 2)
    throw std::invalid_argument(m_source + ": a force series needs at least two samples");
  for (std::size_t k = 0; k < m_t.size(); ++k)
  {
    if (!std::isfinite(m_t[k]))
      throw std::invalid_argument(m_source + ": time of sample " + std::to_string(k) +
                                  " is not finite");
    if (!std::isfinite(m_fx[k]) || !std::isfinite(m_fy[k]))
      throw std::invalid_argument(m_source + ": sample " + std::to_string(k) +
                                  " (t = " + num(m_t[k]) + " s) is not a finite force");
    if (k > 0 && !(m_t[k] > m_t[k - 1]))
      throw std::invalid_argument(m_source + ": time is not increasing at sample " +
                                  std::to_string(k) + " (" + num(m_t[k - 1]) + " s, then " +
                                  num(m_t[k]) + " s)");
  }
}

TimeSeriesForce TimeSeriesForce::alongAngle(std::string source,
                                            double positionM,
                                            std::vector<double> timeS,
                                            const std::vector<double>& forceN,
                                            double angleDeg)
{
  if (!std::isfinite(angleDeg))
    throw std::invalid_argument(source + ": force angle must be finite");
  const double c = std::cos(angleDeg * kPi / 180.0), s = std::sin(angleDeg * kPi / 180.0);
  std::vector<double> fx(forceN.size()), fy(forceN.size());
  for (std::size_t k = 0; k < forceN.size(); ++k)
  {
    // A NaN stays NaN in both components, so the constructor reports the sample.
    fx[k] = forceN[k] * c;
    fy[k] = forceN[k] * s;
  }
  return TimeSeriesForce(std::move(source), positionM, std::move(timeS), fx, fy);
}

std::vector<double> TimeSeriesForce::uniformTimes(std::size_t samples, double rate)
{
  if (!(rate > 0.0) || !std::isfinite(rate))
    throw std::invalid_argument("force series: sample rate must be positive");
  std::vector<double> t(samples);
  for (std::size_t k = 0; k < samples; ++k)
    t[k] = static_cast<double>(k) / rate;
  return t;
}

double TimeSeriesForce::coveredS() const
{
  const std::size_t n = m_t.size();
  return (m_t[n - 1] - m_t[0]) + (m_t[n - 1] - m_t[n - 2]);
}

void TimeSeriesForce::requireCovers(double durationS) const
{
  // Relative slack for the rounding of t = k h over many steps.
  if (durationS > coveredS() * (1.0 + 1e-9))
    throw std::invalid_argument(m_source + ": the force data cover " + num(coveredS()) +
                                " s, shorter than the run (" + num(durationS) + " s)");
}

Eigen::Vector2d TimeSeriesForce::at(double t) const
{
  const double tau = m_t[0] + t;
  const std::size_t n = m_t.size();
  if (!(t >= -1e-12) || t > coveredS() * (1.0 + 1e-9))
    throw std::invalid_argument(m_source + ": force asked at t = " + num(t) +
                                " s, outside the data (0 .. " + num(coveredS()) + " s)");
  if (tau >= m_t[n - 1])
    return { m_fx[n - 1], m_fy[n - 1] };
  std::size_t k = std::min(m_cursor, n - 2);
  if (m_t[k] > tau)
  {
    const auto after = std::upper_bound(m_t.begin(), m_t.end(), tau) - m_t.begin();
    k = after > 0 ? static_cast<std::size_t>(after - 1) : 0;
  }
  while (k + 2 < n && m_t[k + 1] <= tau)
    ++k;
  m_cursor = k;
  const double w = std::clamp((tau - m_t[k]) / (m_t[k + 1] - m_t[k]), 0.0, 1.0);
  return { (1.0 - w) * m_fx[k] + w * m_fx[k + 1], (1.0 - w) * m_fy[k] + w * m_fy[k + 1] };
}

Eigen::VectorXd gravityLoad(const RotorAssembler& assembler, double g)
{
  const DofLayout& layout = assembler.layout();
  Eigen::VectorXd uy = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(layout.size()));
  for (std::size_t k = 0; k < layout.nodeCount; ++k)
    uy(static_cast<Eigen::Index>(layout.index(k, Dof::Y))) = 1.0;
  return -g * (assembler.speedIndependent().M * uy);
}

RotorSimulation simulateWithForces(const RotorAssembler& assembler,
                                   const std::vector<TimeSeriesForce>& forces,
                                   const ForcedRunOptions& options)
{
  if (!std::isfinite(options.speedRpm) || options.speedRpm < 0)
    throw std::invalid_argument("simulate: speed must be finite and >= 0 rpm");
  if (!(options.durationS > 0.0) || !(options.sampleRateHz > 0.0) || options.substeps < 1)
    throw std::invalid_argument("simulate: duration, rate and substeps must be positive");
  const double runS = static_cast<double>(std::llround(options.durationS * options.sampleRateHz)) /
                      options.sampleRateHz;
  const double omega = radPerSFromRpm(options.speedRpm);
  const ResponseSystem system = ResponseSystem::fromAssembler(assembler);
  const Eigen::Index n = system.size();
  std::vector<HarmonicForcing> harmonic;
  if (options.includeUnbalance)
  {
    const auto loads = unbalanceLoads(assembler.rotor());
    if (!loads.empty())
      harmonic = assembleForcing(loads, n, [&](double z, Dof d) { return assembler.dofAt(z, d); });
  }
  TimeForcing tf = harmonicTimeForcing(harmonic, omega);
  const Eigen::Index h = tf.distribution.cols();
  const auto f = static_cast<Eigen::Index>(forces.size());
  const Eigen::Index cols = h + 2 * f + (options.gravity ? 1 : 0);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, cols);
  if (h > 0)
    B.leftCols(h) = tf.distribution;
  for (Eigen::Index j = 0; j < f; ++j)
  {
    const TimeSeriesForce& s = forces[static_cast<std::size_t>(j)];
    s.requireCovers(runS);
    std::size_t ix = 0, iy = 0;
    try
    {
      ix = assembler.dofAt(s.positionM(), Dof::X);
      iy = assembler.dofAt(s.positionM(), Dof::Y);
    }
    catch (const std::exception&)
    {
      throw std::invalid_argument(s.source() + ": no node at z = " + num(s.positionM()) +
                                  " m (give a bearing, disk or probe position)");
    }
    B(static_cast<Eigen::Index>(ix), h + 2 * j) = 1.0;
    B(static_cast<Eigen::Index>(iy), h + 2 * j + 1) = 1.0;
  }
  if (options.gravity)
    B.col(cols - 1) = gravityLoad(assembler, options.gravityMPerS2);
  // The series are copied into the input function (each keeps its own interpolation cursor).
  auto series = std::make_shared<std::vector<TimeSeriesForce>>(forces);
  const InputFunction harmonicInputs = tf.inputs;
  const bool gravity = options.gravity;
  InputFunction inputs = [series, harmonicInputs, h, f, gravity](double t, Eigen::VectorXd& u)
  {
    if (h > 0)
    {
      Eigen::VectorXd uh(h);
      harmonicInputs(t, uh);
      u.head(h) = uh;
    }
    for (Eigen::Index j = 0; j < f; ++j)
    {
      const Eigen::Vector2d e = (*series)[static_cast<std::size_t>(j)].at(t);
      u(h + 2 * j) = e.x();
      u(h + 2 * j + 1) = e.y();
    }
    if (gravity)
      u(u.size() - 1) = 1.0;
  };

  RotorSimulation result;
  const Eigen::MatrixXd rows = probeRows(assembler, &result.probeNames);
  result.systemSize = n;
  Eigen::MatrixXd basis;
  if (options.modeCount != 0)
  {
    ResponseBasisOptions bo;
    bo.referenceOmegaRadPerS = omega;
    if (options.modeCount > 0)
      bo.modeCount = options.modeCount;
    else
    {
      bo.cutoffRadPerS = 3.0 * std::max(omega, 1.0);
      bo.minModeCount = 8;
    }
    // Static corrections for every load pattern: the quasi-static part of each force (a step
    // settles at K^-1 F exactly, not at its modal truncation).
    for (Eigen::Index c = 0; c < cols; ++c)
      if (B.col(c).norm() > 0.0)
        bo.correctionLoads.push_back(B.col(c));
    for (auto& v : bearingCorrectionLoads(assembler))
      bo.correctionLoads.push_back(std::move(v));
    bo.couplingCorrections = true;
    basis = ResponseBasis::compute(system, bo).vectors();
    result.basisSize = basis.cols();
  }
  const TimeResponse response(system, omega, rows, basis);
  TimeResponseOptions to;
  to.method = options.method;
  to.substeps = options.substeps;
  result.traces = response.run({ B, inputs }, options.durationS, options.sampleRateHz, to);
  return result;
}

} // namespace rotortwin::sim::faults
