#include "workbench/SimulationPanel.h"

#include "workbench/RunNaming.h"

#include "workbench/ProjectDocument.h"
#include "workbench/WorkerPool.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMetaObject>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace rotortwin::workbench
{

SimulationPanel::SimulationPanel(ProjectDocument* document, QWidget* parent)
  : QWidget(parent)
  , m_document(document)
  , m_analysis(new QComboBox(this))
  , m_from(new QDoubleSpinBox(this))
  , m_to(new QDoubleSpinBox(this))
  , m_count(new QSpinBox(this))
  , m_operating(new QDoubleSpinBox(this))
  , m_modes(new QSpinBox(this))
  , m_profile(new QComboBox(this))
  , m_refSpeed(new QDoubleSpinBox(this))
  , m_rampFrom(new QDoubleSpinBox(this))
  , m_rampTo(new QDoubleSpinBox(this))
  , m_rampTime(new QDoubleSpinBox(this))
  , m_kp(new QDoubleSpinBox(this))
  , m_ki(new QDoubleSpinBox(this))
  , m_duration(new QDoubleSpinBox(this))
  , m_rate(new QDoubleSpinBox(this))
  , m_gravity(new QCheckBox(tr("Rotor weight as a load"), this))
  , m_crack(new QCheckBox(tr("Breathing crack"), this))
  , m_crackAt(new QDoubleSpinBox(this))
  , m_crackDepth(new QDoubleSpinBox(this))
  , m_run(new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Run"), this))
  , m_cancel(new QPushButton(QIcon(QStringLiteral(":/icons/cancel.svg")), tr("Cancel"), this))
  , m_openRun(new QPushButton(tr("Open run..."), this))
  , m_exportRun(new QPushButton(tr("Export run..."), this))
  , m_progress(new QProgressBar(this))
  , m_status(new QLabel(this))
  , m_runs(new QListWidget(this))
{
  setObjectName(QStringLiteral("SimulationPanel"));
  m_analysis->setObjectName(QStringLiteral("simAnalysis"));
  m_run->setObjectName(QStringLiteral("simRun"));
  m_cancel->setObjectName(QStringLiteral("simCancel"));
  for (const auto& k : analysisKinds())
    m_analysis->addItem(k.name, k.id);
  // The longest analysis name must not set the dock's minimum width.
  m_analysis->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_analysis->setMinimumContentsLength(14);
  for (auto* s : { m_from, m_to, m_operating })
  {
    s->setRange(0.0, 100000.0);
    s->setDecimals(0);
    s->setSuffix(tr(" rpm"));
    s->setSingleStep(100.0);
  }
  m_from->setValue(0.0);
  m_to->setValue(6000.0);
  m_operating->setValue(1200.0);
  m_count->setRange(2, 5000);
  m_count->setValue(121);
  m_modes->setRange(1, 50);
  m_modes->setValue(8);
  const AnalysisParameters defaults;
  m_profile->setObjectName(QStringLiteral("simProfile"));
  m_profile->addItem(tr("Constant speed"), static_cast<int>(ReferenceProfile::Constant));
  m_profile->addItem(tr("Ramp"), static_cast<int>(ReferenceProfile::Ramp));
  m_profile->setCurrentIndex(defaults.profile == ReferenceProfile::Ramp ? 1 : 0);
  const struct
  {
    QDoubleSpinBox* box;
    const char* name;
    double min, max, value, step;
    int decimals;
    QString suffix;
  } spins[] = {
    { m_refSpeed, "simReferenceSpeed", 0, 1e5, defaults.constantSpeedRpm, 100, 0, tr(" rpm") },
    { m_rampFrom, "simRampFrom", 0, 1e5, defaults.rampFromRpm, 100, 0, tr(" rpm") },
    { m_rampTo, "simRampTo", 0, 1e5, defaults.rampToRpm, 100, 0, tr(" rpm") },
    { m_rampTime, "simRampTime", 0, 3600, defaults.rampDurationS, 0.5, 2, tr(" s") },
    // Gains and times accept any number so that a wrong one gets a message naming it.
    { m_kp, "simKp", -1e6, 1e6, defaults.kpNmsPerRad, 0.01, 4, tr(" N m s/rad") },
    { m_ki, "simKi", -1e6, 1e6, defaults.kiNmPerRad, 0.1, 4, tr(" N m/rad") },
    { m_duration, "simDuration", -1e4, 1e4, defaults.durationS, 0.5, 2, tr(" s") },
    { m_rate, "simRate", -1e7, 1e7, defaults.sampleRateHz, 256, 0, tr(" Hz") },
    { m_crackAt, "simCrackAt", -1e3, 1e3, defaults.crackPositionM, 0.01, 4, tr(" m") },
    { m_crackDepth, "simCrackDepth", -10, 10, defaults.crackDepthRatio, 0.05, 3, QString() },
  };
  for (const auto& sp : spins)
  {
    sp.box->setObjectName(QLatin1String(sp.name));
    sp.box->setDecimals(sp.decimals);
    sp.box->setRange(sp.min, sp.max);
    sp.box->setValue(sp.value);
    sp.box->setSingleStep(sp.step);
    sp.box->setSuffix(sp.suffix);
  }
  m_kp->setToolTip(tr("Proportional gain of the motor speed controller; Kp = Ki = 0 designs "
                      "both from the drive inertia for a 2 Hz closed loop"));
  m_ki->setToolTip(m_kp->toolTip());
  m_gravity->setObjectName(QStringLiteral("simGravity"));
  m_gravity->setToolTip(tr("Adds the weight -g M (g = 9.80665 m/s^2, along -y) as a constant "
                           "load: the shaft sags and the probes read the static deflection"));
  m_crack->setObjectName(QStringLiteral("simCrack"));
  m_crack->setToolTip(tr("A transverse crack that opens and closes with the shaft's bending "
                         "(hinge model): the whole model is integrated by Newmark"));
  m_crackDepth->setToolTip(tr("Crack depth over shaft diameter, a/D (0 < a/D < 1)"));
  m_cancel->setEnabled(false);
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_status->setWordWrap(true);
  m_runs->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  m_runs->setToolTip(tr("Double-click to rename; checked runs are drawn in the views"));
  auto* remove = new QPushButton(tr("Remove run"), this);

  auto* form = new QFormLayout;
  m_form = form;
  // The analysis names are the longest texts of the panel ("Ubalanserespons over turtall"): the
  // drop-down gets the panel's whole width, below its label, so that no name is cut at 1280 px.
  form->addRow(new QLabel(tr("Analysis:"), this));
  form->addRow(m_analysis);
  form->addRow(tr("Speed from:"), m_from);
  form->addRow(tr("Speed to:"), m_to);
  form->addRow(tr("Speed steps:"), m_count);
  form->addRow(tr("Operating speed:"), m_operating);
  form->addRow(tr("Modes:"), m_modes);
  form->addRow(tr("Reference:"), m_profile);
  form->addRow(tr("Reference speed:"), m_refSpeed);
  form->addRow(tr("Ramp from:"), m_rampFrom);
  form->addRow(tr("Ramp to:"), m_rampTo);
  form->addRow(tr("Ramp time:"), m_rampTime);
  form->addRow(tr("Kp:"), m_kp);
  form->addRow(tr("Ki:"), m_ki);
  form->addRow(tr("Duration:"), m_duration);
  form->addRow(tr("Sample rate:"), m_rate);
  form->addRow(m_gravity);
  form->addRow(m_crack);
  form->addRow(tr("Crack at:"), m_crackAt);
  form->addRow(tr("Crack depth a/D:"), m_crackDepth);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_run);
  buttons->addWidget(m_cancel);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(m_progress);
  layout->addWidget(m_status);
  layout->addWidget(new QLabel(tr("Runs:"), this));
  layout->addWidget(m_runs, 1);
  auto* runButtons = new QHBoxLayout;
  runButtons->addWidget(m_openRun);
  runButtons->addWidget(m_exportRun);
  runButtons->addStretch(1);
  layout->addLayout(runButtons);
  layout->addWidget(remove, 0, Qt::AlignRight);
  m_openRun->setObjectName(QStringLiteral("simOpenRun"));
  m_exportRun->setObjectName(QStringLiteral("simExportRun"));
  m_openRun->setToolTip(tr("Add a run from a run document: the JSON answer of rotortwin-cli "
                           "modal, campbell, critical-speeds, unbalance or simulate, "
                           "or a run exported here"));
  m_exportRun->setToolTip(tr("Save the selected run as a run document, which rotortwin-cli and "
                             "other projects read"));

  connect(m_analysis, &QComboBox::currentIndexChanged, this, &SimulationPanel::updateRows);
  connect(m_profile, &QComboBox::currentIndexChanged, this, &SimulationPanel::updateRows);
  connect(m_crack, &QCheckBox::toggled, this, &SimulationPanel::updateRows);
  updateRows();
  connect(m_run, &QPushButton::clicked, this, &SimulationPanel::run);
  connect(m_cancel, &QPushButton::clicked, this, &SimulationPanel::cancel);
  connect(&m_job, &JobRunner::progress, m_progress, &QProgressBar::setValue);
  connect(&m_job,
          &JobRunner::cancelled,
          this,
          [this]
          {
            jobEnded();
            m_progress->setValue(0);
            m_status->setText(tr("Cancelled; nothing was added."));
          });
  connect(m_document, &ProjectDocument::runsChanged, this, &SimulationPanel::refreshRuns);
  connect(m_runs,
          &QListWidget::itemChanged,
          this,
          [this](QListWidgetItem* item)
          {
            if (m_refreshing)
              return;
            const int row = m_runs->row(item);
            if (row >= 0 && row < m_document->project().runs.size() &&
                item->text() != m_document->project().runs[row].name)
              m_document->renameRun(row, item->text());
            Q_EMIT checkedRunsChanged();
          });
  connect(
    remove, &QPushButton::clicked, this, [this] { m_document->removeRun(m_runs->currentRow()); });
  connect(m_openRun,
          &QPushButton::clicked,
          this,
          [this]
          {
            const QString path = QFileDialog::getOpenFileName(
              this, tr("Open a run"), QString(), tr("Run documents (*.json);;All files (*)"));
            if (!path.isEmpty())
              openRunFile(path);
          });
  connect(m_exportRun,
          &QPushButton::clicked,
          this,
          [this]
          {
            const int row = m_runs->currentRow();
            if (row < 0 || row >= m_document->project().runs.size())
            {
              m_status->setText(tr("Select the run to export in the list."));
              return;
            }
            const QString path = QFileDialog::getSaveFileName(
              this, tr("Export run"), QString(), tr("Run documents (*.json)"));
            if (!path.isEmpty())
              exportRun(row, path);
          });
  refreshRuns();
}

SimulationPanel::~SimulationPanel() = default; // m_job cancels a run still going

AnalysisParameters SimulationPanel::parameters() const
{
  AnalysisParameters p;
  p.speedFromRpm = m_from->value();
  p.speedToRpm = m_to->value();
  p.speedCount = m_count->value();
  p.operatingSpeedRpm = m_operating->value();
  p.modeCount = m_modes->value();
  p.profile = static_cast<ReferenceProfile>(m_profile->currentData().toInt());
  p.constantSpeedRpm = m_refSpeed->value();
  p.rampFromRpm = m_rampFrom->value();
  p.rampToRpm = m_rampTo->value();
  p.rampDurationS = m_rampTime->value();
  p.kpNmsPerRad = m_kp->value();
  p.kiNmPerRad = m_ki->value();
  p.durationS = m_duration->value();
  p.sampleRateHz = m_rate->value();
  p.gravity = m_gravity->isChecked();
  p.crack = m_crack->isChecked();
  p.crackPositionM = m_crackAt->value();
  p.crackDepthRatio = m_crackDepth->value();
  return p;
}

void SimulationPanel::updateRows()
{
  const QString id = m_analysis->currentData().toString();
  const bool control = id == QLatin1String("speed-control");
  const bool timeResponse = id == QLatin1String("time-response");
  const bool crack = timeResponse && m_crack->isChecked();
  const bool ramp =
    static_cast<ReferenceProfile>(m_profile->currentData().toInt()) == ReferenceProfile::Ramp;
  const bool sweep = !control && !timeResponse && id != QLatin1String("modes");
  m_form->setRowVisible(m_from, sweep);
  m_form->setRowVisible(m_to, sweep);
  m_form->setRowVisible(m_count, sweep && id != QLatin1String("critical-speeds"));
  m_form->setRowVisible(
    m_operating, id == QLatin1String("unbalance") || id == QLatin1String("modes") || timeResponse);
  // A crack run integrates the full system: no modal basis to choose.
  m_form->setRowVisible(m_modes, !control && id != QLatin1String("unbalance") && !crack);
  m_form->setRowVisible(m_profile, control);
  m_form->setRowVisible(m_refSpeed, control && !ramp);
  for (QWidget* w : { static_cast<QWidget*>(m_rampFrom),
                      static_cast<QWidget*>(m_rampTo),
                      static_cast<QWidget*>(m_rampTime) })
    m_form->setRowVisible(w, control && ramp);
  for (QWidget* w : { static_cast<QWidget*>(m_kp), static_cast<QWidget*>(m_ki) })
    m_form->setRowVisible(w, control);
  for (QWidget* w : { static_cast<QWidget*>(m_duration), static_cast<QWidget*>(m_rate) })
    m_form->setRowVisible(w, control || timeResponse);
  m_form->setRowVisible(m_gravity, timeResponse);
  m_form->setRowVisible(m_crack, timeResponse);
  m_form->setRowVisible(m_crackAt, crack);
  m_form->setRowVisible(m_crackDepth, crack);
}

void SimulationPanel::run()
{
  if (m_job.isRunning())
    return;
  const AnalysisKind* kind = findAnalysis(m_analysis->currentData().toString());
  if (!kind)
    return;
  const AnalysisParameters p = parameters();
  if (kind->id == QLatin1String("speed-control"))
  {
    const QString problem = speedControlProblem(p, m_document->rotor());
    if (!problem.isEmpty())
    {
      m_status->setText(problem);
      return;
    }
  }
  else if (kind->id == QLatin1String("time-response"))
  {
    const QString problem = timeResponseProblem(p, m_document->rotor());
    if (!problem.isEmpty())
    {
      m_status->setText(problem);
      return;
    }
  }
  else if (p.speedToRpm <= p.speedFromRpm)
  {
    m_status->setText(tr("Speed to must be above speed from."));
    return;
  }
  m_runningKind = kind->id;
  m_runningParameters = p;
  m_runningInputs = runInputs(m_document->rotor(), parametersToJson(p));
  m_error.clear();
  m_progress->setValue(0);
  m_status->setText(tr("Running %1 ...").arg(kind->name));
  m_run->setEnabled(false);
  m_cancel->setEnabled(true);
  m_job.start<twin::RunResult>(
    [run = kind->run, rotor = m_document->rotor(), p](const JobContext& job)
    {
      AnalysisContext ctx;
      ctx.cancel = job.cancelFlag();
      ctx.progress = [&job](double f) { job.setProgress(f); };
      try
      {
        return run(rotor, p, ctx);
      }
      catch (const AnalysisCancelled&)
      {
        throw JobCancelled();
      }
    },
    [this](twin::RunResult result) { finished(std::move(result)); },
    [this](const QString& error)
    {
      jobEnded();
      m_progress->setValue(0);
      m_status->setText(tr("Failed: %1").arg(error));
    });
  Q_EMIT runningChanged(true);
}

void SimulationPanel::cancel()
{
  // Reported at once (cancelled()); the worker stops at its next check and adds nothing.
  m_job.cancel();
}

void SimulationPanel::jobEnded()
{
  m_run->setEnabled(true);
  m_cancel->setEnabled(false);
  Q_EMIT runningChanged(false);
}

void SimulationPanel::finished(twin::RunResult result)
{
  jobEnded();
  m_progress->setValue(1000);
  const double computeMs = std::visit([](const auto& r) { return r.computeMs; }, result);
  RunRecord record = runRecordOf(std::move(result));
  Q_ASSERT(record.analysis == m_runningKind);
  record.parameters = parametersToJson(m_runningParameters);
  record.parameters[QLatin1String(kRunInputsKey)] = m_runningInputs;
  const QDateTime now = QDateTime::currentDateTime();
  record.createdUtc = now.toUTC().toString(Qt::ISODate);
  // Told apart from the other runs of its kind by number, what differs and the time.
  record.name = distinctRunName(m_document->project().runs, m_runningKind, m_runningInputs, now);
  m_document->addRun(record);
  m_status->setText(tr("Done in %1 ms.").arg(computeMs, 0, 'f', 0));
  Q_EMIT runFinished(m_document->project().runs.size() - 1);
}

bool SimulationPanel::openRunFile(const QString& path)
{
  const QString name = QFileInfo(path).completeBaseName();
  const auto outcome = runWithProgressDialog<RunRecord>(
    this,
    tr("Reading %1 ...").arg(QFileInfo(path).fileName()),
    [path, name](const JobContext&) { return readRunDocumentFile(path, name); });
  if (!outcome.value)
  {
    if (!outcome.cancelled)
      m_status->setText(tr("Run not opened: %1").arg(outcome.error));
    return false;
  }
  m_document->addRun(*outcome.value);
  m_status->setText(tr("Opened %1 as a run.").arg(QFileInfo(path).fileName()));
  Q_EMIT runFinished(m_document->project().runs.size() - 1);
  return true;
}

bool SimulationPanel::exportRun(int index, const QString& path)
{
  if (index < 0 || index >= m_document->project().runs.size())
    return false;
  const RunRecord run = m_document->project().runs[index]; // shares the result
  const auto outcome = runWithProgressDialog<bool>(
    this,
    tr("Writing %1 ...").arg(QFileInfo(path).fileName()),
    [run, path](const JobContext& job)
    {
      const QByteArray bytes = runDocumentJson(run);
      job.throwIfCancelled();
      QSaveFile file(path);
      if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        throw std::runtime_error(
          (path + QStringLiteral(": cannot write: ") + file.errorString()).toStdString());
      return true;
    });
  if (!outcome.value)
  {
    if (!outcome.cancelled)
      m_status->setText(tr("Run not exported: %1").arg(outcome.error));
    return false;
  }
  m_status->setText(tr("Exported %1 to %2.").arg(run.name, QFileInfo(path).fileName()));
  return true;
}

void SimulationPanel::refreshRuns()
{
  m_refreshing = true;
  QVector<bool> checked;
  for (int i = 0; i < m_runs->count(); ++i)
    checked.append(m_runs->item(i)->checkState() == Qt::Checked);
  m_runs->clear();
  const auto& runs = m_document->project().runs;
  for (int i = 0; i < runs.size(); ++i)
  {
    auto* item = new QListWidgetItem(runs[i].name, m_runs);
    item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
    // New runs are shown; the others keep their state.
    item->setCheckState(i < checked.size() && !checked[i] ? Qt::Unchecked : Qt::Checked);
    item->setToolTip(runs[i].createdUtc);
  }
  m_refreshing = false;
  Q_EMIT checkedRunsChanged();
}

QVector<int> SimulationPanel::checkedRuns() const
{
  QVector<int> out;
  for (int i = 0; i < m_runs->count(); ++i)
    if (m_runs->item(i)->checkState() == Qt::Checked)
      out.append(i);
  return out;
}

QString SimulationPanel::statusText() const
{
  return m_status->text();
}

} // namespace rotortwin::workbench
