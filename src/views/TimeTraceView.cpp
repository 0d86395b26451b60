#include "views/TimeTraceView.h"

#include "views/MinMaxDecimator.h"

#include <QChart>
#include <QChartView>
#include <QFont>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QLineSeries>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::views
{

namespace
{
/// Cursor lines A and B for a pane: always in the chart (an unset cursor has no points), never
/// in the legend; toggling a series' visibility would bring its hidden legend marker back.
std::array<QLineSeries*, 2> makeCursorSeries()
{
  std::array<QLineSeries*, 2> out{};
  for (int k = 0; k < 2; ++k)
  {
    auto* s = new QLineSeries;
    s->setName(k == 0 ? TimeTraceView::tr("Cursor A") : TimeTraceView::tr("Cursor B"));
    QPen pen(k == 0 ? QColor(40, 40, 40) : QColor(120, 120, 120));
    pen.setStyle(Qt::DashDotLine);
    pen.setWidthF(1.0);
    s->setPen(pen);
    out[k] = s;
  }
  return out;
}

/// Metres per unit of the length units a probe channel comes in (0: not a length).
bool isLengthUnit(const QString& unit)
{
  static const QStringList kLength = { QStringLiteral("m"),   QStringLiteral("mm"),
                                       QStringLiteral("µm"),  QStringLiteral("um"),
                                       QStringLiteral("mil"), QStringLiteral("nm") };
  return kLength.contains(unit);
}
} // namespace

TimeTraceView::TimeTraceView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane();
  m_x = new QValueAxis;
  m_y = new QValueAxis;
  m_x->setTitleText(tr("Time [s]"));
  m_y->setTitleText(tr("Signal"));
  setAxes(0, m_x, m_y);
  m_yRight = new QValueAxis;
  chart()->addAxis(m_yRight, Qt::AlignRight);
  m_yRight->setVisible(false);
  m_cursorSeries.push_back(makeCursorSeries());
  for (QLineSeries* s : m_cursorSeries[0])
    addSeries(0, s, false);
  // Zoom and pan in time move every unit's chart together.
  setLinkedX(true);
  m_readoutBox = new QGraphicsRectItem(chart());
  m_readoutBox->setZValue(19);
  m_readoutBox->setBrush(QColor(255, 255, 255, 215));
  m_readoutBox->setPen(QPen(QColor(160, 160, 160)));
  m_readoutBox->setVisible(false);
  m_readout = new QGraphicsSimpleTextItem(chart());
  m_readout->setZValue(20);
  m_readout->setBrush(QColor(30, 30, 30));
  m_emptyNote = new QGraphicsSimpleTextItem(chart());
  m_emptyNote->setZValue(21);
  m_emptyNote->setBrush(QColor(60, 60, 60));
  QFont noteFont = m_emptyNote->font();
  if (noteFont.pointSizeF() > 0.0)
    noteFont.setPointSizeF(noteFont.pointSizeF() * 1.15);
  m_emptyNote->setFont(noteFont);
  m_emptyNote->setVisible(false);
  connect(chart(), &QChart::plotAreaChanged, this, [this](const QRectF&) { placeEmptyNote(); });
}

QString TimeTraceView::emptyNoteShown() const
{
  return m_emptyNote->isVisible() ? m_emptyNote->text() : QString();
}

void TimeTraceView::placeEmptyNote()
{
  const QRectF area = chart()->plotArea();
  const QRectF box = m_emptyNote->boundingRect();
  m_emptyNote->setPos(area.center().x() - box.width() / 2, area.center().y() - box.height() / 2);
}

QString TimeTraceView::axisTitle(const QString& unit, const QString& fallback)
{
  QString quantity = fallback;
  if (isLengthUnit(unit))
    quantity = tr("Displacement");
  else if (unit == QLatin1String("V") || unit == QLatin1String("mV"))
    quantity = tr("Voltage");
  else if (unit == QLatin1String("g") || unit == QLatin1String("m/s²") ||
           unit == QLatin1String("m/s^2"))
    quantity = tr("Acceleration");
  else if (unit == QLatin1String("mm/s") || unit == QLatin1String("m/s") ||
           unit == QLatin1String("in/s"))
    quantity = tr("Velocity");
  else if (unit == QLatin1String("rpm"))
    quantity = tr("Speed");
  else if (unit == QLatin1String("N"))
    quantity = tr("Force");
  return unit.isEmpty() ? quantity : QStringLiteral("%1 [%2]").arg(quantity, unit);
}

int TimeTraceView::paneForUnitIndex(int n)
{
  while (paneCount() <= n)
  {
    const int pane = addPane();
    auto* x = new QValueAxis;
    auto* y = new QValueAxis;
    setAxes(pane, x, y);
    m_cursorSeries.push_back(makeCursorSeries());
    for (QLineSeries* s : m_cursorSeries[pane])
      addSeries(pane, s, false);
  }
  return n;
}

TimeTraceView::~TimeTraceView() = default;

void TimeTraceView::setData(TimeTraceData data)
{
  m_data = std::move(data);
  for (QLineSeries* s : m_series)
  {
    s->chart()->removeSeries(s);
    delete s;
  }
  m_series.clear();
  m_channelPane.clear();

  // One chart per unit of the left-axis channels, in the order the units first appear.
  QStringList units;
  for (const TraceChannel& ch : m_data.channels)
    if (!ch.rightAxis && !units.contains(ch.unit))
      units << ch.unit;
  const int unitCount = std::max<int>(1, units.size());
  for (int n = 0; n < unitCount; ++n)
    paneForUnitIndex(n);
  m_shownPanes = unitCount;
  for (int p = 0; p < paneCount(); ++p)
    chartView(p)->setVisible(p < unitCount);

  double tMin = std::numeric_limits<double>::infinity();
  double tMax = -tMin;
  std::vector<double> vMin(unitCount, tMin), vMax(unitCount, -tMin);
  double rMin = tMin, rMax = -tMin;
  QString rightTitle;
  for (std::size_t i = 0; i < m_data.channels.size(); ++i)
  {
    const TraceChannel& ch = m_data.channels[i];
    const int unitIndex = ch.rightAxis ? 0 : static_cast<int>(units.indexOf(ch.unit));
    const int pane = unitIndex;
    if (ch.rightAxis && rightTitle.isEmpty())
      rightTitle = ch.unit.isEmpty() ? ch.name : axisTitle(ch.unit, tr("Signal"));
    auto* s = new QLineSeries;
    s->setName(ch.unit.isEmpty() ? ch.name : QStringLiteral("%1 [%2]").arg(ch.name, ch.unit));
    s->setPen(curvePen(static_cast<int>(i), ch.origin, ch.rightAxis ? 2.0 : 1.0));
    if (ch.rightAxis)
    {
      chart()->addSeries(s);
      s->attachAxis(m_x);
      s->attachAxis(m_yRight);
    }
    else
      addSeries(pane, s);
    m_series.push_back(s);
    m_channelPane.push_back(pane);
    if (ch.samples.empty() || !(ch.sampleRateHz > 0.0))
      continue;
    tMin = std::min(tMin, ch.startOffsetS);
    tMax = std::max(tMax, ch.startOffsetS + (ch.samples.size() - 1) / ch.sampleRateHz);
    double& lo = ch.rightAxis ? rMin : vMin[unitIndex];
    double& hi = ch.rightAxis ? rMax : vMax[unitIndex];
    for (double v : ch.samples)
      if (std::isfinite(v))
      {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  }
  m_yRight->setVisible(std::isfinite(rMin));
  if (std::isfinite(rMin))
  {
    const double pad = rMax > rMin ? 0.05 * (rMax - rMin) : std::max(std::abs(rMax), 1.0) * 0.1;
    m_yRight->setRange(std::min(0.0, rMin - pad), rMax + pad);
    m_yRight->applyNiceNumbers();
    m_yRight->setTitleText(rightTitle);
  }

  for (int p = 0; p < unitCount; ++p)
  {
    arrangeLegend(p);
    yAxis(p)->setTitleText(units.isEmpty() ? m_data.quantity
                                           : axisTitle(units[p], m_data.quantity));
    // The time title once, under the lowest chart.
    xAxis(p)->setTitleText(p == unitCount - 1 ? tr("Time [s]") : QString());
    AxisRange home;
    if (std::isfinite(tMin) && tMax > tMin)
    {
      home.xMin = tMin;
      home.xMax = tMax;
    }
    if (std::isfinite(vMin[p]) && vMax[p] >= vMin[p])
    {
      const double pad =
        vMax[p] > vMin[p] ? 0.05 * (vMax[p] - vMin[p]) : std::max(std::abs(vMax[p]), 1.0) * 0.1;
      home.yMin = vMin[p] - pad;
      home.yMax = vMax[p] + pad;
    }
    setHomeRange(p, home);
  }
  m_cursorT = {};
  m_emptyNote->setText(m_data.channels.empty() ? m_data.emptyNote : QString());
  m_emptyNote->setVisible(!m_emptyNote->text().isEmpty());
  placeEmptyNote();
  resetZoom();
}

QLineSeries* TimeTraceView::channelSeries(int channel) const
{
  return m_series.at(channel);
}

void TimeTraceView::onViewRangeChanged(int pane)
{
  redecimate(pane);
  updateCursors();
}

void TimeTraceView::redecimate(int pane)
{
  const int columns = std::max(16, static_cast<int>(std::lround(plotAreaPx(pane).width())));
  const AxisRange r = visibleRange(pane);
  const double t0 = r.xMin;
  const double t1 = r.xMax;
  for (std::size_t i = 0; i < m_series.size(); ++i)
  {
    if (m_channelPane[i] != pane)
      continue;
    const TraceChannel& ch = m_data.channels[i];
    const auto pts =
      MinMaxDecimator::decimate(ch.samples, ch.sampleRateHz, ch.startOffsetS, t0, t1, columns);
    m_series[i]->replace(QList<QPointF>(pts.begin(), pts.end()));
  }
}

void TimeTraceView::setTimeCursor(int which, double timeS)
{
  if (which < 0 || which > 1 || !std::isfinite(timeS))
    return;
  m_cursorT[which] = timeS;
  updateCursors();
  Q_EMIT cursorMoved(which, timeS);
}

void TimeTraceView::clearTimeCursors()
{
  m_cursorT = {};
  updateCursors();
}

std::optional<double> TimeTraceView::timeCursorS(int which) const
{
  if (which < 0 || which > 1)
    return std::nullopt;
  return m_cursorT[which];
}

std::optional<double> TimeTraceView::sampleAt(int channel, double timeS) const
{
  if (channel < 0 || channel >= static_cast<int>(m_data.channels.size()))
    return std::nullopt;
  const TraceChannel& ch = m_data.channels[channel];
  if (ch.samples.empty() || !(ch.sampleRateHz > 0.0))
    return std::nullopt;
  const double k = std::round((timeS - ch.startOffsetS) * ch.sampleRateHz);
  if (k < 0.0 || k >= static_cast<double>(ch.samples.size()))
    return std::nullopt;
  return ch.samples[static_cast<std::size_t>(k)];
}

QString TimeTraceView::cursorReadout() const
{
  // One line for the cursor times, one per channel with its value at each cursor.
  if (!m_cursorT[0] && !m_cursorT[1])
    return QString();
  QStringList lines;
  QStringList head;
  for (int k = 0; k < 2; ++k)
    if (m_cursorT[k])
      head << QStringLiteral("%1: t = %2 s")
                .arg(k == 0 ? QStringLiteral("A") : QStringLiteral("B"))
                .arg(*m_cursorT[k], 0, 'f', 5);
  if (m_cursorT[0] && m_cursorT[1])
  {
    const double dt = *m_cursorT[1] - *m_cursorT[0];
    QString d = QStringLiteral("B - A: dt = %1 s").arg(dt, 0, 'f', 5);
    if (std::abs(dt) > 0.0)
      d += QStringLiteral(" (%1 Hz)").arg(1.0 / std::abs(dt), 0, 'g', 5);
    head << d;
  }
  lines << head.join(QStringLiteral("    "));
  for (int c = 0; c < static_cast<int>(m_data.channels.size()); ++c)
  {
    QStringList parts;
    for (int k = 0; k < 2; ++k)
      if (m_cursorT[k])
      {
        const auto v = sampleAt(c, *m_cursorT[k]);
        parts << QStringLiteral("%1 = %2")
                   .arg(k == 0 ? QStringLiteral("A") : QStringLiteral("B"))
                   .arg(v ? QString::number(*v, 'g', 5) : QStringLiteral("-"));
      }
    lines << QStringLiteral("%1 [%2]: %3")
               .arg(m_data.channels[c].name,
                    m_data.channels[c].unit,
                    parts.join(QStringLiteral(", ")));
  }
  return lines.join(QLatin1Char('\n'));
}

void TimeTraceView::updateCursors()
{
  for (int p = 0; p < static_cast<int>(m_cursorSeries.size()); ++p)
  {
    const AxisRange r = visibleRange(p);
    for (int k = 0; k < 2; ++k)
    {
      QLineSeries* s = m_cursorSeries[p][k];
      if (!m_cursorT[k])
      {
        s->clear();
        continue;
      }
      s->replace(QList<QPointF>{ QPointF(*m_cursorT[k], r.yMin), QPointF(*m_cursorT[k], r.yMax) });
    }
  }
  m_readout->setText(cursorReadout());
  const QRectF area = chart()->plotArea();
  m_readout->setPos(area.left() + 8, area.top() + 6);
  m_readoutBox->setRect(
    m_readout->boundingRect().translated(m_readout->pos()).adjusted(-4, -3, 4, 3));
  m_readout->setVisible(m_cursorT[0] || m_cursorT[1]);
  m_readoutBox->setVisible(m_readout->isVisible());
}

void TimeTraceView::onPlotClicked(int, QPointF value, Qt::KeyboardModifiers modifiers)
{
  setTimeCursor((modifiers & Qt::ShiftModifier) ? 1 : 0, value.x());
}

QString TimeTraceView::csvText() const
{
  // The raw samples inside the visible time window: one time column when all channels share
  // the sample clock, else a time column per channel.
  QString out;
  QTextStream ts(&out);
  const auto& chs = m_data.channels;
  bool shared = !chs.empty();
  for (const auto& ch : chs)
    shared = shared && ch.sampleRateHz == chs.front().sampleRateHz &&
             ch.startOffsetS == chs.front().startOffsetS &&
             ch.samples.size() == chs.front().samples.size();
  const double w0 = m_x->min();
  const double w1 = m_x->max();
  auto window = [&](const TraceChannel& ch, std::size_t& a, std::size_t& b)
  {
    a = b = 0;
    if (!(ch.sampleRateHz > 0.0) || ch.samples.empty())
      return;
    MinMaxDecimator::columnRange(
      ch.samples.size(), ch.sampleRateHz, ch.startOffsetS, w0, w1, 1, 0, a, b);
  };
  QStringList header;
  if (shared)
    header << QStringLiteral("time [s]");
  for (const auto& ch : chs)
  {
    if (!shared)
      header << csvField(ch.name + QStringLiteral(" time [s]"));
    header << csvField(QStringLiteral("%1 [%2]").arg(ch.name, ch.unit));
  }
  ts << header.join(QLatin1Char(',')) << '\n';
  if (chs.empty())
    return out;
  if (shared)
  {
    std::size_t a, b;
    window(chs.front(), a, b);
    for (std::size_t i = a; i < b; ++i)
    {
      ts << csvNumber(chs.front().startOffsetS + i / chs.front().sampleRateHz);
      for (const auto& ch : chs)
        ts << ',' << csvNumber(ch.samples[i]);
      ts << '\n';
    }
    return out;
  }
  std::vector<std::size_t> a(chs.size()), b(chs.size());
  std::size_t rows = 0;
  for (std::size_t c = 0; c < chs.size(); ++c)
  {
    window(chs[c], a[c], b[c]);
    rows = std::max(rows, b[c] - a[c]);
  }
  for (std::size_t r = 0; r < rows; ++r)
  {
    for (std::size_t c = 0; c < chs.size(); ++c)
    {
      if (c > 0)
        ts << ',';
      const std::size_t i = a[c] + r;
      if (i < b[c])
        ts << csvNumber(chs[c].startOffsetS + i / chs[c].sampleRateHz) << ','
           << csvNumber(chs[c].samples[i]);
      else
        ts << ',';
    }
    ts << '\n';
  }
  return out;
}

} // namespace rotortwin::views
