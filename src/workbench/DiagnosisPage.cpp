#include "workbench/DiagnosisPage.h"

#include "signal/Diagnosis.h"
#include "workbench/FaultsJobStrip.h"
#include "workbench/MeasurementSummary.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <memory>

namespace rotortwin::workbench
{

using namespace faults;

namespace
{

/// The diagnosis with the notes of its measurement.
struct DiagnosisJob
{
  FaultDiagnosisRun run;
  QStringList notes;
};

/// The page's run record of the twin's diagnosis result (sources in the user's language).
FaultDiagnosisRun diagnosisRunOf(const twin::TwinDiagnosisResult& r, const QString& logName)
{
  FaultDiagnosisRun run;
  run.logName = logName;
  run.speedRpm = r.speedRpm;
  run.speedSource = QObject::tr(r.speedSource.c_str());
  run.residuals = r.residuals;
  for (const auto& f : r.findings)
  {
    run.findings.push_back(f.finding);
    run.sources.push_back(QObject::tr(twin::toString(f.source)));
  }
  return run;
}

} // namespace

DiagnosisPage::DiagnosisPage(FaultsPageContext context, int page, QWidget* parent)
  : QWidget(parent)
  , m_context(context)
  , m_page(page)
  , m_message(new PageMessage(this))
  , m_threshold(new QDoubleSpinBox(this))
  , m_run(new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Diagnose"), this))
  , m_findingsTable(new QTableWidget(this))
  , m_monitorTable(new QTableWidget(this))
  , m_subject(new QLabel(this))
  // Rolling-element bearing defects (envelope analysis, signal::diagnoseBearing): the geometry
  // is the user's (a bearing table, e.g. SKF 6205: 9 balls, 0.3126 in on 1.537 in pitch); no
  // field has a default, nothing is assumed.
  , m_bearingGroup(new QGroupBox(tr("Bearing defects (envelope analysis)"), this))
  , m_bearingElements(new QSpinBox(m_bearingGroup))
  , m_bearingElementDiameter(new QDoubleSpinBox(m_bearingGroup))
  , m_bearingPitchDiameter(new QDoubleSpinBox(m_bearingGroup))
  , m_bearingContactAngle(new QDoubleSpinBox(m_bearingGroup))
  , m_speed(new QDoubleSpinBox(this))
  , m_channel(new QComboBox(this))
{
  setObjectName(QStringLiteral("diagnosisPage"));
  m_threshold->setObjectName(QStringLiteral("diagnosisThreshold"));
  m_run->setObjectName(QStringLiteral("runDiagnosis"));
  m_findingsTable->setObjectName(QStringLiteral("findingsTable"));
  m_monitorTable->setObjectName(QStringLiteral("monitorTable"));
  m_subject->setObjectName(QStringLiteral("diagnosisSubject"));
  m_bearingGroup->setObjectName(QStringLiteral("diagnosisBearing"));
  m_bearingElements->setObjectName(QStringLiteral("bearingElements"));
  m_bearingElementDiameter->setObjectName(QStringLiteral("bearingElementDiameter"));
  m_bearingPitchDiameter->setObjectName(QStringLiteral("bearingPitchDiameter"));
  m_bearingContactAngle->setObjectName(QStringLiteral("bearingContactAngle"));
  m_speed->setObjectName(QStringLiteral("diagnosisSpeed"));
  m_channel->setObjectName(QStringLiteral("diagnosisChannel"));

  m_threshold->setRange(1.0, 1000.0);
  m_threshold->setDecimals(0);
  m_threshold->setValue(25.0);
  m_threshold->setSuffix(tr(" % of the twin (at least 2 µm)"));
  m_findingsTable->verticalHeader()->hide();
  m_findingsTable->setWordWrap(true);
  m_monitorTable->verticalHeader()->hide();
  m_subject->setWordWrap(true);

  m_bearingGroup->setCheckable(true);
  m_bearingGroup->setChecked(false);
  m_bearingGroup->setToolTip(tr("Checked: the spectral rules also look for outer-race, "
                                "inner-race, ball and cage defect lines of this bearing"));
  m_bearingElements->setRange(0, 200);
  m_bearingElements->setValue(0);
  for (QDoubleSpinBox* s : { m_bearingElementDiameter, m_bearingPitchDiameter })
  {
    s->setRange(0.0, 1e4);
    s->setDecimals(4);
    s->setValue(0.0);
    s->setToolTip(tr("Any length unit, the same for the element and the pitch diameter"));
  }
  m_bearingContactAngle->setRange(0.0, 89.9);
  m_bearingContactAngle->setDecimals(1);
  m_bearingContactAngle->setSuffix(QStringLiteral(" °"));
  auto* geometry = new QFormLayout(m_bearingGroup);
  geometry->addRow(tr("Rolling elements:"), m_bearingElements);
  geometry->addRow(tr("Element diameter:"), m_bearingElementDiameter);
  geometry->addRow(tr("Pitch diameter:"), m_bearingPitchDiameter);
  geometry->addRow(tr("Contact angle:"), m_bearingContactAngle);

  m_speed->setRange(0.0, 1e6);
  m_speed->setDecimals(1);
  m_speed->setSuffix(tr(" rpm"));
  m_speed->setSpecialValueText(tr("from the keyphasor or the file"));
  m_speed->setToolTip(
    tr("Shaft speed for the spectral and bearing rules of a log without a keyphasor"));
  m_channel->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_channel->setMinimumContentsLength(12);
  auto* inputs = new QFormLayout;
  inputs->addRow(tr("Residual threshold:"), m_threshold);
  inputs->addRow(tr("Shaft speed:"), m_speed);
  inputs->addRow(tr("Spectral rules on:"), m_channel);
  auto* row = new QHBoxLayout;
  row->addLayout(inputs, 1);
  row->addWidget(m_bearingGroup, 1);
  row->addWidget(m_run, 0, Qt::AlignBottom);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(m_findingsTable);
  splitter->addWidget(m_monitorTable);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(m_message);
  layout->addWidget(m_subject);
  layout->addWidget(new QLabel(tr("Findings (residual monitor and spectral rules):"), this));
  layout->addWidget(splitter, 1);
  connect(m_run, &QPushButton::clicked, this, &DiagnosisPage::run);
}

void DiagnosisPage::setRunning(bool running)
{
  m_run->setEnabled(!running);
}

void DiagnosisPage::logChanged()
{
  clearDiagnosis();
  refreshChannels();
}

void DiagnosisPage::refreshChannels()
{
  const QString current = m_channel->currentData().toString();
  m_channel->clear();
  m_channel->addItem(tr("every channel"), QString());
  if (const LoadedLog* log = m_context.document->findLog(m_context.logName()); log && log->log)
    for (std::size_t c = 0; c < log->log->channels.size(); ++c)
      if (!log->log->keyphasorChannel || *log->log->keyphasorChannel != c)
      {
        const QString name = QString::fromStdString(log->log->channels[c].name);
        m_channel->addItem(name, name);
      }
  const int i = m_channel->findData(current);
  m_channel->setCurrentIndex(i >= 0 ? i : 0);
}

std::optional<twin::TwinDiagnosisOptions> DiagnosisPage::optionsFromWidgets()
{
  twin::TwinDiagnosisOptions options;
  options.relativeThresholdPercent = m_threshold->value();
  options.channel = m_channel->currentData().toString().toStdString();
  options.vectors.speedRpm = m_speed->value();
  if (m_bearingGroup->isChecked())
  {
    const signal::BearingGeometry g{ m_bearingElements->value(),
                                     m_bearingElementDiameter->value(),
                                     m_bearingPitchDiameter->value(),
                                     m_bearingContactAngle->value() };
    try
    {
      signal::defectOrders(g);
    }
    catch (const std::exception& e)
    {
      m_message->say(tr("Bearing defects: %1 (enter the geometry from the bearing's "
                        "table, or uncheck the group).")
                       .arg(QString::fromStdString(e.what())),
                     true);
      return std::nullopt;
    }
    options.bearingElements = g.rollingElements;
    options.bearingElementDiameter = g.elementDiameter;
    options.bearingPitchDiameter = g.pitchDiameter;
    options.bearingContactAngleDeg = g.contactAngleDeg;
  }
  return options;
}

void DiagnosisPage::run()
{
  if (m_context.jobs->isRunning())
    return;
  // Whatever was shown belonged to the run before: an error from here on must not sit beside
  // another log's findings.
  clearDiagnosis();
  m_message->say(QString(), false);
  const QString logName = m_context.logName();
  const std::optional<twin::TwinDiagnosisOptions> options = optionsFromWidgets();
  if (!options)
    return;
  if (m_context.document->rotor().probes.empty() && !m_bearingGroup->isChecked())
    return m_message->say(missingForMeasured(*m_context.document, logName), true);
  const LoadedLog* found = m_context.document->findLog(logName);
  if (!found || !found->log)
    return m_message->say(missingForMeasured(*m_context.document, logName), true);
  const LoadedLog log = *found;
  const auto rotor = std::make_shared<const model::Rotor>(m_context.document->rotor());
  const twin::TwinDiagnosisInput input = twinDiagnosisInputOf(log, *rotor);
  try
  {
    // What needs no computing is refused at once, in place.
    twin::checkDiagnosisInput(input, *options);
  }
  catch (const std::exception& e)
  {
    return m_message->say(QString::fromStdString(e.what()), true);
  }
  m_context.jobs->start<DiagnosisJob>(
    m_page,
    { tr("diagnosis"), {}, {} },
    // The log and the rotor are captured to keep what `input` points to alive.
    [log, rotor, input, options = *options, logName](const JobContext& ctx)
    {
      twin::JobControl control;
      control.progress = [&ctx](double f) { ctx.setProgress(f); };
      control.check = [&ctx] { ctx.throwIfCancelled(); };
      const twin::TwinDiagnosisResult r = twin::diagnoseAgainstTwin(input, options, control);
      DiagnosisJob job;
      job.run = diagnosisRunOf(r, logName);
      for (const auto& n : r.notes)
        job.notes << QString::fromStdString(n);
      return job;
    },
    [this](DiagnosisJob job)
    {
      // A result for a log that is no longer the chosen one is not shown under the new name.
      if (job.run.logName != m_context.logName())
        return m_message->say(tr("The diagnosis of '%1' finished after the log was changed to "
                                 "'%2'; it is not shown. Diagnose again.")
                                .arg(job.run.logName, m_context.logName()),
                              false);
      m_diagnosis = std::move(job.run);
      m_message->say(job.notes.join(QLatin1Char('\n')), false);
      showDiagnosis();
    },
    [this](const QString& error) { m_message->say(error, true); });
}

void DiagnosisPage::clearDiagnosis()
{
  m_diagnosis.reset();
  for (QTableWidget* t : { m_findingsTable, m_monitorTable })
  {
    t->clear();
    t->setRowCount(0);
    t->setColumnCount(0);
  }
  m_subject->clear();
  m_subject->hide();
  if (m_context.jobs->runningPage() != m_page)
    m_message->say(QString(), false);
}

QString DiagnosisPage::subject() const
{
  return m_subject->text();
}

void DiagnosisPage::showDiagnosis()
{
  if (!m_diagnosis)
    return;
  const FaultDiagnosisRun& run = *m_diagnosis;
  m_subject->setText(tr("Diagnosis of '%1' at %2 rpm (speed: %3):")
                       .arg(run.logName)
                       .arg(run.speedRpm, 0, 'f', 1)
                       .arg(run.speedSource));
  m_subject->show();
  prepareTable(m_findingsTable,
               { tr("Finding"),
                 tr("Confidence"),
                 tr("Channel"),
                 tr("Frequency [Hz]"),
                 tr("Source"),
                 tr("Evidence") });
  m_findingsTable->setRowCount(static_cast<int>(run.findings.size()));
  for (std::size_t i = 0; i < run.findings.size(); ++i)
  {
    const auto& f = run.findings[i];
    const int row = static_cast<int>(i);
    m_findingsTable->setItem(row, 0, cell(QString::fromStdString(f.kind)));
    m_findingsTable->setItem(row, 1, cell(QString::number(f.confidence, 'f', 2), true));
    m_findingsTable->setItem(row, 2, cell(QString::fromStdString(f.channel)));
    m_findingsTable->setItem(
      row,
      3,
      cell(f.frequencyHz ? QString::number(*f.frequencyHz, 'f', 2) : QStringLiteral("-"), true));
    m_findingsTable->setItem(row, 4, cell(i < run.sources.size() ? run.sources[i] : QString()));
    auto* evidence = cell(QString::fromStdString(f.evidence));
    evidence->setToolTip(evidence->text());
    m_findingsTable->setItem(row, 5, evidence);
  }
  m_findingsTable->resizeColumnsToContents();
  m_findingsTable->horizontalHeader()->setStretchLastSection(true);
  if (run.findings.empty())
    m_message->say(
      tr("No finding at %1 rpm: the log agrees with the twin within the thresholds "
         "and no spectral rule fired.")
          .arg(run.speedRpm, 0, 'f', 0) +
        (m_message->text().isEmpty() ? QString() : QStringLiteral("\n") + m_message->text()),
      false);

  prepareTable(m_monitorTable,
               { tr("Probe"),
                 tr("Order"),
                 tr("Measured [µm]"),
                 tr("Twin [µm]"),
                 tr("Residual [µm]"),
                 tr("Threshold [µm]"),
                 tr("Exceeded") });
  m_monitorTable->setRowCount(static_cast<int>(run.residuals.size()));
  for (std::size_t i = 0; i < run.residuals.size(); ++i)
  {
    const auto& r = run.residuals[i];
    const int row = static_cast<int>(i);
    m_monitorTable->setItem(row, 0, cell(QString::fromStdString(r.probe)));
    m_monitorTable->setItem(row, 1, cell(QStringLiteral("%1x").arg(r.order)));
    m_monitorTable->setItem(row, 2, cell(um(r.measuredM), true));
    m_monitorTable->setItem(row, 3, cell(um(r.twinM), true));
    m_monitorTable->setItem(row, 4, cell(um(r.residualM), true));
    m_monitorTable->setItem(row, 5, cell(um(r.thresholdM), true));
    auto* e = cell(r.exceeded ? tr("yes") : tr("no"));
    if (r.exceeded)
      e->setBackground(QColor(255, 215, 215));
    m_monitorTable->setItem(row, 6, e);
  }
  m_monitorTable->resizeColumnsToContents();
}

} // namespace rotortwin::workbench
