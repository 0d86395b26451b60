#include "twin/TwinDiagnosis.h"

#include "core/Conventions.h"
#include "signal/BearingDiagnosis.h"
#include "signal/ProbePair.h"
#include "sim/faults/FaultModel.h"
#include "twin/ProbeStations.h"
#include "twin/ResidualFindings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotortwin::twin
{
namespace
{
bool finite(std::complex<double> z)
{
  return std::isfinite(z.real()) && std::isfinite(z.imag());
}

std::string fixed(double v, int digits)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// The monitor's record of a measurement: a probe the log lacks takes the twin's value (no
/// evidence either way) and is named in `notes` once.
sim::faults::NxRecord recordOf(const NxVectorResult& v, const sim::faults::NxRecord& twin)
{
  sim::faults::NxRecord r;
  r.speedRpm = v.speedRpm;
  for (std::size_t p = 0; p < v.probes.size(); ++p)
  {
    std::vector<std::complex<double>> row = v.probes[p].phasorM;
    for (std::size_t o = 0; o < row.size(); ++o)
      if (!finite(row[o]))
        row[o] = twin.value[p][o];
    r.value.push_back(row);
  }
  return r;
}

/// Spectral rules on each channel, in order; a channel the rules cannot take is named in the
/// notes and left out.
void spectralRules(const std::vector<const io::Channel*>& channels,
                   signal::DiagnosisOptions o,
                   const JobControl& job,
                   double progressFrom,
                   double progressTo,
                   TwinDiagnosisResult& out)
{
  for (std::size_t i = 0; i < channels.size(); ++i)
  {
    job.checkCancel();
    const io::Channel* c = channels[i];
    o.channel = c->name;
    o.unit = c->unit;
    try
    {
      const signal::ChannelDiagnosis d = signal::diagnoseChannel(c->samples, c->sampleRateHz, o);
      for (const auto& f : d.findings)
        out.findings.push_back({ f,
                                 f.kind.rfind("bearing_", 0) == 0 ? FindingSource::BearingEnvelope
                                                                  : FindingSource::Spectrum });
      ChannelRuleSummary s;
      s.channel = c->name;
      s.zone = d.zone;
      s.rmsVelocityMmPerS = d.rmsVelocityMmPerS;
      if (d.bearing)
        s.envelopeBand = d.bearing->band;
      out.channels.push_back(s);
      if (d.zone && d.rmsVelocityMmPerS)
        out.notes.push_back(c->name + ": ISO 10816-1 zone " + signal::toString(*d.zone) + " (" +
                            fixed(*d.rmsVelocityMmPerS, 2) + " mm/s RMS)");
      if (d.bearing)
        out.notes.push_back(c->name + ": envelope band " + fixed(d.bearing->band.lowHz, 0) + "-" +
                            fixed(d.bearing->band.highHz, 0) + " Hz");
    }
    catch (const std::invalid_argument& e)
    {
      out.notes.push_back(c->name + ": " + e.what());
    }
    job.report(progressFrom +
               (progressTo - progressFrom) * double(i + 1) / double(channels.size()));
  }
}

bool usable(const io::Channel* c)
{
  return c != nullptr && c->samples.size() >= 2 && c->sampleRateHz > 0.0;
}

bool hasKeyphasor(const io::RigLog& log, const NxVectorOptions& o)
{
  return !o.keyphasorChannel.empty() ||
         (log.keyphasorChannel && *log.keyphasorChannel < log.channels.size());
}

std::optional<signal::BearingGeometry> bearingOf(const TwinDiagnosisOptions& options)
{
  if (options.bearingElements <= 0)
    return std::nullopt;
  const signal::BearingGeometry g{ options.bearingElements,
                                   options.bearingElementDiameter,
                                   options.bearingPitchDiameter,
                                   options.bearingContactAngleDeg };
  signal::defectOrders(g); // throws naming the impossible field
  return g;
}

/// The speed without a keyphasor: entered, else stated by the file; source in words.
std::pair<double, std::string> speedWithoutKeyphasor(const io::RigLog& log, double enteredRpm)
{
  if (enteredRpm > 0.0)
    return { enteredRpm, "entered" };
  const auto [stated, variable] = statedSpeedRpm(log);
  return { stated, stated > 0.0 ? "file variable " + variable : std::string() };
}
} // namespace

void checkDiagnosisInput(const TwinDiagnosisInput& input, const TwinDiagnosisOptions& options)
{
  if (input.log == nullptr || input.rotor == nullptr)
    throw std::invalid_argument("diagnosis: a log and a model are required");
  checkOptions(options, twinDiagnosisOptionTable());
  checkOptions(options.vectors, nxVectorOptionTable());
  const auto bearing = bearingOf(options);
  const io::RigLog& log = *input.log;
  const std::string name = input.logName.empty() ? log.sourcePath : input.logName;
  if (hasKeyphasor(log, options.vectors))
    return;
  bool anyProbe = false;
  for (const auto& p : input.rotor->probes)
  {
    anyProbe = anyProbe || usable(log.find(p.name));
    for (const auto& m : input.mapping)
      anyProbe = anyProbe || (m.probe == p.name && usable(log.find(m.channel)));
  }
  if (!anyProbe && !bearing)
    throw std::runtime_error(name + " has no keyphasor and no channel of a model probe to "
                                    "compare with the twin. Without a keyphasor a bearing "
                                    "diagnosis still runs: give the bearing's geometry and the "
                                    "shaft speed.");
  if (!(speedWithoutKeyphasor(log, options.vectors.speedRpm).first > 0.0))
    throw std::runtime_error("Shaft speed: " + name +
                             " has no keyphasor and states no speed; give the shaft speed in rpm.");
}

const char* toString(FindingSource s)
{
  switch (s)
  {
    case FindingSource::TwinResidual:
      return "twin residual";
    case FindingSource::Spectrum:
      return "spectrum";
    case FindingSource::BearingEnvelope:
      return "bearing envelope";
    case FindingSource::ProbePair:
      return "orbit / full spectrum";
  }
  return "";
}

const OptionTable<TwinDiagnosisOptions>& twinDiagnosisOptionTable()
{
  using O = TwinDiagnosisOptions;
  static const OptionTable<O> table{
    { "threshold-percent",
      "Residual threshold",
      "without a reference log: a residual above this share of the twin's amplitude (at least "
      "2 um) exceeds",
      "%",
      &O::relativeThresholdPercent,
      1.0,
      500.0 },
    { "channel",
      "Channel",
      "run the spectral rules on this channel only; empty = every probe channel",
      "",
      &O::channel },
    { "bearing-elements",
      "Rolling elements",
      "number of balls or rollers of the bearing to check; 0 = no bearing rules",
      "",
      &O::bearingElements,
      0,
      200 },
    { "bearing-element-diameter",
      "Element diameter",
      "ball or roller diameter (the same length unit as the pitch diameter)",
      "",
      &O::bearingElementDiameter,
      0.0,
      1e6 },
    { "bearing-pitch-diameter",
      "Pitch diameter",
      "pitch diameter of the rolling elements (the same length unit as the element diameter)",
      "",
      &O::bearingPitchDiameter,
      0.0,
      1e6 },
    { "bearing-contact-angle",
      "Contact angle",
      "contact angle of the bearing",
      "deg",
      &O::bearingContactAngleDeg,
      0.0,
      90.0 },
  };
  return table;
}

std::pair<double, std::string> statedSpeedRpm(const io::RigLog& log)
{
  for (const auto& [name, value] : log.scalars)
    if (name.size() >= 3 && name.compare(name.size() - 3, 3, "RPM") == 0 && value > 0.0 &&
        std::isfinite(value))
      return { value, name };
  return { 0.0, std::string() };
}

TwinDiagnosisResult diagnoseAgainstTwin(const TwinDiagnosisInput& input,
                                        const TwinDiagnosisOptions& options,
                                        const JobControl& job)
{
  checkDiagnosisInput(input, options);
  const io::RigLog& log = *input.log;
  const model::Rotor& rotor = *input.rotor;
  const std::string name = input.logName.empty() ? log.sourcePath : input.logName;
  TwinDiagnosisResult out;
  out.logName = name;
  out.orders = options.vectors.orders;
  const std::optional<signal::BearingGeometry> bearing = bearingOf(options);

  // 1 + 2: the twin's residual monitor, when the log has model probes to measure.
  NxVectorOptions vectorOptions = options.vectors;
  const bool keyphasor = hasKeyphasor(log, vectorOptions);
  if (!keyphasor)
  {
    const auto [rpm, source] = speedWithoutKeyphasor(log, vectorOptions.speedRpm);
    vectorOptions.speedRpm = rpm;
    out.speedSource = source;
  }
  std::optional<NxVectorResult> vectors;
  std::string whyNoMonitor;
  try
  {
    vectors = measureNxVectors(log, rotor, vectorOptions, input.mapping, name);
  }
  catch (const std::runtime_error& e)
  {
    whyNoMonitor = e.what();
  }
  if (!vectors && !keyphasor && !bearing)
    throw std::runtime_error(whyNoMonitor);
  if (vectors)
  {
    out.speedRpm = vectors->speedRpm;
    if (out.speedSource.empty())
      out.speedSource = vectors->speedSource;
  }
  else if (keyphasor)
    throw std::runtime_error(whyNoMonitor);
  else
    out.speedRpm = vectorOptions.speedRpm;
  job.report(0.2);
  job.checkCancel();

  if (vectors)
  {
    out.monitorRan = true;
    out.withPhase = vectors->withPhase;
    out.measured = vectors;
    out.notes.insert(out.notes.end(), vectors->notes.begin(), vectors->notes.end());
    const sim::faults::FaultResponse twinResponse =
      sim::faults::faultResponse(rotor, {}, out.speedRpm, true);
    const sim::faults::NxRecord twin = sim::faults::twinRecord(twinResponse, out.orders);
    std::vector<std::string> probes;
    for (const auto& p : rotor.probes)
      probes.push_back(p.name);
    sim::faults::ResidualMonitor monitor(probes, out.orders, !vectors->withPhase);
    monitor.setRelativeThreshold(options.relativeThresholdPercent / 100.0);
    out.thresholds = fixed(options.relativeThresholdPercent, 0) +
                     " % of the twin amplitude, at least 2 um" +
                     (vectors->withPhase ? "; phase 30 deg" : "");
    if (input.reference != nullptr)
    {
      const std::string refName =
        input.referenceName.empty() ? input.reference->sourcePath : input.referenceName;
      NxVectorOptions refOptions = vectorOptions;
      refOptions.speedRpm = out.speedRpm;
      const NxVectorResult healthy =
        measureNxVectors(*input.reference, rotor, refOptions, input.mapping, refName);
      if (healthy.withPhase != vectors->withPhase)
        throw std::runtime_error(refName + ": the reference and " + name +
                                 " must both have a keyphasor or both not");
      monitor.learn({ recordOf(healthy, twin) }, { twin });
      out.thresholds = "learned from " + refName;
    }
    out.residuals = monitor.evaluate(recordOf(*vectors, twin), twin);
    if (std::none_of(out.residuals.begin(),
                     out.residuals.end(),
                     [](const sim::faults::ProbeOrderResidual& r) { return r.exceeded; }))
      out.notes.push_back("Residual monitor: every probe and order within its threshold (the "
                          "log agrees with the twin at " +
                          fixed(out.speedRpm, 0) + " rpm).");
    for (auto& f : residualFindings(out.residuals, out.speedRpm))
      out.findings.push_back({ f, FindingSource::TwinResidual });
  }
  else
    out.notes.push_back("No residual monitor (" + whyNoMonitor +
                        "); the spectral and bearing rules ran at " + fixed(out.speedRpm, 1) +
                        " rpm (" + out.speedSource + ").");
  job.report(0.4);

  // 3: spectral rules.
  signal::DiagnosisOptions o;
  o.shaftHz = hzFromRpm(out.speedRpm);
  o.bearing = bearing;
  if (bearing)
  {
    const signal::DefectOrders d = signal::defectOrders(*bearing);
    out.notes.push_back("Bearing defect frequencies at " + fixed(out.speedRpm, 1) + " rpm: FTF " +
                        fixed(d.ftf * o.shaftHz, 2) + ", BPFO " + fixed(d.bpfo * o.shaftHz, 2) +
                        ", BPFI " + fixed(d.bpfi * o.shaftHz, 2) + ", 2x BSF " +
                        fixed(d.ballDefect * o.shaftHz, 2) + " Hz.");
  }
  std::vector<const io::Channel*> ruled;
  std::vector<const io::Channel*> probeChannel(rotor.probes.size(), nullptr);
  if (vectors)
    for (std::size_t p = 0; p < vectors->probes.size(); ++p)
      if (vectors->probes[p].measured)
        probeChannel[p] = log.find(vectors->probes[p].channel);
  if (!options.channel.empty())
  {
    const io::Channel* c = log.find(options.channel);
    if (!usable(c))
      throw std::runtime_error(name + ": no sampled channel '" + options.channel + "'");
    ruled.push_back(c);
  }
  else if (vectors)
  {
    for (const io::Channel* c : probeChannel)
      if (usable(c))
        ruled.push_back(c);
  }
  else
    for (std::size_t c = 0; c < log.channels.size(); ++c)
      if (!(log.keyphasorChannel && *log.keyphasorChannel == c) && usable(&log.channels[c]))
        ruled.push_back(&log.channels[c]);
  if (ruled.empty())
    throw std::runtime_error(name + " has no sampled channel to diagnose");
  spectralRules(ruled, o, job, 0.4, 0.8, out);

  // 4: probe pairs (the bearing's lines are not an orbit's business).
  o.bearing.reset();
  for (const ProbeStation& st : probeStations(rotor))
  {
    const io::Channel* a = probeChannel[st.firstIndex];
    const io::Channel* b = probeChannel[st.secondIndex];
    if (!usable(a) || !usable(b) || a->sampleRateHz != b->sampleRateHz)
      continue;
    job.checkCancel();
    const std::size_t n = std::min(a->samples.size(), b->samples.size());
    o.channel = st.first + "/" + st.second;
    o.unit = a->unit;
    try
    {
      const signal::OrthogonalSignals xy =
        signal::toOrthogonal(std::span<const double>(a->samples.data(), n),
                             std::span<const double>(b->samples.data(), n),
                             st.angles);
      for (const auto& f : signal::diagnoseProbePair(xy.x, xy.y, a->sampleRateHz, o))
        out.findings.push_back({ f, FindingSource::ProbePair });
    }
    catch (const std::invalid_argument& e)
    {
      out.notes.push_back(o.channel + ": " + e.what());
    }
  }
  // Most confident first; equal confidences keep their order (as signal::sortByConfidence).
  std::stable_sort(out.findings.begin(),
                   out.findings.end(),
                   [](const SourcedFinding& x, const SourcedFinding& y)
                   { return x.finding.confidence > y.finding.confidence; });
  job.report(1.0);
  return out;
}

} // namespace rotortwin::twin
