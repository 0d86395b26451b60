#pragma once
/// Tick spacing of the charts' value axes, and range changes that never make Qt Charts build
/// more ticks than the axis can show.
///
/// Qt Charts builds one graphics item (line, label, grid line) per tick synchronously inside
/// QValueAxis::setRange() and setTickInterval(). With dynamic ticks, the count is
/// (max - min) / interval, so giving an axis that showed 0..1 in steps of 0.1 a range of
/// 0..6000 Hz builds 60 000 ticks before the caller can fix the interval: minutes of GUI thread.
/// Every range change of a value axis therefore goes through setRange() below, which changes the
/// interval and the range in the order that keeps the count bounded at each step.

#include <QtGlobal>

class QValueAxis;

namespace rotortwin::views
{

class AxisTicks
{
public:
  /// Name of a QValueAxis property: the axis's own tick interval (e.g. 90 degrees for phase),
  /// used as long as it gives no more ticks than the axis has room for, else a multiple of it.
  static constexpr const char* kPreferredIntervalProperty = "rotortwinPreferredTickInterval";

  /// Tick intervals an axis of this length (pixels) shows: about one per 110 px, 2 to 10.
  static int targetIntervals(double lengthPx);

  /// The largest number of intervals setRange() and fit() ever leave on an axis. niceInterval()
  /// rounds the raw step down by at most a factor 1.5 (1, 2, 5 steps) and the preferred interval
  /// is widened when it exceeds this, so 10 * 1.5 plus rounding at both ends stays below it.
  static constexpr int kMaxIntervals = 20;

  /// A spacing of 1, 2 or 5 times a power of ten giving about `targetIntervals` over `span`.
  static double niceInterval(double span, int targetIntervals);

  /// The dynamic tick interval for `span` on an axis of `lengthPx`: the preferred interval of
  /// the axis when it fits, else a nice interval (never smaller than the preferred one).
  static double intervalFor(const QValueAxis* axis, double span, double lengthPx);

  /// Set the range of a value axis. A dynamic-tick axis gets the interval for the new range in
  /// the same step, applied before the range when it is the coarser one and after it when it is
  /// the finer one, so neither the old range with the new interval nor the new range with the
  /// old interval ever has more than kMaxIntervals ticks. Fixed-count axes just take the range.
  static void setRange(QValueAxis* axis, double min, double max, double lengthPx);

  /// Switch a value axis to dynamic ticks spaced for its current range and length (anchored at
  /// zero, labels with four significant digits).
  static void fit(QValueAxis* axis, double lengthPx);

  /// The number of ticks Qt Charts builds for the axis as it stands: tickCount() for fixed
  /// ticks, the multiples of the interval within the range for dynamic ones.
  static qint64 ticksBuilt(const QValueAxis* axis);
};

} // namespace rotortwin::views
