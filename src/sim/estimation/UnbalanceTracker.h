#pragma once
/// The tracking twin: follows a running rotor revolution by revolution from its 1x (and 2x)
/// probe phasors, estimates the unbalance in every disk plane and the deflection at the
/// stations the probes do not see (disks, bearings), compares the measurement with the healthy
/// twin, and reports a change as a finding with its time, location and evidence. Filter, noise
/// settings and their tuning: docs/tracking-filter.md.
///
/// Per revolution k (time t_k, speed Omega_k from the keyphasor, 1x phasors y_k, 2x phasors
/// y2_k, probe order of the model, Bently convention P = A e^{-i phi}, A zero-to-peak [m]):
///  1. H_k = H(Omega_k) from the influence table; time update P += q dt I; measurement update
///     (UnbalanceKalmanFilter.h). Below minimumSpeedRpm or above the twin's range the
///     revolution only ages the estimate.
///  2. Learning: the revolutions with t_k - t_0 < learningS are the healthy reference. From its
///     second half (the first lets the estimate converge from its prior), at its end:
///       u_ref = the estimate then (the healthy twin's unbalance);
///       sigma1_p^2 = mean_k |y_k,p - H_k,p u_ref|^2,  sigma2_p^2 = mean_k |y2_k,p - m2_p|^2
///       (m2_p the mean 2x phasor: the linear twin has no 2x, so the healthy run is the 2x
///       reference, valid at the speed it was learned at);
///       R = diag(max(sigma1_p^2, floor^2)) from then on (learnNoise), and the residual
///       thresholds e_thr,p,n = max(floor, sigma_n,p sqrt(ln(1/alpha))): for circular Gaussian
///       scatter P(|e| > e_thr) = exp(-e_thr^2 / sigma^2) = alpha per revolution and probe.
///  3. Residuals per probe and order: e1 = y - H u_ref (the healthy twin at the measured
///     speed), e2 = y2 - m2; exceeded when |e| > e_thr. Before the end of learning the twin is
///     the current estimate and nothing is flagged.
///  4. Change detection (after learning): CUSUM on the NIS (InnovationCusum.h). On an alarm the
///     step is located by the generalised likelihood ratio over the revolutions of the
///     excursion (Willsky and Jones, IEEE Trans. Autom. Control 21, 1976): with
///     a = sum H^H S^{-1} nu and B = sum H^H S^{-1} H, a step du_j in plane j alone explains
///     T_j = |a_j|^2 / B_jj of the total T = a^H B^{-1} a, its estimate du_j = a_j / B_jj with
///     variance 1 / B_jj. The plane with the largest T_j is the location when
///     T_j / T >= locationShare; otherwise every plane is. The located planes get
///     resetStdKgM^2 added to their variance so that the filter re-estimates them within a few
///     revolutions. For settleS after the alarm the rotor is settling into its new steady state
///     (the modal transient, time constant 1 / (zeta omega_n)): the located planes' variance is
///     held at least at (settleFraction |du|)^2 each revolution, so the estimate follows the
///     transient instead of averaging it in, and the detector waits (at least
///     holdOffRevolutions), so one change gives one finding; at the end of the window the same
///     finding is reported once more, settled, with the change the filter has estimated.
///     A 2x residual above its threshold for persistRevolutions revolutions in a row is a
///     finding at that probe (misalignment or a breathing crack, thesis digest, "Fault
///     modelling"), once until it has been below the threshold as long.

#include "model/Rotor.h"
#include "sim/LiveResponseModel.h"
#include "sim/estimation/InnovationCusum.h"
#include "sim/estimation/PlaneInfluenceTable.h"
#include "sim/estimation/UnbalanceKalmanFilter.h"

#include <Eigen/Dense>

#include <complex>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotortwin::sim::estimation
{

struct UnbalanceTrackerSettings
{
  /// Highest speed the twin is built for [rpm] (sizes the basis and the influence table).
  double maxSpeedRpm = 6000.0;
  PlaneInfluenceTableOptions influence;
  /// Prior standard deviation of each plane's unbalance [kg m] (circular: E|u - u0|^2).
  double initialStdKgM = 1e-4;
  /// Start from the model's unbalances (each one on the disk at its position); else from zero.
  bool priorFromModel = true;
  /// Random-walk intensity sqrt(q) [kg m / sqrt(s)]: how fast the unbalance may drift.
  double randomWalkStdKgMPerSqrtS = 1e-8;
  /// Per-revolution 1x noise standard deviation of each probe (circular) [m], used until it is
  /// learned (and always when learnNoise is false).
  double probeNoiseStdM = 1e-6;
  /// Length of the healthy reference at the start of the run [s].
  double learningS = 60.0;
  bool learnNoise = true;
  /// Residual false-alarm probability per revolution and probe (sets the thresholds).
  double residualFalseAlarmProbability = 1e-4;
  /// Lowest noise and threshold level [m] (probe resolution).
  double residualFloorM = 0.1e-6;
  CusumSettings cusum;
  double resetStdKgM = 1e-4;
  int holdOffRevolutions = 3;
  /// Settling after a change [s]: should cover about five modal time constants 1/(zeta omega_n)
  /// near the running speed (RK 4 two-disk model: zeta 0.029 at 27.7 Hz, 0.2 s).
  double settleS = 1.5;
  double settleFraction = 0.2;
  double locationShare = 0.9;
  /// Revolutions below this speed do not update (the influence vanishes as Omega^2) [rpm].
  double minimumSpeedRpm = 60.0;
  /// 2x exceedance length before it is a finding [revolutions].
  int persistRevolutions = 5;
};

/// The estimate in one disk plane.
struct PlaneEstimate
{
  std::string plane;
  double positionM = 0.0;
  /// u = m e e^{i phi} [kg m]; magnitude and angle phi (0..360 deg, from +x towards +y at the
  /// keyphasor, as in the model file).
  std::complex<double> unbalanceKgM;
  double magnitudeKgM = 0.0, angleDeg = 0.0;
  /// sqrt(E|u - u_true|^2) from the covariance [kg m]; each of the real and imaginary parts has
  /// stdKgM / sqrt(2). Angle std: stdKgM / (sqrt(2) |u|) in degrees (small-error estimate).
  double stdKgM = 0.0, angleStdDeg = 0.0;
};

/// The estimated deflection at a station (a disk or a bearing), 1x phasors [m].
struct StationDeflection
{
  std::string station;
  double positionM = 0.0;
  std::complex<double> x, y;
  /// sqrt(E|x - x_true|^2) [m], likewise y.
  double xStdM = 0.0, yStdM = 0.0;
};

struct TrackingResidual
{
  std::string probe;
  int order = 1;
  std::complex<double> measuredM, twinM;
  double residualM = 0.0;
  /// NaN before the thresholds are learned.
  double thresholdM = 0.0;
  bool exceeded = false;
};

struct TrackingFinding
{
  /// "unbalance_change" (1x, from the filter's innovation) or "2x_change".
  std::string kind;
  /// Time of the alarm and of the first revolution of the excursion [s].
  double timeS = 0.0, onsetTimeS = 0.0;
  /// Plane (disk) or probe name; several planes joined by " or " when the step is not located.
  std::string location;
  double positionM = 0.0;
  /// Estimated step (unbalance_change: in the located plane [kg m]; 2x_change: the 2x residual
  /// [m]) and its standard deviation.
  std::complex<double> change;
  double changeStd = 0.0;
  /// 0..1: share of the innovation the located plane explains (unbalance_change), 1 - thr/|e|
  /// at the finding (2x_change). A rule's score, not a probability.
  double confidence = 0.0;
  std::string evidence;
  /// False for the report at the alarm (its step is estimated from the revolutions up to the
  /// alarm, which may catch the response still rising); true for the same change reported
  /// again once it has settled (settleS later): its change is then the estimate now minus the
  /// estimate before the onset, times and location as at the alarm.
  bool settled = false;
};

struct TrackingStep
{
  std::size_t index = 0;
  double timeS = 0.0, speedRpm = 0.0;
  /// Within the healthy reference (thresholds not learned yet).
  bool learning = true;
  /// False when the revolution did not update the estimate; `note` says why.
  bool updated = false;
  std::string note;
  /// Healthy twin at the measured speed (H u_ref; while learning H u_prior) and the tracked
  /// twin (H u after this revolution), probe order [m].
  Eigen::VectorXcd twin1x, tracked1x;
  Eigen::VectorXcd innovation;
  double nis = 0.0, cusum = 0.0;
  int measured = 0;
  std::vector<PlaneEstimate> planes;
  std::vector<StationDeflection> stations;
  std::vector<TrackingResidual> residuals;
  /// Findings raised at this revolution.
  std::vector<TrackingFinding> findings;
};

class UnbalanceTracker
{
public:
  /// Builds the twin (LiveResponseModel) and the influence table. Throws model::ModelError for
  /// an invalid rotor, std::invalid_argument naming the setting for a bad setting or a model
  /// without disks or probes.
  UnbalanceTracker(const model::Rotor& rotor, UnbalanceTrackerSettings settings = {});
  ~UnbalanceTracker();
  UnbalanceTracker(const UnbalanceTracker&) = delete;
  UnbalanceTracker& operator=(const UnbalanceTracker&) = delete;

  /// One revolution. oneX and twoX in the model's probe order (probeNames()); NaN marks a probe
  /// that did not measure; twoX may be empty. Times must not decrease. Throws
  /// std::invalid_argument for a size mismatch, a time going back or a non-finite time/speed.
  TrackingStep add(double timeS,
                   double speedRpm,
                   const Eigen::VectorXcd& oneXM,
                   const Eigen::VectorXcd& twoXM = {});

  const std::vector<std::string>& probeNames() const;
  std::vector<std::string> planeNames() const;
  std::vector<std::string> stationNames() const;
  const UnbalanceTrackerSettings& settings() const { return m_settings; }
  bool learned() const { return m_learned; }
  /// Noise variance per probe in use [m^2].
  const Eigen::VectorXd& noiseVarianceM2() const { return m_R; }
  const UnbalanceKalmanFilter& filter() const { return *m_filter; }
  const PlaneInfluenceTable& influence() const { return *m_table; }
  /// Model unbalances that are not at a disk (left out of the prior).
  const std::vector<std::string>& notes() const { return m_notes; }

private:
  void finishLearning();
  void detect(TrackingStep& step, const UnbalanceFilterUpdate& update);
  void residuals(TrackingStep& step, const Eigen::VectorXcd& oneX, const Eigen::VectorXcd& twoX);
  void describe(TrackingStep& step) const;
  void reportSettled(TrackingStep& step);

  UnbalanceTrackerSettings m_settings;
  std::unique_ptr<LiveResponseModel> m_twin;
  std::unique_ptr<PlaneInfluenceTable> m_table;
  std::unique_ptr<UnbalanceKalmanFilter> m_filter;
  InnovationCusum m_cusum;
  std::vector<double> m_planePositions, m_stationPositions;
  std::vector<std::string> m_planeNames, m_stationNames, m_notes;
  Eigen::VectorXd m_R;
  Eigen::MatrixXcd m_H;

  // Learning.
  bool m_learned = false, m_started = false;
  double m_t0 = 0.0, m_lastTime = 0.0;
  std::size_t m_index = 0;
  std::vector<Eigen::VectorXcd> m_learnY, m_learnY2;
  std::vector<Eigen::MatrixXcd> m_learnH;
  Eigen::VectorXcd m_uRef, m_mean2x;
  Eigen::VectorXd m_threshold1, m_threshold2;

  // Detection.
  Eigen::VectorXcd m_glrA;
  Eigen::MatrixXcd m_glrB;
  int m_holdOff = 0;
  double m_settleUntilS = -1e300;
  Eigen::VectorXd m_settleVariance;
  Eigen::VectorXcd m_uBeforeUpdate, m_uAtOnset;
  Eigen::VectorXd m_varAtOnset;
  std::optional<TrackingFinding> m_settling;
  Eigen::Index m_settlingPlane = 0;
  std::vector<int> m_run2x, m_quiet2x;
  std::vector<bool> m_active2x;
  std::vector<double> m_run2xStart;
  double m_onsetTime = 0.0;
};

} // namespace rotortwin::sim::estimation
