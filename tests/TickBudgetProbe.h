#pragma once
/// Watches the value and log axes of every chart under a widget and records each moment an
/// axis is asked to build more ticks than its chart has pixels along it. Qt Charts builds one
/// graphics item per tick synchronously in setRange() / setTickInterval(), so such a request is
/// what froze the window for minutes (issue 9): a test that sees one fails.
///
/// The tick count is computed here from Qt Charts' own rule, not from the project's code:
/// fixed ticks: tickCount(); dynamic ticks: every multiple of tickInterval() from the anchor
/// within [min, max], i.e. floor(span / interval) + 1; log axes: one tick per power of the base
/// within the range. The pixel budget is the chart's size along the axis (its plot area is
/// smaller still), but at least kMinBudget: a chart not laid out yet has no size, and the few
/// ticks any axis has (Qt's default is 5) are not what froze the window.
///
/// After recording a violation the probe switches that axis to 5 fixed ticks, so that a failing
/// test reports in seconds instead of building a hundred thousand items first.

#include <QAbstractAxis>
#include <QChart>
#include <QChartView>
#include <QLogValueAxis>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QValueAxis>
#include <QWidget>

#include <algorithm>
#include <cmath>

namespace rotortwin::test
{

class TickBudgetProbe : public QObject
{
public:
  static constexpr double kMinBudget = 32.0;

  explicit TickBudgetProbe(QWidget* root)
    : m_root(root)
  {
    attach();
  }

  /// Attach to axes created since the last call (views replace axes, e.g. linear <-> log).
  void attach()
  {
    if (!m_root)
      return;
    // A QChart belongs to its view's scene, not to the widget tree: reach it through the views.
    for (QChartView* view : m_root->findChildren<QChartView*>())
      if (QChart* chart = view->chart())
        for (QAbstractAxis* axis : chart->axes())
          watch(chart, axis);
  }

  /// Ticks Qt Charts builds for the axis as it stands now.
  static double ticksOf(const QAbstractAxis* axis)
  {
    if (auto* v = qobject_cast<const QValueAxis*>(axis))
    {
      if (v->tickType() != QValueAxis::TicksDynamic)
        return v->tickCount();
      const double span = v->max() - v->min();
      if (!(v->tickInterval() > 0.0) || !(span >= 0.0))
        return 0.0;
      return std::floor(span / v->tickInterval()) + 1.0;
    }
    if (auto* l = qobject_cast<const QLogValueAxis*>(axis))
    {
      if (!(l->min() > 0.0) || !(l->max() > l->min()) || !(l->base() > 1.0))
        return 0.0;
      const double lb = std::log(l->base());
      return std::floor(std::log(l->max()) / lb) - std::ceil(std::log(l->min()) / lb) + 1.0;
    }
    return 0.0;
  }

  /// Largest ticks-per-pixel ratio seen, and the descriptions of the violations.
  double worstRatio() const { return m_worst; }
  const QStringList& violations() const { return m_violations; }

private:
  void watch(QChart* chart, QAbstractAxis* axis)
  {
    // A property on the axis, not a pointer set: a new axis may reuse a deleted one's address.
    if (axis->property(kWatchedProperty).toBool())
      return;
    axis->setProperty(kWatchedProperty, true);
    QPointer<QChart> c(chart);
    QPointer<QAbstractAxis> a(axis);
    auto check = [this, c, a]
    {
      if (c && a)
        inspect(c, a);
    };
    if (auto* v = qobject_cast<QValueAxis*>(axis))
    {
      connect(v, &QValueAxis::minChanged, this, check);
      connect(v, &QValueAxis::maxChanged, this, check);
      connect(v, &QValueAxis::tickIntervalChanged, this, check);
      connect(v, &QValueAxis::tickTypeChanged, this, check);
      connect(v, &QValueAxis::tickCountChanged, this, check);
    }
    else if (auto* l = qobject_cast<QLogValueAxis*>(axis))
    {
      connect(l, &QLogValueAxis::minChanged, this, check);
      connect(l, &QLogValueAxis::maxChanged, this, check);
    }
    inspect(chart, axis);
  }

  void inspect(QChart* chart, QAbstractAxis* axis)
  {
    const QSizeF size = chart->size();
    const double pixels =
      std::max(kMinBudget, axis->orientation() == Qt::Vertical ? size.height() : size.width());
    const double ticks = ticksOf(axis);
    m_worst = std::max(m_worst, ticks / pixels);
    if (ticks <= pixels)
      return;
    m_violations << QStringLiteral("%1 axis '%2' of chart '%3': %4 ticks on %5 px")
                      .arg(axis->orientation() == Qt::Vertical ? QStringLiteral("vertical")
                                                               : QStringLiteral("horizontal"),
                           axis->titleText(),
                           chart->title())
                      .arg(ticks, 0, 'g', 6)
                      .arg(pixels);
    if (auto* v = qobject_cast<QValueAxis*>(axis))
    {
      v->setTickCount(5);
      v->setTickType(QValueAxis::TicksFixed);
    }
  }

  static constexpr const char* kWatchedProperty = "rotortwinTickBudgetProbe";
  QPointer<QWidget> m_root;
  QStringList m_violations;
  double m_worst = 0.0;
};

} // namespace rotortwin::test
