/// `rotortwin-cli live`: follow a running rig (an MQTT stream, or a log replayed as one)
/// revolution by revolution against the twin. Per batch of revolutions one line (one JSON
/// object with --json): time, speed, and per probe the measured 1X and 2X (vector mean over the
/// batch), the twin's 1X at the measured speed (unbalance response of the model) and the
/// residual measured - twin. Every stream event (drops, stalls, rate or channel changes, the
/// end) is a line of its own. With --record the session is written to disk as it arrives
/// (docs/live-streaming.md).
/// The tracking twin (twin::LiveTwin, docs/tracking-filter.md) follows every revolution: each
/// batch line adds its state after the batch ("tracking": learning or not, the estimated
/// unbalance per disk plane with its standard deviation, the deflection at the disks and
/// bearings) and per probe the healthy twin's 1X at the measured speed, the residual of the
/// batch's mean 1X and 2X against it, the per-revolution threshold learned from the first
/// --learn-s seconds, and whether any revolution of the batch exceeded it. A finding (an
/// unbalance change, a 2X change) is a line of its own as it occurs.
#include "CommandOutput.h"
#include "CommandRegistry.h"

#include "io/MqttStream.h"
#include "io/ReplaySource.h"
#include "io/RigLogReader.h"
#include "io/StreamSession.h"
#include "model/ModelFile.h"
#include "signal/OrderTracking.h"
#include "sim/HarmonicLoad.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"
#include "twin/LiveTwin.h"
#include "twin/LiveTwinStream.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>

namespace rotortwin::cli
{

namespace
{
using nlohmann::ordered_json;

std::atomic<bool> g_interrupted{ false };

extern "C" void onInterrupt(int)
{
  g_interrupted = true;
}

/// The twin's 1X at a speed for each model probe, cached per 0.1 rpm (a steady run asks for the
/// same speed again and again).
class TwinPrediction
{
public:
  explicit TwinPrediction(const model::Rotor& rotor)
    : m_assembler(rotor)
  {
    for (const auto& p : rotor.probes)
      m_names.push_back(p.name);
    auto loads = sim::unbalanceLoads(rotor);
    if (loads.empty())
      return;
    sim::UnbalanceResponseOptions o;
    o.refine = false;
    m_response = std::make_unique<sim::UnbalanceResponse>(m_assembler, loads, kMaxSpeedRpm, o);
  }

  bool available() const { return m_response != nullptr; }
  static constexpr double kMaxSpeedRpm = 12000.0;

  /// 1X phasor [m] of model probe `name` at speedRpm; NaN when the model has no such probe or
  /// no unbalance, or the speed is out of range.
  std::complex<double> oneX(const std::string& name, double speedRpm)
  {
    const std::complex<double> none(std::nan(""), std::nan(""));
    if (!m_response || !(speedRpm > 0.0) || speedRpm > kMaxSpeedRpm)
      return none;
    const auto probe = std::find(m_names.begin(), m_names.end(), name);
    if (probe == m_names.end())
      return none;
    const long key = std::lround(speedRpm * 10.0);
    auto it = m_cache.find(key);
    if (it == m_cache.end())
    {
      const auto sweeps = m_response->sweep({ static_cast<double>(key) / 10.0 });
      std::vector<std::complex<double>> row(m_names.size(), none);
      for (const auto& s : sweeps)
        if (s.order == 1)
          for (Eigen::Index p = 0; p < s.probePhasors.cols(); ++p)
            row[static_cast<std::size_t>(p)] = s.probePhasors(0, p);
      if (m_cache.size() > 100000)
        m_cache.clear();
      it = m_cache.emplace(key, std::move(row)).first;
    }
    return it->second[static_cast<std::size_t>(probe - m_names.begin())];
  }

private:
  sim::RotorAssembler m_assembler;
  std::vector<std::string> m_names;
  std::unique_ptr<sim::UnbalanceResponse> m_response;
  std::map<long, std::vector<std::complex<double>>> m_cache;
};

std::unique_ptr<io::SampleSource> openSource(const std::string& text)
{
  if (text.rfind("replay:", 0) == 0)
  {
    io::ReplaySpec spec;
    try
    {
      spec = io::parseReplaySpec(text);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(std::string("--source: ") + e.what());
    }
    io::ReadOptions options;
    options.skipUnsupported = true;
    io::RigLog log = io::readRigLog(spec.path, options);
    for (const auto& w : log.warnings)
      std::cerr << "rotortwin-cli: warning: " << w << "\n";
    return std::make_unique<io::ReplaySource>(std::move(log), spec.settings);
  }
  if (text.rfind("mqtt://", 0) == 0)
  {
    io::MqttAddress address;
    try
    {
      address = io::parseMqttAddress(text);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(std::string("--source: ") + e.what());
    }
    return std::make_unique<io::MqttSource>(address);
  }
  throw UsageError("--source: '" + text +
                   "' is neither replay:FILE[,speed=N] nor mqtt://HOST:PORT/TOPIC");
}

struct Batch
{
  std::vector<signal::RevolutionVectors> revolutions;
  /// The tracking twin's result for each revolution (empty without a tracking twin).
  std::vector<twin::LiveTwinRevolution> tracked;

  void clear()
  {
    revolutions.clear();
    tracked.clear();
  }
};

/// The tracking twin's part of a batch line: its state after the last revolution.
ordered_json trackingJson(const twin::LiveTwinRevolution& last)
{
  ordered_json t;
  t["learning"] = last.learning;
  t["updated"] = last.updated;
  if (!last.note.empty())
    t["note"] = last.note;
  t["innovation_chi_square"] = jsonNumber(last.innovationChiSquare);
  t["cusum"] = jsonNumber(last.cusum);
  auto planes = ordered_json::array();
  for (const auto& e : last.planes)
  {
    ordered_json o;
    o["name"] = e.plane;
    o["position_m"] = e.positionM;
    o["unbalance_g_mm"] = e.magnitudeKgM * 1e6;
    o["angle_deg"] = e.angleDeg;
    o["std_g_mm"] = e.stdKgM * 1e6;
    o["angle_std_deg"] = jsonNumber(e.angleStdDeg);
    planes.push_back(o);
  }
  t["planes"] = planes;
  auto stations = ordered_json::array();
  for (const auto& d : last.stations)
  {
    ordered_json o;
    o["name"] = d.station;
    o["position_m"] = d.positionM;
    o["x_amplitude_m"] = std::abs(d.x);
    o["x_phase_deg"] = signal::phaseLagDegOf(d.x);
    o["x_std_m"] = d.xStdM;
    o["y_amplitude_m"] = std::abs(d.y);
    o["y_phase_deg"] = signal::phaseLagDegOf(d.y);
    o["y_std_m"] = d.yStdM;
    stations.push_back(o);
  }
  t["stations"] = stations;
  return t;
}

void printFinding(const sim::estimation::TrackingFinding& f, bool json)
{
  if (json)
  {
    ordered_json j;
    j["type"] = "finding";
    j["kind"] = f.kind;
    j["time_s"] = f.timeS;
    j["onset_s"] = f.onsetTimeS;
    j["location"] = f.location;
    j["position_m"] = f.positionM;
    if (f.kind == "unbalance_change")
    {
      j["change_g_mm"] = std::abs(f.change) * 1e6;
      // The step's angle like the model file's unbalance phase: from +x towards +y, 0..360.
      j["change_angle_deg"] =
        std::fmod(std::arg(f.change) * 180.0 / std::numbers::pi + 360.0, 360.0);
      j["change_std_g_mm"] = f.changeStd * 1e6;
    }
    else
    {
      j["change_m"] = std::abs(f.change);
      j["change_phase_deg"] = signal::phaseLagDegOf(f.change);
    }
    j["settled"] = f.settled;
    j["confidence"] = f.confidence;
    j["evidence"] = f.evidence;
    printJson(j, JsonLayout::Compact);
  }
  else
    std::cout << "[finding] " << f.kind << " at " << f.location << fmt(", t %.3f s: ", f.timeS)
              << f.evidence << "\n";
  std::cout.flush();
}

void printBatch(const Batch& batch, TwinPrediction& twin, bool json)
{
  const auto& revs = batch.revolutions;
  if (revs.empty())
    return;
  double speed = 0.0;
  for (const auto& r : revs)
    speed += r.speedRpm;
  speed /= static_cast<double>(revs.size());
  const auto& probes = revs.front().probes;
  ordered_json j;
  j["type"] = "revolutions";
  j["time_s"] = revs.front().timeS;
  j["end_s"] = revs.back().timeS + revs.back().durationS;
  j["first_revolution"] = revs.front().index;
  j["revolutions"] = revs.size();
  j["speed_rpm"] = speed;
  auto pj = ordered_json::array();
  std::string text = fmt("t %8.3f s", revs.front().timeS) + fmt("  %7.1f rpm", speed) + "  (" +
                     std::to_string(revs.size()) + " rev)";
  for (std::size_t p = 0; p < probes.size(); ++p)
  {
    std::complex<double> one(0.0, 0.0), two(0.0, 0.0);
    for (const auto& r : revs)
    {
      one += r.oneX[p];
      two += r.twoX[p];
    }
    one /= static_cast<double>(revs.size());
    two /= static_cast<double>(revs.size());
    const std::complex<double> predicted = twin.oneX(probes[p], speed);
    const std::complex<double> residual = one - predicted;
    ordered_json o;
    o["name"] = probes[p];
    o["amplitude_m"] = std::abs(one);
    o["phase_deg"] = signal::phaseLagDegOf(one);
    o["two_x_amplitude_m"] = std::abs(two);
    o["two_x_phase_deg"] = signal::phaseLagDegOf(two);
    const bool havePrediction = std::isfinite(predicted.real());
    o["predicted_amplitude_m"] = havePrediction ? jsonNumber(std::abs(predicted)) : nullptr;
    o["predicted_phase_deg"] =
      havePrediction ? jsonNumber(signal::phaseLagDegOf(predicted)) : nullptr;
    o["residual_amplitude_m"] = havePrediction ? jsonNumber(std::abs(residual)) : nullptr;
    o["residual_phase_deg"] =
      havePrediction ? jsonNumber(signal::phaseLagDegOf(residual)) : nullptr;
    // The tracking twin: the healthy twin at the measured speed and the residuals against it.
    if (!batch.tracked.empty())
    {
      const auto& names = batch.tracked.front().probes;
      const auto it =
        std::find_if(names.begin(),
                     names.end(),
                     [&](const twin::LiveProbeResult& r) { return r.probe == probes[p]; });
      if (it != names.end())
      {
        const auto k = static_cast<std::size_t>(it - names.begin());
        std::complex<double> healthy(0.0, 0.0), healthy2(0.0, 0.0);
        bool exceeded = false, exceeded2 = false;
        for (const auto& t : batch.tracked)
        {
          healthy += t.probes[k].twinOneXM;
          healthy2 += t.probes[k].twinTwoXM;
          exceeded = exceeded || t.probes[k].oneXExceeded;
          exceeded2 = exceeded2 || t.probes[k].twoXExceeded;
        }
        healthy /= static_cast<double>(batch.tracked.size());
        healthy2 /= static_cast<double>(batch.tracked.size());
        const auto& last = batch.tracked.back().probes[k];
        o["healthy_twin_amplitude_m"] = jsonNumber(std::abs(healthy));
        o["healthy_twin_phase_deg"] = jsonNumber(signal::phaseLagDegOf(healthy));
        o["healthy_residual_m"] = jsonNumber(std::abs(one - healthy));
        o["threshold_m"] = jsonNumber(last.oneXThresholdM);
        o["exceeded"] = exceeded;
        o["two_x_residual_m"] = jsonNumber(std::abs(two - healthy2));
        o["two_x_threshold_m"] = jsonNumber(last.twoXThresholdM);
        o["two_x_exceeded"] = exceeded2;
      }
    }
    pj.push_back(o);
    text += "\n    " + probes[p] + fmt("  1X %9.3f um", std::abs(one) * 1e6) +
            fmt(" @ %5.1f deg", signal::phaseLagDegOf(one)) +
            (havePrediction ? fmt("   twin %9.3f um", std::abs(predicted) * 1e6) +
                                fmt(" @ %5.1f deg", signal::phaseLagDegOf(predicted)) +
                                fmt("   residual %8.3f um", std::abs(residual) * 1e6)
                            : std::string("   (no twin probe of this name)")) +
            fmt("   2X %8.3f um", std::abs(two) * 1e6);
  }
  j["probes"] = pj;
  if (!batch.tracked.empty())
  {
    const auto& last = batch.tracked.back();
    j["tracking"] = trackingJson(last);
    text += last.learning ? std::string("\n    twin: learning the healthy run") : std::string();
    for (const auto& e : last.planes)
      text += "\n    unbalance " + e.plane + fmt("  %7.2f", e.magnitudeKgM * 1e6) +
              fmt(" +- %.2f g mm", e.stdKgM * 1e6) + fmt(" @ %5.1f deg", e.angleDeg);
  }
  if (json)
    printJson(j, JsonLayout::Compact);
  else
    std::cout << text << "\n";
  std::cout.flush();
}

void printEvent(const io::StreamEvent& e, bool json)
{
  if (json)
  {
    ordered_json j;
    j["type"] = "event";
    j["kind"] = io::eventKindName(e.kind);
    j["time_s"] = jsonNumber(e.streamTimeS);
    if (e.blocks)
      j["blocks"] = e.blocks;
    j["message"] = e.message;
    printJson(j, JsonLayout::Compact);
  }
  else
    std::cout << "[" << io::eventKindName(e.kind) << "] " << e.message << "\n";
  std::cout.flush();
}

int runLive(const Args& args)
{
  const std::string modelPath = args.positional(0, "MODEL");
  if (args.positionals().size() > 1)
    throw UsageError("unexpected argument '" + args.positionals()[1] + "'");
  const std::string sourceText = args.required("source");
  const double duration = args.number("duration", 0.0);
  if (duration < 0.0)
    throw UsageError("--duration must be positive (seconds of stream)");
  const double batchSize = args.number("batch", 10.0);
  if (batchSize < 1 || batchSize != std::floor(batchSize))
    throw UsageError("--batch must be a whole number of revolutions >= 1");
  const double stallS = args.number("stall-s", 1.0);
  if (!(stallS > 0.0))
    throw UsageError("--stall-s must be positive");
  const bool json = args.flag("json");
  const std::string keyphasor = args.value("keyphasor").value_or("");
  const std::vector<std::string> probes =
    args.value("probes") ? splitList(*args.value("probes")) : std::vector<std::string>{};

  const model::Rotor rotor = model::readModelFile(modelPath);
  TwinPrediction twin(rotor);
  twin::LiveTwinOptions trackingOptions;
  trackingOptions.learningS = args.number("learn-s", trackingOptions.learningS);
  trackingOptions.maxSpeedRpm = args.number("max-rpm", trackingOptions.maxSpeedRpm);
  try
  {
    twin::checkLiveTwinOptions(trackingOptions);
  }
  catch (const std::invalid_argument& e)
  {
    const std::string what = e.what();
    throw UsageError((what.rfind("Learning time", 0) == 0 ? "--learn-s: " : "--max-rpm: ") + what);
  }
  std::size_t notesSaid = 0, findings = 0;
  if (!twin.available())
    std::cerr << "rotortwin-cli: warning: " << modelPath
              << " has no unbalance: no twin prediction, residuals left empty\n";

  io::StreamMonitorSettings monitor;
  monitor.stallAfterS = stallS;
  io::StreamSession session(openSource(sourceText), args.value("record").value_or(""), monitor);
  // Built after the source is open, so that an MQTT stream queues while the twin is built.
  // The same pipeline as the workbench's Live panel (twin::LiveTwinStream): channel roles,
  // revolution tracker, tracking twin.
  twin::LiveStreamSettings streamSettings;
  streamSettings.keyphasor = keyphasor;
  streamSettings.probes = probes;
  streamSettings.twin = trackingOptions;
  if (rotor.disks.empty())
  {
    std::cerr << "rotortwin-cli: warning: " << modelPath
              << " has no disk: no tracking twin (it estimates the unbalance per disk plane)\n";
    streamSettings.tracking = false;
  }
  twin::LiveTwinStream stream(rotor, streamSettings);

  g_interrupted = false;
  auto previousInt = std::signal(SIGINT, onInterrupt);
  auto previousTerm = std::signal(SIGTERM, onInterrupt);

  Batch batch;
  std::optional<double> firstTimeS;
  std::uint64_t revolutions = 0;
  bool stopping = false;
  // --duration counts seconds of stream; a source that sends nothing (a broker that is not
  // reachable, a publisher that stopped) would never advance that clock, so the same number
  // of seconds without any block, by the wall clock, ends the run too.
  auto lastBlockAt = std::chrono::steady_clock::now();
  for (;;)
  {
    if (g_interrupted && !stopping)
    {
      stopping = true;
      session.stop();
    }
    if (duration > 0.0 && !stopping &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - lastBlockAt).count() >=
          duration)
    {
      std::cerr << "rotortwin-cli live: no samples from " << session.source().description()
                << " for " << duration << " s (--duration); stopping\n";
      stopping = true;
      session.stop();
    }
    io::StreamPoll p = session.poll(std::chrono::milliseconds(100));
    if (p.status == io::SourceStatus::Ended)
    {
      printBatch(batch, twin, json); // the last revolutions before the end is said
      batch.clear();
    }
    for (const auto& e : p.events)
      printEvent(e, json);
    if (p.status == io::SourceStatus::Ended)
      break;
    if (p.status != io::SourceStatus::Block)
      continue;
    const io::SampleBlock& b = p.block;
    lastBlockAt = std::chrono::steady_clock::now();
    twin::LiveStreamStep step = stream.push(b, p.continuesPrevious);
    if (step.channelsChanged)
    {
      printBatch(batch, twin, json);
      batch.clear();
    }
    for (auto& r : step.revolutions)
    {
      if (!r.revolution.vectors.contiguous && !batch.revolutions.empty())
      {
        printBatch(batch, twin, json);
        batch.clear();
      }
      if (r.tracked)
      {
        for (const auto& f : r.tracked->findings)
        {
          printFinding(f, json);
          ++findings;
        }
        batch.tracked.push_back(std::move(*r.tracked));
      }
      batch.revolutions.push_back(std::move(r.revolution.vectors));
      ++revolutions;
      if (batch.revolutions.size() >= static_cast<std::size_t>(batchSize))
      {
        printBatch(batch, twin, json);
        batch.clear();
      }
    }
    for (; notesSaid < stream.notes().size(); ++notesSaid)
      std::cerr << "rotortwin-cli: note: " << stream.notes()[notesSaid] << "\n";
    if (!firstTimeS)
      firstTimeS = b.firstSampleTimeS;
    if (duration > 0.0 && b.endTimeS() - *firstTimeS >= duration - 1e-9 && !stopping)
    {
      stopping = true;
      session.stop();
    }
  }
  printBatch(batch, twin, json);
  std::signal(SIGINT, previousInt);
  std::signal(SIGTERM, previousTerm);

  const auto& s = session.monitor().statistics();
  ordered_json summary;
  summary["type"] = "summary";
  summary["source"] = session.source().description();
  summary["revolutions"] = revolutions;
  summary["findings"] = findings;
  summary["blocks"] = s.blocksTaken;
  summary["blocks_dropped"] = s.blocksDropped;
  summary["blocks_late"] = s.blocksLate;
  summary["blocks_unusable"] = s.blocksBad;
  summary["stalls"] = s.stalls;
  summary["resynchronisations"] = s.discontinuities;
  if (const auto* rec = session.recorder())
  {
    summary["recording"] = rec->segments();
    summary["events_file"] = rec->eventsPath();
  }
  if (json)
    printJson(summary, JsonLayout::Compact);
  else
  {
    std::cout << "live: " << revolutions << " revolutions from " << s.blocksTaken << " blocks ("
              << s.blocksDropped << " lost, " << s.blocksLate << " late, " << s.stalls
              << " stall(s))\n";
    if (const auto* rec = session.recorder())
      for (const auto& seg : rec->segments())
        std::cout << "  recorded: " << seg << "\n";
  }
  return 0;
}

const CommandRegistrar kLive{
  { "live",
    "follow a running rig revolution by revolution against the twin: 1X/2X per probe, the "
    "twin's 1X at the measured speed and the residual per batch of N revolutions (vector mean), "
    "stream events (drops, stalls, changes); the tracking twin's unbalance per disk plane with "
    "its standard deviation, deflection at disks and bearings, residuals against the healthy "
    "twin, findings with time, location and evidence",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the twin (*.rotor.json)");
      line.requiredValue("source",
                         "SOURCE",
                         "replay:FILE[,speed=N|max] (a log replayed as a stream) or "
                         "mqtt://HOST:PORT/TOPIC");
      line.value("record", "FILE", "write the session to disk as it arrives");
      line.value("duration",
                 "S",
                 "stop after S seconds of stream, or after S seconds without any samples; default "
                 "at its end");
      line.value("keyphasor", "NAME", "keyphasor channel; default recognised by name");
      line.value("probes", "A,B", "displacement probes; default recognised by name and unit");
      line.value("batch", "N", "revolutions per line (vector mean); default 10");
      line.value("stall-s", "S", "seconds without data that count as a stall; default 1");
      const twin::LiveTwinOptions defaults;
      line.value("learn-s",
                 "S",
                 "seconds at the start over which the healthy twin and the thresholds are "
                 "learned; default " +
                   shortNumber(defaults.learningS));
      line.value("max-rpm",
                 "RPM",
                 "highest speed the tracking twin is tabulated for; default " +
                   shortNumber(defaults.maxSpeedRpm));
      line.json();
    },
    &runLive }
};
} // namespace

} // namespace rotortwin::cli
