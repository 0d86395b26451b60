#include "views/BodeView.h"

#include "views/AxisTicks.h"

#include <QChart>
#include <QLineSeries>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::views
{

BodeView::BodeView(QWidget* parent)
  : ChartViewBase(parent)
{
  for (int p = 0; p < 2; ++p)
  {
    addPane();
    auto* x = new QValueAxis;
    auto* y = new QValueAxis;
    x->setTitleText(tr("Speed [rpm]"));
    setAxes(p, x, y);
  }
  chart(1)->legend()->hide();
  setLinkedX(true);
}

void BodeView::setData(VectorResponseData data)
{
  // The same curves with new values (live tuning): the series stay and only their points are
  // replaced, so the legend and the series' graphics items are not rebuilt at every step.
  bool sameCurves =
    data.curves.size() == m_data.curves.size() && m_amplitude.size() == data.curves.size();
  for (std::size_t i = 0; sameCurves && i < data.curves.size(); ++i)
    sameCurves = data.curves[i].name == m_data.curves[i].name &&
                 data.curves[i].origin == m_data.curves[i].origin;
  // A curve whose values did not change (the measurement while the model is tuned) keeps its
  // points: replacing them re-lays out the whole series.
  std::vector<bool> unchanged(data.curves.size(), false);
  if (sameCurves)
    for (std::size_t i = 0; i < data.curves.size(); ++i)
      unchanged[i] = data.curves[i].speedRpm == m_data.curves[i].speedRpm &&
                     data.curves[i].amplitude == m_data.curves[i].amplitude &&
                     data.curves[i].phaseLagDeg == m_data.curves[i].phaseLagDeg &&
                     data.curves[i].wrapPhase == m_data.curves[i].wrapPhase;
  m_data = std::move(data);
  if (!sameCurves)
  {
    clearSeries(0);
    clearSeries(1);
    m_amplitude.clear();
    m_phase.clear();
  }
  yAxis(0)->setTitleText(tr("Amplitude [%1 0-pk]").arg(m_data.unit));
  yAxis(1)->setTitleText(tr("Phase lag [deg]"));

  double sMin = std::numeric_limits<double>::infinity();
  double sMax = -sMin;
  double aMax = 0.0;
  for (std::size_t i = 0; i < m_data.curves.size(); ++i)
  {
    const VectorCurve& c = m_data.curves[i];
    QLineSeries* amp = sameCurves ? m_amplitude[i] : new QLineSeries;
    QLineSeries* ph = sameCurves ? m_phase[i] : new QLineSeries;
    if (!sameCurves)
    {
      amp->setName(c.name);
      ph->setName(c.name);
      amp->setPen(curvePen(static_cast<int>(i), c.origin, 1.8));
      ph->setPen(curvePen(static_cast<int>(i), c.origin, 1.8));
    }
    QList<QPointF> a, p;
    const std::size_t n = std::min(c.speedRpm.size(), c.amplitude.size());
    for (std::size_t k = 0; k < n; ++k)
    {
      if (!std::isfinite(c.speedRpm[k]) || !std::isfinite(c.amplitude[k]))
        continue;
      a.append(QPointF(c.speedRpm[k], c.amplitude[k]));
      sMin = std::min(sMin, c.speedRpm[k]);
      sMax = std::max(sMax, c.speedRpm[k]);
      aMax = std::max(aMax, c.amplitude[k]);
      if (k < c.phaseLagDeg.size() && std::isfinite(c.phaseLagDeg[k]))
      {
        // Phase lag wraps 0..360; a jump of more than 180 degrees starts a new branch, drawn
        // by lifting the following points by a full turn so the curve stays continuous.
        double phi = std::fmod(std::fmod(c.phaseLagDeg[k], 360.0) + 360.0, 360.0);
        if (!p.isEmpty() && !c.wrapPhase)
        {
          while (phi - p.back().y() > 180.0)
            phi -= 360.0;
          while (p.back().y() - phi > 180.0)
            phi += 360.0;
        }
        p.append(QPointF(c.speedRpm[k], phi));
      }
    }
    if (!unchanged[i])
    {
      amp->replace(a);
      ph->replace(p);
    }
    if (!sameCurves)
    {
      addSeries(0, amp);
      addSeries(1, ph);
      m_amplitude.push_back(amp);
      m_phase.push_back(ph);
    }
  }
  if (!std::isfinite(sMin) || !(sMax > sMin))
  {
    sMin = 0.0;
    sMax = 1.0;
  }
  double pMin = 0.0, pMax = 360.0;
  for (QLineSeries* s : m_phase)
    for (const QPointF& q : s->points())
    {
      pMin = std::min(pMin, std::floor(q.y() / 90.0) * 90.0);
      pMax = std::max(pMax, std::ceil(q.y() / 90.0) * 90.0);
    }
  setHomeRange(0, AxisRange{ sMin, sMax, 0.0, aMax > 0.0 ? aMax * 1.1 : 1.0 });
  setHomeRange(1, AxisRange{ sMin, sMax, pMin, pMax });
  if (auto* py = qobject_cast<QValueAxis*>(yAxis(1)))
  {
    // Phase ticks every 90 degrees (multiples of 90 when zoomed far out).
    py->setProperty(AxisTicks::kPreferredIntervalProperty, 90.0);
  }
  resetZoom();
}

QLineSeries* BodeView::amplitudeSeries(int curve) const
{
  return m_amplitude.at(curve);
}

QLineSeries* BodeView::phaseSeries(int curve) const
{
  return m_phase.at(curve);
}

QString BodeView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  ts << "curve,origin,speed [rpm],amplitude [" << m_data.unit << " 0-pk],phase lag [deg]\n";
  for (const VectorCurve& c : m_data.curves)
  {
    const std::size_t n = std::min(c.speedRpm.size(), c.amplitude.size());
    for (std::size_t k = 0; k < n; ++k)
      ts << csvField(c.name) << ',' << (c.origin == CurveOrigin::Model ? "model" : "measured")
         << ',' << csvNumber(c.speedRpm[k]) << ',' << csvNumber(c.amplitude[k]) << ','
         << (k < c.phaseLagDeg.size() ? csvNumber(c.phaseLagDeg[k]) : QString()) << '\n';
  }
  return out;
}

} // namespace rotortwin::views
