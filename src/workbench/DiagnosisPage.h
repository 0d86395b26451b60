#pragma once
/// The Faults window's diagnosis page: an editor of the twin's diagnosis options
/// (twin::TwinDiagnosisOptions: residual threshold, shaft speed, channel, bearing geometry) and
/// its typed result (twin::TwinDiagnosisResult) as the residual monitor (measured against twin
/// per probe and order) and the list of findings of the spectral rules; with a bearing
/// geometry, the envelope analysis of rolling-element bearing defects too. A log without a
/// keyphasor gets the spectral and bearing rules only, at the shaft speed the user enters (or
/// the one the file states). Results belong to one log: a new log, or an error, clears them.

#include "signal/Finding.h"
#include "sim/faults/ResidualMonitor.h"
#include "twin/TwinDiagnosis.h"
#include "workbench/FaultsPageSupport.h"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace rotortwin::workbench
{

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

class DiagnosisPage : public QWidget
{
  Q_OBJECT

public:
  DiagnosisPage(FaultsPageContext context, int page, QWidget* parent = nullptr);

  const std::optional<FaultDiagnosisRun>& result() const { return m_diagnosis; }
  /// Which log and speed the shown diagnosis belongs to (empty when none is shown).
  QString subject() const;
  void setRunning(bool running);

public Q_SLOTS:
  void run();
  /// The chosen log changed (or the list of logs): the diagnosis shown goes, the channels of
  /// the new log are offered.
  void logChanged();
  void refreshChannels();

private:
  /// The widgets' values as the twin's options; empty with the reason said on the page.
  std::optional<twin::TwinDiagnosisOptions> optionsFromWidgets();
  /// Forgets the shown diagnosis (tables, subject line): on a new log and before each run.
  void clearDiagnosis();
  void showDiagnosis();

  FaultsPageContext m_context;
  int m_page;
  PageMessage* m_message;
  QDoubleSpinBox* m_threshold;
  QPushButton* m_run;
  QTableWidget* m_findingsTable;
  QTableWidget* m_monitorTable;
  QLabel* m_subject;
  QGroupBox* m_bearingGroup;
  QSpinBox* m_bearingElements;
  QDoubleSpinBox* m_bearingElementDiameter;
  QDoubleSpinBox* m_bearingPitchDiameter;
  QDoubleSpinBox* m_bearingContactAngle;
  QDoubleSpinBox* m_speed;
  QComboBox* m_channel;
  std::optional<FaultDiagnosisRun> m_diagnosis;
};

} // namespace rotortwin::workbench
