#include "workbench/FaultsPanel.h"

#include "workbench/DiagnosisPage.h"
#include "workbench/FaultIdentificationPage.h"
#include "workbench/FaultsJobStrip.h"
#include "workbench/LoadCasePage.h"
#include "workbench/ProjectDocument.h"
#include "workbench/UpdatingPage.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>

namespace rotortwin::workbench
{

FaultsPanel::FaultsPanel(ProjectDocument* document, QWidget* parent)
  : QWidget(parent)
  , m_document(document)
  , m_logCombo(new QComboBox(this))
  , m_pages(new QTabWidget(this))
  , m_jobs(new FaultsJobStrip(this))
{
  setObjectName(QStringLiteral("FaultsPanel"));
  m_logCombo->setObjectName(QStringLiteral("faultsLog"));
  m_pages->setObjectName(QStringLiteral("faultsPages"));
  const FaultsPageContext context{ m_document, m_logCombo, m_jobs };
  m_loadCases = new workbench::LoadCasePage(context, LoadCasePage, this);
  m_updating = new workbench::UpdatingPage(context, UpdatingPage, this);
  m_identification = new workbench::FaultIdentificationPage(context, IdentificationPage, this);
  m_diagnosis = new workbench::DiagnosisPage(context, DiagnosisPage, this);
  m_pages->addTab(m_loadCases, tr("Load cases"));
  m_pages->addTab(m_updating, tr("Updating"));
  m_pages->addTab(m_identification, tr("Fault identification"));
  m_pages->addTab(m_diagnosis, tr("Diagnosis"));

  m_logCombo->setToolTip(tr("The measured run the studies compare the model with (it needs probe "
                            "channels and a keyphasor)"));
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Measured log:"), this));
  top->addWidget(m_logCombo, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(m_pages, 1);
  layout->addWidget(m_jobs);

  connect(m_jobs, &FaultsJobStrip::runningChanged, this, &FaultsPanel::setRunning);
  connect(m_jobs, &FaultsJobStrip::finished, this, &FaultsPanel::jobFinished);
  // The diagnosis shown belongs to one log: choosing another one clears it.
  connect(m_logCombo,
          &QComboBox::currentIndexChanged,
          m_diagnosis,
          &workbench::DiagnosisPage::logChanged);
  connect(m_document, &ProjectDocument::logsChanged, this, &FaultsPanel::refreshLogs);
  connect(m_document, &ProjectDocument::rotorChanged, this, &FaultsPanel::refreshModelChoices);
  connect(m_document,
          &ProjectDocument::modesChanged,
          m_updating,
          &workbench::UpdatingPage::refreshTargets);
  refreshLogs();
  refreshModelChoices();
}

FaultsPanel::~FaultsPanel() = default;

bool FaultsPanel::isRunning() const
{
  return m_jobs->isRunning();
}

void FaultsPanel::setRunning(bool running)
{
  m_loadCases->setRunning(running);
  m_updating->setRunning(running);
  m_identification->setRunning(running);
  m_diagnosis->setRunning(running);
}

void FaultsPanel::refreshLogs()
{
  const QString current = m_logCombo->currentText();
  m_logCombo->blockSignals(true);
  m_logCombo->clear();
  for (const LoadedLog& l : m_document->logs())
  {
    m_logCombo->addItem(l.reference.name);
    if (l.reference.simulated)
      m_logCombo->setItemData(m_logCombo->count() - 1,
                              tr("A run produced by the twin itself, not a measurement"),
                              Qt::ToolTipRole);
  }
  const int i = m_logCombo->findText(current);
  m_logCombo->setCurrentIndex(i >= 0 ? i : m_logCombo->count() - 1);
  m_logCombo->blockSignals(false);
  if (m_logCombo->currentText() != current)
    m_diagnosis->logChanged();
  else
    m_diagnosis->refreshChannels();
}

void FaultsPanel::setActiveLog(const QString& name)
{
  const int i = m_logCombo->findText(name);
  if (i >= 0)
    m_logCombo->setCurrentIndex(i);
}

void FaultsPanel::refreshModelChoices()
{
  m_updating->refreshModel();
  m_loadCases->refreshModel();
}

} // namespace rotortwin::workbench
