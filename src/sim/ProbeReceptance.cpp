#include "sim/ProbeReceptance.h"

#include "sim/HarmonicLoad.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotortwin::sim
{

namespace
{
void checkConditioning(const Eigen::PartialPivLU<Eigen::MatrixXcd>& lu, double omega, int order)
{
  const auto& u = lu.matrixLU();
  double maxDiag = 0.0, minDiag = 1e300;
  for (Eigen::Index k = 0; k < u.rows(); ++k)
  {
    maxDiag = std::max(maxDiag, std::abs(u(k, k)));
    minDiag = std::min(minDiag, std::abs(u(k, k)));
  }
  if (!(minDiag > 1e-14 * maxDiag))
    throw std::runtime_error("dynamic stiffness is singular at " + std::to_string(omega) +
                             " rad/s, order " + std::to_string(order) +
                             " (an undamped resonance, or a rigid-body mode without bearings)");
}
} // namespace

Eigen::MatrixXcd probeReceptance(const SystemMatrices& matrices,
                                 const Eigen::MatrixXd& probeRows,
                                 double omega,
                                 int order)
{
  const Eigen::MatrixXcd zt = dynamicStiffness(matrices, omega, order).transpose();
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(zt);
  checkConditioning(lu, omega, order);
  // Z^T X = Cp^T  =>  X^T = Cp Z^-1.
  const Eigen::MatrixXcd x = lu.solve(probeRows.transpose().cast<std::complex<double>>());
  return x.transpose();
}

Eigen::VectorXcd solveHarmonic(const SystemMatrices& matrices,
                               const Eigen::VectorXcd& load,
                               double omega,
                               int order)
{
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(dynamicStiffness(matrices, omega, order));
  checkConditioning(lu, omega, order);
  return lu.solve(load);
}

Eigen::MatrixXd allProbeRows(const RotorAssembler& assembler)
{
  const auto& probes = assembler.rotor().probes;
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(probes.size()),
                       static_cast<Eigen::Index>(assembler.layout().size()));
  for (std::size_t p = 0; p < probes.size(); ++p)
    rows.row(static_cast<Eigen::Index>(p)) = assembler.probeRow(probes[p]);
  return rows;
}

Eigen::VectorXcd unbalanceProbePhasors(const RotorAssembler& assembler, double speedRpm)
{
  const auto n = static_cast<Eigen::Index>(assembler.layout().size());
  const Eigen::MatrixXd rows = allProbeRows(assembler);
  const auto loads = unbalanceLoads(assembler.rotor());
  if (loads.empty())
    return Eigen::VectorXcd::Zero(rows.rows());
  const auto forcing =
    assembleForcing(loads, n, [&](double z, Dof d) { return assembler.dofAt(z, d); });
  const double omega = radPerSFromRpm(speedRpm);
  for (const HarmonicForcing& f : forcing)
    if (f.order == 1)
      return rows.cast<std::complex<double>>() *
             solveHarmonic(assembler.at(speedRpm), f.at(omega), omega, 1);
  return Eigen::VectorXcd::Zero(rows.rows());
}

} // namespace rotortwin::sim
