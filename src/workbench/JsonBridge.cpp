#include "workbench/JsonBridge.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <cstdint>

namespace rotortwin::workbench
{

QJsonValue toQtJson(const twin::RunJson& value)
{
  switch (value.type())
  {
    case twin::RunJson::value_t::object:
    {
      QJsonObject o;
      for (auto it = value.begin(); it != value.end(); ++it)
        o.insert(QString::fromStdString(it.key()), toQtJson(it.value()));
      return o;
    }
    case twin::RunJson::value_t::array:
    {
      QJsonArray a;
      for (const auto& e : value)
        a.append(toQtJson(e));
      return a;
    }
    case twin::RunJson::value_t::string:
      return QString::fromStdString(value.get_ref<const std::string&>());
    case twin::RunJson::value_t::boolean:
      return value.get<bool>();
    case twin::RunJson::value_t::number_integer:
      return static_cast<qint64>(value.get<std::int64_t>());
    case twin::RunJson::value_t::number_unsigned:
    {
      const auto u = value.get<std::uint64_t>();
      return u <= static_cast<std::uint64_t>(INT64_MAX) ? QJsonValue(static_cast<qint64>(u))
                                                        : QJsonValue(static_cast<double>(u));
    }
    case twin::RunJson::value_t::number_float:
    {
      const double d = value.get<double>();
      return std::isfinite(d) ? QJsonValue(d) : QJsonValue(QJsonValue::Null);
    }
    default:
      return QJsonValue(QJsonValue::Null);
  }
}

twin::RunJson fromQtJson(const QJsonValue& value)
{
  switch (value.type())
  {
    case QJsonValue::Object:
    {
      twin::RunJson o = twin::RunJson::object();
      const QJsonObject object = value.toObject();
      for (auto it = object.begin(); it != object.end(); ++it)
        o[it.key().toStdString()] = fromQtJson(it.value());
      return o;
    }
    case QJsonValue::Array:
    {
      twin::RunJson a = twin::RunJson::array();
      for (const auto& e : value.toArray())
        a.push_back(fromQtJson(e));
      return a;
    }
    case QJsonValue::String:
      return value.toString().toStdString();
    case QJsonValue::Bool:
      return value.toBool();
    case QJsonValue::Double:
      return value.toDouble();
    default:
      return nullptr;
  }
}

} // namespace rotortwin::workbench
