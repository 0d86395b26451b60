#include "twin/RunDocument.h"

#include "model/MemoryBudget.h"

#include <cmath>
#include <limits>
#include <type_traits>

namespace rotortwin::twin
{

std::string analysisOf(const RunResult& result)
{
  struct Name
  {
    std::string operator()(const ModesRun&) const { return "modes"; }
    std::string operator()(const CampbellRun&) const { return "campbell"; }
    std::string operator()(const CriticalSpeedsRun&) const { return "critical-speeds"; }
    std::string operator()(const UnbalanceRun&) const { return "unbalance"; }
    std::string operator()(const TimeResponseRun&) const { return "time-response"; }
    std::string operator()(const SpeedControlRun&) const { return "speed-control"; }
  };
  return std::visit(Name{}, result);
}

std::string whirlName(sim::Whirl whirl)
{
  switch (whirl)
  {
    case sim::Whirl::Forward:
      return "forward";
    case sim::Whirl::Backward:
      return "backward";
    case sim::Whirl::Torsional:
      return "torsional";
    case sim::Whirl::Planar:
      break;
  }
  return "planar";
}

namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void fail(const std::string& path, const std::string& what)
{
  throw RunDocumentError((path.empty() ? std::string("/") : path) + ": " + what);
}

// ---------------------------------------------------------------------------------------------
// Writing

RunJson number(double v)
{
  return std::isfinite(v) ? RunJson(v) : RunJson(nullptr);
}

RunJson numbers(const std::vector<double>& v)
{
  RunJson a = RunJson::array();
  for (double x : v)
    a.push_back(number(x));
  return a;
}

RunJson complexNumber(std::complex<double> z)
{
  return RunJson::array({ number(z.real()), number(z.imag()) });
}

RunJson complexNumbers(const std::vector<std::complex<double>>& v)
{
  RunJson a = RunJson::array();
  for (const auto& z : v)
    a.push_back(complexNumber(z));
  return a;
}

RunJson criticalSpeeds(const std::vector<RunCriticalSpeed>& list)
{
  RunJson a = RunJson::array();
  for (const auto& c : list)
    a.push_back({ { "speed_rpm", number(c.speedRpm) },
                  { "order", c.order },
                  { "mode", c.track + 1 },
                  { "whirl", whirlName(c.whirl) },
                  { "damped_frequency_hz", number(c.dampedFrequencyHz) },
                  { "damping_ratio", number(c.dampingRatio) },
                  { "log_dec", number(c.logDecrement) },
                  { "refined_on_full_model",
                    c.refinedOnFullModel ? RunJson(*c.refinedOnFullModel) : RunJson(nullptr) } });
  return a;
}

RunJson criticalSpeedsRpm(const std::vector<RunCriticalSpeed>& list)
{
  RunJson a = RunJson::array();
  for (const auto& c : list)
    a.push_back(number(c.speedRpm));
  return a;
}

// ---------------------------------------------------------------------------------------------
// Reading: every accessor names the field by its path.

/// A JSON value being read, with its path from the document's root.
struct Node
{
  const RunJson& value;
  std::string path;

  const RunJson& require(const char* key) const
  {
    if (!value.is_object())
      fail(path, "expected an object");
    const auto it = value.find(key);
    if (it == value.end())
      fail(path + "/" + key, "missing");
    return *it;
  }
  Node operator[](const char* key) const { return { require(key), path + "/" + key }; }
  Node operator[](std::size_t i) const { return { value[i], path + "/" + std::to_string(i) }; }

  /// A number; null reads as NaN (a non-finite number is written as null).
  double number() const
  {
    if (value.is_null())
      return kNaN;
    if (!value.is_number())
      fail(path, "expected a number");
    return value.get<double>();
  }
  double number(const char* key) const { return (*this)[key].number(); }

  /// A whole number from 0 to `max`.
  std::size_t count(const char* key, double max = 1e15) const
  {
    const Node n = (*this)[key];
    return n.wholeNumber(0.0, max);
  }
  std::size_t wholeNumber(double min, double max) const
  {
    const double v = value.is_number() ? value.get<double>() : kNaN;
    if (!(v >= min && v <= max && v == std::floor(v)))
      fail(path,
           "expected a whole number from " + std::to_string(static_cast<long long>(min)) + " to " +
             std::to_string(static_cast<long long>(max)));
    return static_cast<std::size_t>(v);
  }
  int integer(const char* key, int min, int max) const
  {
    const Node n = (*this)[key];
    const double v = n.value.is_number() ? n.value.get<double>() : kNaN;
    if (!(v >= min && v <= max && v == std::floor(v)))
      fail(n.path,
           "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max));
    return static_cast<int>(v);
  }
  bool boolean(const char* key) const
  {
    const Node n = (*this)[key];
    if (!n.value.is_boolean())
      fail(n.path, "expected true or false");
    return n.value.get<bool>();
  }
  std::string text(const char* key) const
  {
    const Node n = (*this)[key];
    if (!n.value.is_string())
      fail(n.path, "expected a text");
    return n.value.get<std::string>();
  }
  std::size_t size() const
  {
    if (!value.is_array())
      fail(path, "expected a list");
    return value.size();
  }
  std::vector<double> numbers(const char* key) const
  {
    const Node n = (*this)[key];
    std::vector<double> out(n.size());
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = n[i].number();
    return out;
  }
  std::complex<double> complexNumber() const
  {
    if (size() != 2)
      fail(path, "expected [real, imaginary]");
    return { (*this)[std::size_t{ 0 }].number(), (*this)[std::size_t{ 1 }].number() };
  }
  std::vector<std::complex<double>> complexNumbers(const char* key) const
  {
    const Node n = (*this)[key];
    std::vector<std::complex<double>> out(n.size());
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = n[i].complexNumber();
    return out;
  }
  sim::Whirl whirl() const
  {
    if (value.is_string())
      for (sim::Whirl w :
           { sim::Whirl::Forward, sim::Whirl::Backward, sim::Whirl::Planar, sim::Whirl::Torsional })
        if (value.get<std::string>() == whirlName(w))
          return w;
    fail(path, "expected \"forward\", \"backward\", \"planar\" or \"torsional\"");
  }
  sim::Whirl whirl(const char* key) const { return (*this)[key].whirl(); }
  std::vector<int> orders(const char* key) const
  {
    const Node n = (*this)[key];
    std::vector<int> out(n.size());
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = static_cast<int>(n[i].wholeNumber(1, 100));
    return out;
  }
  /// A list whose every item must have `length` entries (the speeds of a sweep, ...).
  void requireLength(std::size_t length, const std::string& of) const
  {
    if (size() != length)
      fail(path,
           "has " + std::to_string(size()) + " values, expected " + std::to_string(length) +
             " (one per " + of + ")");
  }
};

/// The logarithmic decrement read back: null is +infinity for an overdamped mode (zeta >= 1),
/// NaN (not known) otherwise.
double logDecrementOf(const Node& n, double dampingRatio, bool overdamped)
{
  const double v = n.number();
  if (std::isnan(v) && n.value.is_null() && (overdamped || dampingRatio >= 1.0))
    return std::numeric_limits<double>::infinity();
  return v;
}

std::vector<RunCriticalSpeed> readCriticalSpeeds(const Node& doc)
{
  const Node list = doc["critical_speeds"];
  std::vector<RunCriticalSpeed> out(list.size());
  for (std::size_t i = 0; i < out.size(); ++i)
  {
    const Node c = list[i];
    RunCriticalSpeed& s = out[i];
    s.speedRpm = c.number("speed_rpm");
    s.order = c.integer("order", 1, 100);
    s.track = static_cast<std::size_t>(c.integer("mode", 1, 1000000) - 1);
    s.whirl = c.whirl("whirl");
    s.dampedFrequencyHz = c.number("damped_frequency_hz");
    s.dampingRatio = c.number("damping_ratio");
    s.logDecrement = logDecrementOf(c["log_dec"], s.dampingRatio, false);
    const Node refined = c["refined_on_full_model"];
    if (!refined.value.is_null())
      s.refinedOnFullModel = c.boolean("refined_on_full_model");
  }
  return out;
}

/// Runs `read` and turns every exception of the JSON library (there should be none: each
/// accessor checks the kind first) into a RunDocumentError naming `path`.
template<class F>
auto guarded(const std::string& path, F&& read)
{
  try
  {
    return read();
  }
  catch (const nlohmann::json::exception& e)
  {
    fail(path, std::string("unreadable: ") + e.what());
  }
}

void readModes(const Node& d, ModesRun& r)
{
  r.speedRpm = d.number("speed_rpm");
  r.solver = d.text("solver");
  if (r.solver != "full" && r.solver != "reduced")
    fail(d.path + "/solver", "expected \"full\" or \"reduced\"");
  r.dofs = d.count("dofs");
  r.nodePositionsM = d.numbers("node_positions_m");
  const Node modes = d["modes"];
  r.modes.resize(modes.size());
  for (std::size_t i = 0; i < r.modes.size(); ++i)
  {
    const Node m = modes[i];
    RunMode& o = r.modes[i];
    o.naturalFrequencyHz = m.number("frequency_hz");
    o.dampedFrequencyHz = m.number("damped_frequency_hz");
    o.dampingRatio = m.number("damping_ratio");
    o.overdamped = m.boolean("overdamped");
    o.logDecrement = logDecrementOf(m["log_dec"], o.dampingRatio, o.overdamped);
    o.whirl = m.whirl("whirl");
    o.whirlIndex = m.number("whirl_index");
    o.rigidBody = m.boolean("rigid_body");
    o.eigenvalue = m["eigenvalue"].complexNumber();
    o.shapeX = m.complexNumbers("shape_x");
    o.shapeY = m.complexNumbers("shape_y");
    for (const char* key : { "shape_x", "shape_y" })
      if (!m[key].value.empty())
        m[key].requireLength(r.nodePositionsM.size(), "node of node_positions_m");
  }
  r.computeMs = d.number("compute_ms");
}

void readCampbell(const Node& d, CampbellRun& r)
{
  r.speedsRpm = d.numbers("speeds_rpm");
  r.orders = d.orders("orders");
  const Node tracks = d["modes"];
  r.tracks.resize(tracks.size());
  for (std::size_t t = 0; t < r.tracks.size(); ++t)
  {
    const Node n = tracks[t];
    RunCampbellTrack& track = r.tracks[t];
    track.whirl = n.whirl("whirl");
    track.naturalFrequencyHz = n.numbers("frequency_hz");
    track.dampedFrequencyHz = n.numbers("damped_frequency_hz");
    track.dampingRatio = n.numbers("damping_ratio");
    const Node logDec = n["log_dec"];
    for (const char* key :
         { "frequency_hz", "damped_frequency_hz", "damping_ratio", "log_dec", "whirl_per_speed" })
      n[key].requireLength(r.speedsRpm.size(), "speed of speeds_rpm");
    for (std::size_t s = 0; s < r.speedsRpm.size(); ++s)
      track.logDecrement.push_back(logDecrementOf(logDec[s], track.dampingRatio[s], false));
    const Node whirls = n["whirl_per_speed"];
    for (std::size_t s = 0; s < r.speedsRpm.size(); ++s)
      track.whirlPerSpeed.push_back(whirls[s].whirl());
  }
  r.criticalSpeeds = readCriticalSpeeds(d);
  r.computeMs = d.number("compute_ms");
}

void readCriticalSpeedsRun(const Node& d, CriticalSpeedsRun& r)
{
  r.minRpm = d.number("min_rpm");
  r.maxRpm = d.number("max_rpm");
  r.orders = d.orders("orders");
  r.criticalSpeeds = readCriticalSpeeds(d);
  r.computeMs = d.number("compute_ms");
}

void readUnbalance(const Node& d, UnbalanceRun& r)
{
  r.speedsRpm = d.numbers("speeds_rpm");
  const Node probes = d["probes"];
  r.probes.resize(probes.size());
  for (std::size_t i = 0; i < r.probes.size(); ++i)
  {
    const Node p = probes[i];
    RunProbeResponse& o = r.probes[i];
    o.name = p.text("name");
    o.amplitudeM = p.numbers("amplitude_m");
    o.phaseLagDeg = p.numbers("phase_lag_deg");
    p["amplitude_m"].requireLength(r.speedsRpm.size(), "speed of speeds_rpm");
    p["phase_lag_deg"].requireLength(r.speedsRpm.size(), "speed of speeds_rpm");
    o.operatingPhasorM = { p.number("operating_re_m"), p.number("operating_im_m") };
  }
  r.peakSpeedsRpm = d.numbers("peak_speeds_rpm");
  r.operatingSpeedRpm = d.number("operating_speed_rpm");
  r.computeMs = d.number("compute_ms");
}

/// The signals a time response keeps (probes, keyphasor, orbits, waterfalls, spectra), read
/// into any run that has them.
template<class Run>
void readRunSignals(const Node& d, Run& r)
{
  const Node probes = d["probes"];
  r.probes.resize(probes.size());
  for (std::size_t i = 0; i < r.probes.size(); ++i)
    r.probes[i] = { probes[i].text("name"), probes[i].numbers("samples_m") };
  r.keyphasorTimesS = d.numbers("keyphasor_times_s");
  const Node orbits = d["orbits"];
  r.orbits.resize(orbits.size());
  for (std::size_t i = 0; i < r.orbits.size(); ++i)
  {
    const Node o = orbits[i];
    RunOrbit& orbit = r.orbits[i];
    orbit.name = o.text("name");
    orbit.group = o.text("group");
    orbit.filtered = o.boolean("filtered");
    orbit.xM = o.numbers("x");
    orbit.yM = o.numbers("y");
    o["y"].requireLength(orbit.xM.size(), "sample of x");
    const Node kp = o["keyphasor_indices"];
    for (std::size_t k = 0; k < kp.size(); ++k)
      orbit.keyphasorIndices.push_back(kp[k].wholeNumber(0, 1e15));
  }
  const Node maps = d["waterfalls"];
  r.waterfalls.resize(maps.size());
  for (std::size_t i = 0; i < r.waterfalls.size(); ++i)
  {
    const Node m = maps[i];
    RunWaterfall& w = r.waterfalls[i];
    w.name = m.text("name");
    w.rowTitle = m.text("row_title");
    w.frequencyHz = m.numbers("frequency_hz");
    w.rows = m.numbers("rows");
    const Node amplitude = m["amplitude"];
    amplitude.requireLength(w.rows.size(), "row of rows");
    for (std::size_t k = 0; k < w.rows.size(); ++k)
    {
      const Node row = amplitude[k];
      row.requireLength(w.frequencyHz.size(), "frequency of frequency_hz");
      std::vector<double> values(row.size());
      for (std::size_t f = 0; f < values.size(); ++f)
        values[f] = row[f].number();
      w.amplitudeM.push_back(std::move(values));
    }
  }
  const Node spectra = d["spectra"];
  r.spectra.resize(spectra.size());
  for (std::size_t i = 0; i < r.spectra.size(); ++i)
  {
    const Node s = spectra[i];
    r.spectra[i] = { s.text("name"), s.numbers("frequency_hz"), s.numbers("amplitude_m") };
    s["amplitude_m"].requireLength(r.spectra[i].frequencyHz.size(), "frequency of frequency_hz");
  }
}

void readSpeedControl(const Node& d, SpeedControlRun& r)
{
  r.sampleRateHz = d.number("sample_rate_hz");
  r.durationS = d.number("duration_s");
  r.shaftSpeedRpm = d.numbers("shaft_speed_rpm");
  r.referenceRpm = d.numbers("reference_rpm");
  r.motorTorqueNm = d.numbers("motor_torque_nm");
  const Node c = d["controller"];
  r.controller = { c.number("kp_nms_per_rad"),
                   c.number("ki_nm_per_rad"),
                   c.number("torque_limit_nm"),
                   c.number("drive_inertia_kg_m2") };
  r.finalSpeedRpm = d.number("final_speed_rpm");
  r.lateralBasisSize = d.count("lateral_basis_size");
  readRunSignals(d, r);
  r.computeMs = d.number("compute_ms");
}

void readTimeResponse(const Node& d, TimeResponseRun& r)
{
  r.speedRpm = d.number("speed_rpm");
  r.sampleRateHz = d.number("sample_rate_hz");
  r.durationS = d.number("duration_s");
  r.method = d.text("method");
  if (r.method != "state-space" && r.method != "newmark")
    fail(d["method"].path, "expected \"state-space\" or \"newmark\"");
  r.unbalance = d.boolean("unbalance");
  r.gravity = d.boolean("gravity");
  const Node force = d["force"];
  if (!force.value.is_null())
    r.force = RunForce{ force.text("source"), force.number("position_m") };
  const Node crack = d["crack"];
  if (!crack.value.is_null())
  {
    RunCrack c;
    c.positionM = crack.number("position_m");
    c.depthRatio = crack.number("depth_ratio");
    c.angleDeg = crack.number("angle_deg");
    c.model = crack.text("model");
    if (c.model != "hinge" && c.model != "cos")
      fail(crack["model"].path, "expected \"hinge\" or \"cos\"");
    c.stiffnessLossXi = crack.number("stiffness_loss_xi");
    c.stiffnessLossEta = crack.number("stiffness_loss_eta");
    c.elementStartM = crack.number("element_start_m");
    c.elementLengthM = crack.number("element_length_m");
    r.crack = c;
  }
  r.systemDofs = d.count("system_dofs");
  r.basisSize = d.count("basis_size");
  if (const Node e = d["truncation_error_estimate"]; !e.value.is_null())
    r.truncationErrorEstimate = e.number();
  readRunSignals(d, r);
  r.crackOpenFraction = d.numbers("crack_open_fraction");
  for (std::size_t i = 0; i < r.probes.size(); ++i)
    d["probes"][i]["samples_m"].requireLength(r.probes.front().values.size(),
                                              "sample of the first probe");
  if (r.crack)
    d["crack_open_fraction"].requireLength(r.probes.empty() ? 0 : r.probes.front().values.size(),
                                           "sample of the probes");
  else if (!r.crackOpenFraction.empty())
    fail(d["crack_open_fraction"].path, "expected an empty list: the run has no crack");
  r.computeMs = d.number("compute_ms");
}

template<class T, class F>
void readRoot(const RunJson& j, T& r, F read)
{
  guarded("/", [&] { read(Node{ j, "" }, r); });
}

} // namespace

// ---------------------------------------------------------------------------------------------

void to_json(RunJson& j, const ModesRun& r)
{
  RunJson modes = RunJson::array();
  for (std::size_t i = 0; i < r.modes.size(); ++i)
  {
    const RunMode& m = r.modes[i];
    modes.push_back({ { "mode", i + 1 },
                      { "rigid_body", m.rigidBody },
                      { "frequency_hz", number(m.naturalFrequencyHz) },
                      { "damped_frequency_hz", number(m.dampedFrequencyHz) },
                      { "damping_ratio", number(m.dampingRatio) },
                      { "log_dec", number(m.logDecrement) },
                      { "whirl", whirlName(m.whirl) },
                      { "whirl_index", number(m.whirlIndex) },
                      { "overdamped", m.overdamped },
                      { "eigenvalue", complexNumber(m.eigenvalue) },
                      { "shape_x", complexNumbers(m.shapeX) },
                      { "shape_y", complexNumbers(m.shapeY) } });
  }
  j = RunJson{ { "speed_rpm", number(r.speedRpm) },
               { "solver", r.solver },
               { "dofs", r.dofs },
               { "node_positions_m", numbers(r.nodePositionsM) },
               { "modes", std::move(modes) },
               { "compute_ms", number(r.computeMs) } };
}

void to_json(RunJson& j, const CampbellRun& r)
{
  RunJson tracks = RunJson::array();
  for (std::size_t t = 0; t < r.tracks.size(); ++t)
  {
    const RunCampbellTrack& track = r.tracks[t];
    RunJson whirls = RunJson::array();
    for (sim::Whirl w : track.whirlPerSpeed)
      whirls.push_back(whirlName(w));
    tracks.push_back({ { "mode", t + 1 },
                       { "whirl", whirlName(track.whirl) },
                       { "frequency_hz", numbers(track.naturalFrequencyHz) },
                       { "damped_frequency_hz", numbers(track.dampedFrequencyHz) },
                       { "damping_ratio", numbers(track.dampingRatio) },
                       { "log_dec", numbers(track.logDecrement) },
                       { "whirl_per_speed", std::move(whirls) } });
  }
  j = RunJson{ { "speeds_rpm", numbers(r.speedsRpm) },
               { "orders", r.orders },
               { "modes", std::move(tracks) },
               { "critical_speeds_rpm", criticalSpeedsRpm(r.criticalSpeeds) },
               { "critical_speeds", criticalSpeeds(r.criticalSpeeds) },
               { "compute_ms", number(r.computeMs) } };
}

void to_json(RunJson& j, const CriticalSpeedsRun& r)
{
  j = RunJson{ { "min_rpm", number(r.minRpm) },
               { "max_rpm", number(r.maxRpm) },
               { "orders", r.orders },
               { "critical_speeds_rpm", criticalSpeedsRpm(r.criticalSpeeds) },
               { "critical_speeds", criticalSpeeds(r.criticalSpeeds) },
               { "compute_ms", number(r.computeMs) } };
}

void to_json(RunJson& j, const UnbalanceRun& r)
{
  RunJson probes = RunJson::array();
  for (const auto& p : r.probes)
    probes.push_back({ { "name", p.name },
                       { "amplitude_m", numbers(p.amplitudeM) },
                       { "phase_lag_deg", numbers(p.phaseLagDeg) },
                       { "operating_re_m", number(p.operatingPhasorM.real()) },
                       { "operating_im_m", number(p.operatingPhasorM.imag()) } });
  j = RunJson{ { "speeds_rpm", numbers(r.speedsRpm) },
               { "probes", std::move(probes) },
               { "peak_speeds_rpm", numbers(r.peakSpeedsRpm) },
               { "operating_speed_rpm", number(r.operatingSpeedRpm) },
               { "compute_ms", number(r.computeMs) } };
}

/// The signal fields of a time response (probes ... spectra), added to `j`.
template<class Run>
void writeRunSignals(RunJson& j, const Run& r)
{
  RunJson probes = RunJson::array(), orbits = RunJson::array(), maps = RunJson::array(),
          spectra = RunJson::array();
  for (const auto& p : r.probes)
    probes.push_back({ { "name", p.name }, { "samples_m", numbers(p.values) } });
  for (const auto& o : r.orbits)
    orbits.push_back({ { "name", o.name },
                       { "group", o.group },
                       { "filtered", o.filtered },
                       { "x", numbers(o.xM) },
                       { "y", numbers(o.yM) },
                       { "keyphasor_indices", o.keyphasorIndices } });
  for (const auto& w : r.waterfalls)
  {
    RunJson rows = RunJson::array();
    for (const auto& row : w.amplitudeM)
      rows.push_back(numbers(row));
    maps.push_back({ { "name", w.name },
                     { "row_title", w.rowTitle },
                     { "frequency_hz", numbers(w.frequencyHz) },
                     { "rows", numbers(w.rows) },
                     { "amplitude", std::move(rows) } });
  }
  for (const auto& s : r.spectra)
    spectra.push_back({ { "name", s.name },
                        { "frequency_hz", numbers(s.frequencyHz) },
                        { "amplitude_m", numbers(s.amplitudeM) } });
  j["probes"] = std::move(probes);
  j["keyphasor_times_s"] = numbers(r.keyphasorTimesS);
  j["orbits"] = std::move(orbits);
  j["waterfalls"] = std::move(maps);
  j["spectra"] = std::move(spectra);
}

void to_json(RunJson& j, const SpeedControlRun& r)
{
  j = RunJson{ { "sample_rate_hz", number(r.sampleRateHz) },
               { "duration_s", number(r.durationS) },
               { "shaft_speed_rpm", numbers(r.shaftSpeedRpm) },
               { "reference_rpm", numbers(r.referenceRpm) },
               { "motor_torque_nm", numbers(r.motorTorqueNm) },
               { "controller",
                 { { "kp_nms_per_rad", number(r.controller.kpNmsPerRad) },
                   { "ki_nm_per_rad", number(r.controller.kiNmPerRad) },
                   { "torque_limit_nm", number(r.controller.torqueLimitNm) },
                   { "drive_inertia_kg_m2", number(r.controller.driveInertiaKgM2) } } },
               { "final_speed_rpm", number(r.finalSpeedRpm) },
               { "lateral_basis_size", r.lateralBasisSize } };
  writeRunSignals(j, r);
  j["compute_ms"] = number(r.computeMs);
}

void to_json(RunJson& j, const TimeResponseRun& r)
{
  RunJson force = nullptr, crack = nullptr;
  if (r.force)
    force = { { "source", r.force->source }, { "position_m", number(r.force->positionM) } };
  if (r.crack)
    crack = { { "position_m", number(r.crack->positionM) },
              { "depth_ratio", number(r.crack->depthRatio) },
              { "angle_deg", number(r.crack->angleDeg) },
              { "model", r.crack->model },
              { "stiffness_loss_xi", number(r.crack->stiffnessLossXi) },
              { "stiffness_loss_eta", number(r.crack->stiffnessLossEta) },
              { "element_start_m", number(r.crack->elementStartM) },
              { "element_length_m", number(r.crack->elementLengthM) } };
  j = RunJson{ { "speed_rpm", number(r.speedRpm) },
               { "sample_rate_hz", number(r.sampleRateHz) },
               { "duration_s", number(r.durationS) },
               { "method", r.method },
               { "unbalance", r.unbalance },
               { "gravity", r.gravity },
               { "force", std::move(force) },
               { "crack", std::move(crack) },
               { "system_dofs", r.systemDofs },
               { "basis_size", r.basisSize },
               { "truncation_error_estimate",
                 r.truncationErrorEstimate ? number(*r.truncationErrorEstimate)
                                           : RunJson(nullptr) } };
  writeRunSignals(j, r);
  j["crack_open_fraction"] = numbers(r.crackOpenFraction);
  j["compute_ms"] = number(r.computeMs);
}

void from_json(const RunJson& j, ModesRun& r)
{
  readRoot(j, r, readModes);
}
void from_json(const RunJson& j, CampbellRun& r)
{
  readRoot(j, r, readCampbell);
}
void from_json(const RunJson& j, CriticalSpeedsRun& r)
{
  readRoot(j, r, readCriticalSpeedsRun);
}
void from_json(const RunJson& j, UnbalanceRun& r)
{
  readRoot(j, r, readUnbalance);
}
void from_json(const RunJson& j, SpeedControlRun& r)
{
  readRoot(j, r, readSpeedControl);
}
void from_json(const RunJson& j, TimeResponseRun& r)
{
  readRoot(j, r, readTimeResponse);
}

RunJson writeRunDocument(const RunResult& result)
{
  RunJson doc{ { "format", kRunDocumentFormat },
               { "schema_version", kRunSchemaVersion },
               { "analysis", analysisOf(result) } };
  RunJson body;
  std::visit([&body](const auto& r) { to_json(body, r); }, result);
  for (auto& [key, value] : body.items())
    doc[key] = std::move(value);
  return doc;
}

RunResult readRunFields(const std::string& analysis, const RunJson& body, const std::string& path)
{
  return guarded(path,
                 [&]() -> RunResult
                 {
                   const Node d{ body, path };
                   if (!body.is_object())
                     fail(path, "expected an object");
                   auto as = [&d](auto run, auto read) -> RunResult
                   {
                     read(d, run);
                     return run;
                   };
                   if (analysis == "modes")
                     return as(ModesRun{}, readModes);
                   if (analysis == "campbell")
                     return as(CampbellRun{}, readCampbell);
                   if (analysis == "critical-speeds")
                     return as(CriticalSpeedsRun{}, readCriticalSpeedsRun);
                   if (analysis == "unbalance")
                     return as(UnbalanceRun{}, readUnbalance);
                   if (analysis == "time-response")
                     return as(TimeResponseRun{}, readTimeResponse);
                   if (analysis == "speed-control")
                     return as(SpeedControlRun{}, readSpeedControl);
                   fail(path + "/analysis",
                        "unknown analysis \"" + analysis +
                          "\" (expected \"modes\", \"campbell\", \"critical-speeds\", "
                          "\"unbalance\", \"time-response\" or \"speed-control\")");
                 });
}

RunResult readRunDocument(const RunJson& document)
{
  return guarded(
    "/",
    [&]() -> RunResult
    {
      const Node d{ document, "" };
      if (!document.is_object())
        fail("/", "expected a JSON object (a run document)");
      const auto format = document.find("format");
      if (format == document.end() || !format->is_string() ||
          format->get<std::string>() != kRunDocumentFormat)
        fail("/format",
             std::string(format == document.end() ? "missing" : "not a run document") +
               ": expected \"" + kRunDocumentFormat + "\"");
      const Node version = d["schema_version"];
      const int v = d.integer("schema_version", 0, 1000000);
      if (v != kRunSchemaVersion)
        fail(version.path,
             "schema version " + std::to_string(v) + " is " +
               (v > kRunSchemaVersion ? "newer" : "older") +
               " than the version this program reads (" + std::to_string(kRunSchemaVersion) + ")" +
               (v > kRunSchemaVersion ? ": it was written by a newer RotorTwin; update this one"
                                      : ""));
      return readRunFields(d.text("analysis"), document, "");
    });
}

std::string runDocumentSizeProblem(std::uintmax_t fileBytes)
{
  return model::fileSizeProblem(fileBytes, kRunDocumentReadBytesPerFileByte);
}

RunResult readRunDocumentText(const std::string& text, const std::string& fileName)
{
  RunJson doc;
  try
  {
    doc = RunJson::parse(text);
  }
  catch (const nlohmann::json::exception& e)
  {
    throw RunDocumentError(fileName + ": not valid JSON: " + e.what());
  }
  try
  {
    return readRunDocument(doc);
  }
  catch (const RunDocumentError& e)
  {
    throw RunDocumentError(fileName + ": " + e.what());
  }
}

} // namespace rotortwin::twin
