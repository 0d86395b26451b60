#include "views/OrbitView.h"

#include <QChart>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QScatterSeries>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::views
{

OrbitView::OrbitView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane();
  m_x = new QValueAxis;
  m_y = new QValueAxis;
  setAxes(0, m_x, m_y);
  m_x->setTitleText(tr("x [µm]"));
  m_y->setTitleText(tr("y [µm]"));
  auto* row = new QWidget(this);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(6, 2, 6, 2);
  m_groupCombo = new QComboBox(row);
  m_groupCombo->setObjectName(QStringLiteral("orbitStation"));
  m_groupCombo->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  layout->addWidget(new QLabel(tr("Station:"), row));
  layout->addWidget(m_groupCombo);
  layout->addStretch(1);
  addControlRow(row);
  connect(m_groupCombo,
          &QComboBox::activated,
          this,
          [this](int index) { showGroup(m_groupCombo->itemData(index).toString()); });
}

QStringList OrbitView::groups() const
{
  QStringList out;
  for (const OrbitCurve& c : m_data.curves)
    if (!c.group.isEmpty() && !out.contains(c.group))
      out << c.group;
  return out;
}

QString OrbitView::shownGroup() const
{
  return m_group;
}

void OrbitView::showGroup(const QString& group)
{
  m_group = groups().contains(group) ? group : QString();
  rebuild();
}

std::vector<const OrbitCurve*> OrbitView::shownCurves() const
{
  std::vector<const OrbitCurve*> out;
  for (const OrbitCurve& c : m_data.curves)
    if (m_group.isEmpty() || c.group == m_group)
      out.push_back(&c);
  return out;
}

void OrbitView::setData(OrbitData data)
{
  m_data = std::move(data);
  const QStringList g = groups();
  if (!g.contains(m_group))
    m_group = g.isEmpty() ? QString() : g.front();
  rebuild();
}

void OrbitView::rebuild()
{
  {
    const QSignalBlocker block(m_groupCombo);
    m_groupCombo->clear();
    m_groupCombo->addItem(tr("all stations"), QString());
    for (const QString& g : groups())
      m_groupCombo->addItem(g, g);
    m_groupCombo->setCurrentIndex(std::max(0, m_groupCombo->findData(m_group)));
    m_groupCombo->setEnabled(!groups().isEmpty());
  }
  clearSeries(0);
  m_x->setTitleText(tr("x (horizontal) [%1]").arg(m_data.unit));
  m_y->setTitleText(tr("y (vertical) [%1]").arg(m_data.unit));

  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  double cx = 0.0, cy = 0.0;
  double xMin = lo, xMax = hi, yMin = lo, yMax = hi;
  const auto shown = shownCurves();
  for (std::size_t i = 0; i < shown.size(); ++i)
  {
    const OrbitCurve& c = *shown[i];
    const std::size_t n = std::min(c.x.size(), c.y.size());
    auto* s = new QLineSeries;
    s->setName(c.name + (c.filtered ? tr(" (filtered)") : tr(" (direct)")));
    s->setPen(curvePen(static_cast<int>(i), c.origin, c.filtered ? 2.5 : 1.0));
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(n));
    for (std::size_t k = 0; k < n; ++k)
    {
      if (!std::isfinite(c.x[k]) || !std::isfinite(c.y[k]))
        continue;
      pts.append(QPointF(c.x[k], c.y[k]));
      xMin = std::min(xMin, c.x[k]);
      xMax = std::max(xMax, c.x[k]);
      yMin = std::min(yMin, c.y[k]);
      yMax = std::max(yMax, c.y[k]);
    }
    s->replace(pts);
    addSeries(0, s);

    if (!c.keyphasorIndices.empty())
    {
      auto* dots = new QScatterSeries;
      dots->setName(c.name + tr(" keyphasor"));
      dots->setMarkerShape(QScatterSeries::MarkerShapeCircle);
      dots->setMarkerSize(c.filtered ? 9.0 : 7.0);
      dots->setColor(curveColour(static_cast<int>(i)).darker(140));
      dots->setBorderColor(Qt::white);
      QList<QPointF> kp;
      for (std::size_t k : c.keyphasorIndices)
        if (k < n)
          kp.append(QPointF(c.x[k], c.y[k]));
      dots->replace(kp);
      // One legend entry for all keyphasor dots is enough.
      addSeries(0, dots, i == 0);
      if (i == 0)
        dots->setName(tr("Keyphasor"));
    }
  }
  if (std::isfinite(xMin))
  {
    cx = 0.5 * (xMin + xMax);
    cy = 0.5 * (yMin + yMax);
    const double half = 0.55 * std::max({ xMax - xMin, yMax - yMin, 1e-12 });
    lo = -half;
    hi = half;
  }
  else
  {
    lo = -1.0;
    hi = 1.0;
  }
  setHomeRange(0, AxisRange{ cx + lo, cx + hi, cy + lo, cy + hi });
  resetZoom();
}

double OrbitView::unitsPerPixelX() const
{
  return (m_x->max() - m_x->min()) / std::max(plotAreaPx(0).width(), 1.0);
}

double OrbitView::unitsPerPixelY() const
{
  return (m_y->max() - m_y->min()) / std::max(plotAreaPx(0).height(), 1.0);
}

void OrbitView::onViewRangeChanged(int)
{
  enforceEqualAspect();
}

void OrbitView::enforceEqualAspect()
{
  // Widen whichever axis shows fewer units per pixel, about its centre, so a circular orbit
  // is drawn as a circle.
  const QRectF area = plotAreaPx(0);
  if (area.width() < 2.0 || area.height() < 2.0)
    return;
  const double ux = (m_x->max() - m_x->min()) / area.width();
  const double uy = (m_y->max() - m_y->min()) / area.height();
  if (!(ux > 0.0) || !(uy > 0.0))
    return;
  // Within half a percent is equal: label relayouts must not start a chain of corrections.
  if (std::abs(ux - uy) <= 0.005 * std::max(ux, uy))
    return;
  if (ux < uy)
  {
    const double c = 0.5 * (m_x->min() + m_x->max());
    const double half = 0.5 * uy * area.width();
    setAxisRange(0, m_x, c - half, c + half);
  }
  else if (uy < ux)
  {
    const double c = 0.5 * (m_y->min() + m_y->max());
    const double half = 0.5 * ux * area.height();
    setAxisRange(0, m_y, c - half, c + half);
  }
}

QString OrbitView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  ts << "curve,filtered,origin,index,x [" << m_data.unit << "],y [" << m_data.unit
     << "],keyphasor\n";
  for (const OrbitCurve& c : m_data.curves)
  {
    const std::size_t n = std::min(c.x.size(), c.y.size());
    std::vector<bool> kp(n, false);
    for (std::size_t k : c.keyphasorIndices)
      if (k < n)
        kp[k] = true;
    for (std::size_t k = 0; k < n; ++k)
      ts << csvField(c.name) << ',' << (c.filtered ? 1 : 0) << ','
         << (c.origin == CurveOrigin::Model ? "model" : "measured") << ',' << k << ','
         << csvNumber(c.x[k]) << ',' << csvNumber(c.y[k]) << ',' << (kp[k] ? 1 : 0) << '\n';
  }
  return out;
}

} // namespace rotortwin::views
