#pragma once
/// Fitting the twin to a measured 1X run-up (Bode/polar data of one probe channel).
///
/// The measured 1X vector at speed Omega_k (project phasor convention, HarmonicLoad.h) is
/// modelled as
///     P_k = sum_d U_d h_d(Omega_k) + r,
///     h_d = cos(a) h_d,x + sin(a) h_d,y,
/// with U_d = m e exp(i phi) the residual unbalance of disk d (complex, kg m, phase from +x
/// towards +y at the keyphasor pulse; model/Rotor.h), h_d the response at the probe's node to a
/// unit forward unbalance at the disk, a the channel's direction (degrees from +x towards +y),
/// and r the 1X runout vector of a raw, not runout-compensated channel (constant in amplitude
/// and phase: the probe track's mechanical and electrical runout turns with the shaft).
///
/// The structural parameters theta (bearing coefficients by ParameterPath, log-scaled; the
/// modal damping ratio, log-scaled; disk positions within a tolerance; optionally the channel
/// direction) enter nonlinearly; U_d and r enter linearly. The fit is a separable
/// (variable projection) least squares (Golub and Pereyra, SIAM J. Numer. Anal. 10, 1973): for
/// each theta the linear parameters are the weighted complex least-squares solution, and
/// Levenberg-Marquardt (Marquardt 1963; steps as in ModelUpdater.h) moves theta on the
/// projected residual, within the box of each parameter.
/// Residual k: w_k (P_k - model_k), real and imaginary part, with w_k = 1 / sqrt(|P_k|^2 +
/// floor^2): relative near the peaks, absolute (per floor) where the signal is at the noise.
/// Uncertainty at the optimum: cov = s^2 (J^T J)^-1 over all parameters (theta and the real
/// and imaginary parts of U_d and r, J at fixed linear parameters), s^2 = |r|^2 / (m - n);
/// standard deviations by the delta method (log-scaled: value * std(p); magnitudes and phases
/// of complex parameters from their 2 x 2 covariance).
///
/// The response is solved on a reduced basis (ResponseBasis: the undamped modes below 3 times
/// the highest speed, at least 8, plus static corrections for the disk loads and the bearings).

#include "model/Rotor.h"

#include <Eigen/Dense>

#include <complex>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace rotortwin::sim::updating
{

/// One measured 1X vector of a run-up.
struct RunUpSample
{
  double speedRpm = 0.0;
  std::complex<double> phasorM; ///< project convention, metres zero-to-peak
};

struct RunUpFitSettings
{
  /// The model probe at the channel's plane; its position is where the model is read.
  std::string probe = "X1";
  /// Channel direction [deg from +x towards +y]; NaN: the probe's angle in the model.
  double channelAngleDeg = std::numeric_limits<double>::quiet_NaN();
  /// Fit the channel direction within +- channelAngleBoundDeg of its start.
  bool fitChannelAngle = false;
  double channelAngleBoundDeg = 45.0;
  /// Fit the 1X runout vector (a raw channel); false: the data are runout-compensated.
  bool fitRunout = true;
  /// Log-scaled parameter paths (ParameterPath.h), each within start e^{+-logBound}.
  std::vector<std::string> paths = { "bearings/*/kxx_n_per_m", "bearings/*/kyy_n_per_m" };
  double logBound = 2.302585092994046; ///< ln 10
  /// Fit the modal damping ratio (log-scaled, from modalDampingStart when the model has none).
  bool fitModalDamping = true;
  double modalDampingStart = 0.01;
  /// Disk positions move within +- this [m] of the model's; 0 holds them.
  double diskPositionToleranceM = 0.0;
  /// Amplitude floor of the weights [m].
  double amplitudeFloorM = 0.5e-6;
  /// Fit the 1X through the run-up at its measured rate (RunUpFit::transientResponses, the
  /// samples being the run-up's revolutions in time order) instead of the steady state. The
  /// linear parameters are fitted on the synchronous part a (the conjugate leakage b, below 1 %
  /// of the peak in tests/faults/RunUpFitTest.cpp, is left out of the fit, kept in predictions).
  bool transient = false;
  /// Integration steps per revolution of the transient fit.
  int transientSamplesPerRevolution = 64;
  int maxIterations = 40;
  /// Called after each accepted iteration with (iteration, cost); may be empty.
  std::function<void(int, double)> progress;
};

struct FittedValue
{
  std::string name;
  std::string unit;
  double initial = 0.0;
  double value = 0.0;
  double standardDeviation = 0.0; ///< NaN when not available
  /// The value ended on its bound (the data pull it further; its deviation is then local).
  bool atBound = false;
};

struct RunUpFitResult
{
  /// The nominal rotor with the fitted structural values, the residual unbalances as its
  /// unbalances (one per disk, at the disk), the channel direction on the fitted probe.
  model::Rotor fitted;
  std::vector<FittedValue> values; ///< structural parameters, then U_d and r (magnitude, phase)
  std::vector<std::complex<double>> unbalancesKgM; ///< per disk
  std::complex<double> runoutM;
  double channelAngleDeg = 0.0;
  std::vector<std::complex<double>> modelAtSamples;
  double costBefore = 0.0, costAfter = 0.0;
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;
  Eigen::MatrixXd correlation; ///< over all real parameters, in the order of `values` parts
};

class RunUpFit
{
public:
  /// Throws std::invalid_argument for no samples, a probe the model lacks, a model without
  /// disks, or a bad path.
  RunUpFit(model::Rotor nominal, std::vector<RunUpSample> samples, RunUpFitSettings settings);
  ~RunUpFit();
  RunUpFit(const RunUpFit&) = delete;
  RunUpFit& operator=(const RunUpFit&) = delete;

  RunUpFitResult run() const;

  /// Responses at a probe's position to a unit forward unbalance (1 kg m, phase 0) at each disk:
  /// x and y displacement phasors, speeds x disks. The model's modal damping ratio is applied
  /// to the kept modes of the reduced basis (the static corrections get none).
  struct DiskResponses
  {
    Eigen::MatrixXcd x, y;
  };
  static DiskResponses diskResponses(const model::Rotor& rotor,
                                     double positionM,
                                     const std::vector<double>& speedsRpm);
  /// The fitted model's 1X at the channel over speeds (sum of U_d h_d plus the runout).
  static std::vector<std::complex<double>> predict(const RunUpFitResult& result,
                                                   const std::string& probe,
                                                   const std::vector<double>& speedsRpm);

  /// The reduced basis of one evaluation, kept to be reused by nearby ones (the columns of a
  /// finite-difference Jacobian): a Ritz basis of the same mesh is a valid basis for a model
  /// with slightly other bearing coefficients or disk positions; it is exact where it was
  /// computed.
  struct BasisCache
  {
    Eigen::Index size = -1; ///< DOF count of the system it was computed for
    Eigen::MatrixXd vectors;
    int modeCount = 0;
  };
  /// diskResponses with a basis: `reuse` set and the cache of a system of the same size: its
  /// basis (modal damping on the kept columns by their Rayleigh quotients); otherwise a new
  /// basis, stored in `cache` when given.
  static DiskResponses diskResponses(const model::Rotor& rotor,
                                     double positionM,
                                     const std::vector<double>& speedsRpm,
                                     BasisCache* cache,
                                     bool reuse);

  /// The 1X a keyphasor-referenced tracker reads during a run-up that passes the resonances at
  /// its real rate, where the steady state (diskResponses) does not hold: the passage excites
  /// free vibration at the natural frequency, which rings on and beats with the 1X, so that
  /// past a lightly damped critical the per-revolution 1X shows ripples that no steady-state
  /// response has (acceleration through a critical speed: F. M. Lewis, Trans. ASME 54, 1932;
  /// G. Genta, Dynamics of Rotating Systems, Springer 2005, sec. 4.9).
  ///
  /// Speed profile: revolution k lasts 60 / N_k s (N_k its speed [rpm], as the keyphasor gives
  /// it), the shaft angle theta advances 2 pi per revolution at constant speed within it. The
  /// reduced model of diskResponses (same basis, modal damping and gyroscopic term Omega G per
  /// revolution) is integrated by Newmark's average-acceleration rule, samplesPerRevolution
  /// steps per revolution, from the steady state at the first speed; the unbalance load is
  /// m e Omega^2 (cos theta, sin theta) (the tangential part m e dOmega/dt, below 0.1 % of it at
  /// an RK 4's run-up rate, is left out). Revolution k's 1X is 2 mean(x e^{-i theta}) over its
  /// samples (the campaign's tracker). The model is real and linear, so a unit forward
  /// unbalance per disk is simulated as one complex load, and the 1X of a reading for the
  /// complex unbalances U_d is sum_d (U_d a_kd + conj(U_d) b_kd): a the synchronous part (in
  /// the steady state the phasor of diskResponses), b what the non-synchronous ringing of the
  /// conjugate load leaks into the 1X (zero in the steady state). Reading: cos(a) x + sin(a) y.
  struct TransientResponses
  {
    Eigen::MatrixXcd a, b; ///< revolutions x disks
  };
  static TransientResponses transientResponses(const model::Rotor& rotor,
                                               double positionM,
                                               double channelAngleDeg,
                                               const std::vector<double>& revolutionRpm,
                                               int samplesPerRevolution = 128);
  /// The fitted model's 1X during the run-up of `revolutionRpm` (transientResponses with the
  /// fitted unbalances, plus the runout).
  static std::vector<std::complex<double>> predictTransient(
    const RunUpFitResult& result,
    const std::string& probe,
    const std::vector<double>& revolutionRpm);

private:
  static TransientResponses transientResponses(const model::Rotor& rotor,
                                               double positionM,
                                               double channelAngleDeg,
                                               const std::vector<double>& revolutionRpm,
                                               int samplesPerRevolution,
                                               BasisCache* cache,
                                               bool reuse);
  struct ReducedModel;
  static ReducedModel reducedModel(const model::Rotor& rotor,
                                   double positionM,
                                   double maxRpm,
                                   BasisCache* cache,
                                   bool reuse);
  struct Evaluation;
  /// `basis` (may be null): reuse its basis (`reuseBasis`) or store the new one there.
  Evaluation evaluate(const Eigen::VectorXd& p,
                      const Eigen::VectorXcd* fixedLinear,
                      BasisCache* basis = nullptr,
                      bool reuseBasis = false) const;
  model::Rotor rotorAt(const Eigen::VectorXd& p) const;
  double angleAt(const Eigen::VectorXd& p) const;

  model::Rotor m_nominal;
  std::vector<RunUpSample> m_samples;
  RunUpFitSettings m_settings;
  struct Parameter;
  std::vector<Parameter> m_parameters;
  double m_probePositionM = 0.0;
  double m_angleStartDeg = 0.0;
};

/// A resonance read from an amplitude curve as the README of the RK 4 campaign does it: the
/// largest amplitude within [fromRpm, toRpm], and the half-power points where the curve falls
/// to peak / sqrt 2 on either side (linear interpolation between samples);
/// dampingRatio = (upper - lower) / (2 peak speed). Half-power values are NaN when the curve
/// does not fall that far inside the data.
struct ResonanceFigures
{
  double peakRpm = 0.0;
  double peakAmplitude = 0.0;
  double lowerHalfPowerRpm = 0.0;
  double upperHalfPowerRpm = 0.0;
  double dampingRatio = 0.0;
};
ResonanceFigures resonanceFigures(const std::vector<double>& speedsRpm,
                                  const std::vector<double>& amplitudes,
                                  double fromRpm,
                                  double toRpm);

/// Centred moving average of a scalar series over `points` samples (fewer at the ends).
std::vector<double> movingAverage(const std::vector<double>& v, int points);

/// The figures a run-up fit is judged by, model against measurement.
///  - first: the resonance of the 15-point moving average of the amplitude at the samples'
///    speeds (how the campaign's README derives 1648 rpm and 0.040), the model's amplitude at
///    the same speeds treated the same way;
///  - second: the largest raw amplitude in the second window (measured per revolution; the
///    model on a 1 rpm grid);
///  - amplitude: rms of (|model| - |measured|) / |measured| over the samples; phase: rms of the
///    wrapped phase difference (deg); both against the raw per-revolution vectors and against
///    the 15-point moving vector average.
struct RunUpComparison
{
  ResonanceFigures measuredFirst, modelFirst;
  ResonanceFigures measuredSecond, modelSecond;
  ResonanceFigures modelFirstRaw; ///< the model's unsmoothed curve on a 1 rpm grid
  double amplitudeRmsRelative = 0.0, phaseRmsDeg = 0.0;
  double amplitudeRmsRelativeSmoothed = 0.0, phaseRmsDegSmoothed = 0.0;
  std::size_t samples = 0;
};
RunUpComparison compareRunUp(const RunUpFitResult& result,
                             const std::vector<RunUpSample>& samples,
                             const std::string& probe,
                             double firstFromRpm = 1500,
                             double firstToRpm = 1740,
                             double secondFromRpm = 1740,
                             double secondToRpm = 1800,
                             int smoothingPoints = 15);

/// compareRunUp with the model's 1X taken through the run-up at the samples' own rate
/// (RunUpFit::predictTransient; the samples are the run-up's revolutions in time order): the
/// per-revolution 1X a tracker reads, ringing past the critical included. The model's "raw"
/// and second-peak figures are read from the same per-revolution values.
RunUpComparison compareRunUpTransient(const RunUpFitResult& result,
                                      const std::vector<RunUpSample>& samples,
                                      const std::string& probe,
                                      double firstFromRpm = 1500,
                                      double firstToRpm = 1740,
                                      double secondFromRpm = 1740,
                                      double secondToRpm = 1800,
                                      int smoothingPoints = 15);

/// The notes a fitted model carries: what was fitted to what (`source` names the measurement),
/// every fitted value with its standard deviation, the stated assumptions, and the figures.
std::vector<std::string> runUpFitNotes(const RunUpFitResult& result,
                                       const RunUpComparison& comparison,
                                       const std::string& source,
                                       const std::string& probe,
                                       bool fittedChannelAngle);

/// Centred moving vector average over `points` samples (odd; fewer at the ends).
std::vector<std::complex<double>> movingVectorAverage(const std::vector<std::complex<double>>& v,
                                                      int points);

} // namespace rotortwin::sim::updating
