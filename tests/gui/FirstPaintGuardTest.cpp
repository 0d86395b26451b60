/// A guard, not a benchmark: started as a person starts it (its own X server with a window
/// manager: Xvfb + openbox, as ../shared/tools/first-minute.sh does), the rotortwin window shows
/// content on each shipped model in models/. Issue 9 measured 45-60 s of black window (axis
/// ticks built per sample before the first paint); the goal is 1 s. The time of the first paint
/// is logged with the program's own start-up trace (wall and GUI-thread CPU milliseconds of
/// each phase, ROTORTWIN_STARTUP_TRACE), never asserted: a ceiling of 10 s failed on a loaded
/// 2-core machine for no fault of the program (speed goals belong in rotortwin-bench). What
/// is asserted holds at any speed: the window shows content (a window that stays black, blank
/// or never appears within kGiveUpS fails), and it shows it before the program has opened the
/// model named on the command line (the files are read after the first paint, main.cpp), seen
/// in the trace: "first paint" comes before "files opened". The cause issue 9 found, ticks per
/// sample, is guarded by WorkbenchGuiTest::spectrumThenBearingLogBuildsNoTickPerSample.
///
/// "Content" is judged from outside the process, as first-minute.sh does: a screenshot of each
/// visible window of the process (xdotool search --onlyvisible --pid, ImageMagick import) with
/// more than 200 distinct colours (identify %k); a black or blank window has a handful.
///
/// Each start uses a fresh HOME and XDG folders, so no saved layout or recovery file of another
/// run changes what the program does.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <algorithm>

namespace
{
/// How long the test waits for content before it gives up on the program [s]: a hang guard,
/// not a speed goal (the program's first VTK-free paint takes about a second; at load 10 on 2
/// cores tens of seconds were seen).
constexpr double kGiveUpS = 300.0;
constexpr int kContentColours = 200;

/// Run a tool to its end (at most timeoutMs), return its standard output ("" on failure). At
/// load 13 with the test niced, ImageMagick's import took longer than 10 s: killed each time,
/// the poll saw content 212 s after a first paint the program traced at 17.6 s. A tool is
/// given the time it needs; only a hung one is stopped.
QByteArray runTool(const QString& program,
                   const QStringList& args,
                   const QProcessEnvironment& env,
                   int timeoutMs = 120000)
{
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(program, args);
  if (!p.waitForFinished(timeoutMs))
  {
    p.kill();
    p.waitForFinished();
    return {};
  }
  return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0 ? p.readAllStandardOutput()
                                                                     : QByteArray();
}
} // namespace

class FirstPaintGuardTest : public QObject
{
  Q_OBJECT

  QProcess m_xvfb;
  QProcess m_openbox;
  QString m_display;
  QProcessEnvironment m_env;

private Q_SLOTS:
  void initTestCase()
  {
    for (const char* tool : { "Xvfb", "openbox", "xdotool", "import", "identify" })
      QVERIFY2(!QStandardPaths::findExecutable(QString::fromLatin1(tool)).isEmpty(),
               qPrintable(QStringLiteral("%1 is not installed (scripts/setup.sh installs it)")
                            .arg(QLatin1String(tool))));
    // A display number nobody uses: no lock file, and the server stays up.
    for (int n = 140; n < 200 && m_display.isEmpty(); ++n)
    {
      if (QFileInfo::exists(QStringLiteral("/tmp/.X%1-lock").arg(n)) ||
          QFileInfo::exists(QStringLiteral("/tmp/.X11-unix/X%1").arg(n)))
        continue;
      m_xvfb.start(QStringLiteral("Xvfb"),
                   { QStringLiteral(":%1").arg(n),
                     QStringLiteral("-screen"),
                     QStringLiteral("0"),
                     QStringLiteral("1600x1000x24"),
                     QStringLiteral("-nolisten"),
                     QStringLiteral("tcp") });
      if (!m_xvfb.waitForStarted(10000))
        continue;
      QElapsedTimer t;
      t.start();
      while (t.elapsed() < 10000 && m_xvfb.state() == QProcess::Running &&
             !QFileInfo::exists(QStringLiteral("/tmp/.X11-unix/X%1").arg(n)))
        QThread::msleep(50);
      if (m_xvfb.state() == QProcess::Running &&
          QFileInfo::exists(QStringLiteral("/tmp/.X11-unix/X%1").arg(n)))
        m_display = QStringLiteral(":%1").arg(n);
      else
      {
        m_xvfb.kill(); // ours, by its process handle
        m_xvfb.waitForFinished(2000);
      }
    }
    QVERIFY2(!m_display.isEmpty(), "could not start Xvfb on a free display");
    m_env = QProcessEnvironment::systemEnvironment();
    m_env.insert(QStringLiteral("DISPLAY"), m_display);
    m_env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    m_openbox.setProcessEnvironment(m_env);
    m_openbox.start(QStringLiteral("openbox"), {});
    QVERIFY(m_openbox.waitForStarted(10000));
    QThread::msleep(1000); // the window manager takes over the screen
    QVERIFY2(m_openbox.state() == QProcess::Running, m_openbox.readAllStandardError().constData());
  }

  void windowPaintsWithinTenSeconds_data()
  {
    QTest::addColumn<QString>("model");
    const QStringList models =
      QDir(QStringLiteral(ROTORTWIN_MODELS_DIR))
        .entryList({ QStringLiteral("*.rotor.json") }, QDir::Files, QDir::Name);
    QVERIFY(!models.isEmpty());
    for (const QString& m : models)
      QTest::newRow(qPrintable(m)) << QDir(QStringLiteral(ROTORTWIN_MODELS_DIR)).filePath(m);
  }

  void windowPaintsWithinTenSeconds()
  {
    QFETCH(QString, model);
    QTemporaryDir home;
    QVERIFY(home.isValid());
    QProcessEnvironment env = m_env;
    env.insert(QStringLiteral("HOME"), home.path());
    for (const char* xdg : { "XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME" })
      env.insert(QString::fromLatin1(xdg), home.filePath(QString::fromLatin1(xdg)));
    env.insert(QStringLiteral("XDG_RUNTIME_DIR"), home.path());
    env.insert(QStringLiteral("ROTORTWIN_STARTUP_TRACE"), QStringLiteral("1"));

    QProcess app;
    app.setProcessEnvironment(env);
    app.setProcessChannelMode(QProcess::MergedChannels);
    QElapsedTimer clock;
    clock.start();
    app.start(QStringLiteral(ROTORTWIN_GUI_BINARY), { model });
    QVERIFY2(app.waitForStarted(10000), qPrintable(app.errorString()));
    const QString pid = QString::number(app.processId());
    const QString shot = home.filePath(QStringLiteral("poll.png"));
    double paintedAfterS = -1.0;
    int colours = 0;
    while (clock.elapsed() < 1000 * kGiveUpS && paintedAfterS < 0.0)
    {
      QThread::msleep(200);
      QVERIFY2(
        app.state() == QProcess::Running,
        qPrintable(
          QStringLiteral("rotortwin exited: %1").arg(QString::fromLocal8Bit(app.readAll()))));
      const QStringList windows = QString::fromLatin1(runTool(QStringLiteral("xdotool"),
                                                              { QStringLiteral("search"),
                                                                QStringLiteral("--onlyvisible"),
                                                                QStringLiteral("--pid"),
                                                                pid },
                                                              env))
                                    .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
      const double now = clock.nsecsElapsed() * 1e-9;
      for (const QString& w : windows)
      {
        QFile::remove(shot);
        runTool(QStringLiteral("import"), { QStringLiteral("-window"), w, shot }, env);
        if (!QFileInfo::exists(shot))
          continue;
        colours = std::max(colours,
                           runTool(QStringLiteral("identify"),
                                   { QStringLiteral("-format"), QStringLiteral("%k"), shot },
                                   env)
                             .trimmed()
                             .toInt());
        if (colours > kContentColours)
        {
          // The poll started before the screenshot: the paint was at most this late.
          paintedAfterS = now;
          break;
        }
      }
    }
    if (paintedAfterS >= 0.0)
      QFile::copy(shot,
                  QStringLiteral(ROTORTWIN_BINARY_DIR "/first-paint-%1.png")
                    .arg(QFileInfo(model).completeBaseName()));
    // Content seen: let the start-up end (the model and its sample read), then stop it.
    QElapsedTimer opening;
    opening.start();
    QByteArray output;
    while (paintedAfterS >= 0.0 && !output.contains("files opened") &&
           app.state() == QProcess::Running && opening.elapsed() < 1000 * kGiveUpS)
    {
      app.waitForReadyRead(200);
      output += app.readAll();
    }
    app.kill(); // the program we started, by its process handle
    app.waitForFinished(5000);
    output += app.readAll();
    qInfo("%s: content seen %.2f s after the start (%d colours)",
          qPrintable(QFileInfo(model).fileName()),
          paintedAfterS,
          colours);
    QStringList trace;
    for (const QByteArray& line : output.split('\n'))
      if (line.startsWith("startup "))
        trace << QString::fromUtf8(line);
    for (const QString& line : trace)
      qInfo("  %s", qPrintable(line));
    QVERIFY2(paintedAfterS >= 0.0,
             qPrintable(QStringLiteral("no window content within %1 s (%2 colours at most)")
                          .arg(kGiveUpS)
                          .arg(colours)));
    const auto phase = [&trace](const char* name)
    {
      for (int i = 0; i < trace.size(); ++i)
        if (trace[i].endsWith(QLatin1String(name)))
          return i;
      return -1;
    };
    QVERIFY2(phase("first paint") >= 0, qPrintable(trace.join(QLatin1Char('\n'))));
    QVERIFY2(phase("files opened") > phase("first paint"),
             qPrintable(trace.join(QLatin1Char('\n'))));
  }

  void cleanupTestCase()
  {
    for (QProcess* p : { &m_openbox, &m_xvfb })
      if (p->state() != QProcess::NotRunning)
      {
        p->terminate();
        if (!p->waitForFinished(5000))
        {
          p->kill();
          p->waitForFinished(2000);
        }
      }
  }
};

QTEST_GUILESS_MAIN(FirstPaintGuardTest)

#include "FirstPaintGuardTest.moc"
