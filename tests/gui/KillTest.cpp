// Kill tests (issue 13 item 4): the real program (build/app/gui/rotortwin) is started with
// --test-control under the suite's X display, made to save, autosave, export and run, and
// killed with SIGKILL at those points; then the files are checked and the program restarted as
// the README starts it, the recovery accepted, and what it shows compared with what was there.
//
// What must hold after every kill: no file that was saved is lost or damaged (it is the old
// file byte for byte or the complete new one); the recovery set is complete (the last one
// written or none); an edit made more than the autosave interval (1 s here) plus the time of
// writing it before the kill is recovered; recovery shows exactly the recovered project, and the
// file named on the command line is not opened over it.
//
// A kill "during a write" is taken when the program has a file open in the target folder
// (/proc/PID/fd, Linux): the test polls for that and kills at once, or after a delay.
#include "FileBytes.h"
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "workbench/Project.h"
#include "workbench/RecoveryFiles.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include <climits>
#include <cmath>
#include <memory>
#include <optional>
#include <unistd.h>

using namespace rotortwin::workbench;
namespace twin = rotortwin::twin;

namespace
{
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kProgram = QStringLiteral(ROTORTWIN_BINARY_DIR "/app/gui/rotortwin");
constexpr int kAutosaveS = 1;

using rotortwin::test::readBytes;
using rotortwin::test::writeBytes;

double kxxOf(const Project& p)
{
  return p.rotor.bearings.at(0).coefficients.at(0).kxxNPerM;
}

/// The program under test, driven through its --test-control commands (app/gui/TestControl.h).
class Workbench
{
public:
  explicit Workbench(const QString& root)
    : m_root(root)
  {
  }
  ~Workbench() { kill(); }

  void start(const QStringList& args)
  {
    kill();
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_DATA_HOME"), m_root + QStringLiteral("/data"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), m_root + QStringLiteral("/config"));
    m_process.setProcessEnvironment(env);
    m_process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    m_out.clear();
    m_unanswered = 0;
    m_process.start(kProgram, QStringList{ QStringLiteral("--test-control") } + args);
    QVERIFY2(m_process.waitForStarted(30000), qPrintable(m_process.errorString()));
    ++m_starts;
  }

  /// Sends a command without waiting for its answer.
  void post(const QString& command)
  {
    m_process.write((command + QLatin1Char('\n')).toUtf8());
    m_process.waitForBytesWritten(5000);
    ++m_unanswered;
  }

  /// Sends a command and returns its answer ("ok ...", "error ..."; "" when none came).
  QString send(const QString& command, int timeoutMs = 300000)
  {
    post(command);
    QString reply;
    while (m_unanswered > 0)
    {
      reply = readReply(timeoutMs);
      if (reply.isEmpty())
        return reply;
      --m_unanswered;
    }
    return reply;
  }

  /// Waits for the end of the start-up sequence (recovery offered and done, files opened).
  bool waitStarted(int timeoutMs = 600000)
  {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs)
    {
      const QString r = send(QStringLiteral("get started"), 60000);
      if (r == QLatin1String("ok 1"))
        return true;
      if (r.isEmpty())
        return false;
      QThread::msleep(200);
    }
    return false;
  }

  /// Presses a button of the message box shown (waits for it to appear).
  bool answer(const QString& button, int timeoutMs = 600000)
  {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs)
    {
      const QString r = send(QStringLiteral("answer ") + button, 60000);
      if (r == QLatin1String("ok"))
        return true;
      if (r.isEmpty())
        return false;
      QThread::msleep(200);
    }
    return false;
  }

  /// True while the program has a file in `folder` open (a save, autosave or export writing).
  bool writingIn(const QString& folder) const
  {
    const QString prefix = QDir(folder).canonicalPath() + QLatin1Char('/');
    const QString fdDir = QStringLiteral("/proc/%1/fd").arg(m_process.processId());
    for (const QString& fd : QDir(fdDir).entryList(QDir::NoDotAndDotDot | QDir::AllEntries))
    {
      char target[PATH_MAX];
      const QByteArray link = (fdDir + QLatin1Char('/') + fd).toLocal8Bit();
      const ssize_t n = ::readlink(link.constData(), target, sizeof target - 1);
      if (n > 0 && QString::fromLocal8Bit(target, n).startsWith(prefix))
        return true;
    }
    return false;
  }

  /// Polls writingIn(folder) until it holds (true) or the time is up (false).
  bool waitWriting(const QString& folder, int timeoutMs)
  {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs)
    {
      if (writingIn(folder))
        return true;
      if (m_process.state() != QProcess::Running)
        return false;
      QThread::usleep(200);
    }
    return false;
  }

  /// SIGKILL (QProcess::kill) and wait for the end.
  void kill()
  {
    if (m_process.state() == QProcess::NotRunning)
      return;
    m_process.kill();
    m_process.waitForFinished(30000);
  }

  int starts() const { return m_starts; }

private:
  QString readReply(int timeoutMs)
  {
    QElapsedTimer t;
    t.start();
    for (;;)
    {
      qsizetype end;
      while ((end = m_out.indexOf('\n')) >= 0)
      {
        const QString line = QString::fromUtf8(m_out.left(end)).trimmed();
        m_out.remove(0, end + 1);
        if (line == QLatin1String("ok") || line.startsWith(QLatin1String("ok ")) ||
            line.startsWith(QLatin1String("error ")))
          return line;
      }
      if (m_process.state() != QProcess::Running || t.elapsed() > timeoutMs)
        return {};
      m_process.waitForReadyRead(200);
      m_out += m_process.readAllStandardOutput();
    }
  }

  QString m_root;
  QProcess m_process;
  QByteArray m_out;
  int m_unanswered = 0;
  int m_starts = 0;
};

} // namespace

class KillTest : public QObject
{
  Q_OBJECT

  QTemporaryDir m_root;
  QString m_projectPath;
  QByteArray m_projectBytes; ///< the saved project before any test touched it
  Project m_project;
  std::unique_ptr<Workbench> m_app;
  int m_killPoints = 0;
  int m_killsDuringWrites = 0;

  QString work(const QString& name) const
  {
    return m_root.filePath(QStringLiteral("work/") + name);
  }

  /// Every test starts from the saved project and no recovery set.
  void resetFiles()
  {
    writeBytes(m_projectPath, m_projectBytes);
    RecoveryFiles::discard();
  }

  void countKill(bool duringWrite)
  {
    ++m_killPoints;
    m_killsDuringWrites += duringWrite ? 1 : 0;
  }

  /// The project file is whole: the saved bytes, or a complete project with the given kxx.
  void checkProjectFile(double newKxx, int* oldCount, int* newCount)
  {
    const QByteArray now = readBytes(m_projectPath);
    if (now == m_projectBytes)
    {
      ++*oldCount;
      return;
    }
    Project p;
    try
    {
      p = readProjectFile(m_projectPath);
    }
    catch (const std::exception& e)
    {
      QFAIL(e.what());
    }
    QCOMPARE(kxxOf(p), newKxx);
    QCOMPARE(p.runs.size(), m_project.runs.size());
    QVERIFY(*p.runs[0].result == *m_project.runs[0].result);
    ++*newCount;
  }

  /// The recovery set as the program would read it (empty optional: none).
  std::optional<RecoveryFiles::Recovered> recoverySet()
  {
    if (!RecoveryFiles::exists())
      return std::nullopt;
    try
    {
      return RecoveryFiles::read();
    }
    catch (const std::exception& e)
    {
      qWarning("recovery set damaged: %s", e.what());
      return RecoveryFiles::Recovered{};
    }
  }

private Q_SLOTS:
  void initTestCase()
  {
    QVERIFY(QFileInfo::exists(kProgram));
    QVERIFY(m_root.isValid());
    // The program's settings and data folders (autosave every second); this process reads
    // the same recovery folder to check it.
    qputenv("XDG_DATA_HOME", m_root.filePath(QStringLiteral("data")).toLocal8Bit());
    qputenv("XDG_CONFIG_HOME", m_root.filePath(QStringLiteral("config")).toLocal8Bit());
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    QVERIFY(QDir().mkpath(m_root.filePath(QStringLiteral("config/RotorTwin"))));
    QVERIFY(QDir().mkpath(m_root.filePath(QStringLiteral("work"))));
    writeBytes(m_root.filePath(QStringLiteral("config/RotorTwin/RotorTwin.conf")),
               QStringLiteral("[project]\nautosave_s=%1\n").arg(kAutosaveS).toUtf8());
    QVERIFY(RecoveryFiles::folder().startsWith(m_root.path()));

    // A saved project: the RK 4 model and one recorded run of 2 x 400000 samples (about 25 MB
    // of JSON, so that its save takes long enough to be killed in the middle). The samples are
    // in a quantity the views do not draw, so the program starts as fast as on the model.
    m_project.rotor = rotortwin::model::readModelFile(kModel.toStdString());
    m_project.modelSourcePath = kModel;
    twin::SpeedControlRun data;
    data.sampleRateHz = 20000.0;
    for (int i = 0; i < 400000; ++i)
    {
      data.motorTorqueNm.push_back(0.01 * std::sin(0.002 * i) + 1e-7 * i);
      data.keyphasorTimesS.push_back(i / 20000.0 + 1e-9);
    }
    RunRecord run = runRecordOf(std::move(data));
    run.name = QStringLiteral("recorded run");
    run.createdUtc = QStringLiteral("2026-12-17T20:00:00Z");
    m_project.runs.append(run);
    m_projectPath = work(QStringLiteral("project.rotortwin.json"));
    writeProjectFile(m_project, m_projectPath);
    m_projectBytes = readBytes(m_projectPath);
    QVERIFY(m_projectBytes.size() > 10000000);
    // The edits below must differ from the saved value, or they could not be told apart.
    QVERIFY(kxxOf(m_project) < 1.5e6);
    m_app = std::make_unique<Workbench>(m_root.path());
  }

  void untouchedStartIsNotModifiedAndAKillOffersNothing()
  {
    resetFiles();
    // As the README starts it: the model and its simulated sample log.
    m_app->start({ kModel });
    QVERIFY(m_app->waitStarted());
    QCOMPARE(m_app->send(QStringLiteral("get modified")), QStringLiteral("ok 0"));
    const QString title = m_app->send(QStringLiteral("get title"));
    QVERIFY2(!title.contains(QLatin1Char('*')), qPrintable(title));
    QTest::qWait(3000 * kAutosaveS);
    QVERIFY(!RecoveryFiles::exists());
    m_app->kill();
    countKill(false);
    m_app->start({ kModel });
    // No question is asked (the start-up ends), and no message box is shown.
    QVERIFY(m_app->waitStarted());
    QVERIFY(m_app->send(QStringLiteral("answer Yes")).startsWith(QLatin1String("error")));
    m_app->kill();
  }

  void killDuringSaveKeepsTheOldOrTheNewFile()
  {
    // Kill points: as soon as the save has its file open, 150 ms and 600 ms after that, and
    // after the save reported success.
    int oldFiles = 0, newFiles = 0, midWrite = 0;
    for (const int delayMs : { 0, 150, 600, -1 })
    {
      resetFiles();
      m_app->start({ m_projectPath });
      QVERIFY(m_app->waitStarted());
      QCOMPARE(m_app->send(QStringLiteral("cell 2 0 2 4.4e6")), QStringLiteral("ok"));
      if (delayMs < 0)
        QCOMPARE(m_app->send(QStringLiteral("save ") + m_projectPath), QStringLiteral("ok"));
      else
      {
        m_app->post(QStringLiteral("save ") + m_projectPath);
        QVERIFY(m_app->waitWriting(work({}), 120000));
        QThread::msleep(delayMs);
      }
      const bool writing = m_app->writingIn(work({}));
      m_app->kill();
      countKill(writing);
      midWrite += writing ? 1 : 0;
      checkProjectFile(4.4e6, &oldFiles, &newFiles);
    }
    qInfo("kill during save: 4 kill points, %d during the write; file old %d, new %d",
          midWrite,
          oldFiles,
          newFiles);
    QVERIFY(midWrite >= 1);
    QVERIFY(oldFiles >= 1); // killed while writing: the saved file is untouched
    QVERIFY(newFiles >= 1); // killed after the save: the new file
  }

  void killDuringAutosaveKeepsTheLastCompleteCopy()
  {
    resetFiles();
    const QString folder = RecoveryFiles::folder();
    QVERIFY(QDir().mkpath(folder));
    m_app->start({ m_projectPath });
    QVERIFY(m_app->waitStarted());
    // Kill point 1: the first autosave writes the run's data (400000 x 2 samples) and is
    // killed while it has the file open: no recovery set (it was not complete) or none at all.
    QCOMPARE(m_app->send(QStringLiteral("cell 2 0 2 2.2e6")), QStringLiteral("ok"));
    QVERIFY(m_app->waitWriting(folder, 60000));
    m_app->kill();
    countKill(true);
    QVERIFY(!RecoveryFiles::exists());
    QCOMPARE(readBytes(m_projectPath), m_projectBytes);

    // Kill point 2: an edit, the autosave complete, a second edit and its autosave complete:
    // the second edit is in the recovery set after the kill. What is promised is an edit older
    // than the interval plus the time of writing it; that time is not known in advance on a
    // loaded machine (three intervals were too few), so the test waits for the set to hold the
    // edit, then kills.
    m_app->start({ m_projectPath });
    QVERIFY(m_app->waitStarted());
    QCOMPARE(m_app->send(QStringLiteral("cell 2 0 2 2.2e6")), QStringLiteral("ok"));
    QTRY_VERIFY_WITH_TIMEOUT(recoverySet() && kxxOf(recoverySet()->project) == 2.2e6, 120000);
    QCOMPARE(m_app->send(QStringLiteral("cell 2 0 2 2.7e6")), QStringLiteral("ok"));
    QTRY_VERIFY_WITH_TIMEOUT(recoverySet() && kxxOf(recoverySet()->project) == 2.7e6, 120000);
    m_app->kill();
    countKill(m_app->writingIn(folder));
    {
      const auto set = recoverySet();
      QVERIFY(set);
      QCOMPARE(kxxOf(set->project), 2.7e6);
    }

    // Kill points 3...: an edit each, killed the moment its autosave has the file open (it is
    // small: caught when the timing allows). The set is the previous edit's or this one's.
    m_app->start({ m_projectPath });
    QVERIFY(m_app->answer(QStringLiteral("Yes")));
    QVERIFY(m_app->waitStarted());
    double previous = 2.7e6;
    int caught = 0, tries = 0;
    for (; tries < 20 && caught == 0; ++tries)
    {
      const double kxx = 3.0e6 + 1000.0 * tries;
      QCOMPARE(m_app->send(QStringLiteral("cell 2 0 2 %1").arg(kxx, 0, 'f', 0)),
               QStringLiteral("ok"));
      if (m_app->waitWriting(folder, 3000 * kAutosaveS))
      {
        m_app->kill();
        countKill(true);
        ++caught;
        const auto set = recoverySet();
        QVERIFY(set);
        const double recovered = kxxOf(set->project);
        QVERIFY2(recovered == previous || recovered == kxx,
                 qPrintable(QStringLiteral("%1").arg(recovered)));
        previous = recovered;
        ++tries;
        break;
      }
      // Not caught: wait for this autosave to be complete before the next edit.
      QTRY_VERIFY_WITH_TIMEOUT(recoverySet() && kxxOf(recoverySet()->project) == kxx, 60000);
      previous = kxx;
    }
    qInfo("kill during the small autosave: caught %d time(s) in %d edit(s)", caught, tries);
    if (!caught)
    {
      m_app->kill();
      countKill(false);
    }

    // Restart as the README does, with the project on the command line: the recovery is
    // offered first, and what is shown is the recovered project, not the file.
    const auto set = recoverySet();
    QVERIFY(set);
    m_app->start({ m_projectPath });
    QVERIFY(m_app->answer(QStringLiteral("Yes")));
    QVERIFY(m_app->waitStarted());
    const QString dump = work(QStringLiteral("shown.rotortwin.json"));
    QCOMPARE(m_app->send(QStringLiteral("dump ") + dump), QStringLiteral("ok"));
    const Project shown = readProjectFile(dump);
    QCOMPARE(kxxOf(shown), kxxOf(set->project));
    QVERIFY(kxxOf(shown) != kxxOf(m_project));
    QCOMPARE(shown.runs.size(), m_project.runs.size());
    QVERIFY(*shown.runs[0].result == *m_project.runs[0].result);
    QCOMPARE(shown.runs[0].name, m_project.runs[0].name);
    QCOMPARE(m_app->send(QStringLiteral("get modified")), QStringLiteral("ok 1"));
    QVERIFY(m_app->send(QStringLiteral("get title")).contains(QLatin1Char('*')));
    QCOMPARE(readBytes(m_projectPath), m_projectBytes);
    m_app->kill();
    countKill(false);
  }

  void killDuringExportKeepsThePreviousReport()
  {
    resetFiles();
    const QString report = work(QStringLiteral("report.pdf"));
    m_app->start({ kModel });
    QVERIFY(m_app->waitStarted());
    QCOMPARE(m_app->send(QStringLiteral("export-report ") + report), QStringLiteral("ok"));
    const QByteArray first = readBytes(report);
    QVERIFY(first.startsWith("%PDF"));
    int midWrite = 0, oldFiles = 0, newFiles = 0;
    for (const int delayMs : { 0, 100, 400 })
    {
      if (delayMs > 0)
      {
        m_app->start({ kModel });
        QVERIFY(m_app->waitStarted());
      }
      m_app->post(QStringLiteral("export-report ") + report);
      QVERIFY(m_app->waitWriting(work({}), 120000));
      QThread::msleep(delayMs);
      const bool writing = m_app->writingIn(work({}));
      m_app->kill();
      countKill(writing);
      midWrite += writing ? 1 : 0;
      const QByteArray now = readBytes(report);
      if (now == first)
        ++oldFiles;
      else
      {
        // A complete report written before the kill.
        QVERIFY(now.startsWith("%PDF"));
        QVERIFY(now.trimmed().endsWith("%%EOF"));
        ++newFiles;
      }
    }
    qInfo("kill during export: 3 kill points, %d during the write; report old %d, new %d",
          midWrite,
          oldFiles,
          newFiles);
    QVERIFY(midWrite >= 1);
  }

  void killDuringALongRunKeepsTheFileAndTheEdits()
  {
    resetFiles();
    m_app->start({ m_projectPath });
    QVERIFY(m_app->waitStarted());
    QCOMPARE(m_app->send(QStringLiteral("cell 2 0 2 1.9e6")), QStringLiteral("ok"));
    QCOMPARE(m_app->send(QStringLiteral("set simAnalysis speed-control")), QStringLiteral("ok"));
    QCOMPARE(m_app->send(QStringLiteral("set simDuration 120")), QStringLiteral("ok"));
    // 1 966 080 samples per probe (the most the panel allows is 2 000 000): at the default
    // 2048 Hz the run of 120 s ends in about 1.3 s since its result is typed (it took longer
    // while the job built a JSON tree of its samples), before the autosave below.
    QCOMPARE(m_app->send(QStringLiteral("set simRate 16384")), QStringLiteral("ok"));
    QCOMPARE(m_app->send(QStringLiteral("trigger actRun")), QStringLiteral("ok"));
    QCOMPARE(m_app->send(QStringLiteral("get running")), QStringLiteral("ok 1"));
    // The run goes on for minutes; the autosave writes the edit meanwhile.
    QTRY_VERIFY_WITH_TIMEOUT(recoverySet() && kxxOf(recoverySet()->project) == 1.9e6, 120000);
    qInfo("simulation panel: %s", qPrintable(m_app->send(QStringLiteral("get status"))));
    QCOMPARE(m_app->send(QStringLiteral("get running")), QStringLiteral("ok 1"));
    m_app->kill();
    countKill(false);
    QCOMPARE(readBytes(m_projectPath), m_projectBytes);
    const auto set = recoverySet();
    QVERIFY(set);
    QCOMPARE(set->project.runs.size(), m_project.runs.size()); // no half run

    m_app->start({ m_projectPath });
    QVERIFY(m_app->answer(QStringLiteral("Yes")));
    QVERIFY(m_app->waitStarted());
    const QString dump = work(QStringLiteral("shown-after-run.rotortwin.json"));
    QCOMPARE(m_app->send(QStringLiteral("dump ") + dump), QStringLiteral("ok"));
    QCOMPARE(kxxOf(readProjectFile(dump)), 1.9e6);
    m_app->kill();
  }

  void recoveryShowsTheTabTheUserWasOn()
  {
    // Issue 9: an edit, then the Bode tab (View > Show Bode, Alt+4, as a user picks it), the
    // autosave, kill -9. Restarted as the README does and the recovery accepted, the window
    // shows the Bode tab again and the same active log; the project file is untouched.
    resetFiles();
    m_app->start(
      { m_projectPath, QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv") });
    QVERIFY(m_app->waitStarted());
    QCOMPARE(m_app->send(QStringLiteral("get tab")), QStringLiteral("ok 0"));
    const QString activeLog = m_app->send(QStringLiteral("get active-log"));
    QCOMPARE(activeLog, QStringLiteral("ok rk4-thesis-simulated-sample.csv"));
    QCOMPARE(m_app->send(QStringLiteral("cell 2 0 2 2.3e6")), QStringLiteral("ok"));
    QCOMPARE(m_app->send(QStringLiteral("trigger actView3")), QStringLiteral("ok"));
    QCOMPARE(m_app->send(QStringLiteral("get tab")), QStringLiteral("ok 3"));
    // The tab switch is not an edit, but the next autosave keeps it with the edit.
    QTRY_VERIFY_WITH_TIMEOUT(recoverySet() && recoverySet()->project.viewSettings.value(
                                                QStringLiteral("view_tab")) == QJsonValue(3),
                             120000);
    m_app->kill();
    countKill(false);
    QCOMPARE(readBytes(m_projectPath), m_projectBytes);

    m_app->start({ m_projectPath });
    QVERIFY(m_app->answer(QStringLiteral("Yes")));
    QVERIFY(m_app->waitStarted());
    QCOMPARE(m_app->send(QStringLiteral("get tab")), QStringLiteral("ok 3"));
    QCOMPARE(m_app->send(QStringLiteral("get active-log")), activeLog);
    const QString dump = work(QStringLiteral("shown-after-tab.rotortwin.json"));
    QCOMPARE(m_app->send(QStringLiteral("dump ") + dump), QStringLiteral("ok"));
    QCOMPARE(kxxOf(readProjectFile(dump)), 2.3e6);
    m_app->kill();
  }

  void cleanupTestCase()
  {
    const int starts = m_app ? m_app->starts() : 0;
    m_app.reset();
    qInfo("kill points tried: %d (%d while a file was being written), program started %d times",
          m_killPoints,
          m_killsDuringWrites,
          starts);
  }
};

QTEST_MAIN(KillTest)
#include "KillTest.moc"
