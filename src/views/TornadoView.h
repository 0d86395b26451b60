#pragma once
/// Tornado chart of a sensitivity study: one pair of horizontal bars per load case, the change
/// of a response (in %, against the baseline) at the lowest and at the highest parameter
/// increment. Cases are drawn in the order given, the first at the top (the study sorts them by
/// descending swing, so the most influential parameter heads the chart).

#include "views/ChartViewBase.h"

#include <QString>

#include <vector>

class QBarCategoryAxis;
class QBarSet;
class QHorizontalBarSeries;

namespace rotortwin::views
{

struct TornadoBar
{
  QString label;     ///< the case, e.g. "LC1 (X2)"
  double low = 0.0;  ///< change at the lowest increment [unit]
  double high = 0.0; ///< change at the highest increment [unit]
};

struct TornadoData
{
  QString title;
  QString quantity = QStringLiteral("Change of 1x amplitude");
  QString unit = QStringLiteral("%");
  /// Legend names of the two bar sets (empty: "low" and "high" in the user's language).
  QString lowName;
  QString highName;
  std::vector<TornadoBar> bars; ///< first bar at the top
};

class TornadoView : public ChartViewBase
{
  Q_OBJECT

public:
  explicit TornadoView(QWidget* parent = nullptr);
  ~TornadoView() override;

  void setData(TornadoData data);
  const TornadoData& data() const { return m_data; }

  /// The bar series (two sets: low, high) and the category axis (labels bottom to top).
  QHorizontalBarSeries* series() const { return m_series; }
  QBarCategoryAxis* categoryAxis() const { return m_categories; }
  int barCount() const { return static_cast<int>(m_data.bars.size()); }

  QString csvText() const override;

private:
  void rebuild();

  TornadoData m_data;
  QHorizontalBarSeries* m_series = nullptr;
  QBarCategoryAxis* m_categories = nullptr;
};

} // namespace rotortwin::views
