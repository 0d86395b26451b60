#include "sim/faults/FaultForceIdentifier.h"
#include "core/Conventions.h"

#include "sim/ProbeReceptance.h"
#include "sim/SparseHarmonicSolver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>

namespace rotortwin::sim::faults
{

namespace
{

double wrapDeg(double deg)
{
  return wrapDeg360(deg);
}

std::size_t unknownCount(EquivalentLoad load)
{
  switch (load)
  {
    case EquivalentLoad::Unbalance:
      return 1;
    case EquivalentLoad::Force:
      return 2;
    case EquivalentLoad::ForceAndMoment:
      return 4;
  }
  return 1;
}

/// 1 / |b_i| per equation, with a floor of 1e-3 max |b| so that a phasor at the noise floor
/// does not dominate.
Eigen::VectorXd relativeWeights(const Eigen::VectorXcd& b)
{
  const double floor = 1e-3 * std::max(b.cwiseAbs().maxCoeff(), 1e-300);
  return b.cwiseAbs().cwiseMax(floor).cwiseInverse();
}

double relativeResidual(const Eigen::MatrixXcd& a,
                        const Eigen::VectorXcd& x,
                        const Eigen::VectorXcd& b)
{
  return std::sqrt((a * x - b).squaredNorm() / std::max(b.squaredNorm(), 1e-300));
}
} // namespace

std::complex<double> phasorFromAmplitudePhase(double amplitudeM, double phaseLagDeg)
{
  return phasorFromLag(amplitudeM, phaseLagDeg);
}

std::string toString(EquivalentLoad load)
{
  switch (load)
  {
    case EquivalentLoad::Unbalance:
      return "unbalance";
    case EquivalentLoad::Force:
      return "force";
    case EquivalentLoad::ForceAndMoment:
      return "force_and_moment";
  }
  return "unbalance";
}

std::string OrderIdentification::describeBest() const
{
  const CandidateFit& fit = bestFit();
  char buf[512];
  if (load == EquivalentLoad::Unbalance)
  {
    const std::complex<double> u = fit.parameters(0);
    std::snprintf(buf,
                  sizeof buf,
                  "%dx unbalance %.4g g mm at %.1f deg at z = %.4f m (relative residual %.3g)",
                  order,
                  std::abs(u) * 1e6,
                  wrapDeg(std::arg(u) * 180.0 / kPi),
                  fit.positionM,
                  fit.relativeResidual);
    return buf;
  }
  std::string text = std::to_string(order) + "x equivalent load at z = ";
  std::snprintf(buf, sizeof buf, "%.4f m:", fit.positionM);
  text += buf;
  const char* names[] = { "Fx", "Fy", "Mx", "My" };
  const char* units[] = { "N", "N", "N m", "N m" };
  for (Eigen::Index k = 0; k < fit.parameters.size(); ++k)
  {
    std::snprintf(buf,
                  sizeof buf,
                  " %s %.4g %s (phase %.1f deg)",
                  names[k],
                  std::abs(fit.parameters(k)),
                  units[k],
                  wrapDeg(std::arg(fit.parameters(k)) * 180.0 / kPi));
    text += buf;
  }
  std::snprintf(buf, sizeof buf, " (relative residual %.3g)", fit.relativeResidual);
  return text + buf;
}

FaultForceIdentifier::FaultForceIdentifier(const RotorAssembler& healthy,
                                           std::vector<HarmonicMeasurement> data,
                                           ReceptanceSolver solver)
  : m_assembler(healthy)
{
  // Constant bearings: one sparse copy of the matrices serves every speed.
  std::optional<SparseSystem> constantSystem;
  if (solver == ReceptanceSolver::Sparse && !healthy.speedDependent())
    constantSystem = SparseSystem::fromDense(healthy.at(0.0));
  const auto& probes = healthy.rotor().probes;
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(probes.size()),
                       static_cast<Eigen::Index>(healthy.layout().size()));
  for (std::size_t p = 0; p < probes.size(); ++p)
    rows.row(static_cast<Eigen::Index>(p)) = healthy.probeRow(probes[p]);
  bool anyFinite = false;
  for (std::size_t k = 0; k < data.size(); ++k)
  {
    const HarmonicMeasurement& m = data[k];
    if (m.probePhasors.size() != rows.rows())
      throw std::invalid_argument(
        "measurement " + std::to_string(k) + ": " + std::to_string(m.probePhasors.size()) +
        " probe phasors, the model has " + std::to_string(rows.rows()) + " probes");
    if (!(m.speedRpm > 0.0) || !std::isfinite(m.speedRpm))
      throw std::invalid_argument("measurement " + std::to_string(k) +
                                  ": speed_rpm must be positive and finite");
    if (m.order < 1)
      throw std::invalid_argument("measurement " + std::to_string(k) + ": order must be >= 1");
    std::vector<Eigen::Index> used;
    for (Eigen::Index p = 0; p < rows.rows(); ++p)
      if (std::isfinite(m.probePhasors(p).real()) && std::isfinite(m.probePhasors(p).imag()))
        used.push_back(p);
    if (used.empty())
      continue;
    anyFinite = true;
    Eigen::MatrixXd usedRows(static_cast<Eigen::Index>(used.size()), rows.cols());
    Block block;
    block.measured.resize(static_cast<Eigen::Index>(used.size()));
    for (std::size_t i = 0; i < used.size(); ++i)
    {
      usedRows.row(static_cast<Eigen::Index>(i)) = rows.row(used[i]);
      block.measured(static_cast<Eigen::Index>(i)) = m.probePhasors(used[i]);
    }
    block.omega = radPerSFromRpm(m.speedRpm);
    block.order = m.order;
    if (solver == ReceptanceSolver::Dense)
      block.receptance =
        probeReceptance(healthy.at(m.speedRpm), usedRows, block.omega, block.order);
    else
      block.receptance = sparseProbeReceptance(
        constantSystem ? *constantSystem : SparseSystem::fromDense(healthy.at(m.speedRpm)),
        usedRows,
        block.omega,
        block.order);
    m_blocks.push_back(std::move(block));
  }
  if (!anyFinite)
    throw std::invalid_argument("no finite measured phasor to identify a fault from");
}

std::vector<int> FaultForceIdentifier::orders() const
{
  std::set<int> s;
  for (const Block& b : m_blocks)
    s.insert(b.order);
  return { s.begin(), s.end() };
}

std::vector<std::size_t> FaultForceIdentifier::nodesOrAll(
  const std::vector<std::size_t>& nodes) const
{
  if (!nodes.empty())
  {
    for (std::size_t n : nodes)
      if (n >= m_assembler.layout().nodeCount)
        throw std::invalid_argument("candidate node " + std::to_string(n) + " out of range");
    return nodes;
  }
  std::vector<std::size_t> all(m_assembler.layout().nodeCount);
  for (std::size_t n = 0; n < all.size(); ++n)
    all[n] = n;
  return all;
}

void FaultForceIdentifier::system(std::size_t node,
                                  int order,
                                  EquivalentLoad load,
                                  Eigen::MatrixXcd& a,
                                  Eigen::VectorXcd& b) const
{
  const DofLayout& layout = m_assembler.layout();
  const auto cols = static_cast<Eigen::Index>(unknownCount(load));
  Eigen::Index rows = 0;
  for (const Block& blk : m_blocks)
    if (blk.order == order)
      rows += blk.measured.size();
  a.resize(rows, cols);
  b.resize(rows);
  const auto ix = static_cast<Eigen::Index>(layout.index(node, Dof::X));
  const auto iy = static_cast<Eigen::Index>(layout.index(node, Dof::Y));
  const auto itx = static_cast<Eigen::Index>(layout.index(node, Dof::ThetaX));
  const auto ity = static_cast<Eigen::Index>(layout.index(node, Dof::ThetaY));
  const std::complex<double> i(0.0, 1.0);
  Eigen::Index r = 0;
  for (const Block& blk : m_blocks)
  {
    if (blk.order != order)
      continue;
    const Eigen::Index n = blk.measured.size();
    const auto& p = blk.receptance;
    if (load == EquivalentLoad::Unbalance)
    {
      a.block(r, 0, n, 1) = (blk.omega * blk.omega) * (p.col(ix) - i * p.col(iy));
    }
    else
    {
      a.block(r, 0, n, 1) = p.col(ix);
      a.block(r, 1, n, 1) = p.col(iy);
      if (load == EquivalentLoad::ForceAndMoment)
      {
        a.block(r, 2, n, 1) = p.col(itx);
        a.block(r, 3, n, 1) = p.col(ity);
      }
    }
    b.segment(r, n) = blk.measured;
    r += n;
  }
}

OrderIdentification FaultForceIdentifier::leastSquares(
  int order,
  EquivalentLoad load,
  const std::vector<std::size_t>& candidateNodes,
  Weighting weighting) const
{
  OrderIdentification result;
  result.order = order;
  result.load = load;
  result.method = "least-squares";
  double bestResidual = 1e300;
  Eigen::MatrixXcd a;
  Eigen::VectorXcd b;
  for (std::size_t node : nodesOrAll(candidateNodes))
  {
    system(node, order, load, a, b);
    if (b.size() == 0)
      throw std::invalid_argument("no measurement at order " + std::to_string(order));
    if (b.size() < a.cols())
      throw std::invalid_argument("order " + std::to_string(order) + ": " +
                                  std::to_string(b.size()) + " measured phasors for " +
                                  std::to_string(a.cols()) + " unknowns");
    if (weighting == Weighting::Relative)
    {
      const Eigen::VectorXd w = relativeWeights(b);
      a = w.asDiagonal() * a;
      b = w.asDiagonal() * b;
    }
    CandidateFit fit;
    fit.node = node;
    fit.positionM = m_assembler.mesh().nodePositionsM.at(node);
    fit.parameters = a.colPivHouseholderQr().solve(b);
    fit.relativeResidual = relativeResidual(a, fit.parameters, b);
    result.measurementCount = static_cast<std::size_t>(b.size());
    if (fit.relativeResidual < bestResidual)
    {
      bestResidual = fit.relativeResidual;
      result.best = result.candidates.size();
    }
    result.candidates.push_back(std::move(fit));
    ++result.evaluations;
  }
  return result;
}

namespace
{
/// Continued fraction of the incomplete beta function (modified Lentz; Numerical Recipes 6.4).
double betaContinuedFraction(double a, double b, double x)
{
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny)
    d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m)
  {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = 1.0 + aa / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = 1.0 + aa / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps)
      break;
  }
  return h;
}

/// Regularized incomplete beta I_x(a, b).
double regularizedBeta(double a, double b, double x)
{
  if (x <= 0.0)
    return 0.0;
  if (x >= 1.0)
    return 1.0;
  const double lbt =
    std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0))
    return std::exp(lbt) * betaContinuedFraction(a, b, x) / a;
  return 1.0 - std::exp(lbt) * betaContinuedFraction(b, a, 1.0 - x) / b;
}

std::string describeLoad(EquivalentLoad load, int order, double z, const Eigen::VectorXcd& x)
{
  char buf[256];
  if (load == EquivalentLoad::Unbalance)
  {
    std::snprintf(buf,
                  sizeof buf,
                  "%dx unbalance %.4g g mm at %.1f deg at z = %.4f m",
                  order,
                  std::abs(x(0)) * 1e6,
                  wrapDeg(std::arg(x(0)) * 180.0 / kPi),
                  z);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%dx load at z = %.4f m:", order, z);
  std::string text = buf;
  const char* names[] = { "Fx", "Fy", "Mx", "My" };
  const char* units[] = { "N", "N", "N m", "N m" };
  for (Eigen::Index k = 0; k < x.size(); ++k)
  {
    std::snprintf(buf,
                  sizeof buf,
                  " %s %.4g %s (phase %.1f deg)",
                  names[k],
                  std::abs(x(k)),
                  units[k],
                  wrapDeg(std::arg(x(k)) * 180.0 / kPi));
    text += buf;
  }
  return text;
}
} // namespace

double fDistributionUpperTail(double f, double d1, double d2)
{
  if (!(d1 > 0.0) || !(d2 > 0.0))
    throw std::invalid_argument("F distribution needs positive degrees of freedom");
  if (!(f > 0.0))
    return 1.0;
  return regularizedBeta(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * f));
}

std::string TwoFaultIdentification::describe(bool forceTwo) const
{
  char buf[160];
  if (!secondFaultNeeded && !forceTwo)
  {
    std::snprintf(buf,
                  sizeof buf,
                  " (one fault suffices: F = %.3g, p = %.3g >= %.3g / %zu pairs)",
                  fStatistic,
                  pValue,
                  alpha,
                  pairsTried);
    return single.describeBest() + buf;
  }
  std::snprintf(buf,
                sizeof buf,
                " (two faults: relative residual %.3g vs %.3g for one, F = %.3g, p = %.3g)",
                bestPair.relativeResidual,
                single.bestFit().relativeResidual,
                fStatistic,
                pValue);
  return describeLoad(load, order, bestPair.positionAM, bestPair.parametersA) + "; " +
         describeLoad(load, order, bestPair.positionBM, bestPair.parametersB) + buf;
}

TwoFaultIdentification FaultForceIdentifier::twoFaults(
  int order,
  EquivalentLoad load,
  double alpha,
  const std::vector<std::size_t>& candidateNodes,
  Weighting weighting) const
{
  TwoFaultIdentification out;
  out.order = order;
  out.load = load;
  out.alpha = alpha;
  out.weighting = weighting;
  const std::vector<std::size_t> nodes = nodesOrAll(candidateNodes);
  out.single = leastSquares(order, load, nodes, weighting);
  const auto u = static_cast<Eigen::Index>(unknownCount(load));
  const auto m = static_cast<Eigen::Index>(out.single.measurementCount);
  out.dof1 = static_cast<int>(2 * u);
  out.dof2 = static_cast<int>(2 * m - 4 * u);
  if (out.dof2 < 1 || nodes.size() < 2)
    throw std::invalid_argument("order " + std::to_string(order) + ": " + std::to_string(m) +
                                " measured phasors are too few to identify two faults with " +
                                std::to_string(u) + " unknowns each");
  // Every node's columns side by side (m x N u), its Gram matrix and A^H b: one set for all
  // pairs.
  const auto nn = static_cast<Eigen::Index>(nodes.size());
  Eigen::MatrixXcd all(m, nn * u);
  Eigen::MatrixXcd a;
  Eigen::VectorXcd b;
  for (Eigen::Index j = 0; j < nn; ++j)
  {
    system(nodes[static_cast<std::size_t>(j)], order, load, a, b);
    all.middleCols(j * u, u) = a;
  }
  if (weighting == Weighting::Relative)
  {
    const Eigen::VectorXd w = relativeWeights(b);
    all = w.asDiagonal() * all;
    b = w.asDiagonal() * b;
  }
  const Eigen::MatrixXcd gram = all.adjoint() * all;
  const Eigen::VectorXcd h = all.adjoint() * b;
  const double bb = b.squaredNorm();
  double bestS2 = 1e300;
  Eigen::Index bestJ = 0, bestK = 1;
  Eigen::MatrixXcd g2(2 * u, 2 * u);
  Eigen::VectorXcd h2(2 * u);
  for (Eigen::Index j = 0; j < nn; ++j)
    for (Eigen::Index k = j + 1; k < nn; ++k)
    {
      g2.topLeftCorner(u, u) = gram.block(j * u, j * u, u, u);
      g2.topRightCorner(u, u) = gram.block(j * u, k * u, u, u);
      g2.bottomLeftCorner(u, u) = gram.block(k * u, j * u, u, u);
      g2.bottomRightCorner(u, u) = gram.block(k * u, k * u, u, u);
      h2.head(u) = h.segment(j * u, u);
      h2.tail(u) = h.segment(k * u, u);
      const Eigen::LDLT<Eigen::MatrixXcd> ldlt(g2);
      if (ldlt.info() != Eigen::Success)
        continue;
      const Eigen::VectorXcd x = ldlt.solve(h2);
      const double s2 = bb - x.dot(h2).real(); // x^H h2
      ++out.pairsTried;
      if (s2 < bestS2)
      {
        bestS2 = s2;
        bestJ = j;
        bestK = k;
      }
    }
  // The winning pair once more by QR on its own columns (no squared condition number).
  Eigen::MatrixXcd a2(m, 2 * u);
  a2.leftCols(u) = all.middleCols(bestJ * u, u);
  a2.rightCols(u) = all.middleCols(bestK * u, u);
  const Eigen::VectorXcd x = a2.colPivHouseholderQr().solve(b);
  PairFit& pair = out.bestPair;
  pair.nodeA = nodes[static_cast<std::size_t>(bestJ)];
  pair.nodeB = nodes[static_cast<std::size_t>(bestK)];
  if (pair.nodeA > pair.nodeB)
  {
    std::swap(pair.nodeA, pair.nodeB);
    pair.parametersA = x.tail(u);
    pair.parametersB = x.head(u);
  }
  else
  {
    pair.parametersA = x.head(u);
    pair.parametersB = x.tail(u);
  }
  pair.positionAM = m_assembler.mesh().nodePositionsM.at(pair.nodeA);
  pair.positionBM = m_assembler.mesh().nodePositionsM.at(pair.nodeB);
  pair.relativeResidual = relativeResidual(a2, x, b);
  const double s1 = std::pow(out.single.bestFit().relativeResidual, 2) * bb;
  const double s2 = std::pow(pair.relativeResidual, 2) * bb;
  out.fStatistic =
    s2 > 0.0 ? ((s1 - s2) / out.dof1) / (s2 / out.dof2) : std::numeric_limits<double>::infinity();
  out.pValue = std::isfinite(out.fStatistic)
                 ? fDistributionUpperTail(std::max(out.fStatistic, 0.0), out.dof1, out.dof2)
                 : 0.0;
  // Bonferroni: the best of pairsTried nested models is tested, so each at alpha / pairs.
  out.secondFaultNeeded =
    out.pValue < alpha / static_cast<double>(std::max<std::size_t>(out.pairsTried, 1));
  return out;
}

OrderIdentification FaultForceIdentifier::monteCarlo(
  int order,
  EquivalentLoad load,
  const MonteCarloSearchOptions& options,
  const std::vector<std::size_t>& candidateNodes) const
{
  OrderIdentification result;
  result.order = order;
  result.load = load;
  result.method = "montecarlo";
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double bestResidual = 1e300;
  Eigen::MatrixXcd a;
  Eigen::VectorXcd b;
  const auto nUnknown = static_cast<Eigen::Index>(unknownCount(load));
  for (std::size_t node : nodesOrAll(candidateNodes))
  {
    system(node, order, load, a, b);
    if (b.size() == 0)
      throw std::invalid_argument("no measurement at order " + std::to_string(order));
    CandidateFit fit;
    fit.node = node;
    fit.positionM = m_assembler.mesh().nodePositionsM.at(node);
    fit.relativeResidual = 1e300;
    Eigen::VectorXcd x(nUnknown);
    for (std::size_t s = 0; s < options.samplesPerNode; ++s)
    {
      for (Eigen::Index k = 0; k < nUnknown; ++k)
      {
        double mag = 0.0;
        if (load == EquivalentLoad::Unbalance)
          mag = options.unbalanceMinKgM *
                std::pow(options.unbalanceMaxKgM / options.unbalanceMinKgM, unit(rng));
        else if (k < 2)
          mag = options.forceMinN + (options.forceMaxN - options.forceMinN) * unit(rng);
        else
          mag = options.momentMinNm + (options.momentMaxNm - options.momentMinNm) * unit(rng);
        x(k) = std::polar(mag, 2.0 * kPi * unit(rng));
      }
      const double res = relativeResidual(a, x, b);
      ++result.evaluations;
      if (res < fit.relativeResidual)
      {
        fit.relativeResidual = res;
        fit.parameters = x;
      }
    }
    result.measurementCount = static_cast<std::size_t>(b.size());
    if (fit.relativeResidual < bestResidual)
    {
      bestResidual = fit.relativeResidual;
      result.best = result.candidates.size();
    }
    result.candidates.push_back(std::move(fit));
  }
  return result;
}

} // namespace rotortwin::sim::faults
