#include "workbench/ProjectVersion1.h"

#include "core/Conventions.h"
#include "twin/RunDocument.h"
#include "workbench/JsonBridge.h"
#include "workbench/Project.h"

#include <QJsonArray>

#include <cmath>
#include <limits>

namespace rotortwin::workbench
{
namespace
{
constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

/// The value at `key`, or the ProjectError naming it.
const QJsonValue required(const QJsonObject& o,
                          const char* key,
                          const QString& fileName,
                          const QString& at)
{
  if (!o.contains(QLatin1String(key)))
    throw ProjectError((fileName + QStringLiteral(": ") + at + QStringLiteral("/") +
                        QLatin1String(key) + QStringLiteral(": missing"))
                         .toStdString());
  return o.value(QLatin1String(key));
}

QJsonValue logDecrementOf(const QJsonValue& dampingRatio, bool overdamped)
{
  const double zeta = dampingRatio.toDouble(kUnknown);
  if (overdamped || zeta >= 1.0 || !std::isfinite(zeta))
    return QJsonValue(QJsonValue::Null); // +infinity (overdamped) or unknown
  return kTwoPi * zeta / std::sqrt(1.0 - zeta * zeta);
}

QJsonArray unknownPerSpeed(qsizetype count)
{
  QJsonArray a;
  for (qsizetype i = 0; i < count; ++i)
    a.append(QJsonValue(QJsonValue::Null));
  return a;
}

/// Version 1's critical speeds (label, speed_rpm, frequency_hz, order, mode, whirl,
/// damping_ratio) in today's fields.
QJsonArray criticalSpeeds(const QJsonObject& data, const QString& fileName, const QString& at)
{
  QJsonArray out;
  const QJsonArray list = required(data, "critical_speeds", fileName, at).toArray();
  for (qsizetype i = 0; i < list.size(); ++i)
  {
    const QJsonObject c = list.at(i).toObject();
    const QString here = at + QStringLiteral("/critical_speeds/%1").arg(i);
    out.append(QJsonObject{
      { QStringLiteral("speed_rpm"), required(c, "speed_rpm", fileName, here) },
      { QStringLiteral("order"), required(c, "order", fileName, here) },
      { QStringLiteral("mode"), required(c, "mode", fileName, here) },
      { QStringLiteral("whirl"), required(c, "whirl", fileName, here) },
      { QStringLiteral("damped_frequency_hz"), required(c, "frequency_hz", fileName, here) },
      { QStringLiteral("damping_ratio"), required(c, "damping_ratio", fileName, here) },
      { QStringLiteral("log_dec"),
        logDecrementOf(c.value(QStringLiteral("damping_ratio")), false) },
      { QStringLiteral("refined_on_full_model"), QJsonValue(QJsonValue::Null) } });
  }
  return out;
}

QJsonArray speedsOf(const QJsonArray& critical)
{
  QJsonArray out;
  for (const auto& c : critical)
    out.append(c.toObject().value(QStringLiteral("speed_rpm")));
  return out;
}

QJsonObject modesOfVersion1(const QJsonObject& data, const QString& fileName, const QString& at)
{
  QJsonObject d = data;
  const QJsonArray nodes = required(data, "node_positions_m", fileName, at).toArray();
  d[QStringLiteral("solver")] = QStringLiteral("reduced");
  d[QStringLiteral("dofs")] = 4 * nodes.size();
  QJsonArray modes;
  const QJsonArray old = required(data, "modes", fileName, at).toArray();
  for (qsizetype i = 0; i < old.size(); ++i)
  {
    QJsonObject m = old.at(i).toObject();
    const QString here = at + QStringLiteral("/modes/%1").arg(i);
    const double fn = required(m, "natural_frequency_hz", fileName, here).toDouble(kUnknown);
    const double fd = required(m, "damped_frequency_hz", fileName, here).toDouble(kUnknown);
    const double zeta = required(m, "damping_ratio", fileName, here).toDouble(kUnknown);
    const bool overdamped = required(m, "overdamped", fileName, here).toBool();
    m.remove(QStringLiteral("natural_frequency_hz"));
    m[QStringLiteral("mode")] = i + 1;
    m[QStringLiteral("frequency_hz")] = fn;
    m[QStringLiteral("rigid_body")] = fn < 0.01;
    m[QStringLiteral("log_dec")] = logDecrementOf(zeta, overdamped);
    m[QStringLiteral("whirl_index")] = QJsonValue(QJsonValue::Null);
    const double wn = kTwoPi * fn;
    m[QStringLiteral("eigenvalue")] =
      overdamped ? QJsonArray{ -wn, 0.0 } : QJsonArray{ -zeta * wn, kTwoPi * fd };
    modes.append(m);
  }
  d[QStringLiteral("modes")] = modes;
  return d;
}

QJsonObject campbellOfVersion1(const QJsonObject& data, const QString& fileName, const QString& at)
{
  QJsonObject d;
  const QJsonArray speeds = required(data, "speeds_rpm", fileName, at).toArray();
  d[QStringLiteral("speeds_rpm")] = speeds;
  d[QStringLiteral("orders")] = QJsonArray{ 1, 2 };
  QJsonArray tracks;
  const QJsonArray curves = required(data, "curves", fileName, at).toArray();
  for (qsizetype t = 0; t < curves.size(); ++t)
  {
    const QJsonObject c = curves.at(t).toObject();
    const QString here = at + QStringLiteral("/curves/%1").arg(t);
    const QJsonValue whirl = required(c, "whirl", fileName, here);
    QJsonArray whirls;
    for (qsizetype s = 0; s < speeds.size(); ++s)
      whirls.append(whirl);
    tracks.append(QJsonObject{
      { QStringLiteral("mode"), t + 1 },
      { QStringLiteral("whirl"), whirl },
      { QStringLiteral("frequency_hz"), unknownPerSpeed(speeds.size()) },
      { QStringLiteral("damped_frequency_hz"), required(c, "frequency_hz", fileName, here) },
      { QStringLiteral("damping_ratio"), unknownPerSpeed(speeds.size()) },
      { QStringLiteral("log_dec"), unknownPerSpeed(speeds.size()) },
      { QStringLiteral("whirl_per_speed"), whirls } });
  }
  d[QStringLiteral("modes")] = tracks;
  const QJsonArray critical = criticalSpeeds(data, fileName, at);
  d[QStringLiteral("critical_speeds")] = critical;
  d[QStringLiteral("critical_speeds_rpm")] = speedsOf(critical);
  d[QStringLiteral("compute_ms")] = required(data, "compute_ms", fileName, at);
  return d;
}

QJsonObject criticalSpeedsOfVersion1(const QJsonObject& data,
                                     const QJsonObject& parameters,
                                     const Version1RunPlace& place)
{
  const QString& fileName = place.dataFile;
  const QString& at = place.dataAt;
  QJsonObject d;
  d[QStringLiteral("min_rpm")] =
    required(parameters, "speed_from_rpm", place.parametersFile, place.parametersAt);
  d[QStringLiteral("max_rpm")] =
    required(parameters, "speed_to_rpm", place.parametersFile, place.parametersAt);
  d[QStringLiteral("orders")] = QJsonArray{ 1, 2 };
  const QJsonArray critical = criticalSpeeds(data, fileName, at);
  d[QStringLiteral("critical_speeds")] = critical;
  d[QStringLiteral("critical_speeds_rpm")] = speedsOf(critical);
  d[QStringLiteral("compute_ms")] = required(data, "compute_ms", fileName, at);
  return d;
}
} // namespace

std::shared_ptr<const twin::RunResult> runResultOfVersion1(const QString& analysis,
                                                           const QJsonObject& data,
                                                           const QJsonObject& parameters,
                                                           const QString& fileName,
                                                           const QString& at)
{
  const QString parametersAt =
    (at.endsWith(QStringLiteral("/data")) ? at.chopped(QStringLiteral("/data").size()) : at) +
    QStringLiteral("/parameters");
  return runResultOfVersion1(
    analysis, data, parameters, Version1RunPlace{ fileName, at, fileName, parametersAt });
}

std::shared_ptr<const twin::RunResult> runResultOfVersion1(const QString& analysis,
                                                           const QJsonObject& data,
                                                           const QJsonObject& parameters,
                                                           const Version1RunPlace& place)
{
  const QString& fileName = place.dataFile;
  const QString& at = place.dataAt;
  QJsonObject fields = data;
  if (analysis == QLatin1String("modes"))
    fields = modesOfVersion1(data, fileName, at);
  else if (analysis == QLatin1String("campbell"))
    fields = campbellOfVersion1(data, fileName, at);
  else if (analysis == QLatin1String("critical-speeds"))
    fields = criticalSpeedsOfVersion1(data, parameters, place);
  try
  {
    return std::make_shared<const twin::RunResult>(
      twin::readRunFields(analysis.toStdString(), fromQtJson(fields), std::string()));
  }
  catch (const twin::RunDocumentError& e)
  {
    throw ProjectError((fileName + QStringLiteral(": ") + at).toStdString() + e.what());
  }
}

} // namespace rotortwin::workbench
