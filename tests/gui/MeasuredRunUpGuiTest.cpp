/// The first minute on real data (issue 11, item 4): the real main window opens the shipped
/// fitted model models/rk4-two-disk-fitted.rotor.json, which names the RK 4 campaign's measured
/// run-up and its base-state dwell vectors (its `measurements` field, copies of the campaign's
/// files in models/rk4-unbalance-campaign/). The Bode view then shows the measured run-up with
/// the fitted twin over it, the orbit view the measured 1X orbits at both probe planes, and a
/// stiffness slider dragged with the mouse moves the twin while the measurement stays.
///
/// Expected numbers come from the campaign (M. Nouioua, KFUPM, MIT; README of
/// tests/data/real/rk4-unbalance-campaign), none written here:
///  - raw per-revolution 1X peak 20.56 um at 1665 rpm (README): the measured Bode curve must
///    carry it (tolerance 0.01 um, the README's last digit; 1 rpm);
///  - first critical 1648 rpm (README, 15-point moving average): the fitted twin's X1 with its
///    runout peaks within 1.5 % of it on the workbench's 10 rpm grid (the fit reaches 0.5 %,
///    RunUpFitTest; plus the grid's spacing, 0.6 %);
///  - the author's orbit descriptors of the balanced base state (features-train.csv, columns
///    plane1_smajor, plane1_sminor, plane2_*: |F| +- |B| of the 1X pair, mil, per acquisition):
///    the drawn ellipses' semi-axes within 2 % of the mean over the three acquisitions at each
///    dwell speed (the ellipse is drawn from the vector mean; the three acquisitions differ by
///    less than 1 %).
/// A model whose table is missing is opened too: nothing measured is shown and the status bar
/// names the file. With ROTORTWIN_SCREENSHOT_DIR set, screenshots of the Bode, polar and orbit
/// views are saved there.
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "views/BodeView.h"
#include "views/OrbitView.h"
#include "workbench/LiveTuner.h"
#include "workbench/LogScaleSlider.h"
#include "workbench/MainWindow.h"
#include "workbench/ModelEditorPanel.h"
#include "workbench/WorkbenchApplication.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLineSeries>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTabWidget>
#include <QTemporaryDir>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace rotortwin;
using namespace rotortwin::workbench;

namespace
{
const QString kFitted = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-two-disk-fitted.rotor.json");
constexpr double kMilInUm = 25.4;

bool waitSettled(MainWindow& w, int timeoutMs = 120000)
{
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < timeoutMs)
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (!w.attachedMeasurementsPending() && !w.measuredViewsPending() && !w.liveTuner()->isBusy() &&
        (!w.liveResult().speedsRpm.empty() || !w.liveResult().error.empty()))
      return true;
  }
  return false;
}

int curveIndex(const views::VectorResponseData& d, const QString& name)
{
  for (std::size_t i = 0; i < d.curves.size(); ++i)
    if (d.curves[i].name == name)
      return static_cast<int>(i);
  return -1;
}

QList<QPointF> amplitudePoints(MainWindow& w, const QString& name)
{
  views::BodeView* bode = w.bodeView();
  const int i = curveIndex(bode->data(), name);
  return i < 0 ? QList<QPointF>{} : bode->amplitudeSeries(i)->points();
}

/// The author's semi-axes (mil) of the base state per plane and dwell speed id, averaged over
/// the acquisitions, read from the campaign's features table with a plain CSV split.
std::map<std::pair<int, std::string>, std::pair<double, double>> authorsBaseEllipses()
{
  std::ifstream in(ROTORTWIN_TEST_DATA_DIR "/real/rk4-unbalance-campaign/features-train.csv");
  std::string line;
  std::getline(in, line);
  auto split = [](const std::string& s)
  {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string f;
    while (std::getline(ss, f, ','))
      out.push_back(f);
    return out;
  };
  const auto header = split(line);
  auto col = [&](const std::string& name)
  {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::map<std::pair<int, std::string>, std::pair<double, double>> sum;
  std::map<std::pair<int, std::string>, int> count;
  while (std::getline(in, line))
  {
    const auto f = split(line);
    if (f.size() < header.size() || f[col("condition_id")] != "BASE")
      continue;
    for (int plane : { 1, 2 })
    {
      const std::string p = "plane" + std::to_string(plane);
      const auto key = std::pair{ plane, f[col("speed_id")] };
      sum[key].first += std::stod(f[col(p + "_smajor")]);
      sum[key].second += std::stod(f[col(p + "_sminor")]);
      ++count[key];
    }
  }
  for (auto& [key, v] : sum)
  {
    v.first /= count[key];
    v.second /= count[key];
  }
  return sum;
}
} // namespace

class MeasuredRunUpGuiTest : public QObject
{
  Q_OBJECT

private:
  std::unique_ptr<MainWindow> m_window;
  rotortwin::test::StallProbe m_stall;

  void screenshot(const QString& name) { rotortwin::test::screenshot(name, m_window.get()); }
  QDockWidget* dockOf(QWidget* panel) { return rotortwin::test::dockOf(*m_window, panel); }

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

  void opensTheFittedModelWithItsMeasuredRunUp()
  {
    QVERIFY(m_window->openModel(kFitted, true));
    m_window->viewTabs()->setCurrentIndex(MainWindow::BodeTab);
    QVERIFY(waitSettled(*m_window));
    const AttachedMeasurementData& m = m_window->attachedMeasurements();
    QVERIFY2(m.problems.isEmpty(), qPrintable(m.problems.join(QStringLiteral("; "))));
    QCOMPARE(m.runUps.size(), std::size_t(1));
    QCOMPARE(m.runUps[0].probe, QStringLiteral("X1"));
    QVERIFY(m.runUps[0].runoutM.has_value());

    const QString measured = QStringLiteral("X1 measured (runup_bode.csv)");
    const QString twin = QStringLiteral("X1 model + runout (live)");
    const QList<QPointF> meas = amplitudePoints(*m_window, measured);
    const QList<QPointF> model = amplitudePoints(*m_window, twin);
    QVERIFY2(meas.size() > 500, qPrintable(QString::number(meas.size())));
    QVERIFY2(model.size() > 100, qPrintable(QString::number(model.size())));
    QVERIFY(!amplitudePoints(*m_window, QStringLiteral("X1 model (live)")).isEmpty());

    // The measured curve is the campaign's: its raw per-revolution peak (README) is on it.
    QPointF peak(0, 0);
    for (const QPointF& p : meas)
      if (p.x() < 2600 && p.y() > peak.y())
        peak = p;
    qInfo("measured peak %.2f um at %.1f rpm (README: 20.56 um at 1665 rpm)", peak.y(), peak.x());
    QVERIFY2(std::abs(peak.y() - 20.56) < 0.01, qPrintable(QString::number(peak.y())));
    QVERIFY2(std::abs(peak.x() - 1665) < 1.0, qPrintable(QString::number(peak.x())));
    // The measured run-up spans 1037..5006 rpm and so does the twin's curve.
    QVERIFY(model.front().x() <= 1040 && model.back().x() >= 5000);

    // The fitted twin's first critical over the measurement.
    QPointF top(0, 0);
    for (const QPointF& p : model)
      if (p.x() > 1400 && p.x() < 1900 && p.y() > top.y())
        top = p;
    qInfo("twin X1 + runout peak %.2f um at %.1f rpm (measured first critical 1648 rpm)",
          top.y(),
          top.x());
    QVERIFY2(std::abs(top.x() - 1648) < 0.015 * 1648, qPrintable(QString::number(top.x())));
    screenshot(QStringLiteral("measured-runup-bode"));

    m_window->viewTabs()->setCurrentIndex(MainWindow::PolarTab);
    screenshot(QStringLiteral("measured-runup-polar"));
  }

  void orbitsAtBothPlanesAreTheAuthorsEllipses()
  {
    m_window->viewTabs()->setCurrentIndex(MainWindow::OrbitTab);
    const views::OrbitData& d = m_window->orbitView()->data();
    const auto authors = authorsBaseEllipses();
    QCOMPARE(authors.size(), std::size_t(4));
    int checked = 0;
    for (const auto& c : d.curves)
    {
      if (c.origin == views::CurveOrigin::Model)
      {
        double r = 0.0;
        for (std::size_t i = 0; i < c.x.size(); ++i)
          r = std::max(r, std::hypot(c.x[i], c.y[i]));
        qInfo("%s (%s): semi-major %.3f um at the operating speed %.0f rpm",
              qPrintable(c.name),
              qPrintable(c.group),
              r,
              m_window->liveResult().operatingSpeedRpm);
        continue;
      }
      if (c.origin != views::CurveOrigin::Measured || !c.name.contains(QStringLiteral("1x at")))
        continue;
      const int plane = c.name.startsWith(QStringLiteral("X1/Y1")) ? 1 : 2;
      const bool n2 = c.name.contains(QStringLiteral(" at 120"));
      QVERIFY2(n2 || c.name.contains(QStringLiteral(" at 100")), qPrintable(c.name));
      double rMax = 0.0, rMin = 1e300;
      for (std::size_t i = 0; i < c.x.size(); ++i)
      {
        const double r = std::hypot(c.x[i], c.y[i]);
        rMax = std::max(rMax, r);
        rMin = std::min(rMin, r);
      }
      const auto [major, minor] = authors.at({ plane, n2 ? "N2" : "N1" });
      qInfo("%s: semi-axes %.3f / %.3f um, author's %.3f / %.3f um",
            qPrintable(c.name),
            rMax,
            rMin,
            major * kMilInUm,
            minor * kMilInUm);
      QVERIFY2(std::abs(rMax - major * kMilInUm) < 0.02 * major * kMilInUm, qPrintable(c.name));
      QVERIFY2(std::abs(rMin - minor * kMilInUm) < 0.02 * major * kMilInUm, qPrintable(c.name));
      ++checked;
    }
    QCOMPARE(checked, 4);
    screenshot(QStringLiteral("measured-orbits"));
  }

  void stiffnessSliderMovesTheTwinOverTheMeasurement()
  {
    m_window->viewTabs()->setCurrentIndex(MainWindow::BodeTab);
    ModelEditorPanel* editor = m_window->modelEditor();
    dockOf(editor)->show();
    dockOf(editor)->raise();
    QVERIFY(waitSettled(*m_window));
    const QString measured = QStringLiteral("X1 measured (runup_bode.csv)");
    const QString twin = QStringLiteral("X1 model + runout (live)");
    const QList<QPointF> measBefore = amplitudePoints(*m_window, measured);
    const QList<QPointF> twinBefore = amplitudePoints(*m_window, twin);
    LogScaleSlider* kyy = editor->slider(ModelEditorPanel::TunedQuantity::Kyy);
    QSlider* slider = kyy->slider();
    QTRY_VERIFY_WITH_TIMEOUT(slider->isVisible() && slider->width() > 50, test::kWindowWaitMs);
    QSignalSpy updated(m_window.get(), &MainWindow::liveViewsUpdated);
    QPoint at = rotortwin::test::sliderHandleCentre(slider);
    const double k0 = m_window->document()->rotor().bearings[0].coefficients[0].kyyNPerM;
    QTest::mousePress(slider, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY(kyy->isDragging());
    const int step = std::max(4, at.x() / 6);
    for (int i = 0; i < 3; ++i)
    {
      at.rx() -= step;
      const int seen = updated.count();
      QTest::mouseMove(slider, at);
      QTRY_VERIFY_WITH_TIMEOUT(updated.count() > seen, 60000);
    }
    QTest::mouseRelease(slider, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY(waitSettled(*m_window));
    const double k1 = m_window->document()->rotor().bearings[0].coefficients[0].kyyNPerM;
    QVERIFY2(k1 < 0.9 * k0, qPrintable(QStringLiteral("kyy %1 -> %2").arg(k0).arg(k1)));
    const QList<QPointF> twinAfter = amplitudePoints(*m_window, twin);
    QCOMPARE(twinAfter.size(), twinBefore.size());
    QVERIFY2(twinAfter != twinBefore, "the twin did not move with the slider");
    // The measurement stays as it was read.
    QCOMPARE(amplitudePoints(*m_window, measured), measBefore);
    screenshot(QStringLiteral("measured-runup-tuned"));
  }

  void aMissingTableIsNamedAndNothingIsShown()
  {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString copy = dir.filePath(QStringLiteral("moved.rotor.json"));
    QVERIFY(QFile::copy(kFitted, copy));
    QVERIFY(m_window->openModel(copy, true));
    QVERIFY(waitSettled(*m_window));
    const AttachedMeasurementData& m = m_window->attachedMeasurements();
    QVERIFY(m.empty());
    QCOMPARE(m.problems.size(), 2);
    const QString missing = dir.filePath(QStringLiteral("rk4-unbalance-campaign/runup_bode.csv"));
    QVERIFY2(m.problems[0].contains(missing), qPrintable(m.problems[0]));
    QVERIFY2(m.problems[0].contains(QStringLiteral("does not exist")), qPrintable(m.problems[0]));
    QVERIFY2(m_window->statusBar()->currentMessage().contains(missing),
             qPrintable(m_window->statusBar()->currentMessage()));
    for (const auto& c : m_window->bodeView()->data().curves)
      QVERIFY2(!c.name.contains(QStringLiteral("runup_bode")), qPrintable(c.name));
  }

  void cleanupTestCase()
  {
    m_window->document()->markSaved();
    m_window.reset();
  }
};

QTEST_MAIN(MeasuredRunUpGuiTest)
#include "MeasuredRunUpGuiTest.moc"
