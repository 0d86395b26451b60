/// What a user sees in the report, in run names and in the model schematic and 3D view, driven
/// through the real main window the way the defects of issue 9 were found:
/// - the report's comparison named the active log (a log without keyphasor) and listed the
///   numbers of the log compared before; its orbit plot held the station chooser;
/// - two unbalance runs were both listed as "Unbalance ..." and read alike in the legends;
/// - the schematic's names were drawn over each other, the 3D view cut off the shaft ends.
/// The expected comparison numbers are computed here from the log the report names (its 1x
/// vectors against the live model, as the compare panel defines them); the expected
/// schematic layout is "no two names overlap".
///
/// With ROTORTWIN_SCREENSHOT_DIR set, screenshots of the window and the report's plots are saved
/// there for a person to look at.
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "TestSupport.h"

#include "views/BodeView.h"
#include "views/ShaftView.h"
#include "workbench/ComparePanel.h"
#include "workbench/LiveTuner.h"
#include "workbench/MainWindow.h"
#include "workbench/MeasurementSummary.h"
#include "workbench/ModelEditorPanel.h"
#include "workbench/ProjectDocument.h"
#include "workbench/RotorSchematicWidget.h"
#include "workbench/SimulationPanel.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QChart>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QLegend>
#include <QLegendMarker>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

using namespace rotortwin;
using namespace rotortwin::workbench;
using rotortwin::test::chooseByKeys;
using rotortwin::test::screenshot;
using rotortwin::test::waitLive;

namespace
{
/// How long the window may take to settle after an edit or import on a loaded machine.
constexpr int kLiveTimeoutMs = 300000;
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kSample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");
const QString kNoKeyphasorLog =
  QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cwru-bearing/12k_Drive_End_IR007_0_105.mat");

QString readText(const QString& path)
{
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

/// The report's "Model against measurement" section.
QString comparisonSection(const QString& html)
{
  const int a = html.indexOf(QStringLiteral("<h2>Model against measurement</h2>"));
  const int b = html.indexOf(QStringLiteral("<h2>"), a + 5);
  return a < 0 ? QString() : html.mid(a, b - a);
}

/// The table rows of a report section as cell texts.
QList<QStringList> tableRows(const QString& section)
{
  QList<QStringList> rows;
  static const QRegularExpression row(QStringLiteral("<tr>(.*?)</tr>"));
  static const QRegularExpression cell(QStringLiteral("<td>(.*?)</td>"));
  for (auto it = row.globalMatch(section); it.hasNext();)
  {
    QStringList cells;
    const QString r = it.next().captured(1);
    for (auto c = cell.globalMatch(r); c.hasNext();)
      cells << c.next().captured(1);
    if (!cells.isEmpty())
      rows << cells;
  }
  return rows;
}

bool inkOnBorder(const QImage& image)
{
  const QImage im = image.convertToFormat(QImage::Format_RGB32);
  auto ink = [&](int x, int y) { return qGray(im.pixel(x, y)) < 200; };
  for (int x = 0; x < im.width(); ++x)
    if (ink(x, 0) || ink(x, im.height() - 1))
      return true;
  for (int y = 0; y < im.height(); ++y)
    if (ink(0, y) || ink(im.width() - 1, y))
      return true;
  return false;
}

} // namespace

class ReportViewsGuiTest : public QObject
{
  Q_OBJECT

private:
  std::unique_ptr<MainWindow> m_window;
  /// The longest event-loop gap of each test function, logged (issue 9: none over 50 ms).
  test::StallProbe m_stall;
  QTemporaryDir m_dir;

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
  }

  void reportComparisonNamesTheLogItsNumbersComeFrom()
  {
    // The sample has a keyphasor: the compare panel fills. Then a log without one is imported
    // and becomes the active log; the report was written then.
    QVERIFY(m_window->importLogDirect(kSample, true));
    const QString sampleName = m_window->activeLogName();
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QTest::qWait(100);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QCOMPARE(m_window->comparePanel()->rows().size(), 6);
    QVERIFY(m_window->importLogDirect(kNoKeyphasorLog, true));
    const QString otherName = m_window->activeLogName();
    QVERIFY(otherName != sampleName);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QString error;
    const QString first = m_dir.filePath(QStringLiteral("first.html"));
    QVERIFY2(m_window->exportReport(first, &error), qPrintable(error));
    QString section = comparisonSection(readText(first));
    QVERIFY(!section.isEmpty());
    // No other log's numbers under this log's name: this log has nothing to compare.
    QVERIFY2(tableRows(section).isEmpty(), qPrintable(section));
    QVERIFY2(!section.contains(QStringLiteral("Log %1 at").arg(otherName)), qPrintable(section));

    // Back to the sample with the log chooser in the toolbar: name and numbers of the sample.
    auto* combo = m_window->findChild<QComboBox*>(QStringLiteral("logCombo"));
    QVERIFY(combo);
    QVERIFY(chooseByKeys(combo, sampleName));
    QCOMPARE(m_window->activeLogName(), sampleName);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    QTest::qWait(100);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    const QString second = m_dir.filePath(QStringLiteral("second.html"));
    QVERIFY2(m_window->exportReport(second, &error), qPrintable(error));
    section = comparisonSection(readText(second));
    const QRegularExpression named(QStringLiteral("Log (.*) at (\\d+) rpm"));
    const auto m = named.match(section);
    QVERIFY2(m.hasMatch(), qPrintable(section));
    const QString reportLog = m.captured(1).replace(QStringLiteral("&amp;"), QStringLiteral("&"));
    QCOMPARE(reportLog, sampleName);
    // The numbers of the named log: its measured 1x vectors against the live model at its
    // speed, computed here from that log (to the report's 4 significant digits).
    const LoadedLog* log = m_window->document()->findLog(reportLog);
    QVERIFY(log);
    const MeasurementSummary summary = summariseMeasurement(*log);
    QCOMPARE(m.captured(2).toDouble(), std::round(summary.speedRpm));
    const auto expected = compareProbes(summary, m_window->liveResult());
    const auto rows = tableRows(section);
    QCOMPARE(rows.size(), expected.size());
    for (int i = 0; i < rows.size(); ++i)
    {
      QCOMPARE(rows[i].at(0), expected[i].probe);
      QCOMPARE(rows[i].at(1), QString::number(expected[i].measuredM * 1e6, 'g', 4));
      QCOMPARE(rows[i].at(2), QString::number(expected[i].modelM * 1e6, 'g', 4));
    }

    // The plots are the charts alone, at the report's size (900 px wide at 2x), with nothing
    // cut at their edges; the orbit plot (second) has no station chooser above it.
    const QString files = m_dir.filePath(QStringLiteral("second_files"));
    for (int i = 0; i < 4; ++i)
    {
      const QImage plot(files + QStringLiteral("/plot%1.png").arg(i));
      QVERIFY2(!plot.isNull(), qPrintable(QString::number(i)));
      QCOMPARE(plot.width(), 1800);
      QVERIFY2(!inkOnBorder(plot), qPrintable(QString::number(i)));
      const QString dir = qEnvironmentVariable("ROTORTWIN_SCREENSHOT_DIR");
      if (!dir.isEmpty())
        plot.save(dir + QStringLiteral("/report-plot%1.png").arg(i));
    }
    QCOMPARE(QImage(files + QStringLiteral("/plot1.png")).height(), 2 * (300 + 160));
    const QString pdf =
      qEnvironmentVariable("ROTORTWIN_REPORT_PDF", m_dir.filePath(QStringLiteral("report.pdf")));
    QVERIFY2(m_window->exportReport(pdf, &error), qPrintable(error));
    QVERIFY(QFileInfo(pdf).size() > 5000);
  }

  void runsOfOneKindHaveDistinctNames()
  {
    // Two unbalance sweeps, the outboard bearing's kxx changed between them: each run's name
    // differs, says what differs, and the Bode legend lists no name twice.
    SimulationPanel* sim = m_window->simulationPanel();
    QComboBox* analysis = sim->analysisCombo();
    analysis->setFocus();
    QTest::keyClick(analysis, Qt::Key_Home);
    for (int i = 0;
         i < analysis->count() && analysis->currentData().toString() != QLatin1String("unbalance");
         ++i)
      QTest::keyClick(analysis, Qt::Key_Down);
    QCOMPARE(analysis->currentData().toString(), QStringLiteral("unbalance"));
    const int before = m_window->document()->project().runs.size();
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(m_window->document()->project().runs.size() == before + 1, 120000);
    auto rotor = m_window->document()->rotor();
    const double kxx = rotor.bearings[1].coefficients[0].kxxNPerM;
    rotor.bearings[1].coefficients[0].kxxNPerM = 2.0 * kxx;
    QVERIFY(m_window->document()->editRotor(rotor, QStringLiteral("kxx")).empty());
    QTRY_VERIFY_WITH_TIMEOUT(sim->runButton()->isEnabled(), 120000);
    QTest::mouseClick(sim->runButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(m_window->document()->project().runs.size() == before + 2, 120000);
    QVERIFY(waitLive(*m_window, kLiveTimeoutMs));
    const auto& runs = m_window->document()->project().runs;
    const QString a = runs[before].name;
    const QString b = runs[before + 1].name;
    qInfo("run names: \"%s\" and \"%s\"", qPrintable(a), qPrintable(b));
    QVERIFY(a != b);
    QVERIFY2(a.startsWith(QStringLiteral("Unbalance #")), qPrintable(a));
    const QString bearing = QString::fromStdString(rotor.bearings[1].name);
    QVERIFY2(b.contains(bearing + QStringLiteral(" kxx ")), qPrintable(b));
    QVERIFY2(b.contains(QString::number(2.0 * kxx, 'g', 4)), qPrintable(b));
    // The run list shows the same names.
    QCOMPARE(sim->runList()->item(before)->text(), a);
    QCOMPARE(sim->runList()->item(before + 1)->text(), b);
    // Legend of the Bode tab (as a user opens it): the curves of the two runs carry their
    // run's name, no label twice.
    m_window->viewTabs()->setCurrentIndex(MainWindow::BodeTab);
    auto legendLabels = [this]
    {
      QStringList out;
      for (QLegendMarker* marker : m_window->bodeView()->chart(0)->legend()->markers())
        out << marker->label();
      return out;
    };
    QTRY_VERIFY_WITH_TIMEOUT(!legendLabels().filter(a).isEmpty(), 30000);
    QTRY_VERIFY_WITH_TIMEOUT(!legendLabels().filter(b).isEmpty(), 30000);
    const QStringList labels = legendLabels();
    QCOMPARE(QSet<QString>(labels.begin(), labels.end()).size(), labels.size());
    screenshot(QStringLiteral("bode-two-unbalance-runs"), m_window.get());
  }

  void schematicNamesAndThe3dViewFitTheWindow()
  {
    // At the two window sizes of the issue: no two names in the schematic overlap (and some are
    // shown), and the 3D view after Reset view holds the whole rotor.
    for (const QSize size : { QSize(1600, 1000), QSize(1280, 800) })
    {
      m_window->resize(size);
      // Wait for the X server to apply the size (a fixed wait could look at the old layout).
      QTRY_VERIFY_WITH_TIMEOUT(m_window->width() <= size.width() &&
                                 m_window->height() <= size.height(),
                               test::kWindowWaitMs);
      QTest::qWait(200);
      RotorSchematicWidget* schematic = m_window->modelEditor()->schematic();
      QTRY_VERIFY_WITH_TIMEOUT(schematic->width() > 100, test::kWindowWaitMs);
      const auto labels = schematic->labels();
      const QString tag = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
      QVERIFY2(labels.size() >= 4, qPrintable(tag));
      for (std::size_t i = 0; i < labels.size(); ++i)
      {
        QVERIFY2(QRectF(schematic->rect()).contains(labels[i].rect), qPrintable(labels[i].text));
        for (std::size_t j = i + 1; j < labels.size(); ++j)
          QVERIFY2(!labels[i].rect.intersects(labels[j].rect),
                   qPrintable(labels[i].text + QStringLiteral(" over ") + labels[j].text));
      }
      screenshot(QStringLiteral("schematic-") + tag, schematic);

      // As found: the 3D tab clicked, the view as it first shows, then turned with a left drag
      // and Reset view clicked; both times the whole rotor is inside the view.
      test::clickTab(m_window->viewTabs(), MainWindow::ShaftTab);
      QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::ShaftTab));
      QTest::qWait(200);
      views::ShaftView* shaft = m_window->shaftView();
      auto checkBounds = [&](const char* when)
      {
        const QRectF b = shaft->projectedRotorBounds();
        QVERIFY2(b.left() >= 0.0 && b.right() <= 1.0 && b.top() >= 0.0 && b.bottom() <= 1.0,
                 qPrintable(QStringLiteral("%1, %2: x %3..%4, y %5..%6")
                              .arg(tag, QLatin1String(when))
                              .arg(b.left())
                              .arg(b.right())
                              .arg(b.top())
                              .arg(b.bottom())));
      };
      checkBounds("first shown");
      QWidget* gl = shaft->renderWidget();
      const QPoint centre(gl->width() / 2, gl->height() / 2);
      QTest::mousePress(gl, Qt::LeftButton, {}, centre);
      for (int i = 1; i <= 8; ++i)
      {
        QTest::mouseMove(gl, centre + QPoint(20 * i, 8 * i));
        QTest::qWait(20);
      }
      QTest::mouseRelease(gl, Qt::LeftButton, {}, centre + QPoint(160, 64));
      QToolButton* reset = nullptr;
      for (QToolButton* b : shaft->findChildren<QToolButton*>())
        if (b->text() == QStringLiteral("Reset view"))
          reset = b;
      QVERIFY(reset);
      QTest::mouseClick(reset, Qt::LeftButton);
      QCoreApplication::processEvents();
      checkBounds("after a drag and Reset view");
      screenshot(QStringLiteral("window-3d-") + tag, m_window.get());
      screenshot(QStringLiteral("shaft-3d-") + tag, shaft);
    }
  }

  void cleanupTestCase()
  {
    if (m_window)
    {
      m_window->liveTuner()->waitIdle();
      m_window->document()->markSaved();
      m_window.reset();
    }
    ProjectDocument::discardRecovery();
  }
};

QTEST_MAIN(ReportViewsGuiTest)
#include "ReportViewsGuiTest.moc"
