#include "workbench/LogLoader.h"

#include "io/RigLogReader.h"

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

QString logErrorText(const std::exception& error, LogErrorPlace place)
{
  const auto* rigError = dynamic_cast<const io::RigLogError*>(&error);
  QString text = QString::fromStdString(error.what());
  if (!rigError)
    return text;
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
