#pragma once
/// The model side of the live views: the unbalance (1x) response of a rotor over a speed range
/// at its probes, and the deflection of every node at the operating speed, computed by the sim
/// library (sim::LiveResponseModel for live tuning; RotorAssembler and UnbalanceResponse for a
/// refined sweep). The workbench only converts the phasors it gets into what the views draw.

#include "model/Rotor.h"

#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace rotortwin::sim
{
class LiveResponseModel;
}

namespace rotortwin::workbench
{

struct SteadyStateRequest
{
  model::Rotor rotor;
  std::vector<double> speedsRpm;
  /// Speed of the orbits, the operating deflection and the compare table [rpm].
  double operatingSpeedRpm = 1200.0;
  /// Refine the speed grid around resonances (sweeps); off for live tuning's fixed grid.
  bool refine = false;
  /// Also compute the Campbell diagram (campbellSpeeds speeds over the range, campbellModes modes).
  bool campbell = true;
  int campbellSpeeds = 25;
  int campbellModes = 6;
};

struct SteadyStateResult
{
  std::vector<std::string> probeNames;
  std::vector<double> probeAnglesDeg;
  std::vector<double> speedsRpm;
  /// probePhasors[s][p]: reading of probe p at speed s, phasor P = A e^{-i phi} [m].
  std::vector<std::vector<std::complex<double>>> probePhasors;
  /// Resonance peaks found by the sweep: speed [rpm] of each probe's amplitude maximum.
  std::vector<double> peakSpeedsRpm;
  double operatingSpeedRpm = 0.0;
  /// Reading phasors of every probe at the operating speed.
  std::vector<std::complex<double>> operatingProbePhasors;
  /// x and y phasors of every node at the operating speed (operating deflection shape).
  std::vector<double> nodePositionsM;
  std::vector<std::complex<double>> nodeX;
  std::vector<std::complex<double>> nodeY;
  /// Campbell diagram over the request's speeds (damped frequencies of MAC-tracked modes) and
  /// the 1x critical speeds (sim::computeCampbell, sim::findCriticalSpeeds).
  struct CampbellLine
  {
    std::string whirl; ///< "forward", "backward", "planar", "torsional"
    std::vector<double> frequencyHz;
  };
  std::vector<double> campbellSpeedsRpm;
  std::vector<CampbellLine> campbellLines;
  std::vector<double> criticalSpeedsRpm;
  std::vector<double> criticalFrequenciesHz;
  /// Wall time of the computation [ms].
  double computeMs = 0.0;
  /// Empty on success; otherwise why there is no result (the model has no unbalance, ...).
  std::string error;
};

/// Runs the sim library. Never throws: problems are returned in result.error. A request with
/// refine uses sim::UnbalanceResponse's adaptive grid (peaks polished by golden-section search);
/// otherwise it is a one-shot SteadyStateSession.
SteadyStateResult computeSteadyState(const SteadyStateRequest& request);

/// Live tuning's computation: keeps one sim::LiveResponseModel between requests and applies the
/// difference to the previous rotor as parameter edits (bearing coefficients, disk masses and
/// inertias, unbalance magnitudes); it builds a new model only when the structure changes
/// (sim::LiveResponseModel::sameStructure: shaft, mesh, probes, number or position of disks,
/// bearings or unbalances) or a speed lies above the basis' range. The Campbell diagram and the
/// critical speeds are those of the reduced model (compact Campbell basis, critical speeds on
/// the whole reduced basis; accuracy in tests/response/LiveResponseModelTest.cpp), computed
/// with every request. Peaks are a parabola through the grid points around each maximum.
/// Not thread-safe: one compute at a time (LiveTuner runs one computation at a time).
class SteadyStateSession
{
public:
  SteadyStateSession();
  ~SteadyStateSession();
  SteadyStateSession(const SteadyStateSession&) = delete;
  SteadyStateSession& operator=(const SteadyStateSession&) = delete;

  /// Never throws: problems are returned in result.error (a bad value leaves the model as it
  /// was).
  SteadyStateResult compute(const SteadyStateRequest& request);
  /// How many times a model was built (structure changes, first request).
  int buildCount() const { return m_builds; }

private:
  std::unique_ptr<sim::LiveResponseModel> m_model;
  int m_builds = 0;
};

/// `count` speeds from `first` to `last` inclusive.
std::vector<double> linearSpeeds(double first, double last, int count);

} // namespace rotortwin::workbench
