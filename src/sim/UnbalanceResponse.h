#pragma once
/// Harmonic response of an assembled rotor over speed: the model's unbalances (or any set of
/// HarmonicLoads at 1x, 2x, ...) read at every probe, on an adaptive speed grid (SpeedGrid.h),
/// with the resonance peaks located. Phasors follow HarmonicLoad.h: reading = Re(R e^{i n Omega
/// t}), reported as amplitude |R| (zero-to-peak, m) and phase lag -arg R (deg, 0..360).
///
/// By default the solve runs on a reduced basis (ResponseBasis: the undamped modes below
/// cutoffFactor times the highest excitation frequency, at least minModes, plus one static
/// correction vector per load pattern and per bearing DOF, and the coupling corrections of
/// ResponseBasis.h for the gyroscopic and damping forces of the kept modes); `reduced = false`
/// solves the full system at each speed. A reduced sweep corrects every point by one residual
/// flexibility step on the full model and carries the estimated truncation error of what it
/// returns (HarmonicResponseSolver::correctedOutputsAt at every point, the largest kept).

#include "sim/HarmonicLoad.h"
#include "sim/HarmonicResponse.h"
#include "sim/ResponseBasis.h"
#include "sim/SpeedGrid.h"

#include <memory>
#include <string>
#include <vector>

namespace rotortwin::sim
{

class RotorAssembler;

struct UnbalanceResponseOptions
{
  bool refine = true;
  bool reduced = true;
  /// Modes in the basis; zero chooses by cutoffFactor.
  int modeCount = 0;
  double cutoffFactor = 3.0;
  int minModes = 8;
  /// Insert points at critical-speed estimates from the reduced system's eigenvalues.
  bool resonanceHints = true;
  SpeedGridOptions grid;
};

struct ProbePeak
{
  std::size_t probe = 0;
  double speedRpm = 0.0;
  double amplitudeM = 0.0;
  double phaseDeg = 0.0;
};

/// The response at one order over the (refined) speed grid.
struct HarmonicSweep
{
  int order = 1;
  std::vector<double> speedsRpm;
  std::vector<bool> added;       ///< point inserted by refinement
  Eigen::MatrixXcd probePhasors; ///< speeds x probes [m]
  std::vector<ProbePeak> peaks;  ///< ascending speed
  /// Largest estimated relative truncation error of the returned phasors over the grid and the
  /// peak searches (0 for a full solve), and the speed where it occurs [rpm].
  double truncationError = 0.0;
  double truncationErrorSpeedRpm = 0.0;

  double amplitudeM(Eigen::Index speed, Eigen::Index probe) const
  {
    return amplitudeOf(probePhasors(speed, probe));
  }
  double phaseDeg(Eigen::Index speed, Eigen::Index probe) const
  {
    return phaseLagDegOf(probePhasors(speed, probe));
  }
};

class UnbalanceResponse
{
public:
  /// loads: the harmonic loads (unbalanceLoads(rotor) for the unbalance response).
  /// maxSpeedRpm: the highest speed to be swept (sizes the reduced basis). The assembler must
  /// outlive this object. Throws std::invalid_argument for a bad load or an empty load set.
  UnbalanceResponse(const RotorAssembler& assembler,
                    std::vector<HarmonicLoad> loads,
                    double maxSpeedRpm,
                    UnbalanceResponseOptions options = {});
  ~UnbalanceResponse();

  /// One sweep per order present in the loads, over the given speeds [rpm] (refined when the
  /// options say so). Speeds must be finite and >= 0.
  std::vector<HarmonicSweep> sweep(const std::vector<double>& speedsRpm) const;

  const std::vector<std::string>& probeNames() const { return m_probeNames; }
  const HarmonicResponseSolver& solver() const { return *m_solver; }
  /// Basis size (0 when solving the full system) and its mode and correction counts.
  Eigen::Index basisSize() const { return m_basis.size(); }
  const ResponseBasis& basis() const { return m_basis; }

private:
  const RotorAssembler& m_assembler;
  UnbalanceResponseOptions m_options;
  std::vector<std::string> m_probeNames;
  ResponseBasis m_basis;
  std::unique_ptr<HarmonicResponseSolver> m_solver;
};

/// Static-correction load patterns at the bearings: a unit load on every bearing DOF with a
/// non-zero stiffness or damping at any table speed. With them the reduced basis carries the
/// local deformation that the bearing damping imposes on the damped modes (non-proportional
/// damping), which the undamped modes alone miss near the critical speeds.
std::vector<Eigen::VectorXd> bearingCorrectionLoads(const RotorAssembler& assembler);

/// The probe rows of an assembled rotor (p x n) and their names, in model order.
Eigen::MatrixXd probeRows(const RotorAssembler& assembler, std::vector<std::string>* names);

} // namespace rotortwin::sim
