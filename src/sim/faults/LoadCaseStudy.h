#pragma once
/// The thesis' sensitivity study ("experimental modelling", Johansen 2018) as one action: load
/// cases that scale model parameters by increments (1.05 ... 1.30), each solved with the
/// steady-state harmonic solver (ProbeReceptance.h) instead of a 300 s time simulation.
///
/// Response: the 1x probe amplitudes (zero-to-peak, m) of the model's unbalances at one speed.
/// Error per channel against a measured run: (A_model - A_meas) / A_meas * 100 %.
/// Thesis load cases (bearing index 0 is "bearing 1", the outboard bearing far from the motor,
/// as in models/rk4-thesis.rotor.json; index 1 is "bearing 2"):
///   LC1  every bearing, kxx and kyy together (k1 = k2)
///   LC2  bearing 1 kxx      LC3  bearing 2 kxx
///   LC4  bearing 1 kyy      LC5  bearing 2 kyy
/// Any other case scales any set of ParameterPath's.
///
/// Fast path: a case whose paths are all bearing coefficients (or unbalance magnitude/phase)
/// changes neither the mesh nor the shaft and disk matrices, so the shaft is assembled once and
/// only the bearing stamps (BearingElement.h) are added to the fixed sparse dynamic stiffness at
/// the study speed, which is then factorized sparsely (SparseHarmonicSolver.h). Other cases
/// re-assemble the rotor. runItemPlain() is the reference path (re-mesh, dense LU).
///
/// Work items for sharding (Shard.h): item 0 is the baseline (every factor 1), then case c at
/// increment j is item 1 + c * increments + j.

#include "model/Rotor.h"
#include "sim/SparseHarmonicSolver.h"
#include "sim/faults/Shard.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotortwin::sim
{
class RotorAssembler;
}

namespace rotortwin::sim::faults
{

struct LoadCase
{
  std::string name;
  std::string description;
  /// ParameterPath texts, all scaled by the same factor.
  std::vector<std::string> paths;
};

/// LC1..LC5 for a model with two bearings; throws std::invalid_argument otherwise.
std::vector<LoadCase> thesisLoadCases(const model::Rotor& rotor);
/// One thesis case by name ("LC1".."LC5").
LoadCase thesisLoadCase(const model::Rotor& rotor, const std::string& name);
/// 1.05, 1.10, ..., 1.30.
std::vector<double> thesisIncrements();

/// Measured 1x amplitudes per probe (zero-to-peak, m), at one speed.
struct MeasuredAmplitudes
{
  double speedRpm = 0.0;
  std::vector<std::string> probes;
  std::vector<double> amplitudeM;
};

/// The digest's 20 Hz (1200 rpm) run: X1 0.029, X2 0.052, X3 0.0123, Y1 0.028, Y2 0.049,
/// Y3 0.0149 mm. The thesis calls them "average displacement peaks"; they are read here as
/// zero-to-peak amplitudes (the peak of the time trace), which is how the thesis compared them
/// with its model's amplitude. Halve them if they were peak-to-peak.
MeasuredAmplitudes digestMeasured20Hz();

struct SweepConfig
{
  double speedRpm = 1200.0;
  std::vector<LoadCase> cases;
  std::vector<double> increments;
};

struct SweepItem
{
  std::size_t index = 0;
  double factor = 1.0;
  std::ptrdiff_t caseIndex = -1; ///< -1 for the baseline
  std::vector<double> amplitudeM;
  std::vector<double> phaseDeg;
};

struct TornadoRow
{
  std::string caseName;
  /// Change of each probe amplitude at the lowest and at the highest increment, % of baseline.
  std::vector<double> lowChangePercent, highChangePercent;
  double swingPercent = 0.0; ///< max over probes of |highChangePercent|
};

struct SweepResult
{
  SweepConfig config;
  std::vector<std::string> probes;
  std::vector<SweepItem> items; ///< every item, by index
  std::optional<MeasuredAmplitudes> measured;
  /// errorPercent[item][probe]: (A_model - A_meas)/A_meas*100; NaN where no measured probe.
  std::vector<std::vector<double>> errorPercent;
  std::vector<TornadoRow> tornado; ///< descending swing
};

class LoadCaseStudy
{
public:
  /// Throws std::invalid_argument for an invalid parameter path, no increments, a
  /// non-positive increment or speed.
  LoadCaseStudy(model::Rotor rotor, SweepConfig config);

  std::size_t itemCount() const;
  SweepItem runItem(std::size_t index) const;
  /// The same item by the reference path: re-mesh, re-assemble, dense LU (for tests).
  SweepItem runItemPlain(std::size_t index) const;
  /// True when case c takes the fast path (bearing / unbalance parameters only).
  bool caseIsFast(std::size_t c) const { return m_caseFast.at(c); }
  /// The items this shard owns, ascending index.
  std::vector<SweepItem> run(const Shard& shard = {}) const;
  const SweepConfig& config() const { return m_config; }
  const std::vector<std::string>& probeNames() const { return m_probes; }

private:
  model::Rotor m_rotor;
  SweepConfig m_config;
  std::vector<std::string> m_probes;
  /// Fast path state: the base assembler, probe rows, Z without bearings at the study speed.
  std::shared_ptr<const RotorAssembler> m_assembler;
  Eigen::MatrixXcd m_probeRows;
  SparseMatrixC m_zNoBearings;
  std::vector<bool> m_caseFast;

  model::Rotor scaledRotor(std::size_t index, SweepItem& item) const;
};

/// Errors and tornado from a complete item set (throws std::invalid_argument when items are
/// missing or duplicated). The same function finishes an unsharded run and a merge.
SweepResult finishSweep(const SweepConfig& config,
                        std::vector<std::string> probes,
                        std::vector<SweepItem> items,
                        const std::optional<MeasuredAmplitudes>& measured);

/// JSON documents. A shard document ("kind": "sweep-shard") holds the config and its items; a
/// result document ("kind": "sweep") adds errors and the tornado table.
std::string sweepShardJson(const SweepConfig& config,
                           const std::vector<std::string>& probes,
                           const std::vector<SweepItem>& items,
                           const Shard& shard,
                           const std::optional<MeasuredAmplitudes>& measured);
std::string sweepResultJson(const SweepResult& result);
/// CSV: one row per item: case, factor, per probe amplitude [mm] and error [%].
std::string sweepResultCsv(const SweepResult& result);

/// Merge shard documents (text of each, with their file names for errors) of a sweep into the
/// result; throws std::invalid_argument when configs differ, items are missing or duplicated.
SweepResult mergeSweepShards(const std::vector<std::string>& texts,
                             const std::vector<std::string>& fileNames);

} // namespace rotortwin::sim::faults
