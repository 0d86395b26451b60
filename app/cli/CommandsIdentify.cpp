/// `identify`: modal parameters from hammer tests. Reads one or more rig logs with
/// io::readRigLog; each log is an impact test (--force names the hammer channel), a free decay
/// (time channels, no force), an FRF (complex spectra) or a magnitude spectrum (then peak
/// picking and half-power only). Several logs of the same test count as repeated hits: every
/// mode is reported as mean and spread over the valid hits, invalid hits are listed with the
/// reason. The pipeline is the twin's (twin::identifyModes, shared with the Modal panel); this
/// file parses the options and prints. Prints a table, or with --json one document on stdout.
#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "OptionBinding.h"

#include "io/RigLogReader.h"
#include "twin/ModeIdentification.h"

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
namespace sig = rotortwin::signal;

ordered_json spreadJson(const sig::Spread& s)
{
  return { { "mean", jsonNumber(s.mean) },
           { "std", jsonNumber(s.standardDeviation) },
           { "min", jsonNumber(s.minimum) },
           { "max", jsonNumber(s.maximum) },
           { "count", s.count } };
}

int runIdentify(const Args& args)
{
  if (args.positionals().empty())
    throw UsageError("missing argument LOG");
  const bool json = args.flag("json");
  // Every option of the use case comes from its table (defaults, ranges, help); --channels,
  // --band (the two band rows in one) and --rate are the command line's own.
  twin::ModeIdentificationOptions opt;
  readOptions(args, twin::modeIdentificationOptionTable(), opt);
  if (args.value("channels"))
    opt.channels = splitList(*args.value("channels"));
  if (auto band = args.value("band"))
  {
    if (args.value("band-low") || args.value("band-high"))
      throw UsageError("give --band or --band-low and --band-high, not both");
    const auto colon = band->find(':');
    if (colon == std::string::npos)
      throw UsageError("--band must be LOW:HIGH in Hz (got '" + *band + "')");
    opt.bandLowHz = parseNumber(band->substr(0, colon), "--band low");
    opt.bandHighHz = parseNumber(band->substr(colon + 1), "--band high");
    if (!(opt.bandLowHz >= 0.0 && opt.bandHighHz > opt.bandLowHz))
      throw UsageError("--band needs 0 <= LOW < HIGH");
  }
  const bool mass = opt.massKg > 0.0;

  io::ReadOptions ro;
  ro.sampleRateHz = args.number("rate", 0.0);
  if (ro.sampleRateHz < 0.0)
    throw UsageError("--rate must be positive");
  ro.skipUnsupported = true;
  std::vector<io::RigLog> logs;
  for (const auto& path : args.positionals())
    logs.push_back(io::readRigLog(path, ro));

  twin::ModeIdentificationResult rep;
  try
  {
    rep = twin::identifyModes(logs, opt);
  }
  catch (const twin::OptionError& e)
  {
    throw UsageError(e.what());
  }
  const sig::ModalMethod method = rep.method;
  const twin::HammerInput kind = rep.input;
  const bool timeInput = kind == twin::HammerInput::Impact || kind == twin::HammerInput::FreeDecay;

  // Output.
  const auto& res = rep.test;
  if (json)
  {
    ordered_json doc;
    doc["command"] = "identify";
    doc["sources"] = rep.sources;
    doc["input"] = twin::toString(kind);
    doc["method"] = sig::toString(method);
    if (mass)
      doc["mass_kg"] = opt.massKg;
    ordered_json hits = ordered_json::array();
    for (std::size_t i = 0; i < res.hits.size(); ++i)
    {
      const auto& h = res.hits[i];
      ordered_json problems = ordered_json::array();
      for (auto p : h.hit.problems)
        problems.push_back(sig::toString(p));
      ordered_json hj = { { "hit", i + 1 },
                          { "source", rep.sources.at(h.record) },
                          { "valid", h.hit.valid() },
                          { "problems", problems } };
      if (timeInput)
      {
        hj["start_sample"] = h.hit.triggerSample;
        if (kind == twin::HammerInput::Impact)
          hj["force_peak"] = jsonNumber(h.hit.forcePeak);
      }
      hits.push_back(hj);
    }
    doc["hits"] = hits;
    doc["valid_hits"] = res.validHits;
    ordered_json channels = ordered_json::array();
    for (std::size_t c = 0; c < res.channels.size(); ++c)
    {
      const auto& ch = res.channels[c];
      ordered_json cj = { { "name", ch.name }, { "unit", ch.unit } };
      if (method == sig::ModalMethod::Lscf)
        cj["fit_error"] = jsonNumber(ch.fitError);
      ordered_json modes = ordered_json::array();
      for (std::size_t r = 0; r < ch.modes.size(); ++r)
      {
        const auto& m = ch.modes[r];
        const twin::IdentifiedModeRow& row = rep.rows[c][r];
        ordered_json mj = { { "mode", r + 1 },
                            { "frequency_hz", jsonNumber(row.frequencyHz) },
                            { "damping_ratio", jsonNumber(row.dampingRatio) } };
        mj["stiffness_n_per_m"] = jsonNumber(row.stiffnessNPerM); // null without --mass
        mj["damping_n_s_per_m"] = jsonNumber(row.dampingNsPerM);
        mj["amplitude"] = jsonNumber(row.amplitude);
        mj["unit"] = ch.amplitudeUnit;
        mj["phase_deg"] = jsonNumber(m.reference.phaseDeg);
        mj["spread"] = { { "frequency_hz", spreadJson(m.frequencyHz) },
                         { "damping_ratio", spreadJson(m.dampingRatio) },
                         { "amplitude", spreadJson(m.amplitude) } };
        ordered_json per = ordered_json::array();
        for (const auto& e : m.perHit)
          per.push_back({ { "frequency_hz", jsonNumber(e.frequencyHz) },
                          { "damping_ratio", jsonNumber(e.dampingRatio) },
                          { "amplitude", jsonNumber(e.amplitude) } });
        mj["hits"] = per;
        modes.push_back(mj);
      }
      cj["modes"] = modes;
      channels.push_back(cj);
    }
    doc["channels"] = channels;
    printJson(doc);
    return res.validHits > 0 ? 0 : 1;
  }

  std::cout << "identify: " << twin::toString(kind) << ", method " << sig::toString(method) << ", "
            << res.validHits << " of " << res.hits.size() << " hit(s) valid\n";
  if (timeInput)
    for (std::size_t i = 0; i < res.hits.size(); ++i)
    {
      const auto& h = res.hits[i];
      std::cout << "  hit " << i + 1 << "  " << rep.sources.at(h.record) << "  sample "
                << h.hit.triggerSample;
      if (kind == twin::HammerInput::Impact)
        std::cout << "  force peak " << fmt("%.4g", h.hit.forcePeak);
      std::cout << "  " << h.hit.describe() << "\n";
    }
  for (std::size_t c = 0; c < res.channels.size(); ++c)
  {
    const auto& ch = res.channels[c];
    std::cout << "\nchannel " << ch.name << (ch.unit.empty() ? "" : " [" + ch.unit + "]");
    if (method == sig::ModalMethod::Lscf)
      std::cout << "  (synthesised FRF error " << fmt("%.1f", 100.0 * ch.fitError) << " %)";
    std::cout << "\n  mode  frequency Hz (sd)       damping ratio (sd)     hits";
    if (mass)
      std::cout << "   stiffness N/m  damping N s/m";
    std::cout << "   amplitude [" << ch.amplitudeUnit << "]\n";
    if (ch.modes.empty())
      std::cout << "  (no mode found)\n";
    for (std::size_t r = 0; r < ch.modes.size(); ++r)
    {
      const auto& m = ch.modes[r];
      const twin::IdentifiedModeRow& row = rep.rows[c][r];
      char line[256];
      std::snprintf(line,
                    sizeof line,
                    "  %4zu  %10s (%8s)  %10s (%9s)  %4zu",
                    r + 1,
                    fmt("%.4f", row.frequencyHz).c_str(),
                    fmt("%.4f", m.frequencyHz.standardDeviation).c_str(),
                    fmt("%.5f", row.dampingRatio).c_str(),
                    fmt("%.5f", m.dampingRatio.standardDeviation).c_str(),
                    m.frequencyHz.count);
      std::cout << line;
      if (mass)
      {
        std::snprintf(line,
                      sizeof line,
                      "  %13s  %13s",
                      fmt("%.5g", row.stiffnessNPerM).c_str(),
                      fmt("%.5g", row.dampingNsPerM).c_str());
        std::cout << line;
      }
      std::cout << "   " << fmt("%.4g", row.amplitude) << "\n";
    }
  }
  return res.validHits > 0 ? 0 : 1;
}

const CommandRegistrar kIdentify{
  { "identify",
    "natural frequencies and damping from hammer tests, decays, FRFs or spectra (mean and "
    "spread over hits; k = wn^2 m and c = 2 m zeta wn with --mass)",
    [](CommandLine& line)
    {
      line.positional("LOG",
                      "hammer tests, free decays, FRFs or spectra; several logs of one test "
                      "count as repeated hits",
                      Arity::OneOrMore);
      declareOptions(line, twin::modeIdentificationOptionTable());
      line.value("channels", "A,B", "response channels; default every channel but the force");
      line.value("band", "LO:HI", "frequency band searched [Hz], low and high end in one");
      line.value("rate", "HZ", "sample rate [Hz] for a log that does not store one");
      line.json();
    },
    &runIdentify }
};

} // namespace

} // namespace rotortwin::cli
