/// `fit-runup MODEL TABLE`: fit the twin to a measured 1X run-up (sim/updating/RunUpFit.h) and
/// print every fitted value with its standard deviation and the figures it is judged by
/// (first critical and damping ratio, second peak, amplitude and phase rms); --out writes the
/// fitted model with all of it in its notes.
#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "CommandsVectors.h"

#include "core/Conventions.h"
#include "io/AtomicFile.h"
#include "io/VectorTable.h"
#include "model/MeasurementReference.h"
#include "model/ModelFile.h"
#include "sim/updating/RunUpFit.h"
#include "twin/AttachedMeasurements.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace rotortwin::cli
{

namespace
{
using nlohmann::ordered_json;
using sim::updating::RunUpComparison;
using sim::updating::RunUpFitResult;

/// `path` (relative to the current folder) as the written model names it: relative to the
/// folder of `modelPath` when it lies there or one folder up (a model and its data moved
/// together keep working), else absolute.
std::string relativeTo(const std::string& modelPath, const std::string& path)
{
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(fs::path(modelPath)).parent_path();
  const fs::path target = fs::absolute(fs::path(path)).lexically_normal();
  const fs::path rel = target.lexically_relative(folder);
  int up = 0;
  for (const auto& part : rel)
    if (part == "..")
      ++up;
  return rel.empty() || up > 1 ? target.string() : rel.string();
}

/// The fitted model's measurements: the nominal's (re-anchored at the written file) and the
/// run-up it was fitted to, with its fitted runout.
std::vector<model::MeasurementReference> fittedMeasurements(const std::string& nominalPath,
                                                            const std::string& outPath,
                                                            const std::string& tablePath,
                                                            const std::string& mappingName,
                                                            const RunUpFitResult& r,
                                                            const std::string& probe,
                                                            bool fittedRunout)
{
  std::vector<model::MeasurementReference> out;
  const std::string table = relativeTo(outPath, tablePath);
  for (auto m : model::readMeasurementReferences(nominalPath))
  {
    m.vectorsPath = relativeTo(outPath, twin::resolveBesideModel(nominalPath, m.vectorsPath));
    if (m.vectorsPath != table)
      out.push_back(std::move(m));
  }
  model::MeasurementReference m;
  m.name = "the 1X run-up this model was fitted to (probe " + probe + ")";
  m.vectorsPath = table;
  m.mapping = mappingName;
  if (fittedRunout)
    m.runout1x.push_back({ probe, std::abs(r.runoutM), phaseLagDeg(r.runoutM) });
  out.insert(out.begin(), std::move(m));
  return out;
}

std::string valueLine(const sim::updating::FittedValue& v)
{
  return v.name + " = " + fmt("%.6g", v.value) + (v.unit.empty() ? "" : " " + v.unit) + " (std " +
         fmt("%.3g", v.standardDeviation) + (v.unit.empty() ? "" : " " + v.unit) +
         (v.initial != 0.0 ? ", start " + fmt("%.6g", v.initial) : std::string()) + ")" +
         (v.atBound ? " at its bound" : "");
}
} // namespace

namespace
{
int runFitRunUp(const Args& args)
{
  const std::string modelPath = args.positional(0, "MODEL");
  const std::string tablePath = args.positional(1, "TABLE");
  model::Rotor rotor = model::readModelFile(modelPath);
  const io::VectorTable table = io::readVectorTable(tablePath, vectorMappingOption(args));
  sim::updating::RunUpFitSettings s;
  s.probe = args.value("probe").value_or("X1");
  const double from = args.number("from-rpm", 0.0), to = args.number("to-rpm", 1e9);
  std::vector<sim::updating::RunUpSample> samples;
  for (const auto& v : table.select(s.probe, 1))
    if (v.speedRpm >= from && v.speedRpm <= to)
      samples.push_back({ v.speedRpm, v.phasorM });
  if (samples.empty())
    throw UsageError("no 1X vectors of probe '" + s.probe + "' between the given speeds in " +
                     tablePath);
  s.diskPositionToleranceM = args.number("disk-tolerance-m", 0.0);
  s.channelAngleDeg = args.number("channel-angle-deg", std::nan(""));
  s.fitChannelAngle = args.flag("fit-channel-angle");
  s.fitRunout = !args.flag("no-runout");
  s.fitModalDamping = !args.flag("no-modal-damping");
  s.transient = args.flag("transient");
  s.maxIterations = static_cast<int>(args.wholeNumber("iterations", 40, 1, 10000));
  const double range = args.number("range-factor", 10.0);
  if (!(range > 1.0))
    throw UsageError("--range-factor: must be greater than 1 (each parameter within start/F .. "
                     "start*F)");
  s.logBound = std::log(range);
  if (auto p = args.value("paths"))
    s.paths = splitList(*p);
  const auto t0 = std::chrono::steady_clock::now();
  const sim::updating::RunUpFit fit(rotor, samples, s);
  const RunUpFitResult r = fit.run();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RunUpComparison c = sim::updating::compareRunUp(r, samples, s.probe);
  if (auto out = args.value("out"))
  {
    model::Rotor fitted = r.fitted;
    fitted.name = args.value("name").value_or(rotor.name + " (fitted to a run-up)");
    // A swept fit is judged, and its figures noted, through the run-up at the measured rate.
    const RunUpComparison judged =
      s.transient ? sim::updating::compareRunUpTransient(r, samples, s.probe) : c;
    if (s.transient)
      fitted.notes.push_back(
        "Fitted through the run-up at its measured rate (rotortwin-cli fit-runup --transient): the "
        "model's 1X is the per-revolution 1X of its transient response to the measured speed "
        "profile; the figures below are of that swept response. The model's own steady-state "
        "resonance lies lower (the passage's ringing shifts the swept peak up).");
    for (const auto& n :
         sim::updating::runUpFitNotes(r, judged, tablePath, s.probe, s.fitChannelAngle))
      fitted.notes.push_back(n);
    // The mapping as the written model names it: a shipped one by name, a file by its path.
    std::string mappingRef = table.mappingName;
    if (const auto m = args.value("mapping"))
    {
      const auto shipped = io::shippedVectorMappingNames();
      if (std::find(shipped.begin(), shipped.end(), *m) == shipped.end())
        mappingRef = relativeTo(*out, *m);
    }
    model::writeModelFile(
      fitted,
      *out,
      fittedMeasurements(modelPath, *out, tablePath, mappingRef, r, s.probe, s.fitRunout));
  }
  if (args.flag("json"))
  {
    ordered_json j;
    j["model"] = modelPath;
    j["table"] = tablePath;
    j["probe"] = s.probe;
    j["samples"] = samples.size();
    j["iterations"] = r.iterations;
    j["evaluations"] = r.evaluations;
    j["converged"] = r.converged;
    j["seconds"] = seconds;
    j["cost_before"] = r.costBefore;
    j["cost_after"] = r.costAfter;
    auto vj = ordered_json::array();
    for (const auto& v : r.values)
      vj.push_back({ { "name", v.name },
                     { "unit", v.unit },
                     { "initial", v.initial },
                     { "value", v.value },
                     { "at_bound", v.atBound },
                     { "std",
                       std::isfinite(v.standardDeviation) ? ordered_json(v.standardDeviation)
                                                          : ordered_json(nullptr) } });
    j["values"] = vj;
    auto fig = [](const sim::updating::ResonanceFigures& f)
    {
      return ordered_json{ { "peak_rpm", f.peakRpm },
                           { "peak_amplitude_m", f.peakAmplitude },
                           { "lower_half_power_rpm", f.lowerHalfPowerRpm },
                           { "upper_half_power_rpm", f.upperHalfPowerRpm },
                           { "damping_ratio", f.dampingRatio } };
    };
    j["measured_first"] = fig(c.measuredFirst);
    j["model_first"] = fig(c.modelFirst);
    j["model_first_unsmoothed"] = fig(c.modelFirstRaw);
    j["measured_second"] = fig(c.measuredSecond);
    j["model_second"] = fig(c.modelSecond);
    j["amplitude_rms_relative"] = c.amplitudeRmsRelative;
    j["phase_rms_deg"] = c.phaseRmsDeg;
    j["amplitude_rms_relative_smoothed"] = c.amplitudeRmsRelativeSmoothed;
    j["phase_rms_deg_smoothed"] = c.phaseRmsDegSmoothed;
    printJson(j, JsonLayout::Compact);
    return 0;
  }
  std::cout << "fit of " << modelPath << " to " << tablePath << " (" << s.probe << ", "
            << samples.size() << " vectors, " << fmt("%.0f", samples.front().speedRpm) << ".."
            << fmt("%.0f", samples.back().speedRpm) << " rpm): " << r.iterations << " iterations, "
            << r.evaluations << " model evaluations, " << fmt("%.2f", seconds) << " s, cost "
            << fmt("%.4g", r.costBefore) << " -> " << fmt("%.4g", r.costAfter)
            << (r.converged ? "" : " (not converged)") << "\n";
  for (const auto& v : r.values)
    std::cout << "  " << valueLine(v) << "\n";
  std::cout << "  first critical " << fmt("%.1f", c.modelFirst.peakRpm) << " rpm (measured "
            << fmt("%.1f", c.measuredFirst.peakRpm) << "), damping ratio "
            << fmt("%.4f", c.modelFirst.dampingRatio) << " (measured "
            << fmt("%.4f", c.measuredFirst.dampingRatio) << "); unsmoothed model peak "
            << fmt("%.1f", c.modelFirstRaw.peakRpm) << " rpm, zeta "
            << fmt("%.4f", c.modelFirstRaw.dampingRatio) << "\n"
            << "  second peak " << fmt("%.1f", c.modelSecond.peakRpm) << " rpm (measured "
            << fmt("%.1f", c.measuredSecond.peakRpm) << ")\n"
            << "  amplitude rms " << fmt("%.1f", 100 * c.amplitudeRmsRelative) << " %, phase rms "
            << fmt("%.1f", c.phaseRmsDeg) << " deg (against the 15-point moving average: "
            << fmt("%.1f", 100 * c.amplitudeRmsRelativeSmoothed) << " %, "
            << fmt("%.1f", c.phaseRmsDegSmoothed) << " deg)\n";
  if (const auto file = args.value("table-out"))
  {
    // Per revolution: measured, steady-state model and the model through the run-up.
    std::vector<double> speeds;
    for (const auto& v : samples)
      speeds.push_back(v.speedRpm);
    const auto steady = sim::updating::RunUpFit::predict(r, s.probe, speeds);
    const auto swept = sim::updating::RunUpFit::predictTransient(r, s.probe, speeds);
    std::ostringstream o;
    o << "speed_rpm,measured_um,measured_lag_deg,steady_um,steady_lag_deg,transient_um,"
         "transient_lag_deg\n";
    for (std::size_t k = 0; k < speeds.size(); ++k)
      o << fmt("%.2f", speeds[k]) << ',' << fmt("%.4f", 1e6 * std::abs(samples[k].phasorM)) << ','
        << fmt("%.2f", phaseLagDeg(samples[k].phasorM)) << ','
        << fmt("%.4f", 1e6 * std::abs(steady[k])) << ',' << fmt("%.2f", phaseLagDeg(steady[k]))
        << ',' << fmt("%.4f", 1e6 * std::abs(swept[k])) << ',' << fmt("%.2f", phaseLagDeg(swept[k]))
        << '\n';
    io::writeFileAtomically(*file, o.str());
  }
  if (args.flag("transient"))
  {
    const RunUpComparison t = sim::updating::compareRunUpTransient(r, samples, s.probe);
    std::cout << "  through the run-up at its measured rate (per-revolution 1X of the transient "
                 "response):\n"
              << "    first critical " << fmt("%.1f", t.modelFirst.peakRpm)
              << " rpm, damping ratio " << fmt("%.4f", t.modelFirst.dampingRatio) << "; raw peak "
              << fmt("%.1f", t.modelFirstRaw.peakRpm) << " rpm\n"
              << "    second peak " << fmt("%.1f", t.modelSecond.peakRpm) << " rpm (measured "
              << fmt("%.1f", t.measuredSecond.peakRpm) << ")\n"
              << "    amplitude rms " << fmt("%.1f", 100 * t.amplitudeRmsRelative)
              << " %, phase rms " << fmt("%.1f", t.phaseRmsDeg)
              << " deg (against the 15-point moving average: "
              << fmt("%.1f", 100 * t.amplitudeRmsRelativeSmoothed) << " %, "
              << fmt("%.1f", t.phaseRmsDegSmoothed) << " deg)\n";
  }
  return 0;
}

const CommandRegistrar kFitRunUp{
  { "fit-runup",
    "fit the twin to a measured 1X run-up (bearing stiffness, damping, disk positions, residual "
    "unbalance, runout) and judge it by its critical speeds and the 1X error",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model to fit (*.rotor.json)");
      line.positional("TABLE", "the measured 1X vectors of the run-up (a vector table)");
      line.value("probe", "X1", "the probe whose 1X is fitted; default X1");
      line.value(
        "mapping", "NAME|FILE", "column mapping of the table; default recognised from its header");
      line.value("from-rpm", "R", "lowest speed of the table used [rpm]; default all");
      line.value("to-rpm", "R", "highest speed of the table used [rpm]; default all");
      line.value("paths", "P1,P2", "the model parameters fitted; default the bearing stiffness");
      line.value(
        "disk-tolerance-m", "D", "let each disk move by up to D metres along the shaft; default 0");
      line.value("channel-angle-deg", "A", "the probe's angle [deg]; default the model's");
      line.flag("fit-channel-angle", "fit the probe's angle too");
      line.flag("no-runout", "fit no slow-roll runout vector");
      line.flag("no-modal-damping", "keep the model's modal damping ratio");
      line.flag("transient",
                "fit the 1X through the run-up at its measured rate (the per-revolution 1X of "
                "the transient response, ringing past the critical) instead of the steady "
                "state, and judge it both ways");
      line.value("iterations", "N", "Levenberg-Marquardt iterations at most; default 40");
      line.value("range-factor",
                 "F",
                 "each fitted stiffness, damping and the modal damping ratio within start/F .. "
                 "start*F; default 10");
      line.value("out", "FITTED.rotor.json", "write the fitted model");
      line.value("name", "N", "name of the fitted model; default the model's with a note");
      line.value("table-out",
                 "FILE.csv",
                 "write per revolution the measured 1X, the fitted model's steady-state 1X and its "
                 "1X through the run-up at the measured rate (um, Bently lag)");
      line.json();
    },
    &runFitRunUp }
};
} // namespace

} // namespace rotortwin::cli
