#include "workbench/ComparePanel.h"

#include "core/Conventions.h"

#include "twin/Comparison.h"
#include "workbench/AppSettings.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>

namespace rotortwin::workbench
{
QVector<ComparisonRow> compareProbes(const MeasurementSummary& measured,
                                     const SteadyStateResult& model,
                                     QStringList* notes)
{
  QVector<ComparisonRow> rows;
  for (const auto& m : measured.probes)
  {
    std::size_t k = 0;
    while (k < model.probeNames.size() && model.probeNames[k] != m.probe)
      ++k;
    if (k >= model.probeNames.size() || k >= model.operatingProbePhasors.size())
      continue;
    const double toMetres = metresPerUnit(m.unit);
    if (toMetres <= 0.0)
    {
      if (notes)
        *notes << QObject::tr("%1: unit \"%2\" is not a length; map it with a scale to mm or m")
                    .arg(QString::fromStdString(m.probe), QString::fromStdString(m.unit));
      continue;
    }
    // The one comparison rule of both front ends (twin/Comparison.h): measured minus model.
    const twin::ProbeComparison c =
      twin::compareProbe(m.probe, m.oneX * toMetres, model.operatingProbePhasors[k]);
    ComparisonRow row;
    row.probe = QString::fromStdString(c.probe);
    row.measuredM = c.measuredM;
    row.modelM = c.modelM;
    row.measuredPhaseDeg = c.measuredPhaseDeg;
    row.modelPhaseDeg = c.modelPhaseDeg;
    row.errorPercent = c.errorPercent;
    row.chi = c.chi;
    row.phaseErrorDeg = c.phaseDifferenceDeg;
    rows.append(row);
  }
  return rows;
}

ComparePanel::ComparePanel(QWidget* parent)
  : QWidget(parent)
  , m_title(new QLabel(this))
  , m_table(new QTableWidget(0, ColumnCount, this))
  , m_chart(new QChartView(this))
  , m_notes(new QLabel(this))
{
  setObjectName(QStringLiteral("ComparePanel"));
  const QString unit = AppSettings::displacementDisplayUnit().symbol;
  m_table->setHorizontalHeaderLabels({ tr("Probe"),
                                       tr("Measured 1x [%1 pk]").arg(unit),
                                       tr("Model 1x [%1 pk]").arg(unit),
                                       tr("Error [%]"),
                                       tr("χ = X_true/X_model"),
                                       tr("Measured lag [°]"),
                                       tr("Model lag [°]"),
                                       tr("Δ phase [°]") });
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->verticalHeader()->hide();
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_chart->setRenderHint(QPainter::Antialiasing);
  m_chart->setMinimumHeight(160);
  m_notes->setWordWrap(true);
  m_title->setWordWrap(true);
  m_title->setText(tr("Import a log with a keyphasor and probe channels to compare."));
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(m_table);
  split->addWidget(m_chart);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_title);
  layout->addWidget(split, 1);
  layout->addWidget(m_notes);
}

void ComparePanel::clearComparison(const QString& reason)
{
  m_rows.clear();
  m_logName.clear();
  m_speedRpm = 0.0;
  m_title->setText(reason);
  m_table->setRowCount(0);
  m_notes->clear();
  QChart* old = m_chart->chart();
  m_chart->setChart(new QChart);
  delete old;
}

void ComparePanel::setComparison(const QString& logName,
                                 const MeasurementSummary& measured,
                                 const SteadyStateResult& model)
{
  QStringList notes;
  if (!measured.note.empty())
    notes << QString::fromStdString(measured.note);
  if (!model.error.empty())
    notes << tr("Model: %1").arg(QString::fromStdString(model.error));
  m_rows = compareProbes(measured, model, &notes);
  m_logName = logName;
  m_speedRpm = measured.speedRpm;
  const DisplayUnit unit = AppSettings::displacementDisplayUnit();
  m_title->setText(tr("%1 at %2 rpm (%3 revolutions) against the model at the same speed")
                     .arg(logName)
                     .arg(measured.speedRpm, 0, 'f', 0)
                     .arg(measured.revolutions));
  m_table->setRowCount(m_rows.size());
  for (int r = 0; r < m_rows.size(); ++r)
  {
    const auto& row = m_rows[r];
    const QStringList cells = { row.probe,
                                QString::number(row.measuredM * unit.perMetre, 'f', 2),
                                QString::number(row.modelM * unit.perMetre, 'f', 2),
                                QString::number(row.errorPercent, 'f', 1),
                                QString::number(row.chi, 'f', 3),
                                QString::number(row.measuredPhaseDeg, 'f', 0),
                                QString::number(row.modelPhaseDeg, 'f', 0),
                                QString::number(row.phaseErrorDeg, 'f', 0) };
    for (int c = 0; c < cells.size(); ++c)
    {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c > 0)
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      m_table->setItem(r, c, item);
    }
  }

  // Residual plot: amplitude error per probe.
  auto* chart = new QChart;
  chart->setTitle(tr("Residual: model - measured, 1x amplitude [%]"));
  auto* set = new QBarSet(tr("error %"));
  QStringList categories;
  double extreme = 10.0;
  for (const auto& row : m_rows)
  {
    *set << row.errorPercent;
    categories << row.probe;
    extreme = std::max(extreme, std::abs(row.errorPercent));
  }
  auto* series = new QBarSeries;
  series->append(set);
  chart->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(categories);
  auto* y = new QValueAxis;
  y->setRange(-extreme * 1.1, extreme * 1.1);
  y->setTitleText(QStringLiteral("%"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  chart->legend()->hide();
  QChart* old = m_chart->chart();
  m_chart->setChart(chart);
  delete old;
  m_notes->setText(notes.join(QLatin1Char('\n')));
}

} // namespace rotortwin::workbench
