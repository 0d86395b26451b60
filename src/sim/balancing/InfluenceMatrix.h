#pragma once
/// Influence coefficients of a rotor: how the 1X vector at each measurement channel (a probe at
/// a speed) answers an unbalance on each correction plane, in three ways:
///
///  1. Influence-coefficient method (ICM) from trial runs, as a lab calibrates it: runs with
///     known added unbalances W_r (rig frame, BalancingFrame.h) and the measured work phasors
///     y_r per channel. Per channel i, complex least squares over the runs
///         y_r,i = c_i + sum_d H_i,d W_r,d,
///     c_i the vector of the reference state (fitted with the coefficients, so that a reference
///     run, several trial runs and runs with weights on both planes all count; with one reference
///     and one trial per plane it reduces to the textbook H_d = (y_d - y_0) / T_d). The residual
///     standard deviation of each channel, sigma_i = sqrt(SSR_i / (runs - unknowns)), weights the
///     channels when the unbalance is estimated (UnbalanceEstimator.h).
///  2. Model-based: H_i,d from the twin's harmonic response to a unit forward unbalance on disk d
///     at the probe's position and the channel's speed (RunUpFit::diskResponses), turned into the
///     rig frame by the BalancingFrame (sense and keyphasor offset). No trial run is needed once
///     the frame is known; fitFrame finds sense and offset from trial runs.
///  3. Hybrid (empirical Bayes): the twin's matrix as the prior, updated by the trial runs.
///     The prior is the twin's row of each channel scaled by one complex factor g_i fitted to the
///     runs (the channel's gain and phase: probe sensitivity and direction, the amplitude of the
///     mode at the probe), so the twin supplies the ratio between the planes, which trial runs on
///     a nearly symmetric rotor determine worst. Then per channel the maximum a posteriori
///     estimate with the Gaussian prior H_i,d ~ N(g_i h_i,d, tau_i,d^2), tau = priorRelativeStd
///     |g_i h_i,d|, and measurement noise sigma_i (from the gain fit):
///         min sum_r |y_r,i - c_i - H_i W_r|^2 / sigma_i^2 + sum_d |H_i,d - g_i h_i,d|^2 / tau^2,
///     c_i without prior. priorRelativeStd -> 0 gives the calibrated twin, -> infinity the ICM.
///
/// Units: coefficients in metres per kg m (work phasors per rig-frame unbalance), reference
/// vectors and sigmas in metres.

#include "model/Rotor.h"
#include "sim/balancing/BalancingFrame.h"

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

namespace rotortwin::sim::balancing
{

/// One measurement channel: a probe at a speed.
struct BalancingChannel
{
  std::string probe;
  double speedRpm = 0.0;
};

/// One run (acquisition set) of the rotor in one state.
struct BalancingRun
{
  std::string name;
  /// Unbalance added in this run relative to the reference state, per plane (rig frame, kg m).
  /// Empty for a run whose unbalance is to be found.
  Eigen::VectorXcd addedKgM;
  /// Measured vectors per channel (project convention, metres), every repeat; an empty list
  /// for a channel this run did not measure.
  std::vector<std::vector<std::complex<double>>> repeatsM;

  /// Mean of the repeats of channel i; NaN when it has none.
  std::complex<double> meanM(std::size_t channel) const;
};

struct InfluenceMatrix
{
  std::string method; ///< "icm", "model", "hybrid"
  BalancingFrame frame;
  std::vector<BalancingChannel> channels;
  std::vector<std::string> planes;
  Eigen::MatrixXcd coefficients; ///< channels x planes, work frame [m per kg m]
  /// Work phasor of the reference state per channel [m] (zero for the model alone).
  Eigen::VectorXcd referenceM;
  /// Residual standard deviation per channel [m]; NaN when not known (equal weights).
  Eigen::VectorXd sigmaM;
  std::size_t runsUsed = 0;

  /// 2-norm condition number of the coefficients (largest over smallest singular value).
  double conditionNumber() const;
  /// The index of a channel of this probe within relTolerance of this speed, or -1.
  int findChannel(const std::string& probe, double speedRpm, double relTolerance = 0.03) const;
};

struct IcmOptions
{
  /// Fit the reference vector c_i with the coefficients (true), or take the vectors as
  /// responses to the added unbalance already (c_i = 0).
  bool fitReference = true;
};

/// ICM by least squares over the runs (each run's repeats averaged). Throws
/// std::invalid_argument when a channel has fewer runs than unknowns or the runs leave a plane
/// without a trial weight (the message says which).
InfluenceMatrix fitInfluenceMatrix(const std::vector<BalancingRun>& runs,
                                   const std::vector<BalancingChannel>& channels,
                                   const std::vector<std::string>& planes,
                                   const BalancingFrame& frame,
                                   const IcmOptions& options = {});

/// The twin's responses to a unit forward unbalance (1 kg m at phase 0) on each disk named in
/// `planes`, at each channel's probe position and speed (model convention, metres per kg m).
/// Throws std::invalid_argument for a probe or disk the model lacks.
Eigen::MatrixXcd twinResponses(const model::Rotor& rotor,
                               const std::vector<BalancingChannel>& channels,
                               const std::vector<std::string>& planes);

/// The model-based matrix: the twin's responses in the rig frame.
InfluenceMatrix twinInfluenceMatrix(const model::Rotor& rotor,
                                    const std::vector<BalancingChannel>& channels,
                                    const std::vector<std::string>& planes,
                                    const BalancingFrame& frame);
/// The same from responses computed before (twinResponses).
InfluenceMatrix twinInfluenceMatrix(const Eigen::MatrixXcd& modelResponses,
                                    const std::vector<BalancingChannel>& channels,
                                    const std::vector<std::string>& planes,
                                    const BalancingFrame& frame);

/// Sense and keyphasor offset from trial runs: for each sense, the complex scale s of the
/// twin's matrix that fits the runs best (one for all channels, reference per channel free);
/// the sense with the smaller residual wins and offset = arg-part of s. The gain |s| (how much
/// the twin over- or under-predicts) is returned as well.
struct FrameFit
{
  BalancingFrame frame;
  double twinGain = 1.0;           ///< |s|: measured response over the twin's
  double residualRelative = 0.0;   ///< of the winning sense: |res| / |y - c|
  double otherSenseResidual = 0.0; ///< the same for the other sense
};
FrameFit fitFrame(const Eigen::MatrixXcd& modelResponses,
                  const std::vector<BalancingRun>& runs,
                  const std::vector<BalancingChannel>& channels,
                  const std::vector<std::string>& planes);

struct HybridOptions
{
  /// Prior standard deviation of each coefficient relative to its calibrated twin value.
  double priorRelativeStd = 0.3;
  bool fitReference = true;
};

/// The hybrid matrix (see the header comment). `twin` is the model-based matrix in the rig
/// frame (twinInfluenceMatrix).
InfluenceMatrix hybridInfluenceMatrix(const InfluenceMatrix& twin,
                                      const std::vector<BalancingRun>& runs,
                                      const HybridOptions& options = {});

} // namespace rotortwin::sim::balancing
