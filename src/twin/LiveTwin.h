#pragma once
/// Use case: the live twin. Follows a running rotor revolution by revolution from the live
/// stream's per-revolution vectors (signal::RevolutionVectors, RevolutionTracker.h) and gives,
/// per revolution, the twin's prediction at the measured speed, the residuals per probe and
/// order against thresholds learned from the healthy start of the run, the estimated unbalance
/// in every disk plane with its standard deviation, the estimated deflection at the disks and
/// bearings (no probe there), and findings (a change with its time, location and evidence).
/// The filter, its noise settings and the rules: docs/tracking-filter.md
/// (sim::estimation::UnbalanceTracker).
///
/// Channels are matched to the model's probes by name. A model probe the stream does not carry
/// is "not measured" in every revolution (the filter uses the others; notes() says so); a
/// stream channel the model has no probe for is ignored (notes() names it). Phasors follow the
/// project's convention: P = A e^{-i phi}, A zero-to-peak [m], phi the Bently phase lag; a
/// residual is measured minus twin.

#include "model/Rotor.h"
#include "signal/RevolutionVectors.h"
#include "sim/estimation/UnbalanceTracker.h"

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rotortwin::twin
{

/// Options of the live twin. Units as in the names (user units: um for probe levels, g mm for
/// unbalance, 1 g mm = 1e-6 kg m).
struct LiveTwinOptions
{
  /// Highest speed the twin is built for [rpm]; a revolution above it does not update.
  double maxSpeedRpm = 6000.0;
  /// Healthy reference at the start of the run: thresholds and noise are learned from it [s].
  double learningS = 60.0;
  /// Learn each probe's 1x noise from the healthy reference (else keep probeNoiseUm).
  bool learnNoise = true;
  /// Per-revolution 1x noise of a probe until learned [um].
  double probeNoiseUm = 1.0;
  /// Start from the model's unbalances (else from zero).
  bool priorFromModel = true;
  /// Starting uncertainty of each plane's unbalance [g mm].
  double initialStdGmm = 100.0;
  /// How fast the unbalance may drift [g mm per sqrt(s)].
  double driftGmmPerSqrtS = 0.01;
  /// Residual false-alarm probability per revolution and probe.
  double falseAlarmProbability = 1e-4;
  /// Lowest noise level and threshold [um].
  double residualFloorUm = 0.1;
  /// Change detector: alarm level of the CUSUM on the innovation, and its drift per probe.
  double cusumThreshold = 20.0;
  double cusumDriftPerProbe = 1.0;
  /// Uncertainty re-opened in a plane where a change is found [g mm].
  double resetStdGmm = 100.0;
  /// Revolutions the detector waits after a finding.
  int holdOffRevolutions = 3;
  /// Time after a change for the rotor to settle; the change is then reported settled [s].
  double settleS = 1.5;
  /// Share of the change one plane must explain to be named as its location [%].
  double locationSharePercent = 90.0;
  /// Revolutions below this speed do not update [rpm].
  double minimumSpeedRpm = 60.0;
  /// Revolutions a 2x residual must stay above its threshold to be a finding.
  int persistRevolutions = 5;
  /// Speed step of the twin's influence table [rpm].
  double influenceStepRpm = 0.5;
};

/// Throws std::invalid_argument naming the option (in the words of the list above) when a value
/// is out of range.
void checkLiveTwinOptions(const LiveTwinOptions& options);

/// One probe in one revolution.
struct LiveProbeResult
{
  std::string probe;
  /// False when the stream has no channel for this probe or its 1x was not finite.
  bool measured = false;
  /// 1x: measured, the healthy twin at the measured speed (while learning: the current
  /// estimate), and the tracked twin (this revolution's estimate) [m].
  std::complex<double> oneXM, twinOneXM, trackedOneXM;
  /// |measured - twin| [m], its threshold [m] (NaN while learning), exceeded.
  double oneXResidualM = 0.0, oneXThresholdM = 0.0;
  bool oneXExceeded = false;
  /// 2x: measured, the healthy reference (the linear twin has no 2x), residual, threshold.
  std::complex<double> twoXM, twinTwoXM;
  double twoXResidualM = 0.0, twoXThresholdM = 0.0;
  bool twoXExceeded = false;
};

/// The result of one revolution.
struct LiveTwinRevolution
{
  std::uint64_t index = 0;
  double timeS = 0.0, speedRpm = 0.0;
  /// Within the healthy reference (thresholds not learned yet).
  bool learning = true;
  /// False when the revolution did not update the estimate; note says why.
  bool updated = false;
  std::string note;
  std::vector<LiveProbeResult> probes;
  /// Estimated unbalance per disk plane (kg m inside; magnitudeKgM * 1e6 is g mm).
  std::vector<sim::estimation::PlaneEstimate> planes;
  /// Estimated deflection at the disks, then the bearings.
  std::vector<sim::estimation::StationDeflection> stations;
  /// Normalised innovation squared and the change detector's statistic.
  double innovationChiSquare = 0.0, cusum = 0.0;
  /// Findings raised at this revolution.
  std::vector<sim::estimation::TrackingFinding> findings;
};

class LiveTwin
{
public:
  /// Builds the twin for `rotor` (0.1-0.4 s on the RK 4 models: the reduced model; its influence
  /// table fills as the run reaches new speeds; run it off the GUI thread). Throws
  /// std::invalid_argument for a bad option (naming it) or a model without disks or probes,
  /// model::ModelError for an invalid model.
  explicit LiveTwin(const model::Rotor& rotor, LiveTwinOptions options = {});
  ~LiveTwin();
  LiveTwin(const LiveTwin&) = delete;
  LiveTwin& operator=(const LiveTwin&) = delete;

  /// One revolution. Throws std::invalid_argument when the revolution's probe names and vectors
  /// differ in number, when none of the model's probes is in it (naming both lists), or when
  /// its time goes back.
  LiveTwinRevolution add(const signal::RevolutionVectors& revolution);

  const LiveTwinOptions& options() const { return m_options; }
  const std::vector<std::string>& probeNames() const;
  std::vector<std::string> planeNames() const;
  std::vector<std::string> stationNames() const;
  bool learned() const;
  /// What the user should know about the match of stream and model (each said once).
  const std::vector<std::string>& notes() const { return m_notes; }
  const sim::estimation::UnbalanceTracker& tracker() const { return *m_tracker; }

private:
  void mapChannels(const std::vector<std::string>& channels);

  LiveTwinOptions m_options;
  std::unique_ptr<sim::estimation::UnbalanceTracker> m_tracker;
  /// For each model probe the index of its channel in the current channel list, or -1.
  std::vector<std::string> m_channels;
  std::vector<int> m_channelOfProbe;
  std::vector<std::string> m_notes;
  Eigen::VectorXcd m_oneX, m_twoX;
};

} // namespace rotortwin::twin
