#include "views/TornadoView.h"

#include <QBarCategoryAxis>
#include <QBarSet>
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
  auto* x = new QValueAxis;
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
  auto* low = new QBarSet(m_data.lowName);
  auto* high = new QBarSet(m_data.highName);
  low->setColor(curveColour(0).lighter(130));
  high->setColor(curveColour(0).darker(130));
  low->setBorderColor(Qt::transparent);
  high->setBorderColor(Qt::transparent);
  double extent = 0.0;
  for (auto it = m_data.bars.rbegin(); it != m_data.bars.rend(); ++it)
  {
    labels.append(it->label);
    const double l = std::isfinite(it->low) ? it->low : 0.0;
    const double h = std::isfinite(it->high) ? it->high : 0.0;
    low->append(l);
    high->append(h);
    extent = std::max({ extent, std::abs(l), std::abs(h) });
  }
  m_series = new QHorizontalBarSeries;
  m_series->append(low);
  m_series->append(high);
  m_series->setBarWidth(0.8);
  m_series->setLabelsVisible(true);
  m_series->setLabelsPosition(QAbstractBarSeries::LabelsOutsideEnd);
  m_series->setLabelsFormat(QStringLiteral("@value"));
  m_series->setLabelsPrecision(3);
  m_categories->clear();
  m_categories->append(labels.isEmpty() ? QStringList{ QString() } : labels);
  addSeries(0, m_series);

  if (!(extent > 0.0))
    extent = 1.0;
  // Room for the value labels beside the bars on both sides of zero.
  const double pad = 0.25 * extent;
  setHomeRange(0, AxisRange{ -extent - pad, extent + pad, 0.0, 1.0 });
  resetZoom();
}

QString TornadoView::csvText() const
{
  QString out;
  QTextStream ts(&out);
  ts << "case," << csvField(m_data.lowName + QStringLiteral(" [") + m_data.unit + ']') << ','
     << csvField(m_data.highName + QStringLiteral(" [") + m_data.unit + ']') << '\n';
  for (const TornadoBar& b : m_data.bars)
    ts << csvField(b.label) << ',' << csvNumber(b.low) << ',' << csvNumber(b.high) << '\n';
  return out;
}

} // namespace rotortwin::views
