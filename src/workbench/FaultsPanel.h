#pragma once
/// Faults panel: the twin's fault studies on the current rotor and the selected log, each run by
/// the sim library on a worker thread with a progress bar and Cancel.
///   Load cases      the thesis' sensitivity study (LC1..LC5 or any ParameterPath) at editable
///                   increments: per-probe 1x amplitude and error against the measured run in
///                   a table (CSV export) and the sensitivities as a tornado chart
///   Updating        Levenberg-Marquardt on chosen parameters against the project's identified
///                   modes and the log's measured 1x vectors: estimates with standard deviation,
///                   correlation, residuals before/after, non-identifiability warnings; "Apply"
///                   makes one undoable model edit. The bar follows the optimiser's iterations
///                   (UpdateOptions::progress) and Cancel stops it at its next model evaluation
///                   (UpdateOptions::cancelRequested), keeping the previous result
///   Identification  equivalent fault loads fitted at every node (complex least squares) with
///                   the residual map along the shaft, and the thesis' Monte Carlo search beside
///                   it; the best fit in physical terms (g mm at an angle, N at a phase)
///   Diagnosis       the residual monitor (measured against twin per probe and order) and the
///                   signal layer's spectral rules as a list of findings; with a bearing
///                   geometry, the envelope analysis of rolling-element bearing defects too. A
///                   log without a keyphasor gets the spectral and bearing rules only, at the
///                   shaft speed the user enters (or the one the file states). Results belong
///                   to one log: a new log, or an error, clears them
/// Measured vectors come from MeasurementSummary (keyphasor, Bently phase lag), the same as the
/// compare panel's; phasors are A e^{-i phi} with A zero-to-peak in metres.

#include "signal/Finding.h"
#include "sim/faults/FaultForceIdentifier.h"
#include "sim/faults/LoadCaseStudy.h"
#include "sim/faults/ResidualMonitor.h"
#include "sim/updating/ModelUpdater.h"
#include "workbench/AnalysisJobs.h"

#include <QFutureWatcher>
#include <QWidget>

#include <any>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTableWidget;

namespace rotortwin::views
{
class ResidualMapView;
class TornadoView;
} // namespace rotortwin::views

namespace rotortwin::workbench
{

class ProjectDocument;

/// What a worker job hands back to the GUI thread.
struct FaultsJobOutcome
{
  std::any value;
  QString error;
  bool cancelled = false;
  double elapsedMs = 0.0;
  double cpuMs = 0.0; ///< CPU time of the worker thread
};

/// Results of one fault identification run (least squares, and the Monte Carlo baseline when
/// it was asked for), per harmonic order.
struct FaultIdentificationRun
{
  double speedRpm = 0.0;
  std::vector<sim::faults::OrderIdentification> leastSquares;
  std::vector<sim::faults::OrderIdentification> monteCarlo;
};

/// Results of one diagnosis run.
struct FaultDiagnosisRun
{
  QString logName;
  double speedRpm = 0.0;
  QString speedSource; ///< "keyphasor", "entered", or the file variable it came from
  std::vector<sim::faults::ProbeOrderResidual> residuals;
  std::vector<signal::Finding> findings; ///< most confident first
  std::vector<QString> sources;          ///< per finding: "twin residual" or "spectrum"
};

class FaultsPanel : public QWidget
{
  Q_OBJECT

public:
  enum Page
  {
    LoadCasePage,
    UpdatingPage,
    IdentificationPage,
    DiagnosisPage,
    PageCount
  };
  enum MeasuredSource
  {
    MeasuredFromLog,
    MeasuredThesisDigest,
    MeasuredNone
  };

  FaultsPanel(ProjectDocument* document, QWidget* parent = nullptr);
  ~FaultsPanel() override;

  // Widgets, for the main window and the GUI tests.
  QTabWidget* pages() const { return m_pages; }
  QComboBox* logCombo() const { return m_logCombo; }
  QPushButton* cancelButton() const { return m_cancel; }
  QProgressBar* progressBar() const { return m_progress; }
  QTableWidget* caseTable() const { return m_caseTable; }
  QLineEdit* incrementsEdit() const { return m_increments; }
  QComboBox* measuredSourceCombo() const { return m_measuredSource; }
  QPushButton* loadCaseRunButton() const { return m_runLoadCases; }
  QTableWidget* loadCaseTable() const { return m_loadCaseTable; }
  views::TornadoView* tornadoView() const { return m_tornado; }
  QListWidget* updateParameterList() const { return m_updateParameters; }
  QTableWidget* updateTargetTable() const { return m_updateTargets; }
  QPushButton* updateRunButton() const { return m_runUpdate; }
  QPushButton* applyButton() const { return m_apply; }
  QTableWidget* updateEstimateTable() const { return m_estimateTable; }
  QTableWidget* correlationTable() const { return m_correlationTable; }
  QTableWidget* updateResidualTable() const { return m_residualTable; }
  QLabel* updateWarnings() const { return m_updateWarnings; }
  QPushButton* identificationRunButton() const { return m_runIdentification; }
  QCheckBox* monteCarloCheck() const { return m_monteCarlo; }
  QSpinBox* monteCarloSamples() const { return m_mcSamples; }
  QTableWidget* identificationTable() const { return m_identificationTable; }
  views::ResidualMapView* residualMapView() const { return m_residualMap; }
  QPushButton* diagnosisRunButton() const { return m_runDiagnosis; }
  QTableWidget* findingsTable() const { return m_findingsTable; }
  QTableWidget* monitorTable() const { return m_monitorTable; }
  /// Bearing defect diagnosis: checkable group of the geometry (rolling elements, element and
  /// pitch diameter in one length unit, contact angle), the shaft speed (0: from the keyphasor
  /// or the file) and the channel the spectral rules look at (index 0: every channel).
  QGroupBox* bearingGroup() const { return m_bearingGroup; }
  QSpinBox* bearingElementsSpin() const { return m_bearingElements; }
  QDoubleSpinBox* bearingElementDiameterSpin() const { return m_bearingElementDiameter; }
  QDoubleSpinBox* bearingPitchDiameterSpin() const { return m_bearingPitchDiameter; }
  QDoubleSpinBox* bearingContactAngleSpin() const { return m_bearingContactAngle; }
  QDoubleSpinBox* diagnosisSpeedSpin() const { return m_diagnosisSpeed; }
  QComboBox* diagnosisChannelCombo() const { return m_diagnosisChannel; }
  /// Which log and speed the shown diagnosis belongs to (empty when none is shown).
  QString diagnosisSubject() const;

  bool isRunning() const { return m_watcher.isRunning(); }
  /// The last Levenberg-Marquardt iteration a running update reported (0: start point done),
  /// -1 before the first report and once the job has ended.
  int updateIteration() const { return m_updateIteration; }
  QString statusText() const;
  /// The message shown in place on a page (errors name what is missing); empty when none.
  QString pageMessage(Page page) const;

  const std::optional<sim::faults::SweepResult>& sweepResult() const { return m_sweep; }
  const std::optional<sim::updating::UpdateResult>& updateResult() const { return m_update; }
  const std::optional<FaultIdentificationRun>& identification() const { return m_identification; }
  const std::optional<FaultDiagnosisRun>& diagnosis() const { return m_diagnosis; }

  /// Select the log the studies use (the main window's active log); ignored when not loaded.
  void setActiveLog(const QString& name);
  /// Check exactly these parameter paths in the updating list (adding paths not listed).
  void setUpdateParameters(const QStringList& paths);
  /// The load-case table as CSV (sim::faults::sweepResultCsv), written atomically.
  bool exportLoadCaseCsv(const QString& path, QString* error = nullptr) const;

public Q_SLOTS:
  void runLoadCases();
  void runUpdate();
  void applyUpdate();
  void runIdentification();
  void runDiagnosis();
  void cancel();

Q_SIGNALS:
  /// A job of `page` finished (successfully, with an error or cancelled).
  void jobFinished(int page);

private:
  QWidget* buildLoadCasePage();
  QWidget* buildUpdatingPage();
  QWidget* buildIdentificationPage();
  QWidget* buildDiagnosisPage();

  void refreshLogs();
  void refreshModelChoices();
  void refreshTargets();
  void setThesisCases();
  void addCase(const QString& name, const QString& paths, const QString& description);
  void setPageMessage(Page page, const QString& text, bool error);

  using Work = std::function<std::any(const AnalysisContext&)>;
  using Done = std::function<void(const std::any&)>;
  void startJob(Page page, const QString& what, Work work, Done done);
  void jobDone();
  void setRunning(bool running);

  void showSweep();
  void showTornado();
  void showUpdate();
  /// A running update's report (sim::updating::UpdateProgress): bar, its text and the status.
  void showUpdateProgress(int iteration,
                          int maxIterations,
                          double cost,
                          double costBefore,
                          double fraction);
  void showIdentification();
  void showDiagnosis();
  /// Forgets the shown diagnosis (tables, subject line): on a new log and before each run.
  void clearDiagnosis();
  /// The done step of a diagnosis job: shown only when its log is still the chosen one.
  void showDiagnosisJob(const std::any& value);
  void refreshDiagnosisChannels();

  ProjectDocument* m_document;
  QTabWidget* m_pages = nullptr;
  QComboBox* m_logCombo = nullptr;
  QProgressBar* m_progress = nullptr;
  QPushButton* m_cancel = nullptr;
  QLabel* m_status = nullptr;
  std::vector<QLabel*> m_messages;

  // Load cases
  QTableWidget* m_caseTable = nullptr;
  QComboBox* m_casePath = nullptr;
  QLineEdit* m_increments = nullptr;
  QComboBox* m_measuredSource = nullptr;
  QDoubleSpinBox* m_speed = nullptr;
  QPushButton* m_runLoadCases = nullptr;
  QPushButton* m_exportCsv = nullptr;
  QComboBox* m_tornadoProbe = nullptr;
  QTableWidget* m_loadCaseTable = nullptr;
  views::TornadoView* m_tornado = nullptr;

  // Updating
  QListWidget* m_updateParameters = nullptr;
  QLineEdit* m_extraPath = nullptr;
  QTableWidget* m_updateTargets = nullptr;
  QPushButton* m_runUpdate = nullptr;
  QPushButton* m_apply = nullptr;
  QTableWidget* m_estimateTable = nullptr;
  QTableWidget* m_correlationTable = nullptr;
  QTableWidget* m_residualTable = nullptr;
  QLabel* m_updateWarnings = nullptr;

  // Identification
  QCheckBox* m_order1 = nullptr;
  QCheckBox* m_order2 = nullptr;
  QComboBox* m_order2Load = nullptr;
  QCheckBox* m_monteCarlo = nullptr;
  QSpinBox* m_mcSamples = nullptr;
  QPushButton* m_runIdentification = nullptr;
  QTableWidget* m_identificationTable = nullptr;
  views::ResidualMapView* m_residualMap = nullptr;

  // Diagnosis
  QDoubleSpinBox* m_threshold = nullptr;
  QPushButton* m_runDiagnosis = nullptr;
  QTableWidget* m_findingsTable = nullptr;
  QTableWidget* m_monitorTable = nullptr;
  QLabel* m_diagnosisFor = nullptr;
  QGroupBox* m_bearingGroup = nullptr;
  QSpinBox* m_bearingElements = nullptr;
  QDoubleSpinBox* m_bearingElementDiameter = nullptr;
  QDoubleSpinBox* m_bearingPitchDiameter = nullptr;
  QDoubleSpinBox* m_bearingContactAngle = nullptr;
  QDoubleSpinBox* m_diagnosisSpeed = nullptr;
  QComboBox* m_diagnosisChannel = nullptr;

  QFutureWatcher<FaultsJobOutcome> m_watcher;
  std::shared_ptr<std::atomic<bool>> m_cancelFlag;
  Page m_runningPage = LoadCasePage;
  QString m_runningWhat;
  Done m_done;

  std::optional<sim::faults::SweepResult> m_sweep;
  std::optional<sim::updating::UpdateResult> m_update;
  model::Rotor m_updateInput; ///< the rotor the update ran on
  int m_updateIteration = -1;
  std::optional<FaultIdentificationRun> m_identification;
  std::optional<FaultDiagnosisRun> m_diagnosis;
};

} // namespace rotortwin::workbench
