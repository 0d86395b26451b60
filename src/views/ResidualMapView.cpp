#include "views/ResidualMapView.h"

#include <QChart>
#include <QGraphicsSimpleTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QScatterSeries>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::views
{

ResidualMapView::ResidualMapView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane();
  auto* x = new QValueAxis;
  x->setTitleText(tr("Axial position z [mm]"));
  auto* y = new QLogValueAxis;
  y->setBase(10.0);
  y->setLabelFormat(QStringLiteral("%.0e"));
  y->setTitleText(tr("Relative residual [-]"));
  setAxes(0, x, y);
  chart()->legend()->setAlignment(Qt::AlignBottom);
  rebuild();
}

ResidualMapView::~ResidualMapView() = default;

void ResidualMapView::setData(ResidualMapData data)
{
  m_data = std::move(data);
  rebuild();
}

void ResidualMapView::rebuild()
{
  clearSeries(0);
  m_curves.clear();
  m_markerLines.clear();
  m_best = nullptr;
  for (auto* l : m_markerLabels)
    delete l;
  for (auto* l : m_bestLabels)
    delete l;
  m_markerLabels.clear();
  m_bestLabels.clear();
  chart()->setTitle(m_data.title);

  double zMin = std::numeric_limits<double>::infinity(), zMax = -zMin;
  double rMin = std::numeric_limits<double>::infinity(), rMax = 0.0;
  for (std::size_t i = 0; i < m_data.curves.size(); ++i)
  {
    const ResidualMapCurve& c = m_data.curves[i];
    auto* s = new QLineSeries;
    s->setName(c.name);
    s->setPen(curvePen(static_cast<int>(i), c.origin, 2.0));
    QList<QPointF> pts;
    for (std::size_t k = 0; k < c.positionsM.size() && k < c.relativeResidual.size(); ++k)
    {
      const double r = c.relativeResidual[k];
      if (!std::isfinite(r))
        continue;
      const double shown = std::max(r, kFloor);
      pts.append(QPointF(c.positionsM[k] * 1e3, shown));
      zMin = std::min(zMin, c.positionsM[k]);
      zMax = std::max(zMax, c.positionsM[k]);
      rMin = std::min(rMin, shown);
      rMax = std::max(rMax, shown);
    }
    s->replace(pts);
    addSeries(0, s);
    m_curves.push_back(s);
  }
  for (const AxialMarker& m : m_data.markers)
  {
    zMin = std::min(zMin, m.positionM);
    zMax = std::max(zMax, m.positionM);
  }
  if (!std::isfinite(zMin))
  {
    zMin = 0.0;
    zMax = 1.0;
  }
  if (!std::isfinite(rMin))
  {
    rMin = 1e-3;
    rMax = 1.0;
  }
  // Decades around the data, with headroom above for the marker labels.
  const double yLow = std::pow(10.0, std::floor(std::log10(rMin)) - 0.2);
  const double yHigh = std::pow(10.0, std::ceil(std::log10(std::max(rMax, rMin * 10.0))) + 0.6);
  m_yTop = yHigh;

  for (const AxialMarker& m : m_data.markers)
  {
    auto* line = new QLineSeries;
    line->setName(m.label);
    QPen pen(QColor(120, 120, 120));
    pen.setStyle(Qt::DotLine);
    pen.setWidthF(1.0);
    line->setPen(pen);
    line->append(m.positionM * 1e3, yLow);
    line->append(m.positionM * 1e3, yHigh);
    addSeries(0, line, false);
    m_markerLines.push_back(line);
    auto* label = new QGraphicsSimpleTextItem(chart());
    label->setText(m.label);
    label->setBrush(QColor(70, 70, 70));
    label->setZValue(10);
    label->setRotation(-90.0);
    label->setData(0, m.positionM * 1e3);
    m_markerLabels.push_back(label);
  }

  m_best = new QScatterSeries;
  m_best->setName(tr("Best position"));
  m_best->setMarkerShape(QScatterSeries::MarkerShapeCircle);
  m_best->setMarkerSize(11.0);
  m_best->setColor(QColor(250, 200, 0));
  m_best->setBorderColor(QColor(40, 40, 40));
  QList<QPointF> bestPts;
  for (const ResidualMapBest& b : m_data.best)
  {
    const QPointF p(b.positionM * 1e3, std::max(b.relativeResidual, kFloor));
    bestPts.append(p);
    auto* label = new QGraphicsSimpleTextItem(chart());
    label->setText(b.label);
    label->setBrush(QColor(20, 20, 20));
    label->setZValue(11);
    label->setData(0, p);
    m_bestLabels.push_back(label);
  }
  m_best->replace(bestPts);
  addSeries(0, m_best, !bestPts.isEmpty());

  const double pad = 0.02 * (zMax - zMin) * 1e3;
  setHomeRange(0, AxisRange{ zMin * 1e3 - pad, zMax * 1e3 + pad, yLow, yHigh });
  resetZoom();
}

void ResidualMapView::onViewRangeChanged(int)
{
  placeLabels();
}

void ResidualMapView::placeLabels()
{
  if (m_markerLines.size() != m_markerLabels.size())
    return;
  const QRectF area = chart()->plotArea();
  for (std::size_t i = 0; i < m_markerLabels.size(); ++i)
  {
    auto* label = m_markerLabels[i];
    const double zMm = label->data(0).toDouble();
    const QPointF pos = chart()->mapToPosition(QPointF(zMm, 1.0), m_markerLines[i]);
    const double w = label->boundingRect().width();
    // Rotated -90 deg: the text runs upwards from its origin and its height extends to the
    // right, so this puts it just right of the line, reading up from near the top edge.
    label->setPos(pos.x() + 2.0, area.top() + 4.0 + w);
    label->setVisible(pos.x() >= area.left() && pos.x() <= area.right());
  }
  if (!m_best)
    return;
  for (auto* label : m_bestLabels)
  {
    const QPointF value = label->data(0).toPointF();
    const QPointF pos = chart()->mapToPosition(value, m_best);
    const double w = label->boundingRect().width();
    double x = pos.x() + 8.0;
    if (x + w > area.right())
      x = pos.x() - 8.0 - w;
    label->setPos(x, pos.y() - label->boundingRect().height() - 2.0);
    label->setVisible(area.contains(pos));
  }
}

QString ResidualMapView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  ts << "curve,z [m],relative residual [-]\n";
  for (const ResidualMapCurve& c : m_data.curves)
    for (std::size_t k = 0; k < c.positionsM.size() && k < c.relativeResidual.size(); ++k)
      ts << csvField(c.name) << ',' << csvNumber(c.positionsM[k]) << ','
         << csvNumber(c.relativeResidual[k]) << '\n';
  for (const ResidualMapBest& b : m_data.best)
    ts << csvField(QStringLiteral("best: ") + b.label) << ',' << csvNumber(b.positionM) << ','
       << csvNumber(b.relativeResidual) << '\n';
  return out;
}

} // namespace rotortwin::views
