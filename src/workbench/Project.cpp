#include "workbench/Project.h"

#include "model/ModelFile.h"
#include "twin/RunDocument.h"
#include "workbench/FileSizeLimit.h"
#include "workbench/JsonBridge.h"
#include "workbench/ProjectVersion1.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <cmath>

namespace rotortwin::workbench
{
namespace
{
/// Version 2: runs keep their result as a run document ("result", twin/RunDocument.h).
/// Version 1: runs kept "data" in the layout the workbench's analysis jobs wrote then.
constexpr int kProjectVersion = 2;
const QString kFormat = QStringLiteral("rotortwin-project");

[[noreturn]] void fail(const QString& fileName, const QString& path, const QString& message)
{
  throw ProjectError(
    (fileName + QStringLiteral(": ") + path + QStringLiteral(": ") + message).toStdString());
}

double finiteNumber(const QJsonObject& o,
                    const QString& key,
                    const QString& fileName,
                    const QString& path,
                    double fallback)
{
  if (!o.contains(key))
    return fallback;
  const QJsonValue v = o.value(key);
  if (!v.isDouble() || !std::isfinite(v.toDouble()))
    fail(fileName, path + QStringLiteral("/") + key, QStringLiteral("expected a finite number"));
  return v.toDouble();
}

QJsonObject mappingToJson(const ChannelMapping& m)
{
  QJsonObject o;
  o[QStringLiteral("channel")] = m.channelName;
  o[QStringLiteral("role")] = roleToString(m.role);
  if (m.role == ChannelMapping::Role::Probe)
    o[QStringLiteral("probe")] = m.probeName;
  o[QStringLiteral("unit")] = m.unit;
  o[QStringLiteral("scale")] = m.scale;
  return o;
}

ChannelMapping mappingFromJson(const QJsonObject& co, const QString& fileName, const QString& at)
{
  ChannelMapping m;
  m.channelName = co.value(QStringLiteral("channel")).toString();
  const auto role = roleFromString(co.value(QStringLiteral("role")).toString());
  if (!role)
    fail(fileName,
         at + QStringLiteral("/role"),
         QStringLiteral("expected \"probe\", \"keyphasor\" or \"unused\""));
  m.role = *role;
  m.probeName = co.value(QStringLiteral("probe")).toString();
  m.unit = co.value(QStringLiteral("unit")).toString();
  m.scale = finiteNumber(co, QStringLiteral("scale"), fileName, at, 1.0);
  return m;
}

QJsonObject logToJson(const LogReference& log)
{
  QJsonObject o;
  o[QStringLiteral("name")] = log.name;
  o[QStringLiteral("path")] = log.path;
  o[QStringLiteral("simulated")] = log.simulated;
  if (log.sampleRateHz > 0.0)
    o[QStringLiteral("sample_rate_hz")] = log.sampleRateHz;
  QJsonArray channels;
  for (const auto& m : log.channels)
    channels.append(mappingToJson(m));
  o[QStringLiteral("channels")] = channels;
  return o;
}

LogReference logFromJson(const QJsonObject& o, const QString& fileName, const QString& at)
{
  LogReference log;
  log.name = o.value(QStringLiteral("name")).toString();
  log.path = o.value(QStringLiteral("path")).toString();
  log.simulated = o.value(QStringLiteral("simulated")).toBool(false);
  log.sampleRateHz = finiteNumber(o, QStringLiteral("sample_rate_hz"), fileName, at, 0.0);
  if (log.path.isEmpty())
    fail(fileName, at + QStringLiteral("/path"), QStringLiteral("missing the log's path"));
  const QJsonArray channels = o.value(QStringLiteral("channels")).toArray();
  for (int c = 0; c < channels.size(); ++c)
    log.channels.append(mappingFromJson(
      channels.at(c).toObject(), fileName, at + QStringLiteral("/channels/%1").arg(c)));
  return log;
}

/// The numeric fields of an identified mode, shared by writing and reading.
struct ModeField
{
  const char* key;
  double IdentifiedMode::*member;
};
constexpr ModeField kModeFields[] = {
  { "natural_frequency_hz", &IdentifiedMode::naturalFrequencyHz },
  { "damping_ratio", &IdentifiedMode::dampingRatio },
  { "mass_kg", &IdentifiedMode::massKg },
  { "stiffness_n_per_m", &IdentifiedMode::stiffnessNPerM },
  { "damping_ns_per_m", &IdentifiedMode::dampingNsPerM },
};

QJsonObject modeToJson(const IdentifiedMode& m)
{
  QJsonObject o;
  o[QStringLiteral("log")] = m.logName;
  o[QStringLiteral("channel")] = m.channelName;
  for (const auto& f : kModeFields)
    o[QLatin1String(f.key)] = m.*f.member;
  return o;
}

IdentifiedMode modeFromJson(const QJsonObject& o, const QString& fileName, const QString& at)
{
  IdentifiedMode m;
  m.logName = o.value(QStringLiteral("log")).toString();
  m.channelName = o.value(QStringLiteral("channel")).toString();
  for (const auto& f : kModeFields)
    m.*f.member = finiteNumber(o, QLatin1String(f.key), fileName, at, 0.0);
  return m;
}

QJsonObject runToJson(const RunRecord& r)
{
  QJsonObject o;
  o[QStringLiteral("name")] = r.name;
  o[QStringLiteral("analysis")] = r.analysis;
  o[QStringLiteral("created_utc")] = r.createdUtc;
  o[QStringLiteral("parameters")] = r.parameters;
  if (r.result)
    o[QStringLiteral("result")] = toQtJson(twin::writeRunDocument(*r.result));
  else
    o[QStringLiteral("result_file")] = r.resultFile;
  return o;
}

/// The run document of a project run; a RunDocumentError becomes a ProjectError naming the
/// file and the field below `at`.
std::shared_ptr<const twin::RunResult> resultOf(const QJsonValue& document,
                                                const QString& analysis,
                                                const QString& fileName,
                                                const QString& at)
{
  try
  {
    auto result =
      std::make_shared<const twin::RunResult>(twin::readRunDocument(fromQtJson(document)));
    if (QString::fromStdString(twin::analysisOf(*result)) != analysis)
      fail(fileName,
           at + QStringLiteral("/analysis"),
           QStringLiteral("the run is \"%1\" but its result is \"%2\"")
             .arg(analysis, QString::fromStdString(twin::analysisOf(*result))));
    return result;
  }
  catch (const twin::RunDocumentError& e)
  {
    // The document's paths start with "/" at the document.
    throw ProjectError((fileName + QStringLiteral(": ") + at).toStdString() + e.what());
  }
}

RunRecord runFromJson(const QJsonObject& o,
                      int version,
                      bool resultFilesAllowed,
                      const QString& fileName,
                      const QString& at)
{
  RunRecord r;
  r.name = o.value(QStringLiteral("name")).toString();
  r.analysis = o.value(QStringLiteral("analysis")).toString();
  r.createdUtc = o.value(QStringLiteral("created_utc")).toString();
  r.parameters = o.value(QStringLiteral("parameters")).toObject();
  if (r.analysis.isEmpty())
    fail(fileName, at + QStringLiteral("/analysis"), QStringLiteral("missing the analysis type"));
  if (version == 1)
  {
    // A recovery set written by a build of version 1 kept each run's data in a file of its
    // own, named by the data's one key (RecoveryFiles reads and converts it).
    const QJsonObject data = o.value(QStringLiteral("data")).toObject();
    if (resultFilesAllowed && data.size() == 1 &&
        data.value(QStringLiteral("recovery_data_file")).isString())
    {
      r.resultFile = data.value(QStringLiteral("recovery_data_file")).toString();
      return r;
    }
    r.result = runResultOfVersion1(r.analysis,
                                   o.value(QStringLiteral("data")).toObject(),
                                   r.parameters,
                                   fileName,
                                   at + QStringLiteral("/data"));
    return r;
  }
  if (resultFilesAllowed && o.value(QStringLiteral("result_file")).isString() &&
      !o.contains(QStringLiteral("result")))
  {
    r.resultFile = o.value(QStringLiteral("result_file")).toString();
    return r;
  }
  if (!o.contains(QStringLiteral("result")))
    fail(fileName, at + QStringLiteral("/result"), QStringLiteral("missing the run's result"));
  r.result = resultOf(
    o.value(QStringLiteral("result")), r.analysis, fileName, at + QStringLiteral("/result"));
  return r;
}

} // namespace

QString roleToString(ChannelMapping::Role role)
{
  switch (role)
  {
    case ChannelMapping::Role::Probe:
      return QStringLiteral("probe");
    case ChannelMapping::Role::Keyphasor:
      return QStringLiteral("keyphasor");
    case ChannelMapping::Role::Unused:
      break;
  }
  return QStringLiteral("unused");
}

std::optional<ChannelMapping::Role> roleFromString(const QString& text)
{
  if (text == QLatin1String("probe"))
    return ChannelMapping::Role::Probe;
  if (text == QLatin1String("keyphasor"))
    return ChannelMapping::Role::Keyphasor;
  if (text == QLatin1String("unused"))
    return ChannelMapping::Role::Unused;
  return std::nullopt;
}

QByteArray writeProjectJson(const Project& project)
{
  QJsonObject root;
  root[QStringLiteral("format")] = kFormat;
  root[QStringLiteral("version")] = kProjectVersion;
  root[QStringLiteral("model_source")] = project.modelSourcePath;
  const std::string modelText = model::writeModelJson(project.rotor);
  root[QStringLiteral("model")] =
    QJsonDocument::fromJson(QByteArray::fromStdString(modelText)).object();

  QJsonArray logs, modes, runs;
  for (const auto& log : project.logs)
    logs.append(logToJson(log));
  for (const auto& m : project.modes)
    modes.append(modeToJson(m));
  for (const auto& r : project.runs)
    runs.append(runToJson(r));
  root[QStringLiteral("logs")] = logs;
  root[QStringLiteral("identified_modes")] = modes;
  root[QStringLiteral("runs")] = runs;
  root[QStringLiteral("view_settings")] = project.viewSettings;
  if (!project.balancing.isEmpty())
    root[QStringLiteral("balancing")] = project.balancing;
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

RunRecord runRecordOf(twin::RunResult result)
{
  RunRecord r;
  r.analysis = QString::fromStdString(twin::analysisOf(result));
  r.result = std::make_shared<const twin::RunResult>(std::move(result));
  return r;
}

Project readProjectJson(const QByteArray& json,
                        const QString& fileName,
                        bool resultFilesAllowed,
                        int* versionRead)
{
  QJsonParseError parseError{};
  const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
  if (parseError.error != QJsonParseError::NoError)
  {
    // Name the line of the offset so the user can find it in an editor.
    const int line = json.left(parseError.offset).count('\n') + 1;
    fail(fileName, QStringLiteral("line %1").arg(line), parseError.errorString());
  }
  if (!doc.isObject())
    fail(fileName, QStringLiteral("/"), QStringLiteral("expected a JSON object"));
  const QJsonObject root = doc.object();
  if (root.value(QStringLiteral("format")).toString() != kFormat)
    fail(fileName,
         QStringLiteral("/format"),
         QStringLiteral("expected \"%1\" (is this a project file?)").arg(kFormat));
  const int version = root.value(QStringLiteral("version")).toInt(-1);
  if (version != kProjectVersion && version != 1)
    fail(fileName,
         QStringLiteral("/version"),
         QStringLiteral("unsupported version %1 (this program reads 1 and %2)")
           .arg(version)
           .arg(kProjectVersion));
  if (versionRead)
    *versionRead = version;

  Project p;
  p.modelSourcePath = root.value(QStringLiteral("model_source")).toString();
  if (!root.value(QStringLiteral("model")).isObject())
    fail(fileName, QStringLiteral("/model"), QStringLiteral("missing the embedded model"));
  const QByteArray modelText =
    QJsonDocument(root.value(QStringLiteral("model")).toObject()).toJson(QJsonDocument::Compact);
  try
  {
    p.rotor = model::readModelJson(modelText.toStdString(),
                                   (fileName + QStringLiteral(" (embedded model)")).toStdString());
  }
  catch (const model::ModelError& e)
  {
    throw ProjectError(e.what());
  }

  const QJsonArray logs = root.value(QStringLiteral("logs")).toArray();
  for (int i = 0; i < logs.size(); ++i)
    p.logs.append(logFromJson(logs.at(i).toObject(), fileName, QStringLiteral("/logs/%1").arg(i)));
  const QJsonArray modes = root.value(QStringLiteral("identified_modes")).toArray();
  for (int i = 0; i < modes.size(); ++i)
    p.modes.append(modeFromJson(
      modes.at(i).toObject(), fileName, QStringLiteral("/identified_modes/%1").arg(i)));
  const QJsonArray runs = root.value(QStringLiteral("runs")).toArray();
  for (int i = 0; i < runs.size(); ++i)
    p.runs.append(runFromJson(runs.at(i).toObject(),
                              version,
                              resultFilesAllowed,
                              fileName,
                              QStringLiteral("/runs/%1").arg(i)));
  p.viewSettings = root.value(QStringLiteral("view_settings")).toObject();
  p.balancing = root.value(QStringLiteral("balancing")).toObject();
  return p;
}

Project readProjectFile(const QString& path, bool resultFilesAllowed, int* versionRead)
{
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw ProjectError(
      (path + QStringLiteral(": cannot open: ") + file.errorString()).toStdString());
  refuseWhatCannotBeHeld(file, projectReadBytesPerFileByte());
  return readProjectJson(file.readAll(), path, resultFilesAllowed, versionRead);
}

RunRecord readRunDocumentFile(const QString& path, const QString& name)
{
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw ProjectError(
      (path + QStringLiteral(": cannot open: ") + file.errorString()).toStdString());
  refuseWhatCannotBeHeld(file, twin::kRunDocumentReadBytesPerFileByte);
  try
  {
    RunRecord r =
      runRecordOf(twin::readRunDocumentText(file.readAll().toStdString(), path.toStdString()));
    r.name = name;
    r.createdUtc = QFileInfo(path).lastModified().toUTC().toString(Qt::ISODate);
    return r;
  }
  catch (const twin::RunDocumentError& e)
  {
    throw ProjectError(e.what());
  }
}

QByteArray runDocumentJson(const RunRecord& run)
{
  if (!run.result)
    return {};
  return QByteArray::fromStdString(twin::writeRunDocument(*run.result).dump(2) + "\n");
}

bool writeProjectFile(const Project& project, const QString& path, const std::atomic<bool>* cancel)
{
  const QByteArray bytes = writeProjectJson(project);
  if (cancel && cancel->load())
    return false;
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    throw ProjectError(
      (path + QStringLiteral(": cannot write: ") + file.errorString()).toStdString());
  if (file.write(bytes) != bytes.size())
  {
    file.cancelWriting();
    throw ProjectError(
      (path + QStringLiteral(": write failed: ") + file.errorString()).toStdString());
  }
  if (cancel && cancel->load())
  {
    file.cancelWriting();
    return false;
  }
  if (!file.commit())
    throw ProjectError(
      (path + QStringLiteral(": could not replace the file: ") + file.errorString()).toStdString());
  return true;
}

} // namespace rotortwin::workbench
