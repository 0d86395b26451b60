#pragma once
/// The common base of every chart view: one or more Qt Charts panes stacked vertically, with
/// the same mouse and export behaviour everywhere.
///
/// Mouse: left drag zooms to the rubber band, the wheel zooms about the cursor (Shift: x only,
/// Ctrl: y only), middle drag or Ctrl + left drag pans, double click resets, a left click without
/// drag is passed to the view (cursors), right click opens the menu (reset, export PNG/SVG/CSV).
/// Keys: arrows pan, +/- zoom, Home resets.

#include "views/ViewData.h"

#include <QPen>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <vector>

class QAbstractAxis;
class QAbstractSeries;
class QChart;
class QChartView;
class QMenu;
class QVBoxLayout;

namespace rotortwin::views
{

class ChartPane;

/// A data range for one pane's axes (the "home" view that reset returns to).
struct AxisRange
{
  double xMin = 0.0, xMax = 1.0, yMin = 0.0, yMax = 1.0;
};

class ChartViewBase : public QWidget
{
  Q_OBJECT

public:
  explicit ChartViewBase(QWidget* parent = nullptr);
  ~ChartViewBase() override;

  /// Room for axes, a legend and a readable plot; splitters and docks start from this.
  QSize sizeHint() const override;
  int paneCount() const;
  QChart* chart(int pane = 0) const;
  QChartView* chartView(int pane = 0) const;
  QAbstractAxis* xAxis(int pane = 0) const;
  QAbstractAxis* yAxis(int pane = 0) const;
  /// Current visible range of a pane's axes.
  AxisRange visibleRange(int pane = 0) const;

  /// Value coordinates of a point in a pane's widget pixels, and back (log axes handled).
  QPointF valueAt(int pane, QPointF px) const;
  QPointF pixelAt(int pane, QPointF value) const;
  /// The plot area of a pane in its widget pixels.
  QRectF plotAreaPx(int pane = 0) const;

  /// Back to the home range of every pane.
  void resetZoom();
  /// Zoom a pane about a point in its widget pixels; factor < 1 zooms in. xOnly/yOnly restrict.
  void zoomAt(int pane, QPointF centrePx, double factor, bool xOnly = false, bool yOnly = false);
  /// Zoom to a rectangle in a pane's widget pixels.
  void zoomToRect(int pane, const QRectF& rectPx);
  /// Pan a pane by a distance in pixels (content follows the mouse: dx > 0 shows earlier x).
  void panBy(int pane, QPointF deltaPx);

  /// Export the chart as a PNG (device pixels of the charts) / SVG (vector), or the data behind
  /// it as CSV (written atomically through QSaveFile). Images hold the charts only, not the
  /// control row above them, with every legend entry readable in full. Return false with a
  /// message naming the file on failure.
  bool exportPng(const QString& path, QString* error = nullptr) const;
  bool exportSvg(const QString& path, QString* error = nullptr) const;
  /// A one-page PDF of the charts (vector), the page the size of the charts on screen.
  bool exportPdf(const QString& path, QString* error = nullptr) const;
  bool exportCsv(const QString& path, QString* error = nullptr) const;

  /// Logical size of the charts as shown (the view less its control row).
  QSize chartsSize() const;
  /// The charts drawn into `target` (logical pixels), each laid out for its share of the
  /// target (axis ticks, fonts, labels, legend placed so its entries read in full) and put back
  /// as shown afterwards. Works on a hidden view too (the report).
  void renderCharts(QPainter* painter, const QRectF& target);
  /// The charts as an image of `size` logical pixels (empty: chartsSize()) at a pixel ratio
  /// (0: the widget's).
  QImage renderChartsImage(QSize size = QSize(), qreal devicePixelRatio = 0.0);
  /// Whether every visible legend entry of a pane shows its series' whole name, inside the
  /// legend and the chart (not elided, not scrolled or clipped away).
  bool legendReadsInFull(int pane) const;

  /// The data behind the chart as CSV text (header row with units, '.' decimal separator).
  virtual QString csvText() const = 0;

  /// A colour per curve index, and the pen for a measured (solid) or model (dashed) curve.
  static QColor curveColour(int index);
  static QPen curvePen(int index, CurveOrigin origin, double widthPx = 1.5);

Q_SIGNALS:
  /// The visible range of a pane changed (zoom, pan, reset, resize).
  void viewRangeChanged(int pane);

protected:
  /// Put a row of controls (a source or station chooser) above the panes.
  void addControlRow(QWidget* row);
  /// Add a pane with a cartesian chart (or a polar chart) and return its index.
  int addPane(bool polar = false);
  /// Attach the axes of a pane (the pane's chart takes ownership).
  void setAxes(int pane, QAbstractAxis* x, QAbstractAxis* y);
  /// Replace a pane's y axis (e.g. linear <-> log), keeping series attached.
  void replaceYAxis(int pane, QAbstractAxis* y);
  /// Add a series to a pane and attach it to the pane's axes.
  void addSeries(int pane, QAbstractSeries* series, bool inLegend = true);
  /// Legend above the plot for a few entries, at the right for many (called by addSeries).
  void arrangeLegend(int pane);
  /// Panes with a linked x axis (setLinkedX) on screen: one legend place for all of them, and
  /// their plot areas widened by margins to the same left and right edge, so that one x reads
  /// at one horizontal position in every pane.
  void alignLinkedPanes();
  /// Remove and delete every series of a pane.
  void clearSeries(int pane);
  void setHomeRange(int pane, const AxisRange& range);
  AxisRange homeRange(int pane) const;
  /// Apply a range to a pane's axes (log axes get positive limits).
  void setVisibleRange(int pane, const AxisRange& range);
  /// Set one axis of a pane to [lo, hi] in its linear drawing domain (log10 for log axes).
  /// Every range change goes through here: value axes change their tick interval with the
  /// range (AxisTicks::setRange), so Qt Charts never builds more ticks than the axis can show.
  void setAxisRange(int pane, QAbstractAxis* axis, double lo, double hi);
  /// Zoom and pan of one pane also set the x range of the other panes (Bode).
  void setLinkedX(bool linked);

  /// Hooks for the views.
  virtual void onViewRangeChanged(int pane);
  void resizeEvent(QResizeEvent* event) override;
  virtual void onPlotClicked(int pane, QPointF value, Qt::KeyboardModifiers modifiers);
  virtual void addContextActions(QMenu* menu);
  /// Whether a pane may be panned and zoomed in x and y (polar charts zoom the radius only).
  virtual bool zoomsRadiusOnly(int pane) const;

  /// Called after every range change of a pane (zoom, pan, reset, resize).
  void notifyRangeChanged(int pane);

  /// CSV helpers: one field, quoted when needed; one number with full precision.
  static QString csvField(const QString& text);
  static QString csvNumber(double value);

private:
  friend class ChartPane;
  void showContextMenu(int pane, QPoint globalPos);
  /// Lay a pane's chart out for `size` now (hideLegend: without its legend, which the export
  /// then draws below the chart) (not at the next event loop pass): fonts, ticks,
  /// the view's labels, and a legend placement whose entries read in full.
  void layoutChartFor(int pane, QSizeF size, bool hideLegend = false);
  /// Back to the on-screen layout after layoutChartFor.
  void restoreChartLayout(int pane);
  void syncLinkedX(int sourcePane);
  /// Length of an axis of a pane in widget pixels (plot width or height).
  double axisLengthPx(int pane, const QAbstractAxis* axis) const;

  QVBoxLayout* m_layout = nullptr;
  std::vector<ChartPane*> m_panes;
  std::vector<AxisRange> m_home;
  bool m_linkedX = false;
  bool m_aligningPanes = false;
  static constexpr int kAlignRounds = 4;
  int m_alignRoundsLeft = kAlignRounds;
  bool m_inRangeChange = false;
};

} // namespace rotortwin::views
