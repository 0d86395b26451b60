#pragma once
/// The Live panel: follow a running rig against the twin. Choose a source (a log replayed at
/// N x real time, an MQTT address, a sound card input; the inputs found are listed and their
/// absence said), optionally a recording file and the length of the healthy run the tracking
/// twin learns from; Start, Pause (holds the display while recording goes on), Stop. The views:
/// time traces, orbits of the last revolution, the rolling spectrum, the waterfall, Bode points
/// (measured per revolution and the twin at the measured speed) appearing during a run-up, the
/// residual strip chart with its learned thresholds, the 3D shaft with the 1X deflection
/// measured at the probes (and estimated at the disks and bearings), the estimated unbalance
/// per disk plane, and findings and stream events as they occur.
///
/// All processing runs on a LiveSessionWorker thread; the panel takes the worker's newest
/// snapshot at most every kDrawIntervalMs and draws the view on screen only (the others when
/// their tab is shown), so no GUI-thread event waits for data. The 3D shaft is rendered on a
/// thread of its own (views::ThreadedShaftView) and shown as an image: its first OpenGL render
/// (shader compilation) is started when the panel is made, before any session, and no frame is
/// drawn on the GUI thread (the window needs no OpenGL composition). It measures the
/// sample-to-screen latency: from the moment the worker took the newest drawn block from its source
/// to the end of the synchronous repaint of the view showing it.

#include "model/Rotor.h"
#include "workbench/LiveSessionWorker.h"

#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QStackedWidget;
class QTabWidget;
class QTimer;

namespace rotortwin::views
{
class BodeView;
class OrbitView;
class ThreadedShaftView;
class SpectrumView;
class StripChartView;
class TimeTraceView;
class WaterfallView;
} // namespace rotortwin::views

namespace rotortwin::workbench
{

class ProjectDocument;

class LivePanel : public QWidget
{
  Q_OBJECT

public:
  static constexpr int kDrawIntervalMs = 25;

  enum SourceKind
  {
    ReplaySource = 0,
    MqttSource = 1,
    SoundCard = 2
  };

  explicit LivePanel(ProjectDocument* document, QWidget* parent = nullptr);
  ~LivePanel() override;

  bool isRunning() const;
  bool isPaused() const { return m_paused; }
  /// Sample-to-screen latencies measured so far [ms], one per drawn snapshot with new data.
  const std::vector<double>& latenciesMs() const { return m_latenciesMs; }
  /// Longest time one draw (taking a snapshot and updating the view on screen) took [ms].
  double longestDrawMs() const { return m_longestDrawMs; }
  /// Longest update of each tab's view [ms], in tab order.
  const std::vector<double>& longestTabDrawMs() const { return m_tabDrawMs; }
  std::uint64_t revolutionsShown() const { return m_shown.revolutions; }
  QStringList messages() const;
  QStringList findings() const;
  QString statusText() const;
  /// Sound inputs listed in the chooser (0 when none was found).
  int soundInputCount() const;

public Q_SLOTS:
  void start();
  void togglePause();
  void stop();

Q_SIGNALS:
  void runningChanged(bool running);

protected:
  void changeEvent(QEvent* event) override;

private:
  void buildUi();
  void retranslate();
  void refreshSoundInputs();
  void onTimer();
  void drawCurrent(bool measureLatency);
  void updateButtons();

  ProjectDocument* m_document;
  QComboBox* m_sourceKind = nullptr;
  QStackedWidget* m_sourceStack = nullptr;
  QLineEdit* m_replayPath = nullptr;
  QPushButton* m_replayBrowse = nullptr;
  QDoubleSpinBox* m_replaySpeed = nullptr;
  QLineEdit* m_mqttUrl = nullptr;
  QComboBox* m_soundDevice = nullptr;
  QDoubleSpinBox* m_sensitivity = nullptr;
  QLabel* m_soundNote = nullptr;
  QCheckBox* m_record = nullptr;
  QLineEdit* m_recordPath = nullptr;
  QDoubleSpinBox* m_learning = nullptr;
  QPushButton* m_start = nullptr;
  QPushButton* m_pause = nullptr;
  QPushButton* m_stop = nullptr;
  QLabel* m_status = nullptr;
  QLabel* m_unbalance = nullptr;
  QTabWidget* m_tabs = nullptr;
  views::TimeTraceView* m_traces = nullptr;
  views::OrbitView* m_orbits = nullptr;
  views::SpectrumView* m_spectrum = nullptr;
  views::WaterfallView* m_waterfall = nullptr;
  views::BodeView* m_bode = nullptr;
  views::StripChartView* m_residuals = nullptr;
  QWidget* m_shaftPage = nullptr;
  views::ThreadedShaftView* m_shaft = nullptr;
  QListWidget* m_findings = nullptr;
  QListWidget* m_events = nullptr;
  QLabel* m_labels[8] = {};
  QTimer* m_timer = nullptr;

  std::unique_ptr<LiveSessionWorker> m_worker;
  LiveSnapshot m_shown;
  std::vector<bool> m_tabStale;
  bool m_paused = false;
  bool m_shaftGeometrySet = false;
  std::vector<double> m_latenciesMs;
  double m_longestDrawMs = 0.0;
  std::vector<double> m_tabDrawMs = std::vector<double>(8, 0.0);
};

} // namespace rotortwin::workbench
