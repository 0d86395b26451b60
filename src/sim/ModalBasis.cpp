#include "sim/ModalBasis.h"

#include <Eigen/Sparse>

// Spectra is found by the build (find_package(spectra), linked privately by rotortwin_sim).
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rotortwin::sim
{

namespace
{
/// Shift for the (possibly singular: free-free, torsional rigid body) stiffness: the solved
/// pencil is (K_ref - sigma M), sigma = -(2 pi * 1 Hz)^2, positive definite for K_ref >= 0.
constexpr double kShift = -39.47841760435743;

Eigen::SparseMatrix<double> sparse(const Eigen::MatrixXd& A)
{
  return A.sparseView(1.0, 1e-300);
}

/// Lowest `count` eigenpairs of K phi = w^2 M phi (K, M symmetric, M positive definite);
/// vectors M-normalised, values ascending.
bool lowestModes(const Eigen::MatrixXd& K,
                 const Eigen::MatrixXd& M,
                 Eigen::Index count,
                 Eigen::VectorXd& values,
                 Eigen::MatrixXd& vectors)
{
  const Eigen::Index n = K.rows();
  if (n > 60 && count < n / 2)
  {
    const Eigen::SparseMatrix<double> Ks = sparse(K), Ms = sparse(M);
    using OpType = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
    using BOpType = Spectra::SparseSymMatProd<double>;
    OpType op(Ks, Ms);
    BOpType bop(Ms);
    const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * count + 1, 20));
    Spectra::SymGEigsShiftSolver<OpType, BOpType, Spectra::GEigsMode::ShiftInvert> solver(
      op, bop, count, ncv, kShift);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
    if (solver.info() == Spectra::CompInfo::Successful)
    {
      Eigen::VectorXd v = solver.eigenvalues();
      Eigen::MatrixXd x = solver.eigenvectors();
      std::vector<Eigen::Index> order(static_cast<std::size_t>(v.size()));
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](auto a, auto b) { return v(a) < v(b); });
      values.resize(v.size());
      vectors.resize(n, v.size());
      for (std::size_t i = 0; i < order.size(); ++i)
      {
        values(static_cast<Eigen::Index>(i)) = v(order[i]);
        vectors.col(static_cast<Eigen::Index>(i)) = x.col(order[i]);
      }
      return true;
    }
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("ModalBasis: the undamped eigenproblem did not converge "
                             "(is the mass matrix positive definite?)");
  values = es.eigenvalues().head(count);
  vectors = es.eigenvectors().leftCols(count);
  return false;
}
} // namespace

ModalBasis::ModalBasis(const RotorAssembler& assembler, ModalBasisOptions options)
  : m_assembler(assembler)
{
  const SystemMatrices& base = assembler.speedIndependent();
  const Eigen::Index n = base.M.rows();
  Eigen::MatrixXd Kref = base.K;
  const auto stamps = assembler.bearingStamps(options.referenceSpeedRpm);
  std::vector<Eigen::Index> bearingDofs;
  for (const auto& s : stamps)
  {
    const Eigen::Matrix4d ks = 0.5 * (s.K + s.K.transpose());
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        Kref(static_cast<Eigen::Index>(s.dofs[static_cast<std::size_t>(i)]),
             static_cast<Eigen::Index>(s.dofs[static_cast<std::size_t>(j)])) += ks(i, j);
    // Attachment DOFs: those of the four where the bearing has any coefficient at any speed.
    for (int i = 0; i < 4; ++i)
      bearingDofs.push_back(static_cast<Eigen::Index>(s.dofs[static_cast<std::size_t>(i)]));
  }
  const auto& bearings = assembler.rotor().bearings;
  std::vector<Eigen::Index> activeDofs;
  for (std::size_t b = 0; b < bearings.size(); ++b)
  {
    bool active[4] = { false, false, false, false };
    for (const auto& c : bearings[b].coefficients)
    {
      active[0] =
        active[0] || c.kxxNPerM != 0 || c.kxyNPerM != 0 || c.cxxNsPerM != 0 || c.cxyNsPerM != 0;
      active[1] =
        active[1] || c.kyyNPerM != 0 || c.kyxNPerM != 0 || c.cyyNsPerM != 0 || c.cyxNsPerM != 0;
      active[2] = active[2] || c.kRotXNmPerRad != 0 || c.cRotXNmsPerRad != 0;
      active[3] = active[3] || c.kRotYNmPerRad != 0 || c.cRotYNmsPerRad != 0;
    }
    for (int i = 0; i < 4; ++i)
      if (active[i])
        activeDofs.push_back(bearingDofs[4 * b + static_cast<std::size_t>(i)]);
  }

  const Eigen::Index modes =
    std::min<Eigen::Index>(static_cast<Eigen::Index>(options.modeCount), n);
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  m_sparse = lowestModes(Kref, base.M, modes, values, vectors);
  m_modeCount = static_cast<std::size_t>(vectors.cols());
  m_frequencies = values.cwiseMax(0.0).cwiseSqrt();

  std::vector<Eigen::VectorXd> columns;
  for (Eigen::Index i = 0; i < vectors.cols(); ++i)
    columns.emplace_back(vectors.col(i));
  if (options.attachments && !activeDofs.empty())
  {
    Eigen::MatrixXd shifted = Kref - kShift * base.M;
    const Eigen::LLT<Eigen::MatrixXd> llt(shifted);
    if (llt.info() == Eigen::Success)
      for (const Eigen::Index dof : activeDofs)
      {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
        e(dof) = 1.0;
        Eigen::VectorXd x = llt.solve(e);
        const double norm0 = std::sqrt(x.dot(base.M * x));
        // Two passes of M-orthogonal Gram-Schmidt against every column kept so far.
        for (int pass = 0; pass < 2; ++pass)
          for (const auto& c : columns)
            x -= c.dot(base.M * x) * c;
        const double norm = std::sqrt(x.dot(base.M * x));
        if (norm > 1e-8 * norm0)
          columns.emplace_back(x / norm);
      }
  }
  m_phi.resize(n, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t i = 0; i < columns.size(); ++i)
    m_phi.col(static_cast<Eigen::Index>(i)) = columns[i];

  m_Kr0 = m_phi.transpose() * base.K * m_phi;
  m_Cr0 = m_phi.transpose() * base.C * m_phi;
  m_Gr = m_phi.transpose() * base.G * m_phi;
  const auto& layout = assembler.layout();
  const auto nodes = static_cast<Eigen::Index>(layout.nodeCount);
  m_xRows.resize(nodes, m_phi.cols());
  m_yRows.resize(nodes, m_phi.cols());
  for (std::size_t node = 0; node < layout.nodeCount; ++node)
  {
    m_xRows.row(static_cast<Eigen::Index>(node)) =
      m_phi.row(static_cast<Eigen::Index>(layout.index(node, Dof::X)));
    m_yRows.row(static_cast<Eigen::Index>(node)) =
      m_phi.row(static_cast<Eigen::Index>(layout.index(node, Dof::Y)));
  }
  if (layout.torsion)
  {
    Eigen::MatrixXd lateralM = Eigen::MatrixXd::Zero(n, n);
    for (const auto i : assembler.lateralDofs())
      for (const auto j : assembler.lateralDofs())
        lateralM(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          base.M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    m_lateralMass = m_phi.transpose() * lateralM * m_phi;
  }
  else
    m_lateralMass = Eigen::MatrixXd::Identity(m_phi.cols(), m_phi.cols());
}

SystemMatrices ModalBasis::reducedWith(const std::vector<BearingStamp>& bearings) const
{
  SystemMatrices r;
  r.M = Eigen::MatrixXd::Identity(m_phi.cols(), m_phi.cols());
  r.K = m_Kr0;
  r.C = m_Cr0;
  r.G = m_Gr;
  Eigen::Matrix<double, 4, Eigen::Dynamic> rows(4, m_phi.cols());
  for (const auto& s : bearings)
  {
    for (int i = 0; i < 4; ++i)
      rows.row(i) = m_phi.row(static_cast<Eigen::Index>(s.dofs[static_cast<std::size_t>(i)]));
    r.K.noalias() += rows.transpose() * s.K * rows;
    r.C.noalias() += rows.transpose() * s.C * rows;
  }
  return r;
}

SystemMatrices ModalBasis::reducedAt(double speedRpm) const
{
  return reducedWith(m_assembler.bearingStamps(speedRpm));
}

} // namespace rotortwin::sim
