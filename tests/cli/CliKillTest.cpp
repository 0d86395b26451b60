// Kill tests of rotortwin-cli's output files (issue 13 item 4, beside tests/gui/KillTest.cpp for
// the window): the program is killed with SIGKILL while it exports a long time response
// (`simulate --out run.csv`, 80001 rows, 5.5 MB) and while it writes a shard of a load-case
// sweep (`sweep --shard 1/2 --out shard.json`), each over an existing file. Kill points: at
// evenly spaced moments across a whole run's duration (measured first), and the moment the
// temporary file of the atomic write (model/AtomicFile.h, "<out>.tmp-XXXXXX") appears.
//
// What must hold after every kill: the output file is the old one byte for byte or the
// complete new one (byte-equal to an uninterrupted run: both commands are deterministic). A
// temporary file a kill leaves behind (the write never got to remove it) is counted and
// reported, never taken for the output. Figures: kill points tried, files lost (goal 0).

#include "FileBytes.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

namespace
{

const QString kCli = QStringLiteral(ROTORTWIN_CLI_PATH);
const QString kModels = QStringLiteral(ROTORTWIN_MODELS_DIR);

using rotortwin::test::readBytes;
using rotortwin::test::writeBytes;

/// Temporary files of an atomic write of `out` in its folder.
QStringList temporaries(const QString& out)
{
  const QFileInfo info(out);
  return info.dir().entryList({ info.fileName() + QStringLiteral(".tmp-*") },
                              QDir::Files | QDir::Hidden);
}

} // namespace

class CliKillTest : public QObject
{
  Q_OBJECT

  int m_killPoints = 0, m_lost = 0, m_leftovers = 0;

  /// Runs `args` (whose output file is `out`) to the end, then kills it at `points` moments
  /// across that duration and once when its temporary file appears; checks the file each time.
  void killAcrossARun(const char* what, const QStringList& args, const QString& out, int points)
  {
    const QByteArray old = "an older result that must survive any kill\n";
    writeBytes(out, old);
    QElapsedTimer clock;
    clock.start();
    QProcess whole;
    whole.start(kCli, args);
    QVERIFY(whole.waitForFinished(300000));
    QCOMPARE(whole.exitCode(), 0);
    const qint64 durationMs = std::max<qint64>(clock.elapsed(), 50);
    const QByteArray fresh = readBytes(out);
    QVERIFY(fresh.size() > 1000 && fresh != old);
    QVERIFY(temporaries(out).isEmpty());

    int oldFiles = 0, newFiles = 0, lost = 0, leftovers = 0, duringWrite = 0;
    for (int k = 0; k <= points; ++k)
    {
      writeBytes(out, old);
      QProcess p;
      p.start(kCli, args);
      QVERIFY(p.waitForStarted());
      if (k < points)
        QThread::msleep(static_cast<unsigned long>(durationMs * k / points));
      else
      {
        // The last point: as soon as the temporary file exists (polled every 0.2 ms).
        QElapsedTimer wait;
        wait.start();
        while (temporaries(out).isEmpty() && p.state() == QProcess::Running &&
               wait.elapsed() < 10 * durationMs + 10000)
          QThread::usleep(200);
      }
      duringWrite += temporaries(out).isEmpty() ? 0 : 1;
      p.kill();
      QVERIFY(p.waitForFinished(30000));
      ++m_killPoints;
      const QByteArray now = readBytes(out);
      if (now == old)
        ++oldFiles;
      else if (now == fresh)
        ++newFiles;
      else
        ++lost;
      for (const QString& t : temporaries(out))
      {
        ++leftovers;
        QVERIFY(QFile::remove(QFileInfo(out).dir().filePath(t)));
      }
    }
    m_lost += lost;
    m_leftovers += leftovers;
    qInfo("%s: %d kill points over %lld ms, %d while the temporary file existed; file old %d, "
          "new %d, lost %d; temporary files left %d",
          what,
          points + 1,
          static_cast<long long>(durationMs),
          duringWrite,
          oldFiles,
          newFiles,
          lost,
          leftovers);
    QCOMPARE(lost, 0);
    QVERIFY(oldFiles >= 1); // killed before the write: the old file untouched
  }

private slots:
  void initTestCase() { QVERIFY(QFileInfo::exists(kCli)); }

  void killDuringATimeResponseExport()
  {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("run.csv"));
    killAcrossARun("simulate --out",
                   { QStringLiteral("simulate"),
                     kModels + QStringLiteral("/rk4-two-disk.rotor.json"),
                     QStringLiteral("--speed-rpm"),
                     QStringLiteral("1200"),
                     QStringLiteral("--duration"),
                     QStringLiteral("4"),
                     QStringLiteral("--rate"),
                     QStringLiteral("20000"),
                     QStringLiteral("--out"),
                     out },
                   out,
                   12);
  }

  void killDuringAShardWrite()
  {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("shard-1-of-2.json"));
    killAcrossARun("sweep --shard 1/2 --out",
                   { QStringLiteral("sweep"),
                     kModels + QStringLiteral("/rk4-thesis.rotor.json"),
                     QStringLiteral("--case"),
                     QStringLiteral("all"),
                     QStringLiteral("--measured"),
                     QStringLiteral("digest"),
                     QStringLiteral("--shard"),
                     QStringLiteral("1/2"),
                     QStringLiteral("--out"),
                     out },
                   out,
                   12);
  }

  void cleanupTestCase()
  {
    qInfo("CLI kill points tried: %d, files lost: %d, temporary files left by kills: %d",
          m_killPoints,
          m_lost,
          m_leftovers);
  }
};

QTEST_GUILESS_MAIN(CliKillTest)
#include "CliKillTest.moc"
