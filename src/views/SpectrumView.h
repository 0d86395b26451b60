#pragma once
/// Amplitude spectra, half or full (negative frequencies: backward whirl), on a linear or log
/// amplitude axis, with harmonic cursors 1x .. nx at the running speed and labels at the peaks.

#include "views/ChartViewBase.h"
#include "views/ViewData.h"

#include <QPointF>
#include <QStringList>

#include <vector>

class QLineSeries;
class QValueAxis;
class QGraphicsSimpleTextItem;

namespace rotortwin::views
{

class SpectrumView : public ChartViewBase
{
  Q_OBJECT

public:
  explicit SpectrumView(QWidget* parent = nullptr);
  ~SpectrumView() override;

  void setData(SpectrumData data);
  const SpectrumData& data() const { return m_data; }

  void setLogAmplitude(bool log);
  bool logAmplitude() const { return m_log; }

  /// The series of curve i.
  QLineSeries* curveSeries(int curve) const;
  /// Number of harmonic cursor lines currently drawn.
  int harmonicCursorCount() const { return static_cast<int>(m_harmonics.size()); }
  /// Texts of the peak labels, e.g. "24.8 Hz: 12.3 µm".
  QStringList peakLabels() const;

  QString csvText() const override;

protected:
  void onViewRangeChanged(int pane) override;
  void addContextActions(QMenu* menu) override;

private:
  void rebuild();
  void placeLabels();

  struct Peak
  {
    double frequencyHz;
    double amplitude;
    QGraphicsSimpleTextItem* item;
    int curve;
  };

  SpectrumData m_data;
  bool m_log = false;
  std::vector<QLineSeries*> m_curves;
  /// Drawn values of a curve (amplitude or dB, floored on the log axis) and whether it is long
  /// enough to be drawn decimated: min and max per pixel column of the visible frequency range
  /// (a 12 kHz log's 7.5 k lines, a LabVIEW export's 150 k). Peaks, CSV and readers use the
  /// data; only the series is decimated.
  struct Drawn
  {
    std::vector<QPointF> points;
    bool decimated = false;
  };
  std::vector<Drawn> m_drawn;
  /// Curves longer than this are decimated to the visible range.
  static constexpr std::size_t kRawPointLimit = 4096;
  void redecimate();
  std::vector<QLineSeries*> m_harmonics;
  std::vector<QGraphicsSimpleTextItem*> m_harmonicLabels;
  std::vector<Peak> m_peaks;
};

} // namespace rotortwin::views
