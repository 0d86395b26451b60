#pragma once
/// Modal identification panel: pick a hammer (decay) test and a channel, see the decay and its
/// spectrum with the picked peaks, and the LSCF stabilisation diagram; the identified frequency
/// and damping (peak picking + half-power bandwidth, logarithmic decrement, stable LSCF poles:
/// all from src/signal/modal) give the equivalent stiffness and damping for the mass shown
/// (editable), which can be accepted into the project and into a bearing of the model.

#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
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

  /// Run the identification on the chosen log and channel; false with a message in place when
  /// the channel gives no result.
  bool identify();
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
  QPushButton* acceptButton() const { return m_accept; }
  QComboBox* bearingCombo() const { return m_bearing; }
  QComboBox* directionCombo() const { return m_direction; }
  /// Checked: accepting sets the bearing's damping (c = 2 m ζ ωn) as well as its stiffness.
  QCheckBox* applyDampingCheck() const { return m_applyDamping; }
  QTableWidget* resultTable() const { return m_results; }
  const std::vector<IdentifiedPeak>& peaks() const { return m_peaks; }
  QString messageText() const;

private:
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
  QPushButton* m_identify;
  QPushButton* m_accept;
  views::TimeTraceView* m_decay;
  views::SpectrumView* m_spectrum;
  QChartView* m_stabilisation;
  QTableWidget* m_results;
  QLabel* m_message;
  std::vector<IdentifiedPeak> m_peaks;
};

} // namespace rotortwin::workbench
