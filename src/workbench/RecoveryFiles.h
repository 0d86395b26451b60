#pragma once
/// The recovery copy of an unsaved project. Every running instance has its own recovery set, a
/// folder `recovery/set-TIME-PID` of the user's data location held by a lock file
/// (`recovery-locks/set-TIME-PID.lock`, QLockFile, kept for the life of the process), so that
/// two instances never write, discard or recover each other's live work; a set whose lock is
/// stale (its instance was killed or crashed) is offered at the next start. A set holds
/// `recovery.rotortwin.json` (the project file format, small: model, log references, modes,
/// view settings, and each run's data replaced by the name of its own file) and one
/// `run-KEY.cbor` per run holding that run's data exactly (CBOR, written once, the first time
/// the run is autosaved). Each autosave therefore writes a few kilobytes plus the runs that are
/// new since the last one, however long the traces of the earlier runs are.
///
/// A set written by a build of project version 1 (its project file of version 1, each run's
/// "data" the one key "recovery_data_file" naming `run-KEY.cbor`, which holds that version's
/// data as a CBOR map) is read as a project file of version 1 is: its runs converted
/// (ProjectVersion1.h). Its files stay as they are until the user has answered: declined, the
/// set is removed; recovered, the first autosave writes the runs anew as run documents and
/// replaces them; a set that cannot be read is kept, and the error names the file and why.
///
/// Every file is written by io::writeFileAtomically (a unique temporary file beside it, flushed
/// to disk, renamed over the old one), run files before the project file that names them, so a
/// process killed at any point leaves the previous complete set or the new one. write() runs on a
/// worker thread; discard() (after a save, on a clean close) may run meanwhile on the GUI thread:
/// a write that started before a discard is dropped instead of bringing the files back.

#include "workbench/Project.h"

#include <QDateTime>
#include <QString>

#include <functional>
#include <optional>

namespace rotortwin::workbench
{

class RecoveryFiles
{
public:
  /// The folder holding every instance's set.
  static QString root();
  /// Take this process's own set (locked until the process ends); done by the main window and
  /// by the first write. Returns false, with the reason in `error`, when no lock can be made.
  static bool claimOwnSet(QString* error = nullptr);
  /// This process's own set ("" before claimOwnSet).
  static QString ownFolder();
  /// The set this process works on: its own set once claimed; before that (a process that
  /// only looks, such as a test watching a program it started) the most recently written set,
  /// or the root when there is none.
  static QString folder();
  /// The project file of the set in folder().
  static QString projectFilePath();
  static bool exists();
  /// When the set in folder() was last written.
  static QDateTime lastWritten();

  /// Counts discards; a write passes the value it saw when its snapshot was taken.
  static quint64 generation();
  /// Empty this process's own set (and anything a killed write left in it). Before a set is
  /// claimed: remove every set no live instance holds.
  static void discard();

  /// A set that a dead instance left (or this process's own, when it holds a project), locked
  /// by this process while it is offered.
  struct Offer
  {
    QString folder;
    QDateTime written;
  };
  /// The most recently written set with a project file that a dead instance left (this
  /// process's own set when there is none), its lock taken; sets of dead instances without a
  /// project file are removed on the way. Empty when there is nothing to recover.
  static std::optional<Offer> takeRecoverable();
  /// The offered set becomes this process's own (its runs' files are reused by the next
  /// autosave); the own set this process had is removed.
  static void adopt(const QString& folder);
  /// Give the lock of an offered set back: it is offered again at the next start.
  static void release(const QString& folder);
  /// Remove an offered set (the user declined it).
  static void discardSet(const QString& folder);

  /// Worker thread: write `snapshot` (every run must have a storageKey). `originalPath` is the
  /// project file the session belongs to ("" for none). Returns false, writing nothing, when
  /// discard() was called after `generation` was read. Throws ProjectError naming the file.
  static bool write(const Project& snapshot, const QString& originalPath, quint64 generation);

  /// What a recovery set holds.
  struct Recovered
  {
    Project project;
    QString originalPath;
  };
  /// Worker thread: read the set back (runs with their data; each run's storageKey is that of
  /// its file, so the next autosave does not write it again). `progress` gets [0, 1].
  /// Throws ProjectError naming the file at fault.
  static Recovered read(const std::function<void(double)>& progress = {});
  /// The same for the set in `folder`.
  static Recovered read(const QString& folder, const std::function<void(double)>& progress = {});
};

} // namespace rotortwin::workbench
