/// Modal analyses on a model file:
///   modal MODEL [--speed-rpm S] [--modes N] [--full] [--torsion] [--json]
///   campbell MODEL --speeds-rpm A:B:N [--orders 1,2] [--modes N] [--json]
///   critical-speeds MODEL [--max-rpm R] [--orders 1] [--modes N] [--json]
///   critical-speed-map MODEL [--kmin K] [--kmax K] [--points N] [--json]
/// Frequencies in Hz, speeds in rpm. The --json answer of modal, campbell and critical-speeds is
/// a run document (twin/RunDocument.h, docs/run-format.md: "format": "rotortwin-run",
/// "schema_version", "analysis" and the result's fields: frequency_hz (natural),
/// damped_frequency_hz, damping_ratio, log_dec (null when overdamped), whirl,
/// critical_speeds_rpm, ...) with "model" and "warnings" added; the workbench opens it as a run.
#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "ModelWarnings.h"

#include "model/ModelFile.h"
#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeedMap.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "twin/RunDocument.h"
#include "twin/RunFromSim.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace rotortwin::cli
{

namespace
{
using Json = nlohmann::ordered_json;

std::size_t countOption(const Args& args, const std::string& name, double fallback)
{
  const double v = args.number(name, fallback);
  if (v < 1 || v != std::floor(v) || v > 1000)
    throw UsageError("--" + name + " must be a whole number from 1 to 1000");
  return static_cast<std::size_t>(v);
}

std::vector<int> parseOrders(const Args& args)
{
  return parseOrderList(args.value("orders").value_or("1"), "--orders");
}

/// Milliseconds since `start` (the compute_ms of a run document).
double msSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

/// The run document of `result` with the CLI's own fields (the model file, its warnings), on
/// standard output.
void printRunDocument(const twin::RunResult& result, const std::string& path, Json warnings)
{
  Json doc = twin::writeRunDocument(result);
  doc["model"] = path;
  doc["warnings"] = std::move(warnings);
  printJson(doc);
}

/// A damping ratio as printed: |zeta| below 1e-9 is the round-off of an undamped model and
/// prints as 0 (not as -0.00000, which reads as an unstable mode).
double printedDamping(double zeta)
{
  return std::abs(zeta) < 1e-9 ? 0.0 : zeta;
}

void printCritical(std::ostream& out, const std::vector<sim::CriticalSpeed>& crit)
{
  out << "critical speeds (damped frequency of a tracked mode = n x speed, refined on the full "
         "model)\n  speed_rpm   order  mode  whirl      damping_ratio  log_dec\n";
  if (crit.empty())
    out << "  (none in range)\n";
  for (const auto& c : crit)
    out << "  " << fmt("%9.1f", c.speedRpm) << "   " << fmt("%5.0f", c.order) << "  "
        << fmt("%4.0f", static_cast<double>(c.track + 1)) << "  " << sim::toString(c.whirl)
        << std::string(11 - sim::toString(c.whirl).size(), ' ')
        << fmt("%13.5f", printedDamping(c.dampingRatio)) << "  "
        << fmt("%7.4f", printedDamping(c.logDecrement))
        << (c.refinedOnFullModel ? "" : "  (reduced model: the full model's iteration failed)")
        << "\n";
}

int runModal(const Args& args)
{
  const std::string path = args.positional(0, "MODEL");
  const double speed = args.number("speed-rpm", 0.0);
  const std::size_t count = countOption(args, "modes", 6);
  const auto rotor = model::readModelFile(path);
  sim::AssemblyOptions options;
  options.torsion = args.flag("torsion");
  const sim::RotorAssembler asmb(rotor, options);
  const auto solver = args.flag("full") ? sim::ModalSolver::Full : sim::ModalSolver::Reduced;
  const sim::ModalAnalysis analysis(asmb, solver);
  const auto warnings = sim::conditioningWarnings(asmb);
  printModelWarnings("modal", warnings);
  if (args.flag("json"))
  {
    // With the shapes per node, so that the workbench draws the run it opens.
    const auto start = std::chrono::steady_clock::now();
    twin::ModesRun run = twin::modesRunOf(analysis, speed, count, true);
    run.computeMs = msSince(start);
    printRunDocument(run, path, modelWarningsJson(warnings));
    return 0;
  }
  const auto modes = analysis.modesAt(speed, count, false);
  // A free-free rotor's rigid-body modes: 0 Hz, their damping ratio is round-off.
  const bool free = sim::laterallyFree(asmb);
  auto rigidBody = [&](const sim::ComplexMode& m) { return free && m.naturalFrequencyHz < 0.01; };
  std::cout << path << ": complex modes at " << fmt("%g", speed) << " rpm ("
            << (solver == sim::ModalSolver::Full ? "full model" : "reduced basis") << ", "
            << asmb.layout().size() << " DOF)\n"
            << "  mode  frequency_hz  damped_hz     damping_ratio  log_dec   whirl\n";
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const auto& m = modes[i];
    std::cout << "  " << fmt("%4.0f", static_cast<double>(i + 1)) << "  "
              << fmt("%12.4f", m.naturalFrequencyHz) << "  " << fmt("%12.4f", m.dampedFrequencyHz)
              << "  "
              << (rigidBody(m) ? std::string("   rigid body          ")
                               : fmt("%13.6f", printedDamping(m.dampingRatio)) + "  " +
                                   fmt("%8.5f", printedDamping(m.logDecrement)))
              << "  " << sim::toString(m.whirl) << (m.overdamped ? " (overdamped)" : "") << "\n";
  }
  return 0;
}

int runCampbell(const Args& args)
{
  const std::string path = args.positional(0, "MODEL");
  const auto speeds = parseRange(args.required("speeds-rpm"), "--speeds-rpm");
  for (const double s : speeds)
    if (s < 0)
      throw UsageError("--speeds-rpm: speeds must not be negative");
  const auto orders = parseOrders(args);
  const std::size_t count = countOption(args, "modes", 6);
  const auto rotor = model::readModelFile(path);
  const sim::RotorAssembler asmb(rotor);
  const sim::ModalAnalysis analysis(asmb);
  const auto warnings = sim::conditioningWarnings(asmb);
  printModelWarnings("campbell", warnings);
  const auto start = std::chrono::steady_clock::now();
  const auto d = sim::computeCampbell(analysis, speeds, { count, 4 });
  std::vector<sim::CriticalSpeed> crit;
  // A range given downwards (6000:0:5) has the same critical speeds as upwards.
  const auto [lowest, highest] = std::minmax_element(speeds.begin(), speeds.end());
  if (speeds.size() >= 2 && *highest > *lowest)
  {
    sim::CriticalSpeedOptions o;
    o.minRpm = *lowest;
    o.maxRpm = *highest;
    o.gridSpeeds = speeds.size();
    o.orders = orders;
    o.modeCount = count;
    // The critical speeds are bracketed on the diagram just computed (the same grid and tracks
    // findCriticalSpeeds would compute again); a downward range gets its own ascending grid.
    crit = std::is_sorted(speeds.begin(), speeds.end()) ? sim::findCriticalSpeeds(analysis, d, o)
                                                        : sim::findCriticalSpeeds(analysis, o);
  }
  if (args.flag("json"))
  {
    twin::CampbellRun run = twin::campbellRunOf(d, orders, crit);
    run.computeMs = msSince(start);
    printRunDocument(run, path, modelWarningsJson(warnings));
    return 0;
  }
  std::cout << path
            << ": Campbell diagram, damped natural frequencies [Hz], modes tracked by "
               "MAC\n  speed_rpm";
  for (std::size_t t = 0; t < d.tracks.size(); ++t)
    std::cout << "  " << fmt("%4.0f", static_cast<double>(t + 1)) << "-"
              << (d.tracks[t].whirl == sim::Whirl::Forward    ? "FW"
                  : d.tracks[t].whirl == sim::Whirl::Backward ? "BW"
                                                              : "--")
              << "  ";
  std::cout << "\n";
  for (std::size_t s = 0; s < speeds.size(); ++s)
  {
    std::cout << "  " << fmt("%9.1f", speeds[s]);
    for (const auto& t : d.tracks)
      std::cout << fmt("%10.3f", t.points[s].dampedFrequencyHz);
    std::cout << "\n";
  }
  printCritical(std::cout, crit);
  return 0;
}

int runCriticalSpeeds(const Args& args)
{
  const std::string path = args.positional(0, "MODEL");
  sim::CriticalSpeedOptions o;
  o.maxRpm = args.number("max-rpm", 10000.0);
  if (!(o.maxRpm > 0))
    throw UsageError("--max-rpm must be positive");
  o.orders = parseOrders(args);
  o.modeCount = countOption(args, "modes", 8);
  const auto rotor = model::readModelFile(path);
  const sim::RotorAssembler asmb(rotor);
  const sim::ModalAnalysis analysis(asmb);
  const auto warnings = sim::conditioningWarnings(asmb);
  printModelWarnings("critical-speeds", warnings);
  const auto start = std::chrono::steady_clock::now();
  const auto crit = sim::findCriticalSpeeds(analysis, o);
  if (args.flag("json"))
  {
    const twin::CriticalSpeedsRun run{
      o.minRpm, o.maxRpm, o.orders, twin::runCriticalSpeedsOf(crit), msSince(start)
    };
    printRunDocument(run, path, modelWarningsJson(warnings));
    return 0;
  }
  std::cout << path << ": 0 - " << fmt("%g", o.maxRpm) << " rpm\n";
  printCritical(std::cout, crit);
  return 0;
}

int runCriticalSpeedMap(const Args& args)
{
  const std::string path = args.positional(0, "MODEL");
  sim::CriticalSpeedMapOptions o;
  o.minStiffnessNPerM = args.number("kmin", 1e4);
  o.maxStiffnessNPerM = args.number("kmax", 1e9);
  o.points = countOption(args, "points", 26);
  if (!(o.minStiffnessNPerM > 0) || !(o.maxStiffnessNPerM > o.minStiffnessNPerM) || o.points < 2)
    throw UsageError("need 0 < --kmin < --kmax and --points >= 2");
  const auto rotor = model::readModelFile(path);
  const sim::RotorAssembler asmb(rotor);
  const auto map = sim::computeCriticalSpeedMap(asmb, o);
  if (args.flag("json"))
  {
    Json rows = Json::array();
    for (const auto& r : map.criticalSpeedsRpm)
    {
      Json row = Json::array();
      for (const double v : r)
        row.push_back(jsonNumber(v));
      rows.push_back(row);
    }
    std::cout << Json{ { "model", path },
                       { "stiffness_n_per_m", map.stiffnessNPerM },
                       { "critical_speeds_rpm", rows } }
                   .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
              << "\n";
    return 0;
  }
  std::cout << path
            << ": undamped forward critical speeds [rpm] against isotropic bearing "
               "stiffness\n  k_N_per_m        1st         2nd         3rd         4th\n";
  for (std::size_t p = 0; p < map.stiffnessNPerM.size(); ++p)
  {
    std::cout << "  " << fmt("%10.3e", map.stiffnessNPerM[p]);
    for (const double v : map.criticalSpeedsRpm[p])
      std::cout << "  " << fmt("%10.1f", v);
    std::cout << "\n";
  }
  return 0;
}

void declareModel(CommandLine& line)
{
  line.positional("MODEL", "the rotor model (*.rotor.json)");
}

void declareModes(CommandLine& line, int fallback)
{
  line.value(
    "modes", "N", "how many modes (lowest first), 1 to 1000; default " + std::to_string(fallback));
}

void declareOrders(CommandLine& line)
{
  line.value("orders",
             "1,2",
             "the n x excitation lines whose crossings are critical speeds, whole numbers 1 to "
             "100; default 1");
}

const CommandRegistrar kModal{
  { "modal",
    "complex modes at a speed: frequencies, damping, log dec, whirl",
    [](CommandLine& line)
    {
      declareModel(line);
      line.value("speed-rpm", "S", "spin speed [rpm]; default 0 (at rest)");
      declareModes(line, 6);
      line.flag("full", "solve the full finite-element model instead of the reduced basis");
      line.flag("torsion", "include the torsional degree of freedom of every node");
      line.json();
    },
    &runModal }
};
const CommandRegistrar kCampbell{
  { "campbell",
    "Campbell diagram with MAC-tracked modes and the critical speeds in the range",
    [](CommandLine& line)
    {
      declareModel(line);
      line.requiredValue(
        "speeds-rpm", "A:B:N", "N spin speeds from A to B rpm inclusive (not negative)");
      declareOrders(line);
      declareModes(line, 6);
      line.json();
    },
    &runCampbell }
};
const CommandRegistrar kCritical{
  { "critical-speeds",
    "critical speeds (mode meets the n x line), refined to 0.1 rpm",
    [](CommandLine& line)
    {
      declareModel(line);
      line.value("max-rpm", "R", "highest spin speed searched [rpm]; default 10000");
      declareOrders(line);
      declareModes(line, 8);
      line.json();
    },
    &runCriticalSpeeds }
};
const CommandRegistrar kMap{
  { "critical-speed-map",
    "undamped critical speeds against isotropic bearing stiffness",
    [](CommandLine& line)
    {
      declareModel(line);
      line.value("kmin", "K", "lowest bearing stiffness [N/m]; default 1e4");
      line.value("kmax", "K", "highest bearing stiffness [N/m]; default 1e9");
      line.value(
        "points", "N", "stiffness values, spaced logarithmically from kmin to kmax; default 26");
      line.json();
    },
    &runCriticalSpeedMap }
};

} // namespace
} // namespace rotortwin::cli
