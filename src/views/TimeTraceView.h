#pragma once
/// Several channels against time, decimated to the pixels shown (min and max per pixel column,
/// recomputed on every zoom and pan) so long logs stay fluid, with two cursors (click: cursor A,
/// Shift + click: cursor B) whose readout shows t and every channel's value. Channels of one
/// unit share a chart whose value axis names their quantity and unit ("Displacement [µm]");
/// each further unit gets a chart of its own below, all on one time axis (zoom and pan in time
/// move them together). Channels marked rightAxis (speed in rpm) use the first chart's right
/// axis.

#include "views/ChartViewBase.h"
#include "views/ViewData.h"

#include <array>
#include <optional>

class QLineSeries;
class QValueAxis;
class QGraphicsSimpleTextItem;
class QGraphicsRectItem;

namespace rotortwin::views
{

class TimeTraceView : public ChartViewBase
{
  Q_OBJECT

public:
  explicit TimeTraceView(QWidget* parent = nullptr);
  ~TimeTraceView() override;

  void setData(TimeTraceData data);
  const TimeTraceData& data() const { return m_data; }

  /// The series drawing channel i (its points are the decimated signal currently shown).
  QLineSeries* channelSeries(int channel) const;
  /// The secondary value axis (channels with rightAxis set); hidden when there are none.
  QValueAxis* rightAxis() const { return m_yRight; }
  /// Number of charts shown (one per unit of the left-axis channels, at least one).
  int shownPaneCount() const { return m_shownPanes; }
  /// The chart (pane) that draws channel i.
  int paneOfChannel(int channel) const { return m_channelPane.at(channel); }
  /// The value-axis title for channels of a unit: "Displacement [µm]", "Voltage [V]", ...;
  /// `fallback` names the quantity of a unit it does not know.
  static QString axisTitle(const QString& unit, const QString& fallback);

  /// Cursor 0 (A) or 1 (B) at a time [s]; the readout lists t and each channel's raw sample
  /// value nearest to t (and dt between the cursors when both are set).
  void setTimeCursor(int which, double timeS);
  void clearTimeCursors();
  std::optional<double> timeCursorS(int which) const;
  /// The raw sample of a channel nearest to t, or nullopt outside the channel.
  std::optional<double> sampleAt(int channel, double timeS) const;
  QString cursorReadout() const;
  /// The note shown in place of the traces (TimeTraceData::emptyNote when there are no
  /// channels), or empty when none is shown.
  QString emptyNoteShown() const;

  QString csvText() const override;

Q_SIGNALS:
  void cursorMoved(int which, double timeS);

protected:
  void onViewRangeChanged(int pane) override;
  void onPlotClicked(int pane, QPointF value, Qt::KeyboardModifiers modifiers) override;

private:
  /// Decimate the channels of one pane to its width and time window.
  void redecimate(int pane);
  void updateCursors();
  void placeEmptyNote();
  /// The pane for the n-th unit (created on first use; panes beyond the units are hidden).
  int paneForUnitIndex(int n);

  TimeTraceData m_data;
  QValueAxis* m_x = nullptr;
  QValueAxis* m_y = nullptr;
  QValueAxis* m_yRight = nullptr;
  std::vector<QLineSeries*> m_series;
  std::vector<int> m_channelPane;
  int m_shownPanes = 1;
  /// Cursor lines A and B of every pane.
  std::vector<std::array<QLineSeries*, 2>> m_cursorSeries;
  std::array<std::optional<double>, 2> m_cursorT;
  QGraphicsSimpleTextItem* m_readout = nullptr;
  QGraphicsRectItem* m_readoutBox = nullptr;
  QGraphicsSimpleTextItem* m_emptyNote = nullptr;
};

} // namespace rotortwin::views
