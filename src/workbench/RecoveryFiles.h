#pragma once
/// The recovery copy of an unsaved project, kept in one folder of the user's data location:
/// `recovery.rotortwin.json` (the project file format, small: model, log references, modes,
/// view settings, and each run's data replaced by the name of its own file) and one
/// `run-KEY.cbor` per run holding that run's data exactly (CBOR, written once, the first time
/// the run is autosaved). Each autosave therefore writes a few kilobytes plus the runs that are
/// new since the last one, however long the traces of the earlier runs are.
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

namespace rotortwin::workbench
{

class RecoveryFiles
{
public:
  /// The folder (created on the first write).
  static QString folder();
  /// The project file of the recovery set.
  static QString projectFilePath();
  static bool exists();
  /// When the recovery set was last written.
  static QDateTime lastWritten();

  /// Counts discards; a write passes the value it saw when its snapshot was taken.
  static quint64 generation();
  /// Remove the recovery set (and anything a killed write left in the folder).
  static void discard();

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
};

} // namespace rotortwin::workbench
