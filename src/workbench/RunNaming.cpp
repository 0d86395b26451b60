#include "workbench/RunNaming.h"

#include <QCoreApplication>
#include <QHash>
#include <QJsonArray>
#include <QRegularExpression>

#include <algorithm>

namespace rotortwin::workbench
{
namespace
{
QString shortAnalysisName(const QString& analysis)
{
  if (analysis == QLatin1String("unbalance"))
    return QCoreApplication::translate("RunNaming", "Unbalance");
  if (analysis == QLatin1String("speed-control"))
    return QCoreApplication::translate("RunNaming", "Time response");
  if (analysis == QLatin1String("time-response"))
    return QCoreApplication::translate("RunNaming", "Constant-speed response");
  if (analysis == QLatin1String("modes"))
    return QCoreApplication::translate("RunNaming", "Modes");
  if (analysis == QLatin1String("campbell"))
    return QCoreApplication::translate("RunNaming", "Campbell");
  if (analysis == QLatin1String("critical-speeds"))
    return QCoreApplication::translate("RunNaming", "Critical speeds");
  return analysis;
}

/// The run settings as the simulation panel labels them, with their units.
QString settingLabel(const QString& key)
{
  static const QHash<QString, QString> kLabels = {
    { QStringLiteral("speed_from_rpm"), QStringLiteral("from [rpm]") },
    { QStringLiteral("speed_to_rpm"), QStringLiteral("to [rpm]") },
    { QStringLiteral("speed_count"), QStringLiteral("speeds") },
    { QStringLiteral("operating_speed_rpm"), QStringLiteral("operating speed [rpm]") },
    { QStringLiteral("mode_count"), QStringLiteral("modes") },
    { QStringLiteral("constant_speed_rpm"), QStringLiteral("constant speed [rpm]") },
    { QStringLiteral("ramp_from_rpm"), QStringLiteral("ramp from [rpm]") },
    { QStringLiteral("ramp_to_rpm"), QStringLiteral("ramp to [rpm]") },
    { QStringLiteral("ramp_duration_s"), QStringLiteral("ramp [s]") },
    { QStringLiteral("kp_nms_per_rad"), QStringLiteral("Kp [N m s/rad]") },
    { QStringLiteral("ki_nm_per_rad"), QStringLiteral("Ki [N m/rad]") },
    { QStringLiteral("duration_s"), QStringLiteral("duration [s]") },
    { QStringLiteral("sample_rate_hz"), QStringLiteral("rate [Hz]") },
    { QStringLiteral("gravity"), QStringLiteral("weight") },
    { QStringLiteral("crack"), QStringLiteral("crack") },
    { QStringLiteral("crack_position_m"), QStringLiteral("crack at [m]") },
    { QStringLiteral("crack_depth_ratio"), QStringLiteral("crack a/D") },
  };
  return kLabels.value(key);
}
} // namespace

QJsonObject runInputs(const model::Rotor& rotor, const QJsonObject& parameters)
{
  // QJsonObject sorts its keys; the order of the list below is kept in "order" so the first
  // difference found is the one a user changes most (bearings, then disks, unbalances,
  // settings).
  QJsonObject values;
  QJsonArray order;
  auto put = [&](const QString& key, const QJsonValue& value)
  {
    values[key] = value;
    order.append(key);
  };
  for (const auto& b : rotor.bearings)
  {
    if (b.coefficients.empty())
      continue;
    const QString n = QString::fromStdString(b.name);
    const auto& c = b.coefficients.front();
    put(n + QStringLiteral(" kxx [N/m]"), c.kxxNPerM);
    put(n + QStringLiteral(" kyy [N/m]"), c.kyyNPerM);
    put(n + QStringLiteral(" kxy [N/m]"), c.kxyNPerM);
    put(n + QStringLiteral(" kyx [N/m]"), c.kyxNPerM);
    put(n + QStringLiteral(" cxx [N s/m]"), c.cxxNsPerM);
    put(n + QStringLiteral(" cyy [N s/m]"), c.cyyNsPerM);
    put(n + QStringLiteral(" kθx [N m/rad]"), c.kRotXNmPerRad);
    put(n + QStringLiteral(" kθy [N m/rad]"), c.kRotYNmPerRad);
    if (b.coefficients.size() > 1)
      put(n + QStringLiteral(" table points"), static_cast<int>(b.coefficients.size()));
  }
  for (const auto& d : rotor.disks)
  {
    const QString n = QString::fromStdString(d.name);
    put(n + QStringLiteral(" m [kg]"), d.massKg);
    put(n + QStringLiteral(" Ip [kg m²]"), d.polarInertiaKgM2);
    put(n + QStringLiteral(" Id [kg m²]"), d.diametralInertiaKgM2);
    put(n + QStringLiteral(" z [m]"), d.positionM);
  }
  for (const auto& u : rotor.unbalances)
  {
    const QString n = QString::fromStdString(u.name);
    put(n + QStringLiteral(" m e [kg m]"), u.magnitudeKgM);
    put(n + QStringLiteral(" phase [°]"), u.phaseDeg);
  }
  for (auto it = parameters.begin(); it != parameters.end(); ++it)
  {
    const QString label = settingLabel(it.key());
    if (!label.isEmpty())
      put(label, it.value());
  }
  QJsonObject out;
  out[QStringLiteral("values")] = values;
  out[QStringLiteral("order")] = order;
  return out;
}

QString firstDifference(const QJsonObject& before, const QJsonObject& now)
{
  const QJsonObject a = before.value(QStringLiteral("values")).toObject();
  const QJsonObject b = now.value(QStringLiteral("values")).toObject();
  static const QRegularExpression kUnit(QStringLiteral("^(.*) \\[(.*)\\]$"));
  for (const QJsonValue& k : now.value(QStringLiteral("order")).toArray())
  {
    const QString key = k.toString();
    if (a.value(key) == b.value(key))
      continue;
    const QJsonValue v = b.value(key);
    const QString value = v.isDouble() ? QString::number(v.toDouble(), 'g', 4)
                          : v.isBool() ? (v.toBool() ? QStringLiteral("on") : QStringLiteral("off"))
                                       : v.toString();
    const auto m = kUnit.match(key);
    return m.hasMatch() ? QStringLiteral("%1 %2 %3").arg(m.captured(1), value, m.captured(2))
                        : QStringLiteral("%1 %2").arg(key, value);
  }
  return QString();
}

QString distinctRunName(const QVector<RunRecord>& runs,
                        const QString& analysis,
                        const QJsonObject& inputs,
                        const QDateTime& finishedLocal)
{
  // A number above every number a run name already carries, so a deleted run's number is not
  // given again.
  static const QRegularExpression kNumber(QStringLiteral("#(\\d+)"));
  int number = runs.size();
  const RunRecord* previous = nullptr;
  for (const RunRecord& r : runs)
  {
    auto it = kNumber.globalMatch(r.name);
    while (it.hasNext())
      number = std::max(number, it.next().captured(1).toInt());
    if (r.analysis == analysis)
      previous = &r;
  }
  QStringList detail;
  if (previous)
  {
    const QString diff =
      firstDifference(previous->parameters.value(QLatin1String(kRunInputsKey)).toObject(), inputs);
    if (!diff.isEmpty())
      detail << diff;
  }
  detail << finishedLocal.toString(QStringLiteral("HH:mm:ss"));
  return QStringLiteral("%1 #%2 (%3)")
    .arg(shortAnalysisName(analysis))
    .arg(number + 1)
    .arg(detail.join(QStringLiteral(", ")));
}

} // namespace rotortwin::workbench
