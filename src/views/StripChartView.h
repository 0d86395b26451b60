#pragma once
/// A strip chart of values against time at irregular times (one point per revolution of a live
/// stream): one solid curve per name, and optional dashed horizontal limits in the same colour
/// (thresholds). The x range follows the newest point over a window of windowS seconds until
/// the user zooms; double click returns to following.

#include "views/ChartViewBase.h"

#include <QString>

#include <vector>

namespace rotortwin::views
{

struct StripCurve
{
  QString name;
  std::vector<double> timeS;
  std::vector<double> value;
  /// A limit drawn as a dashed line across the window; NaN: none.
  double limit = 0.0;
};

struct StripChartData
{
  QString quantity = QStringLiteral("Residual");
  QString unit = QStringLiteral("µm");
  std::vector<StripCurve> curves;
  /// Time window shown [s] (the last windowS seconds up to the newest point).
  double windowS = 30.0;
  /// Said in the chart when there are no points.
  QString emptyNote;
};

class StripChartView : public ChartViewBase
{
  Q_OBJECT

public:
  explicit StripChartView(QWidget* parent = nullptr);
  void setData(StripChartData data);
  const StripChartData& data() const { return m_data; }
  QString csvText() const override;

private:
  StripChartData m_data;
};

} // namespace rotortwin::views
