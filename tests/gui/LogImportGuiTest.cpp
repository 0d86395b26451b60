/// Importing logs as a user does, through the real main window under Xvfb: a cut .mat file is
/// refused in the Import panel with the file and what is missing named in the user's words
/// (no option or class names of the code) and no log is added; a log whose sample rate is not
/// stored asks for it in the panel's field; the LabVIEW spectrum file shows in the Spectrum
/// view with its peaks, and the Time traces view says that it has no time series. With
/// ROTORTWIN_SCREENSHOT_DIR set, screenshots of the panel and both views are saved there.
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "TestSupport.h"

#include "io/RigLogError.h"
#include "io/RigLogReader.h"
#include "views/SpectrumView.h"
#include "views/TimeTraceView.h"
#include "workbench/ImportPanel.h"
#include "workbench/LogLoader.h"
#include "workbench/MainWindow.h"
#include "workbench/WorkbenchApplication.h"

#include <QAbstractAxis>
#include <QChart>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPushButton>
#include <QStandardPaths>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace rotortwin;
using namespace rotortwin::workbench;
using rotortwin::test::dockOf;
using rotortwin::test::screenshot;

namespace
{
const QString kCwru =
  QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cwru-bearing/12k_Drive_End_IR007_0_105.mat");
const QString kLvm =
  QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cantilever-impulse-fft/FFT_data.lvm");

/// Names of the code that must never reach a GUI message.
const char* const kCodeNames[] = { "ReadOptions", "sampleRateHz", "skipUnsupported",
                                   "--rate",      "CLI",          "RigLogError",
                                   "::",          "matio" };

/// The frequency [Hz] of the largest value of the LVM file's data rows, read here with plain
/// stream parsing (not the io reader): rows after the second ***End_of_Header*** and the
/// column title line, "frequency<TAB>level".
double largestLineOfLvm(const std::string& path, double& levelDb, std::size_t& lines)
{
  std::ifstream in(path);
  std::string line;
  int headers = 0;
  while (headers < 2 && std::getline(in, line))
    if (line.rfind("***End_of_Header***", 0) == 0)
      ++headers;
  std::getline(in, line); // column titles
  double bestF = 0.0;
  levelDb = -1e300;
  lines = 0;
  while (std::getline(in, line))
  {
    std::istringstream row(line);
    double f = 0.0, v = 0.0;
    if (!(row >> f >> v))
      continue;
    ++lines;
    if (v > levelDb)
    {
      levelDb = v;
      bestF = f;
    }
  }
  return bestF;
}
} // namespace

class LogImportGuiTest : public QObject
{
  Q_OBJECT

private:
  std::unique_ptr<MainWindow> m_window;
  /// The longest event-loop gap of each test function, logged (issue 9: none over 50 ms).
  test::StallProbe m_stall;
  QTemporaryDir m_dir;

  /// Types a path into the Import panel's file field and presses Return, as a user does, and
  /// waits until the panel has read the file on its worker.
  void typePath(ImportPanel* panel, const QString& path)
  {
    // CI twice read an empty error text because the panel was not visible (its label counts
    // only when shown); the state of its dock then goes into the log and the dock is brought
    // to the front as a user would, so the test checks what it is about.
    QDockWidget* dock = dockOf(*m_window, panel);
    if (!panel->isVisible())
      qWarning("before typing %s the Import panel was not visible: %s",
               qPrintable(QFileInfo(path).fileName()),
               qPrintable(test::dockState(*m_window, dock)));
    const QString shown = test::showDock(*m_window, dock);
    QVERIFY2(shown.isEmpty(), qPrintable(shown));
    test::typePath(panel, path);
    QVERIFY(test::waitImportIdle(panel, 60000));
    // What the panel shows after the preview, for a failure that cannot be reproduced here
    // (CI once saw an empty error text after every typed path but the first file's).
    QString label = QStringLiteral("(no error label)");
    bool labelVisible = false;
    for (const QLabel* l : panel->findChildren<QLabel*>())
      if (l->styleSheet().contains(QLatin1String("#b00020")))
      {
        label = l->text();
        labelVisible = l->isVisible();
      }
    const auto* rate = panel->findChild<QDoubleSpinBox*>();
    qInfo("typed %s: path field \"%s\", busy %d, panel visible %d, window active %d, rate %g, "
          "rows %d, error label visible %d: \"%s\"",
          qPrintable(QFileInfo(path).fileName()),
          qPrintable(panel->pathEdit()->text()),
          int(panel->isBusy()),
          int(panel->isVisible()),
          int(m_window->isActiveWindow()),
          rate ? rate->value() : -1.0,
          panel->channelTable()->rowCount(),
          int(labelVisible),
          qPrintable(label.left(160)));
  }

  /// Types a rate into the panel's sample-rate field and presses Return.
  void typeRate(ImportPanel* panel, double rateHz)
  {
    auto* rate = panel->findChild<QDoubleSpinBox*>();
    QVERIFY(rate);
    rate->setFocus();
    rate->selectAll();
    QTest::keyClicks(rate, rate->locale().toString(rateHz, 'f', rate->decimals()));
    QTest::keyClick(rate, Qt::Key_Return);
    QCOMPARE(rate->value(), rateHz);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 60000);
  }

  /// Clicks a view tab with the mouse.
  void clickTab(int index) { test::clickTab(m_window->viewTabs(), index); }

  static void verifyNoCodeNames(const QString& text)
  {
    for (const char* name : kCodeNames)
      QVERIFY2(!text.contains(QLatin1String(name)),
               qPrintable(QStringLiteral("\"%1\" in: %2").arg(name, text)));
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

  // Issue 9: the CWRU 12 kHz file cut at 1 000 000 bytes (`head -c 1000000`) under another
  // name, so no known-dataset rule gives its rate. Before: first a message with code names,
  // then with 12000 Hz typed in, 121265 samples per channel where the fan-end channel has 3701
  // (matio filled the rest). Now: refused before and after the rate is given, naming the file,
  // the variable and 3701 of its 121265 values; no log is added and Import stays disabled.
  void cutMatIsRefusedAndNothingIsAdded()
  {
    ImportPanel* panel = m_window->importPanel();
    QVERIFY2(test::showDock(*m_window, dockOf(*m_window, panel)).isEmpty(),
             qPrintable(test::dockState(*m_window, dockOf(*m_window, panel))));
    const QString cut = m_dir.filePath(QStringLiteral("IR007_copy.mat"));
    std::filesystem::copy_file(kCwru.toStdString(), cut.toStdString());
    std::filesystem::resize_file(cut.toStdString(), 1000000);
    const std::size_t logsBefore = m_window->document()->logs().size();

    typePath(panel, cut);
    for (int attempt = 0; attempt < 2; ++attempt)
    {
      const QString error = panel->errorText();
      QVERIFY2(error.contains(cut), qPrintable(error));
      QVERIFY2(error.contains(QStringLiteral("X105_FE_time")), qPrintable(error));
      QVERIFY2(error.contains(QStringLiteral("3701 of its 121265")), qPrintable(error));
      QVERIFY2(error.contains(QStringLiteral("cut short")), qPrintable(error));
      verifyNoCodeNames(error);
      QVERIFY(!panel->importButton()->isEnabled());
      QCOMPARE(panel->channelTable()->rowCount(), 0);
      QCOMPARE(m_window->document()->logs().size(), logsBefore);
      if (attempt == 0)
        typeRate(panel, 12000.0); // the rate does not make the cut file whole
    }
    QTest::mouseClick(panel->importButton(), Qt::LeftButton); // disabled: nothing happens
    QCOMPARE(m_window->document()->logs().size(), logsBefore);
    screenshot(QStringLiteral("import-cut-mat-refused"), panel);
    typeRate(panel, 0.0);
  }

  // The whole file under a name no known-dataset rule covers: the panel asks for the rate in
  // its own field (no option name), and once it is typed in, the file previews with 121265
  // samples per channel (the count the file's header states for each variable).
  void missingRateIsAskedForInThePanel()
  {
    ImportPanel* panel = m_window->importPanel();
    const QString copy = m_dir.filePath(QStringLiteral("run3.mat"));
    std::filesystem::copy_file(kCwru.toStdString(), copy.toStdString());
    typePath(panel, copy);
    const QString error = panel->errorText();
    QVERIFY2(error.contains(copy), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("sample rate is not stored")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("Sample rate field")), qPrintable(error));
    verifyNoCodeNames(error);
    typeRate(panel, 12000.0);
    QVERIFY2(panel->errorText().isEmpty(), qPrintable(panel->errorText()));
    QCOMPARE(panel->channelTable()->rowCount(), 3);
    for (int row = 0; row < 3; ++row)
      QCOMPARE(panel->channelTable()->item(row, ImportPanel::ColSamples)->text(),
               QStringLiteral("121265"));
    typeRate(panel, 0.0);
  }

  // The LabVIEW FFT export of the cantilever hammer test (150000 lines, dB re 1 g rms, no time
  // series). Expected: one curve of all its lines in the Spectrum view on a dB axis, the
  // largest peak label at the frequency and level of the file's largest value, found here by
  // reading the file's own numbers (229.97 Hz, -52.9 dB). That line is the fourth bending mode:
  // an Euler-Bernoulli cantilever has f4 / f1 = (10.99554 / 1.87510)^2 = 34.386 (Blevins,
  // Formulas for Natural Frequency and Mode Shape, table 8-1), and the source states
  // f1 = 6.62 Hz, so f4 = 227.6 Hz; tolerance 2 % for the real beam (tip mass of the
  // accelerometer, clamp). The Time traces view says that the log holds no time series.
  void lvmSpectrumShowsInTheSpectrumView()
  {
    double largestDb = 0.0;
    std::size_t lines = 0;
    const double peakHz = largestLineOfLvm(kLvm.toStdString(), largestDb, lines);
    QCOMPARE(lines, std::size_t(150000)); // the file's Samples field
    RT_COMPARE_REL(peakHz, 6.62 * std::pow(10.99554 / 1.87510, 2), 0.02);

    ImportPanel* panel = m_window->importPanel();
    QVERIFY2(test::showDock(*m_window, dockOf(*m_window, panel)).isEmpty(),
             qPrintable(test::dockState(*m_window, dockOf(*m_window, panel))));
    typePath(panel, kLvm);
    QVERIFY2(panel->errorText().isEmpty(), qPrintable(panel->errorText()));
    QVERIFY(panel->importButton()->isEnabled());
    QTest::mouseClick(panel->importButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 60000);
    QCOMPARE(m_window->activeLogName(), QStringLiteral("FFT_data.lvm"));

    auto* spectrum =
      qobject_cast<views::SpectrumView*>(m_window->chartView(MainWindow::SpectrumTab));
    QVERIFY(spectrum);
    QCOMPARE(spectrum->data().curves.size(), std::size_t(1));
    QVERIFY(spectrum->data().decibel);
    QCOMPARE(spectrum->data().unit, QStringLiteral("g"));
    QCOMPARE(spectrum->data().curves.front().amplitude.size(), lines);
    QVERIFY(spectrum->curveSeries(0)->count() > 0);
    QCOMPARE(spectrum->chart()->axes(Qt::Vertical).front()->titleText(),
             QStringLiteral("Level [dB re 1 g]"));
    const QStringList peaks = spectrum->peakLabels();
    QVERIFY(!peaks.isEmpty());
    // Labels read "F Hz: L dB", F to 0.01 Hz, largest first.
    const QString expected =
      QStringLiteral("%1 Hz: %2 dB").arg(peakHz, 0, 'f', 2).arg(largestDb, 0, 'g', 3);
    QCOMPARE(peaks.front(), expected);

    auto* trace = qobject_cast<views::TimeTraceView*>(m_window->chartView(MainWindow::TimeTab));
    QVERIFY(trace);
    QVERIFY(trace->data().channels.empty());
    QVERIFY2(trace->emptyNoteShown().contains(QStringLiteral("no time series")),
             qPrintable(trace->emptyNoteShown()));
    QVERIFY(trace->emptyNoteShown().contains(QStringLiteral("Spectrum view")));

    clickTab(MainWindow::TimeTab);
    QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::TimeTab));
    screenshot(QStringLiteral("time-traces-spectrum-log"), m_window->viewTabs());
    clickTab(MainWindow::SpectrumTab);
    QCOMPARE(m_window->viewTabs()->currentIndex(), int(MainWindow::SpectrumTab));
    screenshot(QStringLiteral("spectrum-lvm"), m_window->viewTabs());
  }

  // The RK 4 campaign's run-up table (rpm, amp_1x, phase_1x_deg per row) and its feature table
  // (4 probes' 1X per acquisition), as shipped beside the fitted model, given as a log. Before:
  // "the file has no time column and states no sample rate ... enter its sample rate", which
  // has no answer for a table of vectors. Now, in the Import panel and for a file named on the
  // command line (the same text), the user reads that it is a table of measured 1X vectors,
  // which layout reads it, and where it is used (the model's measurements, Balancing); no
  // sample rate is asked for and nothing is added. A CSV of two plain columns without a time
  // column is still asked for its rate (the vector rule must not swallow real logs).
  void vectorTableIsNamedAsOneNotAskedForARate()
  {
    ImportPanel* panel = m_window->importPanel();
    QVERIFY2(test::showDock(*m_window, dockOf(*m_window, panel)).isEmpty(),
             qPrintable(test::dockState(*m_window, dockOf(*m_window, panel))));
    const std::size_t logsBefore = m_window->document()->logs().size();
    const struct
    {
      QString file;
      QString layout;
    } tables[] = {
      { QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-unbalance-campaign/runup_bode.csv"),
        QStringLiteral("rk4-campaign-runup") },
      { QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-unbalance-campaign/features-train.csv"),
        QStringLiteral("rk4-campaign-features") },
    };
    for (const auto& table : tables)
    {
      typePath(panel, table.file);
      QString error = panel->errorText();
      const auto checkText = [&](const QString& text)
      {
        QVERIFY2(text.contains(QFileInfo(table.file).fileName()), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("table of measured 1X vectors")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("\"") + table.layout + QStringLiteral("\"")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("\"measurements\"")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("rk4-two-disk-fitted.rotor.json")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("no time column")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("Sample rate field")), qPrintable(text));
        verifyNoCodeNames(text);
      };
      checkText(error);
      QVERIFY(!panel->importButton()->isEnabled());
      QCOMPARE(m_window->document()->logs().size(), logsBefore);
      // A file named on the command line is read without the panel; its error gets this text.
      try
      {
        readRawLog(table.file, 0.0);
        QFAIL("a vector table read as a log");
      }
      catch (const io::RigLogError& e)
      {
        checkText(logErrorText(e, LogErrorPlace::Elsewhere));
      }
    }
    const QString plain = m_dir.filePath(QStringLiteral("two-columns.csv"));
    {
      std::ofstream out(plain.toStdString());
      out << "x1,y1\n0.1,0.2\n0.3,0.4\n";
    }
    typePath(panel, plain);
    QVERIFY2(panel->errorText().contains(QStringLiteral("Sample rate field")),
             qPrintable(panel->errorText()));
    QVERIFY(!vectorTableLayoutOf(plain));
  }

  void cleanupTestCase() { m_window.reset(); }
};

int main(int argc, char** argv)
{
  rotortwin::workbench::prepareApplication();
  QApplication app(argc, argv);
  LogImportGuiTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "LogImportGuiTest.moc"
