#include "views/SpectrumView.h"

#include "views/LabelLayout.h"

#include <QAction>
#include <QChart>
#include <QGraphicsSimpleTextItem>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMenu>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::views
{

namespace
{
/// Smallest amplitude drawn on the log axis, relative to the largest (120 dB below it).
constexpr double kLogFloorRelative = 1e-6;
} // namespace

SpectrumView::SpectrumView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane();
  auto* x = new QValueAxis;
  auto* y = new QValueAxis;
  x->setTitleText(tr("Frequency [Hz]"));
  setAxes(0, x, y);
}

SpectrumView::~SpectrumView() = default;

void SpectrumView::setData(SpectrumData data)
{
  m_data = std::move(data);
  rebuild();
}

void SpectrumView::setLogAmplitude(bool log)
{
  if (log == m_log)
    return;
  m_log = log;
  rebuild();
}

QLineSeries* SpectrumView::curveSeries(int curve) const
{
  return m_curves.at(curve);
}

QStringList SpectrumView::peakLabels() const
{
  QStringList out;
  for (const Peak& p : m_peaks)
    out << p.item->text();
  return out;
}

void SpectrumView::rebuild()
{
  clearSeries(0);
  m_curves.clear();
  m_drawn.clear();
  m_harmonics.clear();
  for (auto* item : m_harmonicLabels)
    delete item;
  m_harmonicLabels.clear();
  for (const Peak& p : m_peaks)
    delete p.item;
  m_peaks.clear();

  const bool dB = m_data.decibel;
  const bool logAxis = m_log && !dB;
  double fMin = std::numeric_limits<double>::infinity();
  double fMax = -fMin;
  double aMax = 0.0;
  // Levels in dB: their range (they may be negative).
  double dbMin = std::numeric_limits<double>::infinity();
  double dbMax = -dbMin;
  for (const SpectrumCurve& c : m_data.curves)
    for (std::size_t k = 0; k < std::min(c.frequencyHz.size(), c.amplitude.size()); ++k)
      if (std::isfinite(c.frequencyHz[k]) && std::isfinite(c.amplitude[k]))
      {
        fMin = std::min(fMin, c.frequencyHz[k]);
        fMax = std::max(fMax, c.frequencyHz[k]);
        aMax = std::max(aMax, std::abs(c.amplitude[k]));
        dbMin = std::min(dbMin, c.amplitude[k]);
        dbMax = std::max(dbMax, c.amplitude[k]);
      }
  if (!std::isfinite(fMin) || !(fMax > fMin))
  {
    fMin = 0.0;
    fMax = 1.0;
  }
  if (!(aMax > 0.0))
    aMax = 1.0;
  const bool full = fMin < 0.0;
  // The log axis starts a factor of two below the smallest positive amplitude, but no more
  // than 120 dB below the largest.
  double aMinPositive = aMax;
  for (const SpectrumCurve& c : m_data.curves)
    for (double a : c.amplitude)
      if (std::isfinite(a) && std::abs(a) > 0.0)
        aMinPositive = std::min(aMinPositive, std::abs(a));
  const double floor = std::max(aMax * kLogFloorRelative, 0.5 * aMinPositive);

  QAbstractAxis* y = nullptr;
  const QString yTitle = !m_data.amplitudeTitle.isEmpty() ? m_data.amplitudeTitle
                         : dB ? tr("Level [dB re 1 %1]").arg(m_data.unit)
                              : tr("Amplitude [%1 0-pk]").arg(m_data.unit);
  if (logAxis)
  {
    auto* axis = new QLogValueAxis;
    axis->setBase(10.0);
    axis->setLabelFormat(QStringLiteral("%.0e"));
    axis->setTitleText(yTitle);
    y = axis;
  }
  else
  {
    auto* axis = new QValueAxis;
    axis->setTitleText(yTitle);
    y = axis;
  }
  replaceYAxis(0, y);
  xAxis(0)->setTitleText(full ? tr("Frequency [Hz] (negative: backward whirl, positive: forward)")
                              : tr("Frequency [Hz]"));

  for (std::size_t i = 0; i < m_data.curves.size(); ++i)
  {
    const SpectrumCurve& c = m_data.curves[i];
    auto* s = new QLineSeries;
    s->setName(c.name);
    s->setPen(curvePen(static_cast<int>(i), c.origin, 1.2));
    Drawn drawn;
    const std::size_t n = std::min(c.frequencyHz.size(), c.amplitude.size());
    drawn.points.reserve(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      double a = dB ? c.amplitude[k] : std::abs(c.amplitude[k]);
      if (!std::isfinite(a) || !std::isfinite(c.frequencyHz[k]))
        continue;
      if (logAxis)
        a = std::max(a, floor);
      drawn.points.emplace_back(c.frequencyHz[k], a);
    }
    drawn.decimated = drawn.points.size() > kRawPointLimit;
    if (!drawn.decimated)
      s->replace(QList<QPointF>(drawn.points.begin(), drawn.points.end()));
    addSeries(0, s);
    m_curves.push_back(s);
    m_drawn.push_back(std::move(drawn));

    // Peak labels: the highest strict local maxima of this curve (display only).
    std::vector<std::size_t> maxima;
    for (std::size_t k = 1; k + 1 < n; ++k)
      if (c.amplitude[k] > c.amplitude[k - 1] && c.amplitude[k] >= c.amplitude[k + 1])
        maxima.push_back(k);
    std::sort(maxima.begin(),
              maxima.end(),
              [&](std::size_t a, std::size_t b) { return c.amplitude[a] > c.amplitude[b]; });
    const std::size_t count =
      std::min(maxima.size(), static_cast<std::size_t>(std::max(0, m_data.peakLabelCount)));
    for (std::size_t p = 0; p < count; ++p)
    {
      const std::size_t k = maxima[p];
      auto* item = new QGraphicsSimpleTextItem(chart());
      item->setText(QStringLiteral("%1 Hz: %2 %3")
                      .arg(c.frequencyHz[k], 0, 'f', 2)
                      .arg(c.amplitude[k], 0, 'g', 3)
                      .arg(dB ? QStringLiteral("dB") : m_data.unit));
      item->setBrush(curveColour(static_cast<int>(i)).darker(150));
      item->setZValue(10);
      m_peaks.push_back(Peak{ c.frequencyHz[k],
                              dB ? c.amplitude[k] : std::abs(c.amplitude[k]),
                              item,
                              static_cast<int>(i) });
    }
  }

  const bool dbRange = dB && std::isfinite(dbMin);
  const double dbPad = dbRange ? std::max(0.05 * (dbMax - dbMin), 1.0) : 0.0;
  const double yLo = dbRange ? dbMin - dbPad : logAxis ? floor : 0.0;
  const double yHi = dbRange ? dbMax + 2.0 * dbPad : logAxis ? aMax * 3.0 : aMax * 1.15;
  if (m_data.runningSpeedHz > 0.0)
  {
    for (int n = 1; n <= m_data.harmonicCount; ++n)
      for (int sign : { 1, -1 })
      {
        const double f = sign * n * m_data.runningSpeedHz;
        if (f < fMin || f > fMax)
          continue;
        auto* s = new QLineSeries;
        s->setName(tr("%1x").arg(sign * n));
        QPen pen(QColor(90, 90, 90));
        pen.setStyle(Qt::DotLine);
        pen.setWidthF(1.0);
        s->setPen(pen);
        s->replace(QList<QPointF>{ QPointF(f, yLo), QPointF(f, yHi) });
        addSeries(0, s, false);
        m_harmonics.push_back(s);
        auto* label = new QGraphicsSimpleTextItem(chart());
        label->setText(tr("%1x").arg(sign * n));
        label->setBrush(QColor(70, 70, 70));
        label->setZValue(10);
        label->setData(0, f);
        m_harmonicLabels.push_back(label);
      }
  }

  // The home view of a half spectrum spans the content: a quarter beyond the highest line within 40
  // dB of the largest (and the harmonic cursors), so a 20 Hz rotor is not a sliver on a 1.3 kHz
  // axis.
  double content = 0.0;
  for (const SpectrumCurve& c : m_data.curves)
    for (std::size_t k = 0; k < std::min(c.frequencyHz.size(), c.amplitude.size()); ++k)
      if (std::isfinite(c.amplitude[k]) &&
          (dB ? c.amplitude[k] >= dbMax - 40.0 : std::abs(c.amplitude[k]) >= 0.01 * aMax))
        content = std::max(content, std::abs(c.frequencyHz[k]));
  if (m_data.runningSpeedHz > 0.0)
    content = std::max(content, (m_data.harmonicCount + 0.5) * m_data.runningSpeedHz);
  const double span = 1.25 * content + 0.01 * (fMax - fMin);
  // Full spectra keep their symmetric range (forward and backward whirl side by side).
  const double homeMax = !full && content > 0.0 ? std::min(fMax, span) : fMax;
  setHomeRange(0, AxisRange{ fMin, homeMax > fMin ? homeMax : fMax, yLo, yHi });
  resetZoom();
  redecimate();
}

void SpectrumView::onViewRangeChanged(int)
{
  redecimate();
  placeLabels();
}

void SpectrumView::redecimate()
{
  // Min and max of each pixel column of the visible frequency range (two columns per pixel),
  // and the points just outside it so the line reaches the edges. The points are sorted by
  // frequency (a spectrum's grid).
  const AxisRange range = visibleRange(0);
  const double widthPx = std::max(chart()->plotArea().width(), 800.0);
  const std::size_t columns = static_cast<std::size_t>(2.0 * widthPx);
  for (std::size_t i = 0; i < m_drawn.size() && i < m_curves.size(); ++i)
  {
    const Drawn& d = m_drawn[i];
    if (!d.decimated)
      continue;
    const auto byX = [](const QPointF& p, double x) { return p.x() < x; };
    auto first = std::lower_bound(d.points.begin(), d.points.end(), range.xMin, byX);
    auto last = std::lower_bound(first, d.points.end(), range.xMax, byX);
    if (first != d.points.begin())
      --first;
    if (last != d.points.end())
      ++last;
    QList<QPointF> out;
    const auto count = static_cast<std::size_t>(last - first);
    if (count <= 2 * columns)
      out = QList<QPointF>(first, last);
    else
    {
      out.reserve(static_cast<qsizetype>(2 * columns + 2));
      const double x0 = first->x(), dx = ((last - 1)->x() - x0) / static_cast<double>(columns);
      auto it = first;
      for (std::size_t col = 0; col < columns && it != last; ++col)
      {
        const double edge = col + 1 == columns ? (last - 1)->x() : x0 + dx * (col + 1);
        auto lo = it, hi = it;
        for (; it != last && (it->x() <= edge || it == lo); ++it)
        {
          if (it->y() < lo->y())
            lo = it;
          if (it->y() > hi->y())
            hi = it;
        }
        // In frequency order, so the line runs left to right.
        if (lo == hi)
          out.append(*lo);
        else if (lo->x() < hi->x())
          out << *lo << *hi;
        else
          out << *hi << *lo;
      }
    }
    m_curves[i]->replace(out);
  }
}

void SpectrumView::placeLabels()
{
  if (m_curves.empty())
    return;
  const QRectF area = chart()->plotArea();
  // Harmonic names along the top edge first (short, one per line), then the peak values from
  // the highest peak down; a label that finds no free place within a few lines is left out
  // rather than drawn over another.
  LabelLayout layout(area.adjusted(-2, -2, 2, 2));
  for (auto* label : m_harmonicLabels)
  {
    const double f = label->data(0).toDouble();
    const QPointF pos = chart()->mapToPosition(QPointF(f, 1.0), m_curves[0]);
    const QRectF box = label->boundingRect();
    std::optional<QRectF> at;
    if (pos.x() >= area.left() && pos.x() <= area.right())
      at = layout.place(LabelLayout::stacked(
        QPointF(pos.x() + 2, area.top() + 2), box.size(), QPointF(0, box.height()), 2));
    label->setVisible(at.has_value());
    if (at)
      label->setPos(at->topLeft());
  }
  std::vector<const Peak*> byHeight;
  for (const Peak& p : m_peaks)
    byHeight.push_back(&p);
  std::stable_sort(byHeight.begin(),
                   byHeight.end(),
                   [](const Peak* a, const Peak* b) { return a->amplitude > b->amplitude; });
  for (const Peak* p : byHeight)
  {
    const QPointF pos = chart()->mapToPosition(QPointF(p->frequencyHz, p->amplitude), m_curves[0]);
    const QRectF box = p->item->boundingRect();
    std::optional<QRectF> at;
    if (area.contains(pos))
    {
      // Centred above the peak, then further up, then beside it to the right and the left.
      std::vector<QRectF> candidates =
        LabelLayout::stacked(QPointF(pos.x() - box.width() / 2, pos.y() - box.height() - 2),
                             box.size(),
                             QPointF(0, -box.height()),
                             3);
      for (const QRectF& c : LabelLayout::stacked(QPointF(pos.x() + 4, pos.y() - box.height() / 2),
                                                  box.size(),
                                                  QPointF(0, box.height()),
                                                  2))
        candidates.push_back(c);
      for (const QRectF& c :
           LabelLayout::stacked(QPointF(pos.x() - box.width() - 4, pos.y() - box.height() / 2),
                                box.size(),
                                QPointF(0, box.height()),
                                2))
        candidates.push_back(c);
      at = layout.place(candidates);
    }
    p->item->setVisible(at.has_value());
    if (at)
      p->item->setPos(at->topLeft());
  }
}

void SpectrumView::addContextActions(QMenu* menu)
{
  QAction* log = menu->addAction(tr("Log amplitude"));
  log->setCheckable(true);
  log->setChecked(m_log && !m_data.decibel);
  log->setEnabled(!m_data.decibel); // levels in dB are already logarithmic
  connect(log, &QAction::toggled, this, [this](bool on) { setLogAmplitude(on); });
}

QString SpectrumView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  if (m_data.decibel)
    ts << "curve,origin,frequency [Hz],level [dB re 1 " << m_data.unit << "]\n";
  else
    ts << "curve,origin,frequency [Hz],amplitude [" << m_data.unit << " 0-pk]\n";
  for (const SpectrumCurve& c : m_data.curves)
    for (std::size_t k = 0; k < std::min(c.frequencyHz.size(), c.amplitude.size()); ++k)
      ts << csvField(c.name) << ',' << (c.origin == CurveOrigin::Model ? "model" : "measured")
         << ',' << csvNumber(c.frequencyHz[k]) << ',' << csvNumber(c.amplitude[k]) << '\n';
  if (m_data.runningSpeedHz > 0.0)
    ts << "# running speed [Hz]," << csvNumber(m_data.runningSpeedHz) << '\n';
  return out;
}

} // namespace rotortwin::views
