#include "views/StripChartView.h"

#include <QChart>
#include <QGraphicsSimpleTextItem>
#include <QLineSeries>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::views
{

StripChartView::StripChartView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane();
  auto* x = new QValueAxis;
  auto* y = new QValueAxis;
  x->setTitleText(tr("Time [s]"));
  setAxes(0, x, y);
}

void StripChartView::setData(StripChartData data)
{
  m_data = std::move(data);
  clearSeries(0);
  yAxis(0)->setTitleText(tr("%1 [%2]").arg(m_data.quantity, m_data.unit));
  double tMax = -std::numeric_limits<double>::infinity();
  double tFirst = std::numeric_limits<double>::infinity();
  for (const auto& c : m_data.curves)
    if (!c.timeS.empty())
    {
      tMax = std::max(tMax, c.timeS.back());
      tFirst = std::min(tFirst, c.timeS.front());
    }
  const bool empty = !std::isfinite(tMax);
  // The window up to the newest point, from the first point while the run is shorter.
  const double tMin = empty ? 0.0 : std::max(tFirst, tMax - m_data.windowS);
  if (!empty && !(tMax > tMin))
    tMax = tMin + 1.0;
  if (empty)
    tMax = m_data.windowS;
  double vMax = 0.0;
  for (std::size_t i = 0; i < m_data.curves.size(); ++i)
  {
    const StripCurve& c = m_data.curves[i];
    auto* s = new QLineSeries;
    s->setName(c.name);
    s->setPen(curvePen(static_cast<int>(i), CurveOrigin::Measured, 1.5));
    QList<QPointF> points;
    const std::size_t n = std::min(c.timeS.size(), c.value.size());
    for (std::size_t k = 0; k < n; ++k)
      if (c.timeS[k] >= tMin && std::isfinite(c.value[k]))
      {
        points.append(QPointF(c.timeS[k], c.value[k]));
        vMax = std::max(vMax, c.value[k]);
      }
    s->replace(points);
    addSeries(0, s);
    if (std::isfinite(c.limit) && c.limit > 0.0)
    {
      auto* limit = new QLineSeries;
      limit->setName(tr("%1 threshold").arg(c.name));
      limit->setPen(curvePen(static_cast<int>(i), CurveOrigin::Model, 1.2));
      limit->replace({ QPointF(tMin, c.limit), QPointF(tMax, c.limit) });
      addSeries(0, limit, false);
      vMax = std::max(vMax, c.limit);
    }
  }
  setHomeRange(0, AxisRange{ tMin, tMax, 0.0, vMax > 0.0 ? vMax * 1.15 : 1.0 });
  resetZoom();
}

QString StripChartView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  ts << "curve,time [s]," << csvField(m_data.quantity + " [" + m_data.unit + "]") << ",threshold ["
     << m_data.unit << "]\n";
  for (const auto& c : m_data.curves)
  {
    const std::size_t n = std::min(c.timeS.size(), c.value.size());
    for (std::size_t k = 0; k < n; ++k)
      ts << csvField(c.name) << ',' << csvNumber(c.timeS[k]) << ',' << csvNumber(c.value[k]) << ','
         << (std::isfinite(c.limit) ? csvNumber(c.limit) : QString()) << '\n';
  }
  return out;
}

} // namespace rotortwin::views
