// The JSON library's type and range errors carry the JSON pointer of the value at fault, which
// model::plainJsonError puts into words. The library keeps this variant in its own ABI-tagged
// namespace, so this file links beside files built without it.
#define JSON_DIAGNOSTICS 1

/// Fault studies on a model file (src/sim/faults, src/sim/updating):
///   sweep MODEL --case LC1..LC5|all|FILE [--increments 1.05,...] [--speed-rpm R]
///         [--measured FILE|digest] [--shard K/N] [--out FILE] [--csv FILE] [--json]
///   montecarlo MODEL --spec FILE --samples N [--seed S] [--shard K/N] [--out FILE] [--json]
///   merge FILES... --out FILE
///   update MODEL --params P1,P2,... [--targets FILE] [--log LOG --vector-probes P1[:W],...]
///          [--max-iterations N] [--out MODEL2] [--json]
///   identify-faults MODEL --vectors FILE [--method ls|montecarlo|both] [--faults 1|2|auto]
///                   [--alpha A] [--samples N] [--json]
///   diagnose-twin LOG --model MODEL [--rpm R] [--keyphasor NAME] [--reference LOG] [--json]
///     with a keyphasor (--keyphasor or the log's own) the residuals are complex and carry the
///     phase (sim/faults/ResidualMonitor.h); without one, amplitudes only.
/// Amplitudes are zero-to-peak [m] in JSON, mm in the text tables. Findings use the signal
/// layer's Finding entries (kind, evidence, confidence, channel, frequency_hz).
#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "OptionBinding.h"
#include "core/Conventions.h"
#include "io/AtomicFile.h"
#include "io/MeasuredVectorsFile.h"
#include "model/JsonErrorText.h"

#include "io/RigLogReader.h"
#include "model/ModelFile.h"
#include "signal/Diagnosis.h"
#include "signal/Finding.h"
#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"
#include "sim/faults/FaultForceIdentifier.h"
#include "sim/faults/FaultModel.h"
#include "sim/faults/LoadCaseStudy.h"
#include "sim/faults/MonteCarloStudy.h"
#include "sim/faults/ResidualMonitor.h"
#include "sim/faults/Shard.h"
#include "sim/updating/ModelUpdater.h"
#include "twin/FaultIdentification.h"
#include "twin/ModelUpdate.h"
#include "twin/TwinDiagnosis.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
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
  spec.samples = static_cast<std::size_t>(args.wholeNumber("samples", 100, 1, 1e7));
  spec.seed = static_cast<std::uint64_t>(args.wholeNumber("seed", 1, 0, kMaxExactSeed));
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
  twin::ModelUpdateInput input;
  std::string targetsPath;
  if (auto t = args.value("targets"))
  {
    targetsPath = *t;
    input.targets = sim::updating::parseUpdateTargets(readText(targetsPath), targetsPath);
  }
  input.parameterPaths = splitList(args.required("params"));
  std::optional<io::RigLog> log;
  if (auto logPath = args.value("log"))
  {
    log = io::readRigLog(*logPath);
    input.log = &*log;
    input.logSource = *logPath;
    const auto probes = splitList(args.value("vector-probes").value_or(""));
    if (probes.empty())
      throw UsageError("update: --log needs --vector-probes P1,P2,... (the probes whose 1x "
                       "vectors are fitted)");
    // PROBE or PROBE:WEIGHT, as the updating page's weight column (the weight of its residual).
    for (const auto& p : probes)
    {
      const auto colon = p.find(':');
      twin::LogVectorTarget target{ p.substr(0, colon), 1.0 };
      if (colon != std::string::npos)
      {
        target.weight = parseNumber(p.substr(colon + 1), "--vector-probes " + p);
        if (!(target.weight > 0.0))
          throw UsageError("--vector-probes " + p + ": the weight must be above 0");
      }
      if (target.probe.empty())
        throw UsageError("--vector-probes " + p + ": no probe name before the weight");
      input.logVectors.push_back(target);
    }
    readOption(args, twin::nxVectorOptionTable(), "keyphasor", input.vectors);
    readOption(args, twin::nxVectorOptionTable(), "samples-per-rev", input.vectors);
  }
  else if (args.value("vector-probes") || args.value("keyphasor") || args.value("samples-per-rev"))
    throw UsageError("update: --vector-probes, --keyphasor and --samples-per-rev need --log LOG "
                     "(the log the vectors are measured on)");
  if (targetsPath.empty() && !log)
    throw UsageError("update: give --targets FILE, --log LOG --vector-probes P1,..., or both");
  twin::ModelUpdateOptions options;
  readOptions(args, twin::modelUpdateOptionTable(), options);
  if (auto out = args.value("out"))
    if (std::filesystem::exists(*out) &&
        std::filesystem::equivalent(std::filesystem::path(*out), std::filesystem::path(modelPath)))
      throw UsageError("update: --out must not overwrite the input model " + modelPath);
  const twin::ModelUpdateRun run = twin::updateModel(rotor, input, options);
  for (const auto& n : run.notes)
    std::cerr << "note: " << n << "\n";
  const sim::updating::UpdateResult& r = run.result;
  std::string against = targetsPath;
  if (log)
    against +=
      (against.empty() ? "" : " and ") + std::string("the 1x vectors of ") + input.logSource;
  if (auto out = args.value("out"))
  {
    model::Rotor updated = r.updated;
    updated.notes.push_back("Updated by rotortwin-cli update from " + modelPath + " against " +
                            against + " (Levenberg-Marquardt, " + std::to_string(r.iterations) +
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

/// Vectors file (io/MeasuredVectorsFile.h): the file is checked by the reader, the probes here
/// against the model's.
std::vector<HarmonicMeasurement> readVectors(const std::string& path, const model::Rotor& rotor)
{
  std::map<std::pair<double, int>, HarmonicMeasurement> sets;
  for (const io::MeasuredVectorEntry& v : io::readMeasuredVectors(path))
  {
    std::size_t p = 0;
    while (p < rotor.probes.size() && rotor.probes[p].name != v.probe)
      ++p;
    if (p == rotor.probes.size())
      throw std::runtime_error(path + ": " + v.pointer + "/probe: '" + v.probe +
                               "' is not a model probe");
    auto& set = sets[{ v.speedRpm, v.order }];
    if (set.probePhasors.size() == 0)
    {
      set.speedRpm = v.speedRpm;
      set.order = v.order;
      set.probePhasors = Eigen::VectorXcd::Constant(static_cast<Eigen::Index>(rotor.probes.size()),
                                                    std::complex<double>(NAN, NAN));
    }
    set.probePhasors(static_cast<Eigen::Index>(p)) =
      phasorFromAmplitudePhase(v.amplitudeM, v.phaseLagDeg);
  }
  std::vector<HarmonicMeasurement> out;
  for (auto& [key, m] : sets)
    out.push_back(m);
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
  mc.samplesPerNode = static_cast<std::size_t>(args.wholeNumber("samples", 3000, 1, 1e7));
  mc.seed = static_cast<std::uint64_t>(args.wholeNumber("seed", 1, 0, kMaxExactSeed));
  std::vector<OrderIdentification> ids;
  std::vector<TwoFaultIdentification> pairs;
  for (int order : identifier.orders())
  {
    EquivalentLoad load = FaultForceIdentifier::defaultLoadFor(order);
    if (args.flag("moments") && order != 1)
      load = EquivalentLoad::ForceAndMoment;
    // The random search node by node, node k from seed + k: the workbench's search
    // (twin::monteCarloByNode), so both front ends give the same candidates for one seed.
    const OrderIdentification leastSquares = identifier.leastSquares(order, load);
    if (method != "montecarlo")
      ids.push_back(leastSquares);
    if (method != "ls")
      ids.push_back(twin::monteCarloByNode(identifier, leastSquares, mc));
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
    printJson(j);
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

/// diagnose-twin: the twin's one diagnosis (twin/TwinDiagnosis.h), the same as the workbench's
/// Faults > Diagnosis page.
int runDiagnoseTwin(const Args& args)
{
  const std::string logPath = args.positional(0, "LOG");
  const model::Rotor rotor = model::readModelFile(args.required("model"));
  twin::TwinDiagnosisOptions options;
  readOptions(args, twin::nxVectorOptionTable(), options.vectors);
  readOptions(args, twin::twinDiagnosisOptionTable(), options);
  const io::RigLog log = io::readRigLog(logPath);
  std::optional<io::RigLog> reference;
  if (auto ref = args.value("reference"))
    reference = io::readRigLog(*ref);
  twin::TwinDiagnosisInput input;
  input.log = &log;
  input.logName = logPath;
  input.rotor = &rotor;
  if (reference)
  {
    input.reference = &*reference;
    input.referenceName = *args.value("reference");
  }
  const twin::TwinDiagnosisResult r = twin::diagnoseAgainstTwin(input, options);
  if (args.flag("json"))
  {
    Json j;
    j["file"] = logPath;
    j["model"] = rotor.name;
    j["speed_rpm"] = r.speedRpm;
    j["speed_source"] = r.speedSource;
    j["thresholds"] = r.thresholds;
    j["amplitude_kind"] = "zero_to_peak";
    j["residual_kind"] = !r.monitorRan ? "none" : r.withPhase ? "complex" : "magnitude";
    j["orders"] = r.orders;
    j["phase_convention"] = "lag from the keyphasor pulse to the next positive peak, degrees; "
                            "difference = measured - twin in (-180, 180]";
    Json cj = Json::array();
    if (r.measured)
      for (const auto& pv : r.measured->probes)
      {
        if (!pv.measured)
          continue;
        Json c{ { "probe", pv.probe }, { "channel", pv.channel } };
        for (const auto& s : r.channels)
          if (s.channel == pv.channel)
          {
            c["zone"] = s.zone ? Json(signal::toString(*s.zone)) : Json(nullptr);
            c["rms_velocity_mm_per_s"] =
              s.rmsVelocityMmPerS ? Json(*s.rmsVelocityMmPerS) : Json(nullptr);
          }
        Json amplitude = Json::array(), phase = Json::array();
        for (const auto& z : pv.phasorM)
        {
          amplitude.push_back(std::abs(z));
          phase.push_back(phaseLagDeg(z));
        }
        c["amplitude_m"] = amplitude;
        if (r.withPhase)
          c["phase_deg"] = phase;
        cj.push_back(c);
      }
    j["channels"] = cj;
    Json rj = Json::array();
    for (const auto& e : r.residuals)
    {
      Json o{ { "probe", e.probe },
              { "order", e.order },
              { "measured_m", e.measuredM },
              { "twin_m", e.twinM },
              { "residual_m", e.residualM },
              { "threshold_m", e.thresholdM },
              { "amplitude_residual_m", e.amplitudeResidualM },
              { "amplitude_threshold_m", e.amplitudeThresholdM },
              { "amplitude_exceeded", e.amplitudeExceeded } };
      if (e.phaseValid)
      {
        o["measured_phase_deg"] = e.measuredPhaseDeg;
        o["twin_phase_deg"] = e.twinPhaseDeg;
        o["phase_difference_deg"] = e.phaseDifferenceDeg;
        o["phase_threshold_deg"] = e.phaseThresholdDeg;
      }
      else
        o["phase_difference_deg"] = nullptr;
      o["phase_exceeded"] = e.phaseExceeded;
      o["exceeded"] = e.exceeded;
      rj.push_back(o);
    }
    j["residuals"] = rj;
    Json fj = Json::array();
    for (const auto& [f, source] : r.findings)
    {
      Json e{ { "kind", f.kind },
              { "evidence", f.evidence },
              { "confidence", f.confidence },
              { "channel", f.channel },
              { "source", twin::toString(source) } };
      e["frequency_hz"] = f.frequencyHz ? Json(*f.frequencyHz) : Json(nullptr);
      fj.push_back(e);
    }
    j["findings"] = fj;
    j["notes"] = r.notes;
    printJson(j);
    return 0;
  }
  std::cout << logPath << " against the twin " << rotor.name << " at " << fmt("%.1f", r.speedRpm)
            << " rpm (" << r.speedSource
            << "; thresholds: " << (r.monitorRan ? r.thresholds : "no residual monitor") << ")\n";
  for (const auto& e : r.residuals)
  {
    std::cout << "  " << e.probe << " " << e.order << "x  measured "
              << fmt("%.2f", e.measuredM * 1e6) << " um  twin " << fmt("%.2f", e.twinM * 1e6)
              << " um  residual " << fmt("%.2f", e.residualM * 1e6) << " um";
    if (e.phaseValid)
      std::cout << "  phase " << fmt("%.1f", e.measuredPhaseDeg) << " vs "
                << fmt("%.1f", e.twinPhaseDeg) << " deg (" << fmt("%+.1f", e.phaseDifferenceDeg)
                << ")";
    std::cout << (e.exceeded ? "  EXCEEDS" : "") << "\n";
  }
  std::cout << (r.findings.empty() ? "findings: none\n" : "findings:\n");
  for (const auto& [f, source] : r.findings)
    std::cout << "  " << f.kind << "  confidence " << fmt("%.2f", f.confidence) << "  ["
              << f.channel << "] (" << twin::toString(source) << ") " << f.evidence << "\n";
  for (const auto& n : r.notes)
    std::cout << "note: " << n << "\n";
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
      line.value("targets", "FILE", "the measured targets (JSON: modes, vectors)");
      line.requiredValue("params", "P1,P2,...", "the model parameters updated (JSON pointers)");
      line.value("log", "LOG", "a rig log with a keyphasor: its 1x vectors are targets too");
      line.value("vector-probes",
                 "P1[:W],P2[:W],...",
                 "with --log: the probes whose measured 1x vectors are fitted, each with the "
                 "weight of its residual (default 1)");
      declareOption(line, twin::nxVectorOptionTable(), "keyphasor");
      declareOption(line, twin::nxVectorOptionTable(), "samples-per-rev");
      declareOptions(line, twin::modelUpdateOptionTable());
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
      line.value("seed", "S", "random search: node k draws from S + k; default 1");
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
      declareOptions(line, twin::nxVectorOptionTable());
      declareOptions(line, twin::twinDiagnosisOptionTable());
      line.value("reference", "LOG", "a healthy log: residuals relative to it");
      line.json();
    },
    &runDiagnoseTwin }
};

} // namespace

} // namespace rotortwin::cli
