#include "io/VectorTable.h"
#include "core/Conventions.h"

#include "io/AtomicFile.h"
#include "io/RigLogError.h"
#include "io/TextNumbers.h"
#include "model/JsonErrorText.h"
#include "model/JsonParse.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace rotortwin::io
{

double metresPer(AmplitudeUnit unit)
{
  switch (unit)
  {
    case AmplitudeUnit::Mil:
      return 25.4e-6;
    case AmplitudeUnit::Micrometre:
      return 1e-6;
    case AmplitudeUnit::Millimetre:
      return 1e-3;
    case AmplitudeUnit::Metre:
      return 1.0;
  }
  return 1.0;
}

std::optional<AmplitudeUnit> parseAmplitudeUnit(std::string_view text)
{
  // The one unit table (core/Conventions.h) decides what a length is; a vector table names its
  // unit exactly, so no scaling suffix is taken here.
  if (text == "micrometre")
    return AmplitudeUnit::Micrometre;
  const auto u = unitScale(text);
  if (!u || u->quantity != PhysicalQuantity::Displacement ||
      u->scaling != AmplitudeScaling::Instantaneous)
    return std::nullopt;
  for (const AmplitudeUnit unit : { AmplitudeUnit::Mil,
                                    AmplitudeUnit::Micrometre,
                                    AmplitudeUnit::Millimetre,
                                    AmplitudeUnit::Metre })
    if (metresPer(unit) == u->toSi)
      return unit;
  return std::nullopt;
}

std::string unitName(AmplitudeUnit unit)
{
  switch (unit)
  {
    case AmplitudeUnit::Mil:
      return "mil";
    case AmplitudeUnit::Micrometre:
      return "um";
    case AmplitudeUnit::Millimetre:
      return "mm";
    case AmplitudeUnit::Metre:
      return "m";
  }
  return "m";
}

double MeasuredVector::phaseLagDeg() const
{
  return rotortwin::phaseLagDeg(phasorM);
}

namespace
{
using nlohmann::json;

[[noreturn]] void mappingError(const std::string& file, const std::string& what)
{
  throw RigLogError(file, what);
}

std::string textField(const json& j,
                      const char* key,
                      const std::string& file,
                      const std::string& where,
                      bool required)
{
  const auto it = j.find(key);
  if (it == j.end())
  {
    if (required)
      mappingError(file, where + "/" + key + ": missing");
    return {};
  }
  if (!it->is_string())
    mappingError(file, where + "/" + key + ": must be text");
  return it->get<std::string>();
}

AmplitudeScale parseScale(const std::string& text, const std::string& file, const std::string& at)
{
  if (text == "pk" || text == "0-pk" || text == "peak")
    return AmplitudeScale::Peak;
  if (text == "pk-pk" || text == "pp" || text == "peak-to-peak")
    return AmplitudeScale::PeakToPeak;
  mappingError(file, at + ": '" + text + "' is no amplitude scale (pk or pk-pk)");
}

PhaseSense parseSense(const std::string& text, const std::string& file, const std::string& at)
{
  if (text == "lag")
    return PhaseSense::Lag;
  if (text == "lead")
    return PhaseSense::Lead;
  mappingError(file, at + ": '" + text + "' is no phase convention (lag or lead)");
}

AmplitudeUnit parseUnit(const std::string& text, const std::string& file, const std::string& at)
{
  if (auto u = parseAmplitudeUnit(text))
    return *u;
  mappingError(file, at + ": '" + text + "' is no displacement unit (mil, um, mm or m)");
}

const char* kRotortwinMapping = R"json({
  "name": "rotortwin-vectors",
  "speed_column": "speed_rpm", "unit": "um", "scale": "pk", "phase": "lag", "conjugated": false,
  "run_columns": ["run"],
  "vectors": [ { "probe_column": "probe", "order_column": "order",
                 "amplitude": "amplitude_um_pk", "phase": "phase_lag_deg" } ]
})json";

const char* kRunupMapping = R"json({
  "name": "rk4-campaign-runup",
  "keyphasor": "negative pulse, falling edge at -1.0 V, 1 per revolution (RK 4 campaign)",
  "speed_column": "rpm", "unit": "mil", "scale": "pk", "phase": "lead", "conjugated": false,
  "vectors": [ { "probe": "X1", "order": 1, "amplitude": "amp_1x", "phase": "phase_1x_deg" } ],
  "notes": [
    "raw 1X, not runout-compensated (slow-roll runout is 60-70 % of the 1X at the dwell speeds)",
    "phase_1x_deg is the angle of 2 mean(x exp(-j theta)), not conjugated: read as the phasor's own angle (lead)",
    "the channel is not recorded: plane 1 X (probe X1) by the author's default"
  ]
})json";

const char* kFeaturesMapping = R"json({
  "name": "rk4-campaign-features",
  "keyphasor": "negative pulse, falling edge at -1.0 V, 1 per revolution (RK 4 campaign)",
  "speed_column": "rpm", "unit": "mil", "scale": "pk", "phase": "lead", "conjugated": true,
  "run_columns": ["condition_id", "speed_id", "acq_idx"],
  "attribute_columns": ["condition_id", "block", "config", "speed_id", "acq_idx",
                        "U1_re", "U1_im", "U2_re", "U2_im"],
  "vectors": [
    { "probe": "X1", "order": 1, "real": "plane1_x_1x_re", "imag": "plane1_x_1x_im" },
    { "probe": "Y1", "order": 1, "real": "plane1_y_1x_re", "imag": "plane1_y_1x_im" },
    { "probe": "X2", "order": 1, "real": "plane2_x_1x_re", "imag": "plane2_x_1x_im" },
    { "probe": "Y2", "order": 1, "real": "plane2_y_1x_re", "imag": "plane2_y_1x_im" }
  ],
  "notes": [
    "1X phasors CONJUGATED in the file (the phase runs in the sense of the probe mounting angle): conjugated back on reading",
    "slow-roll runout (251 rpm record) already subtracted",
    "U1_*, U2_*: the added unbalance on disk 1 and disk 2 in g mm"
  ]
})json";

const char* kResponseMapping = R"json({
  "name": "rk4-campaign-response",
  "keyphasor": "negative pulse, falling edge at -1.0 V, 1 per revolution (RK 4 campaign)",
  "speed_column": "rpm", "unit": "mil", "scale": "pk", "phase": "lead", "conjugated": true,
  "run_columns": ["condition_id", "speed_id", "acq_idx"],
  "attribute_columns": ["condition_id", "block", "config", "speed_id", "acq_idx",
                        "U1_re", "U1_im", "U2_re", "U2_im"],
  "vectors": [
    { "probe": "X1", "order": 1, "real": "plane1_x_resp_re", "imag": "plane1_x_resp_im" },
    { "probe": "Y1", "order": 1, "real": "plane1_y_resp_re", "imag": "plane1_y_resp_im" },
    { "probe": "X2", "order": 1, "real": "plane2_x_resp_re", "imag": "plane2_x_resp_im" },
    { "probe": "Y2", "order": 1, "real": "plane2_y_resp_re", "imag": "plane2_y_resp_im" }
  ],
  "notes": [
    "the response to the added mass: 1X minus the mean 1X of the balanced baseline BASE at the same speed (runout subtracted)",
    "CONJUGATED in the file (the phase runs in the sense of the probe mounting angle): conjugated back on reading",
    "U1_*, U2_*: the added unbalance on disk 1 and disk 2 in g mm"
  ]
})json";

const std::vector<std::pair<std::string, const char*>>& shipped()
{
  static const std::vector<std::pair<std::string, const char*>> list = {
    { "rotortwin-vectors", kRotortwinMapping },
    { "rk4-campaign-features", kFeaturesMapping },
    { "rk4-campaign-runup", kRunupMapping },
    { "rk4-campaign-response", kResponseMapping },
  };
  return list;
}

std::vector<std::string> columnsOf(const VectorColumnMapping& m)
{
  std::vector<std::string> c{ m.speedColumn };
  for (const auto& r : m.runColumns)
    c.push_back(r);
  for (const auto& a : m.attributeColumns)
    c.push_back(a);
  for (const auto& v : m.vectors)
    for (const auto* s : { &v.probeColumn,
                           &v.orderColumn,
                           &v.amplitudeColumn,
                           &v.phaseColumn,
                           &v.realColumn,
                           &v.imagColumn })
      if (!s->empty())
        c.push_back(*s);
  return c;
}

std::vector<std::string> splitLine(std::string_view line, char delimiter)
{
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i)
  {
    const char ch = line[i];
    if (quoted)
    {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"')
      {
        field += '"';
        ++i;
      }
      else if (ch == '"')
        quoted = false;
      else
        field += ch;
    }
    else if (ch == '"' && field.empty())
      quoted = true;
    else if (ch == delimiter)
    {
      fields.emplace_back(text::trim(field));
      field.clear();
    }
    else
      field += ch;
  }
  fields.emplace_back(text::trim(field));
  return fields;
}

std::string formatNumber(double v)
{
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

} // namespace

VectorColumnMapping parseVectorMapping(std::string_view jsonText, const std::string& file)
{
  const json j = model::parseJsonOrFail<json>(
    jsonText,
    [&file](const model::JsonParseFailure& f)
    {
      // Not a syntax error: a number too large for a double ("name": 1e400), the library's
      // out_of_range.
      mappingError(file, f.syntax ? "malformed JSON: " + f.message : f.message);
    });
  if (!j.is_object())
    mappingError(file, "a vector mapping must be a JSON object");
  static const std::vector<std::string> known = { "name",       "keyphasor",   "speed_column",
                                                  "unit",       "scale",       "phase",
                                                  "conjugated", "run_columns", "attribute_columns",
                                                  "vectors",    "notes" };
  for (const auto& [key, value] : j.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      mappingError(file, "/" + key + ": unknown key");
  VectorColumnMapping m;
  m.name = textField(j, "name", file, "", false);
  m.keyphasor = textField(j, "keyphasor", file, "", false);
  m.speedColumn = textField(j, "speed_column", file, "", true);
  if (j.contains("unit"))
    m.unit = parseUnit(textField(j, "unit", file, "", true), file, "/unit");
  else
    mappingError(file, "/unit: missing (mil, um, mm or m)");
  if (j.contains("scale"))
    m.scale = parseScale(textField(j, "scale", file, "", true), file, "/scale");
  else
    mappingError(file, "/scale: missing (pk or pk-pk)");
  if (j.contains("phase"))
    m.phaseSense = parseSense(textField(j, "phase", file, "", true), file, "/phase");
  if (j.contains("conjugated"))
  {
    if (!j["conjugated"].is_boolean())
      mappingError(file, "/conjugated: must be true or false");
    m.conjugated = j["conjugated"].get<bool>();
  }
  auto textList = [&](const char* key, std::vector<std::string>& out)
  {
    if (!j.contains(key))
      return;
    if (!j[key].is_array())
      mappingError(file, std::string("/") + key + ": must be a list of column names");
    for (std::size_t i = 0; i < j[key].size(); ++i)
    {
      if (!j[key][i].is_string())
        mappingError(file, std::string("/") + key + "/" + std::to_string(i) + ": must be text");
      out.push_back(j[key][i].get<std::string>());
    }
  };
  textList("run_columns", m.runColumns);
  textList("attribute_columns", m.attributeColumns);
  textList("notes", m.notes);
  if (!j.contains("vectors") || !j["vectors"].is_array() || j["vectors"].empty())
    mappingError(file, "/vectors: a list of at least one vector is needed");
  static const std::vector<std::string> knownVector = {
    "probe", "probe_column", "order", "order_column", "amplitude",   "phase",
    "real",  "imag",         "unit",  "scale",        "phase_sense", "conjugated"
  };
  for (std::size_t i = 0; i < j["vectors"].size(); ++i)
  {
    const json& v = j["vectors"][i];
    const std::string at = "/vectors/" + std::to_string(i);
    if (!v.is_object())
      mappingError(file, at + ": must be an object");
    for (const auto& [key, value] : v.items())
      if (std::find(knownVector.begin(), knownVector.end(), key) == knownVector.end())
        mappingError(file, at + "/" + key + ": unknown key");
    VectorColumns c;
    c.probe = textField(v, "probe", file, at, false);
    c.probeColumn = textField(v, "probe_column", file, at, false);
    if (c.probe.empty() == c.probeColumn.empty())
      mappingError(file, at + ": give either 'probe' (a name) or 'probe_column'");
    if (v.contains("order"))
    {
      if (!v["order"].is_number_integer() || v["order"].get<int>() < 1)
        mappingError(file, at + "/order: must be a whole number >= 1");
      c.order = v["order"].get<int>();
    }
    c.orderColumn = textField(v, "order_column", file, at, false);
    c.amplitudeColumn = textField(v, "amplitude", file, at, false);
    c.phaseColumn = textField(v, "phase", file, at, false);
    c.realColumn = textField(v, "real", file, at, false);
    c.imagColumn = textField(v, "imag", file, at, false);
    const bool polar = !c.amplitudeColumn.empty() && !c.phaseColumn.empty();
    const bool rect = !c.realColumn.empty() && !c.imagColumn.empty();
    if (polar == rect || (polar && (!c.realColumn.empty() || !c.imagColumn.empty())) ||
        (rect && (!c.amplitudeColumn.empty() || !c.phaseColumn.empty())))
      mappingError(file, at + ": give either 'amplitude' and 'phase' or 'real' and 'imag'");
    if (v.contains("unit"))
      c.unit = parseUnit(textField(v, "unit", file, at, true), file, at + "/unit");
    if (v.contains("scale"))
      c.scale = parseScale(textField(v, "scale", file, at, true), file, at + "/scale");
    if (v.contains("phase_sense"))
      c.phaseSense =
        parseSense(textField(v, "phase_sense", file, at, true), file, at + "/phase_sense");
    if (v.contains("conjugated"))
    {
      if (!v["conjugated"].is_boolean())
        mappingError(file, at + "/conjugated: must be true or false");
      c.conjugated = v["conjugated"].get<bool>();
    }
    m.vectors.push_back(c);
  }
  return m;
}

std::vector<std::string> shippedVectorMappingNames()
{
  std::vector<std::string> names;
  for (const auto& [name, text] : shipped())
    names.push_back(name);
  return names;
}

VectorColumnMapping shippedVectorMapping(const std::string& name)
{
  for (const auto& [n, text] : shipped())
    if (n == name)
      return parseVectorMapping(text, "shipped mapping " + n);
  std::string known;
  for (const auto& n : shippedVectorMappingNames())
    known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("no shipped vector mapping '" + name + "' (known: " + known + ")");
}

std::optional<VectorColumnMapping> detectVectorMapping(const std::vector<std::string>& header)
{
  for (const auto& name : shippedVectorMappingNames())
  {
    VectorColumnMapping m = shippedVectorMapping(name);
    bool all = true;
    for (const auto& c : columnsOf(m))
      all = all && std::find(header.begin(), header.end(), c) != header.end();
    if (all)
      return m;
  }
  return std::nullopt;
}

std::vector<MeasuredVector> VectorTable::select(const std::string& probe, int order) const
{
  std::vector<MeasuredVector> out;
  for (const auto& v : vectors)
    if (v.probe == probe && v.order == order)
      out.push_back(v);
  return out;
}

std::vector<std::string> VectorTable::probes() const
{
  std::vector<std::string> names;
  for (const auto& v : vectors)
    if (std::find(names.begin(), names.end(), v.probe) == names.end())
      names.push_back(v.probe);
  return names;
}

std::optional<double> VectorTable::attributeNumber(std::size_t row, const std::string& name) const
{
  const auto it = std::find(attributeNames.begin(), attributeNames.end(), name);
  if (it == attributeNames.end() || row >= rowAttributes.size())
    return std::nullopt;
  const std::string& s = rowAttributes[row][static_cast<std::size_t>(it - attributeNames.begin())];
  double value = 0.0;
  if (text::parseNumber(text::trim(s), '.', value) != text::NumberStatus::Ok)
    return std::nullopt;
  return value;
}

VectorTable parseVectorTable(std::string_view text,
                             const std::string& source,
                             const std::optional<VectorColumnMapping>& given)
{
  VectorTable table;
  table.sourcePath = source;
  std::size_t pos = 0, lineNo = 0;
  bool lineHasBreak = true;
  auto nextLine = [&](std::string_view& line) -> bool
  {
    if (pos >= text.size())
      return false;
    const std::size_t end = text.find('\n', pos);
    lineHasBreak = end != std::string_view::npos;
    line = text.substr(pos, end == std::string_view::npos ? text.size() - pos : end - pos);
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    pos = end == std::string_view::npos ? text.size() : end + 1;
    ++lineNo;
    return true;
  };
  std::string_view line;
  std::string commentKeyphasor;
  bool haveHeader = false;
  while (nextLine(line))
  {
    const auto t = text::trim(line);
    if (t.empty())
      continue;
    if (t.front() == '#')
    {
      const auto k = t.find("keyphasor:");
      if (k != std::string_view::npos)
        commentKeyphasor = std::string(text::trim(t.substr(k + 10)));
      continue;
    }
    haveHeader = true;
    break;
  }
  if (!haveHeader)
    throw RigLogError(source, "no header line: the file is empty");
  const std::size_t headerLine = lineNo;
  char delimiter = ',';
  if (line.find(',') == std::string_view::npos)
    delimiter = line.find(';') != std::string_view::npos ? ';' : '\t';
  const std::vector<std::string> header = splitLine(line, delimiter);
  for (std::size_t i = 0; i < header.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (header[i] == header[k] && !header[i].empty())
        throw RigLogError(
          source, "column '" + header[i] + "' appears twice in the header", { headerLine, i + 1 });

  VectorColumnMapping mapping;
  if (given)
    mapping = *given;
  else if (auto found = detectVectorMapping(header))
    mapping = *found;
  else
    throw RigLogError(
      source, "the header matches no known vector table; give a column mapping", { headerLine, 0 });
  table.mappingName = mapping.name;
  table.keyphasor = !mapping.keyphasor.empty() ? mapping.keyphasor : commentKeyphasor;
  table.notes = mapping.notes;
  table.attributeNames = mapping.attributeColumns;

  auto column = [&](const std::string& name) -> std::size_t
  {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw RigLogError(source,
                        "column '" + name + "' (named by the mapping " +
                          (mapping.name.empty() ? std::string("given") : "'" + mapping.name + "'") +
                          ") is not in the header",
                        { headerLine, 0 });
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t speedCol = column(mapping.speedColumn);
  std::vector<std::size_t> runCols, attrCols;
  for (const auto& r : mapping.runColumns)
    runCols.push_back(column(r));
  for (const auto& a : mapping.attributeColumns)
    attrCols.push_back(column(a));
  struct Resolved
  {
    const VectorColumns* spec;
    std::size_t probe = 0, order = 0, a = 0, b = 0;
    bool rect = false;
    double factor = 1.0;
    PhaseSense sense = PhaseSense::Lag;
    bool conjugated = false;
  };
  std::vector<Resolved> resolved;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  for (const auto& v : mapping.vectors)
  {
    Resolved r;
    r.spec = &v;
    r.probe = v.probeColumn.empty() ? kNone : column(v.probeColumn);
    r.order = v.orderColumn.empty() ? kNone : column(v.orderColumn);
    r.rect = !v.realColumn.empty();
    r.a = column(r.rect ? v.realColumn : v.amplitudeColumn);
    r.b = column(r.rect ? v.imagColumn : v.phaseColumn);
    r.factor = metresPer(v.unit.value_or(mapping.unit)) /
               (v.scale.value_or(mapping.scale) == AmplitudeScale::PeakToPeak ? 2.0 : 1.0);
    r.sense = v.phaseSense.value_or(mapping.phaseSense);
    r.conjugated = v.conjugated.value_or(mapping.conjugated);
    resolved.push_back(r);
  }

  while (nextLine(line))
  {
    if (text::trim(line).empty() || text::trim(line).front() == '#')
      continue;
    const std::vector<std::string> f = splitLine(line, delimiter);
    if (f.size() != header.size())
      throw RigLogError(source,
                        "row has " + std::to_string(f.size()) + " fields, the header " +
                          std::to_string(header.size()),
                        { lineNo, 0 });
    auto number = [&](std::size_t col, const char* what) -> double
    {
      double value = 0.0;
      switch (text::parseNumber(f[col], '.', value))
      {
        case text::NumberStatus::Ok:
          return value;
        case text::NumberStatus::Empty:
          throw RigLogError(
            source, "column '" + header[col] + "' (" + what + ") is empty", { lineNo, col + 1 });
        case text::NumberStatus::NonFinite:
          throw RigLogError(source,
                            "column '" + header[col] + "' (" + what + "): '" + f[col] +
                              "' is not a finite number",
                            { lineNo, col + 1 });
        case text::NumberStatus::NotANumber:
          break;
      }
      throw RigLogError(source,
                        "column '" + header[col] + "' (" + what + "): '" + f[col] +
                          "' is not a number",
                        { lineNo, col + 1 });
    };
    const std::size_t row = table.rowRuns.size();
    const double speed = number(speedCol, "speed, rpm");
    if (speed < 0.0)
      throw RigLogError(source,
                        "column '" + header[speedCol] + "': speed " + f[speedCol] +
                          " rpm is negative",
                        { lineNo, speedCol + 1 });
    std::string run;
    for (std::size_t c : runCols)
      run += (run.empty() ? "" : "/") + f[c];
    table.rowRuns.push_back(run);
    std::vector<std::string> attrs;
    for (std::size_t c : attrCols)
      attrs.push_back(f[c]);
    table.rowAttributes.push_back(std::move(attrs));
    for (const auto& r : resolved)
    {
      MeasuredVector v;
      v.row = row;
      v.line = lineNo;
      v.speedRpm = speed;
      v.probe = r.probe == kNone ? r.spec->probe : f[r.probe];
      if (v.probe.empty())
        throw RigLogError(source,
                          "column '" + header[r.probe] + "': the probe name is empty",
                          { lineNo, r.probe + 1 });
      v.order = r.spec->order;
      if (r.order != kNone)
      {
        const double n = number(r.order, "order");
        if (n < 1 || n != std::floor(n) || n > 1000)
          throw RigLogError(source,
                            "column '" + header[r.order] + "': order " + f[r.order] +
                              " is not a whole number >= 1",
                            { lineNo, r.order + 1 });
        v.order = static_cast<int>(n);
      }
      std::complex<double> p;
      if (r.rect)
        p = { number(r.a, "real part") * r.factor, number(r.b, "imaginary part") * r.factor };
      else
      {
        const double amplitude = number(r.a, "amplitude");
        if (amplitude < 0.0)
          throw RigLogError(source,
                            "column '" + header[r.a] + "': amplitude " + f[r.a] + " is negative",
                            { lineNo, r.a + 1 });
        const double phase = number(r.b, "phase, degrees") * std::numbers::pi / 180.0;
        p = std::polar(amplitude * r.factor, r.sense == PhaseSense::Lag ? -phase : phase);
      }
      v.phasorM = r.conjugated ? std::conj(p) : p;
      table.vectors.push_back(std::move(v));
    }
    // As the CSV log reader: a file cut inside its last row may have lost digits of a value.
    if (!lineHasBreak)
      table.notes.push_back(source + ":" + std::to_string(lineNo) +
                            ": the last line has no line break at its end; if the file was cut "
                            "short, the last value of that line may have lost digits");
  }
  if (table.vectors.empty())
    throw RigLogError(source, "no data rows after the header", { headerLine, 0 });
  return table;
}

VectorTable readVectorTable(const std::string& path, const std::optional<VectorColumnMapping>& m)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw RigLogError(path, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseVectorTable(buffer.str(), path, m);
}

std::string formatVectorTable(const VectorTable& table)
{
  std::ostringstream out;
  out << "# rotortwin vector table (micrometres zero-to-peak, Bently phase lag in degrees)";
  if (!table.keyphasor.empty())
    out << "; keyphasor: " << table.keyphasor;
  out << "\n";
  out << "run,speed_rpm,probe,order,amplitude_um_pk,phase_lag_deg\n";
  for (const auto& v : table.vectors)
  {
    std::string run = v.row < table.rowRuns.size() ? table.rowRuns[v.row] : std::string();
    std::string probe = v.probe;
    for (auto* s : { &run, &probe })
      if (s->find_first_of(",\"") != std::string::npos)
      {
        std::string q = "\"";
        for (char c : *s)
          q += c == '"' ? std::string("\"\"") : std::string(1, c);
        *s = q + "\"";
      }
    out << run << ',' << formatNumber(v.speedRpm) << ',' << probe << ',' << v.order << ','
        << formatNumber(v.amplitudeM() / 1e-6) << ',' << formatNumber(v.phaseLagDeg()) << "\n";
  }
  return out.str();
}

void writeVectorTable(const VectorTable& table, const std::string& path)
{
  try
  {
    writeFileAtomically(path, formatVectorTable(table));
  }
  catch (const FileWriteError& e)
  {
    throw RigLogError(path, e.reason());
  }
}

} // namespace rotortwin::io
