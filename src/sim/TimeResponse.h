#pragma once
/// Time response of the linear rotor at a constant spin speed Omega:
///     M q'' + (C + Omega G) q' + K q = f(t) = B u(t)      (RotorSystem.h signs)
/// integrated by the exact state-space discretisation (StateSpaceIntegrator) or Newmark's
/// average-acceleration method (NewmarkIntegrator), on the full system or on a reduced basis
/// Phi (ResponseBasis, q = Phi p, p'' + ... = Phi^T B u). Outputs are the probe readings sampled
/// at the requested rate; the integration step is 1 / (rate * substeps).

#include "sim/HarmonicLoad.h"
#include "sim/ResponseSystem.h"
#include "sim/StateSpaceIntegrator.h"
#include "sim/TimeSignals.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace rotortwin::sim
{

class RotorAssembler;

enum class TimeIntegration
{
  StateSpace,
  Newmark
};

/// f(t) = distribution * u(t).
struct TimeForcing
{
  Eigen::MatrixXd distribution; ///< n x m
  InputFunction inputs;
};

/// The harmonic loads at constant speed as a time forcing: f(t) = sum_n Re(F_n(Omega) e^{i n
/// Omega t}), realised as columns [Re F_n, Im F_n] with inputs [cos n Omega t, -sin n Omega t].
TimeForcing harmonicTimeForcing(const std::vector<HarmonicForcing>& forcing, double omegaRadPerS);

struct TimeResponseOptions
{
  TimeIntegration method = TimeIntegration::StateSpace;
  StateSpaceIntegrator::Hold hold = StateSpaceIntegrator::Hold::First;
  int substeps = 1;
  /// Initial displacement and velocity of the full system (empty: rest). With a reduced basis
  /// they are projected: p0 = Phi^T M q0.
  Eigen::VectorXd q0, v0;
};

class TimeResponse
{
public:
  /// outputRows: p x n probe rows of the full system; basis n x r or empty for the full system.
  TimeResponse(const ResponseSystem& system,
               double omegaRadPerS,
               Eigen::MatrixXd outputRows,
               Eigen::MatrixXd basis = {});

  /// Throws std::invalid_argument for a non-positive duration or rate, or a forcing of the
  /// wrong size.
  TimeSignals run(const TimeForcing& forcing,
                  double durationS,
                  double sampleRateHz,
                  const TimeResponseOptions& options = {}) const;

  Eigen::Index workingSize() const { return m_M.rows(); }

private:
  Eigen::MatrixXd m_M, m_D, m_K, m_out, m_basis, m_fullMass;
};

/// A constant-speed unbalance run of an assembled rotor (the `simulate` command).
struct RotorSimulationOptions
{
  double speedRpm = 0.0;
  double durationS = 1.0;
  double sampleRateHz = 1000.0;
  /// Modes in the reduced basis; < 0 chooses (modes below 3 Omega, at least 8, plus static
  /// corrections for the unbalances and bearings); 0 integrates the full system.
  int modeCount = -1;
  TimeIntegration method = TimeIntegration::StateSpace;
  int substeps = 1;
};

struct RotorSimulation
{
  TimeSignals traces;
  std::vector<std::string> probeNames;
  Eigen::Index systemSize = 0;
  Eigen::Index basisSize = 0; ///< 0 when the full system was integrated
  /// Estimated relative truncation error of the reduced basis for the steady-state part of the
  /// run (HarmonicResponseSolver::truncationErrorAt at the run speed, largest over the orders);
  /// 0 when the full system was integrated.
  double truncationErrorEstimate = 0.0;
};

RotorSimulation simulateUnbalance(const RotorAssembler& assembler,
                                  const RotorSimulationOptions& options);

} // namespace rotortwin::sim
