#include "sim/ModalAnalysis.h"
#include "core/Conventions.h"
#include "sim/SparseFullModel.h"

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

namespace
{

double rpmToRadPerS(double rpm)
{
  return radPerSFromRpm(rpm);
}

struct Candidate
{
  Eigen::Index index;
  std::complex<double> lambda;
  bool overdamped;
};

void addStamps(SystemMatrices& m, const std::vector<BearingStamp>& bearings)
{
  for (const auto& s : bearings)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
      {
        const auto r = static_cast<Eigen::Index>(s.dofs[static_cast<std::size_t>(i)]);
        const auto c = static_cast<Eigen::Index>(s.dofs[static_cast<std::size_t>(j)]);
        m.K(r, c) += s.K(i, j);
        m.C(r, c) += s.C(i, j);
      }
}
} // namespace

std::string toString(Whirl whirl)
{
  switch (whirl)
  {
    case Whirl::Forward:
      return "forward";
    case Whirl::Backward:
      return "backward";
    case Whirl::Planar:
      return "planar";
    case Whirl::Torsional:
      return "torsional";
  }
  return "planar";
}

double modalAssuranceCriterion(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b)
{
  const double aa = a.squaredNorm(), bb = b.squaredNorm();
  if (aa <= 0 || bb <= 0)
    return 0.0;
  return std::norm(a.dot(b)) / (aa * bb);
}

ModalAnalysis::ModalAnalysis(const RotorAssembler& assembler,
                             ModalSolver solver,
                             ModalBasisOptions basisOptions)
  : m_assembler(assembler)
  , m_solver(solver)
{
  // The reduced basis carries no circulatory term: rotating damping is solved on the full model.
  if (assembler.hasRotatingDamping())
    m_solver = ModalSolver::Full;
  if (m_solver == ModalSolver::Reduced)
  {
    m_basis = std::make_unique<ModalBasis>(assembler, basisOptions);
    // Whirl index numerator -2 Im(u_x^H u_y) = -2 Im(v^H X^T Y v) with u = Phi v; only the
    // skew part of X^T Y contributes to the imaginary part.
    const Eigen::MatrixXd P = m_basis->xRows().transpose() * m_basis->yRows();
    m_whirlSkew = 0.5 * (P - P.transpose());
    m_whirlNorm = m_basis->xRows().transpose() * m_basis->xRows() +
                  m_basis->yRows().transpose() * m_basis->yRows();
  }
}

ModalAnalysis::~ModalAnalysis() = default;

std::vector<ComplexMode> ModalAnalysis::modesAt(double speedRpm,
                                                std::size_t count,
                                                bool withShapes) const
{
  return modesWith(speedRpm, m_assembler.bearingStamps(speedRpm), count, withShapes);
}

std::vector<ComplexMode> ModalAnalysis::modesWith(double speedRpm,
                                                  const std::vector<BearingStamp>& bearings,
                                                  std::size_t count,
                                                  bool withShapes) const
{
  if (!std::isfinite(speedRpm))
    throw std::invalid_argument("modal analysis: speed is not finite");
  const double omega = rpmToRadPerS(speedRpm);
  const auto& layout = m_assembler.layout();

  // z' = A z, A = [0 I; -M^-1 K, -M^-1 (C + Omega G)] (reduced: M = I).
  Eigen::MatrixXd A;
  Eigen::Index n = 0;
  SystemMatrices full;
  bool inverted = false;
  double shift = 0.0; ///< eigenvalues of the inverted form are 1 / (lambda - shift)
  if (m_solver == ModalSolver::Reduced)
  {
    const SystemMatrices r = m_basis->reducedWith(bearings);
    n = r.K.rows();
    A.setZero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -r.K;
    A.bottomRightCorner(n, n) = -(r.C + omega * r.G);
  }
  else
  {
    full = m_assembler.speedIndependent();
    addStamps(full, bearings);
    if (m_assembler.hasRotatingDamping())
      full.K += omega * m_assembler.circulatoryPerRadPerS();
    n = full.M.rows();
    const Eigen::LLT<Eigen::MatrixXd> llt(full.M);
    if (llt.info() != Eigen::Success)
      throw std::runtime_error("modal analysis: the mass matrix is not positive definite");
    // A rotor FE model spans many decades of frequency (tiny rotary inertias of short
    // elements), so A itself is badly scaled and the low eigenvalues lose accuracy. Solve the
    // inverse A^-1 = [-K^-1 D, -K^-1 M; I, 0] (D = C + Omega G) instead: its largest eigenvalues
    // 1/lambda are the modes of interest, accurate relative to themselves. When K is singular
    // (free torsion, a rotor without lateral supports), shift first: with lambda = mu + s the
    // problem becomes mu^2 M + mu (D + 2 s M) + (K + s D + s^2 M) = 0, and for real s > 0
    // K + s D + s^2 M is regular (x^T (K + s C + s^2 M) x > 0; the skew Omega G adds nothing to
    // the quadratic form). Rigid-body modes then come out at lambda = 0 and are dropped below.
    // The direct form is the last resort (0.6 % errors on a free-free torsion model).
    const Eigen::MatrixXd D = full.C + omega * full.G;
    for (const double shiftHz : { 0.0, 10.0, 100.0 })
    {
      const double sh = kTwoPi * shiftHz;
      const Eigen::MatrixXd Ks = full.K + sh * D + sh * sh * full.M;
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Ks);
      if (!(lu.rcond() > 1e-13))
        continue;
      inverted = true;
      shift = sh;
      A.setZero(2 * n, 2 * n);
      A.topLeftCorner(n, n) = -lu.solve(D + 2.0 * sh * full.M);
      A.topRightCorner(n, n) = -lu.solve(full.M);
      A.bottomLeftCorner(n, n).setIdentity();
      break;
    }
    if (!inverted)
    {
      A.setZero(2 * n, 2 * n);
      A.topRightCorner(n, n).setIdentity();
      A.bottomLeftCorner(n, n) = -llt.solve(full.K);
      A.bottomRightCorner(n, n) = -llt.solve(D);
    }
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("modal analysis: the eigenvalue solver did not converge");
  Eigen::VectorXcd values = es.eigenvalues();
  if (inverted)
    values = (values.cwiseInverse().array() + shift).matrix().eval();

  std::vector<Candidate> oscillatory, overdamped;
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    const std::complex<double> l = values(i);
    const double mag = std::abs(l);
    if (!(mag >= 1e-6) || !std::isfinite(mag))
      continue; // rigid-body motion
    if (l.imag() > 1e-9 * mag)
      oscillatory.push_back({ i, l, false });
    else if (std::abs(l.imag()) <= 1e-9 * mag)
      overdamped.push_back({ i, l, true });
  }
  std::sort(oscillatory.begin(),
            oscillatory.end(),
            [](const Candidate& a, const Candidate& b)
            { return a.lambda.imag() < b.lambda.imag(); });
  std::sort(overdamped.begin(),
            overdamped.end(),
            [](const Candidate& a, const Candidate& b)
            { return std::abs(a.lambda) < std::abs(b.lambda); });
  if (count > 0 && oscillatory.size() > count)
    oscillatory.resize(count);
  const double limit = oscillatory.empty() || count == 0 ? std::numeric_limits<double>::infinity()
                                                         : std::abs(oscillatory.back().lambda);
  std::vector<Candidate> chosen = oscillatory;
  for (const auto& c : overdamped)
    if (std::abs(c.lambda) <= limit)
      chosen.push_back(c);

  Eigen::MatrixXcd vectors = es.eigenvectors();
  Eigen::MatrixXd lateralM;
  if (m_solver == ModalSolver::Full && layout.torsion)
  {
    lateralM = Eigen::MatrixXd::Zero(n, n);
    for (const auto i : m_assembler.lateralDofs())
      for (const auto j : m_assembler.lateralDofs())
        lateralM(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          full.M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }

  std::vector<ComplexMode> modes;
  modes.reserve(chosen.size());
  for (const auto& c : chosen)
  {
    ComplexMode m;
    m.eigenvalue = c.lambda;
    const double wn = std::abs(c.lambda);
    m.naturalFrequencyHz = wn / kTwoPi;
    m.dampedFrequencyHz = c.overdamped ? 0.0 : c.lambda.imag() / kTwoPi;
    m.dampingRatio = -c.lambda.real() / wn;
    m.overdamped = c.overdamped;
    m.logDecrement = c.overdamped || std::abs(m.dampingRatio) >= 1.0
                       ? std::numeric_limits<double>::infinity()
                       : kTwoPi * m.dampingRatio / std::sqrt(1.0 - m.dampingRatio * m.dampingRatio);
    const Eigen::VectorXcd v = vectors.col(c.index).head(n);

    double numerator = 0.0, denominator = 0.0, lateralFraction = 1.0;
    Eigen::VectorXcd u;
    if (m_solver == ModalSolver::Reduced)
    {
      numerator = -2.0 * (v.dot(m_whirlSkew * v)).imag();
      denominator = (v.dot(m_whirlNorm * v)).real();
      if (layout.torsion)
        lateralFraction = (v.dot(m_basis->lateralMass() * v)).real() / v.squaredNorm();
      if (withShapes)
        u = m_basis->vectors() * v;
    }
    else
    {
      u = v;
      for (std::size_t node = 0; node < layout.nodeCount; ++node)
      {
        const auto ux = u(static_cast<Eigen::Index>(layout.index(node, Dof::X)));
        const auto uy = u(static_cast<Eigen::Index>(layout.index(node, Dof::Y)));
        numerator += -2.0 * (std::conj(ux) * uy).imag();
        denominator += std::norm(ux) + std::norm(uy);
      }
      if (layout.torsion)
        lateralFraction = (u.dot(lateralM * u)).real() / (u.dot(full.M * u)).real();
    }
    m.whirlIndex = denominator > 0 ? numerator / denominator : 0.0;
    if (lateralFraction < 0.5)
      m.whirl = Whirl::Torsional;
    else if (m.whirlIndex > 1e-3)
      m.whirl = Whirl::Forward;
    else if (m.whirlIndex < -1e-3)
      m.whirl = Whirl::Backward;
    else
      m.whirl = Whirl::Planar;

    if (withShapes)
    {
      // Normalise: the largest lateral translation (torsional modes: phiZ) becomes 1 + 0i.
      Eigen::Index best = 0;
      double bestMag = -1.0;
      for (std::size_t node = 0; node < layout.nodeCount; ++node)
      {
        const Dof dofs[2] = { Dof::X, Dof::Y };
        for (const Dof d : dofs)
        {
          const auto i = static_cast<Eigen::Index>(
            layout.index(node, m.whirl == Whirl::Torsional ? Dof::PhiZ : d));
          if (std::abs(u(i)) > bestMag)
          {
            bestMag = std::abs(u(i));
            best = i;
          }
        }
      }
      if (bestMag > 0)
        u /= u(best);
      m.shape = std::move(u);
    }
    m.coordinates = m_solver == ModalSolver::Reduced ? v : (withShapes ? m.shape : v);
    modes.push_back(std::move(m));
  }
  return modes;
}

SparseFullModel::SparseFullModel(const RotorAssembler& assembler)
  : m_assembler(assembler)
  , m_base(SparseSystem::fromDense(assembler.speedIndependent()))
{
  if (assembler.hasRotatingDamping())
    m_circulatory = assembler.circulatoryPerRadPerS().sparseView();
}

SparseSystem SparseFullModel::at(double speedRpm, const std::vector<BearingStamp>& bearings) const
{
  const auto n = m_base.K.rows();
  std::vector<Eigen::Triplet<double>> k, c;
  for (const auto& s : bearings)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
      {
        const auto r = static_cast<int>(s.dofs[static_cast<std::size_t>(i)]);
        const auto col = static_cast<int>(s.dofs[static_cast<std::size_t>(j)]);
        if (s.K(i, j) != 0.0)
          k.emplace_back(r, col, s.K(i, j));
        if (s.C(i, j) != 0.0)
          c.emplace_back(r, col, s.C(i, j));
      }
  SparseMatrixD dk(n, n), dc(n, n);
  dk.setFromTriplets(k.begin(), k.end());
  dc.setFromTriplets(c.begin(), c.end());
  SparseSystem out{
    m_base.M, SparseMatrixD(m_base.C + dc), m_base.G, SparseMatrixD(m_base.K + dk)
  };
  if (m_circulatory.size() != 0)
    out.K = SparseMatrixD(out.K + rpmToRadPerS(speedRpm) * m_circulatory);
  return out;
}

ComplexMode refineWithFullModel(const RotorAssembler& assembler,
                                double speedRpm,
                                const std::vector<BearingStamp>& bearings,
                                const ComplexMode& approximate)
{
  return refineWithFullModel(SparseFullModel(assembler), speedRpm, bearings, approximate);
}

ComplexMode refineWithFullModel(const SparseFullModel& model,
                                double speedRpm,
                                const std::vector<BearingStamp>& bearings,
                                const ComplexMode& approximate)
{
  const RotorAssembler& assembler = model.assembler();
  if (approximate.shape.size() != static_cast<Eigen::Index>(assembler.layout().size()))
    throw std::invalid_argument("refineWithFullModel: the approximate mode has no shape");
  const SparseSystem m = model.at(speedRpm, bearings);
  const double omega = rpmToRadPerS(speedRpm);
  // The finite-element matrices are banded (node-major DOFs, each element couples two nodes,
  // a bearing one node): Q is solved by a sparse LU, its pattern analysed once.
  using SparseComplex = Eigen::SparseMatrix<std::complex<double>>;
  const SparseComplex D = SparseMatrixD(m.C + omega * m.G).cast<std::complex<double>>();
  const SparseComplex M = m.M.cast<std::complex<double>>();
  const SparseComplex K = m.K.cast<std::complex<double>>();
  Eigen::SparseLU<SparseComplex, Eigen::COLAMDOrdering<int>> lu;
  bool analysed = false;
  std::complex<double> lambda = approximate.eigenvalue;
  const Eigen::VectorXcd w = approximate.shape / approximate.shape.squaredNorm();
  Eigen::VectorXcd u = approximate.shape / w.dot(approximate.shape);
  // Newton's steps shrink quadratically until they reach the rounding level of the LU solve,
  // about cond(Q) eps: 1e-12 |lambda| for a lightly damped rotor, but 1e-11 with stiff, damped
  // bearings (5e6 N/m, 1250 N s/m), where the steps then wander at that level. A relative step
  // of 1e-10 is far below what 0.01 rpm needs (about 1e-7 at 1700 rpm) and above that level.
  // On an ill-conditioned model (a 10 um element, supports 1e9 x stiffer than the shaft, soft
  // undamped bearings) the rounding level is higher and the steps wander above 1e-10: the
  // iterate with the smallest step is then kept when that step is below 1e-7, still well below
  // what 0.01 rpm needs.
  bool converged = false;
  double lastStep = std::numeric_limits<double>::infinity();
  double bestStep = lastStep;
  std::complex<double> bestLambda = lambda;
  Eigen::VectorXcd bestU = u;
  for (int k = 0; k < 30 && !converged; ++k)
  {
    SparseComplex Q = lambda * lambda * M + lambda * D + K;
    Q.makeCompressed();
    if (!analysed)
      lu.analyzePattern(Q);
    analysed = true;
    lu.factorize(Q);
    if (lu.info() != Eigen::Success)
      throw std::runtime_error("refineWithFullModel: the dynamic stiffness is singular at " +
                               std::to_string(speedRpm) + " rpm");
    const Eigen::VectorXcd rhs = (2.0 * lambda * M + D) * u;
    const Eigen::VectorXcd x = lu.solve(rhs);
    const std::complex<double> wx = w.dot(x);
    const std::complex<double> step = w.dot(u) / wx;
    lambda -= step;
    u = x / wx;
    lastStep = std::abs(step) / std::abs(lambda);
    converged = lastStep < 1e-10;
    if (lastStep < bestStep && std::isfinite(lambda.real()) && std::isfinite(lambda.imag()))
    {
      bestStep = lastStep;
      bestLambda = lambda;
      bestU = u;
    }
  }
  if (!converged && bestStep < 1e-7)
  {
    converged = true;
    lambda = bestLambda;
    u = bestU;
  }
  if (!converged || !std::isfinite(lambda.real()) || !std::isfinite(lambda.imag()))
    throw std::runtime_error("refineWithFullModel: inverse iteration did not converge at " +
                             std::to_string(speedRpm) + " rpm (last relative step " +
                             std::to_string(lastStep) + ")");

  ComplexMode r;
  r.eigenvalue = lambda;
  const double wn = std::abs(lambda);
  r.naturalFrequencyHz = wn / kTwoPi;
  r.dampedFrequencyHz = std::abs(lambda.imag()) / kTwoPi;
  r.dampingRatio = -lambda.real() / wn;
  r.logDecrement = std::abs(r.dampingRatio) >= 1.0
                     ? std::numeric_limits<double>::infinity()
                     : kTwoPi * r.dampingRatio / std::sqrt(1.0 - r.dampingRatio * r.dampingRatio);
  if (lambda.imag() < 0)
    u = u.conjugate().eval();
  const auto& layout = assembler.layout();
  double numerator = 0.0, denominator = 0.0;
  Eigen::Index best = 0;
  for (std::size_t node = 0; node < layout.nodeCount; ++node)
  {
    const auto ix = static_cast<Eigen::Index>(layout.index(node, Dof::X));
    const auto iy = static_cast<Eigen::Index>(layout.index(node, Dof::Y));
    numerator += -2.0 * (std::conj(u(ix)) * u(iy)).imag();
    denominator += std::norm(u(ix)) + std::norm(u(iy));
    if (std::abs(u(ix)) > std::abs(u(best)))
      best = ix;
    if (std::abs(u(iy)) > std::abs(u(best)))
      best = iy;
  }
  r.whirlIndex = denominator > 0 ? numerator / denominator : 0.0;
  r.whirl = approximate.whirl == Whirl::Torsional ? Whirl::Torsional
            : r.whirlIndex > 1e-3                 ? Whirl::Forward
            : r.whirlIndex < -1e-3                ? Whirl::Backward
                                                  : Whirl::Planar;
  if (std::abs(u(best)) > 0)
    u /= u(best);
  r.shape = u;
  r.coordinates = u;
  return r;
}

} // namespace rotortwin::sim
