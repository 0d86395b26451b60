#include "views/PolarView.h"

#include <QLineSeries>
#include <QPolarChart>
#include <QScatterSeries>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace rotortwin::views
{

PolarView::PolarView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane(true);
  auto* angle = new QValueAxis;
  angle->setRange(0.0, 360.0);
  angle->setTickCount(13); // every 30 degrees
  angle->setLabelFormat(QStringLiteral("%.0f"));
  angle->setTitleText(tr("Phase lag [deg]"));
  auto* radius = new QValueAxis;
  radius->setLabelFormat(QStringLiteral("%.3g"));
  setAxes(0, angle, radius);
}

bool PolarView::zoomsRadiusOnly(int) const
{
  return true;
}

void PolarView::setData(VectorResponseData data)
{
  m_data = std::move(data);
  clearSeries(0);
  m_curves.clear();
  yAxis(0)->setTitleText(tr("Amplitude [%1 0-pk]").arg(m_data.unit));
  double aMax = 0.0;
  for (std::size_t i = 0; i < m_data.curves.size(); ++i)
  {
    const VectorCurve& c = m_data.curves[i];
    auto* s = new QLineSeries;
    s->setName(c.name);
    s->setPen(curvePen(static_cast<int>(i), c.origin, 1.8));
    // A dot per vector where they can be told apart; a long measured run-up is drawn as its
    // line only (a dot each for a thousand vectors costs the stroke of every one at each
    // layout, on the GUI thread).
    s->setPointsVisible(c.speedRpm.size() <= 200);
    QList<QPointF> pts;
    const std::size_t n = std::min({ c.speedRpm.size(), c.amplitude.size(), c.phaseLagDeg.size() });
    for (std::size_t k = 0; k < n; ++k)
    {
      if (!std::isfinite(c.amplitude[k]) || !std::isfinite(c.phaseLagDeg[k]))
        continue;
      const double phi = std::fmod(std::fmod(c.phaseLagDeg[k], 360.0) + 360.0, 360.0);
      pts.append(QPointF(phi, std::abs(c.amplitude[k])));
      aMax = std::max(aMax, std::abs(c.amplitude[k]));
    }
    s->replace(pts);
    addSeries(0, s);
    m_curves.push_back(s);

    // Speed labels at the first and the last point. Qt Charts labels a point only with its
    // own coordinates, so each end is a one-point series whose label format is the speed.
    auto addSpeedLabel = [&](const QPointF& point, double speedRpm)
    {
      auto* end = new QScatterSeries;
      end->setName(c.name + tr(" speed"));
      end->setMarkerSize(7.0);
      end->setColor(curveColour(static_cast<int>(i)));
      end->replace(QList<QPointF>{ point });
      end->setPointLabelsVisible(true);
      end->setPointLabelsClipping(false);
      end->setPointLabelsColor(curveColour(static_cast<int>(i)).darker(150));
      end->setPointLabelsFormat(QStringLiteral("%1 rpm").arg(speedRpm, 0, 'f', 0));
      addSeries(0, end, false);
    };
    if (!pts.isEmpty())
    {
      addSpeedLabel(pts.front(), c.speedRpm.front());
      if (pts.size() > 1)
        addSpeedLabel(pts.back(), c.speedRpm[n - 1]);
    }
  }
  setHomeRange(0, AxisRange{ 0.0, 360.0, 0.0, aMax > 0.0 ? aMax * 1.1 : 1.0 });
  resetZoom();
}

QLineSeries* PolarView::curveSeries(int curve) const
{
  return m_curves.at(curve);
}

QString PolarView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  ts << "curve,origin,speed [rpm],amplitude [" << m_data.unit << " 0-pk],phase lag [deg]\n";
  for (const VectorCurve& c : m_data.curves)
  {
    const std::size_t n = std::min({ c.speedRpm.size(), c.amplitude.size(), c.phaseLagDeg.size() });
    for (std::size_t k = 0; k < n; ++k)
      ts << csvField(c.name) << ',' << (c.origin == CurveOrigin::Model ? "model" : "measured")
         << ',' << csvNumber(c.speedRpm[k]) << ',' << csvNumber(c.amplitude[k]) << ','
         << csvNumber(c.phaseLagDeg[k]) << '\n';
  }
  return out;
}

} // namespace rotortwin::views
