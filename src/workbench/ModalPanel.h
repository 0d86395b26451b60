#pragma once
/// Modal identification panel: pick a hammer test (impact decay, FRF or spectrum) and a channel;
/// Identify runs the twin's use case (twin::identifyModes, the same pipeline and defaults as
/// `rotortwin-cli identify`) on a worker with progress and Cancel, then shows the decay, the
/// spectrum with the identified modes and, for LSCF, the stabilisation diagram. Each mode's
/// frequency and damping give the equivalent stiffness and damping for the mass shown
/// (editable), which can be accepted into the project and into a bearing of the model.

#include "twin/ModeIdentification.h"
#include "workbench/JobRunner.h"

#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QChartView;

namespace rotortwin::views
{
class TimeTraceView;
class SpectrumView;
} // namespace rotortwin::views

namespace rotortwin::workbench
{

class ProjectDocument;
struct LoadedLog;

/// What the Modal panel asks of the use case: the log and the options its widgets set
/// (channel, band, method; the rest the use case's defaults). channelText is the channel combo's
/// text ("[spectrum] NAME" for a spectrum); method empty = what the data supports best.
struct ModalRequest
{
  std::shared_ptr<const io::RigLog> log;
  twin::ModeIdentificationOptions options;
};
ModalRequest modalRequestOf(const LoadedLog& log,
                            const QString& channelText,
                            double bandLowHz,
                            double bandHighHz,
                            const QString& method = {});

struct IdentifiedPeak
{
  double frequencyHz = 0.0;
  double dampingRatio = 0.0; ///< NaN when no method gave one
  QString method;
};

class ModalPanel : public QWidget
{
  Q_OBJECT

public:
  explicit ModalPanel(ProjectDocument* document, QWidget* parent = nullptr);

  /// Start the identification of the chosen log and channel on a worker; false with a message
  /// in place when there is nothing to identify. The results arrive with identificationEnded().
  bool identify();
  /// Stop a running identification; nothing of it is shown.
  void cancelIdentification();
  bool isIdentifying() const;
  /// Accept the selected row: into the project and, when a bearing is chosen, into its
  /// stiffness in the chosen direction, and its damping too when "also damping" is checked
  /// (one undoable model edit whose history text names every coefficient it sets).
  bool acceptSelected();

  QComboBox* logCombo() const { return m_log; }
  QComboBox* channelCombo() const { return m_channel; }
  QDoubleSpinBox* massSpin() const { return m_mass; }
  QDoubleSpinBox* bandLowSpin() const { return m_low; }
  QDoubleSpinBox* bandHighSpin() const { return m_high; }
  QPushButton* identifyButton() const { return m_identify; }
  QPushButton* cancelButton() const { return m_cancel; }
  QComboBox* methodCombo() const { return m_method; }
  QPushButton* acceptButton() const { return m_accept; }
  QComboBox* bearingCombo() const { return m_bearing; }
  QComboBox* directionCombo() const { return m_direction; }
  /// Checked: accepting sets the bearing's damping (c = 2 m ζ ωn) as well as its stiffness.
  QCheckBox* applyDampingCheck() const { return m_applyDamping; }
  QTableWidget* resultTable() const { return m_results; }
  const std::vector<IdentifiedPeak>& peaks() const { return m_peaks; }
  QString messageText() const;

Q_SIGNALS:
  /// An identification ended: its results are shown, or its error, or it was cancelled.
  void identificationEnded();

private:
  void showResult(const twin::ModeIdentificationResult& result, const QString& channelText);
  void setRunning(bool running);
  void refreshLogs();
  void refreshChannels();
  void updateEquivalents();

  ProjectDocument* m_document;
  QComboBox* m_log;
  QComboBox* m_channel;
  QDoubleSpinBox* m_low;
  QDoubleSpinBox* m_high;
  QDoubleSpinBox* m_mass;
  QComboBox* m_bearing;
  QComboBox* m_direction;
  QCheckBox* m_applyDamping;
  QComboBox* m_method;
  QPushButton* m_identify;
  QPushButton* m_cancel;
  QPushButton* m_accept;
  QProgressBar* m_progress;
  views::TimeTraceView* m_decay;
  views::SpectrumView* m_spectrum;
  QChartView* m_stabilisation;
  QTableWidget* m_results;
  QLabel* m_message;
  std::vector<IdentifiedPeak> m_peaks;
  JobRunner m_job;
  /// The log and channel the shown results are of (what Accept records).
  QString m_resultLog, m_resultChannel;
};

} // namespace rotortwin::workbench
