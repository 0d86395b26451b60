#include "workbench/FaultsJobStrip.h"

#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace rotortwin::workbench
{

FaultsJobStrip::FaultsJobStrip(QWidget* parent)
  : QWidget(parent)
  , m_progress(new QProgressBar(this))
  , m_cancel(new QPushButton(QIcon(QStringLiteral(":/icons/cancel.svg")), tr("Cancel"), this))
  , m_status(new QLabel(this))
{
  m_progress->setObjectName(QStringLiteral("faultsProgress"));
  m_cancel->setObjectName(QStringLiteral("faultsCancel"));
  m_status->setObjectName(QStringLiteral("faultsStatus"));
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_cancel->setEnabled(false);
  m_status->setWordWrap(true);

  auto* bar = new QHBoxLayout;
  bar->addWidget(m_progress, 1);
  bar->addWidget(m_cancel);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(bar);
  layout->addWidget(m_status);

  connect(m_cancel, &QPushButton::clicked, this, &FaultsJobStrip::cancel);
  connect(&m_runner,
          &JobRunner::progress,
          this,
          [this](int perMille)
          {
            if (m_cancelling)
              return;
            m_progress->setValue(perMille);
            Q_EMIT progress(perMille);
          });
  connect(&m_runner, &JobRunner::workerEnded, this, &FaultsJobStrip::workerReturned);
}

QString FaultsJobStrip::statusText() const
{
  return m_status->text();
}

void FaultsJobStrip::begin(int page, JobTexts texts)
{
  m_page = page;
  m_texts = std::move(texts);
  m_cancelling = false;
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_progress->setFormat(QStringLiteral("%p%"));
  m_status->setText(tr("Running %1 ...").arg(m_texts.what));
  m_cancel->setEnabled(true);
  Q_EMIT runningChanged(true);
}

void FaultsJobStrip::succeeded(double elapsedMs, double cpuMs)
{
  m_progress->setFormat(QStringLiteral("%p%"));
  m_progress->setValue(1000);
  m_status->setText(tr("Done: %1 in %2 ms (CPU %3 ms).")
                      .arg(m_texts.what)
                      .arg(elapsedMs, 0, 'f', 0)
                      .arg(cpuMs, 0, 'f', 0));
}

void FaultsJobStrip::showFailed()
{
  m_progress->setFormat(QStringLiteral("%p%"));
  m_progress->setValue(0);
  m_status->setText(tr("Failed: %1 (the message is shown on its page).").arg(m_texts.what));
}

void FaultsJobStrip::end()
{
  const int page = m_page;
  m_page = -1;
  m_cancelling = false;
  m_cancel->setEnabled(false);
  Q_EMIT runningChanged(false);
  Q_EMIT finished(page);
}

void FaultsJobStrip::report(int perMille, const QString& barText, const QString& status)
{
  if (!m_runner.isRunning() || m_cancelling)
    return;
  m_progress->setValue(perMille);
  m_progress->setFormat(barText);
  m_status->setText(status);
}

void FaultsJobStrip::cancel()
{
  if (!m_runner.isRunning() || m_cancelling)
    return;
  m_cancelling = true;
  m_cancel->setEnabled(false);
  m_status->setText(m_texts.cancelling.isEmpty() ? tr("Cancelling ...") : m_texts.cancelling);
  // The token is set and the result dropped; the strip stays busy until the worker returns.
  m_runner.cancel();
  workerReturned();
}

void FaultsJobStrip::workerReturned()
{
  if (!m_cancelling || m_runner.activeWorkers() > 0)
    return;
  m_progress->setFormat(QStringLiteral("%p%"));
  m_progress->setValue(0);
  const QString said = m_texts.cancelled ? m_texts.cancelled() : QString();
  m_status->setText(said.isEmpty() ? tr("Cancelled: %1; nothing was changed.").arg(m_texts.what)
                                   : said);
  end();
}

} // namespace rotortwin::workbench
