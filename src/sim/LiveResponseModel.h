#pragma once
/// The steady-state response of a rotor kept ready for parameter edits (live tuning): built once
/// from a rotor, it takes edits of bearing coefficients, disk masses and inertias and unbalance
/// magnitudes and phases, and returns after each edit
///   - the 1x (nx) unbalance response at every probe over a speed grid and at the operating
///     speed, with the operating deflection shape (x, y phasors of every node);
///   - the Campbell diagram (damped frequencies of MAC-tracked modes) over a speed grid;
///   - the critical speeds where a tracked mode meets the n x line.
///
/// Equation of motion and signs as in RotorSystem.h (lateral DOFs only, no torsion):
///     M q'' + (C + Omega G) q' + K q = f,   phasors as in HarmonicLoad.h.
///
/// What is reused between edits: the shaft's assembled matrices and the reduced basis Phi (n x r,
/// ResponseBasis): the undamped modes below cutoffFactor x the highest excitation frequency (at
/// least minModes), with static correction vectors K_0^-1 e for a unit load on every DOF of every
/// bearing node and every disk node and for the unbalance load pattern. The corrections make the
/// basis exact for a static load whatever the bearing coefficients are (the change of the static
/// solution, K_0^-1 dK x, lies in the span of K_0^-1 e at the bearing DOFs) and keep it accurate
/// dynamically when a coefficient changes by a decade either way (tests/response); a disk's mass
/// or inertia change is covered in the same way by the disk-node corrections. Projected once:
///     M_r = Phi^T M_shaft+disks Phi,  G_r, K_r,shaft, C_r,shaft,
/// and the rows Phi_b (4 x r) at each bearing and Phi_d at each disk. An edit then costs only
///     K_r(Omega) = K_r,shaft + sum_b Phi_b^T K_b(Omega) Phi_b   (likewise C_r),
///     M_r = M_r,0 + sum_d Phi_d^T (M_d - M_d,0) Phi_d           (likewise G_r),
/// always rebuilt from the stored parts in a fixed order, so the same parameters give the same
/// numbers to the last bit (undo restores the result exactly).
///
/// Per request: the sweep solves the r x r complex system (K_r - (n Omega)^2 M_r
/// + i n Omega (C_r + Omega G_r)) p = Phi^T F(Omega) per speed. The Campbell diagram solves the
/// 2r x 2r first-order eigenproblem of the same reduced model per speed (MacTracking.h); the
/// critical speeds are bracketed on the Campbell grid and refined by Illinois regula falsi, the
/// tracked mode at each trial speed continued by nonlinear inverse iteration on
/// Q(lambda) = lambda^2 M_r + lambda (C_r + Omega G_r) + K_r (one r x r solve per step; a full
/// eigen solve with MAC matching when the iteration does not converge to the same mode).
/// Campbell and critical speeds are therefore those of the reduced model, not polished on the
/// full one; tests/response/LiveResponseModelTest.cpp states how close they are.

#include "model/Rotor.h"
#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"

#include <Eigen/Dense>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace rotortwin::sim
{

struct LiveResponseSettings
{
  /// Highest spin speed that will be requested [rpm]: sizes the basis. A request above it
  /// throws (build a new model with a larger value).
  double maxSpeedRpm = 6000.0;
  /// Modes kept: natural frequency below cutoffFactor x max order x maxSpeed, at least minModes.
  double cutoffFactor = 3.0;
  int minModes = 8;
  /// Element length for the mesher; <= 0 uses the rotor's.
  double maxElementLengthM = 0.0;
};

struct LiveResponseRequest
{
  /// Sweep speeds [rpm], finite and >= 0 (sorted and de-duplicated by the model).
  std::vector<double> speedsRpm;
  double operatingSpeedRpm = 1200.0;
  /// Polish each probe's amplitude maxima by golden-section search on the response (about 45
  /// extra solves per peak); otherwise a parabola through the three grid points around it.
  bool polishPeaks = false;
  /// Campbell speeds [rpm] (empty: no Campbell and no critical speeds); 0 is analysed at
  /// 0.01 rpm (campbellAnalysisSpeed).
  std::vector<double> campbellSpeedsRpm;
  std::size_t campbellModes = 6;
  std::size_t extraCandidates = 4;
  /// Solve the Campbell eigenproblems on a compact basis inside the reduced one (the lowest
  /// campbellModes + extraCandidates undamped modes of the current reduced model plus the
  /// static responses to unit loads at the damped bearing DOFs), 2m x 2m instead of 2r x 2r;
  /// false: on the whole reduced basis. Critical speeds are refined on the whole reduced basis
  /// either way.
  bool compactCampbell = true;
  bool criticalSpeeds = true;
  std::vector<int> criticalOrders{ 1 };
  double criticalToleranceRpm = 0.01;
  /// Set by another thread to abandon a running request (checked between speeds); the result
  /// then has cancelled = true and whatever was complete.
  const std::atomic<bool>* cancel = nullptr;
};

struct LivePeak
{
  std::size_t probe = 0;
  double speedRpm = 0.0;
  double amplitudeM = 0.0;
};

/// The twin's response to a unit unbalance in each disk plane at one spin speed, from the reduced
/// model: column d is the 1x phasor response to a forward unbalance of 1 kg m at phase 0 at disk
/// d (F = Omega^2 (e_x - i e_y) at the disk node, HarmonicLoad.h), so an unbalance m e at phase
/// phi in every plane, u_d = m e e^{i phi}, gives the probe phasors R = probes * u. The basis
/// holds static corrections for unit loads at every disk node, so this is as accurate as the
/// model's own unbalance response.
struct PlaneInfluence
{
  double speedRpm = 0.0;
  /// probes x disks [m per kg m], reading phasors r(t) = Re(R e^{i Omega t}).
  Eigen::MatrixXcd probes;
  /// stations x disks [m per kg m]: x and y phasors at the stations, the disks first (model
  /// order), then the bearings (model order).
  Eigen::MatrixXcd stationX, stationY;
};

struct LiveResponse
{
  std::vector<double> speedsRpm;
  /// speeds x probes: reading phasor R of each probe, r(t) = Re(R e^{i Omega t}) [m].
  Eigen::MatrixXcd probePhasors;
  std::vector<LivePeak> peaks;
  double operatingSpeedRpm = 0.0;
  Eigen::VectorXcd operatingProbePhasors;
  /// x and y phasors of every node at the operating speed [m] (node order of the mesh).
  Eigen::VectorXcd operatingNodeX, operatingNodeY;
  CampbellDiagram campbell;
  std::vector<CriticalSpeed> criticalSpeeds;
  /// Wall time of each part [ms].
  double responseMs = 0.0, campbellMs = 0.0, criticalMs = 0.0;
  bool cancelled = false;
};

class LiveResponseModel
{
public:
  /// Meshes, assembles and builds the basis. Throws model::ModelError for an invalid rotor and
  /// std::invalid_argument when it has no unbalance or no probe.
  explicit LiveResponseModel(const model::Rotor& rotor, LiveResponseSettings settings = {});
  ~LiveResponseModel();
  LiveResponseModel(const LiveResponseModel&) = delete;
  LiveResponseModel& operator=(const LiveResponseModel&) = delete;

  /// True when b differs from a only in what this class takes as edits (bearing coefficients and
  /// tables, disk masses and inertias, unbalance magnitudes and phases, names); anything else
  /// (shaft, materials, mesh, probes, the number or position of disks, bearings or unbalances)
  /// needs a new model.
  static bool sameStructure(const model::Rotor& a, const model::Rotor& b);

  /// Edits (throw std::invalid_argument naming the item and field for a bad value, an index out
  /// of range or a moved position; the model is then unchanged).
  void setBearing(std::size_t index, const model::Bearing& bearing);
  void setDisk(std::size_t index, const model::Disk& disk);
  void setUnbalance(std::size_t index, const model::Unbalance& unbalance);
  /// Applies every difference between the current parameters and `rotor`. Returns false (and
  /// changes nothing) when sameStructure is false; throws like the setters for a bad value.
  bool applyEdits(const model::Rotor& rotor);

  /// The rotor with the current parameters.
  const model::Rotor& rotor() const;
  const LiveResponseSettings& settings() const;
  bool covers(double speedRpm) const;
  const std::vector<std::string>& probeNames() const;
  const std::vector<double>& nodePositionsM() const;
  /// Size of the full (lateral) model and of the reduced basis.
  Eigen::Index fullSize() const;
  Eigen::Index reducedSize() const;

  /// The whole request: sweep, then Campbell, then critical speeds.
  LiveResponse evaluate(const LiveResponseRequest& request) const;
  /// The parts, for callers that schedule them separately (and the benchmark).
  void computeSweep(const LiveResponseRequest& request, LiveResponse& out) const;
  void computeCampbell(const LiveResponseRequest& request, LiveResponse& out) const;
  void computeCriticalSpeeds(const LiveResponseRequest& request, LiveResponse& out) const;

  /// Probe phasors at one spin speed (order 1) [m].
  Eigen::VectorXcd probePhasorsAt(double speedRpm) const;
  /// Response to a unit unbalance in each disk plane (see PlaneInfluence). Throws
  /// std::invalid_argument above the maximum speed or for a negative speed, std::runtime_error
  /// when the dynamic stiffness is singular.
  PlaneInfluence planeInfluenceAt(double speedRpm) const;
  /// Station names as in PlaneInfluence: the disks, then the bearings.
  std::vector<std::string> stationNames() const;

  /// The reduced model's state (defined in the .cpp; named here so that its mode source for the
  /// tracking routine, ModeTracking.h, can refer to it).
  struct Impl;

private:
  std::unique_ptr<Impl> m_impl;
};

} // namespace rotortwin::sim
