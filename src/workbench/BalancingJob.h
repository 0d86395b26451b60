#pragma once
/// The Balancing panel's work, run on a worker thread: read the vector tables of the steps a
/// person follows at the rig (reference run, trial on plane 1, trial on plane 2, optionally a
/// later state), build the influence matrix by the chosen method and plan the correction
/// (sim/balancing). Plain data in and out; no widget is touched.

#include "model/Rotor.h"
#include "sim/balancing/BalancingPlan.h"
#include "sim/balancing/TrialWeight.h"

#include <QString>
#include <QStringList>

#include <atomic>
#include <map>
#include <utility>
#include <vector>

namespace rotortwin::workbench
{

/// One step of the procedure: a vector table and, optionally, the prefix of the run names of
/// its rows to take (a table of several runs, e.g. condition/speed/acquisition).
struct BalancingStep
{
  QString path;
  QString run;
};

struct BalancingJobInput
{
  model::Rotor rotor;
  QString modelPath; ///< where the balancing calibration beside the model is looked for
  /// "icm" (trial runs), "model" (twin alone), "hybrid" (twin + trial runs), "calibration"
  /// (the matrices trained on a campaign and shipped beside the model).
  QString method = QStringLiteral("icm");
  BalancingStep reference, trialOne, trialTwo;
  /// The state to balance; an empty path means the reference run.
  BalancingStep state;
  std::vector<sim::balancing::TrialWeight> trials; ///< trial k for trial step k
  QStringList planes;                              ///< one (single-plane) or two disk names
  sim::balancing::BalancingFrame frame;
  /// Fit the sense and keyphasor offset from the trial runs (needs trial runs and the twin).
  bool fitFrame = false;
  /// Per channel (probe, speed rounded to rpm): used, and its weight.
  std::map<std::pair<QString, int>, std::pair<bool, double>> channelChoice;
  std::vector<double> screwMassesKg;
  sim::balancing::HolePattern holes;
  int maxHolesPerPlane = 2;
};

struct BalancingJobOutcome
{
  QString error; ///< empty on success, in the user's words
  bool cancelled = false;
  QString methodUsed;
  std::vector<sim::balancing::BalancingChannel> channels; ///< of the matrix
  sim::balancing::BalancingPlan plan;
  sim::balancing::BalancingFrame frame;
  QString frameSource;
  QStringList bookkeeping;
  double rotorMassKg = 0.0;
};

/// Never throws: errors come back in `error`, naming the file or field.
BalancingJobOutcome runBalancingJob(const BalancingJobInput& input,
                                    const std::atomic<bool>* cancel = nullptr);

} // namespace rotortwin::workbench
