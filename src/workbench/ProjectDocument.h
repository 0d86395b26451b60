#pragma once
/// The open project of a workbench window: the Project data, the loaded logs, the undo stack of
/// model edits, the file it was saved to, and the recovery copy written while it is modified
/// (RecoveryFiles: a snapshot taken on the GUI thread, which shares the data by reference,
/// written by a worker).
/// Panels read from it and change it only through its methods, so every change is announced by
/// one of its signals and every model edit is undoable.

#include "io/RigLog.h"
#include "model/ModelFile.h"
#include "workbench/Project.h"

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <QUndoStack>

#include <memory>
#include <vector>

namespace rotortwin::workbench
{

/// A log in memory: its reference (path and mapping) and the channels after the mapping was
/// applied (scaled to the mapped units; keyphasor index set).
struct LoadedLog
{
  LogReference reference;
  std::shared_ptr<const io::RigLog> log;
};

class ProjectDocument : public QObject
{
  Q_OBJECT

public:
  explicit ProjectDocument(QObject* parent = nullptr);
  /// Waits for an autosave in progress.
  ~ProjectDocument() override;

  const Project& project() const { return m_project; }
  const model::Rotor& rotor() const { return m_project.rotor; }
  QUndoStack* undoStack() { return &m_undo; }

  /// Start a new project on a model (clears logs, runs, undo history).
  void resetToModel(const model::Rotor& rotor, const QString& modelPath);
  /// Replace everything by a project read from a file (logs are re-read by the caller).
  void resetToProject(Project project, const QString& projectPath);

  /// Push an undoable model edit. Returns the issues of the new rotor (model::validate); when
  /// there are any, nothing is pushed and the model is unchanged.
  std::vector<model::ModelIssue> editRotor(const model::Rotor& newRotor,
                                           const QString& text,
                                           const QString& mergeKey = {});
  /// Used by RotorEditCommand only: set the rotor and announce it.
  void applyRotor(const model::Rotor& rotor);

  const std::vector<LoadedLog>& logs() const { return m_logs; }
  /// Add a log (already read and mapped). Replaces a log of the same name.
  void addLog(LoadedLog log);
  void removeLog(int index);
  const LoadedLog* findLog(const QString& name) const;

  void addMode(const IdentifiedMode& mode);
  void clearModes();
  void addRun(const RunRecord& run);
  void renameRun(int index, const QString& name);
  void removeRun(int index);
  void setViewSetting(const QString& key, const QJsonValue& value);
  /// What the window shows (the view tab, the active log), kept with the project for the next
  /// save and autosave without being an edit: the project does not become modified by it, and a
  /// recovery shows the tab the user was on.
  void setViewState(const QString& key, const QJsonValue& value);
  /// The Balancing panel's session (Project::balancing).
  void setBalancing(const QJsonObject& session);

  const QString& filePath() const { return m_filePath; }
  bool isModified() const { return m_dataModified || !m_undo.isClean(); }

  /// Declare the current state saved (after re-reading the logs of a project just opened).
  void markSaved();
  /// Declare the current state unsaved work (a recovered project: it is not in its file).
  void markUnsaved();
  /// Save to `path` atomically and make it the document's file. Throws ProjectError.
  void save(const QString& path);
  /// Counts the changes of the project (edits, undo and redo, runs, logs, settings): a save
  /// written from a snapshot marks the document saved only when nothing changed since.
  quint64 changeCount() const { return m_changeCount; }
  /// A snapshot taken at `changeCountAtSnapshot` was written to `path` (on a worker): `path`
  /// becomes the document's file, and the document is saved unless it changed meanwhile.
  void savedAs(const QString& path, quint64 changeCountAtSnapshot);

  /// The recovery file written while the project has unsaved changes (removed on save/close).
  static QString recoveryFilePath();
  /// Autosave (called by the timer): when modified, snapshot the project and have a worker
  /// write the recovery copy; returns at once. When the project is back to its saved state,
  /// removes the copy this document wrote. A call while a write is going runs after it.
  void writeRecovery();
  /// Waits until no autosave is being written (tests, closing).
  void waitForRecovery();
  /// A worker is writing the recovery copy.
  bool isWritingRecovery() const { return m_recoveryWriter.isRunning(); }
  static void discardRecovery();
  /// Autosave interval (default 30 s; tests shorten it).
  void setAutosaveIntervalMs(int ms) { m_autosave.setInterval(ms); }

Q_SIGNALS:
  void rotorChanged();
  void logsChanged();
  void modesChanged();
  void runsChanged();
  /// A project was opened (its balancing session replaces the panel's).
  void balancingChanged();
  void modifiedChanged(bool modified);
  void filePathChanged(const QString& path);

private:
  void markDataModified();
  void recoveryWritten();

  Project m_project;
  std::vector<LoadedLog> m_logs;
  QUndoStack m_undo;
  QString m_filePath;
  bool m_dataModified = false;
  quint64 m_changeCount = 0;
  QTimer m_autosave;
  /// The worker's answer: empty, or why the copy could not be written.
  QFutureWatcher<QString> m_recoveryWriter;
  bool m_recoveryPending = false;
  bool m_wroteRecovery = false;
};

} // namespace rotortwin::workbench
