#include "views/ChartViewBase.h"

#include "views/AxisTicks.h"
#include "views/ChartPane.h"

#include <QAbstractAxis>
#include <QAbstractSeries>
#include <QChart>
#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QGuiApplication>
#include <QImageWriter>
#include <QLegend>
#include <QLegendMarker>
#include <QLogValueAxis>
#include <QMenu>
#include <QMessageBox>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QPolarChart>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::views
{

namespace
{

/// Property set on series added with inLegend = false.
constexpr const char* kHiddenInLegend = "rotortwinHiddenInLegend";
/// Legend font and place as shown, kept on the legend while an export lays it out otherwise.
constexpr const char* kSavedLegendFont = "rotortwinSavedLegendFont";
constexpr const char* kSavedLegendAlignment = "rotortwinSavedLegendAlignment";
constexpr const char* kSavedChartSize = "rotortwinSavedChartSize";
constexpr const char* kSavedLegendVisible = "rotortwinSavedLegendVisible";

bool isLog(const QAbstractAxis* axis)
{
  return axis && axis->type() == QAbstractAxis::AxisTypeLogValue;
}

/// Range of an axis in its linear drawing domain (log10 for log axes).
void linearRange(const QAbstractAxis* axis, double& lo, double& hi)
{
  lo = 0.0;
  hi = 1.0;
  if (auto* v = qobject_cast<const QValueAxis*>(axis))
  {
    lo = v->min();
    hi = v->max();
  }
  else if (auto* l = qobject_cast<const QLogValueAxis*>(axis))
  {
    lo = std::log10(std::max(l->min(), 1e-300));
    hi = std::log10(std::max(l->max(), 1e-300));
  }
}

/// Widest range a log axis may show (decades): Qt Charts draws a tick per decade.
constexpr double kMaxLogDecades = 60.0;

double toLinear(const QAbstractAxis* axis, double value)
{
  return isLog(axis) ? std::log10(std::max(value, 1e-300)) : value;
}

double fromLinear(const QAbstractAxis* axis, double value)
{
  return isLog(axis) ? std::pow(10.0, value) : value;
}

bool failWith(QString* error, const QString& message)
{
  if (error)
    *error = message;
  return false;
}

} // namespace

ChartViewBase::ChartViewBase(QWidget* parent)
  : QWidget(parent)
  , m_layout(new QVBoxLayout(this))
{
  m_layout->setContentsMargins(0, 0, 0, 0);
  m_layout->setSpacing(0);
  // Small enough for a dock at 1280 x 800, large enough for axes, labels and a legend.
  setMinimumSize(200, 140);
}

ChartViewBase::~ChartViewBase() = default;

QSize ChartViewBase::sizeHint() const
{
  return { 480, 200 + 140 * std::max(1, paneCount()) };
}

void ChartViewBase::addControlRow(QWidget* row)
{
  m_layout->insertWidget(0, row);
}

int ChartViewBase::paneCount() const
{
  return static_cast<int>(m_panes.size());
}

QChart* ChartViewBase::chart(int pane) const
{
  return m_panes.at(pane)->chart();
}

QChartView* ChartViewBase::chartView(int pane) const
{
  return m_panes.at(pane);
}

QAbstractAxis* ChartViewBase::xAxis(int pane) const
{
  const auto axes = chart(pane)->axes(Qt::Horizontal);
  if (auto* polar = qobject_cast<QPolarChart*>(chart(pane)))
  {
    const auto angular = polar->axes(QPolarChart::PolarOrientationAngular);
    return angular.isEmpty() ? nullptr : angular.first();
  }
  return axes.isEmpty() ? nullptr : axes.first();
}

QAbstractAxis* ChartViewBase::yAxis(int pane) const
{
  if (auto* polar = qobject_cast<QPolarChart*>(chart(pane)))
  {
    const auto radial = polar->axes(QPolarChart::PolarOrientationRadial);
    return radial.isEmpty() ? nullptr : radial.first();
  }
  const auto axes = chart(pane)->axes(Qt::Vertical);
  return axes.isEmpty() ? nullptr : axes.first();
}

AxisRange ChartViewBase::visibleRange(int pane) const
{
  AxisRange r;
  linearRange(xAxis(pane), r.xMin, r.xMax);
  linearRange(yAxis(pane), r.yMin, r.yMax);
  r.xMin = fromLinear(xAxis(pane), r.xMin);
  r.xMax = fromLinear(xAxis(pane), r.xMax);
  r.yMin = fromLinear(yAxis(pane), r.yMin);
  r.yMax = fromLinear(yAxis(pane), r.yMax);
  return r;
}

QRectF ChartViewBase::plotAreaPx(int pane) const
{
  const QChartView* view = chartView(pane);
  const QRectF sceneRect = chart(pane)->mapToScene(chart(pane)->plotArea()).boundingRect();
  return QRectF(view->mapFromScene(sceneRect.topLeft()),
                view->mapFromScene(sceneRect.bottomRight()));
}

QPointF ChartViewBase::valueAt(int pane, QPointF px) const
{
  const QRectF area = plotAreaPx(pane);
  double x0, x1, y0, y1;
  linearRange(xAxis(pane), x0, x1);
  linearRange(yAxis(pane), y0, y1);
  const double fx = (px.x() - area.left()) / std::max(area.width(), 1.0);
  const double fy = (area.bottom() - px.y()) / std::max(area.height(), 1.0);
  return { fromLinear(xAxis(pane), x0 + fx * (x1 - x0)),
           fromLinear(yAxis(pane), y0 + fy * (y1 - y0)) };
}

QPointF ChartViewBase::pixelAt(int pane, QPointF value) const
{
  const QRectF area = plotAreaPx(pane);
  double x0, x1, y0, y1;
  linearRange(xAxis(pane), x0, x1);
  linearRange(yAxis(pane), y0, y1);
  const double fx = (toLinear(xAxis(pane), value.x()) - x0) / (x1 - x0);
  const double fy = (toLinear(yAxis(pane), value.y()) - y0) / (y1 - y0);
  return { area.left() + fx * area.width(), area.bottom() - fy * area.height() };
}

void ChartViewBase::resetZoom()
{
  for (int p = 0; p < paneCount(); ++p)
  {
    setVisibleRange(p, m_home[p]);
    notifyRangeChanged(p);
  }
}

void ChartViewBase::zoomAt(int pane, QPointF centrePx, double factor, bool xOnly, bool yOnly)
{
  if (!(factor > 0.0))
    return;
  QAbstractAxis* ax = xAxis(pane);
  QAbstractAxis* ay = yAxis(pane);
  double x0, x1, y0, y1;
  linearRange(ax, x0, x1);
  linearRange(ay, y0, y1);
  if (zoomsRadiusOnly(pane))
  {
    setAxisRange(pane, ay, y0, y0 + (y1 - y0) * factor);
    notifyRangeChanged(pane);
    return;
  }
  const QRectF area = plotAreaPx(pane);
  const double fx =
    std::clamp((centrePx.x() - area.left()) / std::max(area.width(), 1.0), 0.0, 1.0);
  const double fy =
    std::clamp((area.bottom() - centrePx.y()) / std::max(area.height(), 1.0), 0.0, 1.0);
  if (!yOnly)
  {
    const double c = x0 + fx * (x1 - x0);
    setAxisRange(pane, ax, c - (c - x0) * factor, c + (x1 - c) * factor);
  }
  if (!xOnly)
  {
    const double c = y0 + fy * (y1 - y0);
    setAxisRange(pane, ay, c - (c - y0) * factor, c + (y1 - c) * factor);
  }
  syncLinkedX(pane);
  notifyRangeChanged(pane);
}

void ChartViewBase::zoomToRect(int pane, const QRectF& rectPx)
{
  if (zoomsRadiusOnly(pane))
  {
    // A rubber band on a polar chart: zoom the radius to the band's farthest corner.
    const QRectF area = plotAreaPx(pane);
    const QPointF c = area.center();
    double far = 0.0;
    for (const QPointF& p :
         { rectPx.topLeft(), rectPx.topRight(), rectPx.bottomLeft(), rectPx.bottomRight() })
      far = std::max(far, std::hypot(p.x() - c.x(), p.y() - c.y()));
    zoomAt(pane, c, far / (0.5 * std::min(area.width(), area.height())));
    return;
  }
  const QPointF a = valueAt(pane, rectPx.bottomLeft());
  const QPointF b = valueAt(pane, rectPx.topRight());
  QAbstractAxis* ax = xAxis(pane);
  QAbstractAxis* ay = yAxis(pane);
  setAxisRange(pane, ax, toLinear(ax, a.x()), toLinear(ax, b.x()));
  setAxisRange(pane, ay, toLinear(ay, a.y()), toLinear(ay, b.y()));
  syncLinkedX(pane);
  notifyRangeChanged(pane);
}

void ChartViewBase::panBy(int pane, QPointF deltaPx)
{
  if (zoomsRadiusOnly(pane))
    return;
  QAbstractAxis* ax = xAxis(pane);
  QAbstractAxis* ay = yAxis(pane);
  const QRectF area = plotAreaPx(pane);
  double x0, x1, y0, y1;
  linearRange(ax, x0, x1);
  linearRange(ay, y0, y1);
  const double dx = -deltaPx.x() / std::max(area.width(), 1.0) * (x1 - x0);
  const double dy = deltaPx.y() / std::max(area.height(), 1.0) * (y1 - y0);
  setAxisRange(pane, ax, x0 + dx, x1 + dx);
  setAxisRange(pane, ay, y0 + dy, y1 + dy);
  syncLinkedX(pane);
  notifyRangeChanged(pane);
}

void ChartViewBase::syncLinkedX(int sourcePane)
{
  if (!m_linkedX)
    return;
  double x0, x1;
  linearRange(xAxis(sourcePane), x0, x1);
  for (int p = 0; p < paneCount(); ++p)
    if (p != sourcePane)
    {
      setAxisRange(p, xAxis(p), x0, x1);
      notifyRangeChanged(p);
    }
}

bool ChartViewBase::exportPng(const QString& path, QString* error) const
{
  const QImage image = const_cast<ChartViewBase*>(this)->renderChartsImage();
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return failWith(error, tr("Cannot write %1: %2").arg(path, file.errorString()));
  if (!image.save(&file, "PNG"))
    return failWith(error, tr("Cannot encode the PNG image %1").arg(path));
  if (!file.commit())
    return failWith(error, tr("Cannot write %1: %2").arg(path, file.errorString()));
  return true;
}

bool ChartViewBase::exportSvg(const QString& path, QString* error) const
{
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return failWith(error, tr("Cannot write %1: %2").arg(path, file.errorString()));
  {
    const QSize size = chartsSize();
    QSvgGenerator svg;
    svg.setOutputDevice(&file);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setResolution(logicalDpiX());
    svg.setTitle(windowTitle().isEmpty() ? QStringLiteral("RotorTwin chart") : windowTitle());
    svg.setDescription(QStringLiteral("Exported by RotorTwin"));
    QPainter painter(&svg);
    painter.setRenderHint(QPainter::Antialiasing);
    const_cast<ChartViewBase*>(this)->renderCharts(&painter, QRectF(QPointF(0, 0), size));
  }
  if (!file.commit())
    return failWith(error, tr("Cannot write %1: %2").arg(path, file.errorString()));
  return true;
}

bool ChartViewBase::exportPdf(const QString& path, QString* error) const
{
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return failWith(error, tr("Cannot write %1: %2").arg(path, file.errorString()));
  {
    // One point per logical pixel: the page is the charts' size at 72 dpi.
    const QSize size = chartsSize();
    QPdfWriter pdf(&file);
    pdf.setResolution(72);
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setPageSize(QPageSize(QSizeF(size), QPageSize::Point, QString(), QPageSize::ExactMatch));
    pdf.setTitle(windowTitle().isEmpty() ? QStringLiteral("RotorTwin chart") : windowTitle());
    pdf.setCreator(QStringLiteral("RotorTwin"));
    QPainter painter(&pdf);
    painter.setRenderHint(QPainter::Antialiasing);
    const_cast<ChartViewBase*>(this)->renderCharts(&painter, QRectF(QPointF(0, 0), size));
  }
  if (!file.commit())
    return failWith(error, tr("Cannot write %1: %2").arg(path, file.errorString()));
  return true;
}

QSize ChartViewBase::chartsSize() const
{
  int height = 0;
  for (ChartPane* pane : m_panes)
    if (!pane->isHidden())
      height += pane->height();
  return { width(), std::max(height, 1) };
}

namespace
{
/// A legend entry as an export draws it when Qt's legend cannot show every name in full.
struct LegendEntry
{
  QString name;
  QPen pen;
  QBrush brush;
};

constexpr double kLegendPadPx = 6.0;
constexpr double kLegendMarkPx = 10.0;

/// Columns of equal width across the chart, as many as the longest name allows, in rows.
QSizeF legendBlockSize(const std::vector<LegendEntry>& entries, double width, const QFont& font)
{
  const QFontMetricsF fm(font);
  double longest = 0.0;
  for (const LegendEntry& e : entries)
    longest = std::max(longest, fm.horizontalAdvance(e.name));
  const double column = kLegendMarkPx + 2 * kLegendPadPx + longest;
  const int columns = std::max(1, static_cast<int>((width - 2 * kLegendPadPx) / column));
  const int rows = static_cast<int>((entries.size() + columns - 1) / columns);
  return { width, rows * (fm.height() + 2) + 2 * kLegendPadPx };
}

void drawLegendBlock(QPainter* painter,
                     const QRectF& rect,
                     const std::vector<LegendEntry>& entries,
                     const QFont& font)
{
  const QFontMetricsF fm(font);
  double longest = 0.0;
  for (const LegendEntry& e : entries)
    longest = std::max(longest, fm.horizontalAdvance(e.name));
  const double column = kLegendMarkPx + 2 * kLegendPadPx + longest;
  const int columns = std::max(1, static_cast<int>((rect.width() - 2 * kLegendPadPx) / column));
  const double line = fm.height() + 2;
  painter->save();
  painter->setFont(font);
  for (std::size_t i = 0; i < entries.size(); ++i)
  {
    const double x = rect.left() + kLegendPadPx + (i % columns) * column;
    const double y = rect.top() + kLegendPadPx + (i / columns) * line;
    painter->setPen(entries[i].pen);
    painter->setBrush(entries[i].brush);
    painter->drawRect(QRectF(x, y + (line - kLegendMarkPx) / 2, kLegendMarkPx, kLegendMarkPx));
    painter->setPen(QColor(40, 40, 40));
    painter->drawText(QRectF(x + kLegendMarkPx + kLegendPadPx, y, longest + 2, line),
                      Qt::AlignLeft | Qt::AlignVCenter,
                      entries[i].name);
  }
  painter->restore();
}
} // namespace

void ChartViewBase::renderCharts(QPainter* painter, const QRectF& target)
{
  // Each shown pane gets the share of the target height it has on screen (equal shares while
  // the view was never laid out).
  double total = 0.0;
  int shown = 0;
  for (ChartPane* pane : m_panes)
    if (!pane->isHidden())
    {
      total += pane->height();
      ++shown;
    }
  double top = target.top();
  for (int p = 0; p < paneCount(); ++p)
  {
    ChartPane* pane = m_panes[p];
    if (pane->isHidden())
      continue;
    const double share = total > shown ? pane->height() / total : 1.0 / shown;
    const QRectF rect(target.left(), top, target.width(), target.height() * share);
    top = rect.bottom();
    layoutChartFor(p, rect.size());
    QRectF chartRect = rect;
    std::vector<LegendEntry> entries;
    QFont legendFont;
    QRectF block;
    if (!legendReadsInFull(p))
    {
      // No place of Qt's legend shows every name in full (it elides them): the chart is drawn
      // without it and the names are listed in full below the chart.
      QLegend* legend = chart(p)->legend();
      legendFont = legend->font();
      for (QLegendMarker* m : legend->markers())
        if (!(m->series() && m->series()->property(kHiddenInLegend).toBool()))
          entries.push_back({ m->label(), m->pen(), m->brush() });
      restoreChartLayout(p);
      const QSizeF size = legendBlockSize(entries, rect.width(), legendFont);
      chartRect.setHeight(std::max(rect.height() * 0.4, rect.height() - size.height()));
      block =
        QRectF(rect.left(), chartRect.bottom(), rect.width(), rect.bottom() - chartRect.bottom());
      layoutChartFor(p, chartRect.size(), true);
    }
    QGraphicsScene* scene = chart(p)->scene();
    scene->render(
      painter, chartRect, QRectF(chart(p)->pos(), chartRect.size()), Qt::IgnoreAspectRatio);
    if (!entries.empty())
    {
      painter->fillRect(block, Qt::white);
      drawLegendBlock(painter, block, entries, legendFont);
    }
    restoreChartLayout(p);
  }
}

QImage ChartViewBase::renderChartsImage(QSize size, qreal devicePixelRatio)
{
  if (size.isEmpty())
    size = chartsSize();
  if (!(devicePixelRatio > 0.0))
    devicePixelRatio = devicePixelRatioF();
  QImage image(size * devicePixelRatio, QImage::Format_ARGB32_Premultiplied);
  image.setDevicePixelRatio(devicePixelRatio);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  renderCharts(&painter, QRectF(QPointF(0, 0), QSizeF(size)));
  return image;
}

bool ChartViewBase::exportCsv(const QString& path, QString* error) const
{
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
    return failWith(error, tr("Cannot write %1: %2").arg(path, file.errorString()));
  const QByteArray bytes = csvText().toUtf8();
  if (file.write(bytes) != bytes.size() || !file.commit())
    return failWith(error, tr("Cannot write %1: %2").arg(path, file.errorString()));
  return true;
}

QColor ChartViewBase::curveColour(int index)
{
  // Tableau 10: distinct in print and for the common colour-vision deficiencies.
  static const QColor kColours[] = { QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e),
                                     QColor(0x2c, 0xa0, 0x2c), QColor(0xd6, 0x27, 0x28),
                                     QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                     QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f),
                                     QColor(0xbc, 0xbd, 0x22), QColor(0x17, 0xbe, 0xcf) };
  constexpr int n = static_cast<int>(sizeof(kColours) / sizeof(kColours[0]));
  return kColours[((index % n) + n) % n];
}

QPen ChartViewBase::curvePen(int index, CurveOrigin origin, double widthPx)
{
  QPen pen(curveColour(index));
  pen.setWidthF(widthPx);
  pen.setStyle(origin == CurveOrigin::Model ? Qt::DashLine : Qt::SolidLine);
  return pen;
}

int ChartViewBase::addPane(bool polar)
{
  QChart* c = polar ? new QPolarChart : new QChart;
  c->legend()->setAlignment(Qt::AlignTop);
  c->setMargins(QMargins(4, 4, 18, 4));
  const int index = paneCount();
  auto* pane = new ChartPane(this, index, c);
  m_layout->addWidget(pane, 1);
  m_panes.push_back(pane);
  m_home.push_back(AxisRange{});
  // Queued: a range change relayouts the axis labels, which changes the plot area while Qt
  // Charts is still propagating the range to the series' domains. Reacting synchronously (the
  // orbit's equal aspect sets a range) makes Qt's axis and domains overwrite each other forever.
  connect(
    c,
    &QChart::plotAreaChanged,
    this,
    [this, index]
    {
      notifyRangeChanged(index);
      if (m_linkedX)
        alignLinkedPanes();
    },
    Qt::QueuedConnection);
  return index;
}

void ChartViewBase::setAxes(int pane, QAbstractAxis* x, QAbstractAxis* y)
{
  QChart* c = chart(pane);
  if (auto* polar = qobject_cast<QPolarChart*>(c))
  {
    polar->addAxis(x, QPolarChart::PolarOrientationAngular);
    polar->addAxis(y, QPolarChart::PolarOrientationRadial);
    m_panes.at(pane)->applyFonts();
    return;
  }
  c->addAxis(x, Qt::AlignBottom);
  c->addAxis(y, Qt::AlignLeft);
  m_panes.at(pane)->applyFonts();
}

void ChartViewBase::replaceYAxis(int pane, QAbstractAxis* y)
{
  QChart* c = chart(pane);
  QAbstractAxis* old = yAxis(pane);
  const auto series = c->series();
  if (old)
  {
    for (QAbstractSeries* s : series)
      s->detachAxis(old);
    c->removeAxis(old);
    delete old;
  }
  c->addAxis(y, Qt::AlignLeft);
  for (QAbstractSeries* s : series)
    s->attachAxis(y);
  m_panes.at(pane)->applyFonts();
}

void ChartViewBase::addSeries(int pane, QAbstractSeries* series, bool inLegend)
{
  QChart* c = chart(pane);
  c->addSeries(series);
  if (QAbstractAxis* x = xAxis(pane))
    series->attachAxis(x);
  if (QAbstractAxis* y = yAxis(pane))
    series->attachAxis(y);
  if (!inLegend)
  {
    // Marker visibility reads false until the chart is shown: remember the choice instead.
    series->setProperty(kHiddenInLegend, true);
    for (QLegendMarker* m : c->legend()->markers(series))
      m->setVisible(false);
  }
  arrangeLegend(pane);
}

namespace
{
/// Up to six short entries fit in a row above the plot; more or longer ones would be cut to
/// "X1 m...", so they go in a column at the right where the names read in full.
Qt::Alignment wantedLegendAlignment(QLegend* legend)
{
  int visible = 0;
  qsizetype characters = 0;
  for (QLegendMarker* m : legend->markers())
    if (m->series() && !m->series()->property(kHiddenInLegend).toBool())
    {
      ++visible;
      characters += m->series()->name().size();
    }
  // A row holds about 110 characters of names at the usual chart widths.
  return visible > 6 || characters > 110 ? Qt::AlignRight : Qt::AlignTop;
}
} // namespace

void ChartViewBase::resizeEvent(QResizeEvent* event)
{
  QWidget::resizeEvent(event);
  m_alignRoundsLeft = kAlignRounds;
}

void ChartViewBase::arrangeLegend(int pane)
{
  m_alignRoundsLeft = kAlignRounds;
  if (!m_linkedX)
  {
    QLegend* legend = chart(pane)->legend();
    const Qt::Alignment wanted = wantedLegendAlignment(legend);
    if (legend->alignment() != wanted)
      legend->setAlignment(wanted);
    return;
  }
  // Panes sharing the time axis put their legends in one place: on the right when any of
  // them needs the column.
  Qt::Alignment wanted = Qt::AlignTop;
  for (int p = 0; p < paneCount(); ++p)
    if (wantedLegendAlignment(chart(p)->legend()) == Qt::AlignRight)
      wanted = Qt::AlignRight;
  for (int p = 0; p < paneCount(); ++p)
    if (chart(p)->legend()->alignment() != wanted)
      chart(p)->legend()->setAlignment(wanted);
}

void ChartViewBase::alignLinkedPanes()
{
  // A change of margins can change what it was computed from (the axis labels follow the plot
  // size), so a few rounds settle it; the budget comes back with new data or a new size.
  if (m_aligningPanes || m_alignRoundsLeft <= 0)
    return;
  m_aligningPanes = true;
  // Layouts are done on a posted event: lay every pane out now, so that each plot area read
  // below belongs to the margins set on it.
  auto layOut = [this]
  {
    for (int p = 0; p < paneCount(); ++p)
      if (QGraphicsLayout* l = chart(p)->layout())
        l->activate();
  };
  layOut();
  // The plot area each pane would have without the extra margins; the common edges are the
  // innermost of those.
  std::vector<int> shown;
  double left = -std::numeric_limits<double>::infinity();
  double right = std::numeric_limits<double>::infinity();
  for (int p = 0; p < paneCount(); ++p)
  {
    if (!m_panes[p]->isVisibleTo(this) || chart(p)->plotArea().isEmpty())
      continue;
    shown.push_back(p);
    const QRectF area = plotAreaPx(p);
    left = std::max(left, area.left() - m_panes[p]->extraLeftPx());
    right = std::min(right, area.right() + m_panes[p]->extraRightPx());
  }
  if (shown.size() < 2 || !(right > left))
  {
    for (int p : shown)
      m_panes[p]->setExtraHorizontalMargins(0, 0);
    layOut();
    m_aligningPanes = false;
    return;
  }
  bool changed = false;
  for (int p : shown)
  {
    const QRectF area = plotAreaPx(p);
    const double naturalLeft = area.left() - m_panes[p]->extraLeftPx();
    const double naturalRight = area.right() + m_panes[p]->extraRightPx();
    const int extraLeft = static_cast<int>(std::lround(left - naturalLeft));
    const int extraRight = static_cast<int>(std::lround(naturalRight - right));
    // Whole pixels: a change of less than one would only move the layout back and forth.
    if (std::abs(extraLeft - m_panes[p]->extraLeftPx()) >= 1 ||
        std::abs(extraRight - m_panes[p]->extraRightPx()) >= 1)
    {
      m_panes[p]->setExtraHorizontalMargins(std::max(0, extraLeft), std::max(0, extraRight));
      changed = true;
    }
  }
  if (changed)
    --m_alignRoundsLeft;
  layOut();
  m_aligningPanes = false;
}

void ChartViewBase::clearSeries(int pane)
{
  chart(pane)->removeAllSeries();
}

void ChartViewBase::setHomeRange(int pane, const AxisRange& range)
{
  m_home.at(pane) = range;
}

AxisRange ChartViewBase::homeRange(int pane) const
{
  return m_home.at(pane);
}

void ChartViewBase::setVisibleRange(int pane, const AxisRange& range)
{
  QAbstractAxis* ax = xAxis(pane);
  QAbstractAxis* ay = yAxis(pane);
  setAxisRange(pane, ax, toLinear(ax, range.xMin), toLinear(ax, range.xMax));
  setAxisRange(pane, ay, toLinear(ay, range.yMin), toLinear(ay, range.yMax));
}

double ChartViewBase::axisLengthPx(int pane, const QAbstractAxis* axis) const
{
  const QRectF area = plotAreaPx(pane);
  return axis && axis->orientation() == Qt::Vertical ? area.height() : area.width();
}

void ChartViewBase::setAxisRange(int pane, QAbstractAxis* axis, double lo, double hi)
{
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi))
    return;
  if (auto* v = qobject_cast<QValueAxis*>(axis))
    AxisTicks::setRange(v, lo, hi, axisLengthPx(pane, axis));
  else if (auto* l = qobject_cast<QLogValueAxis*>(axis))
  {
    if (hi - lo > kMaxLogDecades)
    {
      // Zoomed out beyond the budget: keep the centre, show the widest allowed range.
      const double c = 0.5 * (lo + hi);
      lo = c - 0.5 * kMaxLogDecades;
      hi = c + 0.5 * kMaxLogDecades;
    }
    l->setRange(std::pow(10.0, lo), std::pow(10.0, hi));
  }
}

void ChartViewBase::setLinkedX(bool linked)
{
  m_linkedX = linked;
}

void ChartViewBase::onViewRangeChanged(int) {}

void ChartViewBase::onPlotClicked(int, QPointF, Qt::KeyboardModifiers) {}

void ChartViewBase::addContextActions(QMenu*) {}

bool ChartViewBase::zoomsRadiusOnly(int) const
{
  return false;
}

namespace
{
void applyNiceTicks(QAbstractAxis* axis, double lengthPx)
{
  auto* v = qobject_cast<QValueAxis*>(axis);
  if (!v || v->property("rotortwinFixedTicks").toBool())
    return;
  AxisTicks::fit(v, lengthPx);
}
} // namespace

void ChartViewBase::notifyRangeChanged(int pane)
{
  if (m_inRangeChange)
    return;
  m_inRangeChange = true;
  if (!qobject_cast<QPolarChart*>(chart(pane)))
  {
    const QRectF area = plotAreaPx(pane);
    applyNiceTicks(xAxis(pane), area.width());
    applyNiceTicks(yAxis(pane), area.height());
  }
  onViewRangeChanged(pane);
  m_inRangeChange = false;
  Q_EMIT viewRangeChanged(pane);
}

namespace
{
void collectTextItems(QGraphicsItem* item, std::vector<QGraphicsTextItem*>& out)
{
  for (QGraphicsItem* child : item->childItems())
  {
    if (auto* text = dynamic_cast<QGraphicsTextItem*>(child))
      out.push_back(text);
    collectTextItems(child, out);
  }
}

/// Lay a chart out now for its current geometry (Qt Charts otherwise does it at the next
/// event loop pass, after a paint or grab would have drawn the old layout).
void activateLayout(QChart* chart)
{
  for (QGraphicsWidget* widget :
       { static_cast<QGraphicsWidget*>(chart->legend()), static_cast<QGraphicsWidget*>(chart) })
    if (QGraphicsLayout* layout = widget->layout())
    {
      layout->invalidate();
      layout->activate();
    }
}
} // namespace

bool ChartViewBase::legendReadsInFull(int pane) const
{
  QChart* c = chart(pane);
  QLegend* legend = c->legend();
  if (!legend->isVisible())
    return true;
  QStringList names;
  for (QLegendMarker* m : legend->markers())
    if (!(m->series() && m->series()->property(kHiddenInLegend).toBool()))
      names << m->label();
  std::vector<QGraphicsTextItem*> texts;
  collectTextItems(legend, texts);
  const QRectF chartRect = c->rect().adjusted(-0.5, -0.5, 0.5, 0.5);
  const QRectF legendRect = legend->geometry().adjusted(-0.5, -0.5, 0.5, 0.5);
  int found = 0;
  for (QGraphicsTextItem* text : texts)
  {
    if (!text->isVisible())
      continue;
    const QString shown = text->toPlainText();
    if (shown.isEmpty())
      continue;
    if (!names.contains(shown))
      return false; // elided ("X1 m...") or wrapped
    const QRectF r = text->mapRectToItem(c, text->boundingRect());
    if (!chartRect.contains(r) || !legendRect.contains(r))
      return false;
    ++found;
  }
  return found >= names.size();
}

void ChartViewBase::layoutChartFor(int pane, QSizeF size, bool hideLegend)
{
  QChart* c = chart(pane);
  QLegend* legend = c->legend();
  legend->setProperty(kSavedLegendFont, legend->font());
  legend->setProperty(kSavedLegendAlignment, static_cast<int>(legend->alignment()));
  legend->setProperty(kSavedLegendVisible, legend->isVisible());
  if (hideLegend)
    legend->setVisible(false);
  c->setProperty(kSavedChartSize, c->size());
  m_panes.at(pane)->applyFontsFor(size.toSize());
  c->resize(size);
  activateLayout(c);
  // Tick spacing for the new plot area (two passes: the tick labels change the plot area).
  for (int pass = 0; pass < 2; ++pass)
  {
    if (!qobject_cast<QPolarChart*>(c))
    {
      applyNiceTicks(xAxis(pane), c->plotArea().width());
      applyNiceTicks(yAxis(pane), c->plotArea().height());
    }
    activateLayout(c);
  }
  // A legend whose names do not read in full at this size: try the other places, then
  // smaller type.
  if (!hideLegend && !legendReadsInFull(pane))
  {
    const QFont font = legend->font();
    bool fits = false;
    for (double shrink : { 0.0, 1.0, 2.0 })
    {
      QFont f = font;
      f.setPointSizeF(std::max(6.0, font.pointSizeF() - shrink));
      legend->setFont(f);
      for (Qt::Alignment a : { Qt::AlignRight, Qt::AlignTop, Qt::AlignBottom })
      {
        legend->setAlignment(a);
        activateLayout(c);
        if ((fits = legendReadsInFull(pane)))
          break;
      }
      if (fits)
        break;
    }
  }
  onViewRangeChanged(pane);
}

void ChartViewBase::restoreChartLayout(int pane)
{
  ChartPane* view = m_panes.at(pane);
  QChart* c = chart(pane);
  view->applyFontsFor(view->viewport()->size());
  QLegend* legend = c->legend();
  legend->setVisible(legend->property(kSavedLegendVisible).toBool());
  legend->setFont(legend->property(kSavedLegendFont).value<QFont>());
  legend->setAlignment(static_cast<Qt::Alignment>(legend->property(kSavedLegendAlignment).toInt()));
  c->resize(c->property(kSavedChartSize).toSizeF());
  activateLayout(c);
  notifyRangeChanged(pane);
}

QString ChartViewBase::csvField(const QString& text)
{
  if (!text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"')) &&
      !text.contains(QLatin1Char('\n')))
    return text;
  QString quoted = text;
  quoted.replace(QStringLiteral("\""), QStringLiteral("\"\""));
  return QLatin1Char('"') + quoted + QLatin1Char('"');
}

QString ChartViewBase::csvNumber(double value)
{
  if (!std::isfinite(value))
    return QString();
  return QString::number(value, 'g', 12);
}

void ChartViewBase::showContextMenu(int pane, QPoint globalPos)
{
  Q_UNUSED(pane);
  QMenu menu(this);
  menu.addAction(tr("Reset zoom"), this, [this] { resetZoom(); });
  addContextActions(&menu);
  menu.addSeparator();
  auto exportTo = [this](const QString& filter, const QString& suffix, auto writer)
  {
    QString path = QFileDialog::getSaveFileName(this, tr("Export chart"), QString(), filter);
    if (path.isEmpty())
      return;
    if (QFileInfo(path).suffix().isEmpty())
      path += suffix;
    QString error;
    if (!(this->*writer)(path, &error))
      QMessageBox::warning(this, tr("Export failed"), error);
  };
  menu.addAction(
    tr("Export PNG..."),
    this,
    [=] { exportTo(tr("PNG image (*.png)"), QStringLiteral(".png"), &ChartViewBase::exportPng); });
  menu.addAction(
    tr("Export SVG..."),
    this,
    [=] { exportTo(tr("SVG image (*.svg)"), QStringLiteral(".svg"), &ChartViewBase::exportSvg); });
  menu.addAction(
    tr("Export PDF..."),
    this,
    [=]
    { exportTo(tr("PDF document (*.pdf)"), QStringLiteral(".pdf"), &ChartViewBase::exportPdf); });
  menu.addAction(
    tr("Export data as CSV..."),
    this,
    [=] { exportTo(tr("CSV table (*.csv)"), QStringLiteral(".csv"), &ChartViewBase::exportCsv); });
  menu.exec(globalPos);
}

} // namespace rotortwin::views
