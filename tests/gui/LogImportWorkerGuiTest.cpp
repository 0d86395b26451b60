/// Issue 9: reading a rig log no longer holds the GUI thread. A large CSV written here (6
/// channels x 3 000 000 rows, about 140 MB) is read through the Import panel as a user does
/// (path typed, Return); while the worker reads it the event loop keeps turning (the stall probe
/// logs the longest gap, never asserted as a time), the panel shows its progress bar moving, and
/// Cancel stops the read: no log is added, the table stays empty, Import stays disabled. A small
/// file read after it (while the big one is still being read, so one replaces the other) is
/// previewed and imported to completion with the values written. The main window's direct import
/// (command line, drops of the first-minute sample) shows progress and Cancel in the status bar;
/// cancelled there, it adds nothing either.
#include "GuiTestSupport.h"
#include "StallProbe.h"

#include "workbench/ImportPanel.h"
#include "workbench/MainWindow.h"
#include "workbench/WorkbenchApplication.h"
#include "workbench/WorkerPool.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThreadPool>
#include <QTimer>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string>

using namespace rotortwin;
using namespace rotortwin::workbench;
using rotortwin::test::dockOf;

namespace
{

/// Sample rate of the written logs [Hz]; the time column steps by its inverse.
constexpr double kRateHz = 10000.0;

/// Value of channel `c` at row `i`: an integer pattern in -1000..999 written with 3 decimals
/// (exact in text), so the small file's imported samples can be compared with what was written.
double patternValue(long long i, int c)
{
  return static_cast<double>((i * (c + 3) + 7 * c) % 2000 - 1000) / 1000.0;
}

/// Writes "t [s],c1..c6" and `rows` rows with a plain buffered loop (to_chars, fwrite).
bool writeCsv(const QString& path, long long rows)
{
  std::FILE* f = std::fopen(path.toLocal8Bit().constData(), "wb");
  if (!f)
    return false;
  std::string buffer = "t [s],c1 [V],c2 [V],c3 [V],c4 [V],c5 [V],c6 [V]\n";
  char field[64];
  for (long long i = 0; i < rows; ++i)
  {
    auto r = std::to_chars(field, field + sizeof field, i / kRateHz, std::chars_format::fixed, 6);
    buffer.append(field, r.ptr);
    for (int c = 0; c < 6; ++c)
    {
      buffer.push_back(',');
      r =
        std::to_chars(field, field + sizeof field, patternValue(i, c), std::chars_format::fixed, 3);
      buffer.append(field, r.ptr);
    }
    buffer.push_back('\n');
    if (buffer.size() > (1u << 22))
    {
      std::fwrite(buffer.data(), 1, buffer.size(), f);
      buffer.clear();
    }
  }
  std::fwrite(buffer.data(), 1, buffer.size(), f);
  return std::fclose(f) == 0;
}

} // namespace

class LogImportWorkerGuiTest : public QObject
{
  Q_OBJECT

  std::unique_ptr<MainWindow> m_window;
  QTemporaryDir m_dir;
  QString m_big;
  QString m_small;
  QString m_smallDirect;
  rotortwin::test::StallProbe m_stall{ 5 };

  static constexpr long long kBigRows = 3000000;
  static constexpr long long kSmallRows = 2000;

  /// Types a path into the panel's file field and presses Return (does not wait).
  static void typePath(ImportPanel* panel, const QString& path) { test::typePath(panel, path); }

private Q_SLOTS:
  void initTestCase()
  {
    QVERIFY(m_dir.isValid());
    m_big = m_dir.filePath(QStringLiteral("big-run.csv"));
    m_small = m_dir.filePath(QStringLiteral("small-run.csv"));
    QElapsedTimer written;
    written.start();
    QVERIFY(writeCsv(m_big, kBigRows));
    QVERIFY(writeCsv(m_small, kSmallRows));
    m_smallDirect = m_dir.filePath(QStringLiteral("small-direct.csv"));
    QVERIFY(writeCsv(m_smallDirect, kSmallRows));
    qInfo("wrote %lld MB in %.1f s",
          static_cast<long long>(QFileInfo(m_big).size() >> 20),
          written.nsecsElapsed() * 1e-9);
    QVERIFY(QFileInfo(m_big).size() > 100ll << 20);

    QStandardPaths::setTestModeEnabled(true);
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    ProjectDocument::discardRecovery();
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1600, 1000);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get(), test::kWindowWaitMs));
  }

  void init() { m_stall.start(); }
  void cleanup() { m_stall.stop(QString::fromLatin1(QTest::currentTestFunction())); }

  void largeCsvReadsOffTheGuiThreadAndCancelAddsNothing()
  {
    ImportPanel* panel = m_window->importPanel();
    dockOf(*m_window, panel)->raise();
    const std::size_t logsBefore = m_window->document()->logs().size();
    typePath(panel, m_big);
    m_stall.stop(QStringLiteral("typing the big file's path"));
    m_stall.start();
    QVERIFY(panel->isBusy());
    QVERIFY(panel->progressBar()->isVisible());
    QVERIFY(panel->cancelButton()->isVisible());
    QVERIFY(!panel->importButton()->isEnabled());
    // The bar moves while the file is read (the reader reports bytes read).
    QTRY_VERIFY_WITH_TIMEOUT(panel->progressBar()->value() > 0, 60000);
    const int firstValue = panel->progressBar()->value();
    QTRY_VERIFY_WITH_TIMEOUT(panel->progressBar()->value() > firstValue || !panel->isBusy(), 60000);
    QVERIFY2(panel->isBusy(), "the read ended before it could be cancelled; make the file larger");
    qInfo("progress before Cancel: %.1f %%", panel->progressBar()->value() / 10.0);
    m_stall.stop(QStringLiteral("reading the big file"));
    m_stall.start();
    QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
    QVERIFY(!panel->isBusy());
    QVERIFY(!panel->progressBar()->isVisible());
    QVERIFY2(panel->errorText().contains(QStringLiteral("cancelled")),
             qPrintable(panel->errorText()));
    QVERIFY(panel->errorText().contains(QStringLiteral("big-run.csv")));
    // The worker stops at its next progress check; its result must never arrive.
    QElapsedTimer stopping;
    stopping.start();
    QTRY_VERIFY_WITH_TIMEOUT(workerPool()->activeThreadCount() == 0, 60000);
    qInfo("worker idle %.0f ms after Cancel", stopping.nsecsElapsed() * 1e-6);
    QTest::qWait(200);
    QCOMPARE(m_window->document()->logs().size(), logsBefore);
    QCOMPARE(panel->channelTable()->rowCount(), 0);
    QVERIFY(!panel->importButton()->isEnabled());
  }

  void smallFileReplacesABigReadAndImports()
  {
    ImportPanel* panel = m_window->importPanel();
    const std::size_t logsBefore = m_window->document()->logs().size();
    typePath(panel, m_big);
    QTRY_VERIFY_WITH_TIMEOUT(panel->progressBar()->value() > 0, 60000);
    // A second file while the first is read: the panel takes the new one at once.
    typePath(panel, m_small);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 60000);
    QVERIFY2(panel->errorText().isEmpty(), qPrintable(panel->errorText()));
    QCOMPARE(panel->pathEdit()->text(), m_small);
    QCOMPARE(panel->channelTable()->rowCount(), 6);
    QCOMPARE(panel->channelTable()->item(0, ImportPanel::ColSamples)->text(),
             QString::number(kSmallRows));
    QVERIFY(panel->importButton()->isEnabled());
    QTest::mouseClick(panel->importButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 60000);
    QVERIFY2(panel->errorText().isEmpty(), qPrintable(panel->errorText()));
    QCOMPARE(m_window->document()->logs().size(), logsBefore + 1);
    QCOMPARE(m_window->activeLogName(), QStringLiteral("small-run.csv"));
    const auto& log = *m_window->document()->logs().back().log;
    QCOMPARE(log.channels.size(), std::size_t(6));
    // The rate from the time column (0.0001 s steps, 6 decimals) and the written values
    // (3 decimals, exact in text): parsing gives the nearest double, compared to 1e-12.
    QVERIFY(std::abs(log.channels[0].sampleRateHz - kRateHz) < 1e-6 * kRateHz);
    for (int c = 0; c < 6; ++c)
      for (long long i : { 0ll, 1ll, 977ll, kSmallRows - 1 })
        QVERIFY(std::abs(log.channels[c].samples[i] - patternValue(i, c)) < 1e-12);
    // The superseded big read never lands.
    QTRY_VERIFY_WITH_TIMEOUT(workerPool()->activeThreadCount() == 0, 60000);
    QTest::qWait(200);
    QCOMPARE(m_window->document()->logs().size(), logsBefore + 1);
  }

  void directImportShowsProgressInTheStatusBarAndCancels()
  {
    const std::size_t logsBefore = m_window->document()->logs().size();
    bool clicked = false;
    // What the timer saw, for the message when it never clicked.
    int polls = 0, rowsSeen = 0, visibleSeen = 0, mostProgress = -1;
    // importLogDirect waits in a local event loop; the Cancel button in the status bar is
    // clicked from a timer once the read is under way.
    QTimer poll;
    poll.setInterval(20);
    connect(&poll,
            &QTimer::timeout,
            this,
            [&]
            {
              ++polls;
              auto* cancel =
                m_window->statusBar()->findChild<QPushButton*>(QStringLiteral("cancelLogRead"));
              auto* bar = cancel ? cancel->parentWidget()->findChild<QProgressBar*>() : nullptr;
              rowsSeen += bar ? 1 : 0;
              visibleSeen += cancel && cancel->isVisible() ? 1 : 0;
              mostProgress = std::max(mostProgress, bar ? bar->value() : -1);
              if (!clicked && bar && bar->value() > 0 && cancel->isVisible())
              {
                clicked = true;
                QTest::mouseClick(cancel, Qt::LeftButton);
              }
            });
    poll.start();
    m_stall.start();
    QElapsedTimer importing;
    importing.start();
    const bool added = m_window->importLogDirect(m_big, true);
    const qint64 importMs = importing.elapsed();
    m_stall.stop(QStringLiteral("direct import of the big file until Cancel"));
    m_stall.start();
    poll.stop();
    QVERIFY2(clicked,
             qPrintable(QStringLiteral("never clicked: the import returned %1 after %2 ms (status "
                                       "'%3'); %4 polls, the progress row seen %5 times, Cancel "
                                       "visible %6 times, most progress %7 per mille")
                          .arg(added ? QStringLiteral("true") : QStringLiteral("false"))
                          .arg(importMs)
                          .arg(m_window->statusBar()->currentMessage())
                          .arg(polls)
                          .arg(rowsSeen)
                          .arg(visibleSeen)
                          .arg(mostProgress)));
    QVERIFY(!added);
    QCOMPARE(m_window->document()->logs().size(), logsBefore);
    QVERIFY(!m_window->statusBar()->findChild<QPushButton*>(QStringLiteral("cancelLogRead")));
    QTRY_VERIFY_WITH_TIMEOUT(workerPool()->activeThreadCount() == 0, 60000);
    QCOMPARE(m_window->document()->logs().size(), logsBefore);
    // The small file to completion through the same path.
    m_stall.stop(QStringLiteral("after the direct import's Cancel"));
    m_stall.start();
    QVERIFY(m_window->importLogDirect(m_smallDirect, true));
    QCOMPARE(m_window->document()->logs().size(), logsBefore + 1);
    QCOMPARE(m_window->activeLogName(), QStringLiteral("small-direct.csv"));
    QCOMPARE(m_window->document()->logs().back().log->channels.size(), std::size_t(6));
  }

  void cleanupTestCase() { m_window.reset(); }
};

QTEST_MAIN(LogImportWorkerGuiTest)
#include "LogImportWorkerGuiTest.moc"
