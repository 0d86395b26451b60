#pragma once
/// Use case: balance a rotor. Reads the measured 1X vectors of the runs a person makes at the
/// rig (vector tables, io/VectorTable.h: a reference run, trial runs, the state to balance),
/// builds the influence matrix by the chosen method (sim/balancing, docs/balancing.md) and plans
/// the correction: unbalance per plane with its standard deviation, screws per hole, residual,
/// the 1X expected after the correction at every probe and speed, ISO 21940-11 grades.
///
/// Methods:
///   "icm", "hybrid"  fitted to the trial runs when trial steps are given (the lab procedure),
///                    else the matrix of that method in the balancing calibration beside the
///                    model (trained on a campaign);
///   "model"          the twin alone, in the rig frame (from the calibration, as given, or
///                    fitted to trial runs);
///   "calibration"    the calibration's default method;
///   empty            "calibration" when there is one beside the model, else "model".
/// A matrix from the calibration was trained on responses to added masses: its reference vector
/// is subtracted and the unbalance found is the one added since that reference. A matrix fitted
/// here (or the twin's) gives the unbalance relative to a balanced rotor.

#include "model/Rotor.h"
#include "sim/balancing/BalancingPlan.h"
#include "sim/balancing/TrialWeight.h"

#include <atomic>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rotortwin::twin
{

/// A vector table and, optionally, the prefix of the run names of its rows to take.
struct BalancingStep
{
  std::string path;
  std::string run;
};

struct BalancingOptions
{
  model::Rotor rotor;
  /// Where the calibration beside the model is looked for (NAME.balancing.json).
  std::string modelPath;
  /// A calibration file to use instead of the one beside the model.
  std::string calibrationPath;
  std::string method;
  /// The lab procedure: the reference run and one trial run per trial weight.
  BalancingStep reference;
  std::vector<BalancingStep> trialSteps;
  std::vector<sim::balancing::TrialWeight> trials;
  /// The state to balance; an empty path means the reference run.
  BalancingStep state;
  /// Vectors subtracted from the state's (a reference run of a table of responses); empty: none.
  BalancingStep subtract;
  /// Disk names to balance on; empty: every disk of the model.
  std::vector<std::string> planes;
  /// The rig frame; empty: the calibration's, else against rotation at 0 deg.
  std::optional<sim::balancing::BalancingFrame> frame;
  /// Fit sense and keyphasor offset to the trial runs (needs trial runs).
  bool fitFrame = false;
  /// Probes to use (empty: all); per channel (probe, speed rounded to rpm): used and weight.
  std::vector<std::string> probes;
  std::map<std::pair<std::string, int>, std::pair<bool, double>> channelChoice;
  std::vector<double> screwMassesKg = sim::balancing::defaultScrewMassesKg();
  sim::balancing::HolePattern holes;
  int maxHolesPerPlane = 2;
};

struct BalancingResult
{
  std::string methodUsed;
  bool fromCalibration = false;
  std::string calibrationSource;
  std::vector<sim::balancing::BalancingChannel> channels; ///< of the matrix
  std::vector<std::string> channelsWithoutCalibration;    ///< "X1 at 1005 rpm"
  sim::balancing::BalancingPlan plan;
  sim::balancing::BalancingFrame frame;
  /// How the frame was set: "entered", "calibration", "fitted", "default".
  std::string frameSource;
  double twinGain = 1.0; ///< when fitted: measured over modelled response
  double rotorMassKg = 0.0;
  bool stateIsReference = false;
  /// Trial weights still on the rotor that the correction compensates (per plane).
  Eigen::VectorXcd leftOnKgM;
};

/// Thrown when the cancel flag was set.
struct BalancingCancelled : std::runtime_error
{
  BalancingCancelled()
    : std::runtime_error("cancelled")
  {
  }
};

/// Throws std::runtime_error (or std::invalid_argument) naming the file, run or field.
BalancingResult runBalancing(const BalancingOptions& options,
                             const std::atomic<bool>* cancel = nullptr);

/// The bookkeeping in words (English; the workbench words it in the user's language).
std::vector<std::string> bookkeepingLines(const BalancingOptions& options,
                                          const BalancingResult& result);

} // namespace rotortwin::twin
