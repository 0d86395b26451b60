#include "twin/ModeIdentification.h"

#include "signal/modal/FrfEstimator.h"
#include "signal/modal/ModalResult.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

namespace rotortwin::twin
{

namespace sig = rotortwin::signal;

const OptionTable<ModeIdentificationOptions>& modeIdentificationOptionTable()
{
  using O = ModeIdentificationOptions;
  static const OptionTable<O> table{
    { "force",
      "Force channel",
      "the hammer's force channel (an impact test)",
      "",
      &O::forceChannel },
    { .name = "method",
      .label = "Method",
      .help = "peak, halfpower, logdec, fit or lscf; empty = what the data supports best",
      .unit = "",
      .member = &O::method,
      .choices = "peak|halfpower|logdec|fit|lscf" },
    { "band-low", "Band low", "lower end of the band searched", "Hz", &O::bandLowHz, 0.0, 1e6 },
    { "band-high",
      "Band high",
      "upper end of the band searched; 0 = up to the last line",
      "Hz",
      &O::bandHighHz,
      0.0,
      1e6 },
    { "modes", "Modes", "modes at most, the strongest", "", &O::maxModes, 1, 100 },
    { "prominence",
      "Prominence",
      "how far a peak must stand out",
      "dB",
      &O::prominenceDb,
      0.0,
      200.0 },
    { "tau",
      "Exponential window",
      "time constant of an exponential window; 0 = none",
      "s",
      &O::exponentialTauS,
      0.0,
      1e6 },
    { "min-force",
      "Smallest force peak",
      "smallest force peak that counts as a hit; 0 = automatic",
      "",
      &O::minForcePeak,
      0.0,
      std::numeric_limits<double>::infinity() },
    { "record",
      "Record length",
      "record length after each hit; 0 = to the next hit",
      "s",
      &O::recordLengthS,
      0.0,
      1e6 },
    { "mass",
      "Mass",
      "modal mass for k = (2 pi fn)^2 m and c = 2 m zeta (2 pi fn); 0 = not reported",
      "kg",
      &O::massKg,
      0.0,
      1e9 },
  };
  return table;
}

std::string toString(HammerInput input)
{
  switch (input)
  {
    case HammerInput::Impact:
      return "impact";
    case HammerInput::FreeDecay:
      return "free_decay";
    case HammerInput::Frf:
      return "frf";
    case HammerInput::MagnitudeSpectrum:
      return "magnitude_spectrum";
  }
  return "unknown";
}

namespace
{

/// The values of a spectrum as identifyFromSpectrum takes them: complex as stored, a magnitude
/// spectrum linear (dB converted, |x| of a stored real).
std::vector<std::complex<double>> spectrumValues(const io::SpectrumChannel& s)
{
  std::vector<std::complex<double>> values = s.values;
  if (s.magnitudeOnly && s.decibel)
    for (auto& v : values)
      v = std::pow(10.0, v.real() / 20.0);
  else if (s.magnitudeOnly)
    for (auto& v : values)
      v = std::abs(v.real());
  return values;
}

/// |values| within [low, high] (high 0: to the end), for a plot.
void bandMagnitude(const std::vector<double>& f,
                   const std::vector<std::complex<double>>& values,
                   double low,
                   double high,
                   ChannelView& view)
{
  for (std::size_t k = 0; k < f.size() && k < values.size(); ++k)
    if (f[k] >= low && (high <= 0.0 || f[k] <= high))
    {
      view.frequencyHz.push_back(f[k]);
      view.magnitude.push_back(std::abs(values[k]));
    }
}

/// Frequency-domain input: one "hit" per log, channels are spectra.
void identifySpectra(const std::vector<const io::RigLog*>& logs,
                     const std::vector<std::string>& wanted,
                     const sig::IdentificationOptions& ident,
                     double tolerance,
                     const JobControl& control,
                     ModeIdentificationResult& out)
{
  const io::RigLog& first = *logs.front();
  std::vector<std::string> names = wanted;
  if (names.empty())
    for (const auto& s : first.spectra)
      names.push_back(s.name);
  bool magnitude = false;
  for (const auto& n : names)
  {
    const auto* s = first.findSpectrum(n);
    if (!s)
      throw std::invalid_argument(first.sourcePath + ": no spectrum or channel '" + n + "'");
    magnitude = magnitude || s->magnitudeOnly;
  }
  out.input = magnitude ? HammerInput::MagnitudeSpectrum : HammerInput::Frf;
  if (magnitude && ident.method == sig::ModalMethod::Lscf)
    throw std::invalid_argument(first.sourcePath +
                                ": a magnitude-only spectrum has no phase; use the method peak or "
                                "halfpower");
  for (std::size_t l = 0; l < logs.size(); ++l)
    out.test.hits.push_back({ l, sig::Hit{} });
  out.test.validHits = logs.size();
  for (std::size_t c = 0; c < names.size(); ++c)
  {
    control.checkCancel();
    const std::string& n = names[c];
    sig::ChannelModes ch;
    ch.name = n;
    ch.unit = first.findSpectrum(n)->unit;
    ch.amplitudeUnit = ch.unit;
    std::vector<std::vector<sig::ModeEstimate>> perLog;
    std::vector<sig::ModeEstimate> reference;
    ChannelView view;
    view.name = n;
    for (const io::RigLog* log : logs)
    {
      const auto* s = log->findSpectrum(n);
      if (!s)
        throw std::invalid_argument(log->sourcePath + ": no spectrum '" + n + "'");
      const auto values = spectrumValues(*s);
      auto id = sig::identifyFromSpectrum(s->frequencyHz, values, s->magnitudeOnly, ident);
      if (log == logs.front())
      {
        reference = id.modes;
        ch.fitError = id.fitError;
        bandMagnitude(s->frequencyHz, values, id.lowHz, id.highHz, view);
        view.diagram = std::move(id.diagram);
      }
      perLog.push_back(id.modes);
    }
    ch.modes = sig::summariseOverHits(perLog, reference, tolerance);
    out.test.channels.push_back(std::move(ch));
    out.views.push_back(std::move(view));
    control.report(static_cast<double>(c + 1) / static_cast<double>(names.size()));
  }
}

/// Time input: hammer-test records (impact with a force channel, or free decays).
void identifyTimeRecords(const std::vector<const io::RigLog*>& logs,
                         const std::vector<std::string>& wanted,
                         const ModeIdentificationOptions& options,
                         const sig::HammerTestOptions& hammer,
                         ModeIdentificationResult& out)
{
  std::vector<sig::HammerTestRecord> records;
  const bool impact = !options.forceChannel.empty();
  out.input = impact ? HammerInput::Impact : HammerInput::FreeDecay;
  for (const io::RigLog* logPointer : logs)
  {
    const io::RigLog& log = *logPointer;
    if (log.channels.empty())
      throw std::invalid_argument(log.sourcePath + ": no time channels");
    sig::HammerTestRecord rec;
    rec.source = log.sourcePath;
    double rate = 0.0;
    const io::Channel* f = nullptr;
    if (impact)
    {
      f = log.find(options.forceChannel);
      if (!f)
        throw std::invalid_argument(log.sourcePath + ": no force channel '" + options.forceChannel +
                                    "'");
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
      throw std::invalid_argument(log.sourcePath + ": no response channel besides the force");
    for (const auto& n : names)
    {
      const io::Channel* c = log.find(n);
      if (!c)
        throw std::invalid_argument(log.sourcePath + ": no channel '" + n + "'");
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
  out.test = sig::analyseHammerTest(records, hammer);
  // What was looked at, for a plot: the spectrum of each response of the first record from its
  // start (signal::decaySpectrum) over the band.
  const auto& first = records.front();
  const double low = hammer.identification.minFrequencyHz,
               high = hammer.identification.maxFrequencyHz;
  for (const auto& response : first.responses)
  {
    ChannelView view;
    view.name = response.name;
    const auto est = sig::decaySpectrum(response.samples, first.sampleRateHz);
    bandMagnitude(est.frequencyHz, est.h1, low, high, view);
    out.views.push_back(std::move(view));
  }
}

/// Mean over hits where any hit showed the mode, else the reference value.
double meanOr(const sig::Spread& s, double fallback)
{
  return s.count > 0 ? s.mean : fallback;
}

} // namespace

ModeIdentificationResult identifyModes(const std::vector<io::RigLog>& logs,
                                       const ModeIdentificationOptions& options,
                                       const JobControl& control)
{
  std::vector<const io::RigLog*> pointers;
  for (const auto& log : logs)
    pointers.push_back(&log);
  return identifyModes(pointers, options, control);
}

ModeIdentificationResult identifyModes(const std::vector<const io::RigLog*>& logs,
                                       const ModeIdentificationOptions& options,
                                       const JobControl& control)
{
  checkOptions(options, modeIdentificationOptionTable());
  if (logs.empty() || std::find(logs.begin(), logs.end(), nullptr) != logs.end())
    throw std::invalid_argument("no hammer-test log given");
  if (options.bandHighHz > 0.0 && !(options.bandHighHz > options.bandLowHz))
    throw OptionError("Band high: must be above the band's low end");

  ModeIdentificationResult out;
  out.massKg = options.massKg;
  for (const io::RigLog* log : logs)
    out.sources.push_back(log->sourcePath);

  sig::HammerTestOptions hammer;
  auto& ident = hammer.identification;
  ident.minFrequencyHz = options.bandLowHz;
  ident.maxFrequencyHz = options.bandHighHz;
  ident.maxModes = static_cast<std::size_t>(options.maxModes);
  ident.minProminenceDb = options.prominenceDb;
  hammer.exponentialTauS = options.exponentialTauS;
  hammer.hits.minForcePeak = options.minForcePeak;
  hammer.hits.recordLengthS = options.recordLengthS;

  const io::RigLog& log = *logs.front();
  const std::vector<std::string>& wanted = options.channels;
  const bool timeData = !log.channels.empty() && log.spectra.empty();
  const bool useSpectra =
    !timeData && !log.spectra.empty() && (wanted.empty() || log.findSpectrum(wanted.front()));
  // Rank modes by the displacement they contribute (accelerometer data would otherwise keep the
  // highest modes): from the unit of the first channel used.
  {
    std::string unit;
    if (useSpectra)
      unit = wanted.empty() ? log.spectra.front().unit : log.findSpectrum(wanted.front())->unit;
    else if (const io::Channel* c = wanted.empty() ? nullptr : log.find(wanted.front()))
      unit = c->unit;
    else
      for (std::size_t i = 0; i < log.channels.size() && unit.empty(); ++i)
        if (log.keyphasorChannel != i &&
            (options.forceChannel.empty() || log.channels[i].name != options.forceChannel))
          unit = log.channels[i].unit;
    ident.rankingDerivativeOrder = sig::rankingDerivativeOrderOfUnit(unit);
  }
  // Method: the one asked for, else what the data supports best.
  if (!options.method.empty())
  {
    try
    {
      ident.method = sig::parseModalMethod(options.method);
    }
    catch (const std::invalid_argument& e)
    {
      throw OptionError(std::string("Method: ") + e.what());
    }
  }
  else if (useSpectra)
  {
    bool magnitude = false;
    for (const auto& s : log.spectra)
      magnitude = magnitude || s.magnitudeOnly;
    ident.method = magnitude ? sig::ModalMethod::HalfPower : sig::ModalMethod::Lscf;
  }
  else
    ident.method =
      options.forceChannel.empty() ? sig::ModalMethod::LogDecrement : sig::ModalMethod::Lscf;
  out.method = ident.method;

  if (useSpectra)
  {
    if (!options.forceChannel.empty())
      throw std::invalid_argument(log.sourcePath + " holds spectra; a force channel needs time "
                                                   "channels");
    if (!sig::isFrequencyDomain(ident.method))
      throw std::invalid_argument(log.sourcePath + " holds spectra; method '" +
                                  sig::toString(ident.method) + "' needs a time record");
    identifySpectra(logs, wanted, ident, hammer.modeMatchTolerance, control, out);
  }
  else
  {
    control.checkCancel();
    identifyTimeRecords(logs, wanted, options, hammer, out);
    control.report(1.0);
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& ch : out.test.channels)
  {
    std::vector<IdentifiedModeRow> rows;
    for (const auto& m : ch.modes)
    {
      IdentifiedModeRow row;
      row.frequencyHz = meanOr(m.frequencyHz, m.reference.frequencyHz);
      row.dampingRatio = meanOr(m.dampingRatio, m.reference.dampingRatio);
      row.amplitude = meanOr(m.amplitude, m.reference.amplitude);
      row.stiffnessNPerM = nan;
      row.dampingNsPerM = nan;
      if (options.massKg > 0.0 && std::isfinite(row.frequencyHz) && row.frequencyHz > 0.0)
      {
        const auto eq = sig::equivalentSdof(row.frequencyHz, row.dampingRatio, options.massKg);
        row.stiffnessNPerM = eq.stiffnessNPerM;
        row.dampingNsPerM = eq.dampingNsPerM; // NaN without a damping ratio
      }
      rows.push_back(row);
    }
    out.rows.push_back(std::move(rows));
  }
  return out;
}

} // namespace rotortwin::twin
