#include "twin/LiveTwin.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace rotortwin::twin
{

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string shortNumber(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void requireRange(double value, double lo, double hi, const char* label, const char* unit)
{
  const std::string u = unit[0] ? std::string(" ") + unit : std::string();
  if (!(value >= lo && value <= hi))
    throw std::invalid_argument(std::string(label) + ": " + shortNumber(value) + u +
                                " is outside " + shortNumber(lo) + " .. " + shortNumber(hi) + u);
}

std::string joined(const std::vector<std::string>& names)
{
  std::string s;
  for (const auto& n : names)
    s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}
} // namespace

void checkLiveTwinOptions(const LiveTwinOptions& o)
{
  requireRange(o.maxSpeedRpm, 10.0, 1e6, "Maximum speed", "rpm");
  requireRange(o.learningS, 0.01, 1e6, "Learning time", "s");
  requireRange(o.probeNoiseUm, 1e-6, 1e4, "Probe noise", "um");
  requireRange(o.initialStdGmm, 1e-6, 1e9, "Starting unbalance uncertainty", "g mm");
  requireRange(o.driftGmmPerSqrtS, 0.0, 1e6, "Unbalance drift", "g mm/sqrt(s)");
  requireRange(o.falseAlarmProbability, 1e-12, 0.5, "Residual false-alarm probability", "");
  requireRange(o.residualFloorUm, 0.0, 1e4, "Residual floor", "um");
  requireRange(o.cusumThreshold, 1e-3, 1e9, "Change alarm level", "");
  requireRange(o.cusumDriftPerProbe, 0.0, 1e3, "Change detector drift", "");
  requireRange(o.resetStdGmm, 0.0, 1e9, "Uncertainty after a change", "g mm");
  requireRange(o.holdOffRevolutions, 0, 1e6, "Hold-off after a finding", "revolutions");
  requireRange(o.settleS, 0.0, 1e4, "Settling time after a change", "s");
  requireRange(o.locationSharePercent, 1.0, 100.0, "Share to name a plane", "%");
  requireRange(o.minimumSpeedRpm, 0.0, 1e6, "Minimum tracking speed", "rpm");
  requireRange(o.persistRevolutions, 1, 1e6, "2x persistence", "revolutions");
  requireRange(o.influenceStepRpm, 1e-3, 100.0, "Influence speed step", "rpm");
  if (!(o.maxSpeedRpm >= 3.0 * o.influenceStepRpm))
    throw std::invalid_argument("Maximum speed: must be at least three influence speed steps");
}

LiveTwin::LiveTwin(const model::Rotor& rotor, LiveTwinOptions options)
  : m_options(options)
{
  checkLiveTwinOptions(options);
  sim::estimation::UnbalanceTrackerSettings s;
  s.maxSpeedRpm = options.maxSpeedRpm;
  s.influence.speedStepRpm = options.influenceStepRpm;
  s.initialStdKgM = options.initialStdGmm * 1e-6;
  s.priorFromModel = options.priorFromModel;
  s.randomWalkStdKgMPerSqrtS = options.driftGmmPerSqrtS * 1e-6;
  s.probeNoiseStdM = options.probeNoiseUm * 1e-6;
  s.learningS = options.learningS;
  s.learnNoise = options.learnNoise;
  s.residualFalseAlarmProbability = options.falseAlarmProbability;
  s.residualFloorM = options.residualFloorUm * 1e-6;
  s.cusum.threshold = options.cusumThreshold;
  s.cusum.driftPerProbe = options.cusumDriftPerProbe;
  s.resetStdKgM = options.resetStdGmm * 1e-6;
  s.holdOffRevolutions = options.holdOffRevolutions;
  s.settleS = options.settleS;
  s.locationShare = options.locationSharePercent / 100.0;
  s.minimumSpeedRpm = options.minimumSpeedRpm;
  s.persistRevolutions = options.persistRevolutions;
  m_tracker = std::make_unique<sim::estimation::UnbalanceTracker>(rotor, s);
  for (const auto& n : m_tracker->notes())
    m_notes.push_back(n);
  const auto p = static_cast<Eigen::Index>(probeNames().size());
  m_oneX.resize(p);
  m_twoX.resize(p);
}

LiveTwin::~LiveTwin() = default;

const std::vector<std::string>& LiveTwin::probeNames() const
{
  return m_tracker->probeNames();
}
std::vector<std::string> LiveTwin::planeNames() const
{
  return m_tracker->planeNames();
}
std::vector<std::string> LiveTwin::stationNames() const
{
  return m_tracker->stationNames();
}
bool LiveTwin::learned() const
{
  return m_tracker->learned();
}

void LiveTwin::mapChannels(const std::vector<std::string>& channels)
{
  const auto& probes = probeNames();
  std::vector<int> map(probes.size(), -1);
  bool any = false;
  for (std::size_t i = 0; i < probes.size(); ++i)
  {
    const auto it = std::find(channels.begin(), channels.end(), probes[i]);
    if (it != channels.end())
    {
      map[i] = static_cast<int>(it - channels.begin());
      any = true;
    }
  }
  if (!any)
    throw std::invalid_argument("live twin: none of the model's probes (" + joined(probes) +
                                ") is among the stream's channels (" + joined(channels) + ")");
  for (std::size_t i = 0; i < probes.size(); ++i)
    if (map[i] < 0)
    {
      const std::string note = "probe " + probes[i] +
                               " is not in the stream: the twin follows "
                               "the others";
      if (std::find(m_notes.begin(), m_notes.end(), note) == m_notes.end())
        m_notes.push_back(note);
    }
  for (const auto& c : channels)
    if (std::find(probes.begin(), probes.end(), c) == probes.end())
    {
      const std::string note = "channel " + c + " has no probe in the model and is not used";
      if (std::find(m_notes.begin(), m_notes.end(), note) == m_notes.end())
        m_notes.push_back(note);
    }
  m_channels = channels;
  m_channelOfProbe = std::move(map);
}

LiveTwinRevolution LiveTwin::add(const signal::RevolutionVectors& rev)
{
  if (rev.oneX.size() != rev.probes.size() ||
      (!rev.twoX.empty() && rev.twoX.size() != rev.probes.size()))
    throw std::invalid_argument("live twin: revolution " + std::to_string(rev.index) + " has " +
                                std::to_string(rev.probes.size()) + " probe names but " +
                                std::to_string(rev.oneX.size()) + " 1x vectors");
  if (rev.probes != m_channels || m_channelOfProbe.empty())
    mapChannels(rev.probes);
  const std::complex<double> missing(kNaN, kNaN);
  const bool withTwoX = !rev.twoX.empty();
  for (std::size_t i = 0; i < m_channelOfProbe.size(); ++i)
  {
    const int c = m_channelOfProbe[i];
    const auto k = static_cast<Eigen::Index>(i);
    m_oneX(k) = c >= 0 ? rev.oneX[static_cast<std::size_t>(c)] : missing;
    m_twoX(k) = c >= 0 && withTwoX ? rev.twoX[static_cast<std::size_t>(c)] : missing;
  }
  const sim::estimation::TrackingStep step =
    m_tracker->add(rev.timeS, rev.speedRpm, m_oneX, m_twoX);

  LiveTwinRevolution out;
  out.index = rev.index;
  out.timeS = step.timeS;
  out.speedRpm = step.speedRpm;
  out.learning = step.learning;
  out.updated = step.updated;
  out.note = step.note;
  out.innovationChiSquare = step.nis;
  out.cusum = step.cusum;
  const auto& probes = probeNames();
  const auto p = probes.size();
  for (std::size_t i = 0; i < p; ++i)
  {
    LiveProbeResult r;
    r.probe = probes[i];
    const auto k = static_cast<Eigen::Index>(i);
    r.oneXM = m_oneX(k);
    r.measured = std::isfinite(r.oneXM.real()) && std::isfinite(r.oneXM.imag());
    r.twinOneXM = step.twin1x(k);
    r.trackedOneXM = step.tracked1x(k);
    const auto& e1 = step.residuals[i];
    r.oneXResidualM = e1.residualM;
    r.oneXThresholdM = e1.thresholdM;
    r.oneXExceeded = e1.exceeded;
    r.twoXM = m_twoX(k);
    if (step.residuals.size() >= 2 * p)
    {
      const auto& e2 = step.residuals[p + i];
      r.twinTwoXM = e2.twinM;
      r.twoXResidualM = e2.residualM;
      r.twoXThresholdM = e2.thresholdM;
      r.twoXExceeded = e2.exceeded;
    }
    else
    {
      r.twinTwoXM = missing;
      r.twoXResidualM = r.twoXThresholdM = kNaN;
    }
    out.probes.push_back(std::move(r));
  }
  out.planes = step.planes;
  out.stations = step.stations;
  out.findings = step.findings;
  return out;
}

} // namespace rotortwin::twin
