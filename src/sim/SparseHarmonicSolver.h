#pragma once
/// Sparse factorization of the dynamic stiffness for the fault studies.
///
///     Z(n, Omega) = K + i n Omega (C + Omega G) - (n Omega)^2 M      (DynamicStiffness.h)
///
/// The FE matrices of RotorAssembler are banded (node-major DOFs, each shaft element couples two
/// neighbouring nodes, disks and bearings act on one node; the torsional drive adds the motor
/// DOF at the end of q, coupled to one phiZ). A dense LU of Z costs O(N^3) (about 15 ms for the
/// 272-DOF thesis model); a sparse LU of the same matrix costs O(N b^2) with the half bandwidth
/// b = 7, i.e. a fraction of a millisecond, and gives the same solution to round-off (the
/// tests compare both paths).
///
/// SparseSystem holds the sparse copies of M, C, G, K and the fixed sparsity pattern of Z, so
/// that several factorizations that change only values (other speeds, other bearing
/// coefficients, other disk masses) reuse one symbolic analysis.

#include "sim/RotorSystem.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <complex>
#include <memory>

namespace rotortwin::sim
{

using SparseMatrixD = Eigen::SparseMatrix<double>;
using SparseMatrixC = Eigen::SparseMatrix<std::complex<double>>;

/// Sparse M, C, G, K (entries of exactly zero are dropped).
struct SparseSystem
{
  SparseMatrixD M, C, G, K;
  /// From dense matrices (any size, square, all of the same size).
  static SparseSystem fromDense(const SystemMatrices& matrices);
  /// Z(n, Omega) as a sparse complex matrix (order 0: Z = K).
  SparseMatrixC dynamicStiffness(double omegaRadPerS, int order) const;
};

/// One LU of Z (or of Z^T). Throws std::runtime_error when Z is singular (an undamped
/// resonance, a rigid-body mode without bearings) or the factorization fails.
class SparseHarmonicFactorization
{
public:
  /// transposed: factorize Z^T (then solve() gives Z^-T b; used for probe receptance rows).
  SparseHarmonicFactorization(const SparseMatrixC& z, bool transposed = false);
  SparseHarmonicFactorization(const SparseSystem& system,
                              double omegaRadPerS,
                              int order,
                              bool transposed = false);
  ~SparseHarmonicFactorization();
  SparseHarmonicFactorization(SparseHarmonicFactorization&&) noexcept;
  SparseHarmonicFactorization& operator=(SparseHarmonicFactorization&&) noexcept;

  /// Z^-1 b (or Z^-T b when constructed transposed); b may have several columns.
  Eigen::MatrixXcd solve(const Eigen::MatrixXcd& b) const;

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// P = Cp Z^-1 (probes x DOFs) by one sparse LU of Z^T: Z^T X = Cp^T, P = X^T. The same as
/// probeReceptance() (ProbeReceptance.h) to round-off.
Eigen::MatrixXcd sparseProbeReceptance(const SparseSystem& system,
                                       const Eigen::MatrixXd& probeRows,
                                       double omegaRadPerS,
                                       int order);

} // namespace rotortwin::sim
