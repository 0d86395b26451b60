#include "sim/HarmonicResponse.h"

#include "sim/DynamicStiffness.h"

#include <Eigen/LU>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

HarmonicResponseSolver::HarmonicResponseSolver(const ResponseSystem& system,
                                               std::vector<HarmonicForcing> forcing,
                                               Eigen::MatrixXd outputRows,
                                               Eigen::MatrixXd basis)
  : m_basis(std::move(basis))
{
  if (outputRows.size() != 0 && outputRows.cols() != system.size())
    throw std::invalid_argument("HarmonicResponseSolver: output rows have the wrong width");
  for (const auto& f : forcing)
    if (f.constant.size() != system.size() || f.perOmegaSquared.size() != system.size())
      throw std::invalid_argument("HarmonicResponseSolver: load vector has the wrong size");
  if (m_basis.size() != 0)
  {
    m_full = system;
    m_fullForcing = forcing;
    m_fullOutputs = outputRows;
    Eigen::MatrixXd K0, C0;
    const double lowest =
      system.breakpointsRadPerS().empty() ? 0.0 : system.breakpointsRadPerS().front();
    system.stiffnessDampingAt(lowest, K0, C0);
    m_staticFlexibility.compute(K0 + std::pow(2.0 * std::numbers::pi, 2) * system.mass());
    m_system = system.projected(m_basis);
    const Eigen::MatrixXcd phiT = m_basis.transpose().cast<std::complex<double>>();
    for (auto& f : forcing)
    {
      f.constant = phiT * f.constant;
      f.perOmegaSquared = phiT * f.perOmegaSquared;
    }
    m_outputs = (outputRows * m_basis).cast<std::complex<double>>();
  }
  else
  {
    m_system = system;
    m_outputs = outputRows.cast<std::complex<double>>();
  }
  m_forcing = std::move(forcing);
}

std::vector<int> HarmonicResponseSolver::orders() const
{
  std::vector<int> o;
  for (const auto& f : m_forcing)
    o.push_back(f.order);
  return o;
}

const HarmonicForcing* HarmonicResponseSolver::forcingOf(int order) const
{
  const HarmonicForcing* forcing = nullptr;
  for (const auto& f : m_forcing)
    if (f.order == order)
      forcing = &f;
  return forcing;
}

Eigen::MatrixXcd HarmonicResponseSolver::workingDynamicStiffness(double omega, int order) const
{
  return dynamicStiffness(m_system, omega, order);
}

Eigen::VectorXcd HarmonicResponseSolver::solveWorking(double omega, int order) const
{
  const HarmonicForcing* forcing = forcingOf(order);
  const Eigen::Index n = m_system.size();
  if (!forcing)
    return Eigen::VectorXcd::Zero(n);
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(workingDynamicStiffness(omega, order));
  Eigen::VectorXcd q = lu.solve(forcing->at(omega));
  if (!q.allFinite())
    throw std::runtime_error("harmonic response: the dynamic stiffness is singular at " +
                             std::to_string(omega) + " rad/s (an undamped resonance?)");
  return q;
}

Eigen::VectorXcd HarmonicResponseSolver::outputsAt(double omega, int order) const
{
  return m_outputs * solveWorking(omega, order);
}

Eigen::VectorXcd HarmonicResponseSolver::dofAmplitudesAt(double omega, int order) const
{
  const Eigen::VectorXcd q = solveWorking(omega, order);
  if (!reduced())
    return q;
  return m_basis.cast<std::complex<double>>() * q;
}

namespace
{
/// |R d| / |R q| (every DOF when there are no outputs); infinity for a non-finite step.
double relativeChange(const Eigen::MatrixXd& outputs,
                      const Eigen::VectorXcd& q,
                      const Eigen::VectorXcd& d)
{
  if (!d.allFinite() || !q.allFinite())
    return std::numeric_limits<double>::infinity();
  const double reference = outputs.rows() == 0 ? q.norm() : (outputs * q).norm();
  const double change = outputs.rows() == 0 ? d.norm() : (outputs * d).norm();
  if (reference > 0)
    return change / reference;
  return change > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}
} // namespace

HarmonicResponseSolver::CorrectedSolve HarmonicResponseSolver::correctedSolve(double omega,
                                                                              int order,
                                                                              int steps) const
{
  CorrectedSolve result;
  const HarmonicForcing* full = nullptr;
  for (const auto& f : m_fullForcing)
    if (f.order == order)
      full = &f;
  if (!full || !forcingOf(order))
  {
    result.q = Eigen::VectorXcd::Zero(m_full.size());
    return result;
  }
  const Eigen::MatrixXcd phi = m_basis.cast<std::complex<double>>();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> reducedLu(workingDynamicStiffness(omega, order));
  const Eigen::VectorXcd F = full->at(omega);
  result.q = phi * reducedLu.solve(phi.adjoint() * F);
  if (!result.q.allFinite())
    throw std::runtime_error("harmonic response: the dynamic stiffness is singular at " +
                             std::to_string(omega) + " rad/s (an undamped resonance?)");
  const Eigen::MatrixXcd Z = dynamicStiffness(m_full, omega, order);
  for (int k = 0; k < steps; ++k)
  {
    const Eigen::VectorXcd r = F - Z * result.q;
    Eigen::VectorXcd d(r.size());
    d.real() = m_staticFlexibility.solve(Eigen::VectorXd(r.real()));
    d.imag() = m_staticFlexibility.solve(Eigen::VectorXd(r.imag()));
    d += phi * reducedLu.solve(phi.adjoint() * (r - Z * d));
    result.estimate = relativeChange(m_fullOutputs, result.q, d);
    if (!std::isfinite(result.estimate))
      break;
    if (k + 1 < steps)
      result.q += d; // the last step only measures
  }
  return result;
}

double HarmonicResponseSolver::truncationErrorAt(double omega, int order) const
{
  if (!reduced())
    return 0.0;
  return correctedSolve(omega, order, 1).estimate;
}

Eigen::VectorXcd HarmonicResponseSolver::correctedOutputsAt(double omega,
                                                            int order,
                                                            double* estimate) const
{
  if (!reduced())
  {
    if (estimate)
      *estimate = 0.0;
    return outputsAt(omega, order);
  }
  const CorrectedSolve c = correctedSolve(omega, order, 2);
  if (estimate)
    *estimate = c.estimate;
  return m_fullOutputs.cast<std::complex<double>>() * c.q;
}

} // namespace rotortwin::sim
