#pragma once
/// Orbits: y against x at equal aspect (one micrometre is as long across as up), filtered (thick)
/// and unfiltered (thin) curves, keyphasor dots where each revolution starts.

#include "views/ChartViewBase.h"
#include "views/ViewData.h"

class QComboBox;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace rotortwin::views
{

class OrbitView : public ChartViewBase
{
  Q_OBJECT

public:
  explicit OrbitView(QWidget* parent = nullptr);

  void setData(OrbitData data);
  const OrbitData& data() const { return m_data; }

  /// Probe stations (curve groups) in order of first appearance; the chooser lists them and
  /// "all stations". The shown station is kept across setData while it still exists.
  QStringList groups() const;
  QString shownGroup() const; ///< empty: all stations
  void showGroup(const QString& group);
  QComboBox* groupCombo() const { return m_groupCombo; }
  /// The curves drawn now (those of the shown station).
  std::vector<const OrbitCurve*> shownCurves() const;

  /// Units per pixel along x and along y of the current view (equal within a pixel's rounding).
  double unitsPerPixelX() const;
  double unitsPerPixelY() const;

  QString csvText() const override;

protected:
  void onViewRangeChanged(int pane) override;

private:
  void enforceEqualAspect();
  void rebuild();

  OrbitData m_data;
  QValueAxis* m_x = nullptr;
  QValueAxis* m_y = nullptr;
  QComboBox* m_groupCombo = nullptr;
  QString m_group;
};

} // namespace rotortwin::views
