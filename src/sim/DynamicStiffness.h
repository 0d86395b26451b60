#pragma once
/// The dynamic stiffness of the linear rotor model, the one place its formula is written.
///
/// For M q'' + (C(Omega) + Omega G) q' + K(Omega) q = Re(F e^{i n Omega t}) (signs and DOF order
/// of RotorSystem.h, phasors of HarmonicLoad.h) the steady state is q(t) = Re(Q e^{i n Omega t})
/// with Z Q = F and
///
///     Z(n, Omega) = K(Omega) + i n Omega (C(Omega) + Omega G) - (n Omega)^2 M.
///
/// The gyroscopic term goes with the spin speed Omega, inertia and damping with the excitation
/// frequency n Omega. Order 0 is the static case, Z = K. The same template forms Z for dense and
/// sparse matrices, full or reduced (projected) models: the harmonic solvers (HarmonicResponse.h,
/// ProbeReceptance.h, SparseHarmonicSolver.h), the live model (LiveResponseModel.h) and the
/// run-up fit's reduced model (updating/RunUpFit.h) all call it with the matrices of their model
/// at that speed.

#include "sim/ResponseSystem.h"
#include "sim/RotorSystem.h"

#include <Eigen/Dense>

#include <complex>

namespace rotortwin::sim
{

/// Z(n, Omega) of matrices M, C, G, K (all square, one size; Eigen dense or sparse, real) into
/// Z (the matching complex type). omegaRadPerS is the spin speed, order n.
template<class RealMatrix, class ComplexMatrix>
void formDynamicStiffness(const RealMatrix& M,
                          const RealMatrix& C,
                          const RealMatrix& G,
                          const RealMatrix& K,
                          double omegaRadPerS,
                          int order,
                          ComplexMatrix& Z)
{
  using Complex = std::complex<double>;
  Z = K.template cast<Complex>();
  if (order == 0)
    return;
  const double w = order * omegaRadPerS;
  const RealMatrix damping = C + omegaRadPerS * G;
  Z += Complex(0.0, w) * damping.template cast<Complex>();
  Z -= (w * w) * M.template cast<Complex>();
}

/// Z(n, Omega) from the matrices of a model at that speed (dense).
inline Eigen::MatrixXcd dynamicStiffness(const SystemMatrices& matrices,
                                         double omegaRadPerS,
                                         int order)
{
  Eigen::MatrixXcd z;
  formDynamicStiffness(matrices.M, matrices.C, matrices.G, matrices.K, omegaRadPerS, order, z);
  return z;
}

/// Z(n, Omega) of a piecewise-linear response system (full or projected) at spin speed
/// omegaRadPerS: its K(Omega) and C(Omega) interpolated there, its circulatory term included.
inline Eigen::MatrixXcd dynamicStiffness(const ResponseSystem& system,
                                         double omegaRadPerS,
                                         int order)
{
  Eigen::MatrixXd K, C;
  system.stiffnessDampingAt(omegaRadPerS, K, C);
  Eigen::MatrixXcd z;
  formDynamicStiffness(system.mass(), C, system.gyroscopic(), K, omegaRadPerS, order, z);
  return z;
}

} // namespace rotortwin::sim
