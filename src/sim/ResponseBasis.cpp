#include "sim/ResponseBasis.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

ResponseBasis ResponseBasis::compute(const ResponseSystem& system,
                                     const ResponseBasisOptions& options)
{
  const Eigen::Index n = system.size();
  const Eigen::MatrixXd& M = system.mass();
  Eigen::MatrixXd K, C;
  system.stiffnessDampingAt(options.referenceOmegaRadPerS, K, C);
  const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
  const double shift = std::pow(2.0 * std::numbers::pi, 2);
  const Eigen::MatrixXd A = Ks + shift * M;

  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, M);
  if (eig.info() != Eigen::Success)
    throw std::invalid_argument("ResponseBasis: mass matrix is not positive definite");

  ResponseBasis basis;
  basis.m_allFrequencies.resize(n);
  for (Eigen::Index i = 0; i < n; ++i)
    basis.m_allFrequencies[i] = std::sqrt(std::max(0.0, eig.eigenvalues()[i] - shift));

  Eigen::Index keep = 0;
  if (options.modeCount > 0)
    keep = std::min<Eigen::Index>(options.modeCount, n);
  else
  {
    while (keep < n && basis.m_allFrequencies[keep] < options.cutoffRadPerS)
      ++keep;
    keep = std::min<Eigen::Index>(n, std::max<Eigen::Index>(keep, options.minModeCount));
  }
  if (keep == 0)
    throw std::invalid_argument("ResponseBasis: no mode selected (mode count 0 and no mode "
                                "below the cut-off frequency)");

  std::vector<Eigen::VectorXd> columns;
  for (Eigen::Index i = 0; i < keep; ++i)
    columns.push_back(eig.eigenvectors().col(i)); // already M-normalised by Eigen
  basis.m_modeCount = static_cast<int>(keep);
  basis.m_frequencies = basis.m_allFrequencies.head(keep);

  const bool coupling =
    options.couplingCorrections &&
    (system.gyroscopic().cwiseAbs().maxCoeff() > 0.0 || C.cwiseAbs().maxCoeff() > 0.0);
  if ((!options.correctionLoads.empty() || coupling) && keep < n)
  {
    // The static solution with the full (possibly non-symmetric) K lies in the span, so the
    // Galerkin solve is exact for a static load; a singular K falls back to the shifted one.
    Eigen::FullPivLU<Eigen::MatrixXd> stiff(K);
    const bool invertible = stiff.isInvertible() && stiff.rcond() > 1e-13;
    Eigen::LDLT<Eigen::MatrixXd> shifted(A);
    const double stiffLimit = 1e6 * std::max(1.0, std::pow(basis.m_frequencies.maxCoeff(), 2));
    // Adds the M-orthonormalised static response to f; false when the basis is full.
    auto addCorrection = [&](const Eigen::VectorXd& f)
    {
      if (f.size() != n)
        throw std::invalid_argument("ResponseBasis: correction load has the wrong size");
      if (f.norm() == 0.0)
        return true;
      Eigen::VectorXd x =
        invertible ? Eigen::VectorXd(stiff.solve(f)) : Eigen::VectorXd(shifted.solve(f));
      const double reference = std::sqrt(std::abs(x.dot(M * x)));
      // Two passes of modified Gram-Schmidt in the M inner product.
      for (int pass = 0; pass < 2; ++pass)
        for (const auto& c : columns)
          x -= c.dot(M * x) * c;
      const double norm = std::sqrt(std::abs(x.dot(M * x)));
      if (!(norm > 1e-8 * reference))
        return true; // the load is already represented by the basis
      x /= norm;
      // A correction far stiffer than the kept modes (a load on a nearly rigid support) adds
      // nothing below them but a needlessly stiff eigenvalue: skip it.
      if (x.dot(K * x) > stiffLimit)
        return true;
      columns.push_back(x);
      return static_cast<Eigen::Index>(columns.size()) < n;
    };
    bool room = true;
    for (const Eigen::VectorXd& f : options.correctionLoads)
      if (!(room = addCorrection(f)))
        break;
    if (coupling)
    {
      const bool damped = C.cwiseAbs().maxCoeff() > 0.0;
      for (Eigen::Index i = 0; i < keep && room; ++i)
      {
        const Eigen::VectorXd mode = eig.eigenvectors().col(i);
        room = addCorrection(system.gyroscopic() * mode);
        if (room && damped)
          room = addCorrection(C * mode);
      }
    }
  }
  basis.m_vectors.resize(n, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j)
    basis.m_vectors.col(static_cast<Eigen::Index>(j)) = columns[j];
  return basis;
}

} // namespace rotortwin::sim
