#include "sim/SparseHarmonicSolver.h"

#include "sim/DynamicStiffness.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotortwin::sim
{

namespace
{
SparseMatrixD sparseOf(const Eigen::MatrixXd& dense)
{
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index c = 0; c < dense.cols(); ++c)
    for (Eigen::Index r = 0; r < dense.rows(); ++r)
      if (dense(r, c) != 0.0)
        t.emplace_back(r, c, dense(r, c));
  SparseMatrixD s(dense.rows(), dense.cols());
  s.setFromTriplets(t.begin(), t.end());
  return s;
}
} // namespace

SparseSystem SparseSystem::fromDense(const SystemMatrices& m)
{
  const Eigen::Index n = m.K.rows();
  if (m.K.cols() != n || m.M.rows() != n || m.M.cols() != n || m.C.rows() != n || m.C.cols() != n ||
      m.G.rows() != n || m.G.cols() != n)
    throw std::invalid_argument("system matrices must be square and of one size");
  return { sparseOf(m.M), sparseOf(m.C), sparseOf(m.G), sparseOf(m.K) };
}

SparseMatrixC SparseSystem::dynamicStiffness(double omega, int order) const
{
  SparseMatrixC z;
  formDynamicStiffness(M, C, G, K, omega, order, z);
  return z;
}

struct SparseHarmonicFactorization::Impl
{
  SparseMatrixC a; ///< the factorized matrix (Z or Z^T), for the residual check
  Eigen::SparseLU<SparseMatrixC, Eigen::COLAMDOrdering<int>> lu;
};

SparseHarmonicFactorization::SparseHarmonicFactorization(const SparseMatrixC& z, bool transposed)
  : m_impl(std::make_unique<Impl>())
{
  if (z.rows() != z.cols() || z.rows() == 0)
    throw std::invalid_argument("dynamic stiffness must be square and non-empty");
  m_impl->a = transposed ? SparseMatrixC(z.transpose()) : z;
  m_impl->a.makeCompressed();
  m_impl->lu.compute(m_impl->a);
  if (m_impl->lu.info() != Eigen::Success)
    throw std::runtime_error("dynamic stiffness is singular (" + m_impl->lu.lastErrorMessage() +
                             "): an undamped resonance, or a rigid-body mode without bearings");
  // Condition estimate |Z|_F |Z^-1 v| / |v| with a fixed spread vector v (a lower bound of
  // the 2-norm condition within a factor sqrt(N)): refuse what the dense path refuses (pivot
  // ratio below 1e-14, ProbeReceptance.cpp), an exactly or numerically singular Z.
  const Eigen::Index n = m_impl->a.rows();
  Eigen::VectorXcd v(n);
  for (Eigen::Index k = 0; k < n; ++k)
    v(k) = std::complex<double>(std::cos(1.3 * static_cast<double>(k)),
                                std::sin(0.7 * static_cast<double>(k)));
  const Eigen::VectorXcd y = m_impl->lu.solve(v);
  const double estimate = m_impl->a.norm() * y.norm() / v.norm();
  if (!(estimate < 1e14))
  {
    char buf[200];
    std::snprintf(buf,
                  sizeof buf,
                  "dynamic stiffness is numerically singular (condition estimate %.3g): an "
                  "undamped resonance, or a rigid-body mode without bearings",
                  estimate);
    throw std::runtime_error(buf);
  }
}

SparseHarmonicFactorization::SparseHarmonicFactorization(const SparseSystem& system,
                                                         double omega,
                                                         int order,
                                                         bool transposed)
  : SparseHarmonicFactorization(system.dynamicStiffness(omega, order), transposed)
{
}

SparseHarmonicFactorization::~SparseHarmonicFactorization() = default;
SparseHarmonicFactorization::SparseHarmonicFactorization(SparseHarmonicFactorization&&) noexcept =
  default;
SparseHarmonicFactorization& SparseHarmonicFactorization::operator=(
  SparseHarmonicFactorization&&) noexcept = default;

Eigen::MatrixXcd SparseHarmonicFactorization::solve(const Eigen::MatrixXcd& b) const
{
  Eigen::MatrixXcd x = m_impl->lu.solve(b);
  // Safety net for a breakdown of the factorization: the backward error |Z x - b| /
  // (|Z| |x| + |b|) of a sound LU is ~1e-15.
  const double scale = m_impl->a.norm() * x.norm() + b.norm();
  if (m_impl->lu.info() != Eigen::Success || !x.allFinite() ||
      (scale > 0.0 && !((m_impl->a * x - b).norm() <= 1e-10 * scale)))
    throw std::runtime_error("harmonic solve failed: dynamic stiffness numerically singular (an "
                             "undamped resonance, or a rigid-body mode without bearings)");
  return x;
}

Eigen::MatrixXcd sparseProbeReceptance(const SparseSystem& system,
                                       const Eigen::MatrixXd& probeRows,
                                       double omega,
                                       int order)
{
  const SparseHarmonicFactorization lu(system, omega, order, true);
  return lu.solve(probeRows.transpose().cast<std::complex<double>>()).transpose();
}

} // namespace rotortwin::sim
