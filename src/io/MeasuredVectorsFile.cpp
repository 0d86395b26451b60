// The JSON library's type and range errors carry the JSON pointer of the value at fault, which
// model::plainJsonError puts into words (see ChannelMap.cpp).
#define JSON_DIAGNOSTICS 1

#include "io/MeasuredVectorsFile.h"

#include "io/FileText.h"
#include "io/JsonSideFile.h"
#include "io/RigLogError.h"
#include "model/JsonErrorText.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

namespace rotortwin::io
{

namespace
{
using nlohmann::json;

[[noreturn]] void fail(const std::string& file, const std::string& pointer, const std::string& what)
{
  throw RigLogError(file, pointer + ": " + what);
}

/// "a string", "true or false", ... as model::plainJsonError words the library's type names.
std::string kindOf(const json& x)
{
  if (x.is_array() || x.is_object())
    return std::string("an ") + x.type_name();
  if (x.is_null())
    return "null";
  if (x.is_boolean())
    return "true or false";
  return std::string("a ") + x.type_name();
}

double finiteNumber(const json& v,
                    const char* key,
                    const std::string& file,
                    const std::string& at,
                    bool required,
                    double fallback)
{
  if (!v.contains(key))
  {
    if (required)
      fail(file, at, std::string("missing \"") + key + "\"");
    return fallback;
  }
  const json& x = v[key];
  if (!x.is_number())
    fail(file, at + "/" + key, "must be a number, not " + kindOf(x));
  const double d = x.get<double>();
  if (!std::isfinite(d))
    fail(file, at + "/" + key, "must be finite");
  return d;
}

std::vector<MeasuredVectorEntry> entriesOf(const json& doc, const std::string& file)
{
  if (!doc.is_object())
    fail(file, "/", "expected a JSON object with \"vectors\"");
  if (!doc.contains("vectors") || !doc["vectors"].is_array())
    fail(file, "/vectors", "missing, or not a list of vectors");
  const json& list = doc["vectors"];
  if (list.empty())
    fail(file, "/vectors", "no vectors");
  std::vector<MeasuredVectorEntry> out;
  out.reserve(list.size());
  for (std::size_t k = 0; k < list.size(); ++k)
  {
    const json& v = list[k];
    MeasuredVectorEntry e;
    e.pointer = "/vectors/" + std::to_string(k);
    if (!v.is_object())
      fail(file, e.pointer, "expected an object with speed_rpm, probe and amplitude_m");
    e.speedRpm = finiteNumber(v, "speed_rpm", file, e.pointer, true, 0.0);
    if (e.speedRpm < 0.0)
      fail(file, e.pointer + "/speed_rpm", "must not be negative");
    const double order = finiteNumber(v, "order", file, e.pointer, false, 1.0);
    if (order < 1.0 || order > 1000.0 || order != std::floor(order))
      fail(file, e.pointer + "/order", "must be a whole number from 1 to 1000");
    e.order = static_cast<int>(order);
    if (!v.contains("probe") || !v["probe"].is_string() || v["probe"].get<std::string>().empty())
      fail(file, e.pointer + "/probe", "must be the probe's name");
    e.probe = v["probe"].get<std::string>();
    e.amplitudeM = finiteNumber(v, "amplitude_m", file, e.pointer, true, 0.0);
    if (e.amplitudeM < 0.0)
      fail(file, e.pointer + "/amplitude_m", "must not be negative (zero-to-peak amplitude)");
    e.phaseLagDeg = finiteNumber(v, "phase_deg", file, e.pointer, false, 0.0);
    out.push_back(std::move(e));
  }
  return out;
}
} // namespace

std::vector<MeasuredVectorEntry> parseMeasuredVectors(std::string_view jsonText,
                                                      const std::string& fileName)
{
  const json doc = parseJsonSideFile<json>(jsonText, fileName);
  try
  {
    return entriesOf(doc, fileName);
  }
  catch (const json::exception& e)
  {
    throw RigLogError(fileName, model::plainJsonError(e.what(), jsonText));
  }
}

std::vector<MeasuredVectorEntry> readMeasuredVectors(const std::string& path)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw RigLogError(path, "is a folder, not a vectors file");
  return parseMeasuredVectors(readWholeFile(path), path);
}

} // namespace rotortwin::io
