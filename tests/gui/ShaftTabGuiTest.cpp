/// Issue 9: the main window's 3D shaft tab opened the way a person does it (a mouse click on its
/// tab) under Xvfb. It was a QOpenGLWidget: 0.3-0.5 s creating the view, 0.85-0.96 s VTK's first
/// render in its resize/paint, 100-120 ms per frame, and from then on 130-175 ms per update of
/// the whole window (a QOpenGLWidget makes Qt compose every window update through OpenGL), all
/// on the GUI thread. Now the picture is rendered on a thread of its own and shown as an image.
///
/// Checked (pass/fail): no QOpenGLWidget anywhere in the window after the 3D tab was shown; the
/// image shows the rotor (more than 1 % of its pixels differ from the background gradient: the
/// shaft, three disks, two bearing blocks and probes of rk4-thesis cover 2.4 % of the picture
/// at the 3/4 home view at 1600x1000, an empty or failed frame none); a left drag with the mouse
/// turns it (more than 2 % of the pixels change); Reset view gives the home view back with the
/// whole rotor inside the view (both shaft ends and bearing B2: the projected bounds of every part
/// within 0..1). Logged, never asserted (issue 9's goal is no GUI-thread event over 50 ms): the
/// longest event-loop gap while the tab opens and its first frame arrives, the GUI thread's CPU
/// time in that gap, and the time of a whole-window repaint on a chart tab after the 3D tab was
/// shown.
///
/// With ROTORTWIN_SCREENSHOT_DIR set, screenshots of the window with the 3D tab at 1600x1000
/// and 1280x800 are saved there.
#include "GuiTestSupport.h"
#include "StallProbe.h"
#include "views/ShaftView.h"
#include "views/ThreadedShaftView.h"
#include "workbench/MainWindow.h"
#include "workbench/ProjectDocument.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QStandardPaths>
#include <QTabWidget>
#include <QToolButton>
#include <QtTest>

#include <ctime>
#include <memory>

using namespace rotortwin;
using namespace rotortwin::workbench;

namespace
{
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");

double threadCpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/// Fraction of pixels that differ from the background gradient (the renderer's background runs
/// from (0.93, 0.94, 0.96) at the bottom to (0.72, 0.76, 0.82) at the top: a pixel is background
/// when its channels are within 12 of that gradient's row colour).
double rotorPixelFraction(const QImage& image)
{
  const QImage im = image.convertToFormat(QImage::Format_RGB32);
  if (im.isNull() || im.height() < 2)
    return 0.0;
  long long rotor = 0;
  for (int y = 0; y < im.height(); ++y)
  {
    const double u = double(y) / (im.height() - 1); // 0 top, 1 bottom
    const double r = 255 * (0.72 + u * (0.93 - 0.72)), g = 255 * (0.76 + u * (0.94 - 0.76)),
                 b = 255 * (0.82 + u * (0.96 - 0.82));
    const auto* line = reinterpret_cast<const QRgb*>(im.constScanLine(y));
    for (int x = 0; x < im.width(); ++x)
      if (std::abs(qRed(line[x]) - r) > 12 || std::abs(qGreen(line[x]) - g) > 12 ||
          std::abs(qBlue(line[x]) - b) > 12)
        ++rotor;
  }
  return double(rotor) / (double(im.width()) * im.height());
}

/// Fraction of pixels that differ by more than 24 in a channel between two images of one size.
double changedPixelFraction(const QImage& a, const QImage& b)
{
  const QImage ia = a.convertToFormat(QImage::Format_RGB32);
  const QImage ib = b.convertToFormat(QImage::Format_RGB32);
  if (ia.size() != ib.size() || ia.isNull())
    return 1.0;
  long long changed = 0;
  for (int y = 0; y < ia.height(); ++y)
  {
    const auto* la = reinterpret_cast<const QRgb*>(ia.constScanLine(y));
    const auto* lb = reinterpret_cast<const QRgb*>(ib.constScanLine(y));
    for (int x = 0; x < ia.width(); ++x)
      if (std::abs(qRed(la[x]) - qRed(lb[x])) > 24 ||
          std::abs(qGreen(la[x]) - qGreen(lb[x])) > 24 ||
          std::abs(qBlue(la[x]) - qBlue(lb[x])) > 24)
        ++changed;
  }
  return double(changed) / (double(ia.width()) * ia.height());
}

/// The stall probe with the GUI thread's CPU time in its longest gap.
class CpuSplitProbe : public QObject
{
public:
  CpuSplitProbe()
  {
    m_timer.setInterval(5);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, [this] { tick(); });
  }
  void start()
  {
    m_clock.start();
    m_lastWall = 0.0;
    m_lastCpu = threadCpuMs();
    m_gap = m_gapCpu = 0.0;
    m_timer.start();
  }
  void stop(const QString& scenario)
  {
    tick();
    m_timer.stop();
    qInfo("GUI-thread CPU probe: %s: longest gap %.1f ms of which GUI-thread CPU %.1f ms",
          qPrintable(scenario),
          m_gap,
          m_gapCpu);
  }

private:
  void tick()
  {
    const double wall = m_clock.nsecsElapsed() * 1e-6, cpu = threadCpuMs();
    if (wall - m_lastWall > m_gap)
    {
      m_gap = wall - m_lastWall;
      m_gapCpu = cpu - m_lastCpu;
    }
    m_lastWall = wall;
    m_lastCpu = cpu;
  }
  QTimer m_timer;
  QElapsedTimer m_clock;
  double m_lastWall = 0.0, m_lastCpu = 0.0, m_gap = 0.0, m_gapCpu = 0.0;
};

/// Wall and GUI-thread CPU time of one synchronous repaint of the whole window [ms], logged.
void logWindowRepaint(QWidget* window, const char* when)
{
  QElapsedTimer t;
  t.start();
  const double cpu0 = threadCpuMs();
  window->repaint();
  QCoreApplication::processEvents();
  qInfo("whole-window repaint %s: %.1f ms (GUI-thread CPU %.1f ms)",
        when,
        t.nsecsElapsed() * 1e-6,
        threadCpuMs() - cpu0);
}
} // namespace

class ShaftTabGuiTest : public QObject
{
  Q_OBJECT

  std::unique_ptr<MainWindow> m_window;

private Q_SLOTS:
  void initTestCase()
  {
    if (QGuiApplication::platformName() == QLatin1String("offscreen") ||
        QGuiApplication::platformName() == QLatin1String("minimal"))
      QSKIP("needs an X server with GLX (run under xvfb-run)");
    QStandardPaths::setTestModeEnabled(true);
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    ProjectDocument::discardRecovery();
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1600, 1000);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get(), test::kWindowWaitMs));
    QVERIFY(m_window->openModel(kModel, true));
    QVERIFY(test::waitLive(*m_window, 300000));
  }

  void openingThe3dTabWithTheMouseShowsTheRotorOffTheGuiThread()
  {
    QTabWidget* tabs = m_window->viewTabs();
    test::clickTab(tabs, MainWindow::TimeTab);
    QTest::qWait(200);
    logWindowRepaint(m_window.get(), "on a chart tab before the 3D tab was shown");

    test::StallProbe probe;
    CpuSplitProbe cpuProbe;
    probe.start();
    cpuProbe.start();
    test::clickTab(tabs, MainWindow::ShaftTab);
    QCOMPARE(tabs->currentIndex(), int(MainWindow::ShaftTab));
    views::ThreadedShaftView* image = m_window->findChild<views::ThreadedShaftView*>();
    QVERIFY(image);
    // The first frame comes from the renderer's thread (about a second with software OpenGL).
    QTRY_VERIFY2_WITH_TIMEOUT(image->framesShown() > 0 || !image->failure().isEmpty(),
                              qPrintable(image->renderState()),
                              test::kViewWaitMs);
    QVERIFY2(image->failure().isEmpty(), qPrintable(image->failure()));
    // The frame of everything set so far is shown (showing the tab asked for one at the view's
    // size; a resize may have asked for another). Waiting for that request, not for an idle
    // renderer, holds even while the deflection plays.
    const quint64 settled = image->frameMark();
    QTRY_VERIFY2_WITH_TIMEOUT(
      image->hasShown(settled), qPrintable(image->renderState()), test::kViewWaitMs);
    QVERIFY2(image->failure().isEmpty(), qPrintable(image->renderState()));
    probe.stop(QStringLiteral("3D tab clicked until its first frame is shown"));
    cpuProbe.stop(QStringLiteral("3D tab clicked until its first frame is shown"));
    qInfo("3D tab: first frame rendered in %.0f ms, later frames up to %.0f ms (renderer's "
          "thread), longest paint of a frame %.1f ms (GUI thread)",
          image->firstRenderMs(),
          image->longestRenderMs(),
          image->longestPaintMs());

    // No OpenGL widget is left in the window (so Qt does not compose it through OpenGL).
    for (const QWidget* w : m_window->findChildren<QWidget*>())
      QVERIFY2(!w->inherits("QOpenGLWidget"), w->metaObject()->className());

    const QImage home = image->frame();
    const double rotor = rotorPixelFraction(home);
    qInfo("3D tab: %.1f %% of the image's pixels show the rotor", 100 * rotor);
    QVERIFY2(rotor > 0.01, qPrintable(QString::number(100 * rotor) + QStringLiteral(" %")));

    // A left drag with the mouse turns the rotor.
    probe.start();
    cpuProbe.start();
    const QPoint c(image->width() / 2, image->height() / 2);
    const int shown = image->framesShown();
    QTest::mousePress(image, Qt::LeftButton, {}, c);
    for (int i = 1; i <= 10; ++i)
    {
      QMouseEvent move(QEvent::MouseMove,
                       QPointF(c + QPoint(12 * i, 4 * i)),
                       QPointF(image->mapToGlobal(c + QPoint(12 * i, 4 * i))),
                       Qt::NoButton,
                       Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(image, &move);
      QTest::qWait(20);
    }
    QTest::mouseRelease(image, Qt::LeftButton, {}, c + QPoint(120, 40));
    const quint64 dragged = image->frameMark();
    QTRY_VERIFY2_WITH_TIMEOUT(image->framesShown() > shown && image->hasShown(dragged),
                              qPrintable(image->renderState()),
                              test::kViewWaitMs);
    probe.stop(QStringLiteral("3D tab: 120 px left drag"));
    cpuProbe.stop(QStringLiteral("3D tab: 120 px left drag"));
    const double turned = changedPixelFraction(home, image->frame());
    qInfo("3D tab: the drag changed %.1f %% of the pixels", 100 * turned);
    QVERIFY2(turned > 0.02, qPrintable(QString::number(100 * turned) + QStringLiteral(" %")));

    // Reset view: the whole rotor again, both shaft ends and bearing B2 inside the view.
    QToolButton* reset = nullptr;
    for (QToolButton* b : m_window->shaftView()->findChildren<QToolButton*>())
      if (b->text() == QStringLiteral("Reset view"))
        reset = b;
    QVERIFY(reset);
    QTest::mouseClick(reset, Qt::LeftButton);
    const QRectF b = m_window->shaftView()->projectedRotorBounds();
    QVERIFY2(b.left() >= 0.0 && b.right() <= 1.0 && b.top() >= 0.0 && b.bottom() <= 1.0,
             qPrintable(QStringLiteral("x %1..%2, y %3..%4")
                          .arg(b.left())
                          .arg(b.right())
                          .arg(b.top())
                          .arg(b.bottom())));
    QVERIFY(changedPixelFraction(home, image->frame()) < 0.01);

    // Back on a chart tab: the window's updates are not composed through OpenGL.
    test::clickTab(tabs, MainWindow::TimeTab);
    QTest::qWait(200);
    logWindowRepaint(m_window.get(), "on a chart tab after the 3D tab was shown");
    test::clickTab(tabs, MainWindow::ShaftTab);
    QTest::qWait(200);
    logWindowRepaint(m_window.get(), "on the 3D tab");
  }

  void screenshotsAtTheIssueSizes()
  {
    for (const QSize size : { QSize(1600, 1000), QSize(1280, 800) })
    {
      m_window->resize(size);
      // The X server applies the resize when it gets to it; until then the frame of the old
      // size would pass the check below.
      QTRY_VERIFY_WITH_TIMEOUT(m_window->width() <= size.width() &&
                                 m_window->height() <= size.height(),
                               test::kWindowWaitMs);
      test::clickTab(m_window->viewTabs(), MainWindow::ShaftTab);
      views::ThreadedShaftView* image = m_window->findChild<views::ThreadedShaftView*>();
      QVERIFY(image);
      // Wait for the frame of the new size (the home view follows the view's shape).
      QTRY_VERIFY2_WITH_TIMEOUT(image->frame().size() == image->size() * image->devicePixelRatioF(),
                                qPrintable(image->renderState()),
                                test::kViewWaitMs);
      // Then the frame of everything set by now.
      const quint64 settled = image->frameMark();
      QTRY_VERIFY2_WITH_TIMEOUT(
        image->hasShown(settled), qPrintable(image->renderState()), test::kViewWaitMs);
      const QRectF b = m_window->shaftView()->projectedRotorBounds();
      const QString tag = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
      QVERIFY2(b.left() >= 0.0 && b.right() <= 1.0 && b.top() >= 0.0 && b.bottom() <= 1.0,
               qPrintable(tag));
      QVERIFY(rotorPixelFraction(image->frame()) > 0.01);
      test::screenshot(QStringLiteral("shaft-tab-") + tag, m_window.get());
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

QTEST_MAIN(ShaftTabGuiTest)
#include "ShaftTabGuiTest.moc"
