#include "sim/balancing/BalancingCalibration.h"

#include "model/JsonErrorText.h"
#include "model/JsonParse.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace rotortwin::sim::balancing
{

namespace
{
using nlohmann::ordered_json;
using Complex = std::complex<double>;

ordered_json complexJson(Complex v)
{
  return ordered_json::array({ v.real(), v.imag() });
}

[[noreturn]] void fail(const std::string& file, const std::string& what)
{
  throw std::runtime_error(file + ": " + what);
}

Complex complexOf(const nlohmann::json& j, const std::string& file, const std::string& where)
{
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    fail(file, where + " is not a pair [real, imaginary] of numbers");
  const Complex v(j[0].get<double>(), j[1].get<double>());
  if (!std::isfinite(v.real()) || !std::isfinite(v.imag()))
    fail(file, where + " is not finite");
  return v;
}
} // namespace

std::string calibrationPathFor(const std::string& modelPath)
{
  const std::string suffix = ".rotor.json";
  if (modelPath.size() > suffix.size() &&
      modelPath.compare(modelPath.size() - suffix.size(), suffix.size(), suffix) == 0)
    return modelPath.substr(0, modelPath.size() - suffix.size()) + ".balancing.json";
  return modelPath + ".balancing.json";
}

std::string writeCalibrationJson(const BalancingCalibration& c)
{
  ordered_json j;
  j["format"] = "rotortwin-balancing-calibration";
  j["version"] = 1;
  j["source"] = c.source;
  j["notes"] = c.notes;
  j["frame"] = { { "angle_sense", toString(c.frame.sense) },
                 { "keyphasor_offset_deg", c.frame.keyphasorOffsetDeg } };
  j["default_method"] = c.defaultMethod;
  const InfluenceMatrix* first = c.matrices.empty() ? nullptr : &c.matrices.begin()->second;
  j["planes"] = first ? first->planes : std::vector<std::string>{};
  ordered_json channels = ordered_json::array();
  if (first)
    for (const auto& ch : first->channels)
      channels.push_back({ { "probe", ch.probe }, { "speed_rpm", ch.speedRpm } });
  j["channels"] = channels;
  ordered_json matrices = ordered_json::object();
  for (const auto& [name, m] : c.matrices)
  {
    ordered_json coeff = ordered_json::array(), ref = ordered_json::array(),
                 sigma = ordered_json::array();
    for (Eigen::Index i = 0; i < m.coefficients.rows(); ++i)
    {
      ordered_json row = ordered_json::array();
      for (Eigen::Index d = 0; d < m.coefficients.cols(); ++d)
        row.push_back(complexJson(m.coefficients(i, d)));
      coeff.push_back(row);
      ref.push_back(complexJson(m.referenceM(i)));
      if (std::isfinite(m.sigmaM(i)))
        sigma.push_back(m.sigmaM(i));
      else
        sigma.push_back(nullptr);
    }
    matrices[name] = { { "coefficients_m_per_kg_m", coeff },
                       { "reference_m", ref },
                       { "sigma_m", sigma },
                       { "runs_used", m.runsUsed } };
  }
  j["matrices"] = matrices;
  return j.dump(2) + "\n";
}

BalancingCalibration readCalibrationJson(const std::string& text, const std::string& file)
{
  const nlohmann::json j = model::parseJsonOrFail<nlohmann::json>(
    text,
    [&file](const model::JsonParseFailure& f)
    {
      // Not a syntax error: a number too large for a double, the library's out_of_range.
      fail(file, f.syntax ? "not a JSON file (" + f.message + ")" : f.message);
    });
  if (!j.is_object() || j.value("format", "") != "rotortwin-balancing-calibration")
    fail(file, "not a RotorTwin balancing calibration (field 'format')");
  BalancingCalibration c;
  c.source = j.value("source", "");
  if (j.contains("notes") && j["notes"].is_array())
    for (const auto& n : j["notes"])
      if (n.is_string())
        c.notes.push_back(n.get<std::string>());
  if (!j.contains("frame") || !j["frame"].is_object())
    fail(file, "field 'frame' is missing");
  try
  {
    c.frame.sense = parseAngleSense(j["frame"].value("angle_sense", ""));
  }
  catch (const std::invalid_argument& e)
  {
    fail(file, std::string("field 'frame/angle_sense': ") + e.what());
  }
  if (!j["frame"].contains("keyphasor_offset_deg") ||
      !j["frame"]["keyphasor_offset_deg"].is_number())
    fail(file, "field 'frame/keyphasor_offset_deg' is not a number");
  c.frame.keyphasorOffsetDeg = j["frame"]["keyphasor_offset_deg"].get<double>();
  c.defaultMethod = j.value("default_method", "icm");
  std::vector<std::string> planes;
  if (!j.contains("planes") || !j["planes"].is_array())
    fail(file, "field 'planes' is missing");
  for (const auto& p : j["planes"])
  {
    if (!p.is_string())
      fail(file, "field 'planes' holds something that is not a name");
    planes.push_back(p.get<std::string>());
  }
  std::vector<BalancingChannel> channels;
  if (!j.contains("channels") || !j["channels"].is_array())
    fail(file, "field 'channels' is missing");
  for (std::size_t i = 0; i < j["channels"].size(); ++i)
  {
    const auto& ch = j["channels"][i];
    if (!ch.is_object() || !ch.contains("probe") || !ch["probe"].is_string() ||
        !ch.contains("speed_rpm") || !ch["speed_rpm"].is_number())
      fail(file, "field 'channels/" + std::to_string(i) + "' needs 'probe' and 'speed_rpm'");
    channels.push_back({ ch["probe"].get<std::string>(), ch["speed_rpm"].get<double>() });
  }
  if (!j.contains("matrices") || !j["matrices"].is_object())
    fail(file, "field 'matrices' is missing");
  for (const auto& [name, mj] : j["matrices"].items())
  {
    const std::string where = "matrices/" + name;
    InfluenceMatrix m;
    m.method = name;
    m.frame = c.frame;
    m.channels = channels;
    m.planes = planes;
    const auto C = static_cast<Eigen::Index>(channels.size());
    const auto P = static_cast<Eigen::Index>(planes.size());
    m.coefficients.resize(C, P);
    m.referenceM = Eigen::VectorXcd::Zero(C);
    m.sigmaM = Eigen::VectorXd::Constant(C, std::nan(""));
    const auto& coeff = mj.value("coefficients_m_per_kg_m", nlohmann::json());
    if (!coeff.is_array() || static_cast<Eigen::Index>(coeff.size()) != C)
      fail(file, "field '" + where + "/coefficients_m_per_kg_m' needs one row per channel");
    for (Eigen::Index i = 0; i < C; ++i)
    {
      const auto& row = coeff[static_cast<std::size_t>(i)];
      if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != P)
        fail(file,
             "field '" + where + "/coefficients_m_per_kg_m/" + std::to_string(i) +
               "' needs one value per plane");
      for (Eigen::Index d = 0; d < P; ++d)
        m.coefficients(i, d) = complexOf(row[static_cast<std::size_t>(d)],
                                         file,
                                         "field '" + where + "/coefficients_m_per_kg_m/" +
                                           std::to_string(i) + "/" + std::to_string(d) + "'");
    }
    if (mj.contains("reference_m"))
    {
      const auto& ref = mj["reference_m"];
      if (!ref.is_array() || static_cast<Eigen::Index>(ref.size()) != C)
        fail(file, "field '" + where + "/reference_m' needs one value per channel");
      for (Eigen::Index i = 0; i < C; ++i)
        m.referenceM(i) = complexOf(ref[static_cast<std::size_t>(i)],
                                    file,
                                    "field '" + where + "/reference_m/" + std::to_string(i) + "'");
    }
    if (mj.contains("sigma_m"))
    {
      const auto& s = mj["sigma_m"];
      if (!s.is_array() || static_cast<Eigen::Index>(s.size()) != C)
        fail(file, "field '" + where + "/sigma_m' needs one value per channel");
      for (Eigen::Index i = 0; i < C; ++i)
        if (s[static_cast<std::size_t>(i)].is_number())
          m.sigmaM(i) = s[static_cast<std::size_t>(i)].get<double>();
    }
    m.runsUsed = mj.value("runs_used", std::size_t{ 0 });
    c.matrices[name] = m;
  }
  if (!c.matrices.count(c.defaultMethod) && c.defaultMethod != "model")
    fail(file, "field 'default_method' names '" + c.defaultMethod + "', which has no matrix");
  return c;
}

} // namespace rotortwin::sim::balancing
