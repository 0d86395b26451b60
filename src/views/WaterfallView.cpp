#include "views/WaterfallView.h"

#include <QAction>
#include <QActionGroup>
#include <QChart>
#include <QComboBox>
#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QMenu>
#include <QPainter>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace rotortwin::views
{

namespace
{
/// The colour map spans this many decibels below the largest amplitude.
constexpr double kColourRangeDb = 60.0;
/// Content this far below the largest amplitude sets the frequency range of the home view.
constexpr double kHomeRangeDb = 40.0;

/// Viridis at five stops, interpolated linearly: perceptually ordered and readable in grey.
QColor viridis(double t)
{
  static const QColor kStops[] = { QColor(68, 1, 84),
                                   QColor(59, 82, 139),
                                   QColor(33, 145, 140),
                                   QColor(94, 201, 98),
                                   QColor(253, 231, 37) };
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double u = t - i;
  const QColor& a = kStops[i];
  const QColor& b = kStops[i + 1];
  return QColor::fromRgbF(static_cast<float>(a.redF() + u * (b.redF() - a.redF())),
                          static_cast<float>(a.greenF() + u * (b.greenF() - a.greenF())),
                          static_cast<float>(a.blueF() + u * (b.blueF() - a.blueF())));
}
} // namespace

WaterfallView::WaterfallView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane();
  auto* x = new QValueAxis;
  auto* y = new QValueAxis;
  x->setTitleText(tr("Frequency [Hz]"));
  setAxes(0, x, y);
  // The image sits in a clipping frame the size of the plot area, under the grid and series.
  auto* frame = new QGraphicsRectItem(chart());
  frame->setFlag(QGraphicsItem::ItemClipsChildrenToShape);
  frame->setPen(Qt::NoPen);
  frame->setZValue(1);
  m_pixmap = new QGraphicsPixmapItem(frame);
  m_pixmap->setTransformationMode(Qt::FastTransformation);
  auto* row = new QWidget(this);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(6, 2, 6, 2);
  m_sourceCombo = new QComboBox(row);
  m_sourceCombo->setObjectName(QStringLiteral("waterfallSource"));
  m_sourceCombo->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  layout->addWidget(new QLabel(tr("Source:"), row));
  layout->addWidget(m_sourceCombo);
  layout->addStretch(1);
  addControlRow(row);
  connect(m_sourceCombo, &QComboBox::activated, this, &WaterfallView::showDataSet);
}

WaterfallView::~WaterfallView() = default;

QColor WaterfallView::colourFor(double amplitude, double maxAmplitude)
{
  if (!(maxAmplitude > 0.0) || !(amplitude > 0.0))
    return viridis(0.0);
  const double db = 20.0 * std::log10(amplitude / maxAmplitude);
  return viridis(1.0 + db / kColourRangeDb);
}

void WaterfallView::setData(WaterfallData data)
{
  std::vector<WaterfallData> sets;
  sets.push_back(std::move(data));
  setDataSets(std::move(sets));
}

void WaterfallView::setDataSets(std::vector<WaterfallData> sets)
{
  const QString shownName = m_shown >= 0 ? m_data.name : QString();
  m_sets = std::move(sets);
  int index = m_sets.empty() ? -1 : 0;
  for (std::size_t i = 0; i < m_sets.size(); ++i)
    if (!shownName.isEmpty() && m_sets[i].name == shownName)
      index = static_cast<int>(i);
  {
    const QSignalBlocker block(m_sourceCombo);
    m_sourceCombo->clear();
    for (const auto& d : m_sets)
      m_sourceCombo->addItem(d.name.isEmpty() ? tr("(unnamed)") : d.name);
    m_sourceCombo->setEnabled(m_sets.size() > 1);
  }
  m_shown = -2; // force the rebuild
  showDataSet(index);
}

void WaterfallView::showDataSet(int index)
{
  if (index == m_shown)
    return;
  m_shown = index >= 0 && index < static_cast<int>(m_sets.size()) ? index : -1;
  m_data = m_shown >= 0 ? m_sets[m_shown] : WaterfallData{};
  if (m_sourceCombo->currentIndex() != m_shown)
  {
    const QSignalBlocker block(m_sourceCombo);
    m_sourceCombo->setCurrentIndex(m_shown);
  }
  rebuild();
}

void WaterfallView::setMode(Mode mode)
{
  if (mode == m_mode)
    return;
  m_mode = mode;
  rebuild();
}

void WaterfallView::rebuild()
{
  clearSeries(0);
  m_lines.clear();
  yAxis(0)->setTitleText(m_data.rowTitle);
  const std::size_t bins = m_data.frequencyHz.size();
  const std::size_t rows = std::min(m_data.rows.size(), m_data.amplitude.size());
  double aMax = 0.0;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t k = 0; k < std::min(bins, m_data.amplitude[r].size()); ++k)
      if (std::isfinite(m_data.amplitude[r][k]))
        aMax = std::max(aMax, std::abs(m_data.amplitude[r][k]));

  const double fMin = bins ? m_data.frequencyHz.front() : 0.0;
  const double fMax = bins > 1 ? m_data.frequencyHz.back() : fMin + 1.0;
  // The home view ends a quarter beyond the highest bin within kHomeRangeDb of the largest
  // amplitude, so a 20 Hz rotor is not a sliver at the left of a 1.3 kHz axis.
  double fShown = fMax;
  if (aMax > 0.0 && bins > 1)
  {
    std::size_t highest = 0;
    const double floor = aMax * std::pow(10.0, -kHomeRangeDb / 20.0);
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t k = 0; k < std::min(bins, m_data.amplitude[r].size()); ++k)
        if (std::abs(m_data.amplitude[r][k]) >= floor)
          highest = std::max(highest, k);
    fShown = std::min(fMax,
                      fMin + 1.25 * (m_data.frequencyHz[highest] - fMin) +
                        2.0 * (m_data.frequencyHz[1] - m_data.frequencyHz[0]));
  }
  const double rMin = rows ? m_data.rows.front() : 0.0;
  const double rMax = rows > 1 ? m_data.rows[rows - 1] : rMin + 1.0;
  const double spacing = rows > 1 ? (rMax - rMin) / (rows - 1) : 1.0;

  m_image = QImage();
  if (rows > 0 && bins > 0)
  {
    m_image = QImage(static_cast<int>(bins), static_cast<int>(rows), QImage::Format_RGB32);
    for (std::size_t r = 0; r < rows; ++r)
    {
      // Row 0 at the bottom of the image: image line (rows - 1 - r).
      auto* line = reinterpret_cast<QRgb*>(m_image.scanLine(static_cast<int>(rows - 1 - r)));
      for (std::size_t k = 0; k < bins; ++k)
      {
        const double a = k < m_data.amplitude[r].size() ? std::abs(m_data.amplitude[r][k]) : 0.0;
        line[k] = colourFor(std::isfinite(a) ? a : 0.0, aMax).rgb();
      }
    }
  }
  m_pixmap->setPixmap(QPixmap::fromImage(m_image));
  m_pixmap->setVisible(m_mode == Mode::ColourMap);

  if (m_mode == Mode::OffsetLines)
  {
    // The largest peak spans two row spacings; later rows are drawn above earlier ones.
    const double scale = aMax > 0.0 ? 2.0 * spacing / aMax : 0.0;
    for (std::size_t r = 0; r < rows; ++r)
    {
      auto* s = new QLineSeries;
      s->setName(QStringLiteral("%1").arg(m_data.rows[r], 0, 'g', 5));
      QPen pen(viridis(rows > 1 ? 0.85 * r / (rows - 1) : 0.0));
      pen.setWidthF(1.0);
      s->setPen(pen);
      QList<QPointF> pts;
      for (std::size_t k = 0; k < std::min(bins, m_data.amplitude[r].size()); ++k)
        if (std::isfinite(m_data.amplitude[r][k]))
          pts.append(QPointF(m_data.frequencyHz[k],
                             m_data.rows[r] + scale * std::abs(m_data.amplitude[r][k])));
      s->replace(pts);
      addSeries(0, s, false);
      m_lines.push_back(s);
    }
    chart()->legend()->hide();
    setHomeRange(0, AxisRange{ fMin, fShown, rMin - 0.5 * spacing, rMax + 2.5 * spacing });
  }
  else
  {
    chart()->legend()->hide();
    setHomeRange(0, AxisRange{ fMin, fShown, rMin - 0.5 * spacing, rMax + 0.5 * spacing });
  }
  chart()->setTitle(
    m_mode == Mode::ColourMap
      ? tr("Colour: amplitude, 0 dB = %1 %2 0-pk, range %3 dB")
          .arg(aMax, 0, 'g', 3)
          .arg(m_data.unit)
          .arg(kColourRangeDb)
      : tr("Offset spectra, largest peak = %1 %2 0-pk").arg(aMax, 0, 'g', 3).arg(m_data.unit));
  resetZoom();
}

void WaterfallView::onViewRangeChanged(int)
{
  placeImage();
}

void WaterfallView::placeImage()
{
  const QRectF area = chart()->plotArea();
  auto* frame = static_cast<QGraphicsRectItem*>(m_pixmap->parentItem());
  frame->setRect(area);
  if (m_image.isNull())
    return;
  const AxisRange v = visibleRange(0);
  const std::size_t bins = m_data.frequencyHz.size();
  const std::size_t rows = std::min(m_data.rows.size(), m_data.amplitude.size());
  const double fMin = m_data.frequencyHz.front();
  const double fMax = bins > 1 ? m_data.frequencyHz.back() : fMin + 1.0;
  const double rMin = m_data.rows.front();
  const double rMax = rows > 1 ? m_data.rows[rows - 1] : rMin + 1.0;
  // Each pixel is centred on its bin and row: the image spans half a bin beyond the ends.
  const double df = bins > 1 ? (fMax - fMin) / (bins - 1) : 1.0;
  const double dr = rows > 1 ? (rMax - rMin) / (rows - 1) : 1.0;
  auto toX = [&](double f)
  { return area.left() + (f - v.xMin) / (v.xMax - v.xMin) * area.width(); };
  auto toY = [&](double r)
  { return area.bottom() - (r - v.yMin) / (v.yMax - v.yMin) * area.height(); };
  const double left = toX(fMin - 0.5 * df);
  const double right = toX(fMax + 0.5 * df);
  const double top = toY(rMax + 0.5 * dr);
  const double bottom = toY(rMin - 0.5 * dr);
  m_pixmap->setPos(left, top);
  m_pixmap->setTransform(
    QTransform::fromScale((right - left) / m_image.width(), (bottom - top) / m_image.height()));
}

void WaterfallView::addContextActions(QMenu* menu)
{
  auto* group = new QActionGroup(menu);
  QAction* map = menu->addAction(tr("Colour map"));
  QAction* lines = menu->addAction(tr("Offset lines"));
  for (QAction* a : { map, lines })
  {
    a->setCheckable(true);
    group->addAction(a);
  }
  (m_mode == Mode::ColourMap ? map : lines)->setChecked(true);
  connect(map, &QAction::triggered, this, [this] { setMode(Mode::ColourMap); });
  connect(lines, &QAction::triggered, this, [this] { setMode(Mode::OffsetLines); });
}

QString WaterfallView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  ts << csvField(m_data.rowTitle) << ",frequency [Hz],amplitude [" << m_data.unit << " 0-pk]\n";
  const std::size_t rows = std::min(m_data.rows.size(), m_data.amplitude.size());
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t k = 0; k < std::min(m_data.frequencyHz.size(), m_data.amplitude[r].size());
         ++k)
      ts << csvNumber(m_data.rows[r]) << ',' << csvNumber(m_data.frequencyHz[k]) << ','
         << csvNumber(m_data.amplitude[r][k]) << '\n';
  return out;
}

} // namespace rotortwin::views
