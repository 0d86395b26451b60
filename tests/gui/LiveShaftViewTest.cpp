/// The Live panel's 3D shaft (views::ThreadedShaftView) driven with the mouse under Xvfb: the
/// RK 4 thesis rotor with a first-mode-like bow (sin(pi z / L), 10 um) is rendered on the
/// renderer's thread and shown as an image; while it is being prepared the view says so; a left
/// drag turns the view (the image changes), a double-click puts the camera back (the image is
/// the first one again, pixel for pixel but for 1 % of antialiasing noise), the wheel zooms (the
/// rotor's drawn extent grows). The GUI thread's longest event-loop gap while the first frame
/// is rendered is logged (StallProbe), not asserted.
#include "GuiTestSupport.h"
#include "StallProbe.h"

#include "model/Mesh.h"
#include "model/ModelFile.h"
#include "views/ThreadedShaftView.h"

#include <QApplication>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace rotortwin;

namespace
{
/// Share of pixels whose grey level differs by more than 24 between two images of one size.
double differingShare(const QImage& a, const QImage& b)
{
  if (a.size() != b.size() || a.isNull())
    return 1.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  qint64 n = 0;
  for (int r = 0; r < x.height(); ++r)
    for (int c = 0; c < x.width(); ++c)
      n += std::abs(qGray(x.pixel(c, r)) - qGray(y.pixel(c, r))) > 24 ? 1 : 0;
  return double(n) / (double(x.width()) * x.height());
}

/// Width of the columns that hold anything but the background (the rotor's drawn extent).
int drawnWidth(const QImage& image)
{
  const QImage x = image.convertToFormat(QImage::Format_RGB32);
  int first = x.width(), last = -1;
  for (int c = 0; c < x.width(); ++c)
    for (int r = 0; r < x.height(); r += 2)
    {
      // The background is a light grey-blue gradient; the shaft, disks and blocks are darker.
      if (qGray(x.pixel(c, r)) < 150)
      {
        first = std::min(first, c);
        last = std::max(last, c);
        break;
      }
    }
  return last >= first ? last - first : 0;
}
} // namespace

class LiveShaftViewTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void turnResetAndZoomWithTheMouse()
  {
    const model::Rotor rotor = model::readModelFile(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
    const model::Mesh mesh = model::buildMesh(rotor);
    const auto geometry = views::ShaftGeometry::fromRotor(rotor, mesh);
    views::ShaftMotion motion;
    motion.kind = views::ShaftMotion::Kind::Harmonic;
    motion.label = QStringLiteral("bow");
    const double length = geometry.lengthM();
    for (double z : geometry.nodePositionsM)
    {
      motion.x.emplace_back(1e-5 * std::sin(std::numbers::pi * z / length), 0.0);
      motion.y.emplace_back(0.0, 0.0);
    }
    views::ThreadedShaftView view;
    view.setAnimated(false); // a still phase: frames differ only by the camera
    view.resize(900, 560);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view, rotortwin::test::kWindowWaitMs));
    // Before any frame the view says it is being prepared.
    QVERIFY(view.framesShown() == 0);
    const QImage waiting = view.grab().toImage();
    QVERIFY(!waiting.isNull());
    test::StallProbe probe(5);
    probe.start();
    view.setShaft(geometry);
    view.setMotion(motion);
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() >= 1 || !view.failure().isEmpty(), 60000);
    probe.stop(QStringLiteral("3D shaft view: first frame rendered off the GUI thread"));
    QVERIFY2(view.failure().isEmpty(), qPrintable(view.failure()));
    // Until every frame asked for is drawn (a resize may have asked for another).
    QTRY_VERIFY_WITH_TIMEOUT(!view.isRendering(), 60000);
    qInfo("first render %.0f ms on the renderer's thread", view.firstRenderMs());
    const QImage home = view.frame();
    const int homeWidth = drawnWidth(home);
    QVERIFY2(homeWidth > home.width() / 3, qPrintable(QString::number(homeWidth)));

    // Left drag 120 px to the right: the view turns.
    int frames = view.framesShown();
    const QPoint from(450, 300);
    QTest::mousePress(&view, Qt::LeftButton, {}, from);
    for (int dx = 10; dx <= 120; dx += 10)
      QTest::mouseMove(&view, from + QPoint(dx, 0));
    QTest::mouseRelease(&view, Qt::LeftButton, {}, from + QPoint(120, 0));
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() > frames && !view.isRendering(), 60000);
    const QImage turned = view.frame();
    const double turnedShare = differingShare(home, turned);
    QVERIFY2(turnedShare > 0.02, qPrintable(QString::number(turnedShare)));

    // Double-click: back to the home view.
    frames = view.framesShown();
    QTest::mouseDClick(&view, Qt::LeftButton, {}, from);
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() > frames && !view.isRendering(), 60000);
    const double resetShare = differingShare(home, view.frame());
    QVERIFY2(resetShare < 0.01, qPrintable(QString::number(resetShare)));

    // Wheel forward three notches: zoomed in, the rotor drawn wider.
    frames = view.framesShown();
    for (int i = 0; i < 3; ++i)
    {
      QWheelEvent wheel(QPointF(from),
                        view.mapToGlobal(QPointF(from)),
                        QPoint(),
                        QPoint(0, 120),
                        Qt::NoButton,
                        Qt::NoModifier,
                        Qt::NoScrollPhase,
                        false);
      QApplication::sendEvent(&view, &wheel);
    }
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() > frames && !view.isRendering(), 60000);
    const int zoomedWidth = drawnWidth(view.frame());
    QVERIFY2(zoomedWidth > homeWidth * 11 / 10,
             qPrintable(QStringLiteral("%1 -> %2 px").arg(homeWidth).arg(zoomedWidth)));
    QString dir = qEnvironmentVariable("ROTORTWIN_SCREENSHOT_DIR");
    if (!dir.isEmpty())
    {
      home.save(dir + QStringLiteral("/live-shaft-home.png"));
      turned.save(dir + QStringLiteral("/live-shaft-turned.png"));
    }
  }
};

QTEST_MAIN(LiveShaftViewTest)
#include "LiveShaftViewTest.moc"
