#pragma once
/// Waterfall: spectra against speed or time, as a colour map (frequency across, row value up,
/// colour = amplitude on a log scale over 60 dB) or as offset lines (each spectrum drawn at its
/// row value, amplitude scaled so the largest peak spans two row spacings).

#include "views/ChartViewBase.h"
#include "views/ViewData.h"

#include <QImage>

class QComboBox;
class QGraphicsPixmapItem;
class QLineSeries;

namespace rotortwin::views
{

class WaterfallView : public ChartViewBase
{
  Q_OBJECT

public:
  enum class Mode
  {
    ColourMap,
    OffsetLines
  };

  explicit WaterfallView(QWidget* parent = nullptr);
  ~WaterfallView() override;

  /// One map (the source chooser then lists just it).
  void setData(WaterfallData data);
  /// Several maps (measured channels, model runs); the chooser picks the one shown, by name
  /// kept across calls while a map of that name exists.
  void setDataSets(std::vector<WaterfallData> sets);
  const std::vector<WaterfallData>& dataSets() const { return m_sets; }
  void showDataSet(int index);
  int shownDataSet() const { return m_shown; }
  QComboBox* sourceCombo() const { return m_sourceCombo; }
  /// The map shown.
  const WaterfallData& data() const { return m_data; }

  void setMode(Mode mode);
  Mode mode() const { return m_mode; }

  /// The colour map image: one pixel per (frequency bin, row), row 0 at the bottom.
  const QImage& colourMap() const { return m_image; }
  /// Colour of an amplitude relative to the data's maximum (viridis-like, 60 dB range).
  static QColor colourFor(double amplitude, double maxAmplitude);
  int offsetLineCount() const { return static_cast<int>(m_lines.size()); }

  QString csvText() const override;

protected:
  void onViewRangeChanged(int pane) override;
  void addContextActions(QMenu* menu) override;

private:
  void rebuild();
  void placeImage();

  WaterfallData m_data;
  std::vector<WaterfallData> m_sets;
  int m_shown = -1;
  QComboBox* m_sourceCombo = nullptr;
  Mode m_mode = Mode::ColourMap;
  QImage m_image;
  QGraphicsPixmapItem* m_pixmap = nullptr;
  std::vector<QLineSeries*> m_lines;
};

} // namespace rotortwin::views
