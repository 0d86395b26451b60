// Never losing work, in the window (issue 9): autosave off the GUI thread and bounded in size,
// recovery that shows exactly what was autosaved, the modified state, the redo keys, and
// Escape that cancels only a running simulation. Driven with QTest keys and mouse on the real
// widgets of a MainWindow on the shipped RK 4 model. Needs a display (xvfb-run).
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "TestSupport.h"

#include "twin/RunDocument.h"
#include "workbench/LiveTuner.h"
#include "workbench/MainWindow.h"
#include "workbench/ModelEditorPanel.h"
#include "workbench/RecoveryFiles.h"
#include "workbench/SimulationPanel.h"
#include "workbench/WorkbenchApplication.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTimer>

#include <memory>

using namespace rotortwin::workbench;
namespace twin = rotortwin::twin;

namespace
{
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");

/// A speed-control run's data as long as a 60 s run at 20 kHz on two channels (2 x 1.2 M
/// samples, about 40 MB as JSON), with values that do not compress to integers. The samples are
/// in quantities the views do not draw (torque, keyphasor times): this is about storing them.
RunRecord longSpeedControlRun()
{
  twin::SpeedControlRun data;
  data.sampleRateHz = 20000.0;
  data.durationS = 60.0;
  for (int i = 0; i < 1200000; ++i)
  {
    data.motorTorqueNm.push_back(1e-2 * std::sin(0.001 * i) + 1e-9 * i);
    data.keyphasorTimesS.push_back(i / 20000.0 + 1e-9);
  }
  RunRecord run = runRecordOf(std::move(data));
  run.name = QStringLiteral("long run");
  run.createdUtc = QStringLiteral("2026-12-17T20:00:00Z");
  return run;
}

qint64 runFilesBytes()
{
  qint64 total = 0;
  for (const QFileInfo& f :
       QDir(RecoveryFiles::folder()).entryInfoList({ QStringLiteral("run-*.cbor") }, QDir::Files))
    total += f.size();
  return total;
}
} // namespace

class RecoveryGuiTest : public QObject
{
  Q_OBJECT

  std::unique_ptr<MainWindow> m_window;

  ProjectDocument* doc() { return m_window->document(); }
  double kxx0() const { return m_window->document()->rotor().bearings[0].coefficients[0].kxxNPerM; }

private Q_SLOTS:
  void initTestCase()
  {
    QStandardPaths::setTestModeEnabled(true);
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    ProjectDocument::discardRecovery();
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1600, 1000);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get(), rotortwin::test::kWindowWaitMs));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), rotortwin::test::kWindowWaitMs));
    QVERIFY(m_window->openModel(kModel, true));
    // Opening is not an edit: no unsaved mark, nothing to autosave.
    QVERIFY(!doc()->isModified());
    QVERIFY(!m_window->isWindowModified());
  }

  void ctrlYAndCtrlShiftZRedo()
  {
    const double before = kxx0();
    // Bearing B1's kxx typed into the model editor (bearings table, row 1, column kxx).
    QVERIFY(m_window->modelEditor()->setCell(ModelEditorPanel::BearingsTab, 0, 2, "2.5e6"));
    QCOMPARE(kxx0(), 2.5e6);
    QVERIFY(doc()->isModified());
    QVERIFY(m_window->isWindowModified());
    // Shortcuts reach only the active window. Opening the model showed its progress dialog when
    // the open took longer than 300 ms (a loaded machine): that dialog was the active window,
    // and the main window is active again only once the X server has handed it back. Seen: at
    // load 13, Ctrl+Z went nowhere (kxx stayed 2.5e6).
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), rotortwin::test::kWindowWaitMs));
    QWidget* target = m_window->modelEditor()->table(ModelEditorPanel::BearingsTab);
    target->setFocus();
    QTest::keyClick(target, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(kxx0(), before);
    // Back at the opened state: nothing unsaved any more.
    QVERIFY(!doc()->isModified());
    QTest::keyClick(target, Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(kxx0(), 2.5e6);
    QTest::keyClick(target, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(kxx0(), before);
    QTest::keyClick(target, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(kxx0(), 2.5e6);
  }

  void escapeOnADropDownCancelsNothing()
  {
    SimulationPanel* sim = m_window->simulationPanel();
    for (auto* d : m_window->findChildren<QDockWidget*>())
      if (d->widget() == sim)
        d->raise();
    QAction* cancel = m_window->findChild<QAction*>(QStringLiteral("actCancel"));
    QVERIFY(cancel);
    QVERIFY(!cancel->isEnabled());
    const QString before = sim->statusText();
    // Open the analysis drop-down with the mouse and close it with Escape.
    QComboBox* analysis = sim->analysisCombo();
    QTest::mouseClick(analysis, Qt::LeftButton);
    QTRY_VERIFY(QApplication::activePopupWidget() != nullptr);
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_Escape);
    QTRY_VERIFY(QApplication::activePopupWidget() == nullptr);
    QCOMPARE(sim->statusText(), before);
    // Escape with nothing running, focus on the Run button.
    sim->runButton()->setFocus();
    QTest::keyClick(sim->runButton(), Qt::Key_Escape);
    QCOMPARE(sim->statusText(), before);
    QVERIFY(!sim->statusText().contains(QStringLiteral("Cancel")));

    // A run long enough to be cancelled (speed control, 30 s at 2048 Hz).
    const int analysisIndex = analysis->findData(QStringLiteral("speed-control"));
    QVERIFY(analysisIndex >= 0);
    analysis->setCurrentIndex(analysisIndex);
    sim->durationSpin()->setValue(30.0);
    const int runsBefore = doc()->project().runs.size();
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QVERIFY(sim->isRunning());
    QVERIFY(cancel->isEnabled());
    // Escape closing the reference drop-down during the run does not cancel it.
    QTest::mouseClick(sim->profileCombo(), Qt::LeftButton);
    QTRY_VERIFY(QApplication::activePopupWidget() != nullptr);
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_Escape);
    QTRY_VERIFY(QApplication::activePopupWidget() == nullptr);
    QVERIFY(sim->isRunning());
    QVERIFY2(sim->statusText().startsWith(QStringLiteral("Running")),
             qPrintable(sim->statusText()));
    // Escape meant for the window (focus on a button that does not use it) cancels the run.
    sim->cancelButton()->setFocus();
    QTest::keyClick(sim->cancelButton(), Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(
      !sim->isRunning() && sim->statusText().startsWith(QStringLiteral("Cancelled")), 120000);
    QCOMPARE(doc()->project().runs.size(), runsBefore);
    QVERIFY(!cancel->isEnabled());
    sim->durationSpin()->setValue(4.0);
  }

  void autosaveIsBoundedAndOffTheGuiThread()
  {
    ProjectDocument::discardRecovery();
    const RunRecord run = longSpeedControlRun();
    const qint64 runJsonBytes =
      static_cast<qint64>(twin::writeRunDocument(*run.result).dump().size()); // about 40 MB
    doc()->addRun(run);
    QVERIFY(doc()->isModified());
    // Let the views take the new run in first: the probe below is to see the autosave only.
    m_window->liveTuner()->waitIdle();
    QTest::qWait(200);

    QElapsedTimer clock;
    clock.start();
    rotortwin::test::StallProbe probe;
    probe.start();
    doc()->writeRecovery();
    const qint64 callMs = clock.elapsed();
    // The call only took the snapshot: the worker is still writing the 2.4 M samples.
    QVERIFY(doc()->isWritingRecovery());
    QTRY_VERIFY_WITH_TIMEOUT(!doc()->isWritingRecovery(), 120000);
    const double longestGapMs = probe.stop(QStringLiteral("first autosave of a big run"));
    qInfo("first autosave with a 2 x 1.2 M sample run: call %lld ms, written after %lld ms, "
          "longest GUI-thread stall %.1f ms",
          callMs,
          clock.elapsed(),
          longestGapMs);
    QVERIFY(RecoveryFiles::exists());
    const QFileInfo projectFile(RecoveryFiles::projectFilePath());
    const qint64 runBytes = runFilesBytes();
    qInfo("recovery project file %lld bytes, run files %lld bytes (run as JSON %lld bytes)",
          projectFile.size(),
          runBytes,
          runJsonBytes);
    // The project file references the run's data: it holds the model and names, not samples
    // (the embedded RK 4 model is about 10 kB of JSON).
    QVERIFY2(projectFile.size() < 200000, qPrintable(QString::number(projectFile.size())));
    // The run's data file: 9 bytes per sample (CBOR doubles) plus names, less than its JSON.
    QVERIFY(runBytes > 9 * 2400000 && runBytes < runJsonBytes);

    // An edit later: the next autosave rewrites the small file only.
    const QFileInfo runFile =
      QDir(RecoveryFiles::folder()).entryInfoList({ QStringLiteral("run-*.cbor") }).value(0);
    const QDateTime runWritten = runFile.lastModified();
    QTest::qWait(20);
    QVERIFY(m_window->modelEditor()->setCell(ModelEditorPanel::BearingsTab, 0, 2, "3.1e6"));
    clock.restart();
    doc()->writeRecovery();
    doc()->waitForRecovery();
    qInfo("second autosave (small file only): %lld ms", clock.elapsed());
    QCOMPARE(QFileInfo(runFile.filePath()).lastModified(), runWritten);
    QCOMPARE(runFilesBytes(), runBytes);

    // The recovery set holds exactly that: the edit, the run's samples, the log list.
    const RecoveryFiles::Recovered set = RecoveryFiles::read();
    QCOMPARE(set.project.rotor.bearings[0].coefficients[0].kxxNPerM, 3.1e6);
    QCOMPARE(set.project.runs.size(), doc()->project().runs.size());
    QVERIFY(*set.project.runs.back().result == *run.result);
    QCOMPARE(set.project.runs.back().name, run.name);
    QCOMPARE(set.project.logs.size(), doc()->project().logs.size());

    // Recovered in the window (as after a crash): shown as it was, and still unsaved work.
    const Project before = doc()->project();
    QVERIFY(m_window->offerRecovery(true));
    QCOMPARE(kxx0(), 3.1e6);
    QCOMPARE(doc()->project().runs.size(), before.runs.size());
    QVERIFY(*doc()->project().runs.back().result == *run.result);
    QCOMPARE(doc()->project().logs.size(), before.logs.size());
    QVERIFY(doc()->isModified());
    QVERIFY(m_window->isWindowModified());
    m_window->liveTuner()->waitIdle();
  }

  void aSaveDuringAnAutosaveLeavesNoRecovery()
  {
    // The big run is still in the project: the worker writes for a while; the user saves
    // meanwhile. The autosave that started before must not bring the recovery back.
    ProjectDocument::discardRecovery();
    QVERIFY(doc()->isModified());
    doc()->writeRecovery();
    QVERIFY(doc()->isWritingRecovery());
    QTemporaryDir dir;
    QVERIFY(m_window->saveProject(dir.filePath(QStringLiteral("saved.rotortwin.json")), true));
    doc()->waitForRecovery();
    QVERIFY(!RecoveryFiles::exists());
    QCOMPARE(QDir(RecoveryFiles::folder()).entryList(QDir::Files | QDir::Hidden).size(), 0);
    QVERIFY(!doc()->isModified());
    // Not modified: the timer's autosave writes nothing.
    doc()->writeRecovery();
    doc()->waitForRecovery();
    QVERIFY(!RecoveryFiles::exists());
  }

  void cleanupTestCase()
  {
    doc()->waitForRecovery();
    m_window->liveTuner()->waitIdle();
    ProjectDocument::discardRecovery();
  }
};

QTEST_MAIN(RecoveryGuiTest)
#include "RecoveryGuiTest.moc"
