#pragma once
/// What the views show of the model and of the measurements compared with it, in the display
/// unit: the live steady-state response (1x probe phasors over speed, node deflections at the
/// operating speed, Campbell lines and 1x critical speeds), the model file's measured run-ups
/// and dwell orbits, the active log's 1x vectors and orbits, and the runs checked in the
/// Simulation panel. Phases are phase lags in degrees of phasors P = A e^{-i phi}
/// (core/Conventions.h); orbits are x = Re(X e^{i theta}), y = Re(Y e^{i theta}) over one turn
/// with the keyphasor dot at theta = 0. Pure data: the window posts it to the views.

#include "views/ViewData.h"
#include "workbench/AppSettings.h"
#include "workbench/CriticalSpeedTable.h"

#include <QCoreApplication>
#include <QVector>

#include <vector>

namespace rotortwin::model
{
struct Rotor;
}

namespace rotortwin::workbench
{

struct SteadyStateResult;
struct AttachedMeasurementData;
struct MeasurementSummary;
struct RunRecord;

class ModelViewData
{
  /// The texts keep the main window's translation context (translations/rotortwin_*.ts).
  Q_DECLARE_TR_FUNCTIONS(rotortwin::workbench::MainWindow)

public:
  /// What the views' data are made of; every pointer is non-null and outlives the object.
  struct Sources
  {
    const model::Rotor* rotor = nullptr;
    const SteadyStateResult* live = nullptr;
    const AttachedMeasurementData* attached = nullptr;
    /// The active log's summary (1x vectors when it has a keyphasor) and measured orbits.
    const MeasurementSummary* measured = nullptr;
    const std::vector<views::OrbitCurve>* measuredOrbits = nullptr;
    const QVector<RunRecord>* runs = nullptr;
    QVector<int> checkedRuns;
    DisplayUnit unit;
  };
  explicit ModelViewData(Sources sources);

  /// Bode and polar: the live response per probe (and with a measured channel's runout added
  /// where the model names one), the measured run-ups, the checked unbalance runs and the
  /// active log's 1x points.
  views::VectorResponseData vectorResponses() const;
  /// Orbits per probe station: the live 1x orbit at the station's nearest node, the active
  /// log's direct orbits, the measured 1x dwell orbits and the checked speed-control runs'.
  views::OrbitData orbits() const;
  /// The live operating deflection shape, or the first four modes of a checked modal run
  /// (normalised: largest translation 1), with the bearings and disks as markers.
  views::ModeShapeData modeShapes() const;
  /// The checked Campbell and critical-speed runs' tracks and critical speeds with the live
  /// model's, over [minSpeedRpm, maxSpeedRpm] with the 1x and 2x lines.
  views::CampbellData campbell(double minSpeedRpm, double maxSpeedRpm) const;
  /// The same critical speeds as table rows: the runs' with mode, whirl and damping, the live
  /// model's with speed and frequency only.
  std::vector<CriticalSpeedRow> criticalSpeedTableRows() const;

  /// The signal views: the active log's (given) with the checked speed-control runs' probe
  /// traces, speed traces, spectra and run-up maps added.
  struct SignalViews
  {
    views::TimeTraceData trace;
    views::SpectrumData spectrum;
    std::vector<views::WaterfallData> maps;
  };
  SignalViews withRunSignals(SignalViews measured) const;

private:
  Sources m_in;
};

} // namespace rotortwin::workbench
