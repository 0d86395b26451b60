#include "workbench/ProjectFileReactions.h"

#include "model/ModelFile.h"
#include "workbench/AppSettings.h"
#include "workbench/InstallLocations.h"
#include "workbench/JobRunner.h"
#include "workbench/LogLoader.h"
#include "workbench/ProjectDocument.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>

#include <optional>

namespace rotortwin::workbench
{
namespace
{
bool isModelFile(const QString& path)
{
  return path.endsWith(QLatin1String(".rotor.json"), Qt::CaseInsensitive);
}
bool isProjectFile(const QString& path)
{
  return path.endsWith(QLatin1String(".rotortwin.json"), Qt::CaseInsensitive) ||
         path.endsWith(QLatin1String(".rtproj"), Qt::CaseInsensitive);
}

/// A project file read on a worker, with its logs read and mapped.
struct OpenedProject
{
  Project project;
  std::vector<LoadedLog> logs;
  QStringList logProblems;
};

OpenedProject readProjectWithLogs(const QString& path, const JobContext& job)
{
  OpenedProject out;
  out.project = readProjectFile(path);
  const auto& refs = out.project.logs;
  for (int i = 0; i < refs.size(); ++i)
  {
    job.throwIfCancelled();
    job.setProgress(0.2 + 0.8 * i / refs.size());
    try
    {
      out.logs.push_back(loadLog(refs[i]));
    }
    catch (const std::exception& e)
    {
      out.logProblems << logErrorText(e, LogErrorPlace::Elsewhere);
    }
  }
  return out;
}

/// How a read or a write on a worker ended without its result: a cancel is said in the status
/// bar (`cancelledText`), a failure in a message box titled `failedTitle`, or only in the log
/// when `quiet` (command line, tests).
void tellNotDone(QMainWindow* window,
                 bool cancelled,
                 const QString& cancelledText,
                 const QString& failedTitle,
                 const QString& error,
                 bool quiet)
{
  if (cancelled)
    window->statusBar()->showMessage(cancelledText, 10000);
  else if (!quiet)
    QMessageBox::warning(window, failedTitle, error);
  else
    qWarning("%s", qPrintable(error));
}

/// Runs `work` on a worker behind a modal progress dialog saying `label`; when it gives no
/// result, says how it ended (tellNotDone).
template<class Result>
std::optional<Result> runOrTell(QMainWindow* window,
                                const QString& label,
                                std::function<Result(const JobContext&)> work,
                                const QString& cancelledText,
                                const QString& failedTitle,
                                bool quiet)
{
  auto outcome = runWithProgressDialog<Result>(window, label, std::move(work));
  if (!outcome.value)
    tellNotDone(window, outcome.cancelled, cancelledText, failedTitle, outcome.error, quiet);
  return std::move(outcome.value);
}
} // namespace

ProjectFileReactions::ProjectFileReactions(QMainWindow* window,
                                           ProjectDocument* document,
                                           Actions actions,
                                           WindowHooks hooks)
  : QObject(window)
  , m_window(window)
  , m_document(document)
  , m_recentMenu(actions.recentMenu)
  , m_hooks(std::move(hooks))
{
  connect(actions.openModel,
          &QAction::triggered,
          this,
          [this]
          {
            openChosenFile(tr("Open a rotor model"),
                           InstallLocations::modelsDirectory(),
                           tr("Rotor models (*.rotor.json)"),
                           &ProjectFileReactions::openModel);
          });
  connect(actions.open,
          &QAction::triggered,
          this,
          [this]
          {
            openChosenFile(tr("Open"),
                           QString(),
                           tr("Projects and models (*.rotortwin.json *.rotor.json);;All files (*)"),
                           &ProjectFileReactions::openFile);
          });
  connect(actions.save, &QAction::triggered, this, &ProjectFileReactions::save);
  connect(actions.saveAs, &QAction::triggered, this, &ProjectFileReactions::saveAs);
  updateRecentMenu();
}

void ProjectFileReactions::updateRecentMenu()
{
  m_recentMenu->clear();
  const QStringList files = AppSettings::recentFiles();
  for (int i = 0; i < files.size(); ++i)
  {
    auto* a = m_recentMenu->addAction(
      QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(files[i]).fileName()));
    a->setToolTip(files[i]);
    const QString path = files[i];
    connect(a, &QAction::triggered, this, [this, path] { openFile(path); });
  }
  m_recentMenu->setEnabled(!files.isEmpty());
}

bool ProjectFileReactions::openFile(const QString& path, bool quiet)
{
  if (isModelFile(path))
    return openModel(path, quiet);
  if (isProjectFile(path))
    return openProject(path, quiet);
  // Anything else is a log: previewed in the import panel for mapping.
  m_hooks.logOpened(path);
  return true;
}

bool ProjectFileReactions::openModel(const QString& path, bool quiet)
{
  // Read and checked on a worker (a big or deep file takes seconds); the current model stays
  // until the new one is read, and stays when the read fails or is cancelled.
  const std::string file = path.toStdString();
  const std::optional<model::Rotor> rotor = runOrTell<model::Rotor>(
    m_window,
    tr("Opening %1 ...").arg(QFileInfo(path).fileName()),
    [file](const JobContext&) { return model::readModelFile(file); },
    tr("Opening %1 was cancelled; the model shown is unchanged.").arg(path),
    tr("Cannot open model"),
    quiet);
  if (!rotor)
    return false;
  m_document->resetToModel(*rotor, QFileInfo(path).absoluteFilePath());
  m_hooks.modelShown(*rotor, QFileInfo(path).absoluteFilePath());
  AppSettings::addRecentFile(path);
  updateRecentMenu();
  return true;
}

bool ProjectFileReactions::openProject(const QString& path, bool quiet)
{
  // The file and its logs are read on a worker; the open project stays until they are, and
  // stays when the read fails or is cancelled.
  std::optional<OpenedProject> read = runOrTell<OpenedProject>(
    m_window,
    tr("Opening %1 and its logs ...").arg(QFileInfo(path).fileName()),
    [path](const JobContext& job) { return readProjectWithLogs(path, job); },
    tr("Opening %1 was cancelled; the project shown is unchanged.").arg(path),
    tr("Cannot open project"),
    quiet);
  if (!read)
    return false;
  OpenedProject& opened = *read;
  const QJsonObject view = opened.project.viewSettings;
  m_document->resetToProject(std::move(opened.project), QFileInfo(path).absoluteFilePath());
  m_hooks.modelShown(m_document->rotor(), QString()); // a project names no measurement
  // addLog marks the project modified; re-reading what the file already lists is no change.
  for (auto& log : opened.logs)
    m_document->addLog(std::move(log));
  m_document->markSaved();
  if (!opened.logProblems.isEmpty())
    m_window->statusBar()->showMessage(
      tr("Logs not loaded: %1").arg(opened.logProblems.join(QStringLiteral("; "))), 15000);
  m_hooks.projectViewRestored(view);
  AppSettings::addRecentFile(path);
  updateRecentMenu();
  return true;
}

bool ProjectFileReactions::saveProject(const QString& path, bool quiet)
{
  m_hooks.aboutToSave();
  // The snapshot shares the project's data (implicitly shared containers and JSON trees); the
  // worker writes the indented JSON of every run to a temporary file renamed over the old one,
  // so a failed or cancelled save leaves the old file as it was.
  const Project snapshot = m_document->project();
  const quint64 changeCount = m_document->changeCount();
  const auto written = runOrTell<bool>(
    m_window,
    tr("Saving %1 ...").arg(QFileInfo(path).fileName()),
    [snapshot, path](const JobContext& job)
    {
      writeProjectFile(snapshot, path, job.cancelFlag());
      return true;
    },
    tr("Saving was cancelled; %1 is as it was before.").arg(path),
    tr("Cannot save project"),
    quiet);
  if (!written)
    return false;
  m_document->savedAs(QFileInfo(path).absoluteFilePath(), changeCount);
  AppSettings::addRecentFile(path);
  updateRecentMenu();
  m_window->statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  return true;
}

bool ProjectFileReactions::maybeSave()
{
  if (!m_document->isModified())
    return true;
  const auto answer =
    QMessageBox::question(m_window,
                          tr("Unsaved changes"),
                          tr("The project has unsaved changes. Save them?"),
                          QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel)
    return false;
  if (answer == QMessageBox::Save)
  {
    if (m_document->filePath().isEmpty())
    {
      saveAs();
      return !m_document->isModified();
    }
    return saveProject(m_document->filePath());
  }
  return true;
}

void ProjectFileReactions::openChosenFile(const QString& title,
                                          const QString& folder,
                                          const QString& filter,
                                          OpenFunction open)
{
  if (!maybeSave())
    return;
  const QString path = QFileDialog::getOpenFileName(m_window, title, folder, filter);
  if (!path.isEmpty())
    (this->*open)(path, false);
}

void ProjectFileReactions::save()
{
  if (m_document->filePath().isEmpty())
    saveAs();
  else
    saveProject(m_document->filePath());
}

void ProjectFileReactions::saveAs()
{
  QString path = QFileDialog::getSaveFileName(m_window,
                                              tr("Save project"),
                                              m_document->filePath(),
                                              tr("RotorTwin projects (*.rotortwin.json)"));
  if (path.isEmpty())
    return;
  if (!isProjectFile(path))
    path += QStringLiteral(".rotortwin.json");
  saveProject(path);
}

} // namespace rotortwin::workbench
