/// The Live panel (issue 14) driven as a user does: Analysis > Live (Ctrl+Shift+L) on the main
/// window, the shipped simulated run chosen as a replay at 2x real time, recording ticked, the
/// healthy run learned over 1 s, Start clicked; every tab looked at while data arrives (time
/// traces, orbits, spectrum, waterfall, Bode, residuals with thresholds, 3D shaft, findings),
/// Pause holds the display, the run ends by itself, the recording reads back with every sample
/// of the log (float32), and the sound-card choice lists the inputs found or says there are
/// none. The GUI thread's longest event-loop gap and the sample-to-screen latencies are logged
/// (qInfo), not asserted (speed goals live in rotortwin-bench).
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "TestSupport.h"
#include "estimation/SampledStepRun.h"

#include "io/RigLogReader.h"
#include "model/ModelFile.h"
#include "views/BodeView.h"
#include "views/OrbitView.h"
#include "views/SpectrumView.h"
#include "views/StripChartView.h"
#include "views/ThreadedShaftView.h"
#include "views/TimeTraceView.h"
#include "views/WaterfallView.h"
#include "workbench/LivePanel.h"
#include "workbench/LiveTuner.h"
#include "workbench/MainWindow.h"
#include "workbench/ProjectDocument.h"
#include "workbench/SoundCardSource.h"
#include "workbench/WorkbenchApplication.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <ctime>

using namespace rotortwin;
using namespace rotortwin::workbench;

namespace
{
const QString kSample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");

void clickTab(QTabWidget* tabs, int index)
{
  QTabBar* bar = tabs->tabBar();
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(index).center());
}

void setText(QLineEdit* edit, const QString& text)
{
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Delete);
  QTest::keyClicks(edit, text);
}

/// The stall probe's gaps split into what the GUI thread itself computed and what it waited for
/// the processor (a machine shared by many processes): a timer every 5 ms, and for the longest
/// gap between two ticks the GUI thread's CPU time within it, and the most CPU time the GUI
/// thread spent between two ticks. Logged, never asserted.
class GuiCpuProbe : public QObject
{
public:
  GuiCpuProbe()
  {
    m_timer.setInterval(5);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, [this] { tick(); });
  }
  void start()
  {
    m_clock.start();
    m_lastWall = 0.0;
    m_lastCpu = cpuMs();
    m_gap = m_gapCpu = m_cpuMax = 0.0;
    m_timer.start();
  }
  void stop(const QString& scenario)
  {
    tick();
    m_timer.stop();
    qInfo("GUI-thread CPU probe: %s: longest gap %.1f ms of which GUI-thread CPU %.1f ms; most "
          "GUI-thread CPU between two ticks %.1f ms",
          qPrintable(scenario),
          m_gap,
          m_gapCpu,
          m_cpuMax);
  }

private:
  static double cpuMs()
  {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
  }
  void tick()
  {
    const double wall = m_clock.nsecsElapsed() * 1e-6, cpu = cpuMs();
    if (wall - m_lastWall > m_gap)
    {
      m_gap = wall - m_lastWall;
      m_gapCpu = cpu - m_lastCpu;
    }
    m_cpuMax = std::max(m_cpuMax, cpu - m_lastCpu);
    m_lastWall = wall;
    m_lastCpu = cpu;
  }
  QTimer m_timer;
  QElapsedTimer m_clock;
  double m_lastWall = 0.0, m_lastCpu = 0.0, m_gap = 0.0, m_gapCpu = 0.0, m_cpuMax = 0.0;
};

void screenshot(QWidget* w, const QString& name)
{
  QString dir = qEnvironmentVariable("ROTORTWIN_SCREENSHOT_DIR");
  if (dir.isEmpty())
    dir = QDir::tempPath();
  w->grab().save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}
} // namespace

class LivePanelGuiTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void replayThroughThePanel()
  {
    QStandardPaths::setTestModeEnabled(true);
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    ProjectDocument::discardRecovery();
    MainWindow window;
    window.resize(1600, 1000);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window, rotortwin::test::kWindowWaitMs));
    QVERIFY(window.openModel(QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json"), true));
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->rotor().disks.size() == 3, 60000);
    // The main window's own analysis of the model (views, Campbell) first, so that the stall
    // probe below measures the Live panel.
    QTRY_VERIFY_WITH_TIMEOUT(
      !window.liveTuner()->isBusy() &&
        (!window.liveResult().speedsRpm.empty() || !window.liveResult().error.empty()),
      600000);
    QTest::qWait(500);
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window, rotortwin::test::kWindowWaitMs));
    QTest::keyClick(&window, Qt::Key_L, Qt::ControlModifier | Qt::ShiftModifier);
    LivePanel* live = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT((live = window.findChild<LivePanel*>()) != nullptr,
                             test::kWindowWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(live->isVisible(), test::kWindowWaitMs);
    live->resize(1400, 860);

    auto* kind = live->findChild<QComboBox*>(QStringLiteral("liveSourceKind"));
    auto* path = live->findChild<QLineEdit*>(QStringLiteral("liveReplayPath"));
    auto* speed = live->findChild<QDoubleSpinBox*>(QStringLiteral("liveReplaySpeed"));
    auto* record = live->findChild<QCheckBox*>(QStringLiteral("liveRecord"));
    auto* recordPath = live->findChild<QLineEdit*>(QStringLiteral("liveRecordPath"));
    auto* learning = live->findChild<QDoubleSpinBox*>(QStringLiteral("liveLearning"));
    auto* start = live->findChild<QPushButton*>(QStringLiteral("liveStart"));
    auto* pause = live->findChild<QPushButton*>(QStringLiteral("livePause"));
    auto* stop = live->findChild<QPushButton*>(QStringLiteral("liveStop"));
    auto* tabs = live->findChild<QTabWidget*>(QStringLiteral("liveTabs"));
    QVERIFY(kind && path && speed && record && recordPath && learning && start && pause && stop &&
            tabs);

    // The sound card: the inputs found are listed, or the panel says there are none and
    // Start cannot be pressed.
    kind->setCurrentIndex(LivePanel::SoundCard);
    auto* note = live->findChild<QLabel*>(QStringLiteral("liveSoundNote"));
    const int devices = static_cast<int>(SoundCardSource::inputDevices().size());
    QCOMPARE(live->soundInputCount(), devices);
    if (devices == 0)
    {
      QVERIFY2(note->text().contains("No sound input"), qPrintable(note->text()));
      QVERIFY(!start->isEnabled());
    }
    else
      QVERIFY2(note->text().contains(QString::number(devices)), qPrintable(note->text()));
    screenshot(live, QStringLiteral("live-soundcard"));
    kind->setCurrentIndex(LivePanel::ReplaySource);
    QVERIFY(start->isEnabled());

    QTemporaryDir dir;
    const QString rec = dir.filePath(QStringLiteral("live-gui.csv"));
    setText(path, kSample);
    speed->setValue(2.0);
    learning->setValue(1.0);
    QTest::mouseClick(record, Qt::LeftButton, {}, QPoint(5, record->height() / 2));
    QVERIFY(record->isChecked());
    setText(recordPath, rec);

    test::StallProbe probe(5);
    GuiCpuProbe cpuProbe;
    probe.start();
    cpuProbe.start();
    QElapsedTimer clock;
    clock.start();
    QTest::mouseClick(start, Qt::LeftButton);
    qInfo("Start click returned after %lld ms", clock.elapsed());
    QTRY_VERIFY_WITH_TIMEOUT(live->isRunning(), test::kViewWaitMs);
    QVERIFY(!start->isEnabled() && stop->isEnabled());
    // Revolutions arrive: the 3 s run at 2x takes 1.5 s of wall time after the twin is built.
    QTRY_VERIFY_WITH_TIMEOUT(live->revolutionsShown() >= 5, 120000);

    // Pause holds the display while the session goes on.
    QTest::mouseClick(pause, Qt::LeftButton);
    QVERIFY(live->isPaused());
    const auto held = live->revolutionsShown();
    QTest::qWait(300);
    QCOMPARE(live->revolutionsShown(), held);
    QTest::mouseClick(pause, Qt::LeftButton);
    QVERIFY(!live->isPaused());

    // Every tab, as a person clicks through them while the run goes on.
    for (int t = 0; t < tabs->count(); ++t)
    {
      if (t == 6)
        continue; // the 3D view (OpenGL) is measured on its own below
      clock.restart();
      clickTab(tabs, t);
      qInfo("tab %d click returned after %lld ms", t, clock.elapsed());
      QTRY_COMPARE_WITH_TIMEOUT(tabs->currentIndex(), t, test::kWindowWaitMs);
      QTest::qWait(60);
    }
    probe.stop(QStringLiteral("Live panel replay at 2x, every chart tab clicked"));
    cpuProbe.stop(QStringLiteral("Live panel replay at 2x, every chart tab clicked"));
    // The 3D shaft: rendered on a thread of its own (its first frame, VTK's first render, was
    // started when the shaft became known), shown as an image while the run goes on.
    auto* shaft = live->findChild<views::ThreadedShaftView*>();
    QVERIFY(shaft);
    probe.start();
    cpuProbe.start();
    clickTab(tabs, 6);
    QTRY_VERIFY_WITH_TIMEOUT(shaft->framesShown() > 0 || !shaft->failure().isEmpty(), 60000);
    QVERIFY2(shaft->failure().isEmpty(), qPrintable(shaft->failure()));
    const int framesAtShow = shaft->framesShown();
    const bool runningAtShow = live->isRunning();
    QTest::qWait(600);
    probe.stop(QStringLiteral("Live panel: first showing of the 3D shaft tab"));
    cpuProbe.stop(QStringLiteral("Live panel: first showing of the 3D shaft tab"));
    screenshot(live, QStringLiteral("live-shaft-running"));
    qInfo("3D shaft: %d frame(s) when shown, %d after 0.6 s; the session was %s",
          framesAtShow,
          shaft->framesShown(),
          runningAtShow ? "running" : "over");
    {
      // The image shows the rotor: well over 2 % of its pixels differ from the background at
      // the top left corner.
      const QImage f = shaft->frame().convertToFormat(QImage::Format_RGB32);
      QVERIFY(!f.isNull());
      const QRgb corner = f.pixel(2, 2);
      qint64 differing = 0;
      for (int y = 0; y < f.height(); y += 2)
        for (int x = 0; x < f.width(); x += 2)
          differing += qAbs(qGray(f.pixel(x, y)) - qGray(corner)) > 40 ? 1 : 0;
      const double share = differing / (f.width() / 2.0 * f.height() / 2.0);
      QVERIFY2(share > 0.02, qPrintable(QString::number(share)));
    }
    QTRY_VERIFY_WITH_TIMEOUT(!live->isRunning(), 60000);
    qInfo("3D shaft: first render %.0f ms, longest later render %.0f ms (on the renderer's "
          "thread), longest paint of a frame on the GUI thread %.1f ms, %d frames",
          shaft->firstRenderMs(),
          shaft->longestRenderMs(),
          shaft->longestPaintMs(),
          shaft->framesShown());
    qInfo("Live panel: longest draw %.1f ms", live->longestDrawMs());
    for (std::size_t t = 0; t < live->longestTabDrawMs().size(); ++t)
      qInfo("Live panel: tab %d longest view update %.1f ms", int(t), live->longestTabDrawMs()[t]);

    for (const auto& m : live->messages())
      qInfo("event: %s", qPrintable(m));
    // After the run: the views hold what the run gave.
    clickTab(tabs, 0);
    auto* traces = live->findChild<views::TimeTraceView*>();
    QTRY_VERIFY_WITH_TIMEOUT(!traces->csvText().isEmpty(), test::kViewWaitMs);
    QVERIFY2(traces->csvText().contains("X1"), qPrintable(traces->csvText().left(200)));
    clickTab(tabs, 1);
    QTRY_VERIFY2_WITH_TIMEOUT(live->findChild<views::OrbitView*>()->groups().size() == 3,
                              qPrintable(live->findChild<views::OrbitView*>()->groups().join(',')),
                              test::kViewWaitMs);
    clickTab(tabs, 2);
    QTRY_VERIFY_WITH_TIMEOUT(live->findChild<views::SpectrumView*>()->csvText().contains("Y2"),
                             test::kViewWaitMs);
    clickTab(tabs, 3);
    QTRY_VERIFY_WITH_TIMEOUT(live->findChild<views::WaterfallView*>()->dataSets().size() == 6,
                             test::kViewWaitMs);
    clickTab(tabs, 4);
    auto* bode = live->findChild<views::BodeView*>();
    QTRY_VERIFY_WITH_TIMEOUT(
      bode->csvText().contains("measured") && bode->csvText().contains("model"), test::kViewWaitMs);
    screenshot(live, QStringLiteral("live-bode"));
    clickTab(tabs, 5);
    auto* residuals = live->findChild<views::StripChartView*>();
    QTRY_VERIFY_WITH_TIMEOUT(!residuals->data().curves.empty(), test::kViewWaitMs);
    // The thresholds were learned from the first second (the run is 3 s).
    bool thresholds = true;
    for (const auto& c : residuals->data().curves)
      thresholds = thresholds && std::isfinite(c.limit) && c.limit > 0.0 && !c.timeS.empty();
    QVERIFY(thresholds);
    screenshot(live, QStringLiteral("live-residuals"));
    clickTab(tabs, 6);
    QTest::qWait(500);
    screenshot(live, QStringLiteral("live-shaft"));
    clickTab(tabs, 7);

    const QStringList messages = live->messages();
    const QString all = messages.join('\n');
    QVERIFY2(all.contains("stream ended"), qPrintable(all));
    QVERIFY2(all.contains("Recording to"), qPrintable(all));
    QVERIFY2(live->statusText().contains("Stopped"), qPrintable(live->statusText()));
    auto* unbalance = live->findChild<QLabel*>(QStringLiteral("liveUnbalance"));
    QVERIFY2(unbalance->text().contains("g mm"), qPrintable(unbalance->text()));

    // The recording: the whole log, every channel, float32.
    const io::RigLog original = io::readRigLog(kSample.toStdString());
    const io::RigLog back = io::readRigLog(rec.toStdString());
    QCOMPARE(back.channels.size(), original.channels.size());
    for (std::size_t c = 0; c < original.channels.size(); ++c)
    {
      QCOMPARE(back.channels[c].samples.size(), original.channels[c].samples.size());
      for (std::size_t k = 0; k < original.channels[c].samples.size(); k += 37)
        QVERIFY(std::abs(back.channels[c].samples[k] - original.channels[c].samples[k]) <=
                2e-7 * std::abs(original.channels[c].samples[k]) + 1e-30);
    }

    auto lat = live->latenciesMs();
    QVERIFY(!lat.empty());
    std::sort(lat.begin(), lat.end());
    qInfo("Live panel: sample-to-screen latency median %.1f ms, 95th %.1f ms, max %.1f ms over %d "
          "draws",
          lat[lat.size() / 2],
          lat[lat.size() * 95 / 100],
          lat.back(),
          static_cast<int>(lat.size()));
    screenshot(live, QStringLiteral("live-findings"));
    window.document()->markSaved();
  }

  /// Findings as they occur, in the panel: the step run of the tracking tests (RK 4 two-disk
  /// kit at 1206 rpm, 30 g mm at 90 deg added on disk 2 at 5 s; tests/estimation/
  /// SampledStepRun.h, 12 s) written as a log and replayed at 20 x real time with 3 s of
  /// learning: the Findings tab lists the change with its time (within 2 s after the step, the
  /// issue's goal), its location (the disk plane of disk 2) and its evidence, as the CLI's
  /// test_estimation_cli finds it on the same run.
  void stepRunFindingsInThePanel()
  {
    const std::string modelFile = test::modelPath("rk4-two-disk.rotor.json");
    const model::Rotor rotor = model::readModelFile(modelFile);
    const test::FullModelResponse full(rotor);
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("step-run.csv"));
    test::SampledStepRun(full, 2560.0, 256).writeCsv(log.toStdString(), 120);
    ProjectDocument document;
    document.resetToModel(rotor, QString::fromStdString(modelFile));
    LivePanel panel(&document);
    panel.resize(1400, 860);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel, rotortwin::test::kWindowWaitMs));
    auto* path = panel.findChild<QLineEdit*>(QStringLiteral("liveReplayPath"));
    auto* speed = panel.findChild<QDoubleSpinBox*>(QStringLiteral("liveReplaySpeed"));
    auto* learning = panel.findChild<QDoubleSpinBox*>(QStringLiteral("liveLearning"));
    auto* start = panel.findChild<QPushButton*>(QStringLiteral("liveStart"));
    auto* tabs = panel.findChild<QTabWidget*>(QStringLiteral("liveTabs"));
    setText(path, log);
    speed->setValue(20.0);
    learning->setValue(3.0);
    clickTab(tabs, 7);
    QTest::mouseClick(start, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!panel.findings().isEmpty(), 120000);
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning(), 120000);
    const QStringList findings = panel.findings();
    qInfo("findings:\n%s", qPrintable(findings.join('\n')));
    const QString first = findings.front();
    // "T s: unbalance_change at D2 (onset T0 s): evidence".
    const QRegularExpression form(QStringLiteral("^([0-9.]+) s: unbalance_change at (.+) \\(onset "
                                                 "([0-9.]+) s\\): (.+)$"));
    const auto m = form.match(first);
    QVERIFY2(m.hasMatch(), qPrintable(first));
    const double timeS = m.captured(1).toDouble();
    QVERIFY2(timeS >= 5.0 && timeS <= 7.0, qPrintable(first));
    QCOMPARE(m.captured(2), QString::fromStdString(rotor.disks[1].name));
    QVERIFY2(m.captured(4).contains("g mm"), qPrintable(first));
    // The settled report: the step within 10 % and 10 deg of 30 g mm at 90 deg (issue 14).
    const QRegularExpression settled(
      QStringLiteral("changed by ([0-9.]+) \\+- [0-9.]+ g mm at ([0-9.]+) deg"));
    QString settledLine;
    for (const auto& f : findings)
      if (settled.match(f).hasMatch())
        settledLine = f;
    QVERIFY2(!settledLine.isEmpty(), qPrintable(findings.join('\n')));
    const auto sm = settled.match(settledLine);
    QVERIFY2(std::abs(sm.captured(1).toDouble() - 30.0) <= 3.0, qPrintable(settledLine));
    QVERIFY2(std::abs(sm.captured(2).toDouble() - 90.0) <= 10.0, qPrintable(settledLine));
    auto* list = panel.findChild<QListWidget*>(QStringLiteral("liveFindings"));
    QVERIFY(list->isVisible() && list->count() == findings.size());
    screenshot(&panel, QStringLiteral("live-step-findings"));
    document.markSaved();
  }
};

namespace
{
/// Times every event the GUI thread dispatches and logs (qInfo) each that took over 30 ms with
/// its receiver and event type, the outermost ones always, the nested ones with
/// ROTORTWIN_EVENT_TRACE_NESTED=1: what a gap the stall probe finds was spent on.
class EventTimingApplication : public QApplication
{
public:
  using QApplication::QApplication;

  bool notify(QObject* receiver, QEvent* event) override
  {
    if (QThread::currentThread() != thread())
      return QApplication::notify(receiver, event);
    const int type = event->type();
    const char* cls = receiver ? receiver->metaObject()->className() : "-";
    const QString name = receiver ? receiver->objectName() : QString();
    ++m_depth;
    QElapsedTimer t;
    t.start();
    const double cpu0 = threadCpuMs();
    const bool done = QApplication::notify(receiver, event);
    --m_depth;
    const double ms = t.nsecsElapsed() * 1e-6;
    const double cpuMs = threadCpuMs() - cpu0;
    static const bool nested = qEnvironmentVariableIsSet("ROTORTWIN_EVENT_TRACE_NESTED");
    if (ms > 30.0 && (m_depth == 0 || nested))
      qInfo("slow event: %.1f ms (GUI-thread CPU %.1f ms) on %s '%s', event type %d, depth %d",
            ms,
            cpuMs,
            cls,
            qPrintable(name),
            type,
            m_depth);
    return done;
  }

private:
  static double threadCpuMs()
  {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
  }

  int m_depth = 0;
};
} // namespace

int main(int argc, char** argv)
{
  rotortwin::workbench::prepareApplication();
  EventTimingApplication app(argc, argv);
  LivePanelGuiTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "LivePanelGuiTest.moc"
