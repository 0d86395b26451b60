#pragma once
/// The Balancing panel: the steps a person follows at the rig (reference run, trial weight on
/// plane 1, trial on plane 2, correction), the method (trial runs, the twin alone, twin and
/// trials, or the calibration shipped beside the model), the rig frame and trial bookkeeping
/// in plain sight, the probes and speeds used with their weights, the user's screw masses, and
/// the result: unbalance per plane with its standard deviation, the screws to mount, the
/// residual, the predicted vibration after the correction at every probe and speed, the
/// ISO 21940-11 grade before and after. The work runs on a worker (BalancingJob.h) with Cancel;
/// the session is saved in the project (Project::balancing) and goes into the report.

#include "workbench/BalancingJob.h"

#include <QFutureWatcher>
#include <QJsonObject>
#include <QWidget>

#include <atomic>
#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace rotortwin::workbench
{

class ProjectDocument;

class BalancingPanel : public QWidget
{
  Q_OBJECT

public:
  explicit BalancingPanel(ProjectDocument* document, QWidget* parent = nullptr);
  ~BalancingPanel() override;

  /// Starts the computation on a worker; false (with the reason shown) when one is running.
  bool compute();
  void cancel();
  bool isRunning() const { return m_watcher.isRunning(); }

  /// The session (inputs and result) as saved in the project.
  QJsonObject sessionJson() const;
  /// Restores the inputs (and the result's text) of a saved session.
  void restoreSession(const QJsonObject& session);

  // For tests and the main window.
  QComboBox* methodCombo() const { return m_method; }
  QLineEdit* pathEdit(int step) const { return m_path[step]; }
  QLineEdit* runEdit(int step) const { return m_run[step]; }
  QDoubleSpinBox* trialMassSpin(int trial) const { return m_trialMass[trial]; }
  QDoubleSpinBox* trialAngleSpin(int trial) const { return m_trialAngle[trial]; }
  QCheckBox* trialRemovedCheck(int trial) const { return m_trialRemoved[trial]; }
  QCheckBox* trialLeftOnCheck(int trial) const { return m_trialLeftOn[trial]; }
  QComboBox* senseCombo() const { return m_sense; }
  QDoubleSpinBox* offsetSpin() const { return m_offset; }
  QCheckBox* fitFrameCheck() const { return m_fitFrame; }
  QCheckBox* singlePlaneCheck() const { return m_singlePlane; }
  QTableWidget* channelTable() const { return m_channels; }
  QTableWidget* screwTable() const { return m_screws; }
  QPushButton* addScrewButton() const { return m_addScrew; }
  QPushButton* computeButton() const { return m_compute; }
  QPushButton* cancelButton() const { return m_cancel; }
  QTableWidget* planeTable() const { return m_planes; }
  QTableWidget* predictionTable() const { return m_predicted; }
  QLabel* gradeLabel() const { return m_grade; }
  QLabel* bookkeepingLabel() const { return m_bookkeeping; }
  QLabel* messageLabel() const { return m_message; }
  const BalancingJobOutcome* lastOutcome() const { return m_outcome.get(); }

Q_SIGNALS:
  void finished();

private:
  BalancingJobInput gatherInput(QString* problem) const;
  void jobDone();
  void showOutcome(const BalancingJobOutcome& outcome);
  void refreshPlanes();
  void updateStepStates();
  void browse(int step);

  ProjectDocument* m_document;
  QComboBox* m_method;
  QLineEdit* m_path[4];
  QLineEdit* m_run[4];
  QPushButton* m_browse[4];
  QDoubleSpinBox* m_trialMass[2];
  QDoubleSpinBox* m_trialRadius[2];
  QDoubleSpinBox* m_trialAngle[2];
  QCheckBox* m_trialRemoved[2];
  QCheckBox* m_trialLeftOn[2];
  QComboBox* m_plane[2];
  QCheckBox* m_singlePlane;
  QComboBox* m_sense;
  QDoubleSpinBox* m_offset;
  QCheckBox* m_fitFrame;
  QTableWidget* m_channels;
  QTableWidget* m_screws;
  QPushButton* m_addScrew;
  QPushButton* m_removeScrew;
  QSpinBox* m_holeCount;
  QDoubleSpinBox* m_holeRadius;
  QSpinBox* m_maxHoles;
  QPushButton* m_compute;
  QPushButton* m_cancel;
  QLabel* m_message;
  QTableWidget* m_planes;
  QTableWidget* m_predicted;
  QLabel* m_grade;
  QLabel* m_bookkeeping;
  QFutureWatcher<BalancingJobOutcome> m_watcher;
  std::shared_ptr<std::atomic<bool>> m_cancelFlag;
  std::unique_ptr<BalancingJobOutcome> m_outcome;
  QJsonObject m_resultJson;
};

/// The report's section of a saved balancing session (HTML), empty without one.
QString balancingReportHtml(const QJsonObject& session);

} // namespace rotortwin::workbench
