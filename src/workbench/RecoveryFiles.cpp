#include "workbench/RecoveryFiles.h"

#include "io/AtomicFile.h"
#include "twin/RunDocument.h"
#include "workbench/FileSizeLimit.h"
#include "workbench/ProjectVersion1.h"

#include <QCborMap>
#include <QCborValue>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QMutex>
#include <QStandardPaths>

#include <algorithm>
#include <atomic>
#include <map>
#include <memory>

namespace rotortwin::workbench
{
namespace
{
const QString kProjectFileName = QStringLiteral("recovery.rotortwin.json");
/// In the recovery project file, a run's data is this one key naming the run's own file.
const QString kOriginalKey = QStringLiteral("recovered_from");

/// Guards the commit of a write against a discard running at the same time. Taken before
/// registryMutex() when both are needed.
QMutex& commitMutex()
{
  static QMutex mutex;
  return mutex;
}

/// This process's sets: its own and those it has taken to offer, each with its lock.
struct SetRegistry
{
  QString ownFolder;
  std::unique_ptr<QLockFile> ownLock;
  std::map<QString, std::unique_ptr<QLockFile>> offered;
};
QMutex& registryMutex()
{
  static QMutex mutex;
  return mutex;
}
SetRegistry& registry()
{
  static SetRegistry sets;
  return sets;
}

const QString kSetPrefix = QStringLiteral("set-");

/// The lock of a set lives outside the recovery folder (nothing that empties or removes a set
/// touches it), in `recovery-locks/NAME.lock`.
QString lockPathOf(const QString& setFolder)
{
  const QString base = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  return QDir(base).filePath(QStringLiteral("recovery-locks/") + QFileInfo(setFolder).fileName() +
                             QStringLiteral(".lock"));
}

/// A lock held as long as this process holds it: never stale by age (an instance may run for
/// days), stale when the process that made it is gone.
std::unique_ptr<QLockFile> tryLockSet(const QString& setFolder)
{
  const QString path = lockPathOf(setFolder);
  QDir().mkpath(QFileInfo(path).absolutePath());
  auto lock = std::make_unique<QLockFile>(path);
  lock->setStaleLockTime(0);
  if (!lock->tryLock(0))
    return nullptr;
  return lock;
}

QFileInfoList setFolders()
{
  return QDir(RecoveryFiles::root())
    .entryInfoList({ kSetPrefix + QLatin1Char('*') }, QDir::Dirs | QDir::NoDotAndDotDot);
}

QString projectFileIn(const QString& setFolder);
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

namespace
{
QString projectFileIn(const QString& setFolder)
{
  return QDir(setFolder).filePath(kProjectFileName);
}
} // namespace

QString RecoveryFiles::root()
{
  const QString base = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  return QDir(base).filePath(QStringLiteral("recovery"));
}

bool RecoveryFiles::claimOwnSet(QString* error)
{
  const QMutexLocker lock(&registryMutex());
  SetRegistry& sets = registry();
  if (sets.ownLock)
    return true;
  // The start time and the process id name the set; a name taken by a set left over (the
  // same pid in another boot) gets a counter.
  const QString stem = kSetPrefix +
                       QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss")) +
                       QStringLiteral("-%1").arg(QCoreApplication::applicationPid());
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    const QString name = attempt == 0 ? stem : stem + QStringLiteral("-%1").arg(attempt);
    const QString folder = QDir(root()).filePath(name);
    if (QFileInfo::exists(folder))
      continue;
    if (auto setLock = tryLockSet(folder))
    {
      sets.ownFolder = folder;
      sets.ownLock = std::move(setLock);
      return true;
    }
  }
  if (error)
    *error = lockPathOf(QDir(root()).filePath(stem)) +
             QStringLiteral(": the lock of the recovery copy cannot be made");
  return false;
}

QString RecoveryFiles::ownFolder()
{
  const QMutexLocker lock(&registryMutex());
  return registry().ownFolder;
}

QString RecoveryFiles::folder()
{
  const QString own = ownFolder();
  if (!own.isEmpty())
    return own;
  QString newest;
  QDateTime newestTime;
  for (const QFileInfo& set : setFolders())
  {
    const QFileInfo project(projectFileIn(set.absoluteFilePath()));
    if (project.exists() && (newest.isEmpty() || project.lastModified() > newestTime))
    {
      newest = set.absoluteFilePath();
      newestTime = project.lastModified();
    }
  }
  return newest.isEmpty() ? root() : newest;
}

QString RecoveryFiles::projectFilePath()
{
  return projectFileIn(folder());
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
  const QString own = ownFolder();
  if (!own.isEmpty())
  {
    const QDir dir(own);
    if (dir.exists())
      prune(dir, {});
    return;
  }
  // Not claimed yet: every set that no live instance holds goes.
  for (const QFileInfo& set : setFolders())
    if (auto setLock = tryLockSet(set.absoluteFilePath()))
      QDir(set.absoluteFilePath()).removeRecursively();
}

std::optional<RecoveryFiles::Offer> RecoveryFiles::takeRecoverable()
{
  const QString own = ownFolder();
  std::vector<std::pair<Offer, std::unique_ptr<QLockFile>>> found;
  for (const QFileInfo& set : setFolders())
  {
    const QString path = set.absoluteFilePath();
    if (path == own)
      continue;
    {
      const QMutexLocker lock(&registryMutex());
      if (registry().offered.count(path))
        continue;
    }
    auto setLock = tryLockSet(path);
    if (!setLock)
      continue; // another instance, alive: its work is its own
    const QFileInfo project(projectFileIn(path));
    if (!project.exists())
    {
      // A dead instance that had nothing unsaved (or was killed in its first write).
      QDir(path).removeRecursively();
      continue;
    }
    found.emplace_back(Offer{ path, project.lastModified() }, std::move(setLock));
  }
  // This process's own set only when no dead instance left one (after a start, it is empty).
  if (found.empty() && !own.isEmpty() && QFileInfo::exists(projectFileIn(own)))
    found.emplace_back(Offer{ own, QFileInfo(projectFileIn(own)).lastModified() }, nullptr);
  if (found.empty())
    return std::nullopt;
  auto newest = std::max_element(found.begin(),
                                 found.end(),
                                 [](const auto& a, const auto& b)
                                 { return a.first.written < b.first.written; });
  Offer offer = newest->first;
  if (newest->second)
  {
    const QMutexLocker lock(&registryMutex());
    registry().offered[offer.folder] = std::move(newest->second);
  }
  // The others' locks go back with `found`: they are offered at a later start.
  return offer;
}

void RecoveryFiles::adopt(const QString& setFolder)
{
  const QMutexLocker commit(&commitMutex());
  ++generationCounter(); // a write to the old own set in flight is dropped
  const QMutexLocker lock(&registryMutex());
  SetRegistry& sets = registry();
  if (setFolder == sets.ownFolder)
    return;
  auto it = sets.offered.find(setFolder);
  if (it == sets.offered.end())
    return;
  if (!sets.ownFolder.isEmpty())
    QDir(sets.ownFolder).removeRecursively();
  sets.ownFolder = setFolder;
  sets.ownLock = std::move(it->second); // the old own lock is released (and its file removed)
  sets.offered.erase(it);
}

void RecoveryFiles::release(const QString& setFolder)
{
  const QMutexLocker lock(&registryMutex());
  registry().offered.erase(setFolder);
}

void RecoveryFiles::discardSet(const QString& setFolder)
{
  const QMutexLocker commit(&commitMutex());
  const QMutexLocker lock(&registryMutex());
  SetRegistry& sets = registry();
  if (setFolder == sets.ownFolder)
  {
    ++generationCounter();
    prune(QDir(setFolder), {});
    return;
  }
  auto it = sets.offered.find(setFolder);
  if (it == sets.offered.end())
    return; // not taken by this process: never remove what another may hold
  QDir(setFolder).removeRecursively();
  sets.offered.erase(it);
}

bool RecoveryFiles::write(const Project& snapshot, const QString& originalPath, quint64 generation)
{
  QString lockError;
  if (!claimOwnSet(&lockError))
    throw ProjectError(lockError.toStdString());
  const QDir dir(ownFolder());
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
      // The run document in CBOR (RFC 8949), nlohmann's binary form of the same JSON value.
      const std::vector<std::uint8_t> cbor = twin::RunJson::to_cbor(
        run.result ? twin::writeRunDocument(*run.result) : twin::RunJson::object());
      writeAtomically(dir.filePath(name),
                      QByteArray(reinterpret_cast<const char*>(cbor.data()),
                                 static_cast<qsizetype>(cbor.size())));
      writtenNow << name;
    }
    run.result.reset();
    run.resultFile = name;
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
  return read(folder(), progress);
}

namespace
{
/// A run's data file of a set written by this version: the run document in CBOR.
std::shared_ptr<const twin::RunResult> runOfDocument(const QByteArray& bytes,
                                                     const RunRecord& run,
                                                     const QString& path)
{
  try
  {
    const twin::RunJson document = twin::RunJson::from_cbor(bytes.begin(), bytes.end());
    auto result = std::make_shared<const twin::RunResult>(twin::readRunDocument(document));
    if (QString::fromStdString(twin::analysisOf(*result)) != run.analysis)
      throw twin::RunDocumentError("/analysis: not the run's analysis");
    return result;
  }
  catch (const twin::RunDocumentError& e)
  {
    fail(path,
         QStringLiteral("the data of run \"%1\" is damaged").arg(run.name),
         QString::fromUtf8(e.what()));
  }
  catch (const nlohmann::json::exception&)
  {
    fail(path,
         QStringLiteral("the data of run \"%1\" is damaged").arg(run.name),
         QStringLiteral("not a run document in CBOR"));
  }
}

/// A run's data file of a set written by a build of project version 1: the run's "data" (the
/// layout of that version) as a CBOR map, converted as a project file of version 1 is
/// (ProjectVersion1.h). Its parameters stand in the set's project file at `parametersAt`.
std::shared_ptr<const twin::RunResult> runOfVersion1Data(const QByteArray& bytes,
                                                         const RunRecord& run,
                                                         const QString& path,
                                                         const QString& projectPath,
                                                         const QString& parametersAt)
{
  QCborParserError error{};
  const QCborValue value = QCborValue::fromCbor(bytes, &error);
  if (error.error != QCborError::NoError || !value.isMap())
    fail(path,
         QStringLiteral("the data of run \"%1\" is damaged").arg(run.name),
         error.error != QCborError::NoError ? error.errorString()
                                            : QStringLiteral("not a table of values"));
  try
  {
    return runResultOfVersion1(run.analysis,
                               value.toMap().toJsonObject(),
                               run.parameters,
                               Version1RunPlace{ path, QString(), projectPath, parametersAt });
  }
  catch (const ProjectError& e)
  {
    // A field of the data file: said as the other damages of a run's data are.
    const QString text = QString::fromUtf8(e.what());
    const QString prefix = path + QStringLiteral(": ");
    if (!text.startsWith(prefix))
      throw; // a parameter, in the project file
    fail(path,
         QStringLiteral("the data of run \"%1\" is damaged").arg(run.name),
         text.mid(prefix.size()));
  }
}
} // namespace

RecoveryFiles::Recovered RecoveryFiles::read(const QString& setFolder,
                                             const std::function<void(double)>& progress)
{
  const QString path = projectFileIn(setFolder);
  Recovered out;
  int version = 0;
  out.project = readProjectFile(path, true, &version);
  out.originalPath = out.project.viewSettings.value(kOriginalKey).toString();
  out.project.viewSettings.remove(kOriginalKey);
  const QDir dir(setFolder);
  auto& runs = out.project.runs;
  for (int i = 0; i < runs.size(); ++i)
  {
    if (progress)
      progress(static_cast<double>(i) / std::max<qsizetype>(runs.size(), 1));
    const QString name = runs[i].resultFile;
    if (name.isEmpty())
      continue; // result kept in the project file itself
    QFile file(dir.filePath(name));
    if (!file.open(QIODevice::ReadOnly))
      fail(file.fileName(),
           QStringLiteral("the data of run \"%1\" cannot be read").arg(runs[i].name),
           file.errorString());
    if (const QString tooLarge = fileSizeProblemOf(file, twin::kRunDocumentReadBytesPerFileByte);
        !tooLarge.isEmpty())
      fail(file.fileName(),
           QStringLiteral("the data of run \"%1\" cannot be read").arg(runs[i].name),
           tooLarge);
    const QByteArray bytes = file.readAll();
    if (version == 1)
    {
      runs[i].result = runOfVersion1Data(
        bytes, runs[i], file.fileName(), path, QStringLiteral("/runs/%1/parameters").arg(i));
      // No storage key: the next autosave writes the run anew as a run document (the file of
      // version 1 stays until that write has replaced the set's project file).
      runs[i].storageKey.clear();
    }
    else
    {
      runs[i].result = runOfDocument(bytes, runs[i], file.fileName());
      runs[i].storageKey = name.mid(4).chopped(5); // run-KEY.cbor
    }
    runs[i].resultFile.clear();
  }
  if (progress)
    progress(1.0);
  return out;
}

} // namespace rotortwin::workbench
