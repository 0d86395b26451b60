#include "views/TornadoView.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QCategoryAxis>
#include <QChart>
#include <QHorizontalBarSeries>
#include <QLegend>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace rotortwin::views
{

TornadoView::TornadoView(QWidget* parent)
  : ChartViewBase(parent)
{
  addPane();
  // Value labels at exact multiples of a 1-2-5 step (a dynamic value axis prints the zero of
  // a range like -1..1 as -5.6e-17).
  auto* x = new QCategoryAxis;
  x->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  x->setProperty("rotortwinFixedTicks", true);
  m_categories = new QBarCategoryAxis;
  setAxes(0, x, m_categories);
  chart()->legend()->setAlignment(Qt::AlignBottom);
  rebuild();
}

TornadoView::~TornadoView() = default;

void TornadoView::setData(TornadoData data)
{
  m_data = std::move(data);
  rebuild();
}

void TornadoView::rebuild()
{
  clearSeries(0);
  m_series = nullptr;
  chart()->setTitle(m_data.title);
  xAxis(0)->setTitleText(QStringLiteral("%1 [%2]").arg(m_data.quantity, m_data.unit));

  // Categories run bottom to top on a horizontal bar chart: append in reverse so the first
  // bar (largest swing) is at the top.
  QStringList labels;
  auto* low = new QBarSet(m_data.lowName.isEmpty() ? tr("low") : m_data.lowName);
  auto* high = new QBarSet(m_data.highName.isEmpty() ? tr("high") : m_data.highName);
  low->setColor(curveColour(0).lighter(130));
  high->setColor(curveColour(0).darker(130));
  low->setBorderColor(Qt::transparent);
  high->setBorderColor(Qt::transparent);
  double lowest = 0.0, highest = 0.0;
  for (auto it = m_data.bars.rbegin(); it != m_data.bars.rend(); ++it)
  {
    labels.append(it->label);
    const double l = std::isfinite(it->low) ? it->low : 0.0;
    const double h = std::isfinite(it->high) ? it->high : 0.0;
    low->append(l);
    high->append(h);
    lowest = std::min({ lowest, l, h });
    highest = std::max({ highest, l, h });
  }
  m_series = new QHorizontalBarSeries;
  m_series->append(low);
  m_series->append(high);
  m_series->setBarWidth(0.8);
  m_series->setLabelsVisible(true);
  m_series->setLabelsPosition(QAbstractBarSeries::LabelsOutsideEnd);
  m_series->setLabelsFormat(QStringLiteral("@value"));
  m_series->setLabelsPrecision(3);
  low->setLabelColor(QColor(30, 30, 30));
  high->setLabelColor(QColor(30, 30, 30));
  m_categories->clear();
  m_categories->append(labels.isEmpty() ? QStringList{ QString() } : labels);
  addSeries(0, m_series);

  // From zero to the extreme changes (all increments > 1 usually give changes of one sign),
  // with room beside the bars for their value labels, rounded out to whole steps.
  double span = highest - lowest;
  if (!(span > 0.0))
    span = 1.0;
  const double raw = span / 5.0;
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p10;
  const double step = (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p10;
  const long first =
    static_cast<long>(std::floor((lowest - (lowest < 0.0 ? 0.15 * span : 0.0)) / step));
  const long last =
    static_cast<long>(std::ceil((highest + (highest > 0.0 ? 0.15 * span : 0.0)) / step));
  auto* x = static_cast<QCategoryAxis*>(xAxis(0));
  for (const QString& label : x->categoriesLabels())
    x->remove(label);
  x->setStartValue(first * step - 1e-9 * step);
  for (long k = first; k <= last; ++k)
    x->append(QString::number(k * step, 'g', 4), k * step);
  setHomeRange(0, AxisRange{ first * step, last * step, 0.0, 1.0 });
  resetZoom();
}

QString TornadoView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  const QString lowName = m_data.lowName.isEmpty() ? tr("low") : m_data.lowName;
  const QString highName = m_data.highName.isEmpty() ? tr("high") : m_data.highName;
  ts << "case," << csvField(lowName + QStringLiteral(" [") + m_data.unit + ']') << ','
     << csvField(highName + QStringLiteral(" [") + m_data.unit + ']') << '\n';
  for (const TornadoBar& b : m_data.bars)
    ts << csvField(b.label) << ',' << csvNumber(b.low) << ',' << csvNumber(b.high) << '\n';
  return out;
}

} // namespace rotortwin::views
