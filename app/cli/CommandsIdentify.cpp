/// `identify`: modal parameters from hammer tests. Reads one or more rig logs with
/// io::readRigLog; each log is an impact test (--force names the hammer channel), a free decay
/// (time channels, no force), an FRF (complex spectra) or a magnitude spectrum (then peak
/// picking and half-power only). Several logs of the same test count as repeated hits: every
/// mode is reported as mean and spread over the valid hits, invalid hits are listed with the
/// reason. Prints a table, or with --json one document on stdout.
#include "CommandRegistry.h"

#include "io/RigLogReader.h"
#include "signal/modal/HammerTestAnalysis.h"
#include "signal/modal/ModalIdentification.h"
#include "signal/modal/ModalResult.h"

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

ordered_json number(double v)
{
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

std::string fmt(const char* format, double v)
{
  if (!std::isfinite(v))
    return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

enum class InputKind
{
  Impact,
  FreeDecay,
  Frf,
  MagnitudeSpectrum
};

std::string toString(InputKind k)
{
  switch (k)
  {
    case InputKind::Impact:
      return "impact";
    case InputKind::FreeDecay:
      return "free_decay";
    case InputKind::Frf:
      return "frf";
    case InputKind::MagnitudeSpectrum:
      return "magnitude_spectrum";
  }
  return "unknown";
}

ordered_json spreadJson(const sig::Spread& s)
{
  return { { "mean", number(s.mean) },
           { "std", number(s.standardDeviation) },
           { "min", number(s.minimum) },
           { "max", number(s.maximum) },
           { "count", s.count } };
}

/// Mean over hits where any hit showed the mode, else the reference value.
double meanOr(const sig::Spread& s, double fallback)
{
  return s.count > 0 ? s.mean : fallback;
}

struct Report
{
  InputKind kind = InputKind::FreeDecay;
  std::vector<std::string> sources;
  sig::HammerTestResult result;
};

/// Frequency-domain input: one "hit" per log, channels are spectra.
Report identifySpectra(const std::vector<io::RigLog>& logs,
                       const std::vector<std::string>& wanted,
                       const sig::IdentificationOptions& ident,
                       double tolerance)
{
  Report rep;
  const auto& first = logs.front();
  std::vector<std::string> names = wanted;
  if (names.empty())
    for (const auto& s : first.spectra)
      names.push_back(s.name);
  bool magnitude = false;
  for (const auto& n : names)
  {
    const auto* s = first.findSpectrum(n);
    if (!s)
      throw UsageError(first.sourcePath + ": no spectrum or channel '" + n + "'");
    magnitude = magnitude || s->magnitudeOnly;
  }
  rep.kind = magnitude ? InputKind::MagnitudeSpectrum : InputKind::Frf;
  if (magnitude && ident.method == sig::ModalMethod::Lscf)
    throw UsageError(first.sourcePath +
                     ": a magnitude-only spectrum has no phase; use --method peak or halfpower");
  for (std::size_t l = 0; l < logs.size(); ++l)
    rep.result.hits.push_back({ l, sig::Hit{} });
  rep.result.validHits = logs.size();
  for (const auto& n : names)
  {
    sig::ChannelModes ch;
    ch.name = n;
    ch.unit = first.findSpectrum(n)->unit;
    ch.amplitudeUnit = ch.unit;
    std::vector<std::vector<sig::ModeEstimate>> perLog;
    std::vector<sig::ModeEstimate> reference;
    for (const auto& log : logs)
    {
      const auto* s = log.findSpectrum(n);
      if (!s)
        throw UsageError(log.sourcePath + ": no spectrum '" + n + "'");
      std::vector<std::complex<double>> values = s->values;
      if (s->magnitudeOnly && s->decibel)
        for (auto& v : values)
          v = std::pow(10.0, v.real() / 20.0);
      else if (s->magnitudeOnly)
        for (auto& v : values)
          v = std::abs(v.real());
      const auto id = sig::identifyFromSpectrum(s->frequencyHz, values, s->magnitudeOnly, ident);
      if (&log == &logs.front())
      {
        reference = id.modes;
        ch.fitError = id.fitError;
      }
      perLog.push_back(id.modes);
    }
    ch.modes = sig::summariseOverHits(perLog, reference, tolerance);
    rep.result.channels.push_back(std::move(ch));
  }
  return rep;
}

int runIdentify(const Args& args)
{
  if (args.positionals().empty())
    throw UsageError("missing argument LOG");
  const bool json = args.flag("json");
  const std::optional<double> mass =
    args.value("mass") ? std::optional<double>(args.number("mass", 0.0)) : std::nullopt;
  if (mass && !(*mass > 0.0))
    throw UsageError("--mass must be a positive mass in kg");
  const std::vector<std::string> wanted =
    args.value("channels") ? splitList(*args.value("channels")) : std::vector<std::string>{};

  io::ReadOptions ro;
  ro.sampleRateHz = args.number("rate", 0.0);
  if (ro.sampleRateHz < 0.0)
    throw UsageError("--rate must be positive");
  ro.skipUnsupported = true;
  std::vector<io::RigLog> logs;
  for (const auto& path : args.positionals())
    logs.push_back(io::readRigLog(path, ro));

  sig::HammerTestOptions opt;
  auto& ident = opt.identification;
  if (auto band = args.value("band"))
  {
    const auto colon = band->find(':');
    if (colon == std::string::npos)
      throw UsageError("--band must be LOW:HIGH in Hz (got '" + *band + "')");
    ident.minFrequencyHz = parseNumber(band->substr(0, colon), "--band low");
    ident.maxFrequencyHz = parseNumber(band->substr(colon + 1), "--band high");
    if (!(ident.minFrequencyHz >= 0.0 && ident.maxFrequencyHz > ident.minFrequencyHz))
      throw UsageError("--band needs 0 <= LOW < HIGH");
  }
  const double modes = args.number("modes", 8.0);
  if (!(modes >= 1.0 && modes <= 100.0))
    throw UsageError("--modes must be between 1 and 100");
  ident.maxModes = static_cast<std::size_t>(modes);
  ident.minProminenceDb = args.number("prominence", 10.0);
  opt.exponentialTauS = args.number("tau", 0.0);
  if (opt.exponentialTauS < 0.0)
    throw UsageError("--tau must be a positive time constant in s");
  opt.hits.minForcePeak = args.number("min-force", 0.0);
  opt.hits.recordLengthS = args.number("record", 0.0);

  const bool timeData = !logs.front().channels.empty() && logs.front().spectra.empty();
  const bool useSpectra = !timeData && !logs.front().spectra.empty() &&
                          (wanted.empty() || logs.front().findSpectrum(wanted.front()));
  // Rank modes by the displacement they contribute (accelerometer data would otherwise keep the
  // highest modes): from the unit of the first channel used.
  {
    const auto& log = logs.front();
    std::string unit;
    if (useSpectra)
      unit = wanted.empty() ? log.spectra.front().unit : log.findSpectrum(wanted.front())->unit;
    else if (const io::Channel* c = wanted.empty() ? nullptr : log.find(wanted.front()))
      unit = c->unit;
    else
      for (std::size_t i = 0; i < log.channels.size() && unit.empty(); ++i)
        if (log.keyphasorChannel != i &&
            (!args.value("force") || log.channels[i].name != *args.value("force")))
          unit = log.channels[i].unit;
    ident.rankingDerivativeOrder = sig::rankingDerivativeOrderOfUnit(unit);
  }
  // Default method: what the data supports best.
  if (auto m = args.value("method"))
  {
    try
    {
      ident.method = sig::parseModalMethod(*m);
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
  }
  else if (useSpectra)
  {
    bool magnitude = false;
    for (const auto& s : logs.front().spectra)
      magnitude = magnitude || s.magnitudeOnly;
    ident.method = magnitude ? sig::ModalMethod::HalfPower : sig::ModalMethod::Lscf;
  }
  else
    ident.method = args.value("force") ? sig::ModalMethod::Lscf : sig::ModalMethod::LogDecrement;

  Report rep;
  for (const auto& log : logs)
    rep.sources.push_back(log.sourcePath);
  if (useSpectra)
  {
    if (args.value("force"))
      throw UsageError(logs.front().sourcePath + " holds spectra; --force needs time channels");
    if (!sig::isFrequencyDomain(ident.method))
      throw UsageError(logs.front().sourcePath + " holds spectra; method '" +
                       sig::toString(ident.method) + "' needs a time record");
    const auto sources = rep.sources;
    rep = identifySpectra(logs, wanted, ident, opt.modeMatchTolerance);
    rep.sources = sources;
  }
  else
  {
    std::vector<sig::HammerTestRecord> records;
    const auto force = args.value("force");
    rep.kind = force ? InputKind::Impact : InputKind::FreeDecay;
    for (const auto& log : logs)
    {
      if (log.channels.empty())
        throw UsageError(log.sourcePath + ": no time channels");
      sig::HammerTestRecord rec;
      rec.source = log.sourcePath;
      double rate = 0.0;
      const io::Channel* f = nullptr;
      if (force)
      {
        f = log.find(*force);
        if (!f)
          throw UsageError(log.sourcePath + ": no force channel '" + *force + "'");
        rec.force = f->samples;
        rec.forceUnit = f->unit;
        rate = f->sampleRateHz;
      }
      std::vector<std::string> names = wanted;
      if (names.empty())
        for (std::size_t i = 0; i < log.channels.size(); ++i)
          if (&log.channels[i] != f && log.keyphasorChannel != i)
            names.push_back(log.channels[i].name);
      if (names.empty())
        throw UsageError(log.sourcePath + ": no response channel besides the force");
      for (const auto& n : names)
      {
        const io::Channel* c = log.find(n);
        if (!c)
          throw UsageError(log.sourcePath + ": no channel '" + n + "'");
        if (rate == 0.0)
          rate = c->sampleRateHz;
        if (std::abs(c->sampleRateHz - rate) > 1e-9 * rate)
          throw std::runtime_error(log.sourcePath + ": channel '" + n +
                                   "' has a different sample rate from the others");
        rec.responses.push_back({ c->name, c->unit, c->samples });
      }
      if (!(rate > 0.0))
        throw std::runtime_error(log.sourcePath + ": no sample rate");
      rec.sampleRateHz = rate;
      records.push_back(std::move(rec));
    }
    rep.result = sig::analyseHammerTest(records, opt);
  }

  // Output.
  const auto& res = rep.result;
  if (json)
  {
    ordered_json doc;
    doc["command"] = "identify";
    doc["sources"] = rep.sources;
    doc["input"] = toString(rep.kind);
    doc["method"] = sig::toString(ident.method);
    if (mass)
      doc["mass_kg"] = *mass;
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
      if (rep.kind == InputKind::Impact || rep.kind == InputKind::FreeDecay)
      {
        hj["start_sample"] = h.hit.triggerSample;
        if (rep.kind == InputKind::Impact)
          hj["force_peak"] = number(h.hit.forcePeak);
      }
      hits.push_back(hj);
    }
    doc["hits"] = hits;
    doc["valid_hits"] = res.validHits;
    ordered_json channels = ordered_json::array();
    for (const auto& ch : res.channels)
    {
      ordered_json cj = { { "name", ch.name }, { "unit", ch.unit } };
      if (ident.method == sig::ModalMethod::Lscf)
        cj["fit_error"] = number(ch.fitError);
      ordered_json modes = ordered_json::array();
      for (std::size_t r = 0; r < ch.modes.size(); ++r)
      {
        const auto& m = ch.modes[r];
        const double f = meanOr(m.frequencyHz, m.reference.frequencyHz);
        const double z = meanOr(m.dampingRatio, m.reference.dampingRatio);
        ordered_json mj = { { "mode", r + 1 },
                            { "frequency_hz", number(f) },
                            { "damping_ratio", number(z) } };
        if (mass)
        {
          const auto eq = sig::equivalentSdof(f, z, *mass);
          mj["stiffness_n_per_m"] = number(eq.stiffnessNPerM);
          mj["damping_n_s_per_m"] = number(eq.dampingNsPerM);
        }
        else
        {
          mj["stiffness_n_per_m"] = nullptr;
          mj["damping_n_s_per_m"] = nullptr;
        }
        mj["amplitude"] = number(meanOr(m.amplitude, m.reference.amplitude));
        mj["unit"] = ch.amplitudeUnit;
        mj["phase_deg"] = number(m.reference.phaseDeg);
        mj["spread"] = { { "frequency_hz", spreadJson(m.frequencyHz) },
                         { "damping_ratio", spreadJson(m.dampingRatio) },
                         { "amplitude", spreadJson(m.amplitude) } };
        ordered_json per = ordered_json::array();
        for (const auto& e : m.perHit)
          per.push_back({ { "frequency_hz", number(e.frequencyHz) },
                          { "damping_ratio", number(e.dampingRatio) },
                          { "amplitude", number(e.amplitude) } });
        mj["hits"] = per;
        modes.push_back(mj);
      }
      cj["modes"] = modes;
      channels.push_back(cj);
    }
    doc["channels"] = channels;
    std::cout << doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return res.validHits > 0 ? 0 : 1;
  }

  std::cout << "identify: " << toString(rep.kind) << ", method " << sig::toString(ident.method)
            << ", " << res.validHits << " of " << res.hits.size() << " hit(s) valid\n";
  if (rep.kind == InputKind::Impact || rep.kind == InputKind::FreeDecay)
    for (std::size_t i = 0; i < res.hits.size(); ++i)
    {
      const auto& h = res.hits[i];
      std::cout << "  hit " << i + 1 << "  " << rep.sources.at(h.record) << "  sample "
                << h.hit.triggerSample;
      if (rep.kind == InputKind::Impact)
        std::cout << "  force peak " << fmt("%.4g", h.hit.forcePeak);
      std::cout << "  " << h.hit.describe() << "\n";
    }
  for (const auto& ch : res.channels)
  {
    std::cout << "\nchannel " << ch.name << (ch.unit.empty() ? "" : " [" + ch.unit + "]");
    if (ident.method == sig::ModalMethod::Lscf)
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
      const double f = meanOr(m.frequencyHz, m.reference.frequencyHz);
      const double z = meanOr(m.dampingRatio, m.reference.dampingRatio);
      char line[256];
      std::snprintf(line,
                    sizeof line,
                    "  %4zu  %10s (%8s)  %10s (%9s)  %4zu",
                    r + 1,
                    fmt("%.4f", f).c_str(),
                    fmt("%.4f", m.frequencyHz.standardDeviation).c_str(),
                    fmt("%.5f", z).c_str(),
                    fmt("%.5f", m.dampingRatio.standardDeviation).c_str(),
                    m.frequencyHz.count);
      std::cout << line;
      if (mass)
      {
        const auto eq = sig::equivalentSdof(f, z, *mass);
        std::snprintf(line,
                      sizeof line,
                      "  %13s  %13s",
                      fmt("%.5g", eq.stiffnessNPerM).c_str(),
                      fmt("%.5g", eq.dampingNsPerM).c_str());
        std::cout << line;
      }
      std::cout << "   " << fmt("%.4g", meanOr(m.amplitude, m.reference.amplitude)) << "\n";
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
      line.value("mass", "KG", "modal mass [kg]: also report k = wn^2 m and c = 2 m zeta wn");
      line.value("channels", "A,B", "response channels; default every channel but the force");
      line.value("force", "C", "the hammer's force channel (an impact test)");
      line.value("method",
                 "peak|halfpower|logdec|fit|lscf",
                 "identification method; default what the data supports best");
      line.value("band", "LO:HI", "frequency band searched [Hz]");
      line.value("modes", "N", "modes at most, 1 to 100; default 8");
      line.value("tau", "S", "time constant of an exponential window [s]; default none");
      line.value("min-force", "N", "smallest force peak that counts as a hit");
      line.value("record", "S", "record length after each hit [s]; default to the next hit");
      line.value("prominence", "DB", "how far a peak must stand out [dB]; default 10");
      line.value("rate", "HZ", "sample rate [Hz] for a log that does not store one");
      line.json();
    },
    &runIdentify }
};

} // namespace

} // namespace rotortwin::cli
