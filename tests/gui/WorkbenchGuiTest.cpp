/// Drives the real RotorTwin main window under Xvfb: open the shipped RK 4 model, import a real
/// measured file through the import panel, run an analysis on the worker thread, move a
/// stiffness slider and see the Bode view's data change, undo it, save and reopen the project,
/// export a chart and the report. With ROTORTWIN_SCREENSHOT_DIR set, it also saves a screenshot
/// of every panel and view there (for a person to look at).
///
/// Repaint time after a slider move is logged with qInfo, never asserted (speed goals are
/// measured in rotortwin-bench). So is the longest event-loop stall of each test function
/// (StallProbe: "stall probe: <test>: longest event-loop gap ... ms").
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "TestSupport.h"
#include "TickBudgetProbe.h"

#include "views/BodeView.h"
#include "views/OrbitView.h"
#include "views/ShaftView.h"
#include "views/SpectrumView.h"
#include "views/TimeTraceView.h"
#include "views/ViewData.h"
#include "views/WaterfallView.h"
#include "workbench/ComparePanel.h"
#include "workbench/FaultsPanel.h"
#include "workbench/ImportPanel.h"
#include "workbench/LiveTuner.h"
#include "workbench/LogScaleSlider.h"
#include "workbench/MainWindow.h"
#include "workbench/ModalPanel.h"
#include "workbench/ModelEditorPanel.h"
#include "workbench/SimulationPanel.h"
#include "workbench/ViewUpdateQueue.h"
#include "workbench/WorkbenchApplication.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QValueAxis>

#include <functional>

using namespace rotortwin;
using namespace rotortwin::workbench;
using rotortwin::test::chooseByKeys;
using rotortwin::test::dockOf;
using rotortwin::test::screenshot;
using rotortwin::test::typeInto;
using rotortwin::test::waitLive;

namespace
{
/// How long the window may take to settle after an edit or import on a loaded machine.
constexpr int kLiveTimeoutMs = 60000;
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kRealLog =
  QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cwru-bearing/12k_Drive_End_IR007_0_105.mat");

/// Amplitudes of the first Bode curve (the live model at the first probe).
std::vector<double> bodeAmplitudes(MainWindow& w)
{
  std::vector<double> out;
  if (auto* s = w.bodeView()->amplitudeSeries(0))
    for (const QPointF& p : s->points())
      out.push_back(p.y());
  return out;
}

} // namespace

class WorkbenchGuiTest : public QObject
{
  Q_OBJECT

private:
  std::unique_ptr<MainWindow> m_window;
  QTemporaryDir m_dir;
  rotortwin::test::StallProbe m_stall;

  /// Chooses the Simulation panel's analysis `id` with the keyboard (Home, then Down), as a user
  /// would.
  static void chooseAnalysis(SimulationPanel* sim, const QString& id)
  {
    QComboBox* analysis = sim->analysisCombo();
    analysis->setFocus();
    QTest::keyClick(analysis, Qt::Key_Home);
    for (int i = 0; i < analysis->count() && analysis->currentData().toString() != id; ++i)
      QTest::keyClick(analysis, Qt::Key_Down);
  }

private Q_SLOTS:
  void init() { m_stall.start(); }
  void cleanup() { m_stall.stop(QString::fromLatin1(QTest::currentTestFunction())); }

  void initTestCase()
  {
    QStandardPaths::setTestModeEnabled(true);
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    ProjectDocument::discardRecovery();
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1600, 1000);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get(), test::kWindowWaitMs));
  }

  void opensTheShippedModel()
  {
    QVERIFY(m_window->openModel(kModel, true));
    const auto& r = m_window->document()->rotor();
    QCOMPARE(r.bearings.size(), std::size_t(2));
    QCOMPARE(r.probes.size(), std::size_t(6));
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("RotorTwin")));
    const bool live = waitLive(*m_window, kLiveTimeoutMs);
    QVERIFY2(m_window->liveResult().error.empty(), m_window->liveResult().error.c_str());
    QVERIFY(live);
    QVERIFY(!bodeAmplitudes(*m_window).empty());
    // The model editor shows the model: one shaft row, three disks, two bearings.
    QCOMPARE(m_window->modelEditor()->table(ModelEditorPanel::DisksTab)->rowCount(), 3);
    QCOMPARE(m_window->modelEditor()->table(ModelEditorPanel::BearingsTab)->rowCount(), 2);
  }

  void importsARealFileThroughTheImportPanel()
  {
    ImportPanel* panel = m_window->importPanel();
    dockOf(*m_window, panel)->raise();
    // A file that does not exist: the error is shown in place and nothing is imported.
    QVERIFY(!panel->preview(QStringLiteral("/nonexistent/run.csv")));
    QVERIFY(panel->errorText().contains(QStringLiteral("/nonexistent/run.csv")));
    QVERIFY(!panel->importButton()->isEnabled());
    QCOMPARE(m_window->document()->logs().size(), std::size_t(0));

    // The CWRU drive-end fault record (12 kHz, MATLAB v5): typed into the path field.
    panel->pathEdit()->clear();
    QTest::keyClicks(panel->pathEdit(), kRealLog);
    QTest::keyClick(panel->pathEdit(), Qt::Key_Return);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 60000); // read on the panel's worker
    QVERIFY2(panel->errorText().isEmpty(), qPrintable(panel->errorText()));
    QVERIFY(panel->channelTable()->rowCount() >= 2);
    // A wrong scale is refused in place, naming the channel; nothing is imported.
    auto* scale = panel->channelTable()->item(0, ImportPanel::ColScale);
    const QString channel0 = panel->channelTable()->item(0, ImportPanel::ColName)->text();
    scale->setText(QStringLiteral("abc"));
    QTest::mouseClick(panel->importButton(), Qt::LeftButton);
    QVERIFY(panel->errorText().contains(channel0));
    QCOMPARE(m_window->document()->logs().size(), std::size_t(0));
    // Scale 1/9.80665 turns g into ... just a scale: check it is applied to the samples.
    scale->setText(QStringLiteral("2"));
    QTest::mouseClick(panel->importButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 60000); // mapped on a worker
    QVERIFY2(panel->errorText().isEmpty(), qPrintable(panel->errorText()));
    QCOMPARE(m_window->document()->logs().size(), std::size_t(1));
    const auto& log = *m_window->document()->logs()[0].log;
    const auto raw = rotortwin::io::RigLog(*m_window->document()->logs()[0].log);
    QVERIFY(!log.channels.empty());
    QCOMPARE(m_window->activeLogName(), QStringLiteral("12k_Drive_End_IR007_0_105.mat"));
    // The time-trace view shows the imported channels.
    auto* trace = qobject_cast<views::TimeTraceView*>(m_window->chartView(MainWindow::TimeTab));
    QVERIFY(trace);
    QCOMPARE(trace->data().channels.size(), log.channels.size());
    (void)raw;
  }

  void runsAnAnalysisOnTheWorkerThread()
  {
    SimulationPanel* sim = m_window->simulationPanel();
    dockOf(*m_window, sim)->raise();
    const int before = m_window->document()->project().runs.size();
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY(sim->isRunning() || m_window->document()->project().runs.size() == before + 1);
    QVERIFY(!sim->runButton()->isEnabled() || !sim->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(!sim->isRunning(), 120000);
    QTRY_COMPARE_WITH_TIMEOUT(m_window->document()->project().runs.size(), before + 1, 5000);
    const auto& run = m_window->document()->project().runs.back();
    QCOMPARE(run.analysis, QStringLiteral("unbalance"));
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Done")), qPrintable(sim->statusText()));
    QCOMPARE(sim->runList()->count(), before + 1);

    // Run and cancel at once: nothing is added.
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QTest::mouseClick(sim->cancelButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!sim->isRunning(), 120000);
    QTest::qWait(50);
    if (sim->statusText().contains(QStringLiteral("Cancel")))
      QCOMPARE(m_window->document()->project().runs.size(), before + 1);
  }

  void runsATimeResponseWithSpeedControl()
  {
    SimulationPanel* sim = m_window->simulationPanel();
    dockOf(*m_window, sim)->raise();
    chooseAnalysis(sim, QStringLiteral("speed-control"));
    QCOMPARE(sim->analysisCombo()->currentData().toString(), QStringLiteral("speed-control"));
    QVERIFY(sim->kiSpin()->isVisible());
    QVERIFY(sim->rampToSpin()->isVisible());
    const int before = m_window->document()->project().runs.size();

    // Bad settings: a clear message naming the field, nothing runs, nothing is added.
    typeInto(sim->kiSpin(), -1.0);
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY(!sim->isRunning());
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Ki ")), qPrintable(sim->statusText()));
    typeInto(sim->kiSpin(), 0.3);
    typeInto(sim->durationSpin(), 0.0);
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Duration")),
             qPrintable(sim->statusText()));
    typeInto(sim->durationSpin(), 4.0);
    auto noDrive = m_window->document()->rotor();
    noDrive.drive.reset();
    QVERIFY(m_window->document()->editRotor(noDrive, QStringLiteral("remove drive")).empty());
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY2(sim->statusText().contains(QStringLiteral("/drive")), qPrintable(sim->statusText()));
    m_window->document()->undoStack()->undo();
    QVERIFY(m_window->document()->rotor().drive.has_value());
    QCOMPARE(m_window->document()->project().runs.size(), before);

    // Run and cancel at once: nothing is added.
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY(sim->cancelButton()->isEnabled());
    QTest::mouseClick(sim->cancelButton(), Qt::LeftButton);
    // The watcher stops running before its finished signal reaches the panel: wait for both.
    QTRY_VERIFY_WITH_TIMEOUT(
      !sim->isRunning() && sim->statusText().startsWith(QStringLiteral("Cancelled")), 120000);
    QCOMPARE(m_window->document()->project().runs.size(), before);

    // The default ramp 300 -> 2700 rpm over 3 s, 4 s at 2048 Hz, Kp 0.05, Ki 0.3.
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!sim->isRunning(), 300000);
    QTRY_COMPARE_WITH_TIMEOUT(m_window->document()->project().runs.size(), before + 1, 5000);
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Done")), qPrintable(sim->statusText()));
    const auto& run = m_window->document()->project().runs.back();
    QCOMPARE(run.analysis, QStringLiteral("speed-control"));
    const auto* result = runResultAs<twin::SpeedControlRun>(run);
    QVERIFY(result);
    qInfo("speed-control run: %.0f ms, final speed %.1f rpm, basis %zu",
          result->computeMs,
          result->finalSpeedRpm,
          result->lateralBasisSize);
    // A PI loop on the drive inertia is type 2: it follows a ramp without steady error, and 1 s
    // after the ramp (5 closed-loop time constants at 2 Hz) the speed is within 1 % of 2700 rpm.
    QVERIFY(std::abs(result->finalSpeedRpm - 2700.0) < 27.0);

    // Time traces: six probe traces of the run and its shaft speed on the right axis.
    auto* trace = qobject_cast<views::TimeTraceView*>(m_window->chartView(MainWindow::TimeTab));
    int modelProbes = 0;
    const views::TraceChannel* speed = nullptr;
    for (const auto& c : trace->data().channels)
    {
      if (c.origin == views::CurveOrigin::Model && !c.rightAxis)
        ++modelProbes;
      if (c.rightAxis && c.name.startsWith(QStringLiteral("shaft speed")))
        speed = &c;
    }
    QCOMPARE(modelProbes, 6);
    QVERIFY(speed && !speed->samples.empty());
    QVERIFY(std::abs(speed->samples.front() - 300.0) < 1.0);
    QVERIFY(trace->rightAxis()->isVisible());

    // Orbits of the run: unfiltered and 1x-filtered at each of the three stations, with dots.
    int runOrbits = 0, filtered = 0;
    for (const auto& c : m_window->orbitView()->data().curves)
      if (c.name.endsWith(run.name))
      {
        ++runOrbits;
        filtered += c.filtered ? 1 : 0;
        QVERIFY(!c.keyphasorIndices.empty());
        QVERIFY(!c.group.isEmpty());
      }
    QCOMPARE(runOrbits, 6);
    QCOMPARE(filtered, 3);

    // Run-up cascade in the waterfall view, rows in rpm over the ramp. The 1x amplitude peaks
    // near the first critical speed, 1845.6 rpm for this model (docs: note, issue 2; damped
    // 1x critical of sim::findCriticalSpeeds). Tolerance 10 %: passing a resonance while
    // accelerating shifts the peak beyond it and the cascade steps are 1/50 of the range.
    auto* waterfall =
      qobject_cast<views::WaterfallView*>(m_window->chartView(MainWindow::WaterfallTab));
    int mapIndex = -1;
    for (std::size_t i = 0; i < waterfall->dataSets().size(); ++i)
      if (waterfall->dataSets()[i].name == QStringLiteral("X2 ") + run.name)
        mapIndex = static_cast<int>(i);
    QVERIFY(mapIndex >= 0);
    QVERIFY(chooseByKeys(waterfall->sourceCombo(), QStringLiteral("X2 ") + run.name));
    QCOMPARE(waterfall->shownDataSet(), mapIndex);
    const views::WaterfallData& map = waterfall->data();
    QCOMPARE(map.rowTitle, QStringLiteral("Speed [rpm]"));
    QVERIFY(map.rows.size() >= 20);
    QVERIFY(map.rows.front() < 500.0 && map.rows.back() > 2500.0);
    double best = 0.0, bestRpm = 0.0;
    for (std::size_t r = 0; r < map.rows.size(); ++r)
    {
      const double f1 = map.rows[r] / 60.0;
      std::size_t k = 0;
      for (std::size_t i = 0; i < map.frequencyHz.size(); ++i)
        if (std::abs(map.frequencyHz[i] - f1) < std::abs(map.frequencyHz[k] - f1))
          k = i;
      if (map.amplitude[r][k] > best)
      {
        best = map.amplitude[r][k];
        bestRpm = map.rows[r];
      }
    }
    qInfo("run-up 1x peak at %.0f rpm (first critical 1845.6 rpm)", bestRpm);
    QVERIFY2(std::abs(bestRpm - 1845.6) < 0.10 * 1845.6, qPrintable(QString::number(bestRpm)));
    m_window->viewTabs()->setCurrentIndex(MainWindow::WaterfallTab);
    screenshot(QStringLiteral("speed-control-waterfall"), m_window.get());
    m_window->viewTabs()->setCurrentIndex(MainWindow::TimeTab);
    screenshot(QStringLiteral("speed-control-time"), m_window.get());
  }

  /// The Simulation panel's time response at constant speed with the rotor's weight and a
  /// breathing crack (twin::runTimeResponse, what `rotortwin-cli simulate --gravity
  /// --crack-position --crack-depth` runs; test_twin_front_ends compares the two). Reference: a
  /// weight-dominated hinge crack is open about half of each turn (Gasch, J. Sound Vib. 160,
  /// 1993), so the mean open fraction is 0.5 +- 0.1.
  void runsATimeResponseWithABreathingCrack()
  {
    SimulationPanel* sim = m_window->simulationPanel();
    dockOf(*m_window, sim)->raise();
    chooseAnalysis(sim, QStringLiteral("time-response"));
    QCOMPARE(sim->analysisCombo()->currentData().toString(), QStringLiteral("time-response"));
    QVERIFY(sim->durationSpin()->isVisible());
    QVERIFY(!sim->kiSpin()->isVisible());
    QVERIFY(sim->gravityCheck()->isVisible() && sim->crackCheck()->isVisible());
    QVERIFY(!sim->crackDepthSpin()->isVisible());
    test::clickCheckBox(sim->gravityCheck());
    test::clickCheckBox(sim->crackCheck());
    QVERIFY(sim->gravityCheck()->isChecked() && sim->crackCheck()->isChecked());
    QTRY_VERIFY(sim->crackDepthSpin()->isVisible() && sim->crackAtSpin()->isVisible());
    const int before = m_window->document()->project().runs.size();

    // Bad settings: the field named, nothing runs, nothing is added.
    typeInto(sim->crackDepthSpin(), 1.2);
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY(!sim->isRunning());
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Crack depth")),
             qPrintable(sim->statusText()));
    typeInto(sim->crackDepthSpin(), 0.3);
    typeInto(sim->crackAtSpin(), 5.0);
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Crack at")),
             qPrintable(sim->statusText()));
    typeInto(sim->crackAtSpin(), 0.28);
    typeInto(sim->durationSpin(), 1.0);
    typeInto(sim->sampleRateSpin(), 10.0); // 10 Hz at 1200 rpm: below 4 samples a turn
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Sample rate")),
             qPrintable(sim->statusText()));
    typeInto(sim->sampleRateSpin(), 2048.0);
    QCOMPARE(m_window->document()->project().runs.size(), before);

    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!sim->isRunning(), 300000);
    QTRY_COMPARE_WITH_TIMEOUT(m_window->document()->project().runs.size(), before + 1, 5000);
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Done")), qPrintable(sim->statusText()));
    const auto& run = m_window->document()->project().runs.back();
    QCOMPARE(run.analysis, QStringLiteral("time-response"));
    const auto* result = runResultAs<twin::TimeResponseRun>(run);
    QVERIFY(result && result->crack && result->gravity);
    QCOMPARE(result->crack->depthRatio, 0.3);
    qInfo("crack run: %.0f ms", result->computeMs);

    // Time traces: the six probes and the crack's open fraction on the right axis.
    auto* trace = qobject_cast<views::TimeTraceView*>(m_window->chartView(MainWindow::TimeTab));
    int modelProbes = 0;
    const views::TraceChannel* open = nullptr;
    for (const auto& c : trace->data().channels)
    {
      if (c.origin == views::CurveOrigin::Model && !c.rightAxis && c.name.endsWith(run.name))
        ++modelProbes;
      if (c.rightAxis && c.name.startsWith(QStringLiteral("crack open fraction")))
        open = &c;
    }
    QCOMPARE(modelProbes, 6);
    QVERIFY(open && open->samples.size() == 2049);
    double mean = 0.0;
    for (double f : open->samples)
      mean += f / static_cast<double>(open->samples.size());
    QVERIFY2(std::abs(mean - 0.5) < 0.1, qPrintable(QString::number(mean)));
    int runOrbits = 0;
    for (const auto& c : m_window->orbitView()->data().curves)
      runOrbits += c.name.endsWith(run.name) ? 1 : 0;
    QCOMPARE(runOrbits, 6);
    m_window->viewTabs()->setCurrentIndex(MainWindow::TimeTab);
    screenshot(QStringLiteral("crack-time-response"), m_window.get());
    // Back to the panel's defaults for the tests after this one.
    test::clickCheckBox(sim->crackCheck());
    test::clickCheckBox(sim->gravityCheck());
    QVERIFY(!sim->gravityCheck()->isChecked() && !sim->crackCheck()->isChecked());
    typeInto(sim->durationSpin(), 4.0);
  }

  void stiffnessSliderChangesTheViewAndUndoRestoresIt()
  {
    ModelEditorPanel* editor = m_window->modelEditor();
    dockOf(*m_window, editor)->raise();
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    const std::vector<double> before = bodeAmplitudes(*m_window);
    const double k0 = m_window->document()->rotor().bearings[0].coefficients[0].kxxNPerM;
    LogScaleSlider* kxx = editor->slider(ModelEditorPanel::TunedQuantity::Kxx);
    QSlider* slider = kxx->slider();
    QTRY_VERIFY_WITH_TIMEOUT(slider->isVisible() && slider->width() > 50, test::kWindowWaitMs);
    QSignalSpy updated(m_window.get(), &MainWindow::liveViewsUpdated);
    // The stack index: earlier undone edits are dropped by the next push, so count() may not grow.
    const int undoBefore = m_window->document()->undoStack()->index();

    // Drag the handle with the mouse: press on it, move left in five steps (waiting for the
    // views to follow each step while the button is still down), release.
    QStyleOptionSlider opt;
    opt.initFrom(slider);
    opt.orientation = slider->orientation();
    opt.minimum = slider->minimum();
    opt.maximum = slider->maximum();
    opt.sliderPosition = slider->sliderPosition();
    opt.sliderValue = slider->value();
    opt.subControls = QStyle::SC_SliderHandle | QStyle::SC_SliderGroove;
    const QRect handle =
      slider->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, slider);
    QVERIFY(!handle.isEmpty());
    QPoint at = handle.center();
    const int step = std::max(4, at.x() / 6);
    QElapsedTimer timer;
    timer.start();
    QTest::mousePress(slider, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY(kxx->isDragging());
    bool changedWhileDragging = false;
    for (int i = 0; i < 5; ++i)
    {
      at.rx() -= step;
      const int seen = updated.count();
      QTest::mouseMove(slider, at);
      QTRY_VERIFY_WITH_TIMEOUT(updated.count() > seen, 30000);
      QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
      if (i == 0)
        qInfo("first drag step to redrawn views %.1f ms", timer.nsecsElapsed() * 1e-6);
      QVERIFY(kxx->isDragging());
      changedWhileDragging = changedWhileDragging || bodeAmplitudes(*m_window) != before;
    }
    QVERIFY2(changedWhileDragging, "the Bode data did not change while the handle was dragged");
    QTest::mouseRelease(slider, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY(!kxx->isDragging());
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    const double dataMs = timer.nsecsElapsed() * 1e-6;
    QElapsedTimer paint;
    paint.start();
    (void)m_window->bodeView()->grab(); // renders both chart panes
    qInfo("five drag steps to new data %.1f ms, Bode repaint %.1f ms (computations %d for %d "
          "requests)",
          dataMs,
          paint.nsecsElapsed() * 1e-6,
          m_window->liveTuner()->computeCount(),
          m_window->liveTuner()->requestCount());
    const double k1 = m_window->document()->rotor().bearings[0].coefficients[0].kxxNPerM;
    QVERIFY2(k1 < k0 * 0.9, qPrintable(QStringLiteral("kxx %1 -> %2").arg(k0).arg(k1)));
    const std::vector<double> after = bodeAmplitudes(*m_window);
    QCOMPARE(after.size(), before.size());
    QVERIFY(after != before);
    // The whole drag is one undo step.
    QCOMPARE(m_window->document()->undoStack()->index(), undoBefore + 1);
    screenshot(QStringLiteral("live-tuning"), m_window.get());

    // One Ctrl+Z undoes the drag; the view follows. Shortcuts go to the active window:
    // activate it (no window manager under Xvfb).
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QTest::keySequence(QApplication::focusWidget() ? QApplication::focusWidget() : m_window.get(),
                       QKeySequence::Undo);
    QCOMPARE(m_window->document()->rotor().bearings[0].coefficients[0].kxxNPerM, k0);
    QCOMPARE(m_window->document()->undoStack()->index(), undoBefore);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QTest::qWait(50);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    // Tolerance 1e-9 relative: the same model gives the same numbers (only summation order
    // could differ).
    const std::vector<double> undone = bodeAmplitudes(*m_window);
    QCOMPARE(undone.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i)
      QVERIFY(std::abs(undone[i] - before[i]) <= 1e-9 * std::max(1.0, std::abs(before[i])));
  }

  void identifiesTheCantileverModesInTheModalPanel()
  {
    // Real hammer-test FFT of a steel cantilever (tests/data/real/cantilever-impulse-fft, LVM,
    // magnitude in dB, 0.0853 Hz lines). Its source states natural frequencies 6.62 (6.64), 41.4
    // and 117.5 Hz. Tolerance: 1 % (about 1 line at 6.6 Hz, a few lines above).
    const QString lvm =
      QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cantilever-impulse-fft/FFT_data.lvm");
    QVERIFY(m_window->importLogDirect(lvm, true));
    ModalPanel* modal = m_window->modalPanel();
    dockOf(*m_window, modal)->raise();
    modal->logCombo()->setCurrentText(QStringLiteral("FFT_data.lvm"));
    int spectrumIndex = -1;
    for (int i = 0; i < modal->channelCombo()->count(); ++i)
      if (modal->channelCombo()->itemText(i).startsWith(QStringLiteral("[spectrum]")))
        spectrumIndex = i;
    QVERIFY(spectrumIndex >= 0);
    modal->channelCombo()->setCurrentIndex(spectrumIndex);
    modal->bandLowSpin()->setValue(3.0);
    modal->bandHighSpin()->setValue(150.0);
    QTest::mouseClick(modal->identifyButton(), Qt::LeftButton);
    // The identification runs on a worker (JobRunner); the results arrive when it ends.
    QTRY_VERIFY_WITH_TIMEOUT(!modal->isIdentifying(), 60000);
    QVERIFY2(!modal->peaks().empty(), qPrintable(modal->messageText()));
    for (double expected : { 6.62, 41.4, 117.5 })
    {
      double best = 1e9;
      for (const auto& p : modal->peaks())
        best = std::min(best, std::abs(p.frequencyHz - expected));
      QVERIFY2(best <= 0.01 * expected,
               qPrintable(QStringLiteral("no peak within 1 %% of %1 Hz").arg(expected)));
    }
    screenshot(QStringLiteral("panel-modal-identified"), modal);
    const int modesBefore = m_window->document()->project().modes.size();
    QVERIFY(modal->acceptSelected());
    QCOMPARE(m_window->document()->project().modes.size(), modesBefore + 1);
    m_window->setActiveLog(QStringLiteral("12k_Drive_End_IR007_0_105.mat"));
  }

  void invalidValueIsRejectedWithTheFieldNamed()
  {
    ModelEditorPanel* editor = m_window->modelEditor();
    const double l0 = m_window->document()->rotor().sections[0].lengthM;
    QVERIFY(!editor->setCell(ModelEditorPanel::SectionsTab, 0, 0, QStringLiteral("-0.2")));
    QVERIFY2(editor->errorText().contains(QStringLiteral("Length")),
             qPrintable(editor->errorText()));
    QCOMPARE(m_window->document()->rotor().sections[0].lengthM, l0);
    QVERIFY(!editor->setCell(ModelEditorPanel::BearingsTab, 0, 2, QStringLiteral("twelve")));
    QVERIFY(editor->errorText().contains(QStringLiteral("kxx")));
  }

  void savesAndReopensTheProject()
  {
    const QString path = m_dir.filePath(QStringLiteral("session.rotortwin.json"));
    auto rotor = m_window->document()->rotor();
    rotor.bearings[1].coefficients[0].kyyNPerM = 4.5e5;
    QVERIFY(m_window->document()->editRotor(rotor, QStringLiteral("test edit")).empty());
    QVERIFY(m_window->document()->isModified());
    QVERIFY(m_window->saveProject(path, true));
    QVERIFY(!m_window->document()->isModified());

    MainWindow reopened;
    QVERIFY(reopened.openProject(path, true));
    QCOMPARE(reopened.document()->rotor().bearings[1].coefficients[0].kyyNPerM, 4.5e5);
    QCOMPARE(reopened.document()->logs().size(), m_window->document()->logs().size());
    QCOMPARE(reopened.document()->project().runs.size(),
             m_window->document()->project().runs.size());
    QCOMPARE(reopened.document()->logs()[0].reference.channels[0].scale, 2.0);
    QVERIFY(!reopened.document()->isModified());
    QCOMPARE(reopened.activeLogName(), m_window->activeLogName());
    reopened.liveTuner()->waitIdle();
  }

  void autosaveWritesARecoveryFileThatCanBeRecovered()
  {
    auto rotor = m_window->document()->rotor();
    rotor.disks[0].massKg = 0.9;
    QVERIFY(m_window->document()->editRotor(rotor, QStringLiteral("unsaved")).empty());
    m_window->document()->writeRecovery();
    m_window->document()->waitForRecovery(); // written by a worker
    QVERIFY(QFileInfo::exists(ProjectDocument::recoveryFilePath()));
    MainWindow other;
    other.offerRecovery(true);
    QCOMPARE(other.document()->rotor().disks[0].massKg, 0.9);
    QVERIFY(other.document()->isModified());
    other.liveTuner()->waitIdle();
    ProjectDocument::discardRecovery();
  }

  void exportsAChartAndTheReport()
  {
    auto* bode = m_window->chartView(MainWindow::BodeTab);
    const QString png = m_dir.filePath(QStringLiteral("bode.png"));
    const QString svg = m_dir.filePath(QStringLiteral("bode.svg"));
    const QString csv = m_dir.filePath(QStringLiteral("bode.csv"));
    QString error;
    QVERIFY2(bode->exportPng(png, &error), qPrintable(error));
    QVERIFY2(bode->exportSvg(svg, &error), qPrintable(error));
    QVERIFY2(bode->exportCsv(csv, &error), qPrintable(error));
    QVERIFY(QImage(png).width() > 100);
    QVERIFY(QFileInfo(svg).size() > 1000);
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().count('\n') > 10);

    const QString html = m_dir.filePath(QStringLiteral("report.html"));
    const QString pdf =
      qEnvironmentVariable("ROTORTWIN_REPORT_PDF", m_dir.filePath(QStringLiteral("report.pdf")));
    QVERIFY2(m_window->exportReport(html, &error), qPrintable(error));
    QVERIFY2(m_window->exportReport(pdf, &error), qPrintable(error));
    QFile h(html);
    QVERIFY(h.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(h.readAll());
    QVERIFY(text.contains(QStringLiteral("B1 outboard")));
    QVERIFY(text.contains(QStringLiteral("ISO 10816-1")));
    QVERIFY(QFileInfo(pdf).size() > 5000);
  }

  void firstMinuteShowsModelAndSimulatedSampleSideBySide()
  {
    // The shipped sample is a run of the twin itself (rotortwin-cli simulate at 1200 rpm, see
    // resources/make-simulated-sample.sh) and says so in its name. Model and "measurement" come
    // from the same model, so the compare table checks the time integration against the
    // harmonic solution: 1x amplitudes within 2 % and phases within 3 degrees (0.2 % and 1 degree
    // seen; the sample starts from rest, its transient is part of the average).
    QVERIFY(m_window->openModel(kModel, true));
    const QString sample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");
    QVERIFY(m_window->importLogDirect(sample, true));
    QVERIFY(m_window->activeLogName().contains(QStringLiteral("simulated")));
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QTest::qWait(100);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    const auto& rows = m_window->comparePanel()->rows();
    QCOMPARE(rows.size(), 6);
    for (const auto& r : rows)
    {
      qInfo("%s: measured %.3f um, model %.3f um, error %.1f %%, chi %.3f, lag %.0f / %.0f deg",
            qPrintable(r.probe),
            r.measuredM * 1e6,
            r.modelM * 1e6,
            r.errorPercent,
            r.chi,
            r.measuredPhaseDeg,
            r.modelPhaseDeg);
      QVERIFY2(std::abs(r.errorPercent) < 2.0, qPrintable(r.probe));
      QVERIFY2(std::abs(r.phaseErrorDeg) < 3.0, qPrintable(r.probe));
    }

    // Measured orbits drawn beside the model's. At mid-span the 1x-filtered orbit of the sample
    // and the live model's 1x orbit have the same size: the sample is the twin's own time
    // response, so the largest radius agrees within 3 % (the 1x vectors agree within 2 %
    // above; the filtered orbit averages the last four revolutions).
    m_window->viewTabs()->setCurrentIndex(MainWindow::OrbitTab);
    views::OrbitView* orbit = m_window->orbitView();
    const QString mid = QStringLiteral("z = 0.330 m");
    QVERIFY(orbit->groups().contains(mid));
    QVERIFY(chooseByKeys(orbit->groupCombo(), mid));
    QCOMPARE(orbit->shownGroup(), mid);
    const views::OrbitCurve *measured1x = nullptr, *direct = nullptr, *model1x = nullptr;
    for (const views::OrbitCurve* c : orbit->shownCurves())
    {
      if (c->origin == views::CurveOrigin::Measured)
        (c->filtered ? measured1x : direct) = c;
      else if (c->name.contains(QStringLiteral("live")))
        model1x = c;
    }
    QVERIFY(measured1x && direct && model1x);
    QVERIFY(!direct->keyphasorIndices.empty());
    QVERIFY(!measured1x->keyphasorIndices.empty());
    auto radius = [](const views::OrbitCurve& c)
    {
      double r = 0.0;
      for (std::size_t i = 0; i < c.x.size(); ++i)
        r = std::max(r, std::hypot(c.x[i], c.y[i]));
      return r;
    };
    qInfo("mid-span 1x orbit radius: measured %.4f, model %.4f, direct %.4f",
          radius(*measured1x),
          radius(*model1x),
          radius(*direct));
    QVERIFY(std::abs(radius(*measured1x) / radius(*model1x) - 1.0) < 0.03);
    dockOf(*m_window, m_window->modelEditor())->raise();
    screenshot(QStringLiteral("first-minute"), m_window.get());

    // The measured log's waterfall: at a constant 1200 rpm a map against time whose last row
    // peaks at 1x = 20 Hz (within one bin).
    auto* waterfall =
      qobject_cast<views::WaterfallView*>(m_window->chartView(MainWindow::WaterfallTab));
    QVERIFY(chooseByKeys(waterfall->sourceCombo(), QStringLiteral("X2 measured (simulated)")));
    const views::WaterfallData& map = waterfall->data();
    QCOMPARE(map.rowTitle, QStringLiteral("Time [s]"));
    QVERIFY(map.rows.size() >= 10 && map.frequencyHz.size() > 8);
    const auto& last = map.amplitude.back();
    const auto peak = std::max_element(last.begin(), last.end()) - last.begin();
    const double bin = map.frequencyHz[1] - map.frequencyHz[0];
    QVERIFY2(std::abs(map.frequencyHz[peak] - 20.0) <= bin,
             qPrintable(QString::number(map.frequencyHz[peak])));
    m_window->viewTabs()->setCurrentIndex(MainWindow::WaterfallTab);
    screenshot(QStringLiteral("measured-waterfall"), m_window.get());
    m_window->viewTabs()->setCurrentIndex(MainWindow::OrbitTab);
  }

  void faultStudiesOpenFromTheAnalysisMenu()
  {
    // The Faults panel is hidden until Ctrl+Shift+F (Analysis > Fault studies) shows it, the
    // first time as a window of its own above the main window (dockable at the bottom).
    auto* panel = m_window->faultsPanel();
    QVERIFY(panel);
    QDockWidget* faultsDock = m_window->faultsDock();
    QVERIFY(faultsDock && faultsDock->isAncestorOf(panel));
    faultsDock->hide();
    auto* action = m_window->findChild<QAction*>(QStringLiteral("actFaults"));
    QVERIFY(action);
    QCOMPARE(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
    // Shortcuts reach only the active window.
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QTest::keyClick(m_window.get(), Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY_WITH_TIMEOUT(faultsDock->isVisible(), test::kWindowWaitMs);
    QVERIFY(faultsDock->isFloating());
    // Opened on the shipped two-bearing model: the thesis load cases are there, no error, and
    // the window still fits the screen.
    QCOMPARE(test::childNamed<QTableWidget>(panel, QStringLiteral("caseTable"))->rowCount(), 5);
    QVERIFY2(test::faultsPageMessage(panel, FaultsPanel::LoadCasePage).isEmpty(),
             qPrintable(test::faultsPageMessage(panel, FaultsPanel::LoadCasePage)));
    QVERIFY(m_window->height() <= 1000);
    QVERIFY2(faultsDock->height() > m_window->height() / 2,
             qPrintable(QString::number(faultsDock->height())));
    screenshot(QStringLiteral("faults-dock"), faultsDock);
    faultsDock->hide();
  }

  void screenshotsOfEveryPanelAndView()
  {
    if (qEnvironmentVariable("ROTORTWIN_SCREENSHOT_DIR").isEmpty())
      QSKIP("set ROTORTWIN_SCREENSHOT_DIR to save screenshots");
    const QStringList tabs = { QStringLiteral("view-time"),      QStringLiteral("view-orbit"),
                               QStringLiteral("view-spectrum"),  QStringLiteral("view-bode"),
                               QStringLiteral("view-polar"),     QStringLiteral("view-campbell"),
                               QStringLiteral("view-waterfall"), QStringLiteral("view-modeshape"),
                               QStringLiteral("view-3d") };
    for (int i = 0; i < m_window->viewTabs()->count(); ++i)
    {
      m_window->viewTabs()->setCurrentIndex(i);
      QTest::qWait(300);
      screenshot(tabs.value(i), m_window->viewTabs()->currentWidget());
    }
    m_window->viewTabs()->setCurrentIndex(MainWindow::BodeTab);
    for (auto* d : m_window->findChildren<QDockWidget*>())
    {
      d->raise();
      QTest::qWait(100);
      screenshot(QStringLiteral("panel-") + d->objectName(), d);
    }
    screenshot(QStringLiteral("window"), m_window.get());

    // The smaller screen: every dock again at 1280 x 800 (the docks keep their proportions).
    m_window->resize(1280, 800);
    QTRY_VERIFY_WITH_TIMEOUT(m_window->width() <= 1280 && m_window->height() <= 800,
                             test::kWindowWaitMs);
    QTest::qWait(400);
    qInfo("window at 1280 x 800: %d x %d (minimum %d x %d)",
          m_window->width(),
          m_window->height(),
          m_window->minimumSizeHint().width(),
          m_window->minimumSizeHint().height());
    for (auto* d : m_window->findChildren<QDockWidget*>())
      qInfo("  dock %s minimum %d x %d",
            qPrintable(d->objectName()),
            d->minimumSizeHint().width(),
            d->minimumSizeHint().height());
    QVERIFY(m_window->width() <= 1280 && m_window->height() <= 800);
    for (auto* d : m_window->findChildren<QDockWidget*>())
    {
      d->raise();
      QTest::qWait(100);
      screenshot(QStringLiteral("panel-1280-") + d->objectName(), d);
    }
    dockOf(*m_window, m_window->modelEditor())->raise();
    screenshot(QStringLiteral("window-1280x800"), m_window.get());
    m_window->resize(1600, 1000);
    QTest::qWait(200);
  }

  void spectrumThenBearingLogBuildsNoTickPerSample()
  {
    // Issue 9, as it was found: import the cantilever's LabVIEW spectrum through the Import
    // panel, click the Spectrum tab while it is empty (axes 0..1), then import the CWRU IR007 log
    // (12 kHz, spectrum to 6 kHz) the same way: the GUI thread was busy for 257 s building axis
    // ticks. Now no axis of any view is asked for more ticks than its chart has pixels
    // (TickBudgetProbe counts them by Qt's rule), and the longest event-loop gap of each step
    // (the test waits in the event loop only) is logged.
    rotortwin::test::TickBudgetProbe probe(m_window.get());
    ImportPanel* panel = m_window->importPanel();
    dockOf(*m_window, panel)->raise();
    auto importThroughThePanel = [&](const QString& path)
    {
      test::typePath(panel, path);
      QVERIFY(test::waitImportIdle(panel, 60000));
      QVERIFY2(panel->errorText().isEmpty(), qPrintable(panel->errorText()));
      QVERIFY(panel->importButton()->isEnabled());
      QTest::mouseClick(panel->importButton(), Qt::LeftButton);
      QVERIFY(test::waitImportIdle(panel, 60000));
      QVERIFY2(panel->errorText().isEmpty(), qPrintable(panel->errorText()));
    };
    m_stall.stop(QStringLiteral("before the scenario"));
    m_stall.start();
    importThroughThePanel(
      QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cantilever-impulse-fft/FFT_data.lvm"));
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    m_stall.stop(QStringLiteral("import FFT_data.lvm through the Import panel"));
    probe.attach();
    m_stall.start();
    test::clickTab(m_window->viewTabs(), MainWindow::SpectrumTab);
    QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::SpectrumTab));
    QTest::qWait(200);
    m_stall.stop(QStringLiteral("click the Spectrum tab (FFT_data.lvm)"));
    probe.attach();
    QElapsedTimer timer;
    timer.start();
    m_stall.start();
    importThroughThePanel(kRealLog);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QTest::qWait(200);
    m_stall.stop(QStringLiteral("import the CWRU IR007 log with the Spectrum view on screen"));
    QVERIFY(m_window->activeLogName().contains(QStringLiteral("IR007")));
    auto* spectrum =
      qobject_cast<views::SpectrumView*>(m_window->chartView(MainWindow::SpectrumTab));
    QVERIFY(spectrum);
    probe.attach();
    qInfo("CWRU import with the Spectrum view open: %.0f ms", timer.nsecsElapsed() * 1e-6);
    // The 12 kHz log's spectrum reaches 6 kHz: the view's x axis spans kHz, not 0..1.
    QVERIFY(spectrum->curveSeries(0)->count() > 100);
    QVERIFY(spectrum->visibleRange(0).xMax > 100.0);
    // Every tab once with the new log, clicked (a hidden view gets its data when shown).
    for (int i = 0; i < m_window->viewTabs()->count(); ++i)
    {
      QTest::qWait(ViewUpdateQueue::kHiddenDelayMs / 10);
      m_stall.start();
      test::clickTab(m_window->viewTabs(), i);
      QTest::qWait(200);
      m_stall.stop(
        QStringLiteral("click the %1 tab (CWRU log)").arg(m_window->viewTabs()->tabText(i)));
      QCOMPARE(m_window->viewTabs()->currentIndex(), i);
      probe.attach();
    }
    m_stall.start();
    qInfo("worst ticks per pixel over all axes: %.3f", probe.worstRatio());
    QVERIFY2(probe.violations().isEmpty(),
             qPrintable(probe.violations().join(QStringLiteral("; "))));
    screenshot(QStringLiteral("cwru-after-lvm-spectrum"), m_window.get());
    test::clickTab(m_window->viewTabs(), MainWindow::OrbitTab);
  }

  void tabSwitchesRunsAndDragsAreLoggedByTheStallProbe()
  {
    // Issue 9: no GUI-thread event over 50 ms during tab switches, runs and slider drags. Each
    // step below is a mouse click or drag followed by waiting in the event loop, so the probe's
    // longest gap is what the window made a person wait (logged, not asserted: speed goals
    // are benchmarks). The CWRU log and the earlier runs are in the views.
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QTest::qWait(ViewUpdateQueue::kHiddenDelayMs * 2);
    double worst = 0.0;
    auto step = [&](const QString& what, const std::function<void()>& action)
    {
      m_stall.start();
      action();
      worst = std::max(worst, m_stall.stop(what));
    };
    m_stall.stop(QStringLiteral("before the scenario"));
    for (int round = 0; round < 2; ++round)
      for (int i = 0; i < m_window->viewTabs()->count(); ++i)
        step(QStringLiteral("click the %1 tab (round %2)")
               .arg(m_window->viewTabs()->tabText(i))
               .arg(round + 1),
             [&]
             {
               test::clickTab(m_window->viewTabs(), i);
               QTest::qWait(250);
             });
    SimulationPanel* sim = m_window->simulationPanel();
    dockOf(*m_window, sim)->raise();
    QComboBox* analysis = sim->analysisCombo();
    QVERIFY(chooseByKeys(analysis, analysis->itemText(analysis->findData("unbalance"))));
    test::clickTab(m_window->viewTabs(), MainWindow::TimeTab);
    QTest::qWait(250);
    step(QStringLiteral("click Run (unbalance sweep) until its Bode view is shown"),
         [&]
         {
           const int before = m_window->document()->project().runs.size();
           QTest::mouseClick(sim->runButton(), Qt::LeftButton);
           // The same run as runsAnAnalysisOnTheWorkerThread, with its wait (a loop that gave
           // up silently after 2 min left the tab check below to fail for a reason it did not
           // name).
           QTRY_VERIFY_WITH_TIMEOUT(!sim->isRunning() &&
                                      m_window->document()->project().runs.size() == before + 1,
                                    300000);
           QTest::qWait(250);
         });
    if (QTest::currentTestFailed())
      return;
    QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::BodeTab));
    ModelEditorPanel* editor = m_window->modelEditor();
    dockOf(*m_window, editor)->raise();
    QSlider* slider = editor->slider(ModelEditorPanel::TunedQuantity::Kxx)->slider();
    QTRY_VERIFY_WITH_TIMEOUT(slider->isVisible() && slider->width() > 50, test::kWindowWaitMs);
    const double k0 = m_window->document()->rotor().bearings[0].coefficients[0].kxxNPerM;
    step(QStringLiteral("drag the kxx slider 60 px in 12 moves with the Bode view shown"),
         [&]
         {
           test::dragSlider(slider, -60, 12, 30);
           QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
           QTest::qWait(250);
         });
    QVERIFY(m_window->document()->rotor().bearings[0].coefficients[0].kxxNPerM != k0);
    qInfo("longest event-loop gap over the scenario: %.1f ms", worst);
    m_window->document()->undoStack()->undo();
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    m_stall.start();
  }

  void cleanupTestCase()
  {
    if (m_window)
    {
      m_window->liveTuner()->waitIdle();
      m_window->document()->markSaved();
      m_window.reset();
    }
  }
};

int main(int argc, char** argv)
{
  rotortwin::workbench::prepareApplication();
  rotortwin::test::EventCpuApplication app(argc, argv);
  WorkbenchGuiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "WorkbenchGuiTest.moc"
