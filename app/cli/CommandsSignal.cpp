/// Signal-processing commands: `spectrum`, `orbit`, `vectors`, `diagnose`. Each reads a rig
/// log with io::readRigLog, hands plain sample vectors to src/signal and prints a table, or
/// with --json one JSON document on stdout.
#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "CommandsVectors.h"
#include "MemoryBudget.h"
#include "OptionBinding.h"

#include "io/RigLogReader.h"
#include "signal/Diagnosis.h"
#include "signal/FullSpectrum.h"
#include "signal/Keyphasor.h"
#include "signal/Orbit.h"
#include "signal/OrderTracking.h"
#include "signal/OverallValues.h"
#include "signal/ProbePair.h"
#include "signal/Spectrum.h"
#include "twin/NxVectors.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace rotortwin::cli
{

namespace
{
using nlohmann::ordered_json;

std::string padRight(const std::string& text, std::size_t width)
{
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

io::RigLog loadLog(const Args& args)
{
  io::ReadOptions options;
  options.sampleRateHz = args.number("rate", 0.0);
  if (options.sampleRateHz < 0.0)
    throw UsageError("--rate must be positive");
  options.skipUnsupported = true;
  io::RigLog log = io::readRigLog(args.positional(0, "LOG"), options);
  // What the reader noticed (a last line without a line break, variables skipped) goes to
  // stderr, so that stdout stays the table or the JSON document.
  for (const auto& w : log.warnings)
    std::cerr << "rotortwin-cli: warning: " << w << "\n";
  return log;
}

std::string channelList(const io::RigLog& log)
{
  std::string names;
  for (const auto& c : log.channels)
    names += (names.empty() ? "" : ", ") + c.name;
  return names.empty() ? "none" : names;
}

const io::Channel& channelOf(const io::RigLog& log, const std::string& name)
{
  const io::Channel* c = log.find(name);
  if (!c)
    throw UsageError(log.sourcePath + ": no channel '" + name + "' (channels: " + channelList(log) +
                     ")");
  if (c->samples.empty() || !(c->sampleRateHz > 0.0))
    throw std::runtime_error(log.sourcePath + ": channel '" + name +
                             "' has no samples or no sample rate");
  return *c;
}

signal::KeyphasorPulses pulsesOf(const io::Channel& kp, const Args& args)
{
  signal::KeyphasorOptions o;
  if (auto p = args.value("polarity"))
    o.polarity = signal::parsePulsePolarity(*p);
  if (auto t = args.value("threshold"))
    o.threshold = parseNumber(*t, "--threshold");
  try
  {
    return signal::detectKeyphasor(kp.samples, kp.sampleRateHz, o);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error("keyphasor channel '" + kp.name + "': " + e.what());
  }
}

signal::ProbePair probesOf(const Args& args)
{
  return { args.number("x-angle", 0.0), args.number("y-angle", 90.0) };
}

// ---------------------------------------------------------------------------------------------
int runSpectrum(const Args& args)
{
  const io::RigLog log = loadLog(args);
  const io::Channel& c = channelOf(log, args.required("channel"));
  signal::SpectrumOptions o;
  try
  {
    o.window.type = signal::parseWindowType(args.value("window").value_or("hann"));
    o.scaling = signal::parseAmplitudeScaling(args.value("scaling").value_or("peak"));
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(e.what());
  }
  o.averages = static_cast<std::size_t>(args.wholeNumber("averages", 1.0, 1, 1e6));
  o.overlap = args.number("overlap", 0.5);
  const double pad = args.number("zero-pad", 1.0);
  if (pad < 1 || pad != std::floor(pad) || pad > 64)
    throw UsageError("--zero-pad must be a whole factor from 1 to 64");
  o.zeroPadFactor = static_cast<std::size_t>(pad);
  if (args.flag("peak-hold"))
    o.averaging = signal::Averaging::PeakHold;
  const bool psd = args.flag("psd");
  const signal::Spectrum s = psd
                               ? signal::powerSpectralDensity(c.samples, c.sampleRateHz, o, c.unit)
                               : signal::amplitudeSpectrum(c.samples, c.sampleRateHz, o, c.unit);
  const double maxHz = args.number("max-hz", 0.0);
  signal::PeakOptions po;
  po.maxPeaks = static_cast<std::size_t>(args.wholeNumber("peaks", 10.0, 1, 1e6));
  po.highHz = maxHz;
  po.lowHz = s.binSpacingHz; // skip DC
  po.minSeparationHz = 3.0 * s.binSpacingHz;
  const auto peaks = signal::findPeaks(s, po);
  const signal::OverallValues ov = signal::overallValues(c.samples);

  if (args.flag("json"))
  {
    ordered_json j;
    j["file"] = log.sourcePath;
    j["channel"] = c.name;
    j["sample_rate_hz"] = c.sampleRateHz;
    j["window"] = signal::toString(o.window.type);
    j["scaling"] = psd ? "psd" : signal::toString(o.scaling);
    j["averaging"] = o.averaging == signal::Averaging::PeakHold ? "peak_hold" : "power";
    j["averages"] = s.segments;
    j["segment_length"] = s.segmentLength;
    j["fft_length"] = s.fftLength;
    j["bin_spacing_hz"] = s.binSpacingHz;
    j["unit"] = s.unit;
    j["overall"] = { { "unit", c.unit },
                     { "peak", ov.peak },
                     { "peak_to_peak", ov.peakToPeak },
                     { "rms", ov.rms },
                     { "crest_factor", ov.crestFactor },
                     { "kurtosis", ov.kurtosis } };
    auto pj = ordered_json::array();
    for (const auto& p : peaks)
      pj.push_back(
        { { "frequency_hz", p.frequencyHz }, { "amplitude", p.value }, { "unit", s.unit } });
    j["peaks"] = pj;
    std::vector<double> f, a;
    for (std::size_t k = 0; k < s.values.size(); ++k)
      if (maxHz <= 0.0 || s.frequencyHz[k] <= maxHz)
      {
        f.push_back(s.frequencyHz[k]);
        a.push_back(s.values[k]);
      }
    j["frequency_hz"] = f;
    j["amplitude"] = a;
    printJson(j, JsonLayout::Compact);
    return 0;
  }
  std::cout << log.sourcePath << ": " << c.name << " (" << fmt("%.6g", c.sampleRateHz) << " Hz, "
            << c.samples.size() << " samples)\n"
            << "  " << (psd ? "PSD" : "amplitude spectrum") << ", "
            << signal::toString(o.window.type) << " window, " << s.segments << " segment(s) of "
            << s.segmentLength << ", bin spacing " << fmt("%.4g", s.binSpacingHz) << " Hz, unit "
            << s.unit << "\n"
            << "  overall: peak " << fmt("%.4g", ov.peak) << ", pk-pk "
            << fmt("%.4g", ov.peakToPeak) << ", RMS " << fmt("%.4g", ov.rms) << " " << c.unit
            << ", crest " << fmt("%.3g", ov.crestFactor) << ", kurtosis "
            << fmt("%.3g", ov.kurtosis) << "\n"
            << "  largest peaks:\n      frequency_hz   amplitude\n";
  for (const auto& p : peaks)
    std::cout << "  " << fmt("%16.3f", p.frequencyHz) << "   " << fmt("%.5g", p.value) << "\n";
  return 0;
}

// ---------------------------------------------------------------------------------------------
ordered_json vectorJson(const signal::SynchronousVector& v, const std::string& unit, double hz)
{
  return { { "order", v.order },         { "frequency_hz", v.order * hz },
           { "amplitude", v.amplitude }, { "amplitude_pp", 2.0 * v.amplitude },
           { "unit", unit + " pk" },     { "phase_deg", v.phaseLagDeg } };
}

int runOrbit(const Args& args)
{
  const io::RigLog log = loadLog(args);
  const io::Channel& cx = channelOf(log, args.required("x"));
  const io::Channel& cy = channelOf(log, args.required("y"));
  if (cx.sampleRateHz != cy.sampleRateHz || cx.samples.size() != cy.samples.size())
    throw std::runtime_error(log.sourcePath + ": channels '" + cx.name + "' and '" + cy.name +
                             "' differ in rate or length");
  const double fs = cx.sampleRateHz;
  const signal::OrthogonalSignals xy = signal::toOrthogonal(cx.samples, cy.samples, probesOf(args));
  const double order = args.number("order", 0.0);
  if (order < 0 || order != std::floor(order))
    throw UsageError("--order must be a whole number (0 = unfiltered)");
  std::optional<signal::KeyphasorPulses> pulses;
  if (auto kp = args.value("keyphasor"))
    pulses = pulsesOf(channelOf(log, *kp), args);
  else if (log.keyphasorChannel)
    pulses = pulsesOf(log.channels[*log.keyphasorChannel], args);
  if (order > 0 && !pulses)
    throw UsageError("an nx-filtered orbit (--order) needs --keyphasor");

  signal::Orbit orbit;
  ordered_json extra = ordered_json::object();
  double shaftHz = 0.0;
  if (pulses)
    shaftHz = signal::speedProfile(*pulses).meanRpm() / 60.0;
  if (order > 0)
  {
    const int n = static_cast<int>(order);
    const auto sx = signal::resampleSynchronous(xy.x, fs, *pulses, 256);
    const auto sy = signal::resampleSynchronous(xy.y, fs, *pulses, 256);
    const int orders[] = { n };
    const auto tx = signal::trackVectors(sx, orders, cx.unit);
    const auto ty = signal::trackVectors(sy, orders, cy.unit);
    const auto vx = tx.mean(n), vy = ty.mean(n);
    orbit = signal::filteredOrbit(vx.phasor(), vy.phasor(), n, 128, cx.unit);
    const auto shape = signal::orbitShape(vx.phasor(), vy.phasor());
    extra["vectors"] = { { "x", vectorJson(vx, cx.unit, shaftHz) },
                         { "y", vectorJson(vy, cy.unit, shaftHz) } };
    extra["shape"] = { { "forward", shape.forward },
                       { "reverse", shape.reverse },
                       { "semi_major", shape.semiMajor },
                       { "semi_minor", shape.semiMinor },
                       { "ellipticity", shape.ellipticity },
                       { "major_axis_deg", shape.majorAxisDeg },
                       { "whirl", shape.forwardWhirl ? "forward" : "reverse" } };
  }
  else
  {
    std::size_t count = static_cast<std::size_t>(args.wholeNumber("samples", 0.0, 0, 1e12));
    const double revolutions = args.number("revolutions", 5.0);
    if (!(revolutions > 0 && revolutions <= 1e6))
      throw UsageError("--revolutions must be above 0 and at most 1000000");
    if (count == 0)
    {
      // As a number first: revolutions x rate / shaft rate can exceed any integer.
      const double wanted = shaftHz > 0.0 ? revolutions * fs / shaftHz : 2048.0;
      count =
        wanted >= static_cast<double>(xy.x.size()) ? xy.x.size() : static_cast<std::size_t>(wanted);
    }
    orbit = signal::rawOrbit(xy.x, xy.y, pulses ? &*pulses : nullptr, 0, count, cx.unit);
  }
  const signal::OverallValues ox = signal::overallValues(orbit.x),
                              oy = signal::overallValues(orbit.y);
  if (args.flag("json"))
  {
    ordered_json j;
    j["file"] = log.sourcePath;
    j["x_channel"] = cx.name;
    j["y_channel"] = cy.name;
    j["unit"] = cx.unit;
    j["order"] = orbit.order;
    if (shaftHz > 0.0)
      j["speed_rpm"] = 60.0 * shaftHz;
    for (auto it = extra.begin(); it != extra.end(); ++it)
      j[it.key()] = it.value();
    j["x"] = orbit.x;
    j["y"] = orbit.y;
    j["keyphasor_indices"] = orbit.keyphasorIndices;
    j["keyphasor_x"] = orbit.keyphasorX;
    j["keyphasor_y"] = orbit.keyphasorY;
    printJson(j, JsonLayout::Compact);
    return 0;
  }
  std::cout << log.sourcePath << ": orbit " << cx.name << "/" << cy.name << ", "
            << (orbit.order ? std::to_string(orbit.order) + "x filtered" : "unfiltered") << ", "
            << orbit.x.size() << " points, " << orbit.keyphasorIndices.size()
            << " keyphasor mark(s)\n";
  if (shaftHz > 0.0)
    std::cout << "  speed " << fmt("%.1f", 60.0 * shaftHz) << " rpm\n";
  std::cout << "  x pk-pk " << fmt("%.4g", ox.peakToPeak) << ", y pk-pk "
            << fmt("%.4g", oy.peakToPeak) << " " << cx.unit << "\n";
  if (extra.contains("shape"))
  {
    const auto& s = extra["shape"];
    std::cout << "  ellipse: semi-major " << fmt("%.4g", s["semi_major"].get<double>())
              << ", semi-minor " << fmt("%.4g", s["semi_minor"].get<double>()) << ", "
              << s["whirl"].get<std::string>() << " whirl, major axis at "
              << fmt("%.1f", s["major_axis_deg"].get<double>()) << " deg\n";
    for (const char* axis : { "x", "y" })
    {
      const auto& v = extra["vectors"][axis];
      std::cout << "  " << axis << ": " << fmt("%.4g", v["amplitude"].get<double>()) << " "
                << v["unit"].get<std::string>() << " at "
                << fmt("%.1f", v["phase_deg"].get<double>()) << " deg lag\n";
    }
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
int runVectors(const Args& args)
{
  if (isVectorTableCall(args))
    return runVectorTable(args);
  for (const char* tableOnly : { "probe", "order" })
    if (args.value(tableOnly))
      throw UsageError(std::string("--") + tableOnly + " is for a vector table, not a raw log");
  if (args.flag("rows"))
    throw UsageError("--rows is for a vector table, not a raw log");
  const io::RigLog log = loadLog(args);
  const io::Channel& kp = channelOf(log, args.required("keyphasor"));
  // The twin's one measurement of nx vectors and its defaults (twin/NxVectors.h), as the
  // workbench's Compare and Faults panels measure them.
  const auto& optionTable = twin::nxVectorOptionTable();
  twin::NxVectorOptions options;
  options.keyphasorChannel = kp.name;
  readOption(args, optionTable, "orders", options);
  const std::vector<int>& orders = options.orders;
  std::vector<std::string> names;
  if (auto list = args.value("channels"))
    names = splitList(*list);
  else
    for (const auto& c : log.channels)
      if (c.name != kp.name && c.samples.size() > 1)
        names.push_back(c.name);
  if (names.empty())
    throw UsageError("no channels to analyse besides the keyphasor");
  const double spr = args.number("samples-per-rev", options.samplesPerRevolution);
  if (spr < 8 || spr != std::floor(spr))
    throw UsageError("--samples-per-rev must be a whole number >= 8");
  const signal::KeyphasorPulses pulses = pulsesOf(kp, args);
  {
    // The synchronous resampling holds revolutions x samples-per-rev doubles per channel, and
    // the vector tracking a copy of them.
    const double bytes = 2.0 * 8.0 * spr * static_cast<double>(pulses.timesS.size()) *
                         static_cast<double>(names.size());
    if (const std::string problem = memoryProblem(bytes); !problem.empty())
      throw UsageError("--samples-per-rev " + args.value("samples-per-rev").value_or("") +
                       " over " + std::to_string(pulses.timesS.size()) + " revolutions of " +
                       std::to_string(names.size()) + " channels " + problem);
  }
  readOption(args, optionTable, "samples-per-rev", options);
  try
  {
    twin::checkNxVectorOptions(options);
  }
  catch (const twin::OptionError& e)
  {
    throw UsageError(std::string("--orders, --samples-per-rev: ") + e.what());
  }
  const signal::SpeedProfile speed = signal::speedProfile(pulses);
  const double slowRoll = args.number("slow-roll-rpm", 0.0);
  const bool perRev = args.flag("per-revolution");
  // --out: the vectors as a RotorTwin vector table (per revolution or the means), run = file.
  io::VectorTable out;
  out.sourcePath = log.sourcePath;
  out.keyphasor = "channel " + kp.name;
  out.rowRuns.push_back(log.sourcePath);
  out.rowAttributes.emplace_back();
  auto addOut = [&](const io::Channel& c, int order, double rpm, std::complex<double> phasor)
  {
    io::MeasuredVector v;
    v.speedRpm = rpm;
    v.probe = c.name;
    v.order = order;
    v.phasorM = phasor * io::metresPer(displacementUnitOf(c.name, c.unit));
    out.vectors.push_back(v);
  };

  ordered_json channels = ordered_json::array();
  std::ostringstream table;
  for (const auto& name : names)
  {
    const io::Channel& c = channelOf(log, name);
    signal::VectorTrack track = twin::trackChannelVectors(c, kp, pulses, options);
    ordered_json cj;
    cj["channel"] = c.name;
    cj["unit"] = c.unit + " pk";
    cj["revolutions"] = track.revolutions();
    if (slowRoll > 0.0)
    {
      const auto runout = signal::slowRollRunout(track, slowRoll);
      auto rj = ordered_json::array();
      for (std::size_t i = 0; i < orders.size(); ++i)
        rj.push_back(vectorJson(signal::SynchronousVector::fromPhasor(orders[i], runout[i]),
                                c.unit,
                                speed.meanRpm() / 60.0));
      cj["runout"] = rj;
      track = signal::compensateRunout(track, runout);
    }
    auto oj = ordered_json::array();
    for (int n : orders)
    {
      const auto v = track.mean(n);
      ordered_json vj = vectorJson(v, c.unit, speed.meanRpm() / 60.0);
      vj["amplitude_spread"] = track.amplitudeSpread(n);
      vj["phase_spread_deg"] = track.phaseSpreadDeg(n);
      if (args.value("out"))
      {
        if (perRev)
          for (std::size_t r = 0; r < track.revolutions(); ++r)
            addOut(c, n, track.speedRpm[r], track.phasors[track.indexOf(n)][r]);
        else
          addOut(c, n, speed.meanRpm(), v.phasor());
      }
      if (perRev)
      {
        std::vector<double> a, p;
        for (const auto& ph : track.phasors[track.indexOf(n)])
        {
          a.push_back(std::abs(ph));
          p.push_back(signal::phaseLagDegOf(ph));
        }
        vj["per_revolution"] = { { "time_s", track.timeS },
                                 { "speed_rpm", track.speedRpm },
                                 { "amplitude", a },
                                 { "phase_deg", p } };
      }
      oj.push_back(vj);
      table << "  " << padRight(c.name, 14) << fmt("%4.0f", n) << "x  "
            << fmt("%12.5g", v.amplitude) << "  " << fmt("%12.5g", 2.0 * v.amplitude) << "  "
            << fmt("%8.1f", v.phaseLagDeg) << "  " << fmt("%8.2f", track.phaseSpreadDeg(n)) << "  "
            << c.unit << "\n";
    }
    cj["vectors"] = oj;
    channels.push_back(cj);
  }
  if (auto path = args.value("out"))
    io::writeVectorTable(out, *path);
  if (args.flag("json"))
  {
    ordered_json j;
    j["file"] = log.sourcePath;
    j["keyphasor"] = kp.name;
    j["pulses"] = pulses.timesS.size();
    j["rejected_glitches"] = pulses.rejectedGlitches;
    j["speed_rpm"] = speed.meanRpm();
    j["phase_convention"] = "lag from the keyphasor pulse to the next positive peak, degrees";
    j["slow_roll_rpm"] = jsonNumber(slowRoll > 0.0 ? slowRoll : NAN);
    j["channels"] = channels;
    printJson(j, JsonLayout::Compact);
    return 0;
  }
  std::cout << log.sourcePath << ": keyphasor " << kp.name << ", " << pulses.timesS.size()
            << " pulses (" << pulses.rejectedGlitches << " glitches rejected), mean speed "
            << fmt("%.1f", speed.meanRpm()) << " rpm"
            << (slowRoll > 0.0 ? ", runout below " + fmt("%.0f", slowRoll) + " rpm subtracted" : "")
            << "\n  channel        order     amplitude(pk)   amplitude(pp)  lag_deg  spread_deg\n"
            << table.str();
  return 0;
}

// ---------------------------------------------------------------------------------------------
int runDiagnose(const Args& args)
{
  const io::RigLog log = loadLog(args);
  signal::DiagnosisOptions o;
  // Speed: --rpm, else the keyphasor, else a scalar the file carried (CWRU XnnnRPM).
  double rpm = args.number("rpm", 0.0);
  std::string speedSource = "--rpm";
  const io::Channel* kp = nullptr;
  if (auto k = args.value("keyphasor"))
    kp = &channelOf(log, *k);
  else if (log.keyphasorChannel)
    kp = &log.channels[*log.keyphasorChannel];
  if (rpm <= 0.0 && kp)
  {
    rpm = signal::speedProfile(pulsesOf(*kp, args)).meanRpm();
    speedSource = "keyphasor " + kp->name;
  }
  if (rpm <= 0.0)
    for (const auto& [name, value] : log.scalars)
      if (name.size() >= 3 && name.compare(name.size() - 3, 3, "RPM") == 0 && value > 0.0)
      {
        rpm = value;
        speedSource = "file variable " + name;
        break;
      }
  if (!(rpm > 0.0))
    throw UsageError(log.sourcePath + ": the shaft speed is unknown; give --rpm or --keyphasor");
  o.shaftHz = rpm / 60.0;
  if (auto g = args.value("bearing-geometry"))
  {
    try
    {
      o.bearing = signal::parseBearingGeometry(*g);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(std::string("--bearing-geometry: ") + e.what());
    }
  }
  if (auto band = args.value("band"))
  {
    const auto parts = splitList(*band);
    if (parts.size() != 2)
      throw UsageError("--band: expected LOW,HIGH in Hz");
    o.bearingOptions.band =
      signal::Band{ parseNumber(parts[0], "--band low"), parseNumber(parts[1], "--band high") };
  }
  std::string zoneScheme = "ISO 10816-1 class I";
  if (auto z = args.value("zones"))
  {
    const auto parts = splitList(*z);
    if (parts.size() != 3)
      throw UsageError("--zones: expected AB,BC,CD boundaries in mm/s");
    o.zoneBoundaries = { parseNumber(parts[0], "--zones A/B"),
                         parseNumber(parts[1], "--zones B/C"),
                         parseNumber(parts[2], "--zones C/D") };
    zoneScheme = "ISO 20816-1 with boundaries " + *z + " mm/s";
  }
  else if (auto c = args.value("class"))
  {
    try
    {
      o.zoneBoundaries = signal::iso10816Boundaries(signal::parseMachineClass(*c));
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
    zoneScheme = "ISO 10816-1 class " + *c;
  }

  std::vector<const io::Channel*> channels;
  if (auto c = args.value("channel"))
    channels.push_back(&channelOf(log, *c));
  else
    for (const auto& c : log.channels)
      if (&c != kp && c.samples.size() > 1 && c.sampleRateHz > 0.0)
        channels.push_back(&c);
  if (channels.empty())
    throw UsageError(log.sourcePath + ": no channel to diagnose");

  std::vector<signal::Finding> findings;
  ordered_json cj = ordered_json::array();
  std::ostringstream table;
  for (const io::Channel* c : channels)
  {
    o.channel = c->name;
    o.unit = c->unit;
    const signal::ChannelDiagnosis d = signal::diagnoseChannel(c->samples, c->sampleRateHz, o);
    ordered_json j;
    j["channel"] = c->name;
    j["unit"] = c->unit;
    j["rms_velocity_mm_per_s"] = d.rmsVelocityMmPerS ? jsonNumber(*d.rmsVelocityMmPerS) : nullptr;
    j["zone"] = d.zone ? ordered_json(signal::toString(*d.zone)) : ordered_json(nullptr);
    auto orders = ordered_json::array();
    for (std::size_t h = 0; h < 3; ++h)
      orders.push_back({ { "order", h + 1 },
                         { "frequency_hz", static_cast<double>(h + 1) * o.shaftHz },
                         { "amplitude", d.harmonicAmplitude[h] },
                         { "unit", d.amplitudeUnit },
                         { "significant", static_cast<bool>(d.harmonicSignificant[h]) } });
    j["orders"] = orders;
    if (d.bearing)
      j["envelope_band_hz"] = { d.bearing->band.lowHz, d.bearing->band.highHz };
    cj.push_back(j);
    table << "  " << padRight(c->name, 16)
          << (d.rmsVelocityMmPerS ? fmt("%8.3f mm/s", *d.rmsVelocityMmPerS)
                                  : std::string("           -"))
          << "  zone " << (d.zone ? signal::toString(*d.zone) : "-") << "   1x "
          << fmt("%.3g", d.harmonicAmplitude[0]) << "  2x " << fmt("%.3g", d.harmonicAmplitude[1])
          << "  3x " << fmt("%.3g", d.harmonicAmplitude[2]) << " " << d.amplitudeUnit << "\n";
    findings.insert(findings.end(), d.findings.begin(), d.findings.end());
  }
  if (args.value("x") || args.value("y"))
  {
    const io::Channel& cx = channelOf(log, args.required("x"));
    const io::Channel& cy = channelOf(log, args.required("y"));
    if (cx.samples.size() != cy.samples.size() || cx.sampleRateHz != cy.sampleRateHz)
      throw std::runtime_error(log.sourcePath + ": channels '" + cx.name + "' and '" + cy.name +
                               "' differ in rate or length");
    const auto xy = signal::toOrthogonal(cx.samples, cy.samples, probesOf(args));
    o.channel = cx.name + "/" + cy.name;
    o.unit = cx.unit;
    const auto pair = signal::diagnoseProbePair(xy.x, xy.y, cx.sampleRateHz, o);
    findings.insert(findings.end(), pair.begin(), pair.end());
  }
  signal::sortByConfidence(findings);

  if (args.flag("json"))
  {
    ordered_json j;
    j["file"] = log.sourcePath;
    j["speed_rpm"] = rpm;
    j["speed_source"] = speedSource;
    j["zone_scheme"] = zoneScheme;
    if (o.bearing)
    {
      const auto orders = signal::defectOrders(*o.bearing);
      j["bearing_defect_frequencies_hz"] = { { "ftf", orders.ftf * o.shaftHz },
                                             { "bpfo", orders.bpfo * o.shaftHz },
                                             { "bpfi", orders.bpfi * o.shaftHz },
                                             { "bsf_once_per_spin", orders.bsf * o.shaftHz },
                                             { "ball_defect_2x_bsf",
                                               orders.ballDefect * o.shaftHz } };
    }
    j["channels"] = cj;
    auto fj = ordered_json::array();
    for (const auto& f : findings)
    {
      ordered_json e{ { "kind", f.kind },
                      { "evidence", f.evidence },
                      { "confidence", f.confidence },
                      { "channel", f.channel } };
      e["frequency_hz"] = f.frequencyHz ? jsonNumber(*f.frequencyHz) : nullptr;
      fj.push_back(e);
    }
    j["findings"] = fj;
    printJson(j);
    return 0;
  }
  std::cout << log.sourcePath << ": speed " << fmt("%.1f", rpm) << " rpm (" << speedSource
            << "), severity by " << zoneScheme << "\n"
            << table.str();
  if (o.bearing)
  {
    const auto d = signal::defectOrders(*o.bearing);
    std::cout << "  bearing: FTF " << fmt("%.2f", d.ftf * o.shaftHz) << ", BPFO "
              << fmt("%.2f", d.bpfo * o.shaftHz) << ", BPFI " << fmt("%.2f", d.bpfi * o.shaftHz)
              << ", BSF " << fmt("%.2f", d.bsf * o.shaftHz) << " (2x BSF "
              << fmt("%.2f", d.ballDefect * o.shaftHz) << ") Hz\n";
  }
  if (findings.empty())
    std::cout << "findings: none\n";
  else
    std::cout << "findings:\n";
  for (const auto& f : findings)
    std::cout << "  " << padRight(f.kind, 20) << " confidence " << fmt("%.2f", f.confidence)
              << "  [" << f.channel << "] " << f.evidence << "\n";
  return 0;
}

void declareLog(CommandLine& line)
{
  line.positional("LOG", "the rig log (.csv .tsv .mat .lvm .uff .unv .wav)");
}

void declareRate(CommandLine& line)
{
  line.value("rate", "HZ", "sample rate [Hz] for a log that does not store one");
}

void declareKeyphasorDetection(CommandLine& line)
{
  line.value(
    "polarity", "auto|positive|negative", "which way the keyphasor pulses point; default auto");
  line.value("threshold",
             "V",
             "keyphasor trigger level in the channel's unit; default halfway between its levels");
}

void declareProbeAngles(CommandLine& line)
{
  line.value("x-angle", "DEG", "mounting angle of the x probe from +x towards +y; default 0");
  line.value("y-angle", "DEG", "mounting angle of the y probe; default 90");
}

const CommandRegistrar kSpectrum{
  { "spectrum",
    "amplitude spectrum (or PSD) of one channel, Welch-averaged, with its largest peaks",
    [](CommandLine& line)
    {
      declareLog(line);
      line.requiredValue("channel", "C", "the channel to analyse, by name");
      line.value("window",
                 "uniform|hann|flattop|force|exponential",
                 "window applied to each segment; default hann");
      line.value("averages", "N", "Welch segments averaged; default 1 (the whole record)");
      line.value("overlap", "F", "overlap of the segments, 0 to below 1; default 0.5");
      line.value(
        "scaling", "peak|pp|rms", "amplitude as zero-to-peak, peak-to-peak or RMS; default peak");
      line.value("zero-pad", "K", "pad each segment to K times its length; default 1");
      line.flag("peak-hold", "keep the largest value of each line over the segments");
      line.flag("psd", "power spectral density instead of amplitudes");
      line.value("peaks", "N", "largest peaks listed; default 10");
      line.value("max-hz", "F", "highest frequency shown [Hz]; default Nyquist");
      declareRate(line);
      line.json();
    },
    &runSpectrum }
};
const CommandRegistrar kOrbit{
  { "orbit",
    "orbit of a probe pair, unfiltered or nx-filtered, with keyphasor marks",
    [](CommandLine& line)
    {
      declareLog(line);
      line.requiredValue("x", "C", "channel of the x probe");
      line.requiredValue("y", "C", "channel of the y probe");
      line.value("keyphasor", "C", "keyphasor channel (marks, speed, nx filter)");
      line.value("order", "N", "filter to the n x component (needs --keyphasor); default raw");
      declareProbeAngles(line);
      line.value("revolutions", "N", "revolutions of a raw orbit; default 5");
      line.value("samples", "N", "samples of a raw orbit (instead of --revolutions)");
      declareKeyphasorDetection(line);
      declareRate(line);
      line.json();
    },
    &runOrbit }
};
const CommandRegistrar kVectors{
  { "vectors",
    "nx vectors (amplitude, Bently phase lag) per channel from a keyphasor, or a processed "
    "vector table (1X/nX per speed and probe) read and written",
    [](CommandLine& line)
    {
      line.positional("LOG|TABLE",
                      "a rig log with a keyphasor, or a processed vector table (.csv)");
      line.value("keyphasor", "C", "keyphasor channel of the log (reads it as a raw log)");
      declareOption(line, twin::nxVectorOptionTable(), "orders");
      line.value("channels", "A,B", "the probe channels; default every channel but the keyphasor");
      declareOption(line, twin::nxVectorOptionTable(), "samples-per-rev");
      line.value("slow-roll-rpm", "R", "subtract the vectors at this speed (runout)");
      line.flag("per-revolution", "one vector per revolution instead of the average");
      declareKeyphasorDetection(line);
      declareRate(line);
      line.value("mapping",
                 "NAME|FILE.json",
                 "column mapping of a vector table (a shipped name or a mapping file); default "
                 "recognised from the header");
      line.value("probe", "P", "table: only this probe");
      line.value("order", "N", "table: only this order");
      line.flag("rows", "table: print every row");
      line.value("out", "TABLE.csv", "write the vectors as a RotorTwin vector table");
      line.json();
    },
    &runVectors,
    "Two forms: vectors LOG --keyphasor C ... measures the vectors of a raw log; vectors "
    "TABLE.csv [--mapping NAME|FILE.json] ... reads a processed vector table." }
};
const CommandRegistrar kDiagnose{
  { "diagnose",
    "fault findings (kind, evidence, confidence) from 1x/2x/3x, sub-synchronous lines, orbit and "
    "bearing envelope lines",
    [](CommandLine& line)
    {
      declareLog(line);
      line.value(
        "model", "MODEL", "compare the log with this rotor model instead (see diagnose-twin)");
      line.value("channel", "C", "diagnose only this channel; default every channel");
      line.value("rpm", "R", "shaft speed [rpm]; default from the keyphasor or the file");
      line.value("keyphasor", "C", "keyphasor channel; default the one the log names");
      line.value("bearing-geometry",
                 "balls,ball_d,pitch_d,angle",
                 "rolling bearing: ball count, ball and pitch diameters, contact angle [deg]");
      line.value("band", "LO,HI", "band of the bearing envelope [Hz]");
      line.value("x", "C", "x probe channel of an orbit check (with --y)");
      line.value("y", "C", "y probe channel of an orbit check (with --x)");
      declareProbeAngles(line);
      line.value("class", "I..IV", "ISO 10816-1 machine class of the zones; default I");
      line.value("zones", "AB,BC,CD", "zone boundaries [mm/s] instead of a class");
      declareKeyphasorDetection(line);
      declareRate(line);
      line.json();
    },
    &runDiagnose }
};

} // namespace

} // namespace rotortwin::cli
