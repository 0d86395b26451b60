/// Drives the real Faults panel with QTest on the shipped RK 4 thesis model and its simulated
/// sample log (models/rk4-thesis-simulated-sample.csv: `rotortwin-cli simulate` of that very
/// model at 1200 rpm with a keyphasor, resources/make-simulated-sample.sh). Because the sample
/// is a time integration of the model, the model's harmonic solution is the reference for every
/// measured number here: the compare panel's test finds 1x amplitudes within 0.2 % and phases
/// within 1 degree (asserted there with 2 % and 3 degrees; the same tolerances are used here).
/// The sample's only excitation is the model's unbalance: 3.0e-5 kg m (30 g mm) at 0 deg on disk
/// D2 at z = 0.36 m (models/rk4-thesis.rotor.json), which the identification must find.
/// With ROTORTWIN_SCREENSHOT_DIR set, screenshots of the panel's pages and both views are saved.
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "views/ResidualMapView.h"
#include "views/TornadoView.h"
#include "workbench/DiagnosisPage.h"
#include "workbench/FaultIdentificationPage.h"
#include "workbench/FaultsPanel.h"
#include "workbench/LoadCasePage.h"
#include "workbench/LogLoader.h"
#include "workbench/ProjectDocument.h"
#include "workbench/UpdatingPage.h"
#include "workbench/WorkbenchApplication.h"
#include "workbench/WorkerPool.h"

#include <QAction>
#include <QApplication>
#include <QBarCategoryAxis>
#include <QBarSet>
#include <QCheckBox>
#include <QComboBox>
#include <QHorizontalBarSeries>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QMainWindow>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QThreadPool>
#include <QUndoStack>

#include <memory>

using namespace rotortwin;
using namespace rotortwin::workbench;
using rotortwin::test::childNamed;
using rotortwin::test::screenshot;

namespace
{
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kSample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");

LoadedLog loadSample(const model::Rotor& rotor, bool withKeyphasor = true)
{
  const io::RigLog raw = readRawLog(kSample);
  LogReference ref;
  ref.path = kSample;
  ref.name = withKeyphasor ? QStringLiteral("rk4-thesis-simulated-sample.csv")
                           : QStringLiteral("sample without keyphasor");
  ref.simulated = true;
  ref.channels = guessMapping(raw, rotor);
  if (!withKeyphasor)
    for (auto& c : ref.channels)
      if (c.role == ChannelMapping::Role::Keyphasor)
        c.role = ChannelMapping::Role::Unused;
  return mapLog(raw, ref);
}

QTabWidget* pagesOf(FaultsPanel& panel)
{
  return rotortwin::test::faultsPages(&panel);
}

/// The message shown in place on a page (errors name what is missing); empty when none.
QString pageMessage(FaultsPanel& panel, int page)
{
  return rotortwin::test::faultsPageMessage(&panel, page);
}

QString statusText(FaultsPanel& panel)
{
  return childNamed<QLabel>(&panel, QStringLiteral("faultsStatus"))->text();
}

QProgressBar* progressBar(FaultsPanel& panel)
{
  return childNamed<QProgressBar>(&panel, QStringLiteral("faultsProgress"));
}

QPushButton* button(FaultsPanel& panel, const char* name)
{
  return childNamed<QPushButton>(&panel, QLatin1String(name));
}

/// The optimiser iteration the progress bar shows ("iteration N of at most M"); -1 otherwise.
int updateIteration(FaultsPanel& panel)
{
  static const QRegularExpression shown(QStringLiteral("^iteration (\\d+) of"));
  const QRegularExpressionMatch m = shown.match(progressBar(panel)->text());
  return m.hasMatch() ? m.captured(1).toInt() : -1;
}

/// Replaces a line edit's text with keys, as a user does.
void typeText(QLineEdit* edit, const QString& text)
{
  edit->setFocus();
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Backspace);
  QTest::keyClicks(edit, text);
}

/// Shows a page by clicking its tab, then clicks one of its buttons.
void clickOnPage(FaultsPanel& panel, int page, const char* buttonName)
{
  rotortwin::test::clickTab(pagesOf(panel), page);
  QTest::mouseClick(button(panel, buttonName), Qt::LeftButton);
}

bool waitIdle(FaultsPanel& panel, int timeoutMs = 300000)
{
  QElapsedTimer t;
  t.start();
  while (panel.isRunning() && t.elapsed() < timeoutMs)
    QTest::qWait(20);
  QTest::qWait(20);
  return !panel.isRunning();
}

} // namespace

class FaultsPanelTest : public QObject
{
  Q_OBJECT

  std::unique_ptr<QMainWindow> m_window;
  ProjectDocument* m_document = nullptr;
  FaultsPanel* m_panel = nullptr;
  model::Rotor m_original;
  QTemporaryDir m_dir;

  rotortwin::test::StallProbe m_stall;

private Q_SLOTS:
  // Each test's longest event-loop gap and longest single GUI-thread event, logged.
  void init() { m_stall.start(); }
  void cleanup() { m_stall.stop(QString::fromLatin1(QTest::currentTestFunction())); }

  void initTestCase()
  {
    m_window = std::make_unique<QMainWindow>();
    m_document = new ProjectDocument(m_window.get());
    m_original = model::readModelFile(kModel.toStdString());
    m_document->resetToModel(m_original, kModel);
    m_document->addLog(loadSample(m_original));
    m_panel = new FaultsPanel(m_document, m_window.get());
    m_window->setCentralWidget(m_panel);
    // Ctrl+Z as the main window wires it: the document's undo stack behind QKeySequence::Undo.
    QAction* undo = m_document->undoStack()->createUndoAction(m_window.get());
    undo->setShortcut(QKeySequence::Undo);
    m_window->addAction(undo);
    m_window->resize(1280, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get(), test::kWindowWaitMs));
    QCOMPARE(childNamed<QComboBox>(m_panel, QStringLiteral("faultsLog"))->count(), 1);
  }

  void errorsNameWhatIsMissing()
  {
    // No log: every study that needs the measured vectors says so in place and starts nothing.
    ProjectDocument empty;
    empty.resetToModel(m_original, kModel);
    FaultsPanel noLog(&empty);
    noLog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&noLog, test::kWindowWaitMs));
    clickOnPage(noLog, FaultsPanel::IdentificationPage, "runIdentification");
    QVERIFY(!noLog.isRunning());
    QVERIFY2(pageMessage(noLog, FaultsPanel::IdentificationPage).contains(QStringLiteral("No log")),
             qPrintable(pageMessage(noLog, FaultsPanel::IdentificationPage)));
    clickOnPage(noLog, FaultsPanel::DiagnosisPage, "runDiagnosis");
    QVERIFY(pageMessage(noLog, FaultsPanel::DiagnosisPage).contains(QStringLiteral("No log")));

    // A log without keyphasor: named, and the keyphasor is what is missing.
    empty.addLog(loadSample(m_original, false));
    clickOnPage(noLog, FaultsPanel::IdentificationPage, "runIdentification");
    QVERIFY(!noLog.isRunning());
    const QString kp = pageMessage(noLog, FaultsPanel::IdentificationPage);
    QVERIFY2(kp.contains(QStringLiteral("keyphasor")) &&
               kp.contains(QStringLiteral("sample without keyphasor")),
             qPrintable(kp));

    // A NaN in one channel: that probe is left out, named, and the rest is used.
    {
      LoadedLog nanLog = loadSample(m_original);
      auto rig = std::make_shared<io::RigLog>(*nanLog.log);
      for (auto& c : rig->channels)
        if (c.name == "X1")
          c.samples[c.samples.size() / 2] = std::numeric_limits<double>::quiet_NaN();
      nanLog.log = rig;
      nanLog.reference.name = QStringLiteral("sample with a NaN in X1");
      ProjectDocument doc;
      doc.resetToModel(m_original, kModel);
      doc.addLog(nanLog);
      FaultsPanel panel(&doc);
      panel.show();
      QVERIFY(QTest::qWaitForWindowExposed(&panel, test::kWindowWaitMs));
      rotortwin::test::clickTab(pagesOf(panel), FaultsPanel::IdentificationPage);
      QTest::mouseClick(childNamed<QCheckBox>(&panel, QStringLiteral("monteCarlo")),
                        Qt::LeftButton);
      QVERIFY(!childNamed<QCheckBox>(&panel, QStringLiteral("monteCarlo"))->isChecked());
      clickOnPage(panel, FaultsPanel::IdentificationPage, "runIdentification");
      QVERIFY(waitIdle(panel));
      const QString note = pageMessage(panel, FaultsPanel::IdentificationPage);
      qInfo("NaN log: %s", qPrintable(note));
      QVERIFY2(note.contains(QStringLiteral("X1")) && note.contains(QStringLiteral("NaN")),
               qPrintable(note));
      QVERIFY(panel.identification()->result().has_value());
      QCOMPARE(panel.identification()->result()->leastSquares.front().measurementCount,
               std::size_t(5));
    }

    // A model without probes.
    model::Rotor noProbes = m_original;
    noProbes.probes.clear();
    ProjectDocument bare;
    bare.resetToModel(noProbes, kModel);
    FaultsPanel noProbePanel(&bare);
    noProbePanel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&noProbePanel, test::kWindowWaitMs));
    clickOnPage(noProbePanel, FaultsPanel::LoadCasePage, "runLoadCases");
    QVERIFY(
      pageMessage(noProbePanel, FaultsPanel::LoadCasePage).contains(QStringLiteral("probes")));

    // A bad increment and an unknown parameter path are refused before anything runs.
    typeText(childNamed<QLineEdit>(m_panel, QStringLiteral("increments")),
             QStringLiteral("1.05, abc"));
    clickOnPage(*m_panel, FaultsPanel::LoadCasePage, "runLoadCases");
    QVERIFY(!m_panel->isRunning());
    QVERIFY(pageMessage(*m_panel, FaultsPanel::LoadCasePage).contains(QStringLiteral("abc")));
    typeText(childNamed<QLineEdit>(m_panel, QStringLiteral("increments")),
             QStringLiteral("1.05, 1.10, 1.15, 1.20, 1.25, 1.30"));
    const int row = childNamed<QTableWidget>(m_panel, QStringLiteral("caseTable"))->rowCount();
    childNamed<QTableWidget>(m_panel, QStringLiteral("caseTable"))->insertRow(row);
    auto* name = new QTableWidgetItem(QStringLiteral("bad"));
    name->setCheckState(Qt::Checked);
    childNamed<QTableWidget>(m_panel, QStringLiteral("caseTable"))->setItem(row, 0, name);
    childNamed<QTableWidget>(m_panel, QStringLiteral("caseTable"))
      ->setItem(row, 1, new QTableWidgetItem(QStringLiteral("bearings/7/kxx_n_per_m")));
    clickOnPage(*m_panel, FaultsPanel::LoadCasePage, "runLoadCases");
    QVERIFY(!m_panel->isRunning());
    QVERIFY2(
      pageMessage(*m_panel, FaultsPanel::LoadCasePage).contains(QStringLiteral("bearings/7")),
      qPrintable(pageMessage(*m_panel, FaultsPanel::LoadCasePage)));
    childNamed<QTableWidget>(m_panel, QStringLiteral("caseTable"))->removeRow(row);
  }

  void loadCaseStudyFillsTableAndTornado()
  {
    rotortwin::test::clickTab(pagesOf(*m_panel), FaultsPanel::LoadCasePage);
    auto* source = childNamed<QComboBox>(m_panel, QStringLiteral("measuredSource"));
    QVERIFY(rotortwin::test::chooseByKeys(
      source, source->itemText(source->findData(LoadCasePage::MeasuredFromLog))));
    QCOMPARE(childNamed<QTableWidget>(m_panel, QStringLiteral("caseTable"))->rowCount(),
             5); // LC1..LC5 preset
    QTest::mouseClick(button(*m_panel, "runLoadCases"), Qt::LeftButton);
    QVERIFY(m_panel->isRunning());
    QVERIFY(waitIdle(*m_panel));
    qInfo("%s", qPrintable(statusText(*m_panel)));
    QVERIFY2(m_panel->loadCases()->result().has_value(),
             qPrintable(pageMessage(*m_panel, FaultsPanel::LoadCasePage) + statusText(*m_panel)));

    // Baseline + 5 cases x 6 increments; case, factor, then amplitude and error per probe.
    QTableWidget* table = childNamed<QTableWidget>(m_panel, QStringLiteral("loadCaseTable"));
    QCOMPARE(table->rowCount(), 1 + 5 * 6);
    QCOMPARE(table->columnCount(), 2 + 6 * 2);
    QCOMPARE(table->item(0, 0)->text(), QStringLiteral("baseline"));
    QCOMPARE(table->item(1, 0)->text(), QStringLiteral("LC1"));
    QCOMPARE(table->item(30, 0)->text(), QStringLiteral("LC5"));
    QCOMPARE(table->item(30, 1)->text(), QStringLiteral("1.30"));
    // The baseline is the model the sample was simulated from: errors within 2 % (see top).
    const auto& r = *m_panel->loadCases()->result();
    QCOMPARE(r.errorPercent.front().size(), std::size_t(6));
    for (std::size_t p = 0; p < 6; ++p)
      QVERIFY2(std::abs(r.errorPercent.front()[p]) < 2.0,
               qPrintable(QStringLiteral("%1: %2 %")
                            .arg(QString::fromStdString(r.probes[p]))
                            .arg(r.errorPercent.front()[p])));
    QCOMPARE(r.config.speedRpm > 1190.0 && r.config.speedRpm < 1210.0, true); // keyphasor speed

    // Tornado: one pair of bars per case, ordered by the study's swing (largest first, on top).
    views::TornadoView* tornado =
      childNamed<views::TornadoView>(m_panel, QStringLiteral("TornadoView"));
    QCOMPARE(tornado->barCount(), 5);
    QCOMPARE(tornado->categoryAxis()->count(), 5);
    QCOMPARE(tornado->series()->count(), 2);
    QCOMPARE(tornado->series()->barSets().at(1)->count(), 5);
    QVERIFY(tornado->data().bars.front().label.startsWith(
      QString::fromStdString(r.tornado.front().caseName)));
    QCOMPARE(tornado->categoryAxis()->at(4), tornado->data().bars.front().label);
    for (const auto& b : tornado->data().bars)
      QVERIFY(std::isfinite(b.low) && std::isfinite(b.high));

    const QString csv = m_dir.filePath(QStringLiteral("loadcases.csv"));
    QString error;
    QVERIFY2(m_panel->loadCases()->exportCsv(csv, &error), qPrintable(error));
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll().count('\n'), 1 + 31);
    QVERIFY2(tornado->exportPng(m_dir.filePath(QStringLiteral("t.png")), &error),
             qPrintable(error));
    QVERIFY2(tornado->exportSvg(m_dir.filePath(QStringLiteral("t.svg")), &error),
             qPrintable(error));
    QVERIFY2(tornado->exportCsv(m_dir.filePath(QStringLiteral("t.csv")), &error),
             qPrintable(error));
    QVERIFY(QImage(m_dir.filePath(QStringLiteral("t.png"))).width() > 100);
    QCOMPARE(tornado->csvText().count(QLatin1Char('\n')), 1 + 5);
    screenshot(QStringLiteral("faults-loadcases"), m_panel);
    screenshot(QStringLiteral("view-tornado"), tornado);
  }

  void identificationFindsTheUnbalancedDisk()
  {
    rotortwin::test::clickTab(pagesOf(*m_panel), FaultsPanel::IdentificationPage);
    if (auto* mc = childNamed<QCheckBox>(m_panel, QStringLiteral("monteCarlo")); !mc->isChecked())
      QTest::mouseClick(mc, Qt::LeftButton);
    rotortwin::test::typeInto(childNamed<QSpinBox>(m_panel, QStringLiteral("monteCarloSamples")),
                              500);
    QTest::mouseClick(button(*m_panel, "runIdentification"), Qt::LeftButton);
    QVERIFY(waitIdle(*m_panel));
    qInfo("%s", qPrintable(statusText(*m_panel)));
    QVERIFY2(m_panel->identification()->result().has_value(),
             qPrintable(pageMessage(*m_panel, FaultsPanel::IdentificationPage)));
    const auto& run = *m_panel->identification()->result();
    QCOMPARE(run.leastSquares.size(), std::size_t(2)); // 1x and 2x
    QCOMPARE(run.monteCarlo.size(), std::size_t(2));
    const auto& oneX = run.leastSquares.front();
    QCOMPARE(oneX.order, 1);
    const auto& best = oneX.bestFit();
    qInfo("1x least squares: %s", oneX.describeBest().c_str());
    qInfo("1x Monte Carlo:   %s", run.monteCarlo.front().describeBest().c_str());
    // D2 at z = 0.36 m carries the sample's unbalance (models/rk4-thesis.rotor.json).
    QVERIFY2(std::abs(best.positionM - 0.36) < 1e-3, oneX.describeBest().c_str());
    // 3.0e-5 kg m = 30 g mm at 0 deg: magnitude within 5 %, angle within 5 deg (issue 5's
    // tolerance; the sample's transient from rest is part of its average).
    const std::complex<double> u = best.parameters(0);
    RT_COMPARE_REL(std::abs(u), 3.0e-5, 0.05);
    QVERIFY2(std::abs(std::remainder(std::arg(u) * 180.0 / M_PI, 360.0)) < 5.0,
             oneX.describeBest().c_str());
    QTableWidget* table = childNamed<QTableWidget>(m_panel, QStringLiteral("identificationTable"));
    QCOMPARE(table->rowCount(), 4); // 1x LS, 1x MC, 2x LS, 2x MC
    QVERIFY(table->item(0, 4)->text().contains(QStringLiteral("D2")));
    QVERIFY(table->item(0, 5)->text().contains(QStringLiteral("g mm")));

    // The residual map: every node of each curve, the 3 disks and 2 bearings marked.
    views::ResidualMapView* map =
      childNamed<views::ResidualMapView>(m_panel, QStringLiteral("ResidualMapView"));
    QCOMPARE(static_cast<int>(map->data().curves.size()), 4);
    QCOMPARE(map->curveSeries(0)->count(), static_cast<int>(oneX.candidates.size()));
    QVERIFY(oneX.candidates.size() > 60);
    QCOMPARE(map->markerCount(), 5);
    QCOMPARE(map->bestSeries()->count(), 4);
    QString error;
    QVERIFY2(map->exportPng(m_dir.filePath(QStringLiteral("r.png")), &error), qPrintable(error));
    QVERIFY2(map->exportSvg(m_dir.filePath(QStringLiteral("r.svg")), &error), qPrintable(error));
    QVERIFY2(map->exportCsv(m_dir.filePath(QStringLiteral("r.csv")), &error), qPrintable(error));
    screenshot(QStringLiteral("faults-identification"), m_panel);
    screenshot(QStringLiteral("view-residualmap"), map);
  }

  void cancelKeepsThePreviousResult()
  {
    // A Monte Carlo baseline of 200000 samples per node runs for many seconds: Cancel ends it
    // between nodes and the previous identification stays shown.
    const double before =
      m_panel->identification()->result()->leastSquares.front().bestFit().positionM;
    rotortwin::test::typeInto(childNamed<QSpinBox>(m_panel, QStringLiteral("monteCarloSamples")),
                              200000);
    clickOnPage(*m_panel, FaultsPanel::IdentificationPage, "runIdentification");
    QVERIFY(m_panel->isRunning());
    QTest::qWait(300);
    QTest::mouseClick(button(*m_panel, "faultsCancel"), Qt::LeftButton);
    QVERIFY(waitIdle(*m_panel, 60000));
    QVERIFY2(statusText(*m_panel).startsWith(QStringLiteral("Cancelled")),
             qPrintable(statusText(*m_panel)));
    QCOMPARE(m_panel->identification()->result()->leastSquares.front().bestFit().positionM, before);
    QCOMPARE(progressBar(*m_panel)->value(), 0);
    rotortwin::test::typeInto(childNamed<QSpinBox>(m_panel, QStringLiteral("monteCarloSamples")),
                              500);
  }

  void cancelStopsALongJobAndKeepsWhatWasShown()
  {
    // The Monte Carlo baseline at 1,000,000 samples per node (the field's maximum), 2000 times
    // the identification test's: left alone, this job ran 69 s after the click here (measured
    // with Cancel disconnected from the token, at load 10); Cancel, clicked once the bar has
    // moved, stopped it in 0.4 s (the worker checks between nodes). Cancel must stop the worker:
    // the strip stays busy until the worker has returned, so the job has stopped once the panel
    // is idle within the wait below, and the workers' pool is idle. A job that ran on would end
    // with "Done" and a new result, which the checks after it refuse. The strip says
    // "Cancelling", then "Cancelled" naming the job, and nothing shown before is lost: the
    // table's every cell, the residual map's curves and best fits, the page's note and the
    // result itself, as they were before Run.
    QVERIFY(m_panel->identification()->result().has_value());
    const twin::FaultIdentificationResult before = *m_panel->identification()->result();
    auto* table = childNamed<QTableWidget>(m_panel, QStringLiteral("identificationTable"));
    auto* map = childNamed<views::ResidualMapView>(m_panel, QStringLiteral("ResidualMapView"));
    const auto cells = [table]
    {
      QStringList texts;
      for (int r = 0; r < table->rowCount(); ++r)
        for (int c = 0; c < table->columnCount(); ++c)
          texts << (table->item(r, c) ? table->item(r, c)->text() : QString());
      return texts;
    };
    const QStringList cellsBefore = cells();
    QVERIFY(cellsBefore.size() >= 4 * 9);
    const int curvesBefore = static_cast<int>(map->data().curves.size());
    const auto firstCurveBefore = map->data().curves.front().relativeResidual;
    const int bestBefore = map->bestSeries()->count();
    const QString noteBefore = pageMessage(*m_panel, FaultsPanel::IdentificationPage);

    rotortwin::test::clickTab(pagesOf(*m_panel), FaultsPanel::IdentificationPage);
    rotortwin::test::typeInto(childNamed<QSpinBox>(m_panel, QStringLiteral("monteCarloSamples")),
                              1000000);
    QTest::mouseClick(button(*m_panel, "runIdentification"), Qt::LeftButton);
    QVERIFY(m_panel->isRunning());
    QVERIFY(!button(*m_panel, "runIdentification")->isEnabled());
    QVERIFY(button(*m_panel, "faultsCancel")->isEnabled());
    // The least-squares part is done and the baseline runs when the bar passes 5 %.
    QTRY_VERIFY_WITH_TIMEOUT(progressBar(*m_panel)->value() > 50 || !m_panel->isRunning(), 120000);
    QVERIFY2(m_panel->isRunning(), qPrintable(statusText(*m_panel)));
    QVERIFY(workerPool()->activeThreadCount() > 0);
    QElapsedTimer sinceClick;
    sinceClick.start();
    QTest::mouseClick(button(*m_panel, "faultsCancel"), Qt::LeftButton);
    QVERIFY2(statusText(*m_panel).startsWith(QStringLiteral("Cancelling")),
             qPrintable(statusText(*m_panel)));
    QVERIFY(!button(*m_panel, "faultsCancel")->isEnabled());
    // The worker stops at its next check between nodes (0.4 s seen); the wait only has to
    // outlast one node on a loaded machine.
    QTRY_VERIFY_WITH_TIMEOUT(!m_panel->isRunning(), 120000);
    qInfo("the worker returned %lld ms after Cancel; status: %s",
          static_cast<long long>(sinceClick.elapsed()),
          qPrintable(statusText(*m_panel)));
    // The pool counts a thread busy until its task has returned, a moment after the worker's
    // result (here: none) is reported; on a loaded machine that moment can be seconds.
    QTRY_COMPARE_WITH_TIMEOUT(workerPool()->activeThreadCount(), 0, 60000);
    QCOMPARE(statusText(*m_panel),
             QStringLiteral("Cancelled: fault identification; nothing was changed."));
    QCOMPARE(progressBar(*m_panel)->value(), 0);
    QVERIFY(button(*m_panel, "runIdentification")->isEnabled());
    QVERIFY(!button(*m_panel, "faultsCancel")->isEnabled());

    QCOMPARE(cells(), cellsBefore);
    QCOMPARE(static_cast<int>(map->data().curves.size()), curvesBefore);
    QCOMPARE(map->data().curves.front().relativeResidual, firstCurveBefore);
    QCOMPARE(map->bestSeries()->count(), bestBefore);
    QCOMPARE(pageMessage(*m_panel, FaultsPanel::IdentificationPage), noteBefore);
    const twin::FaultIdentificationResult& after = *m_panel->identification()->result();
    QCOMPARE(after.leastSquares.size(), before.leastSquares.size());
    QCOMPARE(after.monteCarlo.size(), before.monteCarlo.size());
    QCOMPARE(after.leastSquares.front().bestFit().positionM,
             before.leastSquares.front().bestFit().positionM);
    QCOMPARE(after.monteCarlo.front().evaluations, before.monteCarlo.front().evaluations);
    rotortwin::test::typeInto(childNamed<QSpinBox>(m_panel, QStringLiteral("monteCarloSamples")),
                              500);
  }

  void updateAndApplyIsOneUndoableEdit()
  {
    // Double the model's unbalance (one undoable edit), then fit its magnitude back to the
    // sample's 1x vectors: 3.0e-5 kg m within 2 % (see top).
    model::Rotor doubled = m_original;
    doubled.unbalances[0].magnitudeKgM *= 2.0;
    QVERIFY(m_document->editRotor(doubled, QStringLiteral("double the unbalance")).empty());
    rotortwin::test::clickTab(pagesOf(*m_panel), FaultsPanel::UpdatingPage);
    m_panel->updating()->setUpdateParameters({ QStringLiteral("unbalances/0/magnitude_kg_m") });
    QTableWidget* targets = childNamed<QTableWidget>(m_panel, QStringLiteral("updateTargets"));
    QCOMPARE(targets->rowCount(), 6); // one 1x vector per probe, no identified modes
    QTest::mouseClick(button(*m_panel, "runUpdate"), Qt::LeftButton);
    QVERIFY(waitIdle(*m_panel));
    qInfo("%s", qPrintable(statusText(*m_panel)));
    QVERIFY2(m_panel->updating()->result().has_value(),
             qPrintable(pageMessage(*m_panel, FaultsPanel::UpdatingPage)));
    const auto& result = *m_panel->updating()->result();
    QCOMPARE(result.parameters.size(), std::size_t(1));
    RT_COMPARE_REL(result.parameters[0].initial, 6.0e-5, 1e-12);
    RT_COMPARE_REL(result.parameters[0].value, 3.0e-5, 0.02);
    QVERIFY(std::isfinite(result.parameters[0].standardDeviation));
    QVERIFY(result.costAfter < 1e-2 * result.costBefore);
    QCOMPARE(childNamed<QTableWidget>(m_panel, QStringLiteral("updateEstimates"))->rowCount(), 1);
    QCOMPARE(childNamed<QTableWidget>(m_panel, QStringLiteral("updateCorrelation"))->rowCount(), 1);
    QCOMPARE(childNamed<QTableWidget>(m_panel, QStringLiteral("updateResiduals"))->rowCount(),
             12 + 1); // re/im per probe + cost
    QVERIFY(button(*m_panel, "applyUpdate")->isEnabled());
    screenshot(QStringLiteral("faults-updating"), m_panel);

    const int undoCount = m_document->undoStack()->count();
    QTest::mouseClick(button(*m_panel, "applyUpdate"), Qt::LeftButton);
    QCOMPARE(m_document->undoStack()->count(), undoCount + 1);
    RT_COMPARE_REL(m_document->rotor().unbalances[0].magnitudeKgM, 3.0e-5, 0.02);

    // Ctrl+Z restores the rotor exactly, twice back to the model as opened.
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QWidget* focus = QApplication::focusWidget() ? QApplication::focusWidget() : m_window.get();
    QTest::keySequence(focus, QKeySequence::Undo);
    QVERIFY(m_document->rotor() == doubled);
    QTest::keySequence(focus, QKeySequence::Undo);
    QVERIFY(m_document->rotor() == m_original);
  }

  void identifiedModeIsAFrequencyTarget()
  {
    // A mode accepted from a hammer test becomes a frequency target (and, with a damping ratio,
    // an optional damping target). The model's first bending pair at rest is 30.96 / 31.01 Hz
    // (issue 2 figures for rk4-thesis); the updater matches the mode nearest the target. Fitting
    // Young's modulus alone to 31.6 Hz (2 % above) must reproduce the target frequency: the
    // model's value after the fit within 0.1 % of it (one residual, one parameter: exact).
    IdentifiedMode mode;
    mode.logName = QStringLiteral("synthetic hammer test");
    mode.naturalFrequencyHz = 31.6;
    mode.dampingRatio = 0.02;
    m_document->addMode(mode);
    QTableWidget* targets = childNamed<QTableWidget>(m_panel, QStringLiteral("updateTargets"));
    QCOMPARE(targets->rowCount(), 6 + 2);
    for (int r = 0; r < targets->rowCount(); ++r)
      targets->item(r, 0)->setCheckState(r == 0 ? Qt::Checked : Qt::Unchecked);
    QVERIFY(targets->item(0, 0)->text().contains(QStringLiteral("synthetic hammer test")));
    m_panel->updating()->setUpdateParameters({ QStringLiteral("materials/0/youngs_modulus_pa") });
    clickOnPage(*m_panel, FaultsPanel::UpdatingPage, "runUpdate");
    QVERIFY(waitIdle(*m_panel));
    qInfo("%s", qPrintable(statusText(*m_panel)));
    QVERIFY2(m_panel->updating()->result().has_value(),
             qPrintable(pageMessage(*m_panel, FaultsPanel::UpdatingPage)));
    const auto& result = *m_panel->updating()->result();
    QCOMPARE(result.modelAfter.size(), std::size_t(1));
    qInfo("E %.4g -> %.4g Pa, f %.4f -> %.4f Hz",
          result.parameters[0].initial,
          result.parameters[0].value,
          result.modelBefore[0],
          result.modelAfter[0]);
    RT_COMPARE_REL(result.modelAfter[0], 31.6, 1e-3);
    QVERIFY(result.parameters[0].value > result.parameters[0].initial);
    m_document->clearModes();
    QCOMPARE(targets->rowCount(), 6);
  }

  void cancelStopsTheUpdateWithinOneIteration()
  {
    // Young's modulus against a 34 Hz hammer-test mode: every iteration costs three reduced
    // modal solutions (two for the central-difference sensitivity, one per trial step), a run
    // of a few seconds here. While it runs the bar and the status follow the optimiser's
    // iterations; Cancel, clicked once iteration 1 is reported, must end the run at its next
    // model evaluation: at most one more iteration (the report is queued, so one may complete
    // between it and the click). The status then says Cancelled with the iteration count, the
    // previous result (the 31.6 Hz fit of the test before) stays shown and applicable, and the
    // bar is back at 0.
    QVERIFY(m_panel->updating()->result().has_value());
    const sim::updating::UpdateResult before = *m_panel->updating()->result();
    const QString estimateBefore =
      childNamed<QTableWidget>(m_panel, QStringLiteral("updateEstimates"))->item(0, 2)->text();
    IdentifiedMode mode;
    mode.logName = QStringLiteral("synthetic hammer test");
    mode.naturalFrequencyHz = 34.0;
    mode.dampingRatio = 0.02;
    m_document->addMode(mode);
    QTableWidget* targets = childNamed<QTableWidget>(m_panel, QStringLiteral("updateTargets"));
    for (int r = 0; r < targets->rowCount(); ++r)
      targets->item(r, 0)->setCheckState(r == 0 ? Qt::Checked : Qt::Unchecked);
    m_panel->updating()->setUpdateParameters({ QStringLiteral("materials/0/youngs_modulus_pa") });
    rotortwin::test::clickTab(pagesOf(*m_panel), FaultsPanel::UpdatingPage);
    QTest::mouseClick(button(*m_panel, "runUpdate"), Qt::LeftButton);
    QVERIFY(m_panel->isRunning());
    QVERIFY(button(*m_panel, "faultsCancel")->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(updateIteration(*m_panel) >= 1 || !m_panel->isRunning(), 60000);
    QVERIFY2(m_panel->isRunning(), qPrintable(statusText(*m_panel)));
    const int seen = updateIteration(*m_panel);
    QVERIFY(progressBar(*m_panel)->value() > 0);
    QVERIFY2(progressBar(*m_panel)->text().startsWith(QStringLiteral("iteration ")),
             qPrintable(progressBar(*m_panel)->text()));
    QVERIFY2(statusText(*m_panel).contains(QStringLiteral("iteration %1").arg(seen)),
             qPrintable(statusText(*m_panel)));
    // QTRY polls every 50 ms, so several iterations may have been reported since `seen`: take
    // the reports already queued before the click, so the bound below measures the cancel, not
    // the poll interval.
    QCoreApplication::processEvents();
    QVERIFY2(m_panel->isRunning(), qPrintable(statusText(*m_panel)));
    const int seenAtClick = updateIteration(*m_panel);
    QTest::mouseClick(button(*m_panel, "faultsCancel"), Qt::LeftButton);
    QVERIFY(waitIdle(*m_panel, 60000));
    const QString status = statusText(*m_panel);
    qInfo("%s", qPrintable(status));
    QVERIFY2(status.startsWith(QStringLiteral("Cancelled")), qPrintable(status));
    const QRegularExpression after(QStringLiteral("after (\\d+) iteration"));
    const QRegularExpressionMatch match = after.match(status);
    QVERIFY2(match.hasMatch(), qPrintable(status));
    QVERIFY2(
      match.captured(1).toInt() <= seenAtClick + 1,
      qPrintable(QStringLiteral("clicked at iteration %1: %2").arg(seenAtClick).arg(status)));
    QVERIFY(m_panel->updating()->result().has_value());
    QCOMPARE(m_panel->updating()->result()->parameters[0].value, before.parameters[0].value);
    QCOMPARE(m_panel->updating()->result()->modelAfter, before.modelAfter);
    QCOMPARE(
      childNamed<QTableWidget>(m_panel, QStringLiteral("updateEstimates"))->item(0, 2)->text(),
      estimateBefore);
    QCOMPARE(progressBar(*m_panel)->value(), 0);
    QVERIFY(button(*m_panel, "runUpdate")->isEnabled());
    QVERIFY(!button(*m_panel, "faultsCancel")->isEnabled());
    QVERIFY(button(*m_panel, "applyUpdate")->isEnabled());

    // The same update again, to its end (a cancelled run leaves nothing behind): the screenshot
    // is taken while it runs; E alone reproduces the target within 0.1 % (one residual, one
    // parameter: exact), and the bar text is the percentage again.
    QTest::mouseClick(button(*m_panel, "runUpdate"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(updateIteration(*m_panel) >= 1 || !m_panel->isRunning(), 60000);
    qInfo("during the run: bar %d/1000 '%s', status '%s'",
          progressBar(*m_panel)->value(),
          qPrintable(progressBar(*m_panel)->text()),
          qPrintable(statusText(*m_panel)));
    if (const QString dir = qEnvironmentVariable("ROTORTWIN_SCREENSHOT_DIR"); !dir.isEmpty())
      m_panel->grab().save(dir + QStringLiteral("/faults-updating-running.png"));
    QVERIFY(waitIdle(*m_panel, 60000));
    qInfo("%s", qPrintable(statusText(*m_panel)));
    QVERIFY2(statusText(*m_panel).startsWith(QStringLiteral("Done")),
             qPrintable(statusText(*m_panel)));
    QVERIFY(m_panel->updating()->result().has_value());
    qInfo("E %.4g -> %.4g Pa, f %.4f -> %.4f Hz, %d iterations",
          m_panel->updating()->result()->parameters[0].initial,
          m_panel->updating()->result()->parameters[0].value,
          m_panel->updating()->result()->modelBefore[0],
          m_panel->updating()->result()->modelAfter[0],
          m_panel->updating()->result()->iterations);
    RT_COMPARE_REL(m_panel->updating()->result()->modelAfter[0], 34.0, 1e-3);
    QCOMPARE(progressBar(*m_panel)->value(), 1000);
    QCOMPARE(progressBar(*m_panel)->text(), QStringLiteral("100%"));
    m_document->clearModes();
  }

  void diagnosisListsFindings()
  {
    rotortwin::test::clickTab(pagesOf(*m_panel), FaultsPanel::DiagnosisPage);
    QTest::mouseClick(button(*m_panel, "runDiagnosis"), Qt::LeftButton);
    QVERIFY(waitIdle(*m_panel));
    qInfo("%s", qPrintable(statusText(*m_panel)));
    QVERIFY2(m_panel->diagnosis()->result().has_value(),
             qPrintable(pageMessage(*m_panel, FaultsPanel::DiagnosisPage)));
    const auto& run = *m_panel->diagnosis()->result();
    // The residual monitor: 6 probes x orders 1, 2; the sample is the twin itself, so no
    // residual exceeds 25 % of the twin (2 % seen by the compare test).
    QCOMPARE(run.residuals.size(), std::size_t(12));
    for (const auto& r : run.residuals)
      QVERIFY2(!r.exceeded, r.probe.c_str());
    QCOMPARE(childNamed<QTableWidget>(m_panel, QStringLiteral("monitorTable"))->rowCount(), 12);
    QCOMPARE(childNamed<QTableWidget>(m_panel, QStringLiteral("findingsTable"))->rowCount(),
             static_cast<int>(run.findings.size()));
    for (const auto& f : run.findings)
      qInfo("finding %s %.2f [%s] %s",
            f.kind.c_str(),
            f.confidence,
            f.channel.c_str(),
            f.evidence.c_str());
    // The sample's only excitation is the unbalance: the spectral rules' 1x finding.
    QVERIFY(!run.findings.empty());
    QCOMPARE(run.findings.front().kind, std::string("unbalance"));
    screenshot(QStringLiteral("faults-diagnosis"), m_panel);
  }

  void cleanupTestCase()
  {
    if (m_window)
    {
      m_document->markSaved();
      m_window.reset();
    }
  }
};

int main(int argc, char** argv)
{
  rotortwin::workbench::prepareApplication();
  rotortwin::test::EventCpuApplication app(argc, argv);
  FaultsPanelTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "FaultsPanelTest.moc"
