#include "views/LabelLayout.h"

namespace rotortwin::views
{

LabelLayout::LabelLayout(const QRectF& bounds)
  : m_bounds(bounds)
{
}

std::optional<QRectF> LabelLayout::place(const std::vector<QRectF>& candidates)
{
  for (const QRectF& c : candidates)
  {
    if (!m_bounds.contains(c))
      continue;
    bool free = true;
    for (const QRectF& t : m_taken)
      if (t.intersects(c))
      {
        free = false;
        break;
      }
    if (free)
    {
      m_taken.push_back(c);
      return c;
    }
  }
  return std::nullopt;
}

void LabelLayout::reserve(const QRectF& area)
{
  m_taken.push_back(area);
}

std::vector<QRectF> LabelLayout::stacked(QPointF topLeft, QSizeF size, QPointF step, int steps)
{
  std::vector<QRectF> out;
  out.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k)
    out.emplace_back(topLeft + k * step, size);
  return out;
}

bool anyOverlap(const std::vector<QRectF>& rects)
{
  for (std::size_t i = 0; i < rects.size(); ++i)
    for (std::size_t j = i + 1; j < rects.size(); ++j)
      if (rects[i].intersects(rects[j]))
        return true;
  return false;
}

} // namespace rotortwin::views
