#pragma once
/// File > Open model..., Open project or model..., Open recent, Save project and Save project
/// as...: what those actions do, and the question about unsaved changes before anything is
/// opened over the project or the window closes. Files are read and written on a worker behind a
/// modal progress dialog with Cancel; the project shown stays until the new one is read, and
/// stays as it was when the read fails or is cancelled; a failed or cancelled save leaves the old
/// file as it was (ProjectFile's temporary file renamed over it).

#include <QCoreApplication>
#include <QJsonObject>
#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QMainWindow;
class QMenu;

namespace rotortwin::model
{
struct Rotor;
}

namespace rotortwin::workbench
{

class ProjectDocument;

class ProjectFileReactions : public QObject
{
  /// The texts keep the main window's translation context (translations/rotortwin_*.ts).
  Q_DECLARE_TR_FUNCTIONS(rotortwin::workbench::MainWindow)

public:
  /// What the window around the document does when a file has been opened or is saved.
  struct WindowHooks
  {
    /// The document now holds the model read from `absolutePath` (empty for a project, which
    /// names no measurement): the window reads the measurements the model file names.
    std::function<void(const model::Rotor&, const QString& absolutePath)> modelShown;
    /// A project's logs are loaded: the window restores the view its file saved (active log,
    /// view tab).
    std::function<void(const QJsonObject& viewSettings)> projectViewRestored;
    /// A file that is neither a model nor a project: a log, shown for mapping (Import panel).
    std::function<void(const QString& path)> logOpened;
    /// Just before the project is written: the window records its view in the project.
    std::function<void()> aboutToSave;
  };
  /// The actions the class reacts to (the window makes them, with their texts and keys).
  struct Actions
  {
    QAction* openModel = nullptr;
    QAction* open = nullptr;
    QAction* save = nullptr;
    QAction* saveAs = nullptr;
    /// Filled with the recent files (AppSettings::recentFiles), newest first.
    QMenu* recentMenu = nullptr;
  };

  ProjectFileReactions(QMainWindow* window,
                       ProjectDocument* document,
                       Actions actions,
                       WindowHooks hooks);

  /// Open a model (.rotor.json), a project (.rotortwin.json, .rtproj) or a log (anything else,
  /// WindowHooks::logOpened; true at once). False with a message box (unless quiet) on failure.
  bool openFile(const QString& path, bool quiet = false);
  bool openModel(const QString& path, bool quiet = false);
  bool openProject(const QString& path, bool quiet = false);
  bool saveProject(const QString& path, bool quiet = false);
  /// Asks whether to save unsaved changes; false when the user cancelled (or the save failed).
  bool maybeSave();

private:
  using OpenFunction = bool (ProjectFileReactions::*)(const QString& path, bool quiet);
  /// Asks about unsaved changes, then for a file to open with `open`.
  void openChosenFile(const QString& title,
                      const QString& folder,
                      const QString& filter,
                      OpenFunction open);
  void save();
  void saveAs();
  void updateRecentMenu();

  QMainWindow* m_window;
  ProjectDocument* m_document;
  QMenu* m_recentMenu;
  WindowHooks m_hooks;
};

} // namespace rotortwin::workbench
