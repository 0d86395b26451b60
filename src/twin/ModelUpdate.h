#pragma once
/// Use case "update the model against measurements", the one pipeline of rotortwin-cli update
/// and the workbench's Faults > Model updating page: the targets given (natural frequencies and
/// damping ratios of a hammer test, 1x vectors from a targets file) plus, when a log is given,
/// the 1x vector of each probe asked for, measured on the log at its keyphasor speed
/// (twin::measureNxVectors, the one measurement of every front end), fitted by
/// sim::updating::ModelUpdater (Levenberg-Marquardt on weighted relative residuals, parameter
/// standard deviations and correlations; its header states the method).
///
/// A measured 1x vector target is P = A e^{-i phi} (A zero-to-peak in metres, phi the Bently
/// phase lag from the keyphasor pulse, core/Conventions.h) compared with the model's 1x
/// response to its own unbalances at the log's speed, so the model needs an unbalance. A probe
/// the log lacks or whose vector is zero or not finite is left out with a note; nothing is
/// filled in.

#include "io/RigLog.h"
#include "model/Rotor.h"
#include "sim/updating/ModelUpdater.h"
#include "twin/NxVectors.h"
#include "twin/OptionTable.h"

#include <functional>
#include <string>
#include <vector>

namespace rotortwin::twin
{

/// The one definition of the updating settings a user chooses (rotortwin-cli update's options,
/// the Model updating page).
struct ModelUpdateOptions
{
  /// Levenberg-Marquardt iterations at most; a converging fit of a few stiffnesses to a
  /// hammer test's modes takes 5 to 15.
  int maxIterations = 50;
};

/// The table every front end reads (OptionTable.h).
const OptionTable<ModelUpdateOptions>& modelUpdateOptionTable();

/// A 1x vector target measured on the log: the probe and the weight of its residual.
struct LogVectorTarget
{
  std::string probe;
  double weight = 1.0;
};

struct ModelUpdateInput
{
  /// The model parameters varied (JSON pointers into the model, sim/updating/ParameterPath.h).
  std::vector<std::string> parameterPaths;
  /// Targets known already: modes of a hammer test, vectors of a targets file.
  std::vector<sim::updating::UpdateTarget> targets;
  /// The log whose 1x vectors are targets (nullptr: none), its name in errors and notes, and
  /// which log channel carries each probe (empty: channels named like the probes).
  const io::RigLog* log = nullptr;
  std::string logSource;
  std::vector<ProbeChannel> mapping;
  std::vector<LogVectorTarget> logVectors;
  /// How the log's vectors are measured (keyphasor channel, samples per revolution); the
  /// orders are the 1x only, whatever this says.
  NxVectorOptions vectors;
};

/// How a front end follows the fit: every iteration's report (sim::updating::UpdateProgress,
/// from the thread the update runs on) and a cancel flag polled once per model evaluation;
/// a cancel makes updateModel throw sim::updating::UpdateCancelled with the iterations done.
struct ModelUpdateControl
{
  std::function<void(const sim::updating::UpdateProgress&)> progress;
  std::function<bool()> cancelRequested;
};

struct ModelUpdateRun
{
  sim::updating::UpdateResult result;
  /// Every target fitted: the given ones, then the measured vectors, as the fit used them.
  std::vector<sim::updating::UpdateTarget> targets;
  double logSpeedRpm = 0.0;       ///< the log's keyphasor speed (0 without a log)
  std::vector<std::string> notes; ///< what the measurement left out, and why
};

/// Throws OptionError naming the field when a value is out of its row's range.
void checkModelUpdateOptions(const ModelUpdateOptions& options);

/// The measured 1x vector targets of `input` (its log at the probes of input.logVectors), in
/// that order; probes left out are named in `notes`. Throws std::runtime_error naming the log
/// when it has no keyphasor (named by the log, its mapping or input.vectors) or the model no
/// unbalance (a 1x vector target compares the model's unbalance response with the log).
std::vector<sim::updating::UpdateTarget> measuredVectorTargets(const model::Rotor& rotor,
                                                               const ModelUpdateInput& input,
                                                               double& speedRpm,
                                                               std::vector<std::string>& notes);

/// Fit `rotor` to the targets of `input`. Throws std::invalid_argument (no parameter, an
/// invalid path, a target naming a probe the model lacks), std::runtime_error (no usable
/// target, a log that cannot be measured), OptionError, or sim::updating::UpdateCancelled.
ModelUpdateRun updateModel(const model::Rotor& rotor,
                           const ModelUpdateInput& input,
                           const ModelUpdateOptions& options,
                           const ModelUpdateControl& control = {});

} // namespace rotortwin::twin
