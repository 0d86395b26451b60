#pragma once
/// The analyses the simulation panel runs, each a call into the sim library on a worker
/// thread, with progress and cancellation. A job turns the library's result into a typed run
/// result (twin/RunResults.h), which the project keeps and the views read.

#include "model/Rotor.h"
#include "twin/RunResults.h"
#include "workbench/Project.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <atomic>
#include <functional>

namespace rotortwin::workbench
{

/// Reference speed of a speed-controlled time response: held constant, or a ramp from one
/// speed to another over a time and then held.
enum class ReferenceProfile
{
  Constant,
  Ramp
};

/// Parameters of a run, as the simulation panel collects them.
struct AnalysisParameters
{
  double speedFromRpm = 0.0;
  double speedToRpm = 6000.0;
  int speedCount = 61;
  double operatingSpeedRpm = 1200.0;
  int modeCount = 8;
  // Time response with speed control (sim::runSpeedControlled).
  ReferenceProfile profile = ReferenceProfile::Ramp;
  double constantSpeedRpm = 1200.0; ///< reference and start speed of a constant profile
  double rampFromRpm = 300.0;       ///< start speed of a ramp (the shaft starts there)
  double rampToRpm = 2700.0;
  double rampDurationS = 3.0;
  /// PI gains of the motor speed controller (SpeedController.h); both zero: designed from the
  /// drive inertia for a 2 Hz closed loop.
  double kpNmsPerRad = 0.05;
  double kiNmPerRad = 0.3;
  double durationS = 4.0;
  double sampleRateHz = 2048.0;
  // Time response at constant speed (twin::runTimeResponse) at operatingSpeedRpm, with
  // modeCount modes, durationS and sampleRateHz as above.
  bool gravity = false; ///< the rotor's weight as a load
  /// A breathing crack (sim/faults/BreathingCrack.h, hinge model) at crackPositionM of depth
  /// crackDepthRatio (a/D); the full system is then integrated.
  bool crack = false;
  double crackPositionM = 0.25;
  double crackDepthRatio = 0.3;
};

/// Why the speed-control settings cannot run, naming the field as the panel labels it ("Ki",
/// "Duration", ...) or the model's missing drive; empty when they can.
QString speedControlProblem(const AnalysisParameters& p, const model::Rotor& rotor);

/// Why the settings of a time response at constant speed cannot run, naming the field as the
/// panel labels it ("Duration", "Crack depth", ...); empty when they can.
QString timeResponseProblem(const AnalysisParameters& p, const model::Rotor& rotor);

/// Thrown inside a job when it sees the cancel flag; the run is then discarded.
struct AnalysisCancelled
{
};

struct AnalysisContext
{
  const std::atomic<bool>* cancel = nullptr;
  /// Progress in [0, 1]; called from the worker thread.
  std::function<void(double)> progress;
  void check() const
  {
    if (cancel && cancel->load())
      throw AnalysisCancelled{};
  }
};

struct AnalysisKind
{
  QString id;   ///< RunRecord::analysis
  QString name; ///< shown in the panel
  /// Runs on the worker thread. Throws std::exception with a message on failure.
  std::function<
    twin::RunResult(const model::Rotor&, const AnalysisParameters&, const AnalysisContext&)>
    run;
};

/// Every analysis the linked sim library offers.
const QVector<AnalysisKind>& analysisKinds();
const AnalysisKind* findAnalysis(const QString& id);

QJsonObject parametersToJson(const AnalysisParameters& p);
AnalysisParameters parametersFromJson(const QJsonObject& o);

} // namespace rotortwin::workbench
