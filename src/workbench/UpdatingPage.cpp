#include "workbench/UpdatingPage.h"

#include "sim/ParameterPath.h"
#include "twin/ModelUpdate.h"
#include "workbench/FaultsJobStrip.h"
#include "workbench/MeasurementSummary.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QHash>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMetaObject>
#include <QPointer>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace rotortwin::workbench
{

using namespace faults;

namespace
{
/// The update's result with the targets it used (measured vectors filled in) and the notes of
/// the measurement.
struct UpdateJob
{
  sim::updating::UpdateResult result;
  std::vector<sim::updating::UpdateTarget> targets;
  QStringList notes;
};
} // namespace

UpdatingPage::UpdatingPage(FaultsPageContext context, int page, QWidget* parent)
  : QWidget(parent)
  , m_context(context)
  , m_page(page)
  , m_message(new PageMessage(this))
  , m_parameters(new QListWidget(this))
  , m_extraPath(new QLineEdit(this))
  , m_targets(new QTableWidget(0, 3, this))
  , m_run(new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Run update"), this))
  , m_apply(new QPushButton(tr("Apply to model"), this))
  , m_estimateTable(new QTableWidget(this))
  , m_correlationTable(new QTableWidget(this))
  , m_residualTable(new QTableWidget(this))
  , m_warnings(new QLabel(this))
{
  setObjectName(QStringLiteral("updatingPage"));
  m_parameters->setObjectName(QStringLiteral("updateParameters"));
  m_extraPath->setObjectName(QStringLiteral("updateExtraPath"));
  m_targets->setObjectName(QStringLiteral("updateTargets"));
  m_run->setObjectName(QStringLiteral("runUpdate"));
  m_apply->setObjectName(QStringLiteral("applyUpdate"));
  m_estimateTable->setObjectName(QStringLiteral("updateEstimates"));
  m_correlationTable->setObjectName(QStringLiteral("updateCorrelation"));
  m_residualTable->setObjectName(QStringLiteral("updateResiduals"));
  m_warnings->setObjectName(QStringLiteral("updateWarnings"));

  m_parameters->setToolTip(tr("Checked parameters are fitted (log-parametrised, so they "
                              "stay positive)"));
  m_extraPath->setPlaceholderText(tr("another parameter path, e.g. disks/*/mass_kg"));
  auto* addPath = new QPushButton(tr("Add"), this);
  m_targets->setHorizontalHeaderLabels({ tr("Target"), tr("Value"), tr("Weight") });
  m_targets->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  m_targets->verticalHeader()->hide();
  m_apply->setEnabled(false);
  m_apply->setToolTip(tr("One undoable model edit (Ctrl+Z restores the model)"));
  m_estimateTable->verticalHeader()->hide();
  m_residualTable->verticalHeader()->hide();
  m_warnings->setWordWrap(true);

  auto* choose = new QSplitter(Qt::Horizontal, this);
  auto* left = new QWidget(choose);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(new QLabel(tr("Parameters:"), left));
  leftLayout->addWidget(m_parameters, 1);
  auto* extra = new QHBoxLayout;
  extra->addWidget(m_extraPath, 1);
  extra->addWidget(addPath);
  leftLayout->addLayout(extra);
  auto* right = new QWidget(choose);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(new QLabel(tr("Targets (identified modes, measured 1x vectors):"), right));
  rightLayout->addWidget(m_targets, 1);
  choose->addWidget(left);
  choose->addWidget(right);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_run);
  buttons->addWidget(m_apply);
  buttons->addStretch(1);
  auto* results = new QTabWidget(this);
  results->addTab(m_estimateTable, tr("Parameters"));
  results->addTab(m_correlationTable, tr("Correlation"));
  results->addTab(m_residualTable, tr("Residuals"));
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(choose);
  splitter->addWidget(results);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(splitter, 1);
  layout->addLayout(buttons);
  layout->addWidget(m_message);
  layout->addWidget(m_warnings);

  connect(m_run, &QPushButton::clicked, this, &UpdatingPage::run);
  connect(m_apply, &QPushButton::clicked, this, &UpdatingPage::apply);
  connect(addPath,
          &QPushButton::clicked,
          this,
          [this]
          {
            const QString path = m_extraPath->text().trimmed();
            if (path.isEmpty())
              return;
            try
            {
              sim::ParameterPath(path.toStdString(), m_context.document->rotor());
            }
            catch (const std::exception& e)
            {
              m_message->say(QString::fromStdString(e.what()), true);
              return;
            }
            setUpdateParameters(checkedPaths() << path);
            m_extraPath->clear();
          });
}

void UpdatingPage::setRunning(bool running)
{
  m_running = running;
  m_run->setEnabled(!running);
  m_apply->setEnabled(!running && m_update.has_value());
}

QStringList UpdatingPage::checkedPaths() const
{
  QStringList checked;
  for (int i = 0; i < m_parameters->count(); ++i)
    if (m_parameters->item(i)->checkState() == Qt::Checked)
      checked << m_parameters->item(i)->data(Qt::UserRole).toString();
  return checked;
}

void UpdatingPage::refreshModel()
{
  QStringList checked = checkedPaths();
  if (m_parameters->count() == 0 && !m_context.document->rotor().unbalances.empty())
    checked << QStringLiteral("unbalances/0/magnitude_kg_m");
  setUpdateParameters(checked);
  refreshTargets();
}

void UpdatingPage::setUpdateParameters(const QStringList& paths)
{
  const model::Rotor& rotor = m_context.document->rotor();
  auto choices = parameterChoices(rotor);
  for (const QString& p : paths)
    if (std::none_of(
          choices.begin(), choices.end(), [&](const PathChoice& c) { return c.path == p; }))
    {
      try
      {
        sim::ParameterPath pp(p.toStdString(), rotor);
        choices.push_back(
          { p, QStringLiteral("%1  (= %2)").arg(p).arg(pp.value(rotor), 0, 'g', 5), QString() });
      }
      catch (const std::exception& e)
      {
        choices.push_back({ p, p, QString::fromStdString(e.what()) });
      }
    }
  m_parameters->clear();
  QStringList unusable;
  for (const PathChoice& c : choices)
  {
    auto* item = new QListWidgetItem(c.label, m_parameters);
    item->setData(Qt::UserRole, c.path);
    if (!c.problem.isEmpty())
    {
      // Listed, greyed out, with the reason: a path asked for is never dropped in silence.
      item->setFlags(item->flags() & ~(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable));
      item->setToolTip(c.problem);
      item->setText(tr("%1 — cannot be fitted: %2").arg(c.label, c.problem));
      if (paths.contains(c.path))
        unusable << c.path;
      continue;
    }
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(paths.contains(c.path) ? Qt::Checked : Qt::Unchecked);
  }
  if (!unusable.isEmpty())
    m_message->say(tr("Not in this model, left out: %1").arg(unusable.join(QStringLiteral(", "))),
                   true);
}

void UpdatingPage::refreshTargets()
{
  // Keep the user's choices (checked, weight) by target key.
  QHash<QString, QPair<bool, QString>> kept;
  for (int r = 0; r < m_targets->rowCount(); ++r)
    if (auto* item = m_targets->item(r, 0))
      kept.insert(item->data(Qt::UserRole + 2).toString(),
                  { item->checkState() == Qt::Checked,
                    m_targets->item(r, 2) ? m_targets->item(r, 2)->text() : QStringLiteral("1") });
  m_targets->setRowCount(0);
  auto addRow = [&](const QString& key,
                    const QString& text,
                    const QString& value,
                    const QVariantMap& data,
                    bool on)
  {
    const int r = m_targets->rowCount();
    m_targets->insertRow(r);
    auto* item = cell(text);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    const auto k = kept.find(key);
    item->setCheckState((k != kept.end() ? k->first : on) ? Qt::Checked : Qt::Unchecked);
    item->setData(Qt::UserRole, data);
    item->setData(Qt::UserRole + 2, key);
    m_targets->setItem(r, 0, item);
    m_targets->setItem(r, 1, cell(value, true));
    auto* weight = new QTableWidgetItem(k != kept.end() ? k->second : QStringLiteral("1"));
    weight->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_targets->setItem(r, 2, weight);
  };
  const auto& modes = m_context.document->project().modes;
  for (int i = 0; i < modes.size(); ++i)
  {
    const IdentifiedMode& m = modes[i];
    const QString where =
      m.channelName.isEmpty() ? m.logName : m.logName + QStringLiteral(", ") + m.channelName;
    addRow(
      QStringLiteral("f%1").arg(i),
      tr("Natural frequency (%1)").arg(where),
      tr("%1 Hz").arg(m.naturalFrequencyHz, 0, 'f', 3),
      { { QStringLiteral("kind"), QStringLiteral("frequency") }, { QStringLiteral("mode"), i } },
      true);
    if (m.dampingRatio > 0.0)
      addRow(
        QStringLiteral("z%1").arg(i),
        tr("Damping ratio of the %1 Hz mode (%2)").arg(m.naturalFrequencyHz, 0, 'f', 2).arg(where),
        QString::number(m.dampingRatio, 'g', 3),
        { { QStringLiteral("kind"), QStringLiteral("damping") }, { QStringLiteral("mode"), i } },
        false);
  }
  for (const auto& p : m_context.document->rotor().probes)
  {
    const QString name = QString::fromStdString(p.name);
    addRow(
      QStringLiteral("v:") + name,
      tr("1x vector at %1 (selected log)").arg(name),
      tr("from the log"),
      { { QStringLiteral("kind"), QStringLiteral("vector") }, { QStringLiteral("probe"), name } },
      true);
  }
  m_targets->resizeColumnToContents(1);
}

void UpdatingPage::run()
{
  if (m_context.jobs->isRunning())
    return;
  m_message->say(QString(), false);
  const model::Rotor rotor = m_context.document->rotor();
  std::vector<std::string> paths;
  for (const QString& p : checkedPaths())
    paths.push_back(p.toStdString());
  if (paths.empty())
    return m_message->say(tr("No parameter is checked."), true);

  std::vector<sim::updating::UpdateTarget> fixedTargets;
  std::vector<std::pair<std::string, double>> vectorProbes; // probe, weight
  const auto& modes = m_context.document->project().modes;
  for (int r = 0; r < m_targets->rowCount(); ++r)
  {
    auto* item = m_targets->item(r, 0);
    if (!item || item->checkState() != Qt::Checked)
      continue;
    bool ok = false;
    const double weight = m_targets->item(r, 2) ? m_targets->item(r, 2)->text().toDouble(&ok) : 1.0;
    if (!ok || !(weight > 0.0) || !std::isfinite(weight))
      return m_message->say(tr("The weight of '%1' is not a positive number.").arg(item->text()),
                            true);
    const QVariantMap d = item->data(Qt::UserRole).toMap();
    const QString kind = d.value(QStringLiteral("kind")).toString();
    if (kind == QLatin1String("vector"))
    {
      vectorProbes.emplace_back(d.value(QStringLiteral("probe")).toString().toStdString(), weight);
      continue;
    }
    const int mi = d.value(QStringLiteral("mode")).toInt();
    if (mi < 0 || mi >= modes.size())
      continue;
    const IdentifiedMode& m = modes[mi];
    sim::updating::UpdateTarget t;
    t.weight = weight;
    t.speedRpm = 0.0; // hammer test on the standing rotor
    t.frequencyHz = m.naturalFrequencyHz;
    const QString ch = m.channelName.trimmed().toLower();
    t.direction = ch.startsWith(QLatin1Char('x'))   ? "x"
                  : ch.startsWith(QLatin1Char('y')) ? "y"
                                                    : "any";
    if (kind == QLatin1String("damping"))
    {
      t.kind = sim::updating::UpdateTarget::Kind::Damping;
      t.dampingRatio = m.dampingRatio;
    }
    fixedTargets.push_back(t);
  }
  if (fixedTargets.empty() && vectorProbes.empty())
    return m_message->say(tr("No target is checked."), true);
  std::optional<LoadedLog> log;
  if (!vectorProbes.empty())
  {
    const QString missing = missingForMeasured(*m_context.document, m_context.logName());
    if (!missing.isEmpty())
      return m_message->say(missing, true);
    if (rotor.unbalances.empty())
      return m_message->say(tr("The model has no unbalance: 1x vector targets compare the "
                               "model's unbalance response with the log (add one, or uncheck "
                               "them)."),
                            true);
    log = *m_context.document->findLog(m_context.logName());
  }

  // The iterations a cancelled run had done, written by the worker when it stops.
  auto iterationsAtCancel = std::make_shared<std::atomic<int>>(0);
  const QString what = tr("model update");
  FaultsJobStrip::JobTexts texts{
    what,
    tr("Cancelling: the optimiser stops at its next model evaluation; the previous result "
       "stays ..."),
    [what, iterationsAtCancel]
    {
      return tr("Cancelled: %1 after %2 iteration(s); the previous result stays.")
        .arg(what)
        .arg(iterationsAtCancel->load());
    }
  };
  QPointer<UpdatingPage> self = this;
  m_context.jobs->start<UpdateJob>(
    m_page,
    std::move(texts),
    [rotor, paths, fixedTargets, vectorProbes, log, self, iterationsAtCancel](const JobContext& ctx)
    {
      twin::ModelUpdateInput input;
      input.parameterPaths = paths;
      input.targets = fixedTargets;
      if (log)
      {
        input.log = log->log.get();
        input.logSource = "log '" + log->reference.name.toStdString() + "'";
        input.mapping = probeChannelsOf(*log);
        for (const auto& [probe, weight] : vectorProbes)
          input.logVectors.push_back({ probe, weight });
      }
      // The optimiser polls the token per model evaluation (each trial step, each Jacobian
      // parameter), so Cancel ends the run within one iteration; it reports every iteration,
      // delivered to the page on the GUI thread (the application object outlives the page;
      // the page is looked at there only).
      twin::ModelUpdateControl control;
      control.cancelRequested = [&ctx] { return ctx.isCancelled(); };
      control.progress = [self, &ctx](const sim::updating::UpdateProgress& u)
      {
        ctx.setProgress(u.fraction);
        QMetaObject::invokeMethod(
          qApp,
          [self, u]
          {
            if (self)
              self->showProgress(u);
          },
          Qt::QueuedConnection);
      };
      UpdateJob job;
      try
      {
        twin::ModelUpdateRun run =
          twin::updateModel(rotor, input, twin::ModelUpdateOptions{}, control);
        job.result = std::move(run.result);
        job.targets = std::move(run.targets);
        for (const auto& n : run.notes)
          job.notes << QString::fromStdString(n);
      }
      catch (const sim::updating::UpdateCancelled& e)
      {
        iterationsAtCancel->store(e.iterationsDone());
        throw JobCancelled();
      }
      ctx.throwIfCancelled();
      return job;
    },
    [this, rotor](UpdateJob job)
    {
      m_update = std::move(job.result);
      m_updateInput = rotor;
      showUsedTargets(job.targets);
      m_message->say(job.notes.join(QLatin1Char('\n')), false);
      showUpdate();
    },
    [this](const QString& error) { m_message->say(error, true); });
}

void UpdatingPage::showProgress(const sim::updating::UpdateProgress& u)
{
  // Reports queued by a run that has since ended are dropped.
  if (m_context.jobs->runningPage() != m_page || m_context.jobs->isCancelling())
    return;
  m_context.jobs->report(
    static_cast<int>(std::clamp(u.fraction, 0.0, 1.0) * 1000.0),
    tr("iteration %1 of at most %2").arg(u.iteration).arg(u.maxIterations),
    tr("Running model update: iteration %1 (at most %2), cost %3 (start %4) ...")
      .arg(u.iteration)
      .arg(u.maxIterations)
      .arg(u.cost, 0, 'g', 4)
      .arg(u.costBefore, 0, 'g', 4));
}

void UpdatingPage::showUsedTargets(const std::vector<sim::updating::UpdateTarget>& targets)
{
  for (const auto& t : targets)
    if (t.kind == sim::updating::UpdateTarget::Kind::Vector)
      for (int r = 0; r < m_targets->rowCount(); ++r)
        if (auto* item = m_targets->item(r, 0);
            item && item->data(Qt::UserRole + 2).toString() ==
                      QStringLiteral("v:") + QString::fromStdString(t.probe))
          m_targets->setItem(r,
                             1,
                             cell(tr("%1 µm ∠%2° at %3 rpm")
                                    .arg(t.amplitudeM * 1e6, 0, 'f', 2)
                                    .arg(t.phaseDeg, 0, 'f', 0)
                                    .arg(t.speedRpm, 0, 'f', 0),
                                  true));
  m_targets->resizeColumnToContents(1);
}

void UpdatingPage::showUpdate()
{
  if (!m_update)
    return;
  const auto& r = *m_update;
  prepareTable(m_estimateTable,
               { tr("Parameter"),
                 tr("Initial"),
                 tr("Updated"),
                 tr("Change [%]"),
                 tr("Std dev"),
                 tr("Std dev [%]"),
                 tr("Identifiable") });
  m_estimateTable->setRowCount(static_cast<int>(r.parameters.size()));
  QStringList names;
  for (std::size_t i = 0; i < r.parameters.size(); ++i)
  {
    const auto& p = r.parameters[i];
    const int row = static_cast<int>(i);
    names << QString::fromStdString(p.path);
    m_estimateTable->setItem(row, 0, cell(QString::fromStdString(p.path)));
    m_estimateTable->setItem(row, 1, cell(num(p.initial, 5), true));
    m_estimateTable->setItem(row, 2, cell(num(p.value, 5), true));
    m_estimateTable->setItem(row, 3, cell(num((p.value / p.initial - 1.0) * 100.0, 3), true));
    m_estimateTable->setItem(row, 4, cell(num(p.standardDeviation, 3), true));
    m_estimateTable->setItem(
      row, 5, cell(num(p.standardDeviation / std::abs(p.value) * 100.0, 3), true));
    auto* id = cell(p.identifiable ? tr("yes") : tr("NO"));
    if (!p.identifiable)
      id->setBackground(QColor(255, 215, 215));
    m_estimateTable->setItem(row, 6, id);
  }
  m_estimateTable->resizeColumnsToContents();

  m_correlationTable->clear();
  const int n = static_cast<int>(r.correlation.rows());
  m_correlationTable->setRowCount(n);
  m_correlationTable->setColumnCount(n);
  QStringList shortNames;
  for (int i = 0; i < n; ++i)
    shortNames << QStringLiteral("p%1").arg(i + 1);
  m_correlationTable->setHorizontalHeaderLabels(shortNames);
  QStringList rowNames;
  for (int i = 0; i < n; ++i)
    rowNames << QStringLiteral("p%1 %2").arg(i + 1).arg(names.value(i));
  m_correlationTable->setVerticalHeaderLabels(rowNames);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n && j < r.correlation.cols(); ++j)
    {
      const double c = r.correlation(i, j);
      auto* item = cell(num(c, 3), true);
      if (std::isfinite(c))
      {
        const int shade = static_cast<int>(255 - 120 * std::min(1.0, std::abs(c)));
        item->setBackground(c >= 0 ? QColor(shade, shade, 255) : QColor(255, shade, shade));
      }
      m_correlationTable->setItem(i, j, item);
    }
  m_correlationTable->resizeColumnsToContents();

  prepareTable(m_residualTable, { tr("Residual"), tr("Before"), tr("After") });
  const int m = static_cast<int>(r.residualsBefore.size());
  m_residualTable->setRowCount(m + 1);
  for (int i = 0; i < m; ++i)
  {
    m_residualTable->setItem(
      i,
      0,
      cell(i < int(r.targetLabels.size()) ? QString::fromStdString(r.targetLabels[i]) : QString()));
    m_residualTable->setItem(i, 1, cell(num(r.residualsBefore(i), 3), true));
    m_residualTable->setItem(
      i, 2, cell(i < r.residualsAfter.size() ? num(r.residualsAfter(i), 3) : QString(), true));
  }
  m_residualTable->setItem(m, 0, cell(tr("cost |r|²")));
  m_residualTable->setItem(m, 1, cell(num(r.costBefore, 4), true));
  m_residualTable->setItem(m, 2, cell(num(r.costAfter, 4), true));
  m_residualTable->resizeColumnsToContents();

  QStringList lines;
  lines << tr("%1 after %2 iterations; cost %3 → %4.")
             .arg(r.converged ? tr("Converged") : tr("Not converged"))
             .arg(r.iterations)
             .arg(r.costBefore, 0, 'g', 4)
             .arg(r.costAfter, 0, 'g', 4);
  for (const auto& w : r.warnings)
    lines << tr("Warning: %1").arg(QString::fromStdString(w));
  m_warnings->setText(lines.join(QLatin1Char('\n')));
  m_warnings->setStyleSheet(r.warnings.empty() ? QString() : QStringLiteral("color: #8a4b00;"));
  m_apply->setEnabled(!m_running);
}

void UpdatingPage::apply()
{
  if (!m_update || m_running)
    return;
  if (!(m_context.document->rotor() == m_updateInput))
    return m_message->say(tr("The model changed after the update ran; run the update again "
                             "before applying it."),
                          true);
  QStringList names;
  for (const auto& p : m_update->parameters)
    names << QString::fromStdString(p.path);
  const auto issues = m_context.document->editRotor(
    m_update->updated, tr("Model updating: %1").arg(names.join(QStringLiteral(", "))));
  if (!issues.empty())
  {
    QStringList text;
    for (const auto& i : issues)
      text << QStringLiteral("%1: %2").arg(QString::fromStdString(i.jsonPath),
                                           QString::fromStdString(i.message));
    return m_message->say(
      tr("The updated model is not valid; nothing was changed:\n%1").arg(text.join('\n')), true);
  }
  m_message->say(tr("Applied to the model (Edit > Undo restores it)."), false);
  m_update.reset();
  m_apply->setEnabled(false);
}

} // namespace rotortwin::workbench
