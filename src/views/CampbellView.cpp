#include "views/CampbellView.h"

#include "views/LabelLayout.h"

#include <QChart>
#include <QGraphicsSimpleTextItem>
#include <QLineSeries>
#include <QScatterSeries>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::views
{

CampbellView::CampbellView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane();
  auto* x = new QValueAxis;
  auto* y = new QValueAxis;
  x->setTitleText(tr("Spin speed [rpm]"));
  y->setTitleText(tr("Natural frequency [Hz]"));
  setAxes(0, x, y);
}

CampbellView::~CampbellView() = default;

QColor CampbellView::whirlColour(WhirlDirection whirl)
{
  switch (whirl)
  {
    case WhirlDirection::Forward:
      return QColor(0x1f, 0x5f, 0xd0);
    case WhirlDirection::Backward:
      return QColor(0xd0, 0x2a, 0x1f);
    case WhirlDirection::Unknown:
      break;
  }
  return QColor(110, 110, 110);
}

void CampbellView::setData(CampbellData data)
{
  m_data = std::move(data);
  clearSeries(0);
  m_curves.clear();
  m_orderLines.clear();
  m_criticals = nullptr;
  for (auto* l : m_labels)
    delete l;
  m_labels.clear();

  double sMin = std::numeric_limits<double>::infinity();
  double sMax = -sMin;
  double fMax = 0.0;
  for (const CampbellCurve& c : m_data.curves)
    for (std::size_t k = 0; k < std::min(c.speedRpm.size(), c.frequencyHz.size()); ++k)
      if (std::isfinite(c.speedRpm[k]) && std::isfinite(c.frequencyHz[k]))
      {
        sMin = std::min(sMin, c.speedRpm[k]);
        sMax = std::max(sMax, c.speedRpm[k]);
        fMax = std::max(fMax, c.frequencyHz[k]);
      }
  if (m_data.maxSpeedRpm > m_data.minSpeedRpm)
  {
    sMin = m_data.minSpeedRpm;
    sMax = m_data.maxSpeedRpm;
  }
  if (!std::isfinite(sMin) || !(sMax > sMin))
  {
    sMin = 0.0;
    sMax = 1.0;
  }
  if (!(fMax > 0.0))
    fMax = 1.0;

  // One legend entry per whirl direction, one series per tracked curve.
  bool legendShown[3] = { false, false, false };
  for (std::size_t i = 0; i < m_data.curves.size(); ++i)
  {
    const CampbellCurve& c = m_data.curves[i];
    auto* s = new QLineSeries;
    const int w = static_cast<int>(c.whirl);
    s->setName(c.whirl == WhirlDirection::Forward    ? tr("Forward whirl")
               : c.whirl == WhirlDirection::Backward ? tr("Backward whirl")
                                                     : tr("Whirl not determined"));
    QPen pen(whirlColour(c.whirl));
    pen.setWidthF(2.0);
    if (c.origin == CurveOrigin::Measured)
    {
      s->setPointsVisible(true);
      pen.setStyle(Qt::DashLine);
    }
    s->setPen(pen);
    QList<QPointF> pts;
    for (std::size_t k = 0; k < std::min(c.speedRpm.size(), c.frequencyHz.size()); ++k)
      if (std::isfinite(c.speedRpm[k]) && std::isfinite(c.frequencyHz[k]))
        pts.append(QPointF(c.speedRpm[k], c.frequencyHz[k]));
    s->replace(pts);
    addSeries(0, s, !legendShown[w]);
    legendShown[w] = true;
    m_curves.push_back(s);
  }

  for (double order : m_data.orders)
  {
    if (!(order > 0.0))
      continue;
    auto* s = new QLineSeries;
    s->setName(tr("%1x").arg(order));
    QPen pen(QColor(80, 80, 80));
    pen.setStyle(Qt::DashDotLine);
    pen.setWidthF(1.0);
    s->setPen(pen);
    s->replace(
      QList<QPointF>{ QPointF(sMin, order * sMin / 60.0), QPointF(sMax, order * sMax / 60.0) });
    addSeries(0, s, false);
    m_orderLines.push_back(s);
    auto* label = new QGraphicsSimpleTextItem(chart());
    label->setText(tr("%1x").arg(order));
    label->setBrush(QColor(60, 60, 60));
    label->setZValue(10);
    label->setData(0, order);
    m_labels.push_back(label);
  }

  m_criticals = new QScatterSeries;
  m_criticals->setName(tr("Critical speed"));
  m_criticals->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
  m_criticals->setMarkerSize(10.0);
  m_criticals->setColor(QColor(250, 200, 0));
  m_criticals->setBorderColor(QColor(40, 40, 40));
  QList<QPointF> crit;
  for (const CriticalSpeedMarker& m : m_data.criticalSpeeds)
  {
    crit.append(QPointF(m.speedRpm, m.frequencyHz));
    auto* label = new QGraphicsSimpleTextItem(chart());
    label->setText(m.label.isEmpty() ? tr("%1 rpm").arg(m.speedRpm, 0, 'f', 0)
                                     : tr("%1: %2 rpm").arg(m.label).arg(m.speedRpm, 0, 'f', 0));
    label->setBrush(QColor(40, 40, 40));
    label->setZValue(11);
    label->setData(1, QPointF(m.speedRpm, m.frequencyHz));
    m_labels.push_back(label);
  }
  m_criticals->replace(crit);
  addSeries(0, m_criticals, !crit.isEmpty());

  setHomeRange(0, AxisRange{ sMin, sMax, 0.0, fMax * 1.1 });
  resetZoom();
}

QLineSeries* CampbellView::curveSeries(int curve) const
{
  return m_curves.at(curve);
}

void CampbellView::onViewRangeChanged(int)
{
  placeLabels();
}

void CampbellView::placeLabels()
{
  if (!m_criticals)
    return;
  const QRectF area = chart()->plotArea();
  const AxisRange r = visibleRange(0);
  // Critical-speed markers are kept clear, their labels placed first (beside the marker, then
  // stacked away from it), then the order names where their lines leave the plot. A label
  // that finds no free place is left out rather than drawn over another.
  LabelLayout layout(area.adjusted(-2, -2, 2, 2));
  constexpr double kMarkerHalfPx = 6.0;
  for (auto* label : m_labels)
    if (label->data(1).isValid())
    {
      const QPointF pos = chart()->mapToPosition(label->data(1).toPointF(), m_criticals);
      if (area.contains(pos))
        layout.reserve(QRectF(pos - QPointF(kMarkerHalfPx, kMarkerHalfPx),
                              QSizeF(2 * kMarkerHalfPx, 2 * kMarkerHalfPx)));
    }
  for (auto* label : m_labels)
  {
    if (!label->data(1).isValid())
      continue;
    const QPointF pos = chart()->mapToPosition(label->data(1).toPointF(), m_criticals);
    const QSizeF box = label->boundingRect().size();
    std::optional<QRectF> at;
    if (area.contains(pos))
    {
      const double h = box.height();
      std::vector<QRectF> candidates;
      for (const QPointF& start : { QPointF(pos.x() + 7, pos.y() - h - 3),
                                    QPointF(pos.x() + 7, pos.y() + 3),
                                    QPointF(pos.x() - box.width() - 7, pos.y() - h - 3),
                                    QPointF(pos.x() - box.width() - 7, pos.y() + 3) })
        candidates.push_back(QRectF(start, box));
      for (const QRectF& c :
           LabelLayout::stacked(QPointF(pos.x() + 7, pos.y() - 2 * h - 3), box, QPointF(0, -h), 4))
        candidates.push_back(c);
      for (const QRectF& c :
           LabelLayout::stacked(QPointF(pos.x() + 7, pos.y() + h + 3), box, QPointF(0, h), 4))
        candidates.push_back(c);
      at = layout.place(candidates);
    }
    label->setVisible(at.has_value());
    if (at)
      label->setPos(at->topLeft());
  }
  for (auto* label : m_labels)
  {
    if (label->data(1).isValid())
      continue;
    // Order label where the line leaves the visible area (top or right edge).
    const double order = label->data(0).toDouble();
    double s = r.xMax;
    double f = order * s / 60.0;
    if (f > r.yMax)
    {
      f = r.yMax;
      s = 60.0 * f / order;
    }
    const QPointF pos = chart()->mapToPosition(QPointF(s, f), m_criticals);
    const QSizeF box = label->boundingRect().size();
    std::optional<QRectF> at;
    if (s >= r.xMin && area.adjusted(-1, -1, 1, 1).contains(pos))
      at = layout.place(LabelLayout::stacked(QPointF(pos.x() - box.width() - 4, pos.y() + 2),
                                             box,
                                             QPointF(-box.width() / 2, box.height()),
                                             4));
    label->setVisible(at.has_value());
    if (at)
      label->setPos(at->topLeft());
  }
}

QString CampbellView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  ts << "curve,whirl,origin,speed [rpm],frequency [Hz]\n";
  for (const CampbellCurve& c : m_data.curves)
  {
    const char* whirl = c.whirl == WhirlDirection::Forward    ? "forward"
                        : c.whirl == WhirlDirection::Backward ? "backward"
                                                              : "unknown";
    for (std::size_t k = 0; k < std::min(c.speedRpm.size(), c.frequencyHz.size()); ++k)
      ts << csvField(c.name) << ',' << whirl << ','
         << (c.origin == CurveOrigin::Model ? "model" : "measured") << ','
         << csvNumber(c.speedRpm[k]) << ',' << csvNumber(c.frequencyHz[k]) << '\n';
  }
  for (const CriticalSpeedMarker& m : m_data.criticalSpeeds)
    ts << csvField(QStringLiteral("critical: ") + m.label) << ",,," << csvNumber(m.speedRpm) << ','
       << csvNumber(m.frequencyHz) << '\n';
  return out;
}

} // namespace rotortwin::views
