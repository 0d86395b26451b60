// The JSON library's type and range errors carry the JSON pointer of the value at fault, which
// model::plainJsonError puts into words. The library keeps this variant in its own ABI-tagged
// namespace, so this file links beside files built without it.
#define JSON_DIAGNOSTICS 1

/// Fault studies on a model file (src/sim/faults, src/sim/updating):
///   sweep MODEL --case LC1..LC5|all|FILE [--increments 1.05,...] [--speed-rpm R]
///         [--measured FILE|digest] [--shard K/N] [--out FILE] [--csv FILE] [--json]
///   montecarlo MODEL --spec FILE --samples N [--seed S] [--shard K/N] [--out FILE] [--json]
///   merge FILES... --out FILE
///   update MODEL --targets FILE --params P1,P2,... [--out MODEL2] [--json]
///   identify-faults MODEL --vectors FILE [--method ls|montecarlo|both] [--faults 1|2|auto]
///                   [--alpha A] [--samples N] [--json]
///   diagnose-twin LOG --model MODEL [--rpm R] [--keyphasor NAME] [--reference LOG] [--json]
///     with a keyphasor (--keyphasor or the log's own) the residuals are complex and carry the
///     phase (sim/faults/ResidualMonitor.h); without one, amplitudes only.
/// Amplitudes are zero-to-peak [m] in JSON, mm in the text tables. Findings use the signal
/// layer's Finding entries (kind, evidence, confidence, channel, frequency_hz).
#include "CommandRegistry.h"
#include "io/AtomicFile.h"
#include "model/JsonErrorText.h"

#include "io/RigLogReader.h"
#include "model/ModelFile.h"
#include "signal/Diagnosis.h"
#include "signal/Finding.h"
#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"
#include "sim/RotorAssembler.h"
#include "sim/faults/FaultForceIdentifier.h"
#include "sim/faults/FaultModel.h"
#include "sim/faults/LoadCaseStudy.h"
#include "sim/faults/MonteCarloStudy.h"
#include "sim/faults/ProbeReceptance.h"
#include "sim/faults/ResidualMonitor.h"
#include "sim/faults/Shard.h"
#include "sim/updating/ModelUpdater.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace rotortwin::cli
{

namespace
{
using Json = nlohmann::ordered_json;
using namespace rotortwin::sim::faults;

std::string readText(const std::string& path)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const std::string& path, const std::string& text)
{
  io::writeFileAtomically(path, text);
}

Shard shardOf(const Args& args)
{
  try
  {
    return args.value("shard") ? parseShard(*args.value("shard")) : Shard{};
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(std::string("--shard: ") + e.what());
  }
}

std::string fmt(const char* f, double v)
{
  if (!std::isfinite(v))
    return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// Measured amplitudes file: {"speed_rpm": 1200, "amplitude_kind": "zero_to_peak"|"peak_to_peak",
/// "amplitudes_m": {"X1": 2.9e-5, ...}}, or "digest" for the thesis' 20 Hz run.
MeasuredAmplitudes readMeasured(const std::string& path)
{
  if (path == "digest")
    return digestMeasured20Hz();
  try
  {
    const auto j = nlohmann::json::parse(readText(path));
    MeasuredAmplitudes m;
    m.speedRpm = j.at("speed_rpm").get<double>();
    const std::string kind = j.value("amplitude_kind", "zero_to_peak");
    if (kind != "zero_to_peak" && kind != "peak_to_peak")
      throw std::invalid_argument("/amplitude_kind: '" + kind + "' (zero_to_peak, peak_to_peak)");
    for (const auto& [probe, v] : j.at("amplitudes_m").items())
    {
      const double a = v.get<double>();
      if (!(a > 0.0) || !std::isfinite(a))
        throw std::invalid_argument("/amplitudes_m/" + probe + ": must be positive");
      m.probes.push_back(probe);
      m.amplitudeM.push_back(kind == "peak_to_peak" ? a / 2.0 : a);
    }
    return m;
  }
  catch (const nlohmann::json::exception& e)
  {
    throw std::runtime_error(path + ": " + model::plainJsonError(e.what()));
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
}

/// --case: LC1..LC5, "all", or a JSON file {"cases": [{"name": ..., "paths": [...]}]}.
std::vector<LoadCase> casesOf(const std::string& spec, const model::Rotor& rotor)
{
  if (spec == "all")
    return thesisLoadCases(rotor);
  std::vector<LoadCase> out;
  if (spec.rfind("LC", 0) == 0)
  {
    for (const auto& name : splitList(spec))
      out.push_back(thesisLoadCase(rotor, name));
    return out;
  }
  try
  {
    const auto j = nlohmann::json::parse(readText(spec));
    for (const auto& c : j.at("cases"))
      out.push_back({ c.at("name").get<std::string>(),
                      c.value("description", ""),
                      c.at("paths").get<std::vector<std::string>>() });
  }
  catch (const nlohmann::json::exception& e)
  {
    throw std::runtime_error(spec + ": " + model::plainJsonError(e.what()));
  }
  if (out.empty())
    throw std::runtime_error(spec + ": no load cases");
  return out;
}

int runSweep(const Args& args)
{
  const std::string modelPath = args.positional(0, "MODEL");
  const model::Rotor rotor = model::readModelFile(modelPath);
  SweepConfig config;
  config.cases = casesOf(args.value("case").value_or("all"), rotor);
  config.increments = thesisIncrements();
  if (auto inc = args.value("increments"))
  {
    config.increments.clear();
    for (const auto& t : splitList(*inc))
      config.increments.push_back(parseNumber(t, "--increments"));
  }
  std::optional<MeasuredAmplitudes> measured;
  if (auto m = args.value("measured"))
    measured = readMeasured(*m);
  config.speedRpm = args.number("speed-rpm", measured ? measured->speedRpm : 1200.0);
  const Shard shard = shardOf(args);
  LoadCaseStudy study(rotor, config);
  const auto items = study.run(shard);
  if (!shard.whole())
  {
    const std::string doc = sweepShardJson(config, study.probeNames(), items, shard, measured);
    if (auto out = args.value("out"))
      writeText(*out, doc + "\n");
    else
      std::cout << doc << "\n";
    return 0;
  }
  const SweepResult r = finishSweep(config, study.probeNames(), items, measured);
  const std::string doc = sweepResultJson(r);
  if (auto out = args.value("out"))
    writeText(*out, doc + "\n");
  if (auto csv = args.value("csv"))
    writeText(*csv, sweepResultCsv(r));
  if (args.flag("json"))
  {
    std::cout << doc << "\n";
    return 0;
  }
  std::cout << "load-case sweep of " << modelPath << " at " << fmt("%.1f", config.speedRpm)
            << " rpm, 1x amplitude zero-to-peak [mm]"
            << (measured ? ", error % against the measured run" : "") << "\n  case     factor";
  for (const auto& p : r.probes)
    std::cout << "  " << p << std::string(p.size() < 9 ? 9 - p.size() : 0, ' ');
  std::cout << "\n";
  for (std::size_t i = 0; i < r.items.size(); ++i)
  {
    const auto& it = r.items[i];
    const std::string name =
      it.caseIndex < 0 ? "baseline" : config.cases[static_cast<std::size_t>(it.caseIndex)].name;
    std::cout << "  " << name << std::string(name.size() < 9 ? 9 - name.size() : 0, ' ')
              << fmt("%5.2f", it.factor);
    for (std::size_t p = 0; p < r.probes.size(); ++p)
      std::cout << "  " << fmt("%.4f", it.amplitudeM[p] * 1e3)
                << (measured ? " (" + fmt("%+.0f", r.errorPercent[i][p]) + ")" : "");
    std::cout << "\n";
  }
  std::cout << "tornado (amplitude change % at the highest increment):\n";
  for (const auto& t : r.tornado)
  {
    std::cout << "  " << t.caseName << "  swing " << fmt("%6.2f", t.swingPercent) << " %:";
    for (std::size_t p = 0; p < r.probes.size(); ++p)
      std::cout << " " << r.probes[p] << " " << fmt("%+.2f", t.highChangePercent[p]);
    std::cout << "\n";
  }
  return 0;
}

int runMonteCarlo(const Args& args)
{
  const model::Rotor rotor = model::readModelFile(args.positional(0, "MODEL"));
  const std::string specPath = args.required("spec");
  MonteCarloSpec spec = parseMonteCarloSpec(readText(specPath), specPath);
  const double samples = args.number("samples", 100);
  if (samples < 1 || samples != std::floor(samples) || samples > 1e7)
    throw UsageError("--samples must be a whole number from 1 to 1e7");
  spec.samples = static_cast<std::size_t>(samples);
  const double seed = args.number("seed", 1);
  if (seed < 0 || seed != std::floor(seed))
    throw UsageError("--seed must be a whole number >= 0");
  spec.seed = static_cast<std::uint64_t>(seed);
  const Shard shard = shardOf(args);
  MonteCarloStudy study(rotor, spec);
  const auto run = study.run(shard);
  std::string doc;
  std::optional<MonteCarloResult> result;
  if (shard.whole())
  {
    result = finishMonteCarlo(spec, study.probeNames(), run);
    doc = monteCarloResultJson(*result);
  }
  else
    doc = monteCarloShardJson(spec, study.probeNames(), run, shard);
  if (auto out = args.value("out"))
    writeText(*out, doc + "\n");
  if (args.flag("json") || (!result && !args.value("out")))
  {
    std::cout << doc << "\n";
    return 0;
  }
  if (!result)
  {
    std::cout << "shard " << shard.index << "/" << shard.count << ": " << run.size()
              << " samples written to " << *args.value("out") << "\n";
    return 0;
  }
  std::cout << "Monte Carlo: " << spec.samples << " samples, seed " << spec.seed
            << "; 1x amplitude percentiles [mm, zero-to-peak]\n";
  for (std::size_t s = 0; s < spec.speedsRpm.size(); ++s)
  {
    std::cout << "  " << fmt("%.0f", spec.speedsRpm[s]) << " rpm\n";
    for (std::size_t p = 0; p < result->probes.size(); ++p)
    {
      std::cout << "    " << result->probes[p];
      for (std::size_t k = 0; k < spec.percentiles.size(); ++k)
        std::cout << "  p" << fmt("%g", spec.percentiles[k]) << " "
                  << fmt("%.4f", result->envelope[k][s][p] * 1e3);
      std::cout << "\n";
    }
  }
  return 0;
}

int runMerge(const Args& args)
{
  const std::string out = args.required("out");
  std::vector<std::string> texts, names = args.positionals();
  if (names.empty())
    throw UsageError("merge: no shard files given");
  for (const auto& n : names)
  {
    if (std::filesystem::absolute(n) == std::filesystem::absolute(out))
      throw UsageError("merge: --out " + out + " is one of the inputs");
    texts.push_back(readText(n));
  }
  std::string kind;
  try
  {
    kind = nlohmann::json::parse(texts.front()).value("kind", "");
  }
  catch (const nlohmann::json::exception& e)
  {
    throw std::runtime_error(names.front() + ": " + model::plainJsonError(e.what()));
  }
  std::string doc;
  if (kind == "sweep-shard")
    doc = sweepResultJson(mergeSweepShards(texts, names));
  else if (kind == "montecarlo-shard")
    doc = monteCarloResultJson(mergeMonteCarloShards(texts, names));
  else
    throw std::runtime_error(names.front() + ": not a sweep or montecarlo shard (kind '" + kind +
                             "')");
  writeText(out, doc + "\n");
  std::cout << "merged " << names.size() << " shards into " << out << "\n";
  return 0;
}

int runUpdate(const Args& args)
{
  const std::string modelPath = args.positional(0, "MODEL");
  const model::Rotor rotor = model::readModelFile(modelPath);
  const std::string targetsPath = args.required("targets");
  const auto targets = sim::updating::parseUpdateTargets(readText(targetsPath), targetsPath);
  const auto params = splitList(args.required("params"));
  sim::updating::UpdateOptions o;
  o.maxIterations = static_cast<int>(args.number("max-iterations", 50));
  if (auto out = args.value("out"))
    if (std::filesystem::exists(*out) &&
        std::filesystem::equivalent(std::filesystem::path(*out), std::filesystem::path(modelPath)))
      throw UsageError("update: --out must not overwrite the input model " + modelPath);
  sim::updating::ModelUpdater updater(rotor, params, targets);
  const auto r = updater.run(o);
  if (auto out = args.value("out"))
  {
    model::Rotor updated = r.updated;
    updated.notes.push_back("Updated by rotortwin-cli update from " + modelPath + " against " +
                            targetsPath + " (Levenberg-Marquardt, " + std::to_string(r.iterations) +
                            " iterations).");
    model::writeModelFile(updated, *out);
  }
  if (args.flag("json"))
  {
    std::cout << sim::updating::updateResultJson(r) << "\n";
    return 0;
  }
  std::cout << "model updating of " << modelPath << ": cost " << fmt("%.4g", r.costBefore) << " -> "
            << fmt("%.4g", r.costAfter) << " in " << r.iterations << " iterations"
            << (r.converged ? "" : " (not converged)") << "\n";
  for (const auto& p : r.parameters)
    std::cout << "  " << p.path << ": " << fmt("%.6g", p.initial) << " -> " << fmt("%.6g", p.value)
              << " +- " << fmt("%.3g", p.standardDeviation)
              << (p.identifiable ? "" : "  NOT IDENTIFIABLE") << "\n";
  std::cout << "targets (model before -> after):\n";
  std::size_t k = 0; // residual index; a vector target has two residuals (real, imag)
  for (std::size_t t = 0; t < r.modelBefore.size() && k < r.targetLabels.size(); ++t)
  {
    std::string label = r.targetLabels[k];
    const bool vector = label.size() > 7 && label.compare(label.size() - 7, 7, " (real)") == 0;
    if (vector)
      label.resize(label.size() - 7);
    std::cout << "  " << label << ": " << fmt("%.6g", r.modelBefore[t]) << " -> "
              << fmt("%.6g", r.modelAfter[t]) << "\n";
    k += vector ? 2 : 1;
  }
  for (const auto& w : r.warnings)
    std::cout << "warning: " << w << "\n";
  return 0;
}

/// Vectors file: {"vectors": [{"speed_rpm": 1200, "order": 1, "probe": "X1",
/// "amplitude_m": 2.9e-5, "phase_deg": 40}, ...]}; amplitude zero-to-peak, phase lag.
std::vector<HarmonicMeasurement> readVectors(const std::string& path, const model::Rotor& rotor)
{
  std::map<std::pair<double, int>, HarmonicMeasurement> sets;
  try
  {
    const auto j = nlohmann::json::parse(readText(path));
    const auto& arr = j.at("vectors");
    for (std::size_t k = 0; k < arr.size(); ++k)
    {
      const auto& v = arr[k];
      const std::string where = "/vectors/" + std::to_string(k);
      const double rpm = v.at("speed_rpm").get<double>();
      const int order = v.value("order", 1);
      const std::string probe = v.at("probe").get<std::string>();
      const double a = v.at("amplitude_m").get<double>();
      const double ph = v.value("phase_deg", 0.0);
      if (!std::isfinite(a) || a < 0.0 || !std::isfinite(ph))
        throw std::invalid_argument(where + ": amplitude_m and phase_deg must be finite");
      std::size_t p = 0;
      while (p < rotor.probes.size() && rotor.probes[p].name != probe)
        ++p;
      if (p == rotor.probes.size())
        throw std::invalid_argument(where + "/probe: '" + probe + "' is not a model probe");
      auto& set = sets[{ rpm, order }];
      if (set.probePhasors.size() == 0)
      {
        set.speedRpm = rpm;
        set.order = order;
        set.probePhasors = Eigen::VectorXcd::Constant(
          static_cast<Eigen::Index>(rotor.probes.size()), std::complex<double>(NAN, NAN));
      }
      set.probePhasors(static_cast<Eigen::Index>(p)) = phasorFromAmplitudePhase(a, ph);
    }
  }
  catch (const nlohmann::json::exception& e)
  {
    throw std::runtime_error(path + ": " + model::plainJsonError(e.what()));
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  std::vector<HarmonicMeasurement> out;
  for (auto& [key, m] : sets)
    out.push_back(m);
  if (out.empty())
    throw std::runtime_error(path + ": no vectors");
  return out;
}

Json identificationJson(const OrderIdentification& id)
{
  Json map = Json::array();
  for (const auto& c : id.candidates)
    map.push_back({ { "node", c.node },
                    { "position_m", c.positionM },
                    { "relative_residual", c.relativeResidual } });
  const auto& b = id.bestFit();
  Json best{ { "node", b.node },
             { "position_m", b.positionM },
             { "relative_residual", b.relativeResidual } };
  if (id.load == EquivalentLoad::Unbalance)
  {
    const auto u = b.parameters(0);
    double ang = std::arg(u) * 180.0 / 3.14159265358979323846;
    if (ang < 0)
      ang += 360.0;
    best["unbalance_g_mm"] = std::abs(u) * 1e6;
    best["unbalance_angle_deg"] = ang;
  }
  else
  {
    const char* names[] = { "fx", "fy", "mx", "my" };
    for (Eigen::Index k = 0; k < b.parameters.size(); ++k)
    {
      double ang = std::arg(b.parameters(k)) * 180.0 / 3.14159265358979323846;
      if (ang < 0)
        ang += 360.0;
      best[std::string(names[k]) + (k < 2 ? "_n" : "_n_m")] = std::abs(b.parameters(k));
      best[std::string(names[k]) + "_phase_deg"] = ang;
    }
  }
  return { { "order", id.order },
           { "method", id.method },
           { "load", toString(id.load) },
           { "equations", id.measurementCount },
           { "evaluations", id.evaluations },
           { "best", best },
           { "summary", id.describeBest() },
           { "residual_map", map } };
}

Json loadJson(EquivalentLoad load, std::size_t node, double z, const Eigen::VectorXcd& x)
{
  Json j{ { "node", node }, { "position_m", z } };
  if (load == EquivalentLoad::Unbalance)
  {
    double ang = std::arg(x(0)) * 180.0 / 3.14159265358979323846;
    if (ang < 0)
      ang += 360.0;
    j["unbalance_g_mm"] = std::abs(x(0)) * 1e6;
    j["unbalance_angle_deg"] = ang;
    return j;
  }
  const char* names[] = { "fx", "fy", "mx", "my" };
  for (Eigen::Index k = 0; k < x.size(); ++k)
  {
    double ang = std::arg(x(k)) * 180.0 / 3.14159265358979323846;
    if (ang < 0)
      ang += 360.0;
    j[std::string(names[k]) + (k < 2 ? "_n" : "_n_m")] = std::abs(x(k));
    j[std::string(names[k]) + "_phase_deg"] = ang;
  }
  return j;
}

/// Two-fault search: the faults reported ("faults": one or two entries) and the F-test.
Json twoFaultJson(const TwoFaultIdentification& t, bool forceTwo)
{
  Json faults = Json::array();
  const bool two = forceTwo || t.secondFaultNeeded;
  if (two)
  {
    faults.push_back(
      loadJson(t.load, t.bestPair.nodeA, t.bestPair.positionAM, t.bestPair.parametersA));
    faults.push_back(
      loadJson(t.load, t.bestPair.nodeB, t.bestPair.positionBM, t.bestPair.parametersB));
  }
  else
  {
    const auto& b = t.single.bestFit();
    faults.push_back(loadJson(t.load, b.node, b.positionM, b.parameters));
  }
  return {
    { "order", t.order },
    { "method", "least-squares-pairs" },
    { "load", toString(t.load) },
    { "faults", faults },
    { "relative_residual",
      two ? t.bestPair.relativeResidual : t.single.bestFit().relativeResidual },
    { "relative_residual_one_fault", t.single.bestFit().relativeResidual },
    { "relative_residual_two_faults", t.bestPair.relativeResidual },
    { "pairs_tried", t.pairsTried },
    { "weighting", t.weighting == Weighting::Relative ? "relative" : "absolute" },
    { "f_test",
      { { "f", std::isfinite(t.fStatistic) ? Json(t.fStatistic) : Json(nullptr) },
        { "dof1", t.dof1 },
        { "dof2", t.dof2 },
        { "p_value", t.pValue },
        { "alpha", t.alpha },
        { "alpha_per_pair", t.alpha / static_cast<double>(std::max<std::size_t>(t.pairsTried, 1)) },
        { "second_fault_needed", t.secondFaultNeeded } } },
    { "summary",
      two && !t.secondFaultNeeded
        ? "two faults requested (the F-test does not need the second): " + t.describe(true)
        : t.describe() }
  };
}

signal::Finding findingOf(const OrderIdentification& id)
{
  signal::Finding f;
  f.kind = id.order == 1 ? "unbalance" : "misalignment";
  f.evidence = id.describeBest() + " [" + id.method + "]";
  f.confidence = std::max(0.0, std::min(1.0, 1.0 - id.bestFit().relativeResidual));
  return f;
}

int runIdentify(const Args& args)
{
  const model::Rotor rotor = model::readModelFile(args.positional(0, "MODEL"));
  const auto data = readVectors(args.required("vectors"), rotor);
  const std::string method = args.value("method").value_or("ls");
  if (method != "ls" && method != "montecarlo" && method != "both")
    throw UsageError("--method must be ls, montecarlo or both");
  const std::string faultCount = args.value("faults").value_or("1");
  if (faultCount != "1" && faultCount != "2" && faultCount != "auto")
    throw UsageError("--faults must be 1, 2 or auto");
  const double alpha = args.number("alpha", 1e-2);
  if (!(alpha > 0.0 && alpha < 1.0))
    throw UsageError("--alpha must be between 0 and 1");
  sim::RotorAssembler assembler(rotor);
  FaultForceIdentifier identifier(assembler, data);
  MonteCarloSearchOptions mc;
  mc.samplesPerNode = static_cast<std::size_t>(args.number("samples", 3000));
  mc.seed = static_cast<std::uint64_t>(args.number("seed", 1));
  std::vector<OrderIdentification> ids;
  std::vector<TwoFaultIdentification> pairs;
  for (int order : identifier.orders())
  {
    EquivalentLoad load = FaultForceIdentifier::defaultLoadFor(order);
    if (args.flag("moments") && order != 1)
      load = EquivalentLoad::ForceAndMoment;
    if (method != "montecarlo")
      ids.push_back(identifier.leastSquares(order, load));
    if (method != "ls")
      ids.push_back(identifier.monteCarlo(order, load, mc));
    if (faultCount != "1")
    {
      try
      {
        pairs.push_back(identifier.twoFaults(order, load, alpha));
      }
      catch (const std::invalid_argument& e)
      {
        throw std::runtime_error(std::string("--faults ") + faultCount + ": " + e.what());
      }
    }
  }
  std::vector<signal::Finding> findings;
  if (pairs.empty())
    for (const auto& id : ids)
      findings.push_back(findingOf(id));
  for (const auto& t : pairs)
  {
    const bool two = faultCount == "2" || t.secondFaultNeeded;
    signal::Finding f;
    f.kind = t.order == 1 ? "unbalance" : "misalignment";
    f.evidence = t.describe(two) + " [least-squares-pairs]";
    f.confidence = std::max(
      0.0,
      std::min(1.0,
               1.0 - (two ? t.bestPair.relativeResidual : t.single.bestFit().relativeResidual)));
    findings.push_back(f);
  }
  signal::sortByConfidence(findings);
  if (args.flag("json"))
  {
    Json j;
    j["model"] = rotor.name;
    Json arr = Json::array();
    for (const auto& id : ids)
      arr.push_back(identificationJson(id));
    j["identifications"] = arr;
    if (!pairs.empty())
    {
      Json pj = Json::array();
      for (const auto& t : pairs)
        pj.push_back(twoFaultJson(t, faultCount == "2"));
      j["multiple_faults"] = pj;
    }
    Json fj = Json::array();
    for (const auto& f : findings)
      fj.push_back({ { "kind", f.kind },
                     { "evidence", f.evidence },
                     { "confidence", f.confidence },
                     { "channel", f.channel },
                     { "frequency_hz", nullptr } });
    j["findings"] = fj;
    std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  for (const auto& id : ids)
  {
    std::cout << id.method << ": " << id.describeBest() << "\n  residual map:";
    for (const auto& c : id.candidates)
      if (c.node % 5 == 0 || c.node == id.bestFit().node)
        std::cout << " " << fmt("%.3f", c.positionM) << ":" << fmt("%.2g", c.relativeResidual);
    std::cout << "\n";
  }
  for (const auto& t : pairs)
    std::cout << "two-fault search (" << t.pairsTried << " pairs): "
              << (faultCount == "2" && !t.secondFaultNeeded
                    ? "two faults requested (the F-test does not need the second): "
                    : "")
              << t.describe(faultCount == "2") << "\n";
  return 0;
}

/// Metres per unit of a displacement channel (probe scale 7.874 V/mm for volts).
double metresPerUnit(const std::string& unit, const std::string& channel, const std::string& file)
{
  if (unit == "m")
    return 1.0;
  if (unit == "mm")
    return 1e-3;
  if (unit == "um" || unit == "\xC2\xB5m" || unit == "micron")
    return 1e-6;
  if (unit == "mil")
    return 25.4e-6;
  if (unit == "V")
    return 1e-3 / 7.874;
  throw std::runtime_error(file + ": channel '" + channel + "' has unit '" + unit +
                           "'; diagnose-twin needs displacement (m, mm, um, mil, or V at 7.874 "
                           "V/mm)");
}

struct LogVectors
{
  NxRecord record;
  bool withPhase = false;
  std::vector<signal::Finding> findings;
  nlohmann::ordered_json channels = nlohmann::ordered_json::array();
};

/// The keyphasor channel of a log: --keyphasor NAME, else the one the log or its channel map
/// names; nullptr when there is none.
const io::Channel* keyphasorOf(const io::RigLog& log, const std::optional<std::string>& name)
{
  if (name)
  {
    const io::Channel* c = log.find(*name);
    if (c == nullptr)
      throw std::runtime_error(log.sourcePath + ": no keyphasor channel '" + *name + "'");
    return c;
  }
  if (log.keyphasorChannel && *log.keyphasorChannel < log.channels.size())
    return &log.channels[*log.keyphasorChannel];
  return nullptr;
}

/// 1x..3x per model probe from a log and the signal layer's own spectral findings. With a
/// keyphasor: complex nx vectors (synchronous resampling, vector mean over the revolutions,
/// Bently lag) and the mean speed; without: amplitudes from the channel diagnosis.
LogVectors vectorsOfLog(const std::string& path,
                        const model::Rotor& rotor,
                        double rpm,
                        const std::optional<std::string>& keyphasorName)
{
  const io::RigLog log = io::readRigLog(path);
  LogVectors out;
  const io::Channel* kp = keyphasorOf(log, keyphasorName);
  std::optional<signal::KeyphasorPulses> pulses;
  if (kp != nullptr)
  {
    try
    {
      pulses = signal::detectKeyphasor(kp->samples, kp->sampleRateHz);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::runtime_error(path + ": keyphasor channel '" + kp->name + "': " + e.what());
    }
    if (!(rpm > 0.0))
      rpm = signal::speedProfile(*pulses).meanRpm();
  }
  if (!(rpm > 0.0))
    throw UsageError("diagnose-twin: --rpm R (the run's speed) is required without a keyphasor");
  out.withPhase = pulses.has_value();
  out.record.speedRpm = rpm;
  signal::DiagnosisOptions o;
  o.shaftHz = rpm / 60.0;
  std::size_t found = 0;
  const std::vector<int> orders{ 1, 2, 3 };
  for (const auto& probe : rotor.probes)
  {
    const io::Channel* ch = nullptr;
    for (const auto& c : log.channels)
      if (c.name == probe.name)
        ch = &c;
    std::vector<std::complex<double>> v(3, std::complex<double>(NAN, 0.0));
    if (ch != nullptr && ch->samples.size() > 1 && ch->sampleRateHz > 0.0)
    {
      ++found;
      o.channel = ch->name;
      o.unit = ch->unit;
      const double scale = metresPerUnit(ch->unit, ch->name, path);
      const signal::ChannelDiagnosis d = signal::diagnoseChannel(ch->samples, ch->sampleRateHz, o);
      if (pulses)
      {
        try
        {
          const signal::VectorTrack track = signal::trackVectors(
            signal::resampleSynchronous(
              ch->samples, ch->sampleRateHz, *pulses, 128, ch->startOffsetS - kp->startOffsetS),
            orders,
            ch->unit);
          for (std::size_t h = 0; h < 3; ++h)
            v[h] = track.mean(orders[h]).phasor() * scale;
        }
        catch (const std::invalid_argument& e)
        {
          throw std::runtime_error(path + ": channel '" + ch->name + "': " + e.what());
        }
      }
      else
        for (std::size_t h = 0; h < 3 && h < d.harmonicAmplitude.size(); ++h)
          v[h] = d.harmonicAmplitude[h] * scale;
      out.findings.insert(out.findings.end(), d.findings.begin(), d.findings.end());
      nlohmann::ordered_json cj{
        { "channel", ch->name },
        { "zone",
          d.zone ? nlohmann::ordered_json(signal::toString(*d.zone))
                 : nlohmann::ordered_json(nullptr) },
        { "rms_velocity_mm_per_s",
          d.rmsVelocityMmPerS ? nlohmann::ordered_json(*d.rmsVelocityMmPerS)
                              : nlohmann::ordered_json(nullptr) },
        { "amplitude_m", { std::abs(v[0]), std::abs(v[1]), std::abs(v[2]) } }
      };
      if (pulses)
        cj["phase_deg"] = { signal::phaseLagDegOf(v[0]),
                            signal::phaseLagDegOf(v[1]),
                            signal::phaseLagDegOf(v[2]) };
      out.channels.push_back(cj);
    }
    out.record.value.push_back(v);
  }
  if (found == 0)
    throw std::runtime_error(path + ": no channel named like a model probe (" +
                             rotor.probes.front().name + ", ...)");
  return out;
}

int runDiagnoseTwin(const Args& args)
{
  const std::string logPath = args.positional(0, "LOG");
  const model::Rotor rotor = model::readModelFile(args.required("model"));
  const std::vector<int> orders{ 1, 2, 3 };
  LogVectors measured =
    vectorsOfLog(logPath, rotor, args.number("rpm", 0.0), args.value("keyphasor"));
  const double rpm = measured.record.speedRpm;
  const FaultResponse twinResponse = faultResponse(rotor, {}, rpm, true);
  const NxRecord twin = twinRecord(twinResponse, orders);
  std::vector<std::string> probes;
  for (const auto& p : rotor.probes)
    probes.push_back(p.name);
  ResidualMonitor monitor(probes, orders, !measured.withPhase);
  // Missing probes: compare as equal to the twin (no evidence either way).
  for (std::size_t p = 0; p < probes.size(); ++p)
    for (std::size_t o = 0; o < orders.size(); ++o)
      if (!std::isfinite(measured.record.value[p][o].real()))
        measured.record.value[p][o] = twin.value[p][o];
  std::string thresholds = "25 % of the twin amplitude, at least 2 um; phase 30 deg";
  if (auto ref = args.value("reference"))
  {
    LogVectors healthy = vectorsOfLog(*ref, rotor, rpm, args.value("keyphasor"));
    if (healthy.withPhase != measured.withPhase)
      throw std::runtime_error(*ref + ": the reference and " + logPath +
                               " must both have a keyphasor or both not");
    for (std::size_t p = 0; p < probes.size(); ++p)
      for (std::size_t o = 0; o < orders.size(); ++o)
        if (!std::isfinite(healthy.record.value[p][o].real()))
          healthy.record.value[p][o] = twin.value[p][o];
    monitor.learn({ healthy.record }, { twin });
    thresholds = "learned from " + *ref;
  }
  const auto residuals = monitor.evaluate(measured.record, twin);
  std::vector<signal::Finding> findings = residualFindings(residuals, rpm);
  for (auto& f : measured.findings)
    findings.push_back(f);
  signal::sortByConfidence(findings);
  if (args.flag("json"))
  {
    Json j;
    j["file"] = logPath;
    j["model"] = rotor.name;
    j["speed_rpm"] = rpm;
    j["thresholds"] = thresholds;
    j["amplitude_kind"] = "zero_to_peak";
    j["residual_kind"] = measured.withPhase ? "complex" : "magnitude";
    j["phase_convention"] = "lag from the keyphasor pulse to the next positive peak, degrees; "
                            "difference = measured - twin in (-180, 180]";
    j["channels"] = measured.channels;
    Json rj = Json::array();
    for (const auto& r : residuals)
    {
      Json e{ { "probe", r.probe },
              { "order", r.order },
              { "measured_m", r.measuredM },
              { "twin_m", r.twinM },
              { "residual_m", r.residualM },
              { "threshold_m", r.thresholdM },
              { "amplitude_residual_m", r.amplitudeResidualM },
              { "amplitude_threshold_m", r.amplitudeThresholdM },
              { "amplitude_exceeded", r.amplitudeExceeded } };
      if (r.phaseValid)
      {
        e["measured_phase_deg"] = r.measuredPhaseDeg;
        e["twin_phase_deg"] = r.twinPhaseDeg;
        e["phase_difference_deg"] = r.phaseDifferenceDeg;
        e["phase_threshold_deg"] = r.phaseThresholdDeg;
      }
      else
        e["phase_difference_deg"] = nullptr;
      e["phase_exceeded"] = r.phaseExceeded;
      e["exceeded"] = r.exceeded;
      rj.push_back(e);
    }
    j["residuals"] = rj;
    Json fj = Json::array();
    for (const auto& f : findings)
    {
      Json e{ { "kind", f.kind },
              { "evidence", f.evidence },
              { "confidence", f.confidence },
              { "channel", f.channel } };
      e["frequency_hz"] = f.frequencyHz ? Json(*f.frequencyHz) : Json(nullptr);
      fj.push_back(e);
    }
    j["findings"] = fj;
    std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  std::cout << logPath << " against the twin " << rotor.name << " at " << fmt("%.1f", rpm)
            << " rpm (thresholds: " << thresholds << ")\n";
  for (const auto& r : residuals)
  {
    std::cout << "  " << r.probe << " " << r.order << "x  measured "
              << fmt("%.2f", r.measuredM * 1e6) << " um  twin " << fmt("%.2f", r.twinM * 1e6)
              << " um  residual " << fmt("%.2f", r.residualM * 1e6) << " um";
    if (r.phaseValid)
      std::cout << "  phase " << fmt("%.1f", r.measuredPhaseDeg) << " vs "
                << fmt("%.1f", r.twinPhaseDeg) << " deg (" << fmt("%+.1f", r.phaseDifferenceDeg)
                << ")";
    std::cout << (r.exceeded ? "  EXCEEDS" : "") << "\n";
  }
  std::cout << (findings.empty() ? "findings: none\n" : "findings:\n");
  for (const auto& f : findings)
    std::cout << "  " << f.kind << "  confidence " << fmt("%.2f", f.confidence) << "  ["
              << f.channel << "] " << f.evidence << "\n";
  return 0;
}

void declareShard(CommandLine& line)
{
  line.value("shard", "K/N", "run only the K-th of N equal parts (merge the parts afterwards)");
}

const CommandRegistrar kSweep{
  { "sweep",
    "thesis load-case study (bearing stiffness increments) with errors and a tornado table",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model (*.rotor.json)");
      line.value("case",
                 "LC1..LC5|all|FILE",
                 "the thesis' load cases, all of them, or a load-case file; default all");
      line.value("increments",
                 "1.05,...",
                 "stiffness factors applied in turn; default the thesis' increments");
      line.value("speed-rpm", "R", "spin speed [rpm]; default the measurement's, else 1200");
      line.value("measured",
                 "FILE|digest",
                 "measured response compared with (a file, or the thesis digest)");
      declareShard(line);
      line.value("out", "FILE", "write the result (JSON)");
      line.value("csv", "FILE", "write the table as CSV");
      line.json();
    },
    &runSweep }
};
const CommandRegistrar kMonteCarlo{
  { "montecarlo",
    "Monte Carlo over parameter distributions: 1x response envelopes per speed and probe",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model (*.rotor.json)");
      line.requiredValue("spec", "FILE", "the parameter distributions and speeds (JSON)");
      line.value("samples", "N", "samples drawn; default 100");
      line.value("seed", "S", "seed of the random numbers; default 1");
      declareShard(line);
      line.value("out", "FILE", "write the result (JSON)");
      line.json();
    },
    &runMonteCarlo }
};
const CommandRegistrar kMerge{ { "merge",
                                 "merge sweep or montecarlo shards into the unsharded result",
                                 [](CommandLine& line)
                                 {
                                   line.positional(
                                     "FILES",
                                     "the shard results (--out files of sweep or montecarlo)",
                                     Arity::OneOrMore);
                                   line.requiredValue("out", "FILE", "the merged result written");
                                 },
                                 &runMerge } };
const CommandRegistrar kUpdate{
  { "update",
    "model updating (Levenberg-Marquardt) with parameter standard deviations and correlations",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model (*.rotor.json)");
      line.requiredValue("targets", "FILE", "the measured targets (JSON)");
      line.requiredValue("params", "P1,P2,...", "the model parameters updated (JSON pointers)");
      line.value("max-iterations", "N", "iterations at most; default 50");
      line.value("out", "MODEL2", "write the updated model");
      line.json();
    },
    &runUpdate }
};
const CommandRegistrar kIdentify{
  { "identify-faults",
    "equivalent fault forces by complex least squares per node (Bachschmid et al. 2002) or the "
    "thesis' random search",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model (*.rotor.json)");
      line.requiredValue("vectors", "FILE", "the measured nx vectors per probe (vector table)");
      line.value("method",
                 "ls|montecarlo|both",
                 "least squares per node, the random search, or both; default ls");
      line.flag("moments", "fit a moment as well as a force at each node (order 1)");
      line.value("faults", "1|2|auto", "faults sought at once; default 1");
      line.value("alpha", "A", "significance level of the test for a second fault; default 0.01");
      line.value("samples", "N", "random search: samples per node; default 3000");
      line.value("seed", "S", "random search: seed; default 1");
      line.json();
    },
    &runIdentify }
};
const CommandRegistrar kDiagnoseTwin{
  { "diagnose-twin",
    "residuals of a measured log against the twin per probe and harmonic (with the phase when "
    "the log has a keyphasor), with findings",
    [](CommandLine& line)
    {
      line.positional("LOG", "the measured rig log");
      line.requiredValue("model", "MODEL", "the twin (*.rotor.json)");
      line.value("rpm", "R", "shaft speed [rpm]; default from the keyphasor");
      line.value("keyphasor", "NAME", "keyphasor channel; default the one the log names");
      line.value("reference", "LOG", "a healthy log: residuals relative to it");
      line.json();
    },
    &runDiagnoseTwin }
};

} // namespace

} // namespace rotortwin::cli
