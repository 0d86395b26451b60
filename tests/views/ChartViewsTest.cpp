/// The chart views show the data set on them, zoom and pan under real mouse events, and export
/// PNG, SVG and CSV. The expected values are the data the test puts in (views copy, they do not
/// compute), closed-form curves (ellipse orbits, the damped single-degree-of-freedom response
/// for Bode/polar), and the image/CSV formats' own readers (QImage, QSvgRenderer). Tolerances:
/// exact where the view copies values, 1e-9 relative for values that pass through axis-range
/// arithmetic, 1 % for the equal-aspect check (pixel rounding of the plot area).
///
/// Each test also saves a screenshot to <build>/views-screenshots/ for a person to look at.
#include "views/BodeView.h"
#include "views/CampbellView.h"
#include "views/LabelLayout.h"
#include "views/MinMaxDecimator.h"
#include "views/ModeShapeView.h"
#include "views/OrbitView.h"
#include "views/PolarView.h"
#include "views/SpectrumView.h"
#include "views/TimeTraceView.h"
#include "views/WaterfallView.h"

#include "TestSupport.h"
#include "TickBudgetProbe.h"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFile>
#include <QGraphicsSimpleTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPainter>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QSvgGenerator>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTransform>
#include <QValueAxis>
#include <QXmlStreamReader>
#include <QtTest>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

using namespace rotortwin::views;

namespace
{
constexpr double kPi = std::numbers::pi;

QString shotDir()
{
  const QString dir = QStringLiteral(ROTORTWIN_BINARY_DIR "/views-screenshots");
  QDir().mkpath(dir);
  return dir;
}

/// Show a view at a fixed size, let it lay out, save its screenshot.
void showAndShoot(QWidget& w, const QString& name, QSize size = QSize(900, 560))
{
  w.resize(size);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QCoreApplication::processEvents();
  QVERIFY(w.grab().save(shotDir() + QLatin1Char('/') + name + QStringLiteral(".png")));
}

/// A wheel event at a point of a chart's viewport (what a mouse wheel notch sends).
void wheelAt(QChartView* view, QPoint pos, int notches, Qt::KeyboardModifiers mods = {})
{
  QWheelEvent e(QPointF(pos),
                QPointF(view->viewport()->mapToGlobal(pos)),
                QPoint(),
                QPoint(0, 120 * notches),
                Qt::NoButton,
                mods,
                Qt::NoScrollPhase,
                false);
  QApplication::sendEvent(view->viewport(), &e);
}

double axisMin(QAbstractAxis* a)
{
  if (auto* v = qobject_cast<QValueAxis*>(a))
    return v->min();
  return qobject_cast<QLogValueAxis*>(a)->min();
}

double axisMax(QAbstractAxis* a)
{
  if (auto* v = qobject_cast<QValueAxis*>(a))
    return v->max();
  return qobject_cast<QLogValueAxis*>(a)->max();
}

/// Parse CSV text into rows of fields (the views write no quoted commas in these tests).
QList<QStringList> parseCsv(const QString& path)
{
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
    return {};
  QList<QStringList> rows;
  for (const QByteArray& line : f.readAll().split('\n'))
    if (!line.isEmpty())
      rows << QString::fromUtf8(line).split(QLatin1Char(','));
  return rows;
}

/// Damped single-degree-of-freedom unbalance response (Bently: lag grows through resonance):
/// A = e r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2), phase lag = atan2(2 zeta r, 1 - r^2).
VectorCurve sdofCurve(double criticalRpm, double zeta, double eccentricity, CurveOrigin origin)
{
  VectorCurve c;
  c.name = origin == CurveOrigin::Model ? QStringLiteral("model 1x") : QStringLiteral("probe 1x");
  c.origin = origin;
  for (int k = 1; k <= 120; ++k)
  {
    const double rpm = 50.0 * k;
    const double r = rpm / criticalRpm;
    c.speedRpm.push_back(rpm);
    c.amplitude.push_back(eccentricity * r * r /
                          std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2)));
    c.phaseLagDeg.push_back(std::atan2(2 * zeta * r, 1 - r * r) * 180.0 / kPi);
  }
  return c;
}

TimeTraceData sixChannelLog(double durationS, double fs)
{
  TimeTraceData d;
  d.quantity = QStringLiteral("Displacement");
  const std::size_t n = static_cast<std::size_t>(durationS * fs);
  for (int c = 0; c < 6; ++c)
  {
    TraceChannel ch;
    ch.name = QStringLiteral("probe %1").arg(c + 1);
    ch.unit = QStringLiteral("µm");
    ch.sampleRateHz = fs;
    ch.samples.resize(n);
    for (std::size_t k = 0; k < n; ++k)
      ch.samples[k] = (20.0 + 5 * c) * std::sin(2 * kPi * 24.5 * k / fs + c) +
                      3.0 * std::sin(2 * kPi * 49.0 * k / fs);
    // A single-sample spike per channel: decimation must keep it.
    ch.samples[n / 3 + 17 * c] = 150.0 + c;
    d.channels.push_back(std::move(ch));
  }
  return d;
}

/// The text runs of an SVG file with their position in the file's user space (the enclosing
/// groups' transform matrices applied; QSvgGenerator writes one matrix per group).
struct SvgText
{
  QString text;
  QPointF at;
};

std::vector<SvgText> svgTexts(const QString& path)
{
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    return {};
  QXmlStreamReader xml(&f);
  std::vector<QTransform> stack{ QTransform() };
  std::vector<SvgText> out;
  while (!xml.atEnd())
  {
    xml.readNext();
    if (xml.isStartElement())
    {
      QTransform t = stack.back();
      const QString m = xml.attributes().value(QStringLiteral("transform")).toString();
      if (m.startsWith(QStringLiteral("matrix(")))
      {
        const QStringList v =
          m.mid(7, m.size() - 8)
            .split(QRegularExpression(QStringLiteral("[ ,]+")), Qt::SkipEmptyParts);
        if (v.size() == 6)
          t = QTransform(v[0].toDouble(),
                         v[1].toDouble(),
                         v[2].toDouble(),
                         v[3].toDouble(),
                         v[4].toDouble(),
                         v[5].toDouble()) *
              stack.back();
      }
      if (xml.name() == QLatin1String("text"))
      {
        const QPointF local(xml.attributes().value(QStringLiteral("x")).toDouble(),
                            xml.attributes().value(QStringLiteral("y")).toDouble());
        const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
        out.push_back({ text.trimmed(), t.map(local) });
        continue; // readElementText consumed the end element
      }
      stack.push_back(t);
    }
    else if (xml.isEndElement())
    {
      if (stack.size() > 1)
        stack.pop_back();
    }
  }
  return out;
}

/// Whether any pixel of the image's outermost pixel frame differs from its background (white):
/// a legend or label cut by the image edge leaves ink there.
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

/// The visible free text labels of a chart (peak values, order names, critical speeds), as
/// scene rectangles.
std::vector<std::pair<QString, QRectF>> visibleLabels(QChart* chart)
{
  std::vector<std::pair<QString, QRectF>> out;
  for (QGraphicsItem* item : chart->childItems())
    if (auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item))
      if (text->isVisible() && !text->text().isEmpty())
        out.emplace_back(text->text(), text->sceneBoundingRect());
  return out;
}

/// Names of the series a chart lists in its legend.
QStringList legendNames(QChart* chart)
{
  QStringList out;
  for (QLegendMarker* m : chart->legend()->markers())
    if (m->isVisible())
      out << m->label();
  return out;
}
} // namespace

class ChartViewsTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void timeTraceShowsChannelsDecimated()
  {
    // A 60 s, 6-channel, 10 kHz log (the fluidity case).
    TimeTraceView view;
    view.setData(sixChannelLog(60.0, 10000.0));
    showAndShoot(view, QStringLiteral("time-trace"));
    QCOMPARE(view.chart()->series().size(), 6 + 2); // 6 channels + 2 cursor lines
    QVERIFY(view.yAxis()->titleText().contains(QStringLiteral("µm")));
    QVERIFY(view.xAxis()->titleText().contains(QStringLiteral("[s]")));
    QCOMPARE(axisMin(view.xAxis()), 0.0);
    QCOMPARE(axisMax(view.xAxis()), 59.9999);
    const int columns = static_cast<int>(std::lround(view.plotAreaPx().width()));
    for (int c = 0; c < 6; ++c)
    {
      const auto pts = view.channelSeries(c)->points();
      // Decimated to the pixels shown: at most two points per column plus the edge points.
      QVERIFY2(pts.size() <= 2 * columns + 2, qPrintable(QString::number(pts.size())));
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const QPointF& p : pts)
      {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
      }
      const auto& raw = view.data().channels[c].samples;
      QCOMPARE(hi, *std::max_element(raw.begin(), raw.end()));
      QCOMPARE(lo, *std::min_element(raw.begin(), raw.end()));
    }
  }

  void timeTraceRedecimatesOnZoom()
  {
    TimeTraceView view;
    view.setData(sixChannelLog(10.0, 10000.0));
    showAndShoot(view, QStringLiteral("time-trace-zoom"));
    const QRectF area = view.plotAreaPx();
    // One wheel notch zooms by 0.8 about the time under the cursor (which stays where it is).
    const QPoint at = (area.topLeft() + QPointF(0.3 * area.width(), 0.5 * area.height())).toPoint();
    const double tAt = view.valueAt(0, QPointF(at)).x();
    const double x0 = axisMin(view.xAxis()), x1 = axisMax(view.xAxis());
    wheelAt(view.chartView(), at, 1);
    RT_COMPARE_REL(axisMin(view.xAxis()), tAt - 0.8 * (tAt - x0), 1e-9);
    RT_COMPARE_REL(axisMax(view.xAxis()), tAt + 0.8 * (x1 - tAt), 1e-9);
    // Nine more: the x range has shrunk by 0.8^10.
    for (int i = 0; i < 9; ++i)
      wheelAt(view.chartView(), at, 1);
    const double width1 = axisMax(view.xAxis()) - axisMin(view.xAxis());
    RT_COMPARE_REL(width1, (x1 - x0) * std::pow(0.8, 10), 1e-9);
    // The series now holds the visible window only, still with the raw extremes per column.
    const double t0 = axisMin(view.xAxis()), t1 = axisMax(view.xAxis());
    const auto pts = view.channelSeries(0)->points();
    QVERIFY(!pts.isEmpty());
    QVERIFY(pts.front().x() >= t0 - 1e-3 && pts.back().x() <= t1 + 1e-3);
    const auto& raw = view.data().channels[0].samples;
    const int columns = static_cast<int>(std::lround(view.plotAreaPx().width()));
    for (int c = 0; c < columns; c += 37)
    {
      std::size_t a = 0, b = 0;
      MinMaxDecimator::columnRange(raw.size(), 10000.0, 0.0, t0, t1, columns, c, a, b);
      if (a >= b)
        continue;
      const double rawMax = *std::max_element(raw.begin() + a, raw.begin() + b);
      bool found = false;
      for (const QPointF& p : pts)
        found =
          found || (p.y() == rawMax && p.x() >= a / 1e4 - 1e-9 && p.x() <= (b - 1) / 1e4 + 1e-9);
      QVERIFY2(found, qPrintable(QStringLiteral("column %1 lost its maximum").arg(c)));
    }
    // Pan with Ctrl + left drag: content follows the mouse (dragging right shows earlier times).
    const double before = axisMin(view.xAxis());
    const double areaWidth = view.plotAreaPx().width();
    QTest::mousePress(view.chartView()->viewport(), Qt::LeftButton, Qt::ControlModifier, at);
    QTest::mouseMove(view.chartView()->viewport(), at + QPoint(100, 0));
    QTest::mouseRelease(
      view.chartView()->viewport(), Qt::LeftButton, Qt::ControlModifier, at + QPoint(100, 0));
    const double expectedShift = 100.0 / areaWidth * width1;
    RT_COMPARE_REL(before - axisMin(view.xAxis()), expectedShift, 1e-6);
    view.resetZoom();
    QCOMPARE(axisMin(view.xAxis()), 0.0);
  }

  void timeTraceCursorsReadRawValues()
  {
    TimeTraceView view;
    view.setData(sixChannelLog(2.0, 1000.0));
    showAndShoot(view, QStringLiteral("time-trace-cursors"));
    // A click (press and release on the same pixel) places cursor A there.
    const QRectF area = view.plotAreaPx();
    const QPoint click(static_cast<int>(area.left() + 0.25 * area.width()),
                       static_cast<int>(area.center().y()));
    QTest::mouseClick(view.chartView()->viewport(), Qt::LeftButton, {}, click);
    QVERIFY(view.timeCursorS(0).has_value());
    RT_COMPARE_REL(*view.timeCursorS(0), view.valueAt(0, QPointF(click)).x(), 1e-9);
    view.setTimeCursor(1, 1.5);
    const double expected = view.data().channels[2].samples[1500];
    QCOMPARE(*view.sampleAt(2, 1.5), expected);
    QVERIFY2(
      view.cursorReadout().contains(QStringLiteral("probe 3 [µm]: A = %1, B = %2")
                                      .arg(*view.sampleAt(2, *view.timeCursorS(0)), 0, 'g', 5)
                                      .arg(expected, 0, 'g', 5)),
      qPrintable(view.cursorReadout()));
    QVERIFY(view.cursorReadout().contains(QStringLiteral("B - A")));
    QVERIFY(!view.sampleAt(0, 5.0).has_value());
    QTest::qWait(30); // legend relayout and axis deletion are deferred to the event loop
    QVERIFY(view.grab().save(shotDir() + QStringLiteral("/time-trace-cursors.png")));
  }

  void rubberBandZoomsToRectangle()
  {
    TimeTraceView view;
    view.setData(sixChannelLog(2.0, 1000.0));
    showAndShoot(view, QStringLiteral("time-trace-band"));
    const QRectF area = view.plotAreaPx();
    const QPoint a = (area.topLeft() + QPointF(100, 50)).toPoint();
    const QPoint b = (area.topLeft() + QPointF(300, 200)).toPoint();
    const QPointF va = view.valueAt(0, QPointF(a));
    const QPointF vb = view.valueAt(0, QPointF(b));
    QTest::mousePress(view.chartView()->viewport(), Qt::LeftButton, {}, a);
    QTest::mouseMove(view.chartView()->viewport(), b);
    QTest::mouseRelease(view.chartView()->viewport(), Qt::LeftButton, {}, b);
    RT_COMPARE_REL(axisMin(view.xAxis()), va.x(), 1e-6);
    RT_COMPARE_REL(axisMax(view.xAxis()), vb.x(), 1e-6);
    RT_COMPARE_REL(axisMax(view.yAxis()), va.y(), 1e-6);
    RT_COMPARE_REL(axisMin(view.yAxis()), vb.y(), 1e-6);
  }

  void orbitHasEqualAspectAndKeyphasors()
  {
    OrbitView view;
    OrbitData d;
    // Forward elliptic 1x orbit, 40 x 25 µm, centred off the origin; unfiltered adds 2x.
    for (int f = 0; f < 2; ++f)
    {
      OrbitCurve c;
      c.name = QStringLiteral("station 2");
      c.filtered = f == 1;
      for (int k = 0; k < 720; ++k)
      {
        const double th = 2 * kPi * k / 180.0;
        c.x.push_back(10 + 40 * std::cos(th) + (c.filtered ? 0 : 6 * std::cos(2 * th)));
        c.y.push_back(-5 + 25 * std::sin(th) + (c.filtered ? 0 : 4 * std::sin(2 * th)));
      }
      c.keyphasorIndices = { 0, 180, 360, 540 };
      d.curves.push_back(c);
    }
    OrbitCurve model;
    model.name = QStringLiteral("model");
    model.origin = CurveOrigin::Model;
    model.filtered = true;
    for (int k = 0; k <= 180; ++k)
    {
      model.x.push_back(10 + 38 * std::cos(2 * kPi * k / 180.0));
      model.y.push_back(-5 + 27 * std::sin(2 * kPi * k / 180.0));
    }
    d.curves.push_back(model);
    view.setData(d);
    showAndShoot(view, QStringLiteral("orbit"), QSize(900, 500));
    // 3 curves, 2 keyphasor dot series (the model has none).
    QCOMPARE(view.chart()->series().size(), 5);
    RT_COMPARE_REL(view.unitsPerPixelX(), view.unitsPerPixelY(), 0.01);
    auto* dots = qobject_cast<QScatterSeries*>(view.chart()->series().at(1));
    QVERIFY(dots);
    QCOMPARE(dots->count(), 4);
    QCOMPARE(dots->at(1), QPointF(d.curves[0].x[180], d.curves[0].y[180]));
    // Zoom keeps the equal aspect.
    wheelAt(view.chartView(), view.plotAreaPx().center().toPoint(), 2, Qt::ShiftModifier);
    QCoreApplication::processEvents();
    RT_COMPARE_REL(view.unitsPerPixelX(), view.unitsPerPixelY(), 0.01);
    QVERIFY(view.xAxis()->titleText().contains(QStringLiteral("µm")));
  }

  void spectrumHarmonicsPeaksAndLogAxis()
  {
    SpectrumView view;
    SpectrumData d;
    d.runningSpeedHz = 25.0;
    d.harmonicCount = 4;
    SpectrumCurve m;
    m.name = QStringLiteral("probe 1X");
    SpectrumCurve model;
    model.name = QStringLiteral("model");
    model.origin = CurveOrigin::Model;
    // Peaks of 30, 8 and 2 µm at 25, 50 and 75 Hz on a 0.05 µm floor, 0.25 Hz bins.
    for (int k = 0; k <= 800; ++k)
    {
      const double f = 0.25 * k;
      double a = 0.05;
      for (auto [fp, ap] : { std::pair{ 25.0, 30.0 }, { 50.0, 8.0 }, { 75.0, 2.0 } })
        a += ap * std::exp(-std::pow((f - fp) / 0.5, 2));
      m.frequencyHz.push_back(f);
      m.amplitude.push_back(a);
      model.frequencyHz.push_back(f);
      model.amplitude.push_back(0.9 * a);
    }
    d.curves = { m, model };
    view.setData(d);
    showAndShoot(view, QStringLiteral("spectrum"));
    QCOMPARE(view.harmonicCursorCount(), 4);
    QCOMPARE(view.curveSeries(0)->count(), 801);
    QCOMPARE(view.curveSeries(0)->at(100).y(), m.amplitude[100]);
    const QStringList labels = view.peakLabels();
    QVERIFY2(labels.filter(QStringLiteral("25.00 Hz")).size() == 2, qPrintable(labels.join('|')));
    QVERIFY(labels.filter(QStringLiteral("50.00 Hz")).size() == 2);
    QVERIFY(labels.filter(QStringLiteral("75.00 Hz")).size() == 2);
    view.setLogAmplitude(true);
    QVERIFY(qobject_cast<QLogValueAxis*>(view.yAxis()));
    QVERIFY(axisMin(view.yAxis()) > 0.0);
    QTest::qWait(30); // legend relayout and axis deletion are deferred to the event loop
    QVERIFY(view.grab().save(shotDir() + QStringLiteral("/spectrum-log.png")));

    // A full spectrum: harmonic cursors on both sides.
    SpectrumData full;
    full.runningSpeedHz = 25.0;
    full.harmonicCount = 2;
    SpectrumCurve c;
    c.name = QStringLiteral("full spectrum, station 2");
    for (int k = -400; k <= 400; ++k)
    {
      c.frequencyHz.push_back(0.25 * k);
      c.amplitude.push_back(0.05 + 30 * std::exp(-std::pow((0.25 * k - 25) / 0.5, 2)) +
                            10 * std::exp(-std::pow((0.25 * k + 25) / 0.5, 2)));
    }
    full.curves = { c };
    view.setLogAmplitude(false);
    view.setData(full);
    QCOMPARE(view.harmonicCursorCount(), 4);
    QVERIFY(view.xAxis()->titleText().contains(QStringLiteral("backward")));
    QCOMPARE(axisMin(view.xAxis()), -100.0);
    QTest::qWait(30); // legend relayout and axis deletion are deferred to the event loop
    QVERIFY(view.grab().save(shotDir() + QStringLiteral("/spectrum-full.png")));
  }

  void bodeSharesSpeedAxis()
  {
    BodeView view;
    VectorResponseData d;
    d.curves = { sdofCurve(2800.0, 0.05, 12.0, CurveOrigin::Measured),
                 sdofCurve(2900.0, 0.06, 11.0, CurveOrigin::Model) };
    view.setData(d);
    showAndShoot(view, QStringLiteral("bode"), QSize(900, 700));
    QCOMPARE(view.paneCount(), 2);
    QCOMPARE(view.amplitudeSeries(0)->count(), 120);
    QCOMPARE(view.amplitudeSeries(1)->at(10).y(), d.curves[1].amplitude[10]);
    // Phase lag passes 90 degrees at the critical speed (2800 rpm, point 55).
    RT_COMPARE_REL(view.phaseSeries(0)->at(55).y(), 90.0, 1e-9);
    // Zooming the amplitude pane zooms the phase pane in speed.
    wheelAt(view.chartView(0), view.plotAreaPx(0).center().toPoint(), 3);
    QCOMPARE(axisMin(view.xAxis(1)), axisMin(view.xAxis(0)));
    QCOMPARE(axisMax(view.xAxis(1)), axisMax(view.xAxis(0)));
    QVERIFY(axisMax(view.xAxis(1)) - axisMin(view.xAxis(1)) < 0.6 * (6000.0 - 50.0));
    QVERIFY(view.yAxis(1)->titleText().contains(QStringLiteral("deg")));
  }

  void polarPlotsLagAndAmplitude()
  {
    PolarView view;
    VectorResponseData d;
    d.curves = { sdofCurve(2800.0, 0.05, 12.0, CurveOrigin::Measured),
                 sdofCurve(2900.0, 0.06, 11.0, CurveOrigin::Model) };
    view.setData(d);
    showAndShoot(view, QStringLiteral("polar"), QSize(700, 700));
    QCOMPARE(view.curveSeries(0)->count(), 120);
    QCOMPARE(view.curveSeries(0)->at(55).x(), d.curves[0].phaseLagDeg[55]);
    QCOMPARE(view.curveSeries(0)->at(55).y(), d.curves[0].amplitude[55]);
    // The wheel zooms the radius only.
    const double r0 = axisMax(view.yAxis());
    wheelAt(view.chartView(), view.plotAreaPx().center().toPoint(), 1);
    RT_COMPARE_REL(axisMax(view.yAxis()), 0.8 * r0, 1e-9);
    QCOMPARE(axisMax(view.xAxis()), 360.0);
  }

  void campbellColoursByWhirl()
  {
    CampbellView view;
    CampbellData d;
    // Gyroscopic split of a first mode: forward rises, backward falls with speed.
    CampbellCurve fw, bw;
    fw.name = QStringLiteral("mode 1 FW");
    fw.whirl = WhirlDirection::Forward;
    bw.name = QStringLiteral("mode 1 BW");
    bw.whirl = WhirlDirection::Backward;
    for (int k = 0; k <= 60; ++k)
    {
      const double rpm = 100.0 * k;
      fw.speedRpm.push_back(rpm);
      bw.speedRpm.push_back(rpm);
      fw.frequencyHz.push_back(45.0 + 0.002 * rpm);
      bw.frequencyHz.push_back(45.0 - 0.002 * rpm);
    }
    d.curves = { fw, bw };
    d.orders = { 1.0, 2.0 };
    // 1x crossing of the forward branch: f = rpm/60 = 45 + 0.002 rpm  =>  rpm = 45 / (1/60 -
    // 0.002).
    const double crit = 45.0 / (1.0 / 60.0 - 0.002);
    d.criticalSpeeds = { { QStringLiteral("1F"), crit, crit / 60.0 } };
    view.setData(d);
    showAndShoot(view, QStringLiteral("campbell"));
    QCOMPARE(view.curveSeries(0)->pen().color(),
             CampbellView::whirlColour(WhirlDirection::Forward));
    QCOMPARE(view.curveSeries(1)->pen().color(),
             CampbellView::whirlColour(WhirlDirection::Backward));
    QVERIFY(view.curveSeries(0)->pen().color() != view.curveSeries(1)->pen().color());
    QCOMPARE(view.orderLineCount(), 2);
    QCOMPARE(view.criticalSpeedSeries()->count(), 1);
    QCOMPARE(view.criticalSpeedSeries()->at(0).x(), crit);
    QCOMPARE(view.curveSeries(1)->at(60).y(), 45.0 - 0.002 * 6000.0);
  }

  void waterfallColourMapAndLines()
  {
    WaterfallView view;
    WaterfallData d;
    for (int k = 0; k <= 200; ++k)
      d.frequencyHz.push_back(0.5 * k);
    for (int r = 0; r < 30; ++r)
    {
      const double rpm = 300.0 + 150.0 * r;
      d.rows.push_back(rpm);
      std::vector<double> a;
      for (double f : d.frequencyHz)
        a.push_back(0.1 + 20 * std::exp(-std::pow((f - rpm / 60) / 1.0, 2)) +
                    5 * std::exp(-std::pow((f - 45) / 1.5, 2)));
      d.amplitude.push_back(a);
    }
    view.setData(d);
    showAndShoot(view, QStringLiteral("waterfall-map"));
    QCOMPARE(view.colourMap().width(), 201);
    QCOMPARE(view.colourMap().height(), 30);
    // The brightest pixel is where the data's maximum is; row 0 is the image's bottom line.
    double aMax = 0;
    int rMax = 0, kMax = 0;
    for (int r = 0; r < 30; ++r)
      for (int k = 0; k <= 200; ++k)
        if (d.amplitude[r][k] > aMax)
        {
          aMax = d.amplitude[r][k];
          rMax = r;
          kMax = k;
        }
    QCOMPARE(view.colourMap().pixelColor(kMax, 29 - rMax), WaterfallView::colourFor(aMax, aMax));
    QVERIFY(WaterfallView::colourFor(aMax, aMax) != WaterfallView::colourFor(aMax / 1000, aMax));
    view.setMode(WaterfallView::Mode::OffsetLines);
    QCOMPARE(view.offsetLineCount(), 30);
    QTest::qWait(30); // legend relayout and axis deletion are deferred to the event loop
    QVERIFY(view.grab().save(shotDir() + QStringLiteral("/waterfall-lines.png")));
  }

  void modeShapeRealPartAtPhase()
  {
    ModeShapeView view;
    ModeShapeData d;
    d.title = QStringLiteral("Mode 2: 118.4 Hz, forward");
    const double L = 0.56;
    ModeShapeCurve c;
    c.name = QStringLiteral("mode 2");
    for (int i = 0; i <= 28; ++i)
    {
      const double z = L * i / 28.0;
      d.nodePositionsM.push_back(z);
      // Second pinned-pinned shape; forward circular whirl: y lags x by 90 degrees.
      c.x.push_back(std::sin(2 * kPi * z / L));
      c.y.push_back(std::complex<double>(0, -1) * std::sin(2 * kPi * z / L));
    }
    d.curves = { c };
    d.markers = { { QStringLiteral("bearing A"), 0.0 },
                  { QStringLiteral("disk 1"), 0.2 },
                  { QStringLiteral("disk 2"), 0.36 },
                  { QStringLiteral("bearing B"), L } };
    view.setData(d);
    view.setPhaseDeg(30.0);
    showAndShoot(view, QStringLiteral("mode-shape"));
    QCOMPARE(view.nodeSeries()->count(), 29);
    QCOMPARE(view.xPlaneSeries(0)->count(), 29);
    // Re(x e^{i 30 deg}) = cos 30 sin(..); Re(-i e^{i 30 deg}) sin(..) = sin 30 sin(..).
    const double s = std::sin(2 * kPi * (L * 7 / 28.0) / L);
    RT_COMPARE_REL(view.xPlaneSeries(0)->at(7).y(), std::cos(kPi / 6) * s, 1e-12);
    RT_COMPARE_REL(view.yPlaneSeries(0)->at(7).y(), std::sin(kPi / 6) * s, 1e-12);
    RT_COMPARE_REL(view.xPlaneSeries(0)->at(7).x(), 1e3 * L * 7 / 28.0, 1e-12);
    QVERIFY(view.xAxis()->titleText().contains(QStringLiteral("[mm]")));
  }

  void exportsPngSvgCsv()
  {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    BodeView view;
    VectorResponseData d;
    d.unit = QStringLiteral("µm");
    d.curves = { sdofCurve(2800.0, 0.05, 12.0, CurveOrigin::Measured) };
    view.setData(d);
    showAndShoot(view, QStringLiteral("bode-export"), QSize(800, 600));

    QString error;
    const QString png = dir.filePath(QStringLiteral("bode.png"));
    QVERIFY2(view.exportPng(png, &error), qPrintable(error));
    QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), view.size() * view.devicePixelRatioF());

    const QString svg = dir.filePath(QStringLiteral("bode.svg"));
    QVERIFY2(view.exportSvg(svg, &error), qPrintable(error));
    QSvgRenderer renderer(svg);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.viewBoxF(), QRectF(QPointF(0, 0), QSizeF(view.size())));
    QFile svgFile(svg);
    QVERIFY(svgFile.open(QIODevice::ReadOnly));
    const QByteArray svgText = svgFile.readAll();
    QVERIFY(svgText.contains("<svg"));
    QVERIFY(svgText.contains("Speed [rpm]"));

    const QString csv = dir.filePath(QStringLiteral("bode.csv"));
    QVERIFY2(view.exportCsv(csv, &error), qPrintable(error));
    const auto rows = parseCsv(csv);
    QCOMPARE(rows.size(), 121);
    QCOMPARE(rows[0].at(2), QStringLiteral("speed [rpm]"));
    QVERIFY(rows[0].at(3).contains(QStringLiteral("µm")));
    for (int k : { 0, 55, 119 })
    {
      QCOMPARE(rows[k + 1].at(2).toDouble(), d.curves[0].speedRpm[k]);
      RT_COMPARE_REL(rows[k + 1].at(3).toDouble(), d.curves[0].amplitude[k], 1e-11);
      RT_COMPARE_REL(rows[k + 1].at(4).toDouble(), d.curves[0].phaseLagDeg[k], 1e-11);
    }

    // A time trace exports the raw samples of the visible window.
    TimeTraceView trace;
    TimeTraceData td = sixChannelLog(1.0, 1000.0);
    trace.setData(td);
    showAndShoot(trace, QStringLiteral("time-trace-export"));
    const QString tcsv = dir.filePath(QStringLiteral("trace.csv"));
    QVERIFY2(trace.exportCsv(tcsv, &error), qPrintable(error));
    const auto trows = parseCsv(tcsv);
    QCOMPARE(trows.size(), 1 + 1000);
    QCOMPARE(trows[0].size(), 7);
    QCOMPARE(trows[501].at(0).toDouble(), 0.5);
    RT_COMPARE_REL(trows[501].at(3).toDouble(), td.channels[2].samples[500], 1e-11);

    // An unwritable path fails with a message naming the file; nothing is left behind.
    const QString bad = QStringLiteral("/nonexistent-dir/x.csv");
    QVERIFY(!view.exportCsv(bad, &error));
    QVERIFY2(error.contains(bad), qPrintable(error));
    QVERIFY(!view.exportPng(QStringLiteral("/nonexistent-dir/x.png"), &error));
    QVERIFY(!view.exportSvg(QStringLiteral("/nonexistent-dir/x.svg"), &error));
  }

  void axesNeverBuildMoreTicksThanPixels()
  {
    // Issue 9: Qt Charts builds one item per tick inside QValueAxis::setRange(). A view whose
    // axis showed 0..1 (empty data, a tick every 0.1 or 0.2) and is then given a 0..6000 Hz
    // spectrum or a 0..6000 rpm sweep must change the tick spacing with the range, not after
    // it; otherwise tens of thousands of ticks are built (the minutes-long freezes). The probe
    // counts ticks by Qt's own rule at every axis change; the budget is the chart's pixels.
    using rotortwin::test::TickBudgetProbe;
    auto expectWithinBudget = [](const TickBudgetProbe& probe, const char* step)
    {
      QVERIFY2(probe.violations().isEmpty(),
               qPrintable(QStringLiteral("%1: %2").arg(
                 QLatin1String(step), probe.violations().join(QLatin1String("; ")))));
    };

    // Spectrum: empty (axes 0..1), then a 12 kHz log's half spectrum up to 6 kHz (the CWRU
    // IR007 case: content up to 5 kHz), then empty again, then on a log amplitude axis.
    SpectrumView spectrum;
    showAndShoot(spectrum, QStringLiteral("ticks-spectrum-empty"));
    TickBudgetProbe spectrumProbe(&spectrum);
    SpectrumData wide;
    SpectrumCurve de;
    de.name = QStringLiteral("DE");
    for (int k = 0; k <= 7500; ++k)
    {
      const double f = 0.8 * k;
      de.frequencyHz.push_back(f);
      de.amplitude.push_back(0.01 + std::exp(-std::pow((f - 5000.0) / 20.0, 2)));
    }
    wide.curves = { de };
    spectrum.setData(wide);
    spectrumProbe.attach();
    QVERIFY(axisMax(spectrum.xAxis()) > 5000.0);
    expectWithinBudget(spectrumProbe, "empty spectrum, then 0..6 kHz");
    spectrum.setData(SpectrumData{});
    spectrumProbe.attach();
    QCOMPARE(axisMax(spectrum.xAxis()), 1.0);
    expectWithinBudget(spectrumProbe, "0..6 kHz spectrum, then empty");
    spectrum.setLogAmplitude(true);
    spectrum.setData(wide);
    spectrumProbe.attach();
    expectWithinBudget(spectrumProbe, "log amplitude");
    // Zoomed far out with the wheel (60 notches, a factor 0.8^-60 = 6.5e5 in each direction).
    for (int k = 0; k < 60; ++k)
      wheelAt(spectrum.chartView(), spectrum.plotAreaPx().center().toPoint(), -1);
    expectWithinBudget(spectrumProbe, "spectrum zoomed out");
    // Zoomed far in on a rubber band of 6 x 6 pixels, ten times.
    for (int k = 0; k < 10; ++k)
    {
      const QPoint c = spectrum.plotAreaPx().center().toPoint();
      QTest::mousePress(spectrum.chartView()->viewport(), Qt::LeftButton, {}, c);
      QTest::mouseMove(spectrum.chartView()->viewport(), c + QPoint(6, 6));
      QTest::mouseRelease(spectrum.chartView()->viewport(), Qt::LeftButton, {}, c + QPoint(6, 6));
    }
    expectWithinBudget(spectrumProbe, "spectrum zoomed in");
    QVERIFY(spectrumProbe.worstRatio() > 0.0); // the probe saw the axes

    // Bode: empty, then a 50..6000 rpm sweep; the phase axis keeps 90 degree ticks until that
    // would be too many, so zooming its pane out (Ctrl: y only) by 40 notches stays bounded.
    BodeView bode;
    showAndShoot(bode, QStringLiteral("ticks-bode-empty"), QSize(900, 700));
    TickBudgetProbe bodeProbe(&bode);
    VectorResponseData vectors;
    vectors.curves = { sdofCurve(2800.0, 0.05, 12.0, CurveOrigin::Measured) };
    bode.setData(vectors);
    bodeProbe.attach();
    expectWithinBudget(bodeProbe, "empty Bode, then 50..6000 rpm");
    if (auto* phase = qobject_cast<QValueAxis*>(bode.yAxis(1)))
    {
      QCOMPARE(phase->tickType(), QValueAxis::TicksDynamic);
      QCOMPARE(phase->tickInterval(), 90.0);
    }
    for (int k = 0; k < 40; ++k)
      wheelAt(bode.chartView(1), bode.plotAreaPx(1).center().toPoint(), -1, Qt::ControlModifier);
    QVERIFY(axisMax(bode.yAxis(1)) - axisMin(bode.yAxis(1)) > 1e6);
    expectWithinBudget(bodeProbe, "Bode phase zoomed out");

    // Campbell: empty, then 0..6000 rpm and 0..60 Hz.
    CampbellView campbell;
    showAndShoot(campbell, QStringLiteral("ticks-campbell-empty"));
    TickBudgetProbe campbellProbe(&campbell);
    CampbellData modes;
    CampbellCurve fw;
    fw.name = QStringLiteral("mode 1 FW");
    fw.whirl = WhirlDirection::Forward;
    for (int k = 0; k <= 60; ++k)
    {
      fw.speedRpm.push_back(100.0 * k);
      fw.frequencyHz.push_back(45.0 + 0.002 * 100.0 * k);
    }
    modes.curves = { fw };
    modes.orders = { 1.0 };
    campbell.setData(modes);
    campbellProbe.attach();
    expectWithinBudget(campbellProbe, "empty Campbell, then 0..6000 rpm");

    // Time trace: empty, then 60 s of six channels, then a double click (reset) after a zoom.
    TimeTraceView trace;
    showAndShoot(trace, QStringLiteral("ticks-trace-empty"));
    TickBudgetProbe traceProbe(&trace);
    trace.setData(sixChannelLog(60.0, 1000.0));
    traceProbe.attach();
    expectWithinBudget(traceProbe, "empty trace, then 60 s");
  }

  void exportsHoldTheWholeLegendAndOnlyTheCharts()
  {
    // As found: a Bode of four probes from two runs whose names are long (the run names carry
    // what differs), exported from a window of ordinary size; then an orbit view, whose PNG
    // held the station chooser above the chart. Every legend name must be in the SVG in full
    // (not "X1 m..."), inside the picture, and the PNG must have no ink on its border (a cut
    // legend leaves some).
    QTemporaryDir dir;
    BodeView bode;
    VectorResponseData d;
    for (int run = 0; run < 2; ++run)
      for (const char* probe : { "X1 inboard", "Y1 inboard", "X2 outboard", "Y2 outboard" })
      {
        VectorCurve c = sdofCurve(2800.0 + 100 * run, 0.05, 12.0, CurveOrigin::Model);
        c.name = QStringLiteral("%1 Unbalance #%2 (B1 outboard kxx 2.5e+06 N/m, 20:41:0%3)")
                   .arg(QLatin1String(probe))
                   .arg(run + 1)
                   .arg(run);
        d.curves.push_back(c);
      }
    bode.setData(d);
    showAndShoot(bode, QStringLiteral("bode-long-legend"), QSize(760, 460));
    QTest::qWait(30);
    qInfo("on screen, the amplitude legend reads in full: %s",
          bode.legendReadsInFull(0) ? "yes" : "no");
    QString error;
    std::vector<QSizeF> shown;
    for (int p = 0; p < bode.paneCount(); ++p)
      shown.push_back(bode.chart(p)->size());
    const QString svg = dir.filePath(QStringLiteral("bode.svg"));
    QVERIFY2(bode.exportSvg(svg, &error), qPrintable(error));
    const auto texts = svgTexts(svg);
    QVERIFY(!texts.empty());
    const QSizeF box = QSvgRenderer(svg).viewBoxF().size();
    for (const VectorCurve& c : d.curves)
    {
      const auto it = std::find_if(
        texts.begin(), texts.end(), [&](const SvgText& t) { return t.text == c.name; });
      QVERIFY2(it != texts.end(),
               qPrintable(QStringLiteral("%1 not in the SVG in full").arg(c.name)));
      QVERIFY2(it->at.x() >= 0 && it->at.y() >= 0 && it->at.x() < box.width() &&
                 it->at.y() <= box.height(),
               qPrintable(c.name));
    }
    for (const SvgText& t : texts)
      QVERIFY2(!t.text.endsWith(QStringLiteral("...")) && !t.text.contains(QChar(0x2026)),
               qPrintable(t.text));
    const QString png = dir.filePath(QStringLiteral("bode.png"));
    QVERIFY2(bode.exportPng(png, &error), qPrintable(error));
    const QImage image(png);
    QCOMPARE(image.size(), bode.size() * bode.devicePixelRatioF());
    QVERIFY(!inkOnBorder(image));
    QVERIFY(image.save(shotDir() + QStringLiteral("/bode-long-legend-export.png")));
    const QString pdf = shotDir() + QStringLiteral("/bode-long-legend-export.pdf");
    QVERIFY2(bode.exportPdf(pdf, &error), qPrintable(error));
    QFile pdfFile(pdf);
    QVERIFY(pdfFile.open(QIODevice::ReadOnly));
    QVERIFY(pdfFile.read(5) == "%PDF-");
    // The view on screen is as it was before the export: same chart sizes, legend shown, and a
    // second export gives the same picture.
    for (int p = 0; p < bode.paneCount(); ++p)
      QCOMPARE(bode.chart(p)->size(), shown[p]);
    QVERIFY(bode.chart(0)->legend()->isVisible());
    const QString again = dir.filePath(QStringLiteral("bode-again.png"));
    QVERIFY2(bode.exportPng(again, &error), qPrintable(error));
    QVERIFY(QImage(again) == image);

    // The orbit view's PNG is its chart only: the height of the chart, not of the view with its
    // station chooser.
    OrbitView orbit;
    OrbitData od;
    for (int s = 0; s < 3; ++s)
    {
      OrbitCurve c;
      c.name = QStringLiteral("station %1 1x").arg(s + 1);
      c.group = QStringLiteral("z = 0.%1 m").arg(s + 1);
      c.filtered = true;
      for (int k = 0; k <= 180; ++k)
      {
        c.x.push_back(40 * std::cos(2 * kPi * k / 180.0));
        c.y.push_back(25 * std::sin(2 * kPi * k / 180.0));
      }
      od.curves.push_back(c);
    }
    orbit.setData(od);
    showAndShoot(orbit, QStringLiteral("orbit-export-view"), QSize(800, 600));
    const QString opng = dir.filePath(QStringLiteral("orbit.png"));
    QVERIFY2(orbit.exportPng(opng, &error), qPrintable(error));
    const QImage oimage(opng);
    QVERIFY(orbit.chartView()->height() < orbit.height());
    QCOMPARE(oimage.height(), qRound(orbit.chartView()->height() * orbit.devicePixelRatioF()));
    QVERIFY(!inkOnBorder(oimage));
    QVERIFY(oimage.save(shotDir() + QStringLiteral("/orbit-export.png")));
  }

  void hiddenChartRendersWithWholeAxisLabels()
  {
    // As found in the report: the Campbell view on a tab never shown, rendered at the report's
    // size. Its speed labels read "200 / 0" (wrapped in two) for 2000 rpm. Each tick label must
    // be one text run of the whole number.
    CampbellView view;
    CampbellData d;
    d.minSpeedRpm = 0.0;
    d.maxSpeedRpm = 6000.0;
    CampbellCurve c;
    c.whirl = WhirlDirection::Forward;
    for (int k = 0; k <= 60; ++k)
    {
      c.speedRpm.push_back(100.0 * k);
      c.frequencyHz.push_back(27.0 + 0.001 * 100.0 * k);
    }
    d.curves = { c };
    d.orders = { 1.0, 2.0 };
    view.setData(d);
    view.resize(300, 200); // as a page of a tab widget that was never shown
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("campbell.svg"));
    {
      QSvgGenerator gen;
      gen.setFileName(svg);
      gen.setSize(QSize(900, 460));
      gen.setViewBox(QRect(0, 0, 900, 460));
      QPainter painter(&gen);
      view.renderCharts(&painter, QRectF(0, 0, 900, 460));
    }
    QStringList texts;
    for (const SvgText& t : svgTexts(svg))
      texts << t.text;
    QVERIFY2(texts.contains(QStringLiteral("2000")), qPrintable(texts.join(QLatin1Char('|'))));
    QVERIFY2(texts.contains(QStringLiteral("4000")), qPrintable(texts.join(QLatin1Char('|'))));
    QVERIFY2(!texts.contains(QStringLiteral("200")), qPrintable(texts.join(QLatin1Char('|'))));
    const QImage image = view.renderChartsImage(QSize(900, 460), 1.0);
    QVERIFY(image.save(shotDir() + QStringLiteral("/campbell-report-size.png")));
  }

  void peakAndCampbellLabelsDoNotOverlap()
  {
    // As found: spectra of a measured probe and its model (the model 0.95 of the measured) with
    // peaks 0.5 Hz apart, and Campbell critical speeds 20 rpm apart: the labels were drawn on
    // top of each other. No two visible labels may overlap; the highest peak keeps its label.
    SpectrumView spectrum;
    SpectrumData sd;
    sd.runningSpeedHz = 20.0;
    sd.harmonicCount = 6;
    sd.peakLabelCount = 6;
    for (int curve = 0; curve < 2; ++curve)
    {
      SpectrumCurve c;
      c.name = curve == 0 ? QStringLiteral("X1") : QStringLiteral("X1 model");
      c.origin = curve == 0 ? CurveOrigin::Measured : CurveOrigin::Model;
      for (int k = 0; k <= 1600; ++k)
      {
        const double f = 0.125 * k;
        double a = 0.05;
        for (auto [fp, ap] : { std::pair{ 20.0, 30.0 },
                               { 20.5, 28.0 },
                               { 40.0, 9.0 },
                               { 41.0, 8.0 },
                               { 60.0, 3.0 } })
          a += ap * std::exp(-std::pow((f - fp) / 0.2, 2));
        c.frequencyHz.push_back(f);
        c.amplitude.push_back((curve == 0 ? 1.0 : 0.95) * a);
      }
      sd.curves.push_back(c);
    }
    spectrum.setData(sd);
    showAndShoot(spectrum, QStringLiteral("spectrum-labels"), QSize(700, 420));
    QTest::qWait(30);
    auto labels = visibleLabels(spectrum.chart());
    QVERIFY(labels.size() >= 3);
    const QString highest = QStringLiteral("%1 Hz").arg(20.0, 0, 'f', 2);
    QVERIFY(std::any_of(
      labels.begin(), labels.end(), [&](const auto& l) { return l.first.startsWith(highest); }));
    for (std::size_t i = 0; i < labels.size(); ++i)
      for (std::size_t j = i + 1; j < labels.size(); ++j)
        QVERIFY2(!labels[i].second.intersects(labels[j].second),
                 qPrintable(labels[i].first + QStringLiteral(" over ") + labels[j].first));
    // Zoomed in, the labels are laid out again, still apart.
    wheelAt(spectrum.chartView(), spectrum.plotAreaPx().center().toPoint(), 2, Qt::ShiftModifier);
    QCoreApplication::processEvents();
    labels = visibleLabels(spectrum.chart());
    for (std::size_t i = 0; i < labels.size(); ++i)
      for (std::size_t j = i + 1; j < labels.size(); ++j)
        QVERIFY2(!labels[i].second.intersects(labels[j].second),
                 qPrintable(labels[i].first + QStringLiteral(" over ") + labels[j].first));
    QVERIFY(spectrum.grab().save(shotDir() + QStringLiteral("/spectrum-labels-zoomed.png")));

    CampbellView campbell;
    CampbellData cd;
    cd.minSpeedRpm = 0.0;
    cd.maxSpeedRpm = 6000.0;
    for (int m = 0; m < 2; ++m)
    {
      CampbellCurve c;
      c.whirl = m == 0 ? WhirlDirection::Backward : WhirlDirection::Forward;
      for (int k = 0; k <= 60; ++k)
      {
        c.speedRpm.push_back(100.0 * k);
        c.frequencyHz.push_back(27.0 + (m == 0 ? -1.0 : 1.0) * 0.0002 * 100.0 * k);
      }
      cd.curves.push_back(c);
    }
    cd.orders = { 1.0, 2.0 };
    for (double rpm : { 1600.0, 1620.0, 1640.0, 1660.0, 1680.0, 830.0, 840.0 })
      cd.criticalSpeeds.push_back({ QStringLiteral("1x"), rpm, rpm / 60.0 });
    campbell.setData(cd);
    showAndShoot(campbell, QStringLiteral("campbell-labels"), QSize(700, 420));
    QTest::qWait(30);
    const auto clabels = visibleLabels(campbell.chart());
    QVERIFY(clabels.size() >= 2);
    for (std::size_t i = 0; i < clabels.size(); ++i)
      for (std::size_t j = i + 1; j < clabels.size(); ++j)
        QVERIFY2(!clabels[i].second.intersects(clabels[j].second),
                 qPrintable(clabels[i].first + QStringLiteral(" over ") + clabels[j].first));
  }

  void timeTraceHasOneAxisPerUnit()
  {
    // As found: probe displacements in µm and the keyphasor in V on one axis titled
    // "Signal [see legend]". Each unit gets its chart, titled with its quantity and unit, on
    // one time axis.
    TimeTraceView view;
    TimeTraceData d = sixChannelLog(2.0, 1000.0);
    d.quantity = QStringLiteral("Signal");
    TraceChannel kp;
    kp.name = QStringLiteral("keyphasor");
    kp.unit = QStringLiteral("V");
    kp.sampleRateHz = 1000.0;
    for (int k = 0; k < 2000; ++k)
      kp.samples.push_back(k % 41 < 3 ? -8.0 : -1.0);
    d.channels.push_back(kp);
    view.setData(d);
    showAndShoot(view, QStringLiteral("time-trace-units"), QSize(900, 620));
    QCOMPARE(view.shownPaneCount(), 2);
    QCOMPARE(view.yAxis(0)->titleText(), QStringLiteral("Displacement [µm]"));
    QCOMPARE(view.yAxis(1)->titleText(), QStringLiteral("Voltage [V]"));
    QCOMPARE(view.paneOfChannel(6), 1);
    QCOMPARE(legendNames(view.chart(1)), QStringList{ QStringLiteral("keyphasor [V]") });
    QVERIFY(!legendNames(view.chart(0)).contains(QStringLiteral("keyphasor [V]")));
    for (int p = 0; p < 2; ++p)
      QVERIFY(!view.yAxis(p)->titleText().contains(QStringLiteral("see legend")));
    // The home range of each axis spans its own unit's samples (-8..-1 V with 5 % padding).
    RT_COMPARE_REL(axisMin(view.yAxis(1)), -8.0 - 0.35, 1e-9);
    RT_COMPARE_REL(axisMax(view.yAxis(1)), -1.0 + 0.35, 1e-9);
    // A wheel notch in the lower chart zooms time in both.
    wheelAt(view.chartView(1), view.plotAreaPx(1).center().toPoint(), 1, Qt::ShiftModifier);
    QCOMPARE(axisMin(view.xAxis(0)), axisMin(view.xAxis(1)));
    QCOMPARE(axisMax(view.xAxis(0)), axisMax(view.xAxis(1)));
    QVERIFY(axisMax(view.xAxis(0)) - axisMin(view.xAxis(0)) < 1.9);
    // One unit again: the second chart goes away.
    view.setData(sixChannelLog(1.0, 1000.0));
    QCOMPARE(view.shownPaneCount(), 1);
    QVERIFY(view.chartView(1)->isHidden());
  }

  void emptyAndBadDataDoNotCrash()
  {
    // NaN samples, empty curves and mismatched lengths: the views draw what is valid.
    TimeTraceView trace;
    TimeTraceData td;
    td.channels.push_back(
      TraceChannel{ QStringLiteral("bad"), QStringLiteral("V"), 0.0, 0.0, { 1, 2 } });
    td.channels.push_back(
      TraceChannel{ QStringLiteral("nan"), QStringLiteral("V"), 100.0, 0.0, { 1, NAN, 3 } });
    trace.setData(td);
    trace.show();
    QCOMPARE(trace.channelSeries(0)->count(), 0);
    SpectrumView spectrum;
    SpectrumData sd;
    sd.curves.push_back(SpectrumCurve{ QStringLiteral("short"), { 1, 2, 3 }, { 1 } });
    spectrum.setData(sd);
    spectrum.setLogAmplitude(true);
    QCOMPARE(spectrum.curveSeries(0)->count(), 1);
    WaterfallView waterfall;
    waterfall.setData(WaterfallData{});
    QVERIFY(waterfall.colourMap().isNull());
    OrbitView orbit;
    orbit.setData(OrbitData{});
    QCOMPARE(orbit.chart()->series().size(), 0);
  }
};

QTEST_MAIN(ChartViewsTest)
#include "ChartViewsTest.moc"
