/// Forced-response commands:
///   unbalance MODEL --speeds-rpm A:B:N [--operating-rpm S] [--json] [--no-refine] [--full]
///            [--modes N]
///   simulate MODEL --speed-rpm S --duration SEC --rate HZ --out FILE.csv [--modes N] [--full]
///            [--method state-space|newmark] [--speed-control [--start-rpm R] [--bandwidth-hz B]
///            [--torque-limit-nm T]] [--json]
///            [--force-file F --force-channel NAME [--force-angle DEG] | --force-channel-x NX
///             --force-channel-y NY] (--force-position Z | --force-node K) [--force-scale S]
///            [--no-unbalance] [--gravity]
///            [--crack-position Z --crack-depth A_OVER_D [--crack-angle DEG]
///             [--crack-model hinge|cos] [--substeps N]]
/// A force file is any rig log src/io reads (CSV, WAV, .mat, .lvm, UFF 58); its channel(s) in
/// N (kN, mN; or any unit with --force-scale N per unit) give a force at a node from the file's
/// first sample on (run time 0), linearly interpolated onto the integration steps
/// (sim/faults/TimeSeriesForce.h). A positive force acts along +x, +y, or along DEG from +x
/// towards +y. A breathing crack (sim/faults/BreathingCrack.h) at Z of depth a/D, its mouth
/// at DEG from +x at t = 0, is integrated by Newmark on the full system from the healthy steady
/// state; the CSV then has the crack's open fraction as its last column. The model file has no
/// fault section, so these faults are CLI options.
/// The --json answer of unbalance, and of simulate --speed-control, is a run document
/// (twin/RunDocument.h, docs/run-format.md: analysis "unbalance" or "speed-control") with the
/// command's own fields beside it; the workbench opens it as a run (Simulation panel, Open
/// run). The runs are the twin use cases' (twin/ModelRuns.h), as the workbench's jobs make them.
/// Amplitudes are zero-to-peak in metres, phases are lags in degrees 0..360 from the keyphasor
/// (shaft angle zero at t = 0) to the next positive peak of the 1x signal (sim/HarmonicLoad.h).
#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "MemoryBudget.h"
#include "ModelWarnings.h"
#include "core/Conventions.h"
#include "io/AtomicFile.h"

#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/RotorAssembler.h"
#include "sim/SpeedControlledRun.h"
#include "sim/TimeResponse.h"
#include "sim/UnbalanceResponse.h"
#include "sim/faults/BreathingCrack.h"
#include "sim/faults/TimeSeriesForce.h"
#include "twin/ModelRuns.h"
#include "twin/RunDocument.h"

#include "io/RigLogReader.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace rotortwin::cli
{

namespace
{
constexpr double kRpm = radPerSFromRpm(1.0);

using cli::fmt; // the number form (CommandOutput.h) beside the text form below
std::string fmt(const char* format, const std::string& text)
{
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, format, text.c_str());
  return buffer;
}

int modeOption(const Args& args)
{
  if (args.flag("full"))
  {
    if (args.value("modes"))
      throw UsageError("--full and --modes exclude each other");
    return 0;
  }
  if (!args.value("modes"))
    return -1;
  const double m = args.number("modes", -1);
  if (m < 1 || m != std::floor(m) || m > 100000)
    throw UsageError("--modes must be a whole number >= 1");
  return static_cast<int>(m);
}

void requireProbesAndUnbalances(const model::Rotor& rotor, const std::string& path)
{
  if (rotor.probes.empty())
    throw std::runtime_error(path + ": the model has no probes (/probes is empty)");
  if (rotor.unbalances.empty())
    throw std::runtime_error(path + ": the model has no unbalance (/unbalances is empty)");
}

int runUnbalance(const Args& args)
{
  const std::string path = args.positional(0, "MODEL");
  if (args.positionals().size() > 1)
    throw UsageError("unexpected argument '" + args.positionals()[1] + "'");
  const auto speeds = parseRange(args.required("speeds-rpm"), "--speeds-rpm");
  for (double s : speeds)
    if (s < 0)
      throw UsageError("--speeds-rpm: speeds must be >= 0");
  const int modes = modeOption(args);
  const bool json = args.flag("json");

  twin::UnbalanceSweepOptions sweepOptions;
  sweepOptions.speedsRpm = speeds;
  sweepOptions.refine = !args.flag("no-refine");
  sweepOptions.modeCount = modes;
  if (args.value("operating-rpm"))
  {
    sweepOptions.operatingSpeedRpm = parseNumber(*args.value("operating-rpm"), "--operating-rpm");
    if (!(sweepOptions.operatingSpeedRpm >= 0) || !std::isfinite(sweepOptions.operatingSpeedRpm))
      throw UsageError("--operating-rpm must be a finite speed >= 0");
  }

  const model::Rotor rotor = model::readModelFile(path);
  requireProbesAndUnbalances(rotor, path);
  const auto warnings = sim::conditioningWarnings(sim::RotorAssembler(rotor));
  printModelWarnings("unbalance", warnings);
  const auto start = std::chrono::steady_clock::now();
  twin::UnbalanceSweepResult result = twin::sweepUnbalance(rotor, sweepOptions);
  result.run.computeMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const auto& sweeps = result.sweeps;
  const auto& names = result.probeNames;
  const bool refine = sweepOptions.refine;
  const std::size_t systemDofs = result.systemDofs;
  const std::size_t basisSize = result.basisSize;

  if (json)
  {
    // The run document (twin/RunDocument.h: the 1x run the workbench opens) with the CLI's
    // own fields beside it: every order's rows, their added points, peaks and truncation
    // estimate, and the probe names (the document's "probes" are the 1x responses).
    nlohmann::ordered_json out = twin::writeRunDocument(result.run);
    out["command"] = "unbalance";
    out["model"] = path;
    out["amplitude"] = "zero-to-peak [m]";
    out["phase"] = "lag [deg] from the keyphasor to the next positive peak, 0..360";
    out["refined"] = refine;
    out["system_dofs"] = systemDofs;
    out["basis_size"] = basisSize;
    out["probe_names"] = names;
    out["warnings"] = modelWarningsJson(warnings);
    auto orders = nlohmann::ordered_json::array();
    for (const auto& sw : sweeps)
    {
      nlohmann::ordered_json o;
      o["order"] = sw.order;
      auto rows = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < sw.speedsRpm.size(); ++i)
      {
        nlohmann::ordered_json row;
        row["speed_rpm"] = sw.speedsRpm[i];
        row["added"] = static_cast<bool>(sw.added[i]);
        auto probes = nlohmann::ordered_json::array();
        for (std::size_t j = 0; j < names.size(); ++j)
          probes.push_back(
            { { "name", names[j] },
              { "amplitude_m",
                sw.amplitudeM(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) },
              { "phase_deg",
                sw.phaseDeg(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) } });
        row["probes"] = probes;
        rows.push_back(row);
      }
      o["speeds"] = rows;
      auto peaks = nlohmann::ordered_json::array();
      for (const auto& p : sw.peaks)
        peaks.push_back({ { "probe", names[p.probe] },
                          { "speed_rpm", p.speedRpm },
                          { "amplitude_m", p.amplitudeM },
                          { "phase_deg", p.phaseDeg } });
      o["peaks"] = peaks;
      if (basisSize)
        o["truncation_error_estimate"] = { { "relative", sw.truncationError },
                                           { "at_speed_rpm", sw.truncationErrorSpeedRpm } };
      orders.push_back(o);
    }
    out["orders"] = orders;
    printJson(out);
    return 0;
  }

  std::cout << path << ": unbalance response (" << systemDofs << " DOF"
            << (basisSize ? ", reduced basis of " + std::to_string(basisSize)
                          : std::string(", full system"))
            << (refine ? ", adaptive grid" : "") << ")\n"
            << "amplitude zero-to-peak [m], phase lag [deg]; * = point added by refinement\n";
  for (const auto& sw : sweeps)
  {
    std::cout << "\norder " << sw.order << "x\n" << fmt("%12s", "speed_rpm");
    for (const auto& n : names)
      std::cout << fmt("%14s", n + " amp") << fmt("%10s", n + " ph");
    std::cout << "\n";
    for (std::size_t i = 0; i < sw.speedsRpm.size(); ++i)
    {
      std::cout << fmt("%11.2f", sw.speedsRpm[i]) << (sw.added[i] ? "*" : " ");
      for (std::size_t j = 0; j < names.size(); ++j)
        std::cout << fmt("%14.4e",
                         sw.amplitudeM(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)))
                  << fmt("%10.1f",
                         sw.phaseDeg(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
      std::cout << "\n";
    }
    std::cout << "peaks:\n";
    if (sw.peaks.empty())
      std::cout << "  none inside the range\n";
    for (const auto& p : sw.peaks)
      std::cout << "  " << names[p.probe] << " at " << fmt("%.2f", p.speedRpm)
                << " rpm: " << fmt("%.4e", p.amplitudeM) << " m, " << fmt("%.1f", p.phaseDeg)
                << " deg\n";
    if (basisSize)
      std::cout << "estimated truncation error (reduced basis, residual-corrected): "
                << fmt("%.1e", sw.truncationError) << " (largest, at "
                << fmt("%.2f", sw.truncationErrorSpeedRpm)
                << " rpm; --full solves the whole model)\n";
  }
  return 0;
}

/// The 1x phasor of a signal over the last whole revolutions of its second half (shaft angle
/// Omega t, zero at t = 0): R = (2/N) sum r_k e^{-i Omega t_k}.
std::optional<std::complex<double>> oneTimes(const Eigen::VectorXd& t,
                                             const Eigen::VectorXd& r,
                                             double omega,
                                             double rate)
{
  if (!(omega > 0))
    return std::nullopt;
  const double half = 0.5 * t[t.size() - 1];
  const double revs = std::floor(half * omega / (2 * std::numbers::pi));
  if (revs < 1)
    return std::nullopt;
  const auto count =
    static_cast<Eigen::Index>(std::llround(revs * 2 * std::numbers::pi / omega * rate));
  if (count < 4 || count > t.size())
    return std::nullopt;
  std::complex<double> sum = 0;
  for (Eigen::Index k = t.size() - count; k < t.size(); ++k)
    sum += r[k] * std::polar(1.0, -omega * t[k]);
  return 2.0 * sum / static_cast<double>(count);
}

/// Newtons per unit of a force channel; throws naming file and channel for other units.
double newtonsPerUnit(const io::Channel& ch, const std::string& file, const Args& args)
{
  if (args.value("force-scale"))
  {
    const double s = parseNumber(*args.value("force-scale"), "--force-scale");
    if (!(s != 0.0) || !std::isfinite(s))
      throw UsageError("--force-scale must be finite and non-zero");
    return s;
  }
  if (ch.unit == "N")
    return 1.0;
  if (ch.unit == "kN")
    return 1e3;
  if (ch.unit == "mN")
    return 1e-3;
  throw std::runtime_error(file + ": channel '" + ch.name + "' has unit '" + ch.unit +
                           "'; a force channel needs N, kN or mN (or give --force-scale, N per "
                           "channel unit)");
}

/// The force series of the --force-* options, read through src/io. Errors name the file and
/// the channel.
sim::faults::TimeSeriesForce forceFromFile(const Args& args, const sim::RotorAssembler& assembler)
{
  const std::string file = args.required("force-file");
  const bool pair = args.value("force-channel-x") || args.value("force-channel-y");
  if (pair && args.value("force-channel"))
    throw UsageError("--force-channel and --force-channel-x/-y exclude each other");
  if (pair && !(args.value("force-channel-x") && args.value("force-channel-y")))
    throw UsageError("--force-channel-x and --force-channel-y go together");
  if (!pair && !args.value("force-channel"))
    throw UsageError("--force-file needs --force-channel NAME (or --force-channel-x/-y)");
  if (pair && args.value("force-angle"))
    throw UsageError("--force-angle goes with --force-channel, not with -x/-y channels");
  if (args.value("force-position") && args.value("force-node"))
    throw UsageError("--force-position and --force-node exclude each other");
  double positionM = 0.0;
  if (args.value("force-node"))
  {
    const double k = parseNumber(*args.value("force-node"), "--force-node");
    const auto& z = assembler.mesh().nodePositionsM;
    if (k < 0 || k != std::floor(k) || k >= static_cast<double>(z.size()))
      throw UsageError("--force-node must be a node index 0.." + std::to_string(z.size() - 1));
    positionM = z[static_cast<std::size_t>(k)];
  }
  else if (args.value("force-position"))
    positionM = parseNumber(*args.value("force-position"), "--force-position");
  else
    throw UsageError("--force-file needs --force-position Z [m] or --force-node K");
  const std::vector<std::string> names =
    pair
      ? std::vector<std::string>{ *args.value("force-channel-x"), *args.value("force-channel-y") }
      : std::vector<std::string>{ *args.value("force-channel") };
  std::string label = names.size() == 1 ? "channel '" + names[0] + "'"
                                        : "channels '" + names[0] + "', '" + names[1] + "'";
  io::RigLog log;
  try
  {
    log = io::readRigLog(file);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(std::string(e.what()) + " (--force-file, " + label + ")");
  }
  std::vector<std::vector<double>> values;
  std::vector<double> times;
  for (const auto& name : names)
  {
    const io::Channel* ch = log.find(name);
    if (ch == nullptr)
    {
      std::string have;
      for (const auto& c : log.channels)
        have += (have.empty() ? "" : ", ") + c.name;
      throw std::runtime_error(file + ": no channel '" + name + "' (the file has: " + have + ")");
    }
    if (!(ch->sampleRateHz > 0.0))
      throw std::runtime_error(file + ": channel '" + name + "' has no sample rate");
    const double scale = newtonsPerUnit(*ch, file, args);
    std::vector<double> v(ch->samples.size());
    for (std::size_t k = 0; k < v.size(); ++k)
      v[k] = ch->samples[k] * scale;
    std::vector<double> t = sim::faults::TimeSeriesForce::uniformTimes(v.size(), ch->sampleRateHz);
    if (!times.empty() && (t.size() != times.size() || t.back() != times.back()))
      throw std::runtime_error(file + ": channels '" + names[0] + "' and '" + name +
                               "' differ in length or rate");
    times = std::move(t);
    values.push_back(std::move(v));
  }
  const std::string source = file + ", " + label;
  if (values.size() == 2)
    return sim::faults::TimeSeriesForce(source, positionM, times, values[0], values[1]);
  return sim::faults::TimeSeriesForce::alongAngle(
    source, positionM, times, values[0], args.number("force-angle", 0.0));
}

int runSimulate(const Args& args)
{
  const std::string path = args.positional(0, "MODEL");
  if (args.positionals().size() > 1)
    throw UsageError("unexpected argument '" + args.positionals()[1] + "'");
  const double speedRpm = parseNumber(args.required("speed-rpm"), "--speed-rpm");
  const double duration = parseNumber(args.required("duration"), "--duration");
  const double rate = parseNumber(args.required("rate"), "--rate");
  const std::string outPath = args.required("out");
  if (speedRpm < 0)
    throw UsageError("--speed-rpm must be >= 0");
  if (!(duration > 0))
    throw UsageError("--duration must be > 0");
  if (!(rate > 0))
    throw UsageError("--rate must be > 0");
  if (duration * rate > 5e7)
    throw UsageError("--duration x --rate gives more than 5e7 samples");
  if (outPath.empty())
    throw UsageError("--out needs a file name");
  {
    // The run is written as CSV; any other extension would be a CSV file under a wrong name
    // (simulate --out x.wav once wrote CSV text into x.wav).
    std::string ext = std::filesystem::path(outPath).extension().string();
    std::transform(
      ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".csv")
      throw UsageError("--out " + outPath +
                       ": simulate writes CSV; give a file name ending in .csv");
  }
  const int modes = modeOption(args);
  const std::string method = args.value("method").value_or("state-space");
  if (method != "state-space" && method != "newmark")
    throw UsageError("--method must be state-space or newmark");
  const bool control = args.flag("speed-control");
  if (!control &&
      (args.value("start-rpm") || args.value("bandwidth-hz") || args.value("torque-limit-nm")))
    throw UsageError("--start-rpm, --bandwidth-hz and --torque-limit-nm need --speed-control");
  if (control && method != "newmark" && args.value("method"))
    throw UsageError("--speed-control integrates with Newmark; drop --method");
  const bool forced = args.value("force-file").has_value();
  for (const char* o : { "force-channel",
                         "force-channel-x",
                         "force-channel-y",
                         "force-angle",
                         "force-position",
                         "force-node",
                         "force-scale" })
    if (!forced && args.value(o))
      throw UsageError(std::string("--") + o + " needs --force-file");
  if (control && (forced || args.flag("gravity") || args.flag("no-unbalance")))
    throw UsageError("--speed-control does not take --force-file, --gravity or --no-unbalance");
  const bool cracked = args.value("crack-position") || args.value("crack-depth");
  if (cracked && !(args.value("crack-position") && args.value("crack-depth")))
    throw UsageError("--crack-position and --crack-depth go together");
  for (const char* o : { "crack-angle", "crack-model", "substeps" })
    if (!cracked && args.value(o))
      throw UsageError(std::string("--") + o + " needs --crack-position and --crack-depth");
  if (cracked && (forced || control || args.value("modes") || args.flag("full") ||
                  (args.value("method") && method != "newmark")))
    throw UsageError("a crack run integrates the full system by Newmark: it takes no "
                     "--force-file, --speed-control, --modes, --full or --method state-space");
  const bool json = args.flag("json");
  if (rate < 4.0 * speedRpm / 60.0)
    std::cerr << "rotortwin-cli simulate: warning: --rate " << rate
              << " Hz is below 4 samples per revolution; the 1x signal is under-resolved\n";

  const model::Rotor rotor = model::readModelFile(path);
  if (rotor.probes.empty())
    throw std::runtime_error(path + ": the model has no probes (/probes is empty)");
  {
    // Per sample and value (the time, each probe, one extra column): the trace (8 bytes), the
    // integrator's own copy (8), the run's copy (8), the CSV text built in memory (16) and the
    // string it is copied to for writing (16). 5e7 samples of 4 probes: 14 GB (12.8 GB
    // measured before the run's copy, issue 13). With --json the run document as well: its
    // JSON tree (16 bytes a value) and its text (up to 24).
    const double values = static_cast<double>(rotor.probes.size()) + 2.0;
    const double bytes =
      duration * rate * values * (8.0 + 8.0 + 8.0 + 16.0 + 16.0 + (json ? 40.0 : 0.0));
    if (const std::string problem = memoryProblem(bytes); !problem.empty())
      throw UsageError("--duration " + args.required("duration") + " x --rate " +
                       args.required("rate") + " gives " + fmt("%.3g", duration * rate) +
                       " samples of " + std::to_string(rotor.probes.size()) + " probes, which " +
                       problem);
  }

  std::vector<std::string> names;
  sim::TimeSignals traces;
  const auto start = std::chrono::steady_clock::now();
  /// The run document of a speed-controlled run (--json): what the workbench opens as a run.
  std::optional<twin::SpeedControlRun> speedControlRun;
  nlohmann::ordered_json summary;
  summary["command"] = "simulate";
  summary["model"] = path;
  summary["out"] = outPath;
  summary["speed_rpm"] = speedRpm;
  summary["duration_s"] = duration;
  summary["rate_hz"] = rate;
  std::ostringstream csv;
  csv.imbue(std::locale::classic());
  Eigen::MatrixXd extra;
  std::vector<std::string> extraHeader;
  /// The run of a constant-speed time response (twin::runTimeResponse): what the workbench's
  /// "Time response" job gives for the same settings.
  std::optional<twin::TimeResponseRun> timeResponseRun;
  if (!control)
  {
    twin::TimeResponseOptions o;
    o.speedRpm = speedRpm;
    o.durationS = duration;
    o.sampleRateHz = rate;
    o.modeCount = modes;
    o.method =
      method == "newmark" ? sim::TimeIntegration::Newmark : sim::TimeIntegration::StateSpace;
    o.includeUnbalance = !args.flag("no-unbalance");
    o.gravity = args.flag("gravity");
    // Orbits, spectra and maps are only printed with --json.
    o.withSignals = json;
    std::optional<sim::RotorAssembler> assembler;
    if (forced)
    {
      assembler.emplace(rotor);
      o.forces.push_back(forceFromFile(args, *assembler));
    }
    if (cracked)
    {
      sim::faults::BreathingCrackParameters c;
      c.positionM = parseNumber(args.required("crack-position"), "--crack-position");
      c.depthRatio = parseNumber(args.required("crack-depth"), "--crack-depth");
      c.angleDeg = args.number("crack-angle", 0.0);
      const std::string model = args.value("crack-model").value_or("hinge");
      if (model != "hinge" && model != "cos")
        throw UsageError("--crack-model must be hinge or cos");
      c.breathing = model == "cos" ? sim::faults::CrackBreathing::CosFunction
                                   : sim::faults::CrackBreathing::Hinge;
      if (!(c.depthRatio >= 0.0 && c.depthRatio < 1.0))
        throw UsageError("--crack-depth is a/D, 0 <= a/D < 1");
      o.crack = c;
      o.crackSubsteps = static_cast<int>(args.wholeNumber("substeps", 2.0, 1, 1000));
    }
    twin::TimeResponseResult result = twin::runTimeResponse(rotor, o);
    result.run.computeMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const twin::TimeResponseRun& run = result.run;
    for (const twin::RunTrace& p : run.probes)
      names.push_back(p.name);
    traces = std::move(result.traces);
    summary["method"] = run.method;
    if (!cracked)
    {
      summary["system_dofs"] = run.systemDofs;
      summary["basis_size"] = run.basisSize;
    }
    if (cracked || forced || args.flag("gravity") || args.flag("no-unbalance"))
    {
      summary["unbalance"] = run.unbalance;
      summary["gravity"] = run.gravity;
    }
    else if (run.truncationErrorEstimate)
      summary["truncation_error_estimate"] = *run.truncationErrorEstimate;
    if (forced)
      summary["force"] = { { "source", o.forces.front().source() },
                           { "position_m", o.forces.front().positionM() },
                           { "covered_s", o.forces.front().coveredS() } };
    if (run.crack)
    {
      const twin::RunCrack& c = *run.crack;
      extra = Eigen::Map<const Eigen::VectorXd>(
        run.crackOpenFraction.data(), static_cast<Eigen::Index>(run.crackOpenFraction.size()));
      extraHeader = { "crack open fraction" };
      summary["crack"] = { { "position_m", c.positionM },
                           { "depth_ratio", c.depthRatio },
                           { "angle_deg", c.angleDeg },
                           { "model", c.model },
                           { "stiffness_loss_xi", c.stiffnessLossXi },
                           { "stiffness_loss_eta", c.stiffnessLossEta },
                           { "element_start_m", c.elementStartM },
                           { "element_length_m", c.elementLengthM },
                           { "mean_open_fraction", extra.mean() },
                           { "healthy_static_m", result.staticHealthyM } };
    }
    if (!forced && !cracked && !args.flag("gravity") && !args.flag("no-unbalance") &&
        rotor.unbalances.empty())
      std::cerr << "rotortwin-cli simulate: warning: the model has no unbalance; the rotor "
                   "stays at rest\n";
    if (json)
      timeResponseRun = std::move(result.run);
  }
  else
  {
    const auto system = sim::SpeedControlledSystem::fromRotor(rotor);
    sim::SpeedControlledRunOptions o;
    const double ref = speedRpm * kRpm;
    o.referenceRadPerS = [ref](double) { return ref; };
    o.initialSpeedRadPerS = args.number("start-rpm", speedRpm) * kRpm;
    if (o.initialSpeedRadPerS < 0)
      throw UsageError("--start-rpm must be >= 0");
    o.durationS = duration;
    o.sampleRateHz = rate;
    o.modeCount = modes;
    o.bandwidthHz = args.number("bandwidth-hz", 2.0);
    o.torqueLimitNm = args.number("torque-limit-nm", 0.0);
    if (!(o.bandwidthHz > 0))
      throw UsageError("--bandwidth-hz must be > 0");
    if (o.torqueLimitNm < 0)
      throw UsageError("--torque-limit-nm must be > 0");
    auto run = sim::runSpeedControlled(system, o);
    if (json && run.probes.values.allFinite())
    {
      speedControlRun = twin::speedControlRunOf(rotor, system, run, rate, duration);
      speedControlRun->computeMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    names = system.probeNames;
    traces = std::move(run.probes);
    extra.resize(traces.timeS.size(), 3);
    extra.col(0) = run.shaftSpeedRadPerS / kRpm;
    extra.col(1) = run.motorSpeedRadPerS / kRpm;
    extra.col(2) = run.motorTorqueNm;
    extraHeader = { "shaft speed [rpm]", "motor speed [rpm]", "motor torque [N m]" };
    summary["method"] = "newmark";
    summary["speed_control"] = { { "kp_nms_per_rad", run.controller.kp },
                                 { "ki_nm_per_rad", run.controller.ki },
                                 { "bandwidth_hz", run.controller.bandwidthHz },
                                 { "damping_ratio", run.controller.dampingRatio },
                                 { "torque_limit_nm", run.controller.torqueLimitNm },
                                 { "drive_inertia_kg_m2", system.driveInertiaKgM2() },
                                 { "start_rpm", o.initialSpeedRadPerS / kRpm },
                                 { "final_speed_rpm", extra(extra.rows() - 1, 0) },
                                 { "max_abs_torque_nm", extra.col(2).cwiseAbs().maxCoeff() } };
    summary["basis_size"] = run.lateralBasisSize;
  }

  if (!traces.values.allFinite())
    throw std::runtime_error("the integration became unstable (non-finite response); use "
                             "--method newmark or a reduced basis (--modes N)");
  csv << "t [s]";
  for (const auto& n : names)
    csv << "," << n << " [m]";
  for (const auto& h : extraHeader)
    csv << "," << h;
  csv << "\n";
  char buffer[40];
  for (Eigen::Index i = 0; i < traces.timeS.size(); ++i)
  {
    std::snprintf(buffer, sizeof buffer, "%.9g", traces.timeS[i]);
    csv << buffer;
    for (Eigen::Index j = 0; j < traces.values.cols(); ++j)
    {
      std::snprintf(buffer, sizeof buffer, ",%.9g", traces.values(i, j));
      csv << buffer;
    }
    for (Eigen::Index j = 0; j < extra.cols(); ++j)
    {
      std::snprintf(buffer, sizeof buffer, ",%.9g", extra(i, j));
      csv << buffer;
    }
    csv << "\n";
  }
  io::writeFileAtomically(outPath, csv.str());

  summary["samples"] = traces.timeS.size();
  auto probes = nlohmann::ordered_json::array();
  for (std::size_t j = 0; j < names.size(); ++j)
  {
    const Eigen::VectorXd col = traces.values.col(static_cast<Eigen::Index>(j));
    nlohmann::ordered_json p;
    p["name"] = names[j];
    p["rms_m"] = std::sqrt(col.squaredNorm() / static_cast<double>(col.size()));
    p["peak_m"] = col.cwiseAbs().maxCoeff();
    if (const auto r = oneTimes(traces.timeS, col, speedRpm * kRpm, rate))
    {
      p["amplitude_m"] = sim::amplitudeOf(*r);
      p["phase_deg"] = sim::phaseLagDegOf(*r);
    }
    probes.push_back(p);
  }
  summary["probes"] = probes;
  if (json && (speedControlRun || timeResponseRun))
  {
    // The run document (twin/RunDocument.h) with every key of the summary beside its fields;
    // each probe of the document ("name", "samples_m") also carries the summary's numbers.
    nlohmann::ordered_json doc = speedControlRun ? twin::writeRunDocument(*speedControlRun)
                                                 : twin::writeRunDocument(*timeResponseRun);
    // An object both have ("crack", "force") gets the summary's figures beside its fields.
    for (const auto& [key, value] : summary.items())
    {
      if (key == "probes")
        continue;
      if (!doc.contains(key))
        doc[key] = value;
      else if (doc[key].is_object() && value.is_object())
        for (const auto& [inner, v] : value.items())
          if (!doc[key].contains(inner))
            doc[key][inner] = v;
    }
    for (std::size_t j = 0; j < probes.size() && j < doc["probes"].size(); ++j)
      for (const auto& [key, value] : probes[j].items())
        if (!doc["probes"][j].contains(key))
          doc["probes"][j][key] = value;
    printJson(doc);
  }
  else if (json)
    printJson(summary);
  else
  {
    std::cout << "wrote " << outPath << ": " << traces.timeS.size() << " samples of "
              << names.size() << " probe(s) at " << rate << " Hz\n";
    for (const auto& p : probes)
    {
      std::cout << "  " << fmt("%-8s", p["name"].get<std::string>()) << " rms "
                << fmt("%.4e", p["rms_m"].get<double>()) << " m, peak "
                << fmt("%.4e", p["peak_m"].get<double>()) << " m";
      if (p.contains("amplitude_m"))
        std::cout << ", 1x " << fmt("%.4e", p["amplitude_m"].get<double>()) << " m at "
                  << fmt("%.1f", p["phase_deg"].get<double>()) << " deg";
      std::cout << "\n";
    }
    if (summary.contains("truncation_error_estimate"))
      std::cout << "estimated truncation error of the reduced basis (steady state): "
                << fmt("%.1e", summary["truncation_error_estimate"].get<double>())
                << " (--full integrates the whole model)\n";
  }
  return 0;
}

void declareModeChoice(CommandLine& line)
{
  line.value("modes", "N", "modes of the reduced basis, 1 or more; default chosen by speed");
  line.flag("full", "solve the full finite-element model (excludes --modes)");
}

const CommandRegistrar kUnbalance{
  { "unbalance",
    "unbalance response over speed at every probe (adaptive grid, peaks)",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model (*.rotor.json) with unbalances and probes");
      line.requiredValue("speeds-rpm", "A:B:N", "N spin speeds from A to B rpm inclusive");
      line.flag("no-refine", "keep the given speeds (no extra speeds near the peaks)");
      line.value("operating-rpm",
                 "S",
                 "speed of the run's operating phasors [rpm], added to the sweep; default the "
                 "highest speed");
      declareModeChoice(line);
      line.json();
    },
    &runUnbalance }
};
const CommandRegistrar kSimulate{
  { "simulate",
    "time response to the unbalances (and a force read from a rig log, a breathing crack, "
    "gravity) at a speed, or under PI speed control; CSV of the probes",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model (*.rotor.json)");
      line.requiredValue("speed-rpm", "S", "spin speed [rpm] (the set point under control)");
      line.requiredValue("duration", "SEC", "simulated time [s]");
      line.requiredValue("rate", "HZ", "output sample rate [Hz]");
      line.requiredValue("out", "FILE.csv", "the CSV file written (probes over time)");
      declareModeChoice(line);
      line.value("method", "state-space|newmark", "time integrator; default state-space");
      line.flag("speed-control", "run up under a PI speed controller (Newmark)");
      line.value("start-rpm", "R", "control: speed at t = 0 [rpm]; default the set point");
      line.value("bandwidth-hz", "B", "control: closed-loop bandwidth [Hz]; default 2");
      line.value("torque-limit-nm", "T", "control: motor torque limit [N m]; default none");
      line.value("force-file", "F", "a rig log holding a force over time to apply");
      line.value("force-channel", "NAME", "force: its channel, applied along --force-angle");
      line.value("force-angle", "DEG", "force: direction from +x towards +y; default 0");
      line.value("force-channel-x", "NX", "force: x component channel (with --force-channel-y)");
      line.value("force-channel-y", "NY", "force: y component channel");
      line.value("force-position", "Z", "force: axial position [m] (or --force-node)");
      line.value("force-node", "K", "force: node number (or --force-position)");
      line.value("force-scale", "S", "force: newtons per unit of the channel; default by unit");
      line.value("crack-position", "Z", "breathing crack: axial position [m]");
      line.value("crack-depth", "A_OVER_D", "breathing crack: depth over shaft diameter");
      line.value("crack-angle", "DEG", "breathing crack: angle of the crack front; default 0");
      line.value("crack-model", "hinge|cos", "breathing crack: opening law; default hinge");
      line.value("substeps", "N", "breathing crack: integrator steps per sample; default 2");
      line.flag("no-unbalance", "leave the model's unbalances out");
      line.flag("gravity", "add gravity (along -y)");
      line.json();
    },
    &runSimulate }
};

} // namespace
} // namespace rotortwin::cli
