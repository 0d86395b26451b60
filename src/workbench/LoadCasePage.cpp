#include "workbench/LoadCasePage.h"

#include "views/TornadoView.h"
#include "workbench/FaultsJobStrip.h"
#include "workbench/MeasurementSummary.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHash>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotortwin::workbench
{

using namespace faults;

namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The thesis load cases' descriptions (sim::faults::thesisLoadCases, English in the library)
/// in the user's language; another description is shown as it is.
QString thesisCaseDescription(const std::string& name, const std::string& description)
{
  const QHash<QString, QString> known = {
    { QStringLiteral("LC1"), LoadCasePage::tr("both bearings, kxx and kyy (k1 = k2)") },
    { QStringLiteral("LC2"), LoadCasePage::tr("bearing 1 (index 0) kxx") },
    { QStringLiteral("LC3"), LoadCasePage::tr("bearing 2 (index 1) kxx") },
    { QStringLiteral("LC4"), LoadCasePage::tr("bearing 1 (index 0) kyy") },
    { QStringLiteral("LC5"), LoadCasePage::tr("bearing 2 (index 1) kyy") },
  };
  const QString key = QString::fromStdString(name);
  return known.contains(key) ? known.value(key) : QString::fromStdString(description);
}

} // namespace

LoadCasePage::LoadCasePage(FaultsPageContext context, int page, QWidget* parent)
  : QWidget(parent)
  , m_context(context)
  , m_page(page)
  , m_message(new PageMessage(this))
  , m_caseTable(new QTableWidget(0, 3, this))
  , m_casePath(new QComboBox(this))
  , m_increments(new QLineEdit(QStringLiteral("1.05, 1.10, 1.15, 1.20, 1.25, 1.30"), this))
  , m_measuredSource(new QComboBox(this))
  , m_speed(new QDoubleSpinBox(this))
  , m_run(new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Run study"), this))
  , m_exportCsv(new QPushButton(tr("Export CSV..."), this))
  , m_tornadoProbe(new QComboBox(this))
  , m_table(new QTableWidget(this))
  , m_tornado(new views::TornadoView(this))
{
  setObjectName(QStringLiteral("loadCasePage"));
  m_caseTable->setObjectName(QStringLiteral("caseTable"));
  m_casePath->setObjectName(QStringLiteral("casePath"));
  m_increments->setObjectName(QStringLiteral("increments"));
  m_measuredSource->setObjectName(QStringLiteral("measuredSource"));
  m_speed->setObjectName(QStringLiteral("loadCaseSpeed"));
  m_run->setObjectName(QStringLiteral("runLoadCases"));
  m_exportCsv->setObjectName(QStringLiteral("exportLoadCaseCsv"));
  m_tornadoProbe->setObjectName(QStringLiteral("tornadoProbe"));
  m_table->setObjectName(QStringLiteral("loadCaseTable"));
  m_tornado->setObjectName(QStringLiteral("TornadoView"));

  m_caseTable->setHorizontalHeaderLabels(
    { tr("Case"), tr("Parameter paths (comma-separated, scaled together)"), tr("Description") });
  m_caseTable->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  m_caseTable->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  m_caseTable->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  m_caseTable->setWordWrap(false);
  m_caseTable->verticalHeader()->setDefaultSectionSize(m_caseTable->fontMetrics().height() + 8);
  m_caseTable->verticalHeader()->hide();
  m_caseTable->setToolTip(tr("Checked cases are run; every path of a case is multiplied by the "
                             "same increment"));
  m_casePath->setEditable(true);
  m_casePath->setInsertPolicy(QComboBox::NoInsert);
  m_casePath->setToolTip(tr("Any model parameter path, e.g. bearings/0/kxx_n_per_m, "
                            "disks/*/mass_kg, materials/0/youngs_modulus_pa"));
  auto* addButton = new QPushButton(tr("Add case"), this);
  auto* removeButton = new QPushButton(tr("Remove case"), this);
  auto* thesisButton = new QPushButton(tr("Thesis LC1–LC5"), this);
  m_increments->setToolTip(tr("Factors on the nominal value, separated by commas"));
  m_measuredSource->addItem(tr("Selected log (1x at its measured speed)"), MeasuredFromLog);
  m_measuredSource->addItem(tr("Thesis digest, 20 Hz run (1200 rpm)"), MeasuredThesisDigest);
  m_measuredSource->addItem(tr("None (amplitudes only, at the speed below)"), MeasuredNone);
  m_speed->setRange(1.0, 100000.0);
  m_speed->setDecimals(0);
  m_speed->setSuffix(tr(" rpm"));
  m_speed->setValue(1200.0);
  m_exportCsv->setEnabled(false);
  m_tornadoProbe->addItem(tr("largest change (any probe)"));
  m_table->verticalHeader()->hide();
  m_table->setAlternatingRowColors(true);
  m_tornado->setMinimumHeight(260);

  auto* caseButtons = new QHBoxLayout;
  caseButtons->addWidget(m_casePath, 1);
  caseButtons->addWidget(addButton);
  caseButtons->addWidget(removeButton);
  caseButtons->addWidget(thesisButton);
  auto* form = new QFormLayout;
  form->addRow(tr("Increments:"), m_increments);
  form->addRow(tr("Measured run:"), m_measuredSource);
  form->addRow(tr("Speed:"), m_speed);
  auto* runRow = new QHBoxLayout;
  runRow->addWidget(m_run);
  runRow->addWidget(m_exportCsv);
  runRow->addStretch(1);
  runRow->addWidget(new QLabel(tr("Tornado for:"), this));
  runRow->addWidget(m_tornadoProbe);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(m_table);
  splitter->addWidget(m_tornado);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_caseTable);
  layout->addLayout(caseButtons);
  layout->addLayout(form);
  layout->addLayout(runRow);
  layout->addWidget(m_message);
  layout->addWidget(splitter, 1);
  m_caseTable->setMaximumHeight(170);

  connect(m_run, &QPushButton::clicked, this, &LoadCasePage::run);
  connect(thesisButton, &QPushButton::clicked, this, &LoadCasePage::setThesisCases);
  connect(addButton,
          &QPushButton::clicked,
          this,
          [this]
          {
            const QString path = m_casePath->currentData().toString().isEmpty()
                                   ? m_casePath->currentText().trimmed()
                                   : m_casePath->currentData().toString();
            if (path.isEmpty())
              return;
            addCase(tr("Case %1").arg(m_caseTable->rowCount() + 1), path, QString());
          });
  connect(removeButton,
          &QPushButton::clicked,
          this,
          [this]
          {
            if (m_caseTable->currentRow() >= 0)
              m_caseTable->removeRow(m_caseTable->currentRow());
          });
  connect(m_exportCsv,
          &QPushButton::clicked,
          this,
          [this]
          {
            QString path = QFileDialog::getSaveFileName(
              this, tr("Export load-case table"), QString(), tr("CSV table (*.csv)"));
            if (path.isEmpty())
              return;
            if (!path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive))
              path += QStringLiteral(".csv");
            QString error;
            if (!exportCsv(path, &error))
              m_message->say(error, true);
            else
              m_message->say(tr("Table written to %1.").arg(path), false);
          });
  connect(m_measuredSource,
          &QComboBox::currentIndexChanged,
          this,
          [this] { m_speed->setEnabled(m_measuredSource->currentData().toInt() == MeasuredNone); });
  m_speed->setEnabled(false);
  connect(m_tornadoProbe, &QComboBox::currentIndexChanged, this, [this] { showTornado(); });
}

void LoadCasePage::setRunning(bool running)
{
  m_run->setEnabled(!running);
}

void LoadCasePage::refreshModel()
{
  const model::Rotor& rotor = m_context.document->rotor();
  m_casePath->clear();
  for (const PathChoice& c : parameterChoices(rotor))
  {
    if (!c.problem.isEmpty())
      continue; // listed with its reason on the updating page; no case can scale it
    m_casePath->addItem(c.label, c.path);
  }
  // A model opened after the page was made: the thesis cases when they apply, and no message
  // left over from the model before.
  if (m_caseTable->rowCount() == 0)
  {
    if (rotor.bearings.size() == 2)
      setThesisCases();
    else
      m_message->say(QString(), false);
  }
}

void LoadCasePage::setThesisCases()
{
  m_caseTable->setRowCount(0);
  try
  {
    for (const auto& c : sim::faults::thesisLoadCases(m_context.document->rotor()))
    {
      QStringList paths;
      for (const auto& p : c.paths)
        paths << QString::fromStdString(p);
      addCase(QString::fromStdString(c.name),
              paths.join(QStringLiteral(", ")),
              thesisCaseDescription(c.name, c.description));
    }
    m_message->say(QString(), false);
  }
  catch (const std::exception& e)
  {
    m_message->say(QString::fromStdString(e.what()), true);
  }
}

void LoadCasePage::addCase(const QString& name, const QString& paths, const QString& description)
{
  const int r = m_caseTable->rowCount();
  m_caseTable->insertRow(r);
  auto* n = new QTableWidgetItem(name);
  n->setFlags(n->flags() | Qt::ItemIsUserCheckable);
  n->setCheckState(Qt::Checked);
  m_caseTable->setItem(r, 0, n);
  m_caseTable->setItem(r, 1, new QTableWidgetItem(paths));
  m_caseTable->setItem(r, 2, new QTableWidgetItem(description));
}

std::optional<sim::faults::SweepConfig> LoadCasePage::configFromWidgets()
{
  sim::faults::SweepConfig config;
  for (int r = 0; r < m_caseTable->rowCount(); ++r)
  {
    auto* n = m_caseTable->item(r, 0);
    if (!n || n->checkState() != Qt::Checked)
      continue;
    sim::faults::LoadCase c;
    c.name = n->text().trimmed().toStdString();
    const QString paths = m_caseTable->item(r, 1) ? m_caseTable->item(r, 1)->text() : QString();
    for (const QString& p : paths.split(QLatin1Char(','), Qt::SkipEmptyParts))
      if (!p.trimmed().isEmpty())
        c.paths.push_back(p.trimmed().toStdString());
    if (auto* d = m_caseTable->item(r, 2))
      c.description = d->text().toStdString();
    if (c.paths.empty())
    {
      m_message->say(tr("Case '%1' has no parameter path.").arg(n->text()), true);
      return std::nullopt;
    }
    config.cases.push_back(c);
  }
  if (config.cases.empty())
  {
    m_message->say(tr("No load case is checked."), true);
    return std::nullopt;
  }
  for (const QString& t : m_increments->text().split(QRegularExpression(QStringLiteral("[,;\\s]+")),
                                                     Qt::SkipEmptyParts))
  {
    bool ok = false;
    const double f = t.toDouble(&ok);
    if (!ok || !(f > 0.0) || !std::isfinite(f))
    {
      m_message->say(tr("Increment '%1' is not a positive number.").arg(t), true);
      return std::nullopt;
    }
    config.increments.push_back(f);
  }
  if (config.increments.empty())
  {
    m_message->say(tr("No increment given (e.g. 1.05, 1.10, ... 1.30)."), true);
    return std::nullopt;
  }
  config.speedRpm = m_speed->value();
  return config;
}

void LoadCasePage::run()
{
  if (m_context.jobs->isRunning())
    return;
  m_message->say(QString(), false);
  const model::Rotor rotor = m_context.document->rotor();
  if (rotor.probes.empty())
    return m_message->say(tr("The model has no probes: the study reports the 1x amplitude at "
                             "each probe (add probes in the Model panel)."),
                          true);
  if (rotor.unbalances.empty())
    return m_message->say(tr("The model has no unbalance: the study scales the model's "
                             "unbalance response (add one in the Model panel)."),
                          true);
  std::optional<sim::faults::SweepConfig> config = configFromWidgets();
  if (!config)
    return;

  twin::LoadCaseSweepOptions options;
  options.sweep = *config;
  const int source = m_measuredSource->currentData().toInt();
  options.measured = source == MeasuredThesisDigest
                       ? twin::LoadCaseSweepOptions::Measured::ThesisDigest
                     : source == MeasuredFromLog ? twin::LoadCaseSweepOptions::Measured::Log
                                                 : twin::LoadCaseSweepOptions::Measured::None;
  std::optional<LoadedLog> log;
  if (options.measured == twin::LoadCaseSweepOptions::Measured::Log)
  {
    const QString missing = missingForMeasured(*m_context.document, m_context.logName());
    if (!missing.isEmpty())
      return m_message->say(missing, true);
    log = *m_context.document->findLog(m_context.logName());
  }
  try
  {
    sim::faults::LoadCaseStudy check(rotor, *config); // validates the paths and increments
  }
  catch (const std::exception& e)
  {
    return m_message->say(QString::fromStdString(e.what()), true);
  }

  m_context.jobs->start<twin::LoadCaseSweepResult>(
    m_page,
    { tr("load-case study"), {}, {} },
    [rotor, options, log](const JobContext& ctx)
    {
      twin::JobControl control;
      control.progress = [&ctx](double f) { ctx.setProgress(f); };
      control.check = [&ctx] { ctx.throwIfCancelled(); };
      return twin::runLoadCaseSweep(rotor,
                                    options,
                                    log ? log->log.get() : nullptr,
                                    log ? "log '" + log->reference.name.toStdString() + "'"
                                        : std::string(),
                                    log ? probeChannelsOf(*log) : std::vector<twin::ProbeChannel>{},
                                    control);
    },
    [this](twin::LoadCaseSweepResult result)
    {
      QStringList notes;
      for (const auto& n : result.notes)
        notes << QString::fromStdString(n);
      m_sweep = std::move(result.sweep);
      m_message->say(notes.join(QLatin1Char('\n')), false);
      showSweep();
    },
    [this](const QString& error) { m_message->say(error, true); });
}

void LoadCasePage::showSweep()
{
  if (!m_sweep)
    return;
  const sim::faults::SweepResult& r = *m_sweep;
  const bool withErrors = r.measured.has_value();
  QStringList headers = { tr("Case"), tr("Factor") };
  for (const auto& p : r.probes)
  {
    const QString name = QString::fromStdString(p);
    headers << tr("%1 [µm]").arg(name);
    if (withErrors)
      headers << tr("%1 error [%]").arg(name);
  }
  prepareTable(m_table, headers);
  m_table->setRowCount(static_cast<int>(r.items.size()));
  for (std::size_t i = 0; i < r.items.size(); ++i)
  {
    const auto& item = r.items[i];
    const int row = static_cast<int>(i);
    const QString name =
      item.caseIndex < 0
        ? tr("baseline")
        : QString::fromStdString(r.config.cases[static_cast<std::size_t>(item.caseIndex)].name);
    m_table->setItem(row, 0, cell(name));
    m_table->setItem(row, 1, cell(QString::number(item.factor, 'f', 2), true));
    int col = 2;
    for (std::size_t p = 0; p < r.probes.size(); ++p)
    {
      m_table->setItem(
        row, col++, cell(um(p < item.amplitudeM.size() ? item.amplitudeM[p] : kNaN), true));
      if (withErrors)
      {
        const double e =
          i < r.errorPercent.size() && p < r.errorPercent[i].size() ? r.errorPercent[i][p] : kNaN;
        auto* c = cell(std::isfinite(e) ? QString::number(e, 'f', 1) : QStringLiteral("-"), true);
        if (std::isfinite(e) && std::abs(e) > 20.0)
          c->setBackground(QColor(255, 225, 225));
        m_table->setItem(row, col++, c);
      }
    }
  }
  m_table->resizeColumnsToContents();
  m_exportCsv->setEnabled(true);

  const QString current = m_tornadoProbe->currentText();
  m_tornadoProbe->blockSignals(true);
  while (m_tornadoProbe->count() > 1)
    m_tornadoProbe->removeItem(1);
  for (const auto& p : r.probes)
    m_tornadoProbe->addItem(QString::fromStdString(p));
  const int keep = m_tornadoProbe->findText(current);
  m_tornadoProbe->setCurrentIndex(keep >= 0 ? keep : 0);
  m_tornadoProbe->blockSignals(false);
  showTornado();
}

void LoadCasePage::showTornado()
{
  if (!m_sweep)
    return;
  const sim::faults::SweepResult& r = *m_sweep;
  const int probe = m_tornadoProbe->currentIndex() - 1; // -1: largest change of any probe
  views::TornadoData data;
  const auto [lo, hi] = std::minmax_element(r.config.increments.begin(), r.config.increments.end());
  data.lowName = QStringLiteral("×%1").arg(*lo, 0, 'f', 2);
  data.highName = QStringLiteral("×%1").arg(*hi, 0, 'f', 2);
  data.quantity = tr("Change of 1x amplitude");
  data.title = probe < 0 ? tr("Sensitivity at %1 rpm (probe with the largest change)")
                             .arg(r.config.speedRpm, 0, 'f', 0)
                         : tr("Sensitivity at %1 rpm, probe %2")
                             .arg(r.config.speedRpm, 0, 'f', 0)
                             .arg(m_tornadoProbe->currentText());
  for (const auto& row : r.tornado)
  {
    std::size_t p = 0;
    if (probe >= 0)
      p = static_cast<std::size_t>(probe);
    else
      for (std::size_t k = 1; k < row.highChangePercent.size(); ++k)
        if (std::abs(row.highChangePercent[k]) > std::abs(row.highChangePercent[p]))
          p = k;
    views::TornadoBar bar;
    bar.label = QString::fromStdString(row.caseName);
    if (probe < 0 && p < r.probes.size())
      bar.label += QStringLiteral(" (%1)").arg(QString::fromStdString(r.probes[p]));
    bar.low = p < row.lowChangePercent.size() ? row.lowChangePercent[p] : kNaN;
    bar.high = p < row.highChangePercent.size() ? row.highChangePercent[p] : kNaN;
    data.bars.push_back(bar);
  }
  if (probe >= 0)
    std::stable_sort(data.bars.begin(),
                     data.bars.end(),
                     [](const views::TornadoBar& a, const views::TornadoBar& b)
                     {
                       return std::max(std::abs(a.low), std::abs(a.high)) >
                              std::max(std::abs(b.low), std::abs(b.high));
                     });
  m_tornado->setData(std::move(data));
}

bool LoadCasePage::exportCsv(const QString& path, QString* error) const
{
  if (!m_sweep)
  {
    if (error)
      *error = tr("No load-case result to export: run the study first.");
    return false;
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
  {
    if (error)
      *error = tr("Cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  file.write(QByteArray::fromStdString(sim::faults::sweepResultCsv(*m_sweep)));
  if (!file.commit())
  {
    if (error)
      *error = tr("Cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

} // namespace rotortwin::workbench
