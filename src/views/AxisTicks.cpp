#include "views/AxisTicks.h"

#include <QValueAxis>
#include <QVariant>

#include <algorithm>
#include <cmath>

namespace rotortwin::views
{

int AxisTicks::targetIntervals(double lengthPx)
{
  if (!std::isfinite(lengthPx))
    return 2;
  return std::clamp(static_cast<int>(lengthPx / 110.0), 2, 10);
}

double AxisTicks::niceInterval(double span, int targetIntervals)
{
  const double raw = span / std::max(1, targetIntervals);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

double AxisTicks::intervalFor(const QValueAxis* axis, double span, double lengthPx)
{
  const double nice = niceInterval(span, targetIntervals(lengthPx));
  const double preferred = axis->property(kPreferredIntervalProperty).toDouble();
  if (!(preferred > 0.0))
    return nice;
  if (span / preferred <= kMaxIntervals)
    return preferred;
  // Too many at the preferred spacing (zoomed far out): whole multiples of it.
  return preferred * std::ceil(nice / preferred);
}

void AxisTicks::setRange(QValueAxis* axis, double min, double max, double lengthPx)
{
  if (!axis || !(max > min) || !std::isfinite(min) || !std::isfinite(max))
    return;
  if (axis->tickType() != QValueAxis::TicksDynamic)
  {
    axis->setRange(min, max);
    return;
  }
  const double next = intervalFor(axis, max - min, lengthPx);
  const double current = axis->tickInterval();
  if (!(next > 0.0) || !std::isfinite(next))
  {
    // A span too small for doubles to space: fixed ticks instead of a zero interval.
    axis->setTickType(QValueAxis::TicksFixed);
    axis->setRange(min, max);
    return;
  }
  // Coarser interval first (the old range with a coarser interval has fewer ticks than it had),
  // finer interval last (the new range with the old, coarser interval has fewer than it will).
  if (!(current > 0.0) || next >= current)
  {
    axis->setTickInterval(next);
    axis->setRange(min, max);
  }
  else
  {
    axis->setRange(min, max);
    axis->setTickInterval(next);
  }
}

void AxisTicks::fit(QValueAxis* axis, double lengthPx)
{
  if (!axis)
    return;
  const double span = axis->max() - axis->min();
  if (!(span > 0.0) || !std::isfinite(span))
    return;
  const double interval = intervalFor(axis, span, lengthPx);
  if (!(interval > 0.0) || !std::isfinite(interval))
    return;
  axis->setTickAnchor(0.0);
  // Interval before type: switching a fixed-count axis to dynamic ticks must not meet Qt's
  // default (or a stale) interval.
  axis->setTickInterval(interval);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setLabelFormat(QStringLiteral("%.4g"));
}

qint64 AxisTicks::ticksBuilt(const QValueAxis* axis)
{
  if (!axis)
    return 0;
  if (axis->tickType() != QValueAxis::TicksDynamic)
    return axis->tickCount();
  const double interval = axis->tickInterval();
  const double span = axis->max() - axis->min();
  if (!(interval > 0.0) || !(span >= 0.0))
    return 0;
  const double count = std::floor(span / interval) + 1.0;
  return count > 1e15 ? qint64(1e15) : static_cast<qint64>(count);
}

} // namespace rotortwin::views
