#include "sim/balancing/UnbalanceEstimator.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim::balancing
{

namespace
{
using Complex = std::complex<double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite(Complex v)
{
  return std::isfinite(v.real()) && std::isfinite(v.imag());
}
} // namespace

UnbalanceEstimate estimateUnbalance(const InfluenceMatrix& m,
                                    const BalancingRun& run,
                                    const EstimateOptions& options)
{
  const std::size_t C = m.channels.size();
  if (run.repeatsM.size() != C)
    throw std::invalid_argument("the run '" + run.name + "' has vectors for " +
                                std::to_string(run.repeatsM.size()) + " channels, the matrix " +
                                std::to_string(C));
  std::vector<std::size_t> planes = options.planes;
  if (planes.empty())
    for (std::size_t d = 0; d < m.planes.size(); ++d)
      planes.push_back(d);
  for (auto d : planes)
    if (d >= m.planes.size())
      throw std::invalid_argument("plane index out of range");

  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < C; ++i)
  {
    if (!options.useChannel.empty() && !(i < options.useChannel.size() && options.useChannel[i]))
      continue;
    if (!options.channelWeights.empty() &&
        !(i < options.channelWeights.size() && options.channelWeights[i] > 0.0))
      continue;
    if (finite(run.meanM(i)))
      used.push_back(i);
  }
  if (used.size() < planes.size())
    throw std::invalid_argument("the run '" + run.name + "' has " + std::to_string(used.size()) +
                                " usable probe vectors, fewer than the " +
                                std::to_string(planes.size()) + " planes to balance");
  bool sigmaKnown = options.weightBySigma;
  for (auto i : used)
    if (!(m.sigmaM(static_cast<Eigen::Index>(i)) > 0.0))
      sigmaKnown = false;

  const auto N = static_cast<Eigen::Index>(used.size());
  const auto P = static_cast<Eigen::Index>(planes.size());
  Eigen::MatrixXcd A(N, P);
  Eigen::VectorXcd b(N);
  Eigen::VectorXd w(N);
  for (Eigen::Index k = 0; k < N; ++k)
  {
    const std::size_t i = used[static_cast<std::size_t>(k)];
    const auto I = static_cast<Eigen::Index>(i);
    double weight = options.channelWeights.empty() ? 1.0 : options.channelWeights[i];
    if (sigmaKnown)
      weight /= m.sigmaM(I);
    w(k) = weight;
    for (Eigen::Index d = 0; d < P; ++d)
      A(k, d) =
        weight * m.coefficients(I, static_cast<Eigen::Index>(planes[static_cast<std::size_t>(d)]));
    b(k) = weight * (m.frame.workPhasor(run.meanM(i)) -
                     (options.subtractReference ? m.referenceM(I) : Complex(0.0)));
  }
  // G = A^+ (pseudo-inverse through the column-scaled QR), W = G b.
  Eigen::VectorXd scale(P);
  for (Eigen::Index d = 0; d < P; ++d)
    scale(d) = A.col(d).norm() > 0.0 ? 1.0 / A.col(d).norm() : 1.0;
  const Eigen::MatrixXcd As = A * scale.cast<Complex>().asDiagonal();
  const auto qr = As.colPivHouseholderQr();
  if (qr.rank() < P)
    throw std::invalid_argument("the chosen probes and speeds cannot tell the planes apart "
                                "(the influence matrix is singular)");
  const Eigen::MatrixXcd G =
    scale.cast<Complex>().asDiagonal() * qr.solve(Eigen::MatrixXcd::Identity(N, N));
  const Eigen::VectorXcd W = G * b;

  UnbalanceEstimate e;
  e.method = m.method;
  e.channelsUsed = used;
  const double bn = b.norm();
  e.residualRelative = bn > 0.0 ? (b - A * W).norm() / bn : 0.0;
  {
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(A);
    const auto& s = svd.singularValues();
    e.conditionNumber = s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : kNaN;
  }
  for (Eigen::Index d = 0; d < P; ++d)
  {
    PlaneEstimate pe;
    pe.plane = m.planes[planes[static_cast<std::size_t>(d)]];
    pe.unbalanceKgM = W(d);
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    bool anyRepeats = false;
    for (Eigen::Index k = 0; k < N; ++k)
    {
      const auto& reps = run.repeatsM[used[static_cast<std::size_t>(k)]];
      if (reps.size() < 2)
        continue;
      anyRepeats = true;
      const Complex mean = m.frame.workPhasor(run.meanM(used[static_cast<std::size_t>(k)]));
      Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
      for (const auto& r : reps)
      {
        const Complex dv = m.frame.workPhasor(r) - mean;
        const Eigen::Vector2d v(dv.real(), dv.imag());
        S += v * v.transpose();
      }
      const double n = static_cast<double>(reps.size());
      S /= (n - 1.0) * n; // covariance of the mean
      const Complex g = G(d, k) * w(k);
      Eigen::Matrix2d M;
      M << g.real(), -g.imag(), g.imag(), g.real();
      cov += M * S * M.transpose();
    }
    if (!anyRepeats || std::abs(W(d)) == 0.0)
    {
      pe.stdMagnitudeKgM = anyRepeats ? std::sqrt(cov.trace() / 2.0) : kNaN;
      pe.stdAngleDeg = kNaN;
    }
    else
    {
      const Eigen::Vector2d u(W(d).real() / std::abs(W(d)), W(d).imag() / std::abs(W(d)));
      const Eigen::Vector2d v(-u(1), u(0));
      pe.stdMagnitudeKgM = std::sqrt(u.dot(cov * u));
      pe.stdAngleDeg = std::sqrt(v.dot(cov * v)) / std::abs(W(d)) * 180.0 / std::numbers::pi;
    }
    e.planes.push_back(pe);
  }
  return e;
}

std::vector<Complex> predictAfterAdding(const InfluenceMatrix& m,
                                        const BalancingRun& run,
                                        const Eigen::VectorXcd& addedKgM)
{
  std::vector<Complex> out(m.channels.size(), Complex(kNaN, kNaN));
  if (addedKgM.size() != static_cast<Eigen::Index>(m.planes.size()))
    throw std::invalid_argument("the correction has " + std::to_string(addedKgM.size()) +
                                " planes, the matrix " + std::to_string(m.planes.size()));
  for (std::size_t i = 0; i < m.channels.size(); ++i)
  {
    const Complex now = run.meanM(i);
    if (!finite(now))
      continue;
    const Complex y =
      m.frame.workPhasor(now) + (m.coefficients.row(static_cast<Eigen::Index>(i)) * addedKgM)(0);
    out[i] = m.frame.projectPhasor(y);
  }
  return out;
}

} // namespace rotortwin::sim::balancing
