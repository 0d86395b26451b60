#include "workbench/ImportPanel.h"

#include "workbench/LogLoader.h"
#include "workbench/LogReadJob.h"
#include "workbench/ProjectDocument.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace rotortwin::workbench
{

ImportPanel::ImportPanel(ProjectDocument* document, QWidget* parent)
  : QWidget(parent)
  , m_document(document)
  , m_path(new QLineEdit(this))
  , m_rate(new QDoubleSpinBox(this))
  , m_table(new QTableWidget(0, ColumnCount, this))
  , m_error(new QLabel(this))
  , m_summary(new QLabel(this))
  , m_import(new QPushButton(QIcon(QStringLiteral(":/icons/import.svg")), tr("&Import"), this))
  , m_cancel(new QPushButton(tr("Cancel"), this))
  , m_progress(new QProgressBar(this))
  , m_readJob(new LogReadJob(LogErrorPlace::ImportPanel, this))
{
  setObjectName(QStringLiteral("ImportPanel"));
  setAcceptDrops(true);
  auto* browse = new QPushButton(QIcon(QStringLiteral(":/icons/open.svg")), tr("Browse..."), this);
  m_path->setPlaceholderText(tr("Choose or drop a log file (.csv .mat .lvm .uff .wav)"));
  m_rate->setRange(0.0, 10e6);
  m_rate->setDecimals(1);
  m_rate->setSuffix(tr(" Hz"));
  m_rate->setSpecialValueText(tr("from file"));
  m_rate->setToolTip(tr("Sample rate for files that do not state one"));

  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(m_path, 1);
  fileRow->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("File:"), fileRow);
  form->addRow(tr("Sample rate:"), m_rate);

  m_table->setHorizontalHeaderLabels({ tr("Channel"),
                                       tr("File unit"),
                                       tr("Rate [Hz]"),
                                       tr("Samples"),
                                       tr("Role"),
                                       tr("Probe"),
                                       tr("Unit"),
                                       tr("Scale") });
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->verticalHeader()->hide();
  m_error->setWordWrap(true);
  m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
  m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_error->hide();
  m_summary->setWordWrap(true);
  m_import->setEnabled(false);
  m_progress->setRange(0, 1000);
  m_progress->setTextVisible(false);
  m_progress->hide();
  m_cancel->setToolTip(tr("Stop reading the file; nothing is imported"));
  m_cancel->hide();
  auto* progressRow = new QHBoxLayout;
  progressRow->addWidget(m_progress, 1);
  progressRow->addWidget(m_cancel);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(m_table, 1);
  layout->addWidget(m_summary);
  layout->addWidget(m_error);
  layout->addLayout(progressRow);
  layout->addWidget(m_import, 0, Qt::AlignRight);

  connect(browse, &QPushButton::clicked, this, &ImportPanel::browse);
  connect(m_path, &QLineEdit::returnPressed, this, [this] { startPreview(m_path->text()); });
  connect(m_rate,
          &QDoubleSpinBox::editingFinished,
          this,
          [this]
          {
            if (!m_path->text().isEmpty())
              startPreview(m_path->text());
          });
  connect(m_import, &QPushButton::clicked, this, &ImportPanel::importPreviewed);
  connect(m_cancel, &QPushButton::clicked, this, &ImportPanel::cancel);
  connect(m_readJob, &LogReadJob::progress, m_progress, &QProgressBar::setValue);
  connect(m_readJob, &LogReadJob::finished, this, &ImportPanel::readFinished);
  connect(m_document, &ProjectDocument::rotorChanged, this, &ImportPanel::refreshProbeChoices);
}

void ImportPanel::browse()
{
  const QString path = QFileDialog::getOpenFileName(
    this,
    tr("Choose a log"),
    QFileInfo(m_path->text()).absolutePath(),
    tr("Rig logs (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;All files (*)"));
  if (!path.isEmpty())
    startPreview(path);
}

void ImportPanel::startPreview(const QString& path)
{
  m_path->setText(path);
  m_raw.reset();
  m_rawPath.clear();
  m_table->setRowCount(0);
  m_summary->clear();
  showError({});
  m_readPath = path;
  const double rateHz = m_rate->value();
  m_readJob->start([path, rateHz](const io::ReadOptions& streaming)
                   { return std::make_shared<io::RigLog>(readRawLog(path, rateHz, streaming)); });
  updateBusy();
}

bool ImportPanel::preview(const QString& path)
{
  startPreview(path);
  m_readJob->waitInEventLoop();
  return m_raw && m_rawPath == path;
}

bool ImportPanel::isBusy() const
{
  return m_readJob->isRunning() || !m_importJobs.isEmpty();
}

void ImportPanel::cancel()
{
  m_readJob->cancel();
  for (LogReadJob* job : QList<LogReadJob*>(m_importJobs))
    job->cancel();
}

void ImportPanel::updateBusy()
{
  const bool busy = isBusy();
  if (!busy)
    m_progress->setValue(0);
  // A mapping reports no bytes: the bar runs as busy indicator while only imports are left.
  m_progress->setMaximum(m_readJob->isRunning() || !busy ? 1000 : 0);
  m_progress->setVisible(busy);
  m_cancel->setVisible(busy);
  m_import->setEnabled(!m_readJob->isRunning() && m_raw != nullptr);
}

void ImportPanel::readFinished(const LogReadOutcome& outcome)
{
  if (outcome.log)
    previewRead(outcome.log);
  else if (outcome.cancelled)
    showError(
      tr("Reading %1 was cancelled; nothing was imported.").arg(QFileInfo(m_readPath).fileName()));
  else
    showError(outcome.error);
  updateBusy();
}

void ImportPanel::importFinished(LogReadJob* job,
                                 const LogReference& reference,
                                 const LogReadOutcome& outcome)
{
  m_importJobs.removeAll(job);
  job->deleteLater();
  updateBusy();
  if (outcome.cancelled)
  {
    showError(tr("Import of %1 cancelled; nothing was imported.").arg(reference.name));
    return;
  }
  if (!outcome.error.isEmpty())
  {
    showError(outcome.error);
    return;
  }
  // The one GUI-thread step of an import: the mapped log joins the project.
  showError({});
  m_document->addLog(LoadedLog{ reference, outcome.log });
  Q_EMIT imported(reference.name);
}

void ImportPanel::previewRead(std::shared_ptr<const io::RigLog> raw)
{
  m_raw = std::move(raw);
  m_rawPath = m_readPath;
  showError({});
  fillTable();
  QStringList notes;
  if (m_raw->channels.empty())
    notes << tr("no time series");
  else
    notes << tr("%n channel(s)", nullptr, static_cast<int>(m_raw->channels.size()));
  if (!m_raw->spectra.empty())
    notes << tr(
      "%n spectrum/spectra (frequency data)", nullptr, static_cast<int>(m_raw->spectra.size()));
  for (const auto& w : m_raw->warnings)
    notes << QString::fromStdString(w);
  m_summary->setText(notes.join(QStringLiteral("; ")));
}

void ImportPanel::fillTable()
{
  const auto mapping = guessMapping(*m_raw, m_document->rotor());
  m_table->setRowCount(static_cast<int>(m_raw->channels.size()));
  for (int row = 0; row < m_table->rowCount(); ++row)
  {
    const auto& c = m_raw->channels[static_cast<std::size_t>(row)];
    auto readOnly = [](const QString& text)
    {
      auto* item = new QTableWidgetItem(text);
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      return item;
    };
    m_table->setItem(row, ColName, readOnly(QString::fromStdString(c.name)));
    m_table->setItem(row, ColFileUnit, readOnly(QString::fromStdString(c.unit)));
    m_table->setItem(row, ColRate, readOnly(QString::number(c.sampleRateHz, 'g', 8)));
    m_table->setItem(row, ColSamples, readOnly(QString::number(c.samples.size())));

    auto* role = new QComboBox(m_table);
    role->addItem(tr("unused"), QStringLiteral("unused"));
    role->addItem(tr("probe"), QStringLiteral("probe"));
    role->addItem(tr("keyphasor"), QStringLiteral("keyphasor"));
    role->setCurrentIndex(role->findData(roleToString(mapping[row].role)));
    m_table->setCellWidget(row, ColRole, role);

    auto* probe = new QComboBox(m_table);
    m_table->setCellWidget(row, ColProbe, probe);
    m_table->setItem(row, ColUnit, new QTableWidgetItem(mapping[row].unit));
    m_table->setItem(row, ColScale, new QTableWidgetItem(QStringLiteral("1")));
  }
  refreshProbeChoices();
  for (int row = 0; row < m_table->rowCount(); ++row)
    if (auto* probe = qobject_cast<QComboBox*>(m_table->cellWidget(row, ColProbe)))
    {
      const int i = probe->findText(mapping[row].probeName);
      if (i >= 0)
        probe->setCurrentIndex(i);
    }
}

void ImportPanel::refreshProbeChoices()
{
  for (int row = 0; row < m_table->rowCount(); ++row)
    if (auto* probe = qobject_cast<QComboBox*>(m_table->cellWidget(row, ColProbe)))
    {
      const QString current = probe->currentText();
      probe->clear();
      for (const auto& p : m_document->rotor().probes)
        probe->addItem(QString::fromStdString(p.name));
      const int i = probe->findText(current);
      if (i >= 0)
        probe->setCurrentIndex(i);
    }
}

LogReference ImportPanel::currentReference() const
{
  LogReference ref;
  ref.path = m_rawPath;
  ref.name = QFileInfo(m_rawPath).fileName();
  ref.sampleRateHz = m_rate->value();
  ref.simulated = ref.name.contains(QLatin1String("simulated"), Qt::CaseInsensitive);
  for (int row = 0; row < m_table->rowCount(); ++row)
  {
    ChannelMapping m;
    m.channelName = m_table->item(row, ColName)->text();
    const auto* role = qobject_cast<QComboBox*>(m_table->cellWidget(row, ColRole));
    m.role = roleFromString(role->currentData().toString()).value_or(ChannelMapping::Role::Unused);
    const auto* probe = qobject_cast<QComboBox*>(m_table->cellWidget(row, ColProbe));
    m.probeName = probe->currentText();
    m.unit = m_table->item(row, ColUnit)->text().trimmed();
    bool ok = false;
    m.scale = m_table->item(row, ColScale)->text().trimmed().toDouble(&ok);
    if (!ok)
      m.scale = std::nan("");
    ref.channels.append(m);
  }
  return ref;
}

bool ImportPanel::importPreviewed()
{
  if (!m_raw)
  {
    showError(tr("Choose a file first."));
    return false;
  }
  const LogReference ref = currentReference();
  const QStringList problems = mappingProblems(ref, m_document->rotor());
  if (!problems.isEmpty())
  {
    showError(problems.join(QLatin1Char('\n')));
    return false;
  }
  showError({});
  auto* job = new LogReadJob(LogErrorPlace::ImportPanel, this);
  m_importJobs.append(job);
  connect(job,
          &LogReadJob::finished,
          this,
          [this, job, ref](const LogReadOutcome& outcome) { importFinished(job, ref, outcome); });
  job->start([raw = m_raw, ref](const io::ReadOptions&) { return mapLog(*raw, ref).log; });
  updateBusy();
  return true;
}

QString ImportPanel::errorText() const
{
  return m_error->isVisible() ? m_error->text() : QString();
}

void ImportPanel::showError(const QString& text)
{
  m_error->setText(text);
  m_error->setVisible(!text.isEmpty());
}

void ImportPanel::dragEnterEvent(QDragEnterEvent* event)
{
  if (event->mimeData()->hasUrls())
    event->acceptProposedAction();
}

void ImportPanel::dropEvent(QDropEvent* event)
{
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile())
  {
    startPreview(urls.first().toLocalFile());
    event->acceptProposedAction();
  }
}

} // namespace rotortwin::workbench
