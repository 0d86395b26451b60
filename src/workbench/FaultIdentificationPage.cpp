#include "workbench/FaultIdentificationPage.h"

#include "views/ResidualMapView.h"
#include "workbench/FaultsJobStrip.h"
#include "workbench/MeasurementSummary.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rotortwin::workbench
{

using namespace faults;
using sim::faults::EquivalentLoad;
using sim::faults::OrderIdentification;

namespace
{

/// The disk or bearing at a position (within 1 mm), else the node.
QString elementAt(const model::Rotor& rotor, double zM, std::size_t node)
{
  for (const auto& d : rotor.disks)
    if (std::abs(d.positionM - zM) < 1e-3)
      return FaultIdentificationPage::tr("disk %1").arg(QString::fromStdString(d.name));
  for (const auto& b : rotor.bearings)
    if (std::abs(b.positionM - zM) < 1e-3)
      return FaultIdentificationPage::tr("bearing %1").arg(QString::fromStdString(b.name));
  return FaultIdentificationPage::tr("node %1").arg(node);
}

QString loadName(EquivalentLoad load)
{
  switch (load)
  {
    case EquivalentLoad::Unbalance:
      return FaultIdentificationPage::tr("unbalance");
    case EquivalentLoad::Force:
      return FaultIdentificationPage::tr("force");
    case EquivalentLoad::ForceAndMoment:
      return FaultIdentificationPage::tr("force and moment");
  }
  return {};
}

/// The best fit in physical terms: unbalance in g mm at its angle (from +x towards +y at t = 0,
/// as model::Unbalance::phaseDeg), forces in N with the phase of fx = |Fx| cos(n Omega t + p).
void describeFit(const OrderIdentification& id, QString& magnitude, QString& angle, QString& brief)
{
  const auto& p = id.bestFit().parameters;
  if (id.load == EquivalentLoad::Unbalance && p.size() > 0)
  {
    magnitude = FaultIdentificationPage::tr("%1 g mm").arg(std::abs(p(0)) * 1e6, 0, 'g', 4);
    angle = QString::number(degOf(p(0)), 'f', 1);
    brief = QStringLiteral("%1 ∠%2°").arg(magnitude, angle);
    return;
  }
  if (p.size() > 0)
    brief =
      QStringLiteral("Fx %1 N ∠%2°").arg(std::abs(p(0)), 0, 'g', 3).arg(degOf(p(0)), 0, 'f', 0);
  const char* names[] = { "Fx", "Fy", "Mx", "My" };
  QStringList m, a;
  for (Eigen::Index k = 0; k < p.size() && k < 4; ++k)
  {
    m << QStringLiteral("%1 %2 %3")
           .arg(QLatin1String(names[k]))
           .arg(std::abs(p(k)), 0, 'g', 3)
           .arg(k < 2 ? QStringLiteral("N") : QStringLiteral("N m"));
    a << QStringLiteral("%1 %2").arg(QLatin1String(names[k])).arg(degOf(p(k)), 0, 'f', 0);
  }
  magnitude = m.join(QStringLiteral(", "));
  angle = a.join(QStringLiteral(", "));
}

} // namespace

FaultIdentificationPage::FaultIdentificationPage(FaultsPageContext context,
                                                 int page,
                                                 QWidget* parent)
  : QWidget(parent)
  , m_context(context)
  , m_page(page)
  , m_message(new PageMessage(this))
  , m_order1(new QCheckBox(tr("1x as an unbalance"), this))
  , m_order2(new QCheckBox(tr("2x as"), this))
  , m_order2Load(new QComboBox(this))
  , m_monteCarlo(new QCheckBox(tr("Monte Carlo baseline (thesis), samples per node:"), this))
  , m_mcSamples(new QSpinBox(this))
  , m_run(new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Identify"), this))
  , m_table(new QTableWidget(this))
  , m_residualMap(new views::ResidualMapView(this))
{
  setObjectName(QStringLiteral("identificationPage"));
  m_order1->setObjectName(QStringLiteral("identifyOrder1"));
  m_order2->setObjectName(QStringLiteral("identifyOrder2"));
  m_order2Load->setObjectName(QStringLiteral("identifyOrder2Load"));
  m_monteCarlo->setObjectName(QStringLiteral("monteCarlo"));
  m_mcSamples->setObjectName(QStringLiteral("monteCarloSamples"));
  m_run->setObjectName(QStringLiteral("runIdentification"));
  m_table->setObjectName(QStringLiteral("identificationTable"));
  m_residualMap->setObjectName(QStringLiteral("ResidualMapView"));

  m_order1->setChecked(true);
  m_order2->setChecked(true);
  m_order2Load->addItem(tr("force (e.g. misalignment)"), int(EquivalentLoad::Force));
  m_order2Load->addItem(tr("force and moment"), int(EquivalentLoad::ForceAndMoment));
  m_monteCarlo->setChecked(true);
  m_mcSamples->setRange(10, 1000000);
  m_mcSamples->setValue(3000);
  m_table->verticalHeader()->hide();

  auto* orders = new QHBoxLayout;
  orders->addWidget(m_order1);
  orders->addWidget(m_order2);
  orders->addWidget(m_order2Load);
  orders->addStretch(1);
  auto* mc = new QHBoxLayout;
  mc->addWidget(m_monteCarlo);
  mc->addWidget(m_mcSamples);
  mc->addStretch(1);
  mc->addWidget(m_run);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(m_residualMap);
  splitter->addWidget(m_table);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(orders);
  layout->addLayout(mc);
  layout->addWidget(m_message);
  layout->addWidget(splitter, 1);
  connect(m_run, &QPushButton::clicked, this, &FaultIdentificationPage::run);
}

void FaultIdentificationPage::setRunning(bool running)
{
  m_run->setEnabled(!running);
}

twin::FaultIdentificationOptions FaultIdentificationPage::optionsFromWidgets() const
{
  twin::FaultIdentificationOptions options;
  options.orders.clear();
  if (m_order1->isChecked())
    options.orders.emplace_back(1, EquivalentLoad::Unbalance);
  if (m_order2->isChecked())
    options.orders.emplace_back(2,
                                static_cast<EquivalentLoad>(m_order2Load->currentData().toInt()));
  options.monteCarlo = m_monteCarlo->isChecked();
  options.monteCarloOptions.samplesPerNode = static_cast<std::size_t>(m_mcSamples->value());
  return options;
}

void FaultIdentificationPage::run()
{
  if (m_context.jobs->isRunning())
    return;
  m_message->say(QString(), false);
  const QString logName = m_context.logName();
  const QString missing = missingForMeasured(*m_context.document, logName);
  if (!missing.isEmpty())
    return m_message->say(missing, true);
  const twin::FaultIdentificationOptions options = optionsFromWidgets();
  if (options.orders.empty())
    return m_message->say(tr("Check 1x, 2x or both."), true);
  const model::Rotor rotor = m_context.document->rotor();
  const LoadedLog log = *m_context.document->findLog(logName);

  m_context.jobs->start<twin::FaultIdentificationResult>(
    m_page,
    { tr("fault identification"), {}, {} },
    [rotor, log, options](const JobContext& ctx)
    {
      twin::JobControl control;
      control.progress = [&ctx](double f) { ctx.setProgress(f); };
      control.check = [&ctx] { ctx.throwIfCancelled(); };
      return twin::identifyFaults(*log.log,
                                  "log '" + log.reference.name.toStdString() + "'",
                                  rotor,
                                  probeChannelsOf(log),
                                  options,
                                  control);
    },
    [this, logName, options](twin::FaultIdentificationResult result)
    {
      QStringList notes;
      for (const auto& n : result.notes)
        notes << QString::fromStdString(n);
      for (const auto& [order, load] : options.orders)
        if (order == 2 && result.largestTwoXM < 0.01 * result.largestOneXM)
          notes << tr("The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 µm): the 2x "
                      "fit describes noise, not a fault.")
                     .arg(result.largestTwoXM * 1e6, 0, 'g', 2)
                     .arg(result.largestOneXM * 1e6, 0, 'g', 3);
      m_identification = std::move(result);
      m_identifiedLog = logName;
      m_message->say(notes.join(QLatin1Char('\n')), false);
      showIdentification();
    },
    [this](const QString& error) { m_message->say(error, true); });
}

void FaultIdentificationPage::showIdentification()
{
  if (!m_identification)
    return;
  const twin::FaultIdentificationResult& run = *m_identification;
  const model::Rotor& rotor = m_context.document->rotor();
  prepareTable(m_table,
               { tr("Order"),
                 tr("Method"),
                 tr("Load"),
                 tr("Best z [mm]"),
                 tr("At"),
                 tr("Magnitude"),
                 tr("Angle / phase [deg]"),
                 tr("Relative residual"),
                 tr("Equations / evaluations") });
  views::ResidualMapData map;
  map.title = tr("Residual map at %1 rpm (%2)").arg(run.speedRpm, 0, 'f', 0).arg(m_identifiedLog);
  for (const auto& d : rotor.disks)
    map.markers.push_back({ QString::fromStdString(d.name), d.positionM });
  for (const auto& b : rotor.bearings)
    map.markers.push_back({ QString::fromStdString(b.name), b.positionM });
  auto add = [&](const OrderIdentification& id, bool baseline)
  {
    const auto& best = id.bestFit();
    QString magnitude, angle, brief;
    describeFit(id, magnitude, angle, brief);
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    m_table->setItem(row, 0, cell(QStringLiteral("%1x").arg(id.order)));
    m_table->setItem(row, 1, cell(baseline ? tr("Monte Carlo (thesis)") : tr("least squares")));
    m_table->setItem(row, 2, cell(loadName(id.load)));
    m_table->setItem(row, 3, cell(QString::number(best.positionM * 1e3, 'f', 1), true));
    m_table->setItem(row, 4, cell(elementAt(rotor, best.positionM, best.node)));
    m_table->setItem(row, 5, cell(magnitude));
    m_table->setItem(row, 6, cell(angle));
    m_table->setItem(row, 7, cell(num(best.relativeResidual, 3), true));
    m_table->setItem(
      row,
      8,
      cell(baseline ? QString::number(id.evaluations) : QString::number(id.measurementCount),
           true));
    m_table->item(row, 0)->setToolTip(QString::fromStdString(id.describeBest()));

    views::ResidualMapCurve curve;
    curve.name = baseline ? tr("%1x Monte Carlo (thesis)").arg(id.order)
                          : tr("%1x least squares (%2)").arg(id.order).arg(loadName(id.load));
    curve.origin = baseline ? views::CurveOrigin::Model : views::CurveOrigin::Measured;
    for (const auto& c : id.candidates)
    {
      curve.positionsM.push_back(c.positionM);
      curve.relativeResidual.push_back(c.relativeResidual);
    }
    map.curves.push_back(std::move(curve));
    map.best.push_back(
      { QStringLiteral("%1x%2: %3").arg(id.order).arg(baseline ? tr(" MC") : QString()).arg(brief),
        best.positionM,
        best.relativeResidual });
  };
  for (std::size_t k = 0; k < run.leastSquares.size(); ++k)
  {
    add(run.leastSquares[k], false);
    if (k < run.monteCarlo.size())
      add(run.monteCarlo[k], true);
  }
  m_table->resizeColumnsToContents();
  m_residualMap->setData(std::move(map));
}

} // namespace rotortwin::workbench
