#pragma once
/// Text labels laid out without overlap. Each label comes with its candidate rectangles in order
/// of preference (beside its mark, then stacked one line further away, ...); the first candidate
/// that lies inside the bounds and clear of everything placed or reserved before wins, and a
/// label none of whose candidates is free is not shown. Callers place the most important labels
/// first (the highest peak, the critical speeds), so those are the ones that stay.

#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <optional>
#include <vector>

namespace rotortwin::views
{

class LabelLayout
{
public:
  explicit LabelLayout(const QRectF& bounds);

  /// The first free candidate (now taken), or nullopt when all collide: hide the label.
  std::optional<QRectF> place(const std::vector<QRectF>& candidates);
  /// Mark an area as taken without a label (a marker, a legend).
  void reserve(const QRectF& area);
  const std::vector<QRectF>& taken() const { return m_taken; }

  /// Candidates for a label of `size` whose preferred top-left corner is `topLeft`, then moved
  /// by `step` (e.g. one line up: (0, -h)) up to `steps` times.
  static std::vector<QRectF> stacked(QPointF topLeft, QSizeF size, QPointF step, int steps);

private:
  QRectF m_bounds;
  std::vector<QRectF> m_taken;
};

/// Whether any two of the rectangles overlap (a test of a finished layout).
bool anyOverlap(const std::vector<QRectF>& rects);

} // namespace rotortwin::views
