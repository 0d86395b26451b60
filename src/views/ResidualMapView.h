#pragma once
/// Residual map of a fault-force identification (Bachschmid, Pennacchi and Vania 2002): the
/// relative residual delta_j = |A_j x - R_meas| / |R_meas| of the equivalent load fitted at each
/// candidate node, against the node's axial position z. The fault sits where delta is lowest;
/// the value axis is logarithmic because the minimum is often orders of magnitude below the
/// rest. Least-squares curves are drawn solid, a baseline (the thesis' Monte Carlo search)
/// dashed; the best position of each curve is marked, the shaft's disks and bearings are drawn as
/// labelled vertical lines.

#include "views/ChartViewBase.h"
#include "views/ViewData.h"

#include <QString>

#include <vector>

class QGraphicsSimpleTextItem;
class QLineSeries;
class QScatterSeries;

namespace rotortwin::views
{

struct ResidualMapCurve
{
  QString name;
  std::vector<double> positionsM;
  std::vector<double> relativeResidual;
  /// Measured-style solid for the least-squares map, Model-style dashed for a baseline.
  CurveOrigin origin = CurveOrigin::Measured;
};

struct ResidualMapBest
{
  QString label; ///< shown beside the marker, e.g. "1x: 30.1 g mm at 2 deg"
  double positionM = 0.0;
  double relativeResidual = 0.0;
};

struct ResidualMapData
{
  QString title;
  std::vector<ResidualMapCurve> curves;
  std::vector<ResidualMapBest> best;
  /// Disks and bearings (labels as in the model: "D2", "B1 outboard").
  std::vector<AxialMarker> markers;
};

class ResidualMapView : public ChartViewBase
{
  Q_OBJECT

public:
  explicit ResidualMapView(QWidget* parent = nullptr);
  ~ResidualMapView() override;

  void setData(ResidualMapData data);
  const ResidualMapData& data() const { return m_data; }

  QLineSeries* curveSeries(int curve) const { return m_curves.at(curve); }
  QScatterSeries* bestSeries() const { return m_best; }
  int markerCount() const { return static_cast<int>(m_markerLines.size()); }

  QString csvText() const override;

  /// Residuals are drawn no lower than this (a perfect fit would be -infinity on a log axis).
  static constexpr double kFloor = 1e-6;

protected:
  void onViewRangeChanged(int pane) override;

private:
  void rebuild();
  void placeLabels();

  ResidualMapData m_data;
  std::vector<QLineSeries*> m_curves;
  std::vector<QLineSeries*> m_markerLines;
  QScatterSeries* m_best = nullptr;
  std::vector<QGraphicsSimpleTextItem*> m_markerLabels;
  std::vector<QGraphicsSimpleTextItem*> m_bestLabels;
  double m_yTop = 1.0;
};

} // namespace rotortwin::views
