#include "sim/TimeResponse.h"
#include "core/Conventions.h"

#include "sim/HarmonicResponse.h"
#include "sim/NewmarkIntegrator.h"
#include "sim/ResponseBasis.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

TimeForcing harmonicTimeForcing(const std::vector<HarmonicForcing>& forcing, double omega)
{
  TimeForcing tf;
  if (forcing.empty())
    return tf;
  const Eigen::Index n = forcing.front().constant.size();
  tf.distribution.resize(n, 2 * static_cast<Eigen::Index>(forcing.size()));
  std::vector<int> orders;
  for (std::size_t i = 0; i < forcing.size(); ++i)
  {
    const Eigen::VectorXcd F = forcing[i].at(omega);
    tf.distribution.col(2 * static_cast<Eigen::Index>(i)) = F.real();
    tf.distribution.col(2 * static_cast<Eigen::Index>(i) + 1) = F.imag();
    orders.push_back(forcing[i].order);
  }
  tf.inputs = [orders, omega](double t, Eigen::VectorXd& u)
  {
    for (std::size_t i = 0; i < orders.size(); ++i)
    {
      const double angle = orders[i] * omega * t;
      u[2 * static_cast<Eigen::Index>(i)] = std::cos(angle);
      u[2 * static_cast<Eigen::Index>(i) + 1] = -std::sin(angle);
    }
  };
  return tf;
}

TimeResponse::TimeResponse(const ResponseSystem& system,
                           double omega,
                           Eigen::MatrixXd outputRows,
                           Eigen::MatrixXd basis)
  : m_basis(std::move(basis))
{
  if (outputRows.cols() != system.size())
    throw std::invalid_argument("TimeResponse: output rows have the wrong width");
  const SystemMatrices full = system.at(omega);
  m_fullMass = full.M;
  if (m_basis.size() != 0)
  {
    const Eigen::MatrixXd& P = m_basis;
    m_M = P.transpose() * full.M * P;
    m_D = P.transpose() * (full.C + omega * full.G) * P;
    m_K = P.transpose() * full.K * P;
    m_out = outputRows * P;
  }
  else
  {
    m_M = full.M;
    m_D = full.C + omega * full.G;
    m_K = full.K;
    m_out = std::move(outputRows);
  }
}

TimeSignals TimeResponse::run(const TimeForcing& forcing,
                              double durationS,
                              double sampleRateHz,
                              const TimeResponseOptions& options) const
{
  if (!(durationS > 0.0) || !std::isfinite(durationS))
    throw std::invalid_argument("time response: duration must be positive");
  if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
    throw std::invalid_argument("time response: sample rate must be positive");
  if (options.substeps < 1)
    throw std::invalid_argument("time response: substeps must be >= 1");
  const Eigen::Index fullSize = m_fullMass.rows();
  Eigen::MatrixXd B = forcing.distribution;
  if (B.size() == 0)
    B = Eigen::MatrixXd::Zero(fullSize, 0);
  if (B.rows() != fullSize)
    throw std::invalid_argument("time response: forcing has the wrong number of rows");
  Eigen::VectorXd q0 = options.q0, v0 = options.v0;
  if (m_basis.size() != 0)
  {
    B = m_basis.transpose() * B;
    if (q0.size() == fullSize)
      q0 = m_basis.transpose() * (m_fullMass * q0);
    if (v0.size() == fullSize)
      v0 = m_basis.transpose() * (m_fullMass * v0);
  }
  const double h = 1.0 / (sampleRateHz * options.substeps);
  const auto steps =
    static_cast<Eigen::Index>(std::llround(durationS * sampleRateHz)) * options.substeps;
  if (steps > 2'000'000'000LL)
    throw std::invalid_argument("time response: too many steps");
  if (options.method == TimeIntegration::Newmark)
    return NewmarkIntegrator(m_M, m_D, m_K, B, m_out, h)
      .run(forcing.inputs, steps, options.substeps, q0, v0);
  return StateSpaceIntegrator(m_M, m_D, m_K, B, m_out, h, options.hold)
    .run(forcing.inputs, steps, options.substeps, q0, v0);
}

RotorSimulation simulateUnbalance(const RotorAssembler& assembler,
                                  const RotorSimulationOptions& options)
{
  if (!std::isfinite(options.speedRpm) || options.speedRpm < 0)
    throw std::invalid_argument("simulate: speed must be finite and >= 0 rpm");
  const double omega = radPerSFromRpm(options.speedRpm);
  const ResponseSystem system = ResponseSystem::fromAssembler(assembler);
  const auto loads = unbalanceLoads(assembler.rotor());
  const auto forcing =
    assembleForcing(loads, system.size(), [&](double z, Dof d) { return assembler.dofAt(z, d); });
  RotorSimulation result;
  const Eigen::MatrixXd rows = probeRows(assembler, &result.probeNames);
  result.systemSize = system.size();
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
    for (const auto& f : forcing)
    {
      const Eigen::VectorXcd F = f.at(1.0);
      bo.correctionLoads.push_back(F.real());
      bo.correctionLoads.push_back(F.imag());
    }
    for (auto& v : bearingCorrectionLoads(assembler))
      bo.correctionLoads.push_back(std::move(v));
    bo.couplingCorrections = true;
    basis = ResponseBasis::compute(system, bo).vectors();
    result.basisSize = basis.cols();
    const HarmonicResponseSolver harmonic(system, forcing, rows, basis);
    for (int order : harmonic.orders())
      result.truncationErrorEstimate =
        std::max(result.truncationErrorEstimate, harmonic.truncationErrorAt(omega, order));
  }
  const TimeResponse response(system, omega, rows, basis);
  TimeResponseOptions to;
  to.method = options.method;
  to.substeps = options.substeps;
  result.traces =
    response.run(harmonicTimeForcing(forcing, omega), options.durationS, options.sampleRateHz, to);
  return result;
}

} // namespace rotortwin::sim
