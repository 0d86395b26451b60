#pragma once
/// The unbalance of a rotor state from its measured 1X vectors and an influence matrix
/// (InfluenceMatrix.h), by weighted complex least squares over the chosen channels (probes at
/// speeds): single-plane (one plane), two-plane, multi-speed (channels at several speeds):
///
///     W = argmin sum_i w_i |y_i - c_i - H_i W|^2,   w_i = (user weight_i / sigma_i)^2,
///
/// y_i the work phasor of the run's mean vector at channel i (BalancingFrame.h), c_i the
/// matrix's reference vector, sigma_i its residual standard deviation (1 when not known).
/// W is the unbalance present relative to the matrix's reference state, per plane in the
/// rig frame (kg m; angle on the hole scale). The correction that cancels it is -W.
///
/// Standard deviation of each estimate from the scatter of the repeated acquisitions: the
/// mean of n_i repeats at channel i has the 2 x 2 (real, imaginary) sample covariance
/// S_i / n_i; W = G (y - c) is linear, so cov(W_d) = sum_i M_di (S_i / n_i) M_di^T with M_di the
/// real 2 x 2 form of G_di. The magnitude's standard deviation is the radial one, the angle's
/// the tangential one over |W_d| (radians to degrees). Channels with one acquisition add
/// nothing; with none repeated the deviations are NaN.

#include "sim/balancing/InfluenceMatrix.h"

#include <complex>
#include <string>
#include <vector>

namespace rotortwin::sim::balancing
{

struct EstimateOptions
{
  /// Channels to use (empty: all that the run measured).
  std::vector<bool> useChannel;
  /// User weight per channel (empty: 1 each), multiplying 1/sigma_i.
  std::vector<double> channelWeights;
  /// Weight each channel by the matrix's 1/sigma_i where every used channel has one.
  bool weightBySigma = true;
  /// Planes to solve for (indices into the matrix's planes; empty: all). One plane gives
  /// single-plane balancing with the other planes held at zero.
  std::vector<std::size_t> planes;
  /// Subtract the matrix's reference vector c_i: W is then the unbalance added since the
  /// reference state (trial-calibrated matrices). false: y = H W, the unbalance relative to a
  /// balanced rotor (what a correction must cancel; the model-based matrix has c = 0 anyway).
  bool subtractReference = true;
};

struct PlaneEstimate
{
  std::string plane;
  std::complex<double> unbalanceKgM; ///< rig frame
  double stdMagnitudeKgM = 0.0;      ///< NaN without repeats
  double stdAngleDeg = 0.0;          ///< NaN without repeats

  double magnitudeGmm() const { return std::abs(unbalanceKgM) * 1e6; }
  double angleDeg() const { return angleDegOf(unbalanceKgM); }
};

struct UnbalanceEstimate
{
  std::string method;
  std::vector<PlaneEstimate> planes;
  std::vector<std::size_t> channelsUsed;
  /// Weighted relative residual |r| / |y - c| of the fit (0 for an exactly determined one).
  double residualRelative = 0.0;
  double conditionNumber = 0.0; ///< of the weighted matrix of the used channels and planes
};

/// Throws std::invalid_argument when fewer channels than planes are usable.
UnbalanceEstimate estimateUnbalance(const InfluenceMatrix& matrix,
                                    const BalancingRun& run,
                                    const EstimateOptions& options = {});

/// The vectors expected at every channel of the matrix after adding `addedKgM` (per plane of
/// the matrix, rig frame) to the rotor that measured `run`: R' = R + H W (project convention,
/// metres). Channels the run did not measure are NaN.
std::vector<std::complex<double>> predictAfterAdding(const InfluenceMatrix& matrix,
                                                     const BalancingRun& run,
                                                     const Eigen::VectorXcd& addedKgM);

} // namespace rotortwin::sim::balancing
