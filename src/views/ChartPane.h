#pragma once
/// One chart of a ChartViewBase: a QChartView that turns mouse and key input into the base's
/// zoom, pan, click and menu calls (no Qt Charts rubber band, so every view behaves the same).

#include <QChartView>
#include <QPoint>

class QRubberBand;

namespace rotortwin::views
{

class ChartViewBase;

class ChartPane : public QChartView
{
public:
  ChartPane(ChartViewBase* owner, int index, QChart* chart);
  /// Applies the fonts of the current size class to the chart's legend, title and axes (after a
  /// resize, and when the view adds or replaces an axis).
  void applyFonts();
  /// The fonts of the size class of a chart of `size` pixels (an export at another size);
  /// applyFontsFor(viewport()->size()) goes back to the screen's.
  void applyFontsFor(QSize size);
  /// Small fonts and margins for a chart narrower than 560 or lower than 320 pixels.
  static bool isCompactSize(QSize size);
  /// Pixels added to the chart's left and right margins so that the plot areas of panes that
  /// share a time axis start and end at the same x (ChartViewBase::alignLinkedPanes).
  void setExtraHorizontalMargins(int leftPx, int rightPx);
  int extraLeftPx() const { return m_extraLeftPx; }
  int extraRightPx() const { return m_extraRightPx; }

protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

private:
  enum class Drag
  {
    None,
    Zoom,
    Pan
  };

  ChartViewBase* m_owner;
  int m_index;
  Drag m_drag = Drag::None;
  QPoint m_pressPos;
  QPoint m_lastPos;
  QRubberBand* m_band = nullptr;
  int m_compact = -1; ///< -1 not decided yet, else whether the small fonts are in use
  int m_extraLeftPx = 0;
  int m_extraRightPx = 0;
  void applyMargins();
};

} // namespace rotortwin::views
