#include "sim/balancing/InfluenceMatrix.h"

#include "sim/updating/RunUpFit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

/// Least squares with the columns scaled to unit norm first (the unbalance columns are of
/// order 1e-5 kg m, the reference column 1).
Eigen::VectorXcd solveScaled(const Eigen::MatrixXcd& A, const Eigen::VectorXcd& b)
{
  Eigen::VectorXd scale(A.cols());
  for (Eigen::Index j = 0; j < A.cols(); ++j)
  {
    const double n = A.col(j).norm();
    scale(j) = n > 0.0 ? 1.0 / n : 1.0;
  }
  const Eigen::MatrixXcd As = A * scale.cast<Complex>().asDiagonal();
  const Eigen::VectorXcd xs = As.colPivHouseholderQr().solve(b);
  return scale.cast<Complex>().cwiseProduct(xs);
}

struct ChannelRows
{
  Eigen::MatrixXcd W; ///< runs x planes
  Eigen::VectorXcd y; ///< runs
};

ChannelRows rowsOf(const std::vector<BalancingRun>& runs,
                   std::size_t channel,
                   const BalancingFrame& frame,
                   std::size_t planes)
{
  std::vector<std::size_t> used;
  for (std::size_t r = 0; r < runs.size(); ++r)
    if (static_cast<std::size_t>(runs[r].addedKgM.size()) == planes &&
        finite(runs[r].meanM(channel)))
      used.push_back(r);
  ChannelRows rows;
  rows.W.resize(static_cast<Eigen::Index>(used.size()), static_cast<Eigen::Index>(planes));
  rows.y.resize(static_cast<Eigen::Index>(used.size()));
  for (std::size_t k = 0; k < used.size(); ++k)
  {
    const auto& run = runs[used[k]];
    rows.W.row(static_cast<Eigen::Index>(k)) = run.addedKgM.transpose();
    rows.y(static_cast<Eigen::Index>(k)) = frame.workPhasor(run.meanM(channel));
  }
  return rows;
}

std::string channelName(const BalancingChannel& c)
{
  char speed[32];
  std::snprintf(speed, sizeof speed, "%.0f", c.speedRpm);
  return "probe " + c.probe + " at " + speed + " rpm";
}

void checkShape(const std::vector<BalancingRun>& runs, std::size_t channels)
{
  for (const auto& run : runs)
    if (run.repeatsM.size() != channels)
      throw std::invalid_argument("run '" + run.name + "' has vectors for " +
                                  std::to_string(run.repeatsM.size()) + " channels, not " +
                                  std::to_string(channels));
}
} // namespace

Complex BalancingRun::meanM(std::size_t channel) const
{
  if (channel >= repeatsM.size() || repeatsM[channel].empty())
    return { kNaN, kNaN };
  Complex sum = 0.0;
  for (const auto& v : repeatsM[channel])
    sum += v;
  return sum / static_cast<double>(repeatsM[channel].size());
}

double InfluenceMatrix::conditionNumber() const
{
  if (coefficients.size() == 0)
    return kNaN;
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(coefficients);
  const auto& s = svd.singularValues();
  return s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : std::numeric_limits<double>::infinity();
}

int InfluenceMatrix::findChannel(const std::string& probe, double speedRpm, double tol) const
{
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].probe == probe &&
        std::abs(channels[i].speedRpm - speedRpm) <= tol * std::max(1.0, channels[i].speedRpm))
      return static_cast<int>(i);
  return -1;
}

InfluenceMatrix fitInfluenceMatrix(const std::vector<BalancingRun>& runs,
                                   const std::vector<BalancingChannel>& channels,
                                   const std::vector<std::string>& planes,
                                   const BalancingFrame& frame,
                                   const IcmOptions& options)
{
  checkShape(runs, channels.size());
  const auto P = static_cast<Eigen::Index>(planes.size());
  const Eigen::Index unknowns = P + (options.fitReference ? 1 : 0);
  InfluenceMatrix m;
  m.method = "icm";
  m.frame = frame;
  m.channels = channels;
  m.planes = planes;
  m.coefficients = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(channels.size()), P);
  m.referenceM = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(channels.size()));
  m.sigmaM = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(channels.size()), kNaN);
  for (std::size_t i = 0; i < channels.size(); ++i)
  {
    const ChannelRows rows = rowsOf(runs, i, frame, planes.size());
    const Eigen::Index n = rows.y.size();
    if (n < unknowns)
      throw std::invalid_argument(channelName(channels[i]) + ": " + std::to_string(n) +
                                  " runs with known weights, the influence coefficients need " +
                                  std::to_string(unknowns) +
                                  (options.fitReference ? " (a reference run and a trial run per "
                                                          "plane)"
                                                        : " (a trial run per plane)"));
    for (Eigen::Index d = 0; d < P; ++d)
      if (rows.W.col(d).cwiseAbs().maxCoeff() == 0.0)
        throw std::invalid_argument(channelName(channels[i]) + ": no run has a trial weight on " +
                                    planes[static_cast<std::size_t>(d)]);
    Eigen::MatrixXcd A(n, unknowns);
    A.leftCols(P) = rows.W;
    if (options.fitReference)
      A.col(P).setOnes();
    const Eigen::VectorXcd x = solveScaled(A, rows.y);
    m.coefficients.row(static_cast<Eigen::Index>(i)) = x.head(P).transpose();
    if (options.fitReference)
      m.referenceM(static_cast<Eigen::Index>(i)) = x(P);
    if (n > unknowns)
      m.sigmaM(static_cast<Eigen::Index>(i)) =
        std::sqrt((rows.y - A * x).squaredNorm() / static_cast<double>(n - unknowns));
    m.runsUsed = std::max(m.runsUsed, static_cast<std::size_t>(n));
  }
  return m;
}

Eigen::MatrixXcd twinResponses(const model::Rotor& rotor,
                               const std::vector<BalancingChannel>& channels,
                               const std::vector<std::string>& planes)
{
  std::vector<std::size_t> diskOf;
  for (const auto& name : planes)
  {
    const auto it = std::find_if(
      rotor.disks.begin(), rotor.disks.end(), [&](const model::Disk& d) { return d.name == name; });
    if (it == rotor.disks.end())
    {
      std::string known;
      for (const auto& d : rotor.disks)
        known += (known.empty() ? "" : ", ") + ("'" + d.name + "'");
      throw std::invalid_argument("the model has no disk '" + name +
                                  "' to balance on (its disks: " + known + ")");
    }
    diskOf.push_back(static_cast<std::size_t>(it - rotor.disks.begin()));
  }
  // Group the channels by probe: one reduced response solve per probe position.
  std::map<std::string, std::vector<std::size_t>> byProbe;
  for (std::size_t i = 0; i < channels.size(); ++i)
    byProbe[channels[i].probe].push_back(i);
  Eigen::MatrixXcd h(static_cast<Eigen::Index>(channels.size()),
                     static_cast<Eigen::Index>(planes.size()));
  for (const auto& [probeName, list] : byProbe)
  {
    const auto it = std::find_if(rotor.probes.begin(),
                                 rotor.probes.end(),
                                 [&](const model::Probe& p) { return p.name == probeName; });
    if (it == rotor.probes.end())
      throw std::invalid_argument("the model has no probe '" + probeName +
                                  "' (the measurement names it)");
    std::vector<double> speeds;
    for (auto i : list)
      speeds.push_back(channels[i].speedRpm);
    const auto r = updating::RunUpFit::diskResponses(rotor, it->positionM, speeds);
    const double a = it->angleDeg * std::acos(-1.0) / 180.0;
    for (std::size_t k = 0; k < list.size(); ++k)
      for (std::size_t d = 0; d < planes.size(); ++d)
      {
        const auto K = static_cast<Eigen::Index>(k);
        const auto D = static_cast<Eigen::Index>(diskOf[d]);
        h(static_cast<Eigen::Index>(list[k]), static_cast<Eigen::Index>(d)) =
          std::cos(a) * r.x(K, D) + std::sin(a) * r.y(K, D);
      }
  }
  return h;
}

InfluenceMatrix twinInfluenceMatrix(const Eigen::MatrixXcd& h,
                                    const std::vector<BalancingChannel>& channels,
                                    const std::vector<std::string>& planes,
                                    const BalancingFrame& frame)
{
  InfluenceMatrix m;
  m.method = "model";
  m.frame = frame;
  m.channels = channels;
  m.planes = planes;
  m.coefficients = h.unaryExpr([&](Complex v) { return frame.workCoefficient(v); });
  m.referenceM = Eigen::VectorXcd::Zero(h.rows());
  m.sigmaM = Eigen::VectorXd::Constant(h.rows(), kNaN);
  return m;
}

InfluenceMatrix twinInfluenceMatrix(const model::Rotor& rotor,
                                    const std::vector<BalancingChannel>& channels,
                                    const std::vector<std::string>& planes,
                                    const BalancingFrame& frame)
{
  return twinInfluenceMatrix(twinResponses(rotor, channels, planes), channels, planes, frame);
}

FrameFit fitFrame(const Eigen::MatrixXcd& h,
                  const std::vector<BalancingRun>& runs,
                  const std::vector<BalancingChannel>& channels,
                  const std::vector<std::string>& planes)
{
  checkShape(runs, channels.size());
  FrameFit best;
  double bestResidual = std::numeric_limits<double>::infinity();
  double residuals[2] = { 0.0, 0.0 };
  int k = 0;
  for (AngleSense sense : { AngleSense::AgainstRotation, AngleSense::WithRotation })
  {
    const BalancingFrame unit{ sense, 0.0 };
    // Unknowns: one scale s for all channels, one reference c_i per channel.
    std::vector<ChannelRows> rows;
    Eigen::Index total = 0;
    for (std::size_t i = 0; i < channels.size(); ++i)
    {
      rows.push_back(rowsOf(runs, i, unit, planes.size()));
      total += rows.back().y.size();
    }
    const auto C = static_cast<Eigen::Index>(channels.size());
    Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(total, 1 + C);
    Eigen::VectorXcd b(total);
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < channels.size(); ++i)
    {
      Eigen::RowVectorXcd hw(static_cast<Eigen::Index>(planes.size()));
      for (Eigen::Index d = 0; d < hw.size(); ++d)
        hw(d) = unit.workCoefficient(h(static_cast<Eigen::Index>(i), d));
      for (Eigen::Index r = 0; r < rows[i].y.size(); ++r, ++row)
      {
        A(row, 0) = (hw * rows[i].W.row(r).transpose())(0);
        A(row, 1 + static_cast<Eigen::Index>(i)) = 1.0;
        b(row) = rows[i].y(r);
      }
    }
    if (total < 2 + C)
      throw std::invalid_argument("the trial runs are too few to find the keyphasor offset");
    const Eigen::VectorXcd x = solveScaled(A, b);
    const Eigen::VectorXcd centred = b - A.rightCols(C) * x.tail(C);
    const double rel = (b - A * x).norm() / std::max(centred.norm(), 1e-300);
    residuals[k++] = rel;
    if (rel < bestResidual)
    {
      bestResidual = rel;
      best.frame.sense = sense;
      // H_work = s * workCoefficient(h, offset 0) = workCoefficient(h, offset) with
      // e^{i offset} = s/|s| (with rotation) or e^{-i offset} = s/|s| (against).
      const double argDeg = angleDegOf(x(0));
      best.frame.keyphasorOffsetDeg = sense == AngleSense::WithRotation ? argDeg : -argDeg;
      best.twinGain = std::abs(x(0));
      best.residualRelative = rel;
    }
  }
  best.otherSenseResidual =
    best.frame.sense == AngleSense::AgainstRotation ? residuals[1] : residuals[0];
  return best;
}

InfluenceMatrix hybridInfluenceMatrix(const InfluenceMatrix& twin,
                                      const std::vector<BalancingRun>& runs,
                                      const HybridOptions& options)
{
  checkShape(runs, twin.channels.size());
  const auto P = static_cast<Eigen::Index>(twin.planes.size());
  const Eigen::Index extra = options.fitReference ? 1 : 0;
  InfluenceMatrix m = twin;
  m.method = "hybrid";
  m.sigmaM = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(twin.channels.size()), kNaN);
  for (std::size_t i = 0; i < twin.channels.size(); ++i)
  {
    const auto I = static_cast<Eigen::Index>(i);
    const ChannelRows rows = rowsOf(runs, i, twin.frame, twin.planes.size());
    const Eigen::Index n = rows.y.size();
    if (n < 1 + extra)
      throw std::invalid_argument(channelName(twin.channels[i]) +
                                  ": too few runs with known weights to calibrate the twin");
    // Step 1: the channel's complex gain g on the twin's row, and the reference.
    const Eigen::RowVectorXcd h0 = twin.coefficients.row(I);
    Eigen::MatrixXcd A(n, 1 + extra);
    A.col(0) = rows.W * h0.transpose();
    if (extra)
      A.col(1).setOnes();
    const Eigen::VectorXcd g = solveScaled(A, rows.y);
    const Eigen::RowVectorXcd prior = g(0) * h0;
    double sigma = kNaN;
    if (n > 1 + extra)
      sigma = std::sqrt((rows.y - A * g).squaredNorm() / static_cast<double>(n - 1 - extra));
    if (!(sigma > 0.0) || options.priorRelativeStd <= 0.0)
    {
      // No scatter to weigh the prior against: the calibrated twin.
      m.coefficients.row(I) = prior;
      m.referenceM(I) = extra ? g(1) : Complex(0.0);
      m.sigmaM(I) = sigma;
      continue;
    }
    // Step 2: MAP estimate, rows scaled by 1/sigma (runs) and 1/tau (prior).
    Eigen::MatrixXcd B = Eigen::MatrixXcd::Zero(n + P, P + extra);
    Eigen::VectorXcd c = Eigen::VectorXcd::Zero(n + P);
    B.topLeftCorner(n, P) = rows.W / sigma;
    if (extra)
      B.block(0, P, n, 1).setConstant(1.0 / sigma);
    c.head(n) = rows.y / sigma;
    for (Eigen::Index d = 0; d < P; ++d)
    {
      const double tau = std::max(options.priorRelativeStd * std::abs(prior(d)), 1e-300);
      B(n + d, d) = 1.0 / tau;
      c(n + d) = prior(d) / tau;
    }
    const Eigen::VectorXcd x = solveScaled(B, c);
    m.coefficients.row(I) = x.head(P).transpose();
    m.referenceM(I) = extra ? x(P) : Complex(0.0);
    Eigen::MatrixXcd Aw(n, P + extra);
    Aw.leftCols(P) = rows.W;
    if (extra)
      Aw.col(P).setOnes();
    m.sigmaM(I) = std::sqrt((rows.y - Aw * x).squaredNorm() /
                            static_cast<double>(std::max<Eigen::Index>(1, n - 1 - extra)));
  }
  m.runsUsed = runs.size();
  return m;
}

} // namespace rotortwin::sim::balancing
