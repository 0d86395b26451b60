/// The 3D shaft view renders through the Qt 6 / VTK 9.1 bridge and matches a baseline image.
///
/// Tolerance: mean absolute difference over all RGB channels below 2 % of full scale (5.1 of
/// 255), which absorbs Mesa llvmpipe's rasterisation differences between versions but fails on
/// a missing part (a disk is ~4 % of the picture), a wrong colour or an empty/transparent frame.
/// On failure the rendered image is written beside the build (<build>/views-render-failures/)
/// for a person to look at. The scene is an RK 4-like rotor (10 mm shaft, 560 mm long, two
/// 75 mm disks, two bearings, three probe stations at 45 and 135 degrees) animating the first
/// pinned-pinned bending shape sin(pi z / L) in forward circular whirl.
///
/// Run under an X server with GLX (xvfb-run); a QOpenGLWidget has no context on the offscreen
/// platform.
#include "views/ShaftView.h"

#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QToolButton>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace rotortwin::views;

namespace
{
constexpr double kTolerance = 0.02;
const QSize kSize(800, 520);

ShaftGeometry rk4Geometry()
{
  ShaftGeometry g;
  const double L = 0.56;
  g.sections = { { 0.0, L, 0.010, 0.010 } };
  g.disks = { { QStringLiteral("disk 1"), 0.20, 0.075, 0.025 },
              { QStringLiteral("disk 2"), 0.36, 0.075, 0.025 } };
  g.bearings = { { QStringLiteral("inboard"), 0.02 }, { QStringLiteral("outboard"), 0.54 } };
  for (double z : { 0.10, 0.28, 0.46 })
  {
    g.probes.push_back({ QStringLiteral("X"), z, 45.0 });
    g.probes.push_back({ QStringLiteral("Y"), z, 135.0 });
  }
  for (int i = 0; i <= 28; ++i)
    g.nodePositionsM.push_back(L * i / 28.0);
  return g;
}

ShaftMotion firstModeForward(const ShaftGeometry& g)
{
  ShaftMotion m;
  m.kind = ShaftMotion::Kind::Harmonic;
  m.label = QStringLiteral("Mode 1: 46.2 Hz, forward");
  m.frequencyHz = 46.2;
  for (double z : g.nodePositionsM)
  {
    // 100 µm peak; y lags x by 90 degrees: forward circular whirl.
    const double a = 1e-4 * std::sin(std::numbers::pi * z / g.lengthM());
    m.x.push_back(a);
    m.y.push_back(std::complex<double>(0.0, -a));
  }
  return m;
}

/// Mean absolute difference of two images, 0..1 of full scale over R, G and B.
double meanAbsDifference(const QImage& a, const QImage& b)
{
  const QImage ia = a.convertToFormat(QImage::Format_RGB32);
  const QImage ib = b.convertToFormat(QImage::Format_RGB32);
  double sum = 0.0;
  for (int y = 0; y < ia.height(); ++y)
  {
    const auto* la = reinterpret_cast<const QRgb*>(ia.constScanLine(y));
    const auto* lb = reinterpret_cast<const QRgb*>(ib.constScanLine(y));
    for (int x = 0; x < ia.width(); ++x)
      sum += std::abs(qRed(la[x]) - qRed(lb[x])) + std::abs(qGreen(la[x]) - qGreen(lb[x])) +
             std::abs(qBlue(la[x]) - qBlue(lb[x]));
  }
  return sum / (3.0 * 255.0 * ia.width() * ia.height());
}

void sendMouse(QWidget* w,
               QEvent::Type type,
               QPoint pos,
               Qt::MouseButton button,
               Qt::MouseButtons buttons)
{
  QMouseEvent e(type, QPointF(pos), QPointF(w->mapToGlobal(pos)), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}
} // namespace

class ShaftViewRenderTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void initTestCase()
  {
    if (QGuiApplication::platformName() == QLatin1String("offscreen") ||
        QGuiApplication::platformName() == QLatin1String("minimal"))
      QSKIP("needs an X server with GLX (run under xvfb-run)");
  }

  void matchesBaseline()
  {
    ShaftView view;
    view.resize(kSize.width(), kSize.height() + 40);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const ShaftGeometry g = rk4Geometry();
    view.setShaft(g);
    view.setMotion(firstModeForward(g));
    view.setAnimationPhase(0.125);
    QCoreApplication::processEvents();
    const QImage image = view.renderImage().convertToFormat(QImage::Format_RGB32);
    QVERIFY(!image.isNull());

    // Not blank and opaque: the background gradient and the parts differ from each other.
    QVERIFY(image.pixelColor(5, 5) != image.pixelColor(image.width() / 2, image.height() / 2) ||
            image.pixelColor(5, 5) != image.pixelColor(5, image.height() - 5));

    const QString baselinePath = QStringLiteral(ROTORTWIN_VIEWS_BASELINE_DIR "/shaft-mode1.png");
    const QString failDir = QStringLiteral(ROTORTWIN_BINARY_DIR "/views-render-failures");
    QImage baseline(baselinePath);
    if (baseline.isNull() || baseline.size() != image.size())
    {
      QDir().mkpath(failDir);
      image.save(failDir + QStringLiteral("/shaft-mode1.png"));
      QFAIL(qPrintable(QStringLiteral("no baseline of size %1x%2 at %3; rendered image written "
                                      "to %4/shaft-mode1.png")
                         .arg(image.width())
                         .arg(image.height())
                         .arg(baselinePath, failDir)));
    }
    const double diff = meanAbsDifference(image, baseline);
    if (diff >= kTolerance)
    {
      QDir().mkpath(failDir);
      image.save(failDir + QStringLiteral("/shaft-mode1.png"));
    }
    QVERIFY2(diff < kTolerance,
             qPrintable(QStringLiteral("mean absolute difference %1 %% (tolerance %2 %%); image "
                                       "written to %3")
                          .arg(100 * diff)
                          .arg(100 * kTolerance)
                          .arg(failDir)));

    // PNG export writes the same picture.
    const QString png = QStringLiteral(ROTORTWIN_BINARY_DIR "/views-shaft-export.png");
    QString error;
    QVERIFY2(view.exportPng(png, &error), qPrintable(error));
    QCOMPARE(QImage(png).size(), image.size());
  }

  void animationAndMouseChangeThePicture()
  {
    ShaftView view;
    view.resize(kSize.width(), kSize.height() + 40);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const ShaftGeometry g = rk4Geometry();
    view.setShaft(g);
    view.setMotion(firstModeForward(g));
    // Auto scale: the largest drawn displacement is kAutoScaleFraction of the shaft length.
    QCOMPARE(view.amplitudeScale(), ShaftView::kAutoScaleFraction * 0.56 / 1e-4);
    view.setAnimationPhase(0.0);
    const QImage a = view.renderImage();
    view.setAnimationPhase(0.5);
    const QImage b = view.renderImage();
    QVERIFY2(meanAbsDifference(a, b) > 1e-3, "half a cycle later the shaft must have moved");

    // Left drag rotates the camera (trackball style), the wheel zooms.
    QWidget* gl = view.renderWidget();
    const QPoint c(gl->width() / 2, gl->height() / 2);
    sendMouse(gl, QEvent::MouseButtonPress, c, Qt::LeftButton, Qt::LeftButton);
    sendMouse(gl, QEvent::MouseMove, c + QPoint(120, 40), Qt::NoButton, Qt::LeftButton);
    sendMouse(gl, QEvent::MouseButtonRelease, c + QPoint(120, 40), Qt::LeftButton, Qt::NoButton);
    const QImage rotated = view.renderImage();
    QVERIFY2(meanAbsDifference(b, rotated) > 1e-3, "dragging must rotate the view");
    QWheelEvent wheel(QPointF(c),
                      QPointF(gl->mapToGlobal(c)),
                      QPoint(),
                      QPoint(0, 360),
                      Qt::NoButton,
                      Qt::NoModifier,
                      Qt::NoScrollPhase,
                      false);
    QApplication::sendEvent(gl, &wheel);
    const QImage zoomed = view.renderImage();
    QVERIFY2(meanAbsDifference(rotated, zoomed) > 1e-3, "the wheel must zoom the view");

    // Play advances the animation phase; pause stops it.
    view.setAnimationPhase(0.0);
    view.setPlaybackSpeed(2.0);
    view.play();
    QVERIFY(view.isPlaying());
    QTRY_VERIFY(view.animationPhase() > 0.0);
    view.pause();
    QVERIFY(!view.isPlaying());
    const double stopped = view.animationPhase();
    QTest::qWait(100);
    QCOMPARE(view.animationPhase(), stopped);
    view.setTrailsVisible(false);
    QVERIFY(!view.trailsVisible());
  }

  void resetViewFitsTheWholeRotor()
  {
    // As found: in the main window at 1600x1000 and 1280x800 the 3D view, and Reset view after
    // turning it, cut off both shaft ends and the outboard bearing. After Reset, the projected
    // bounding box of every visible part (VTK's own projection of the props' bounds) must lie
    // inside the view, at the 3D tab's sizes in those two windows and at a tall narrow one, and
    // fill at least 60 % of it in one direction (not merely far away).
    const ShaftGeometry g = rk4Geometry();
    for (const QSize size : { QSize(1180, 780), QSize(860, 580), QSize(420, 640) })
    {
      ShaftView view;
      view.resize(size);
      view.show();
      QVERIFY(QTest::qWaitForWindowExposed(&view));
      view.setShaft(g);
      view.setMotion(firstModeForward(g));
      QCoreApplication::processEvents();
      const QString tag = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
      auto check = [&](const char* when)
      {
        const QRectF b = view.projectedRotorBounds();
        const QString what = QStringLiteral("%1 at %2: x %3..%4, y %5..%6")
                               .arg(QLatin1String(when), tag)
                               .arg(b.left())
                               .arg(b.right())
                               .arg(b.top())
                               .arg(b.bottom());
        QVERIFY2(b.left() >= 0.0 && b.right() <= 1.0 && b.top() >= 0.0 && b.bottom() <= 1.0,
                 qPrintable(what));
        QVERIFY2(b.width() >= 0.6 || b.height() >= 0.6, qPrintable(what));
      };
      check("first view");
      // Turn the view with a left drag, then press Reset view.
      QWidget* gl = view.renderWidget();
      const QPoint c(gl->width() / 2, gl->height() / 2);
      sendMouse(gl, QEvent::MouseButtonPress, c, Qt::LeftButton, Qt::LeftButton);
      sendMouse(gl, QEvent::MouseMove, c + QPoint(160, 60), Qt::NoButton, Qt::LeftButton);
      sendMouse(gl, QEvent::MouseButtonRelease, c + QPoint(160, 60), Qt::LeftButton, Qt::NoButton);
      QToolButton* reset = nullptr;
      for (QToolButton* b : view.findChildren<QToolButton*>())
        if (b->text() == QStringLiteral("Reset view"))
          reset = b;
      QVERIFY(reset);
      QTest::mouseClick(reset, Qt::LeftButton);
      QCoreApplication::processEvents();
      check("after Reset view");
      QVERIFY(view.renderImage().save(QStringLiteral(ROTORTWIN_BINARY_DIR "/views-shaft-reset-") +
                                      tag + QStringLiteral(".png")));
    }
  }

  void timeSampleMotionPlays()
  {
    ShaftView view;
    view.resize(kSize.width(), kSize.height() + 40);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const ShaftGeometry g = rk4Geometry();
    view.setShaft(g);
    ShaftMotion m;
    m.kind = ShaftMotion::Kind::TimeSamples;
    m.sampleRateHz = 1000.0;
    m.label = QStringLiteral("time response");
    for (int k = 0; k < 200; ++k)
    {
      std::vector<double> x, y;
      for (double z : g.nodePositionsM)
      {
        const double s = 5e-5 * std::sin(std::numbers::pi * z / g.lengthM());
        x.push_back(s * std::cos(2 * std::numbers::pi * 25.0 * k / 1000.0));
        y.push_back(s * std::sin(2 * std::numbers::pi * 25.0 * k / 1000.0));
      }
      m.xSamples.push_back(x);
      m.ySamples.push_back(y);
    }
    view.setMotion(m);
    view.setAnimationPhase(0.37);
    const QImage img = view.renderImage();
    QVERIFY(!img.isNull());
    QVERIFY(img.save(QStringLiteral(ROTORTWIN_BINARY_DIR "/views-shaft-time.png")));
  }
};

QTEST_MAIN(ShaftViewRenderTest)
#include "ShaftViewRenderTest.moc"
