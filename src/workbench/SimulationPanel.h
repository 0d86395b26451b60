#pragma once
/// Simulation panel: choose an analysis and its parameters, Run it on a worker thread with a
/// progress bar and Cancel; finished runs are listed (named, renamable, removable) and checked
/// runs are drawn together in the views for comparison. A run document (docs/run-format.md:
/// `rotortwin-cli modal|campbell|critical-speeds|unbalance --json`, `simulate --speed-control
/// --json`, or a run exported here) opens as a
/// run, and a run is exported as one.

#include "workbench/AnalysisJobs.h"
#include "workbench/JobRunner.h"

#include <QJsonObject>
#include <QWidget>

#include <atomic>
#include <memory>

class QComboBox;
class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;
class QListWidget;
class QProgressBar;
class QPushButton;
class QLabel;
class QFormLayout;

namespace rotortwin::workbench
{

class ProjectDocument;

class SimulationPanel : public QWidget
{
  Q_OBJECT

public:
  explicit SimulationPanel(ProjectDocument* document, QWidget* parent = nullptr);
  ~SimulationPanel() override;

  QComboBox* analysisCombo() const { return m_analysis; }
  QPushButton* runButton() const { return m_run; }
  QPushButton* cancelButton() const { return m_cancel; }
  QListWidget* runList() const { return m_runs; }
  QPushButton* openRunButton() const { return m_openRun; }
  QPushButton* exportRunButton() const { return m_exportRun; }
  /// Reads the run document at `path` on a worker (a progress dialog with Cancel after 300 ms)
  /// and adds it as a run named after the file; false, with the reason naming the file and the
  /// field in the status line, when it cannot be read.
  bool openRunFile(const QString& path);
  /// Writes the run at `index` as a run document to `path` (atomically, on a worker); false
  /// with the reason in the status line.
  bool exportRun(int index, const QString& path);
  /// Speed-control settings (object names simProfile, simReferenceSpeed, simRampFrom,
  /// simRampTo, simRampTime, simKp, simKi, simDuration, simRate).
  QComboBox* profileCombo() const { return m_profile; }
  QDoubleSpinBox* kpSpin() const { return m_kp; }
  QDoubleSpinBox* kiSpin() const { return m_ki; }
  QDoubleSpinBox* durationSpin() const { return m_duration; }
  QDoubleSpinBox* sampleRateSpin() const { return m_rate; }
  QDoubleSpinBox* rampToSpin() const { return m_rampTo; }
  /// Time response at constant speed (simGravity, simCrack, simCrackAt, simCrackDepth).
  QCheckBox* gravityCheck() const { return m_gravity; }
  QCheckBox* crackCheck() const { return m_crack; }
  QDoubleSpinBox* crackAtSpin() const { return m_crackAt; }
  QDoubleSpinBox* crackDepthSpin() const { return m_crackDepth; }
  bool isRunning() const { return m_job.isRunning(); }
  AnalysisParameters parameters() const;
  /// Indices (into the project's runs) of the runs checked for display.
  QVector<int> checkedRuns() const;
  QString statusText() const;

public Q_SLOTS:
  void run();
  /// Asks the running job to stop; does nothing (status unchanged) when none is running.
  void cancel();

Q_SIGNALS:
  void runFinished(int runIndex);
  /// A job started (true) or ended (false): the window's Cancel action follows it.
  void runningChanged(bool running);
  void checkedRunsChanged();

private:
  /// The run's data arrived: it becomes a run of the project.
  void finished(twin::RunResult result);
  /// The run ended (done, failed or cancelled): Run is offered again.
  void jobEnded();
  void refreshRuns();
  /// Shows the rows the chosen analysis (and reference profile) uses.
  void updateRows();

  ProjectDocument* m_document;
  QComboBox* m_analysis;
  QDoubleSpinBox* m_from;
  QDoubleSpinBox* m_to;
  QSpinBox* m_count;
  QDoubleSpinBox* m_operating;
  QSpinBox* m_modes;
  QComboBox* m_profile;
  QDoubleSpinBox* m_refSpeed;
  QDoubleSpinBox* m_rampFrom;
  QDoubleSpinBox* m_rampTo;
  QDoubleSpinBox* m_rampTime;
  QDoubleSpinBox* m_kp;
  QDoubleSpinBox* m_ki;
  QDoubleSpinBox* m_duration;
  QDoubleSpinBox* m_rate;
  QCheckBox* m_gravity;
  QCheckBox* m_crack;
  QDoubleSpinBox* m_crackAt;
  QDoubleSpinBox* m_crackDepth;
  QFormLayout* m_form = nullptr;
  QPushButton* m_run;
  QPushButton* m_cancel;
  QPushButton* m_openRun;
  QPushButton* m_exportRun;
  QProgressBar* m_progress;
  QLabel* m_status;
  QListWidget* m_runs;
  /// The run in flight (progress, cancel token, its data or error).
  JobRunner m_job;
  QString m_runningKind;
  AnalysisParameters m_runningParameters;
  QJsonObject m_runningInputs; ///< model and settings of the running run (for its name)
  QString m_error;
  bool m_refreshing = false;
};

} // namespace rotortwin::workbench
