#include "workbench/RecoveryFiles.h"

#include "io/AtomicFile.h"

#include <QCborMap>
#include <QCborValue>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMutex>
#include <QStandardPaths>

#include <atomic>

namespace rotortwin::workbench
{
namespace
{
const QString kProjectFileName = QStringLiteral("recovery.rotortwin.json");
/// In the recovery project file, a run's data is this one key naming the run's own file.
const QString kDataFileKey = QStringLiteral("recovery_data_file");
const QString kOriginalKey = QStringLiteral("recovered_from");

/// Guards the commit of a write against a discard running at the same time.
QMutex& commitMutex()
{
  static QMutex mutex;
  return mutex;
}
std::atomic<quint64>& generationCounter()
{
  static std::atomic<quint64> counter{ 0 };
  return counter;
}

QString runFileName(const QString& key)
{
  return QStringLiteral("run-%1.cbor").arg(key);
}

[[noreturn]] void fail(const QString& path, const QString& what, const QString& reason)
{
  throw ProjectError(
    (path + QStringLiteral(": ") + what + QStringLiteral(": ") + reason).toStdString());
}

/// io::writeFileAtomically (unique temporary file, flushed to disk, renamed) with the error as a
/// ProjectError.
void writeAtomically(const QString& path, const QByteArray& bytes)
{
  try
  {
    io::writeFileAtomically(QFile::encodeName(path).toStdString(),
                            std::string_view(bytes.constData(), bytes.size()));
  }
  catch (const io::FileWriteError& e)
  {
    throw ProjectError(e.what());
  }
}

/// Removes everything in the folder but the files named in `keep`, including the temporary
/// files of writes that were killed. Called with the commit mutex held.
void prune(const QDir& dir, const QStringList& keep)
{
  for (const QString& name : dir.entryList(QDir::Files | QDir::Hidden))
    if (!keep.contains(name))
      QFile::remove(dir.filePath(name));
}

} // namespace

QString RecoveryFiles::folder()
{
  const QString base = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  return QDir(base).filePath(QStringLiteral("recovery"));
}

QString RecoveryFiles::projectFilePath()
{
  return QDir(folder()).filePath(kProjectFileName);
}

bool RecoveryFiles::exists()
{
  return QFileInfo::exists(projectFilePath());
}

QDateTime RecoveryFiles::lastWritten()
{
  return QFileInfo(projectFilePath()).lastModified();
}

quint64 RecoveryFiles::generation()
{
  return generationCounter().load();
}

void RecoveryFiles::discard()
{
  const QMutexLocker lock(&commitMutex());
  ++generationCounter();
  const QDir dir(folder());
  if (dir.exists())
    prune(dir, {});
}

bool RecoveryFiles::write(const Project& snapshot, const QString& originalPath, quint64 generation)
{
  const QDir dir(folder());
  if (!QDir().mkpath(dir.absolutePath()))
    fail(dir.absolutePath(), QStringLiteral("cannot create the folder"), QString());
  Project copy = snapshot;
  QStringList keep{ kProjectFileName };
  QStringList writtenNow;
  for (RunRecord& run : copy.runs)
  {
    Q_ASSERT(!run.storageKey.isEmpty());
    const QString name = runFileName(run.storageKey);
    keep << name;
    // A run's data never changes, so a file already there (complete: it was renamed into
    // place) is the run's.
    if (!QFileInfo::exists(dir.filePath(name)))
    {
      if (generation != generationCounter().load())
        break;
      writeAtomically(dir.filePath(name), QCborValue(QCborMap::fromJsonObject(run.data)).toCbor());
      writtenNow << name;
    }
    run.data = QJsonObject{ { kDataFileKey, name } };
  }
  copy.viewSettings[kOriginalKey] = originalPath;

  // A few kilobytes: written with the lock held, so that a discard waits for it or drops it.
  const QByteArray projectBytes = writeProjectJson(copy);
  const QMutexLocker lock(&commitMutex());
  if (generation != generationCounter().load())
  {
    // Discarded meanwhile (saved or closed): nothing of this write may stay.
    for (const QString& name : writtenNow)
      QFile::remove(dir.filePath(name));
    return false;
  }
  writeAtomically(dir.filePath(kProjectFileName), projectBytes);
  // Runs removed since the last write, and what killed writes left.
  prune(dir, keep);
  return true;
}

RecoveryFiles::Recovered RecoveryFiles::read(const std::function<void(double)>& progress)
{
  const QString path = projectFilePath();
  Recovered out;
  out.project = readProjectFile(path);
  out.originalPath = out.project.viewSettings.value(kOriginalKey).toString();
  out.project.viewSettings.remove(kOriginalKey);
  const QDir dir(folder());
  auto& runs = out.project.runs;
  for (int i = 0; i < runs.size(); ++i)
  {
    if (progress)
      progress(static_cast<double>(i) / std::max<qsizetype>(runs.size(), 1));
    const QString name = runs[i].data.value(kDataFileKey).toString();
    if (name.isEmpty())
      continue; // data kept in the project file itself
    QFile file(dir.filePath(name));
    if (!file.open(QIODevice::ReadOnly))
      fail(file.fileName(),
           QStringLiteral("the data of run \"%1\" cannot be read").arg(runs[i].name),
           file.errorString());
    QCborParserError error{};
    const QCborValue value = QCborValue::fromCbor(file.readAll(), &error);
    if (error.error != QCborError::NoError || !value.isMap())
      fail(file.fileName(),
           QStringLiteral("the data of run \"%1\" is damaged").arg(runs[i].name),
           error.error != QCborError::NoError ? error.errorString()
                                              : QStringLiteral("not a table of values"));
    runs[i].data = value.toMap().toJsonObject();
    runs[i].storageKey = name.mid(4).chopped(5); // run-KEY.cbor
  }
  if (progress)
    progress(1.0);
  return out;
}

} // namespace rotortwin::workbench
