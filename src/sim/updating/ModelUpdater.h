#pragma once
/// Model updating by sensitivities (Mottershead and Friswell, J. Sound Vib. 167(2), 1993):
/// Levenberg-Marquardt on weighted relative residuals with finite-difference sensitivities.
///
/// Parameters: any ParameterPath (bearing kxx, kyy, cxx, cyy, rotational stiffness, disk mass,
/// unbalance, ...), log-parametrised for positivity: value = nominal * exp(p), p starts at 0.
/// Targets and their residuals (each multiplied by its weight w):
///   frequency  (f_model - f_meas) / f_meas; the model mode is the one nearest f_meas among
///              the modes whose lateral motion is mostly along `direction` ("x", "y" or "any"),
///              at speedRpm (0 for a hammer test on the standing rotor)
///   damping    (zeta_model - zeta_meas) / zeta_meas, same mode matching (frequencyHz names the
///              mode)
///   vector     (R_model - R_meas) / |R_meas| as real and imaginary part, R the 1x phasor of the
///              model's unbalances at a probe and speed (HarmonicLoad.h phasor convention)
/// Step: (J^T J + lambda diag(J^T J)) dp = -J^T r, lambda adapted (x1/3 on success, x4 else),
/// within the log-parameter box |p| <= logBound (projected step; parameters at a bound with
/// the gradient pointing out are held for the step, so the others still move).
/// Uncertainty at the optimum: cov(p) = s^2 (J^T J)^-1 with s^2 = |r|^2 / (m - n) (m residuals,
/// n parameters; unavailable when m <= n), std(value) = value * std(p) (delta method). When
/// every target states its measurement sigma, cov(p) = (J^T S^-2 J)^-1 with S the residual
/// sigmas (known variance), which also serves m = n.
/// A parameter is reported as not identifiable when J has a near-zero singular value
/// (sigma_min < 1e-8 sigma_max, the parameter with the largest share of that singular vector) or
/// its relative standard deviation exceeds 1.

#include "model/Rotor.h"

#include <Eigen/Dense>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotortwin::sim
{
class IncrementalAssembly;
}

namespace rotortwin::sim::updating
{

struct UpdateTarget
{
  enum class Kind
  {
    Frequency,
    Damping,
    Vector
  };
  Kind kind = Kind::Frequency;
  double weight = 1.0;
  double speedRpm = 0.0;
  double frequencyHz = 0.0;  ///< Frequency: the target; Damping: names the mode
  double dampingRatio = 0.0; ///< Damping
  std::string direction = "any";
  std::string probe;       ///< Vector
  double amplitudeM = 0.0; ///< Vector, zero-to-peak
  double phaseDeg = 0.0;   ///< Vector, phase lag
  /// Standard deviation of the measured value (Hz for a frequency, - for a damping ratio, m for
  /// a vector's amplitude, complex), 0 when unknown. When every target states one, the
  /// parameter covariance uses these (known variance) instead of the residual variance.
  double sigma = 0.0;
  std::string label() const;
};

/// Parse a targets file: {"targets": [{"kind": "frequency", "frequency_hz": 36.042,
/// "direction": "x", "speed_rpm": 0, "weight": 1}, {"kind": "damping", "frequency_hz": 36,
/// "damping_ratio": 0.015, "direction": "x"}, {"kind": "vector", "probe": "X1", "speed_rpm":
/// 1200, "amplitude_m": 2.9e-5, "phase_deg": 40}]}; any target may add "sigma" (its measurement
/// standard deviation, UpdateTarget::sigma). Throws std::invalid_argument naming the file and
/// the JSON path.
std::vector<UpdateTarget> parseUpdateTargets(const std::string& jsonText,
                                             const std::string& fileName);

/// Where a running update is: reported by UpdateOptions::progress from the thread that runs it.
struct UpdateProgress
{
  /// Levenberg-Marquardt iterations completed (0: the start point has been evaluated and its
  /// sensitivities computed, nothing accepted yet); never decreases within a run.
  int iteration = 0;
  int maxIterations = 0;
  double cost = 0.0;       ///< |r|^2 at the current parameters (decreases with every iteration)
  double costBefore = 0.0; ///< |r|^2 of the start model
  /// Share of the iteration budget used, in [0, 1], never decreasing: the start point's
  /// Jacobian and each iteration (step and Jacobian) are one of maxIterations + 1 equal parts,
  /// advanced per parameter of the Jacobian; a converging run ends well below 1.
  double fraction = 0.0;
};

/// Thrown by ModelUpdater::run (and jacobian) when UpdateOptions::cancelRequested returns true.
/// run() is const and works on its own copies, so a cancelled run changes nothing: the updater,
/// its nominal rotor and any earlier UpdateResult stay as they were, and no partial result is
/// returned.
class UpdateCancelled : public std::runtime_error
{
public:
  explicit UpdateCancelled(int iterationsDone)
    : std::runtime_error("update: cancelled after " + std::to_string(iterationsDone) +
                         " iteration(s)")
    , m_iterations(iterationsDone)
  {
  }
  int iterationsDone() const { return m_iterations; }

private:
  int m_iterations = 0;
};

struct UpdateOptions
{
  int maxIterations = 50;
  /// Called after the start point's sensitivities (iteration 0), after every accepted
  /// Levenberg-Marquardt iteration and after each parameter of a Jacobian (same iteration, a
  /// larger fraction). Runs on the thread that runs the update; must be cheap and thread-safe
  /// towards whatever it touches. Empty: no reports.
  std::function<void(const UpdateProgress&)> progress;
  /// Polled before every residual evaluation of a trial step, once per LM iteration and once
  /// per parameter inside the Jacobian (both the modal and the vector loops); returning true
  /// makes the run throw UpdateCancelled at that point, i.e. within one model evaluation.
  /// Empty: never cancelled.
  std::function<bool()> cancelRequested;
  /// Vector-target sensitivities from one factorization per speed, dR/dp = Cp Z^-1 (dF/dp -
  /// dZ/dp Q) with dZ/dp, dF/dp by central differences of the (cheap) matrices; false: finite
  /// differences of whole solutions. Modal targets always use finite differences.
  bool analyticSensitivities = true;
  /// Log-parameter bounds: |p| <= logBound, i.e. value within nominal e^{-b} .. e^{b}
  /// (default b = ln 1e3). A step that would leave the box is projected onto it, and a
  /// parameter at its bound whose gradient points outwards is frozen for that step, so an
  /// unreachable target cannot drag a parameter to 0 or infinity while the others stall.
  double logBound = 6.907755278982137;
  double finiteDifferenceStep = 1e-5; ///< in log-parameter (vector targets, plain path)
  /// Central-difference step for frequency and damping targets, in log-parameter. The
  /// eigensolver's round-off (~1e-10 relative) over a 1e-5 step would put noise of 1e-5 into
  /// J, as large as a weak parameter's true sensitivity; at 1e-3 the truncation is ~1e-7.
  double modalFiniteDifferenceStep = 1e-3;
  double tolerance = 1e-10; ///< on the relative cost decrease and the step
  double initialLambda = 1e-3;
};

struct ParameterEstimate
{
  std::string path;
  double initial = 0.0;
  double value = 0.0;
  double standardDeviation = 0.0; ///< NaN when m <= n
  bool identifiable = true;
};

struct UpdateResult
{
  std::vector<ParameterEstimate> parameters;
  Eigen::MatrixXd correlation;
  std::vector<std::string> targetLabels; ///< one per residual
  Eigen::VectorXd residualsBefore, residualsAfter;
  std::vector<double> modelBefore, modelAfter; ///< target quantities of the model (Hz, -, m)
  double costBefore = 0.0, costAfter = 0.0;    ///< |r|^2
  int iterations = 0;
  bool converged = false;
  std::vector<std::string> warnings;
  Eigen::VectorXd singularValues;
  model::Rotor updated;
};

class ModelUpdater
{
public:
  /// Throws std::invalid_argument for an invalid path, no parameters or no targets, a target
  /// naming a probe the model lacks, or non-positive target values.
  ModelUpdater(model::Rotor rotor,
               std::vector<std::string> parameterPaths,
               std::vector<UpdateTarget> targets);

  /// The fit from the nominal model. Cancellation (options.cancelRequested) throws
  /// UpdateCancelled instead of returning a partial result; progress goes to options.progress.
  UpdateResult run(const UpdateOptions& options = {}) const;
  /// The weighted residual vector at log-parameters p (size residualCount()).
  Eigen::VectorXd residuals(const Eigen::VectorXd& p, std::vector<double>* modelValues) const;
  Eigen::Index residualCount() const;
  /// d r / d p at p (residualCount() x parameters), r0 = residuals(p). Polls
  /// options.cancelRequested per parameter (throws UpdateCancelled with 0 iterations).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& p,
                           const Eigen::VectorXd& r0,
                           const UpdateOptions& options = {}) const;
  /// Vector targets without re-meshing (IncrementalAssembly.h) when every parameter allows it
  /// (default on); off: re-mesh and dense solve per evaluation (the reference path).
  void setFastAssembly(bool enabled) { m_fastAssembly = enabled && m_incremental != nullptr; }
  bool fastAssembly() const { return m_fastAssembly; }
  model::Rotor rotorAt(const Eigen::VectorXd& p) const;

private:
  model::Rotor m_rotor;
  std::vector<std::string> m_paths;
  std::vector<double> m_nominal;
  std::vector<UpdateTarget> m_targets;
  std::shared_ptr<const IncrementalAssembly> m_incremental;
  bool m_fastAssembly = false;

  enum class Select
  {
    All,
    Vectors,
    Modes
  };
  /// jacobian() with a report after each parameter: share of the Jacobian done, in (0, 1].
  Eigen::MatrixXd jacobianReporting(const Eigen::VectorXd& p,
                                    const Eigen::VectorXd& r0,
                                    const UpdateOptions& options,
                                    const std::function<void(double)>& onShare) const;
  Eigen::VectorXd residualsOf(const Eigen::VectorXd& p,
                              std::vector<double>* modelValues,
                              Select select) const;
};

/// The result as JSON text (parameters with std, correlation, residuals, warnings).
std::string updateResultJson(const UpdateResult& result);

} // namespace rotortwin::sim::updating
