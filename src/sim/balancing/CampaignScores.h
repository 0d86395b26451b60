#pragma once
/// Identification of known unbalances on real data (the RK 4 campaign's labelled conditions):
/// every condition's added unbalance per disk estimated by three methods and scored against its
/// truth.
///
/// Methods (InfluenceMatrix.h, UnbalanceEstimator.h), each over every channel (both probe
/// planes, X and Y, both speeds), each condition's repeats averaged:
///   icm     influence coefficients fitted to the trial conditions (single-plane weights at each
///           disk, and the reference condition) with the reference vector, leave-one-condition-
///           out: the condition scored is never among the runs its matrix was fitted to;
///           channels weighted by their fitted residual deviation;
///   model   the twin's matrix in the rig frame; sense and keyphasor offset fitted to the same
///           trial conditions (leave-one-out too); no other use of the measurements;
///   hybrid  the twin's matrix as the prior, updated by the trial conditions (leave-one-out).
/// Scores over the loaded disk points (each disk of each condition with a non-zero added
/// unbalance), e the complex error of the estimate (rig frame, g mm):
///   RMSE = sqrt(mean |e|^2), MAE = mean |e|, magnitude RMSE = sqrt(mean (|U^| - |U|)^2),
///   phase error = mean |arg(U^ / U)| over the points with |U| >= 24 g mm,
///   R2 = 1 - sum |e|^2 / sum |U - mean U|^2 (complex).
/// The author's definitions are not published with the data; these are stated here, and the ICM
/// row computed here is the like-for-like baseline.

#include "sim/balancing/InfluenceMatrix.h"

#include <complex>
#include <string>
#include <vector>

namespace rotortwin::sim::balancing
{

struct LabelledCondition
{
  std::string name;
  std::string config;   ///< e.g. D1, D2, inphase, antiphase, baseline
  bool isTrial = false; ///< a run the lab calibrates with (single-plane trials, reference)
  BalancingRun run;     ///< addedKgM holds the truth (rig frame)
};

struct MethodSummary
{
  std::string method;
  double rmseGmm = 0.0, maeGmm = 0.0, magnitudeRmseGmm = 0.0;
  double phaseErrorDeg = 0.0, r2 = 0.0;
  std::size_t points = 0, phasePoints = 0;
};

struct ConditionScore
{
  std::string name, config;
  Eigen::VectorXcd truthKgM;
  std::vector<Eigen::VectorXcd> estimatesKgM;   ///< per method, as CampaignScores::methods
  std::vector<Eigen::VectorXd> stdMagnitudeKgM; ///< per method, from the repeats' scatter
};

struct CampaignScoreOptions
{
  double hybridPriorRelativeStd = 0.3;
  /// Points with |U| at or above this enter the phase error [g mm].
  double phaseThresholdGmm = 24.0;
};

struct CampaignScores
{
  std::vector<std::string> methods = { "icm", "model", "hybrid" };
  std::vector<BalancingChannel> channels;
  std::vector<std::string> planes;
  std::vector<ConditionScore> conditions;
  std::vector<MethodSummary> summaries; ///< per method
  FrameFit frame;                       ///< fitted to every trial condition
  double icmConditionNumber = 0.0;      ///< of the ICM matrix fitted to every trial condition
  std::size_t trialConditions = 0;
};

/// `modelResponses` from twinResponses(rotor, channels, planes). Throws std::invalid_argument
/// when there are too few trial conditions.
CampaignScores scoreCampaign(const std::vector<LabelledCondition>& conditions,
                             const Eigen::MatrixXcd& modelResponses,
                             const std::vector<BalancingChannel>& channels,
                             const std::vector<std::string>& planes,
                             const CampaignScoreOptions& options = {});

/// Repeatability of the summary figures: the standard deviation of each figure of
/// scoreCampaign over `resamples` bootstrap resamplings of the repeated acquisitions (each
/// condition's repeats at each channel drawn with replacement; seeded, so repeatable). It is
/// the tolerance a regenerated figure is held to: what re-acquiring the same conditions would
/// move it by.
std::vector<MethodSummary> summaryRepeatability(const std::vector<LabelledCondition>& conditions,
                                                const Eigen::MatrixXcd& modelResponses,
                                                const std::vector<BalancingChannel>& channels,
                                                const std::vector<std::string>& planes,
                                                const CampaignScoreOptions& options = {},
                                                int resamples = 20,
                                                unsigned seed = 12);

/// The summary of one method's estimates against the truths (the scores defined above).
MethodSummary summarise(const std::string& method,
                        const std::vector<Eigen::VectorXcd>& truthKgM,
                        const std::vector<Eigen::VectorXcd>& estimateKgM,
                        double phaseThresholdGmm = 24.0);

} // namespace rotortwin::sim::balancing
