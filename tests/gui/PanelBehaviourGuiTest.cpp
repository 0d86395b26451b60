/// The panels' behaviour as users met it (issue 9), driven on the real main window under Xvfb
/// with QTest mouse clicks and keys:
///   - a critical-speeds run lists its speeds in a table below the Campbell diagram (sortable
///     by a header click, copied with Ctrl+C), and the view of each new run comes to the front;
///   - the window and the Faults window fit a 1280 x 800 screen;
///   - the Faults diagnosis forgets the previous log's findings on a new log and on an error;
///   - bearing defect diagnosis runs on a log without keyphasor (the CWRU inner-race record)
///     with the geometry and speed typed in, and agrees with rotortwin-cli on the same file;
///   - accepting an identified mode into a bearing sets what its history entry says, and one
///     undo restores both coefficients exactly;
///   - the Norwegian window titles.
/// With ROTORTWIN_SCREENSHOT_DIR set, screenshots of each scenario are saved there.
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "TestSupport.h"

#include "views/BodeView.h"
#include "views/ModeShapeView.h"
#include "views/TimeTraceView.h"
#include "views/WaterfallView.h"
#include "workbench/CriticalSpeedTable.h"
#include "workbench/DiagnosisPage.h"
#include "workbench/FaultsPanel.h"
#include "workbench/JsonBridge.h"
#include "workbench/LiveTuner.h"
#include "workbench/MainWindow.h"
#include "workbench/ModalPanel.h"
#include "workbench/SimulationPanel.h"
#include "workbench/WorkbenchApplication.h"

#include <QAction>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleOptionGroupBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTranslator>
#include <QUndoStack>

#include <cmath>
#include <memory>
#include <numbers>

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
constexpr int kLiveTimeoutMs = 600000;
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kSample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");
const QString kInnerRace =
  QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cwru-bearing/12k_Drive_End_IR007_0_105.mat");
const QString kCantilever =
  QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cantilever-impulse-fft/FFT_data.lvm");

} // namespace

class PanelBehaviourGuiTest : public QObject
{
  Q_OBJECT

  std::unique_ptr<MainWindow> m_window;
  /// The longest event-loop gap of each test function, logged (issue 9: none over 50 ms).
  test::StallProbe m_stall;

  /// Clicks the check box in a checkable group box's title.
  static void clickGroupCheck(QGroupBox* group)
  {
    QStyleOptionGroupBox opt;
    opt.initFrom(group);
    opt.text = group->title();
    opt.lineWidth = 1;
    opt.midLineWidth = 0;
    opt.subControls = QStyle::SC_GroupBoxCheckBox | QStyle::SC_GroupBoxLabel;
    opt.features = QStyleOptionFrame::None;
    opt.state |= QStyle::State_On;
    const QRect box =
      group->style()->subControlRect(QStyle::CC_GroupBox, &opt, QStyle::SC_GroupBoxCheckBox, group);
    QTest::mouseClick(group, Qt::LeftButton, Qt::NoModifier, box.center());
  }

  /// Runs the simulation panel's analysis of this id (chosen with the keys, Run clicked); its
  /// result as a run document (twin/RunDocument.h), empty when there is none.
  QJsonObject runAnalysis(const QString& id)
  {
    SimulationPanel* sim = m_window->simulationPanel();
    dockOf(*m_window, sim)->raise();
    QComboBox* analysis = sim->analysisCombo();
    analysis->setFocus();
    QTest::keyClick(analysis, Qt::Key_Home);
    for (int i = 0; i < analysis->count() && analysis->currentData().toString() != id; ++i)
      QTest::keyClick(analysis, Qt::Key_Down);
    if (analysis->currentData().toString() != id)
      return {};
    const int before = m_window->document()->project().runs.size();
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QElapsedTimer t;
    t.start();
    while ((sim->isRunning() || m_window->document()->project().runs.size() == before) &&
           t.elapsed() < 600000 && !sim->statusText().startsWith(QStringLiteral("Failed")))
      QTest::qWait(50);
    QTest::qWait(50);
    if (m_window->document()->project().runs.size() != before + 1)
      return {};
    const RunRecord& run = m_window->document()->project().runs.back();
    return run.result ? toQtJson(twin::writeRunDocument(*run.result)).toObject() : QJsonObject();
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
    QVERIFY(m_window->openModel(kModel, true));
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QVERIFY2(m_window->liveResult().error.empty(), m_window->liveResult().error.c_str());
  }

  /// A run exported from the simulation panel opens again as a run (a run document, as
  /// rotortwin-cli writes it): the same result, listed and drawn in the critical-speed table
  /// under the file's name; a document with a field missing is refused naming the file and the
  /// field, and adds nothing.
  void runExportedAndOpenedAgainIsTheSameRun()
  {
    QVERIFY2(!runAnalysis(QStringLiteral("critical-speeds")).isEmpty(),
             qPrintable(m_window->simulationPanel()->statusText()));
    SimulationPanel* sim = m_window->simulationPanel();
    const auto& runs = m_window->document()->project().runs;
    const RunRecord original = runs.back();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("critical.json"));
    QVERIFY2(sim->exportRun(runs.size() - 1, path), qPrintable(sim->statusText()));
    QVERIFY(sim->openRunFile(path));
    QCOMPARE(runs.back().name, QStringLiteral("critical"));
    QVERIFY(*runs.back().result == *original.result);
    QCOMPARE(sim->runList()->count(), runs.size());
    int rows = 0;
    for (const CriticalSpeedRow& r : m_window->criticalSpeedTable()->rows())
      rows += r.source == QLatin1String("critical") ? 1 : 0;
    QCOMPARE(rows, int(std::get<twin::CriticalSpeedsRun>(*original.result).criticalSpeeds.size()));

    twin::RunJson doc = twin::writeRunDocument(*original.result);
    doc["critical_speeds"][0].erase("damping_ratio");
    const QString broken = dir.filePath(QStringLiteral("broken.json"));
    {
      QFile file(broken);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write(QByteArray::fromStdString(doc.dump()));
    }
    const auto before = runs.size();
    QVERIFY(!sim->openRunFile(broken));
    QCOMPARE(runs.size(), before);
    QVERIFY2(
      sim->statusText().contains(QStringLiteral("broken.json")) &&
        sim->statusText().contains(QStringLiteral("/critical_speeds/0/damping_ratio: missing")),
      qPrintable(sim->statusText()));
  }

  void criticalSpeedsShowInASortableCopyableTable()
  {
    m_window->viewTabs()->setCurrentIndex(MainWindow::TimeTab);
    const QJsonObject data = runAnalysis(QStringLiteral("critical-speeds"));
    QVERIFY2(!data.isEmpty(), qPrintable(m_window->simulationPanel()->statusText()));
    // The view of the new result comes to the front: the Campbell diagram and its table.
    QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::CampbellTab));
    CriticalSpeedTable* table = m_window->criticalSpeedTable();
    QVERIFY(table->isVisible());
    const QJsonArray speeds = data.value(QStringLiteral("critical_speeds")).toArray();
    QVERIFY(!speeds.isEmpty());
    const QString runName = m_window->document()->project().runs.back().name;
    int runRows = 0;
    for (const CriticalSpeedRow& r : table->rows())
    {
      if (r.source != runName)
        continue;
      ++runRows;
      // A critical speed is where the mode's frequency meets the n x line: f = n N / 60
      // (definition; the root finder stops within 0.01 rpm, so 1e-4 relative).
      RT_COMPARE_REL(r.frequencyHz, r.order * r.speedRpm / 60.0, 1e-4);
      QVERIFY(r.mode >= 1);
      QVERIFY(r.whirl == QLatin1String("forward") || r.whirl == QLatin1String("backward") ||
              r.whirl == QLatin1String("planar"));
      QVERIFY(std::isfinite(r.dampingRatio));
    }
    QCOMPARE(runRows, int(speeds.size()));
    // Every selected run's row reached the widget, with the run's name and its whirl shown.
    int shown = 0;
    for (int row = 0; row < table->rowCount(); ++row)
      if (table->item(row, CriticalSpeedTable::ColSource)->text() == runName)
      {
        ++shown;
        QVERIFY(table->item(row, CriticalSpeedTable::ColMode)
                  ->text()
                  .startsWith(QStringLiteral("mode ")));
        QVERIFY(table->item(row, CriticalSpeedTable::ColDamping)->text() != QStringLiteral("–"));
      }
    QCOMPARE(shown, runRows);

    // The lowest 1x forward critical against the rig: the lab coordinator's "about 33 Hz"
    // (thesis digest, /work/shared/notes). Tolerance 10 %: the thesis' own model found 35 Hz,
    // and this model is the thesis' (not tuned to the rig).
    double first = 0.0;
    for (const CriticalSpeedRow& r : table->rows())
      if (r.source == runName && r.order == 1 && r.whirl == QLatin1String("forward") &&
          (first == 0.0 || r.speedRpm < first))
        first = r.speedRpm;
    qInfo("first 1x forward critical speed %.1f rpm = %.2f Hz", first, first / 60.0);
    RT_COMPARE_REL(first / 60.0, 33.0, 0.10);

    // Sort by speed, descending: a click on the Speed header (ascending is the default).
    QHeaderView* header = table->horizontalHeader();
    auto clickHeader = [&](int column)
    {
      const int x = header->sectionViewportPosition(column) + header->sectionSize(column) / 2;
      QTest::mouseClick(header->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(x, 5));
    };
    auto speedAt = [&](int row)
    { return table->item(row, CriticalSpeedTable::ColSpeed)->text().toDouble(); };
    QCOMPARE(header->sortIndicatorSection(), int(CriticalSpeedTable::ColSpeed));
    for (int row = 1; row < table->rowCount(); ++row)
      QVERIFY(speedAt(row - 1) <= speedAt(row));
    clickHeader(CriticalSpeedTable::ColSpeed);
    QCOMPARE(header->sortIndicatorOrder(), Qt::DescendingOrder);
    for (int row = 1; row < table->rowCount(); ++row)
      QVERIFY(speedAt(row - 1) >= speedAt(row));
    // By damping ratio: numbers sort as numbers (0.05 before 0.5), unknown ones last.
    clickHeader(CriticalSpeedTable::ColDamping);
    QCOMPARE(header->sortIndicatorSection(), int(CriticalSpeedTable::ColDamping));
    double last = -1.0;
    bool unknownSeen = false;
    for (int row = 0; row < table->rowCount(); ++row)
    {
      const QString text = table->item(row, CriticalSpeedTable::ColDamping)->text();
      if (text == QStringLiteral("–"))
      {
        unknownSeen = true;
        continue;
      }
      QVERIFY2(!unknownSeen, "a known damping ratio after an unknown one");
      const double zeta = text.toDouble();
      QVERIFY2(zeta >= last, qPrintable(text));
      last = zeta;
    }
    clickHeader(CriticalSpeedTable::ColSpeed);

    // Copy: click the first row, Ctrl+C; the clipboard holds the header and that row, tab
    // separated, as a spreadsheet takes it.
    const QRect firstRow = table->visualItemRect(table->item(0, CriticalSpeedTable::ColSpeed));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, firstRow.center());
    QTest::keySequence(table, QKeySequence::Copy);
    const QStringList lines =
      QApplication::clipboard()->text().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 2);
    QVERIFY(lines[0].startsWith(QStringLiteral("Speed [rpm]\t")));
    QCOMPARE(lines[1].split(QLatin1Char('\t')).size(), int(CriticalSpeedTable::ColumnCount));
    QCOMPARE(lines[1].split(QLatin1Char('\t')).first(),
             table->item(0, CriticalSpeedTable::ColSpeed)->text());
    screenshot(QStringLiteral("critical-speeds-table"), m_window.get());
  }

  void eachNewRunBringsItsViewToTheFront()
  {
    // Unbalance sweep: Bode, with the run's curves.
    m_window->viewTabs()->setCurrentIndex(MainWindow::OrbitTab);
    QVERIFY(!runAnalysis(QStringLiteral("unbalance")).isEmpty());
    QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::BodeTab));
    const QString sweep = m_window->document()->project().runs.back().name;
    bool drawn = false;
    for (const auto& c : m_window->bodeView()->data().curves)
      drawn = drawn || c.name.endsWith(sweep);
    QVERIFY2(drawn, qPrintable(sweep));

    // Modes at the operating speed: the mode shapes of that run.
    m_window->viewTabs()->setCurrentIndex(MainWindow::TimeTab);
    QVERIFY(!runAnalysis(QStringLiteral("modes")).isEmpty());
    QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::ModeShapeTab));

    // A short time response: time traces in front, and the run-up map chooser on this run.
    SimulationPanel* sim = m_window->simulationPanel();
    QComboBox* analysis = sim->analysisCombo();
    QVERIFY(chooseByKeys(analysis,
                         analysis->itemText(analysis->findData(QStringLiteral("speed-control")))));
    typeInto(sim->durationSpin(), 1.5);
    m_window->viewTabs()->setCurrentIndex(MainWindow::BodeTab);
    QVERIFY(!runAnalysis(QStringLiteral("speed-control")).isEmpty());
    QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::TimeTab));
    const QString response = m_window->document()->project().runs.back().name;
    auto* waterfall =
      qobject_cast<views::WaterfallView*>(m_window->chartView(MainWindow::WaterfallTab));
    QVERIFY(waterfall);
    QVERIFY2(waterfall->data().name.endsWith(response), qPrintable(waterfall->data().name));
    screenshot(QStringLiteral("new-run-time-traces"), m_window.get());
  }

  void windowAndFaultsWindowFitA1280x800Screen()
  {
    // Minimum sizes: a 1280 x 800 screen, less the window frame (about 30 px of title bar).
    const QSize minimum = m_window->minimumSizeHint().expandedTo(m_window->minimumSize());
    qInfo("main window minimum %d x %d", minimum.width(), minimum.height());
    for (auto* d : m_window->findChildren<QDockWidget*>())
      qInfo("  dock %s minimum %d x %d",
            qPrintable(d->objectName()),
            d->minimumSizeHint().width(),
            d->minimumSizeHint().height());
    QVERIFY2(minimum.width() <= 1280, qPrintable(QString::number(minimum.width())));
    QVERIFY2(minimum.height() <= 770, qPrintable(QString::number(minimum.height())));
    m_window->resize(1280, 770);
    // The X server applies the resize when it gets to it (a fixed wait was a guess at that).
    QTRY_COMPARE_WITH_TIMEOUT(m_window->size(), QSize(1280, 770), test::kWindowWaitMs);

    // The Faults window as Ctrl+Shift+F opens it: within the window, and every page's run
    // button reachable (the pages scroll).
    QDockWidget* faults = m_window->faultsDock();
    faults->hide();
    faults->setProperty("placed", false);
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QTest::keyClick(m_window.get(), Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY_WITH_TIMEOUT(faults->isVisible(), test::kWindowWaitMs);
    const QSize faultsMinimum = faults->minimumSizeHint().expandedTo(faults->minimumSize());
    qInfo("Faults window %d x %d, minimum %d x %d",
          faults->width(),
          faults->height(),
          faultsMinimum.width(),
          faultsMinimum.height());
    QVERIFY(faultsMinimum.width() <= 1280 && faultsMinimum.height() <= 770);
    QVERIFY(faults->width() <= 1280 && faults->height() <= 770);
    auto* scroll = qobject_cast<QScrollArea*>(faults->widget());
    QVERIFY(scroll);
    FaultsPanel* panel = m_window->faultsPanel();
    for (int page = 0; page < FaultsPanel::PageCount; ++page)
    {
      test::faultsPages(panel)->setCurrentIndex(page);
      const char* runName = page == FaultsPanel::LoadCasePage         ? "runLoadCases"
                            : page == FaultsPanel::UpdatingPage       ? "runUpdate"
                            : page == FaultsPanel::IdentificationPage ? "runIdentification"
                                                                      : "runDiagnosis";
      auto* run = test::childNamed<QPushButton>(panel, QLatin1String(runName));
      QTest::qWait(50);
      scroll->ensureWidgetVisible(run);
      QTest::qWait(50);
      QVERIFY2(!run->visibleRegion().isEmpty(), qPrintable(QString::number(page)));
    }
    screenshot(QStringLiteral("faults-1280x800"), faults);
    screenshot(QStringLiteral("window-1280x800"), m_window.get());
    faults->hide();
    m_window->resize(1600, 1000);
    QTest::qWait(200);
  }

  void diagnosisForgetsThePreviousLogsFindings()
  {
    FaultsPanel* panel = m_window->faultsPanel();
    test::faultsPages(panel)->setCurrentIndex(FaultsPanel::DiagnosisPage);
    // The shipped sample (a twin run with keyphasor): findings for it.
    QVERIFY(m_window->importLogDirect(kSample, true));
    QCOMPARE(test::childNamed<QComboBox>(panel, QStringLiteral("faultsLog"))->currentText(),
             QStringLiteral("rk4-thesis-simulated-sample.csv"));
    QTest::mouseClick(test::childNamed<QPushButton>(panel, QStringLiteral("runDiagnosis")),
                      Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isRunning() && panel->diagnosis()->result().has_value(),
                             300000);
    QVERIFY(test::childNamed<QTableWidget>(panel, QStringLiteral("findingsTable"))->rowCount() > 0);
    QVERIFY(panel->diagnosis()->subject().contains(QStringLiteral("rk4-thesis-simulated-sample")));

    // A new log (the CWRU record, no keyphasor): the sample's findings go.
    QVERIFY(m_window->importLogDirect(kInnerRace, true));
    QCOMPARE(test::childNamed<QComboBox>(panel, QStringLiteral("faultsLog"))->currentText(),
             QStringLiteral("12k_Drive_End_IR007_0_105.mat"));
    QVERIFY(!panel->diagnosis()->result().has_value());
    QCOMPARE(test::childNamed<QTableWidget>(panel, QStringLiteral("findingsTable"))->rowCount(), 0);
    QCOMPARE(test::childNamed<QTableWidget>(panel, QStringLiteral("monitorTable"))->rowCount(), 0);
    QVERIFY(panel->diagnosis()->subject().isEmpty());

    // Back to the sample, diagnose, then to the CWRU log and Diagnose without a geometry: the
    // error is shown in place, naming the log and what is missing, and no findings stay.
    test::childNamed<QComboBox>(panel, QStringLiteral("faultsLog"))->setFocus();
    QVERIFY(chooseByKeys(test::childNamed<QComboBox>(panel, QStringLiteral("faultsLog")),
                         QStringLiteral("rk4-thesis-simulated-sample.csv")));
    QTest::mouseClick(test::childNamed<QPushButton>(panel, QStringLiteral("runDiagnosis")),
                      Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isRunning() && panel->diagnosis()->result().has_value(),
                             300000);
    QVERIFY(chooseByKeys(test::childNamed<QComboBox>(panel, QStringLiteral("faultsLog")),
                         QStringLiteral("12k_Drive_End_IR007_0_105.mat")));
    QTest::mouseClick(test::childNamed<QPushButton>(panel, QStringLiteral("runDiagnosis")),
                      Qt::LeftButton);
    QVERIFY(!panel->isRunning());
    const QString error = test::faultsPageMessage(panel, FaultsPanel::DiagnosisPage);
    QVERIFY2(error.contains(QStringLiteral("12k_Drive_End_IR007_0_105.mat")) &&
               error.contains(QStringLiteral("keyphasor")),
             qPrintable(error));
    QVERIFY(!panel->diagnosis()->result().has_value());
    QCOMPARE(test::childNamed<QTableWidget>(panel, QStringLiteral("findingsTable"))->rowCount(), 0);
    QVERIFY(panel->diagnosis()->subject().isEmpty());
  }

  void bearingDiagnosisWithoutKeyphasorAgreesWithTheCli()
  {
    // The CWRU drive-end inner-race record (0.007 in EDM pit, 12 kHz, no keyphasor). Its
    // README: SKF 6205-2RS, 9 balls of 0.3126 in on a 1.537 in pitch, motor at about 1797 rpm;
    // BPFI = 5.4152 x shaft speed = 162.19 Hz.
    FaultsPanel* panel = m_window->faultsPanel();
    m_window->faultsDock()->show();
    test::faultsPages(panel)->setCurrentIndex(FaultsPanel::DiagnosisPage);
    QCOMPARE(test::childNamed<QComboBox>(panel, QStringLiteral("faultsLog"))->currentText(),
             QStringLiteral("12k_Drive_End_IR007_0_105.mat"));
    QGroupBox* bearing = test::childNamed<QGroupBox>(panel, QStringLiteral("diagnosisBearing"));
    auto* scroll = qobject_cast<QScrollArea*>(m_window->faultsDock()->widget());
    if (scroll)
      scroll->ensureWidgetVisible(bearing);
    QVERIFY(!bearing->isChecked());
    clickGroupCheck(bearing);
    QVERIFY(bearing->isChecked());
    // An impossible geometry first: refused in place, naming the field; nothing runs.
    typeInto(test::childNamed<QSpinBox>(panel, QStringLiteral("bearingElements")), 9);
    typeInto(test::childNamed<QDoubleSpinBox>(panel, QStringLiteral("bearingElementDiameter")),
             1.537);
    typeInto(test::childNamed<QDoubleSpinBox>(panel, QStringLiteral("bearingPitchDiameter")),
             0.3126);
    QTest::mouseClick(test::childNamed<QPushButton>(panel, QStringLiteral("runDiagnosis")),
                      Qt::LeftButton);
    QVERIFY(!panel->isRunning());
    QVERIFY2(
      test::faultsPageMessage(panel, FaultsPanel::DiagnosisPage).contains(QStringLiteral("pitch")),
      qPrintable(test::faultsPageMessage(panel, FaultsPanel::DiagnosisPage)));
    typeInto(test::childNamed<QDoubleSpinBox>(panel, QStringLiteral("bearingElementDiameter")),
             0.3126);
    typeInto(test::childNamed<QDoubleSpinBox>(panel, QStringLiteral("bearingPitchDiameter")),
             1.537);
    typeInto(test::childNamed<QDoubleSpinBox>(panel, QStringLiteral("bearingContactAngle")), 0.0);
    typeInto(test::childNamed<QDoubleSpinBox>(panel, QStringLiteral("diagnosisSpeed")), 1797.0);
    // The worker stops running before its finished signal reaches the panel: wait for that.
    QSignalSpy finished(panel, &FaultsPanel::jobFinished);
    QTest::mouseClick(test::childNamed<QPushButton>(panel, QStringLiteral("runDiagnosis")),
                      Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 300000);
    QVERIFY2(panel->diagnosis()->result().has_value(),
             qPrintable(test::faultsPageMessage(panel, FaultsPanel::DiagnosisPage)));
    const FaultDiagnosisRun& run = *panel->diagnosis()->result();
    QCOMPARE(run.speedRpm, 1797.0);
    QVERIFY(run.residuals.empty());
    for (const auto& f : run.findings)
      qInfo("finding %s %.3f [%s] %s Hz: %s",
            f.kind.c_str(),
            f.confidence,
            f.channel.c_str(),
            f.frequencyHz ? qPrintable(QString::number(*f.frequencyHz, 'f', 2)) : "-",
            f.evidence.c_str());
    const signal::Finding* inner = nullptr;
    for (const auto& f : run.findings)
      if (f.kind == "bearing_inner_race" && QString::fromStdString(f.channel).contains("DE"))
      {
        inner = &f;
        break;
      }
    QVERIFY2(inner, "no inner-race finding on the drive-end channel");
    QVERIFY(inner->frequencyHz.has_value());
    // The finding names the kinematic BPFI of the geometry typed in; the README's published
    // multiple 5.4152 x 1797 / 60 = 162.19 Hz (tolerance 1e-4: the README rounds to 5 digits).
    // The measured line itself was found within the 2 % slip window around it.
    RT_COMPARE_REL(*inner->frequencyHz, 5.4152 * 1797.0 / 60.0, 1e-4);
    QCOMPARE(test::childNamed<QTableWidget>(panel, QStringLiteral("findingsTable"))->rowCount(),
             int(run.findings.size()));
    QVERIFY(
      panel->diagnosis()->subject().contains(QStringLiteral("12k_Drive_End_IR007_0_105.mat")));
    screenshot(QStringLiteral("faults-bearing-diagnosis"), m_window->faultsDock());

    // The CLI on the same file with the same geometry and speed: the same findings, in the same
    // order, with the same confidences and frequencies (the same library calls; 1e-9 relative).
    QProcess cli;
    cli.start(QStringLiteral(ROTORTWIN_CLI_PATH),
              { QStringLiteral("diagnose"),
                kInnerRace,
                QStringLiteral("--rpm"),
                QStringLiteral("1797"),
                QStringLiteral("--bearing-geometry"),
                QStringLiteral("9,0.3126,1.537,0"),
                QStringLiteral("--json") });
    QVERIFY(cli.waitForFinished(300000));
    QCOMPARE(cli.exitCode(), 0);
    const QJsonObject answer = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
    const QJsonArray findings = answer.value(QStringLiteral("findings")).toArray();
    QCOMPARE(int(run.findings.size()), int(findings.size()));
    for (int i = 0; i < findings.size(); ++i)
    {
      const QJsonObject f = findings[i].toObject();
      const signal::Finding& g = run.findings[static_cast<std::size_t>(i)];
      QCOMPARE(QString::fromStdString(g.kind), f.value(QStringLiteral("kind")).toString());
      QCOMPARE(QString::fromStdString(g.channel), f.value(QStringLiteral("channel")).toString());
      RT_COMPARE_REL(g.confidence, f.value(QStringLiteral("confidence")).toDouble(), 1e-9);
      if (g.frequencyHz)
        RT_COMPARE_REL(*g.frequencyHz, f.value(QStringLiteral("frequency_hz")).toDouble(), 1e-9);
    }
    clickGroupCheck(bearing);
    m_window->faultsDock()->hide();
  }

  void acceptingAModeSetsWhatTheHistorySaysAndUndoRestoresIt()
  {
    // The cantilever hammer test (real FFT, peaks at 6.62, 41.4, 117.5 Hz) into bearing
    // "B1 outboard" in x, first stiffness only, then stiffness and damping.
    QVERIFY(m_window->importLogDirect(kCantilever, true));
    ModalPanel* modal = m_window->modalPanel();
    dockOf(*m_window, modal)->raise();
    QVERIFY(chooseByKeys(modal->logCombo(), QStringLiteral("FFT_data.lvm")));
    int spectrum = -1;
    for (int i = 0; i < modal->channelCombo()->count(); ++i)
      if (modal->channelCombo()->itemText(i).startsWith(QStringLiteral("[spectrum]")))
        spectrum = i;
    QVERIFY(spectrum >= 0);
    QVERIFY(chooseByKeys(modal->channelCombo(), modal->channelCombo()->itemText(spectrum)));
    typeInto(modal->bandLowSpin(), 3.0);
    typeInto(modal->bandHighSpin(), 150.0);
    QTest::mouseClick(modal->identifyButton(), Qt::LeftButton);
    // The identification runs on a worker (JobRunner); the results arrive when it ends.
    QTRY_VERIFY_WITH_TIMEOUT(!modal->isIdentifying(), 60000);
    QVERIFY2(!modal->peaks().empty(), qPrintable(modal->messageText()));
    // A result with a damping ratio (peak + half power gives one), chosen with a click.
    int row = -1;
    for (std::size_t i = 0; i < modal->peaks().size() && row < 0; ++i)
      if (std::isfinite(modal->peaks()[i].dampingRatio))
        row = static_cast<int>(i);
    QVERIFY(row >= 0);
    QTableWidget* results = modal->resultTable();
    QTest::mouseClick(results->viewport(),
                      Qt::LeftButton,
                      Qt::NoModifier,
                      results->visualItemRect(results->item(row, 0)).center());
    QCOMPARE(results->currentRow(), row);
    QVERIFY(chooseByKeys(modal->bearingCombo(), QStringLiteral("B1 outboard")));
    QVERIFY(chooseByKeys(modal->directionCombo(), QStringLiteral("x")));
    QVERIFY(!modal->applyDampingCheck()->isChecked());

    QUndoStack* undo = m_window->document()->undoStack();
    const auto before = m_window->document()->rotor().bearings[0].coefficients;
    QVERIFY(!before.empty());
    const double k0 = before[0].kxxNPerM, c0 = before[0].cxxNsPerM;
    QCOMPARE(c0, 11490.0); // models/rk4-thesis.rotor.json
    const IdentifiedPeak peak = modal->peaks()[static_cast<std::size_t>(row)];
    const double m = modal->massSpin()->value();
    const double wn = 2.0 * std::numbers::pi * peak.frequencyHz;
    // Equivalent single degree of freedom: k = m wn^2, c = 2 m zeta wn (closed form).
    const double kExpected = m * wn * wn;
    const double cExpected = 2.0 * m * peak.dampingRatio * wn;

    // Stiffness only: kxx set, cxx untouched, and the history says kxx only.
    QTest::mouseClick(modal->acceptButton(), Qt::LeftButton);
    const auto& b1 = m_window->document()->rotor().bearings[0].coefficients[0];
    RT_COMPARE_REL(b1.kxxNPerM, kExpected, 1e-12);
    QCOMPARE(b1.cxxNsPerM, c0);
    QString text = undo->text(undo->index() - 1);
    QVERIFY2(text.contains(QStringLiteral("kxx")) && !text.contains(QStringLiteral("cxx")),
             qPrintable(text));
    QVERIFY2(modal->messageText().contains(QStringLiteral("damping was left")),
             qPrintable(modal->messageText()));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QTest::keySequence(m_window.get(), QKeySequence::Undo);
    QCOMPARE(m_window->document()->rotor().bearings[0].coefficients[0].kxxNPerM, k0);
    QCOMPARE(m_window->document()->rotor().bearings[0].coefficients[0].cxxNsPerM, c0);

    // Stiffness and damping, chosen with a click on "also damping": both set, both named.
    QTest::mouseClick(modal->applyDampingCheck(), Qt::LeftButton);
    QVERIFY(modal->applyDampingCheck()->isChecked());
    QTest::mouseClick(modal->acceptButton(), Qt::LeftButton);
    const auto& b1b = m_window->document()->rotor().bearings[0].coefficients[0];
    RT_COMPARE_REL(b1b.kxxNPerM, kExpected, 1e-12);
    RT_COMPARE_REL(b1b.cxxNsPerM, cExpected, 1e-12);
    text = undo->text(undo->index() - 1);
    QVERIFY2(text.contains(QStringLiteral("kxx")) && text.contains(QStringLiteral("cxx")),
             qPrintable(text));
    qInfo("history: %s (cxx %g -> %g N s/m)", qPrintable(text), c0, b1b.cxxNsPerM);
    screenshot(QStringLiteral("modal-accept-both"), m_window.get());
    // One undo restores both, exactly.
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QTest::keySequence(m_window.get(), QKeySequence::Undo);
    const auto after = m_window->document()->rotor().bearings[0].coefficients;
    QCOMPARE(after.size(), before.size());
    for (std::size_t i = 0; i < after.size(); ++i)
    {
      QCOMPARE(after[i].kxxNPerM, before[i].kxxNPerM);
      QCOMPARE(after[i].cxxNsPerM, before[i].cxxNsPerM);
      QCOMPARE(after[i].kyyNPerM, before[i].kyyNPerM);
      QCOMPARE(after[i].cyyNsPerM, before[i].cyyNsPerM);
    }
    QTest::mouseClick(modal->applyDampingCheck(), Qt::LeftButton);
  }

  void norwegianWindowTitlesNameWhatTheWindowsAre()
  {
    // "Feil" alone reads as "error"; the Faults window holds fault studies (Feilstudier, as its
    // menu entry says). The other titles are nouns, not the imperative of a verb.
    QTranslator nb;
    QVERIFY(nb.load(QStringLiteral("rotortwin_nb"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&nb);
    QCoreApplication::processEvents();
    QHash<QString, QString> titles;
    for (auto* d : m_window->findChildren<QDockWidget*>())
      titles.insert(d->objectName(), d->windowTitle());
    QCoreApplication::removeTranslator(&nb);
    QCoreApplication::processEvents();
    qInfo("%s", qPrintable(QStringList(titles.values()).join(QStringLiteral(", "))));
    QCOMPARE(titles.value(QStringLiteral("dockFaults")), QStringLiteral("Feilstudier"));
    QCOMPARE(titles.value(QStringLiteral("dockCompare")), QStringLiteral("Sammenligning"));
    QCOMPARE(titles.value(QStringLiteral("dockModal")), QStringLiteral("Modalidentifikasjon"));
    for (const QString& t : titles)
      QVERIFY2(t != QStringLiteral("Feil"), qPrintable(t));
    QCOMPARE(m_window->faultsDock()->windowTitle(), QStringLiteral("Faults"));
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
  QApplication app(argc, argv);
  PanelBehaviourGuiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "PanelBehaviourGuiTest.moc"
