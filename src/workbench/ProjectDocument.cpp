#include "workbench/ProjectDocument.h"

#include "workbench/RecoveryFiles.h"
#include "workbench/RotorEditCommand.h"
#include "workbench/WorkerPool.h"

#include <QUuid>
#include <QtConcurrent/QtConcurrentRun>

#include <utility>

namespace rotortwin::workbench
{

ProjectDocument::ProjectDocument(QObject* parent)
  : QObject(parent)
{
  m_autosave.setInterval(30000);
  connect(&m_autosave, &QTimer::timeout, this, &ProjectDocument::writeRecovery);
  m_autosave.start();
  connect(&m_undo,
          &QUndoStack::cleanChanged,
          this,
          [this](bool) { Q_EMIT modifiedChanged(isModified()); });
  connect(
    &m_recoveryWriter, &QFutureWatcher<QString>::finished, this, &ProjectDocument::recoveryWritten);
}

ProjectDocument::~ProjectDocument()
{
  waitForRecovery();
}

namespace
{
/// Gives every run without one a key for its recovery data file.
void assignStorageKeys(QVector<RunRecord>& runs)
{
  for (RunRecord& run : runs)
    if (run.storageKey.isEmpty())
      run.storageKey = QUuid::createUuid().toString(QUuid::Id128);
}
} // namespace

void ProjectDocument::resetToModel(const model::Rotor& rotor, const QString& modelPath)
{
  Project p;
  p.rotor = rotor;
  p.modelSourcePath = modelPath;
  resetToProject(std::move(p), QString());
}

void ProjectDocument::resetToProject(Project project, const QString& projectPath)
{
  m_undo.clear();
  m_project = std::move(project);
  assignStorageKeys(m_project.runs);
  m_logs.clear();
  m_filePath = projectPath;
  m_dataModified = false;
  m_undo.setClean();
  Q_EMIT rotorChanged();
  Q_EMIT logsChanged();
  Q_EMIT modesChanged();
  Q_EMIT runsChanged();
  Q_EMIT balancingChanged();
  Q_EMIT filePathChanged(m_filePath);
  Q_EMIT modifiedChanged(false);
}

std::vector<model::ModelIssue> ProjectDocument::editRotor(const model::Rotor& newRotor,
                                                          const QString& text,
                                                          const QString& mergeKey)
{
  auto issues = model::validate(newRotor);
  if (!issues.empty())
    return issues;
  m_undo.push(new RotorEditCommand(this, m_project.rotor, newRotor, text, mergeKey));
  return {};
}

void ProjectDocument::applyRotor(const model::Rotor& rotor)
{
  ++m_changeCount;
  m_project.rotor = rotor;
  Q_EMIT rotorChanged();
}

void ProjectDocument::addLog(LoadedLog log)
{
  if (log.reference.name.isEmpty())
    log.reference.name = QStringLiteral("log %1").arg(m_logs.size() + 1);
  // One reference per name in the project: a project just opened already lists the logs its
  // caller re-reads (and keeps listing those that could not be read).
  bool listed = false;
  for (auto& ref : m_project.logs)
    if (ref.name == log.reference.name)
    {
      ref = log.reference;
      listed = true;
    }
  if (!listed)
    m_project.logs.append(log.reference);
  bool replaced = false;
  for (auto& loaded : m_logs)
    if (loaded.reference.name == log.reference.name)
    {
      loaded = log;
      replaced = true;
    }
  if (!replaced)
    m_logs.push_back(std::move(log));
  markDataModified();
  Q_EMIT logsChanged();
}

void ProjectDocument::removeLog(int index)
{
  if (index < 0 || index >= static_cast<int>(m_logs.size()))
    return;
  const QString name = m_logs[index].reference.name;
  m_logs.erase(m_logs.begin() + index);
  m_project.logs.removeIf([&name](const LogReference& ref) { return ref.name == name; });
  markDataModified();
  Q_EMIT logsChanged();
}

const LoadedLog* ProjectDocument::findLog(const QString& name) const
{
  for (const auto& l : m_logs)
    if (l.reference.name == name)
      return &l;
  return nullptr;
}

void ProjectDocument::addMode(const IdentifiedMode& mode)
{
  m_project.modes.append(mode);
  markDataModified();
  Q_EMIT modesChanged();
}

void ProjectDocument::clearModes()
{
  m_project.modes.clear();
  markDataModified();
  Q_EMIT modesChanged();
}

void ProjectDocument::addRun(const RunRecord& run)
{
  m_project.runs.append(run);
  assignStorageKeys(m_project.runs);
  markDataModified();
  Q_EMIT runsChanged();
}

void ProjectDocument::renameRun(int index, const QString& name)
{
  if (index < 0 || index >= m_project.runs.size() || name.trimmed().isEmpty())
    return;
  m_project.runs[index].name = name.trimmed();
  markDataModified();
  Q_EMIT runsChanged();
}

void ProjectDocument::removeRun(int index)
{
  if (index < 0 || index >= m_project.runs.size())
    return;
  m_project.runs.removeAt(index);
  markDataModified();
  Q_EMIT runsChanged();
}

void ProjectDocument::setBalancing(const QJsonObject& session)
{
  if (m_project.balancing == session)
    return;
  m_project.balancing = session;
  markDataModified();
}

void ProjectDocument::setViewSetting(const QString& key, const QJsonValue& value)
{
  if (m_project.viewSettings.value(key) == value)
    return;
  m_project.viewSettings[key] = value;
  markDataModified();
}

void ProjectDocument::setViewState(const QString& key, const QJsonValue& value)
{
  m_project.viewSettings[key] = value;
}

void ProjectDocument::save(const QString& path)
{
  writeProjectFile(m_project, path);
  m_filePath = path;
  m_dataModified = false;
  m_undo.setClean();
  discardRecovery();
  Q_EMIT filePathChanged(m_filePath);
  Q_EMIT modifiedChanged(false);
}

void ProjectDocument::savedAs(const QString& path, quint64 changeCountAtSnapshot)
{
  m_filePath = path;
  if (changeCountAtSnapshot == m_changeCount)
  {
    m_dataModified = false;
    m_undo.setClean();
    discardRecovery();
  }
  Q_EMIT filePathChanged(m_filePath);
  Q_EMIT modifiedChanged(isModified());
}

void ProjectDocument::markSaved()
{
  m_dataModified = false;
  m_undo.setClean();
  Q_EMIT modifiedChanged(false);
}

void ProjectDocument::markUnsaved()
{
  markDataModified();
}

QString ProjectDocument::recoveryFilePath()
{
  return RecoveryFiles::projectFilePath();
}

void ProjectDocument::writeRecovery()
{
  if (!isModified())
  {
    // Undone back to the saved state: the copy would recover something that is not there.
    if (m_wroteRecovery && !m_recoveryWriter.isRunning())
    {
      discardRecovery();
      m_wroteRecovery = false;
    }
    return;
  }
  if (m_recoveryWriter.isRunning())
  {
    m_recoveryPending = true;
    return;
  }
  // The snapshot: the project's containers and JSON trees are implicitly shared, so this copies
  // the rotor and a few pointers; the worker serialises it.
  Project snapshot = m_project;
  const QString originalPath = m_filePath;
  const quint64 generation = RecoveryFiles::generation();
  m_recoveryWriter.setFuture(
    QtConcurrent::run(workerPool(),
                      [snapshot = std::move(snapshot), originalPath, generation]() -> QString
                      {
                        try
                        {
                          RecoveryFiles::write(snapshot, originalPath, generation);
                          return {};
                        }
                        catch (const std::exception& e)
                        {
                          return QString::fromStdString(e.what());
                        }
                      }));
}

void ProjectDocument::recoveryWritten()
{
  const QString error = m_recoveryWriter.result();
  if (!error.isEmpty())
    qWarning("autosave failed: %s", qPrintable(error));
  else
    m_wroteRecovery = true;
  if (m_recoveryPending)
  {
    m_recoveryPending = false;
    writeRecovery();
  }
}

void ProjectDocument::waitForRecovery()
{
  m_recoveryPending = false;
  m_recoveryWriter.waitForFinished();
}

void ProjectDocument::discardRecovery()
{
  RecoveryFiles::discard();
}

void ProjectDocument::markDataModified()
{
  ++m_changeCount;
  const bool was = isModified();
  m_dataModified = true;
  if (!was)
    Q_EMIT modifiedChanged(true);
}

} // namespace rotortwin::workbench
