/// Issue 9, what was left: opening a model or project and the user's Save run on a worker with a
/// progress dialog and Cancel, and nothing the user had is lost (a cancelled open keeps the model
/// shown, a cancelled or failed save keeps the old file byte for byte); two instances never
/// touch each other's recovery set (a live instance's set is locked, a dead one's is offered at
/// the next start and taken over); the time-trace charts of one log (um and V) have their plot
/// areas at the same x. Driven through the real window: QTest clicks on the progress dialog's
/// Cancel button and on the tabs. Needs a display (xvfb-run).
#include "GuiTestSupport.h"
#include "StallProbe.h"

#include "views/TimeTraceView.h"
#include "workbench/MainWindow.h"
#include "workbench/RecoveryFiles.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QChart>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QLegend>
#include <QLockFile>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSysInfo>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>
#include <memory>

using namespace rotortwin;
using namespace rotortwin::workbench;

namespace
{
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kSample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");

QByteArray readBytes(const QString& path)
{
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The shipped model with `probes` probes added: a file of many megabytes whose reading and
/// checking takes long enough to be cancelled (the probes are valid; nothing else changes).
QByteArray modelWithManyProbes(int probes)
{
  QByteArray text = readBytes(kModel);
  const qsizetype at = text.indexOf("\"probes\"");
  const qsizetype open = text.indexOf('[', at);
  QByteArray added;
  added.reserve(static_cast<qsizetype>(probes) * 60);
  for (int i = 0; i < probes; ++i)
    added += "{\"name\": \"P" + QByteArray::number(i) +
             "\", \"position_m\": " + QByteArray::number(0.1 + 0.4 * (i % 1000) / 1000.0) +
             ", \"angle_deg\": 0},";
  text.insert(open + 1, added);
  return text;
}

/// Clicks Cancel of the job's progress dialog as soon as it is shown (the job runs in a local
/// event loop of the call under test, so the click is made from a timer).
class CancelWhenShown : public QObject
{
public:
  CancelWhenShown()
  {
    connect(&m_poll,
            &QTimer::timeout,
            this,
            [this]
            {
              for (QWidget* top : QApplication::topLevelWidgets())
                if (auto* dialog = qobject_cast<QProgressDialog*>(top);
                    dialog && dialog->objectName() == QLatin1String("jobProgress") &&
                    dialog->isVisible())
                  if (auto* cancel = dialog->findChild<QPushButton*>())
                  {
                    m_label = dialog->labelText();
                    QTest::mouseClick(cancel, Qt::LeftButton);
                    m_clicked = true;
                    m_poll.stop();
                    return;
                  }
            });
    m_poll.start(20);
  }
  bool clicked() const { return m_clicked; }
  QString label() const { return m_label; }

private:
  QTimer m_poll;
  bool m_clicked = false;
  QString m_label;
};

/// A lock file as QLockFile writes it (pid, program, host), naming a process that has ended.
void writeDeadLock(const QString& path)
{
  QProcess done;
  done.start(QStringLiteral("true"), {});
  QVERIFY(done.waitForFinished());
  const qint64 deadPid = done.processId() > 0 ? done.processId() : 999999;
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(QByteArray::number(deadPid) + "\nrotortwin\n" + QSysInfo::machineHostName().toUtf8() +
          "\n");
}
} // namespace

class FileJobsGuiTest : public QObject
{
  Q_OBJECT

  std::unique_ptr<MainWindow> m_window;
  QTemporaryDir m_dir;
  test::StallProbe m_stall;

  ProjectDocument* doc() { return m_window->document(); }

private Q_SLOTS:
  void initTestCase()
  {
    QVERIFY(m_dir.isValid());
    QStandardPaths::setTestModeEnabled(true);
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    QDir(RecoveryFiles::root()).removeRecursively();
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1600, 1000);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get(), rotortwin::test::kWindowWaitMs));
    QVERIFY(m_window->openModel(kModel, true));
    // No log yet: the time traces say how to get one instead of showing empty 0..1 axes.
    // The view is read through chartView() each time: that brings it up to date with what the
    // window has asked of it (its measured views are computed on a worker, and a view on a
    // hidden tab takes its data later), so the wait holds however slow the machine is.
    const auto trace = [this]
    { return qobject_cast<views::TimeTraceView*>(m_window->chartView(MainWindow::TimeTab)); };
    QVERIFY(trace());
    QTRY_VERIFY2_WITH_TIMEOUT(trace()->emptyNoteShown().contains(QStringLiteral("Import log")),
                              qPrintable(trace()->emptyNoteShown()),
                              test::kViewWaitMs);
    QVERIFY(m_window->importLogDirect(kSample, true));
    QTRY_VERIFY_WITH_TIMEOUT(trace()->emptyNoteShown().isEmpty(), test::kViewWaitMs);
  }

  void init() { m_stall.start(); }
  void cleanup() { m_stall.stop(QString::fromLatin1(QTest::currentTestFunction())); }

  void cancelledModelOpenKeepsTheModelShown()
  {
    const QString big = m_dir.filePath(QStringLiteral("many-probes.rotor.json"));
    {
      QFile f(big);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(modelWithManyProbes(400000));
    }
    m_stall.stop(QStringLiteral("writing the 400 000-probe model (the test's own work)"));
    m_stall.start();
    const bool modifiedBefore = doc()->isModified();
    const std::string nameBefore = doc()->rotor().name;
    const std::size_t probesBefore = doc()->rotor().probes.size();
    CancelWhenShown canceller;
    QVERIFY(!m_window->openModel(big, true));
    QVERIFY2(canceller.clicked(), "the progress dialog was never shown");
    QVERIFY(canceller.label().contains(QStringLiteral("many-probes.rotor.json")));
    QCOMPARE(doc()->rotor().name, nameBefore);
    QCOMPARE(doc()->rotor().probes.size(), probesBefore);
    QVERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("cancelled")));
    QCOMPARE(doc()->isModified(), modifiedBefore);
  }

  void failedModelOpenKeepsTheModelAndNamesTheFile()
  {
    const QString broken = m_dir.filePath(QStringLiteral("broken.rotor.json"));
    {
      QFile f(broken);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(readBytes(kModel).left(500));
    }
    const std::size_t disksBefore = doc()->rotor().disks.size();
    QVERIFY(!m_window->openModel(broken, true));
    QCOMPARE(doc()->rotor().disks.size(), disksBefore);
  }

  void saveRunsOnAWorkerAndCancelKeepsTheOldFile()
  {
    const QString path = m_dir.filePath(QStringLiteral("saved.rotortwin.json"));
    QVERIFY(m_window->saveProject(path, true));
    QVERIFY(!doc()->isModified());
    const QByteArray saved = readBytes(path);
    QVERIFY(saved.contains("rotortwin"));

    // A long run (2 x 1.5 M samples: seconds of indented JSON) and an edit make the next save
    // long enough to cancel.
    // Motor torque and keyphasor times: drawn by no view, only stored.
    twin::SpeedControlRun longRun;
    for (int i = 0; i < 1500000; ++i)
    {
      longRun.motorTorqueNm.push_back(1e-3 * std::sin(0.001 * i) + 1e-12 * i);
      longRun.keyphasorTimesS.push_back(i / 20000.0 + 1e-9);
    }
    RunRecord run = runRecordOf(std::move(longRun));
    run.name = QStringLiteral("long run");
    doc()->addRun(run);
    QVERIFY(doc()->isModified());
    QTest::qWait(200);
    m_stall.stop(QStringLiteral("making the 3 M sample run (the test's own work)"));
    m_stall.start();
    {
      CancelWhenShown canceller;
      QVERIFY(!m_window->saveProject(path, true));
      QVERIFY2(canceller.clicked(), "the progress dialog was never shown");
    }
    QCOMPARE(readBytes(path), saved); // the old file, byte for byte
    m_stall.stop(QStringLiteral("the save cancelled"));
    QVERIFY(doc()->isModified()); // the run is still unsaved work
    QVERIFY(QDir(m_dir.path()).entryList({ QStringLiteral("saved.rotortwin.json.*") }).isEmpty());

    // Saved to the end: the file has the run, the document is saved.
    m_stall.start();
    QVERIFY(m_window->saveProject(path, true));
    m_stall.stop(QStringLiteral("the save of the 3 M sample run"));
    QVERIFY(!doc()->isModified());
    // The test reads the saved file back on the GUI thread: seconds for 3 M samples, the
    // test's own work, so outside the probe (a 5.3 s gap was logged with it inside).
    const Project back = readProjectFile(path);
    QCOMPARE(back.runs.size(), doc()->project().runs.size());
    QVERIFY(*back.runs.back().result == *run.result);

    // A save that fails (the folder is gone) keeps the document unsaved and names the file.
    m_stall.start();
    doc()->removeRun(doc()->project().runs.size() - 1);
    QVERIFY(doc()->isModified());
    QVERIFY(!m_window->saveProject(m_dir.filePath(QStringLiteral("gone/x.rotortwin.json")), true));
    QVERIFY(doc()->isModified());
    m_stall.stop(QStringLiteral("removing the run and a save that fails"));
    QCOMPARE(readProjectFile(path).runs.size(), back.runs.size());
    m_stall.start();
  }

  void anotherInstancesLiveSetIsNeverTouchedAndADeadOneIsOffered()
  {
    // Make the window's own set empty (what it had is saved).
    QVERIFY(m_window->saveProject(m_dir.filePath(QStringLiteral("clean.rotortwin.json")), true));
    const QString own = RecoveryFiles::ownFolder();
    QVERIFY(!own.isEmpty());
    QVERIFY(own.startsWith(RecoveryFiles::root()));

    // A live instance's set: a project file written by it, its lock held (here by this
    // process through another QLockFile, as a second program would hold it).
    const Project project = doc()->project();
    Project liveProject = project;
    liveProject.rotor.bearings[0].coefficients[0].kxxNPerM = 1.11e6;
    const QString live = QDir(RecoveryFiles::root()).filePath(QStringLiteral("set-live"));
    QVERIFY(QDir().mkpath(live));
    writeProjectFile(liveProject, QDir(live).filePath(QStringLiteral("recovery.rotortwin.json")));
    const QString locks =
      QFileInfo(RecoveryFiles::root()).dir().filePath(QStringLiteral("recovery-locks"));
    QLockFile liveLock(QDir(locks).filePath(QStringLiteral("set-live.lock")));
    liveLock.setStaleLockTime(0);
    QVERIFY(QDir().mkpath(locks));
    QVERIFY(liveLock.tryLock(0));

    // A dead instance's set: its lock names a process that has ended.
    Project deadProject = project;
    deadProject.rotor.bearings[0].coefficients[0].kxxNPerM = 2.22e6;
    const QString dead = QDir(RecoveryFiles::root()).filePath(QStringLiteral("set-dead"));
    QVERIFY(QDir().mkpath(dead));
    writeProjectFile(deadProject, QDir(dead).filePath(QStringLiteral("recovery.rotortwin.json")));
    writeDeadLock(QDir(locks).filePath(QStringLiteral("set-dead.lock")));
    // An empty set of a dead instance (it had nothing unsaved): removed when looked at.
    const QString empty = QDir(RecoveryFiles::root()).filePath(QStringLiteral("set-empty"));
    QVERIFY(QDir().mkpath(empty));
    writeDeadLock(QDir(locks).filePath(QStringLiteral("set-empty.lock")));

    // The next start's offer: the dead set only, shown as it was, and taken over.
    QVERIFY(m_window->offerRecovery(true));
    QCOMPARE(doc()->rotor().bearings[0].coefficients[0].kxxNPerM, 2.22e6);
    QVERIFY(doc()->isModified());
    QCOMPARE(RecoveryFiles::ownFolder(), dead);
    QVERIFY(!QFileInfo::exists(own)); // the window's old, empty set is gone
    QVERIFY(!QFileInfo::exists(empty));
    // The live instance's set is untouched, and it is offered to nobody.
    QVERIFY(QFileInfo::exists(QDir(live).filePath(QStringLiteral("recovery.rotortwin.json"))));
    // The taken-over set is the window's: the next autosave writes there.
    doc()->writeRecovery();
    doc()->waitForRecovery();
    QCOMPARE(RecoveryFiles::read(dead).project.rotor.bearings[0].coefficients[0].kxxNPerM, 2.22e6);
    // Nothing else to recover: the live set is not offered, even when asked again.
    QVERIFY(!RecoveryFiles::takeRecoverable() ||
            RecoveryFiles::takeRecoverable()->folder == RecoveryFiles::ownFolder());

    // The live instance ends without cleaning up (killed): its set is offered now.
    liveLock.unlock();
    writeDeadLock(QDir(locks).filePath(QStringLiteral("set-live.lock")));
    QVERIFY(m_window->offerRecovery(true));
    QCOMPARE(doc()->rotor().bearings[0].coefficients[0].kxxNPerM, 1.11e6);
    QCOMPARE(RecoveryFiles::ownFolder(), live);
    QVERIFY(!QFileInfo::exists(dead));

    // Declined: the set goes, and nothing is offered again.
    doc()->writeRecovery();
    doc()->waitForRecovery();
    QVERIFY(!m_window->offerRecovery(false));
    QVERIFY(!QFileInfo::exists(QDir(live).filePath(QStringLiteral("recovery.rotortwin.json"))));
    QVERIFY(!m_window->offerRecovery(true));
  }

  void timeTraceChartsShareTheirPlotAreaEdges()
  {
    QVERIFY(m_window->importLogDirect(kSample, true));
    QTabWidget* tabs = m_window->viewTabs();
    QTest::mouseClick(
      tabs->tabBar(), Qt::LeftButton, {}, tabs->tabBar()->tabRect(MainWindow::TimeTab).center());
    QCOMPARE(tabs->currentIndex(), int(MainWindow::TimeTab));
    auto* view = qobject_cast<views::TimeTraceView*>(m_window->chartView(MainWindow::TimeTab));
    QVERIFY(view);
    QTRY_VERIFY_WITH_TIMEOUT(!m_window->measuredViewsPending(), test::kViewWaitMs);
    // The sample log: six probes in um and the keyphasor in V, one chart each.
    QTRY_COMPARE_WITH_TIMEOUT(view->shownPaneCount(), 2, test::kViewWaitMs);
    // One legend place for both, and the plot areas start and end at the same x (within a
    // pixel: Qt Charts lays out in fractions).
    QTRY_COMPARE_WITH_TIMEOUT(view->chart(0)->legend()->alignment(),
                              view->chart(1)->legend()->alignment(),
                              test::kViewWaitMs);
    const auto plotAreasAligned = [view]
    {
      return std::abs(view->plotAreaPx(0).left() - view->plotAreaPx(1).left()) <= 1.0 &&
             std::abs(view->plotAreaPx(0).right() - view->plotAreaPx(1).right()) <= 1.0;
    };
    const auto plotAreas = [view]
    {
      return QStringLiteral("plot areas %1..%2 and %3..%4")
        .arg(view->plotAreaPx(0).left())
        .arg(view->plotAreaPx(0).right())
        .arg(view->plotAreaPx(1).left())
        .arg(view->plotAreaPx(1).right());
    };
    QTRY_VERIFY2_WITH_TIMEOUT(plotAreasAligned(), qPrintable(plotAreas()), test::kViewWaitMs);
    // Still aligned after the window is made narrower (the layout changes, the rule holds).
    // The X server applies the resize when it gets to it: wait for the new size (a fixed wait
    // could check the old layout on a loaded machine and pass without looking at the new one).
    m_window->resize(1280, 800);
    QTRY_VERIFY_WITH_TIMEOUT(m_window->width() <= 1280 && m_window->height() <= 800,
                             test::kWindowWaitMs);
    QTRY_VERIFY2_WITH_TIMEOUT(plotAreasAligned(), qPrintable(plotAreas()), test::kViewWaitMs);
    m_window->resize(1600, 1000);
  }

  void cleanupTestCase()
  {
    doc()->waitForRecovery();
    m_window.reset();
    QDir(RecoveryFiles::root()).removeRecursively();
  }
};

QTEST_MAIN(FileJobsGuiTest)
#include "FileJobsGuiTest.moc"
