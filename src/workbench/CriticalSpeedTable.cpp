#include "workbench/CriticalSpeedTable.h"

#include "twin/RunDocument.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QEvent>
#include <QHeaderView>
#include <QKeyEvent>

#include <cmath>
#include <limits>
#include <set>

namespace rotortwin::workbench
{
namespace
{
/// A cell shown as text that sorts by its number (unknown values, NaN, sort last).
class NumberItem : public QTableWidgetItem
{
public:
  NumberItem(double value, const QString& text)
    : QTableWidgetItem(text)
    , m_value(value)
  {
    setFlags(flags() & ~Qt::ItemIsEditable);
    setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  bool operator<(const QTableWidgetItem& other) const override
  {
    const auto* o = dynamic_cast<const NumberItem*>(&other);
    if (!o)
      return QTableWidgetItem::operator<(other);
    if (std::isnan(m_value) || std::isnan(o->m_value))
      return !std::isnan(m_value) && std::isnan(o->m_value);
    return m_value < o->m_value;
  }

private:
  double m_value;
};

QTableWidgetItem* textItem(const QString& text)
{
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}
} // namespace

std::vector<CriticalSpeedRow> criticalSpeedRows(const std::vector<twin::RunCriticalSpeed>& speeds,
                                                const QString& source)
{
  std::vector<CriticalSpeedRow> out;
  for (const twin::RunCriticalSpeed& c : speeds)
  {
    CriticalSpeedRow r;
    r.speedRpm = c.speedRpm;
    r.order = c.order;
    r.mode = static_cast<int>(c.track) + 1;
    r.whirl = QString::fromStdString(twin::whirlName(c.whirl));
    r.dampingRatio = c.dampingRatio;
    r.frequencyHz = c.dampedFrequencyHz;
    r.source = source;
    out.push_back(std::move(r));
  }
  return out;
}

CriticalSpeedTable::CriticalSpeedTable(QWidget* parent)
  : QTableWidget(parent)
{
  setObjectName(QStringLiteral("criticalSpeedTable"));
  setColumnCount(ColumnCount);
  verticalHeader()->hide();
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::ExtendedSelection);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setAlternatingRowColors(true);
  setSortingEnabled(true);
  sortByColumn(ColSpeed, Qt::AscendingOrder);
  horizontalHeader()->setStretchLastSection(true);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setSectionResizeMode(ColSource, QHeaderView::Stretch);
  setContextMenuPolicy(Qt::ActionsContextMenu);
  auto* copy = new QAction(this);
  copy->setObjectName(QStringLiteral("actCopyCriticalSpeeds"));
  connect(copy, &QAction::triggered, this, &CriticalSpeedTable::copyToClipboard);
  addAction(copy);
  retranslate();
}

void CriticalSpeedTable::retranslate()
{
  setHorizontalHeaderLabels({ tr("Speed [rpm]"),
                              tr("Order"),
                              tr("Mode"),
                              tr("Whirl"),
                              tr("Damping ratio ζ"),
                              tr("Frequency [Hz]"),
                              tr("From") });
  for (QAction* a : actions())
    if (a->objectName() == QLatin1String("actCopyCriticalSpeeds"))
      a->setText(tr("&Copy (tab-separated)"));
  setToolTip(tr("Click a header to sort; Ctrl+C copies the selected rows (all when none is "
                "selected)"));
}

void CriticalSpeedTable::changeEvent(QEvent* event)
{
  if (event->type() == QEvent::LanguageChange)
    retranslate();
  QTableWidget::changeEvent(event);
}

void CriticalSpeedTable::setRows(std::vector<CriticalSpeedRow> rows)
{
  m_rows = std::move(rows);
  const int sortColumn = horizontalHeader()->sortIndicatorSection();
  const Qt::SortOrder sortOrder = horizontalHeader()->sortIndicatorOrder();
  // Rows are filled unsorted (sorting while filling moves rows under the loop).
  setSortingEnabled(false);
  clearContents();
  setRowCount(static_cast<int>(m_rows.size()));
  const QString unknown = QStringLiteral("–");
  for (std::size_t i = 0; i < m_rows.size(); ++i)
  {
    const CriticalSpeedRow& r = m_rows[i];
    const int row = static_cast<int>(i);
    auto number = [&](double v, int decimals)
    { return new NumberItem(v, std::isfinite(v) ? QString::number(v, 'f', decimals) : unknown); };
    setItem(row, ColSpeed, number(r.speedRpm, 1));
    setItem(row,
            ColOrder,
            new NumberItem(r.order > 0 ? r.order : std::nan(""),
                           r.order > 0 ? QStringLiteral("%1x").arg(r.order) : unknown));
    setItem(row,
            ColMode,
            new NumberItem(r.mode > 0 ? r.mode : std::nan(""),
                           r.mode > 0 ? tr("mode %1").arg(r.mode) : unknown));
    setItem(row, ColWhirl, textItem(r.whirl.isEmpty() ? unknown : r.whirl));
    setItem(row, ColDamping, number(r.dampingRatio, 4));
    setItem(row, ColFrequency, number(r.frequencyHz, 2));
    setItem(row, ColSource, textItem(r.source));
  }
  setSortingEnabled(true);
  sortByColumn(sortColumn, sortOrder);
}

QString CriticalSpeedTable::copyText() const
{
  std::set<int> rows;
  for (const QModelIndex& index : selectionModel()->selectedRows())
    rows.insert(index.row());
  if (rows.empty())
    for (int r = 0; r < rowCount(); ++r)
      rows.insert(r);
  QStringList lines;
  QStringList header;
  for (int c = 0; c < columnCount(); ++c)
    header << model()->headerData(c, Qt::Horizontal).toString();
  lines << header.join(QLatin1Char('\t'));
  for (int r : rows)
  {
    QStringList cells;
    for (int c = 0; c < columnCount(); ++c)
      cells << (item(r, c) ? item(r, c)->text() : QString());
    lines << cells.join(QLatin1Char('\t'));
  }
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

void CriticalSpeedTable::copyToClipboard() const
{
  QApplication::clipboard()->setText(copyText());
}

void CriticalSpeedTable::keyPressEvent(QKeyEvent* event)
{
  if (event->matches(QKeySequence::Copy))
  {
    copyToClipboard();
    event->accept();
    return;
  }
  QTableWidget::keyPressEvent(event);
}

} // namespace rotortwin::workbench
