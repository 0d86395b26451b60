#include "workbench/LogLoader.h"

#include "io/RigLogReader.h"
#include "io/VectorTable.h"

#include <QFile>
#include <QFileInfo>
#include <QSet>

#include <cmath>

namespace rotortwin::workbench
{

io::ChannelMap channelMapFor(const LogReference& reference)
{
  io::ChannelMap map;
  map.sourcePath = reference.path.toStdString();
  for (const auto& m : reference.channels)
  {
    io::ChannelMapEntry e;
    e.channel = m.channelName.toStdString();
    if (m.role == ChannelMapping::Role::Probe)
      e.probe = m.probeName.toStdString();
    e.keyphasor = m.role == ChannelMapping::Role::Keyphasor;
    e.scale = m.scale;
    e.unit = m.unit.toStdString();
    map.entries.push_back(std::move(e));
  }
  return map;
}

io::RigLog readRawLog(const QString& path, double sampleRateHz)
{
  return readRawLog(path, sampleRateHz, io::ReadOptions{});
}

io::RigLog readRawLog(const QString& path, double sampleRateHz, const io::ReadOptions& streaming)
{
  io::ReadOptions options;
  options.progress = streaming.progress;
  options.cancel = streaming.cancel;
  options.sampleRateHz = sampleRateHz;
  options.skipUnsupported = true;
  return io::readRigLog(path.toStdString(), options);
}

LoadedLog mapLog(const io::RigLog& raw, const LogReference& reference)
{
  auto log = std::make_shared<io::RigLog>(raw);
  channelMapFor(reference).apply(*log);
  return { reference, std::move(log) };
}

LoadedLog loadLog(const LogReference& reference)
{
  return mapLog(readRawLog(reference.path, reference.sampleRateHz), reference);
}

std::optional<std::string> vectorTableLayoutOf(const QString& path)
{
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return std::nullopt;
  // The header is the first line that is not a '#' comment (io/VectorTable.h); a few kB of
  // comments at most are looked at.
  for (int lines = 0; lines < 64 && !file.atEnd(); ++lines)
  {
    const QString line = QString::fromUtf8(file.readLine(64 * 1024)).trimmed();
    if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
      continue;
    QStringList best;
    for (const QChar separator : { QLatin1Char(','), QLatin1Char(';'), QLatin1Char('\t') })
      if (const QStringList fields = line.split(separator); fields.size() > best.size())
        best = fields;
    std::vector<std::string> header;
    for (QString field : best)
    {
      field = field.trimmed();
      if (field.size() >= 2 && field.startsWith(QLatin1Char('"')) &&
          field.endsWith(QLatin1Char('"')))
        field = field.mid(1, field.size() - 2);
      header.push_back(field.toStdString());
    }
    if (const auto mapping = io::detectVectorMapping(header))
      return mapping->name;
    return std::nullopt;
  }
  return std::nullopt;
}

QString logErrorText(const std::exception& error, LogErrorPlace place)
{
  const auto* rigError = dynamic_cast<const io::RigLogError*>(&error);
  QString text = QString::fromStdString(error.what());
  if (!rigError)
    return text;
  // A table of synchronous vectors (speed, amplitude, phase per row) is no log: read as one it
  // has no time column (runup_bode.csv) or text in a number column (the feature table's file
  // names); asking for its sample rate or naming a cell would mislead.
  if (rigError->problem() != io::RigLogProblem::Truncated)
    if (const auto layout = vectorTableLayoutOf(QString::fromStdString(rigError->file())))
      return QObject::tr(
               "%1 is a table of measured 1X vectors (speed, amplitude and phase per row; "
               "RotorTwin reads it with its layout \"%2\"), not a log of samples over time, "
               "so there is nothing to import as a log and no sample rate to enter. To see "
               "the model against it, name it in the \"measurements\" list of the model file "
               "and open that model, as models/rk4-two-disk-fitted.rotor.json does with its "
               "copy of the RK 4 campaign's tables. To balance with it, "
               "choose it as a vector table in Analysis > Balancing.")
        .arg(QFileInfo(QString::fromStdString(rigError->file())).fileName(),
             QString::fromStdString(*layout));
  switch (rigError->problem())
  {
    case io::RigLogProblem::SampleRateMissing:
      text += place == LogErrorPlace::ImportPanel
                ? QObject::tr(". Enter the sample rate in the Sample rate field above.")
                : QObject::tr(". Import the file through the Import panel and enter its sample "
                              "rate there.");
      break;
    case io::RigLogProblem::Truncated:
      text += QObject::tr(". Nothing was imported; copy the file again from where it was "
                          "recorded.");
      break;
    case io::RigLogProblem::UnsupportedContent:
    case io::RigLogProblem::General:
      break;
  }
  return text;
}

QStringList mappingProblems(const LogReference& reference, const model::Rotor& rotor)
{
  QStringList problems;
  QSet<QString> usedProbes;
  int keyphasors = 0;
  for (const auto& m : reference.channels)
  {
    if (!std::isfinite(m.scale) || m.scale == 0.0)
      problems << QObject::tr("Channel %1: the scale must be a finite, non-zero number")
                    .arg(m.channelName);
    if (m.role == ChannelMapping::Role::Keyphasor)
      ++keyphasors;
    if (m.role != ChannelMapping::Role::Probe)
      continue;
    bool known = false;
    for (const auto& p : rotor.probes)
      known = known || QString::fromStdString(p.name) == m.probeName;
    if (!known)
      problems << QObject::tr("Channel %1: the model has no probe named \"%2\"")
                    .arg(m.channelName, m.probeName);
    if (usedProbes.contains(m.probeName))
      problems << QObject::tr("Channel %1: probe %2 is already mapped to another channel")
                    .arg(m.channelName, m.probeName);
    usedProbes.insert(m.probeName);
  }
  if (keyphasors > 1)
    problems << QObject::tr("Only one channel can be the keyphasor (%1 are)").arg(keyphasors);
  return problems;
}

QVector<ChannelMapping> guessMapping(const io::RigLog& raw, const model::Rotor& rotor)
{
  QVector<ChannelMapping> mapping;
  bool haveKeyphasor = false;
  for (std::size_t i = 0; i < raw.channels.size(); ++i)
  {
    const auto& c = raw.channels[i];
    ChannelMapping m;
    m.channelName = QString::fromStdString(c.name);
    m.unit = QString::fromStdString(c.unit);
    const QString lower = m.channelName.toLower();
    for (const auto& p : rotor.probes)
      if (QString::fromStdString(p.name).compare(m.channelName, Qt::CaseInsensitive) == 0)
      {
        m.role = ChannelMapping::Role::Probe;
        m.probeName = QString::fromStdString(p.name);
      }
    const bool looksLikeKeyphasor = lower == QLatin1String("kp") ||
                                    lower.startsWith(QLatin1String("key")) ||
                                    lower.startsWith(QLatin1String("tach"));
    if (m.role == ChannelMapping::Role::Unused && !haveKeyphasor &&
        ((raw.keyphasorChannel && *raw.keyphasorChannel == i) || looksLikeKeyphasor))
    {
      m.role = ChannelMapping::Role::Keyphasor;
      haveKeyphasor = true;
    }
    mapping.append(m);
  }
  return mapping;
}

} // namespace rotortwin::workbench
