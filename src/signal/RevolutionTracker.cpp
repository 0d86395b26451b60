#include "signal/RevolutionTracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotortwin::signal
{

RevolutionTracker::RevolutionTracker(std::vector<std::string> probes,
                                     std::vector<double> metresPerUnit,
                                     RevolutionTrackerSettings settings)
  : m_probes(std::move(probes))
  , m_metresPerUnit(std::move(metresPerUnit))
  , m_settings(settings)
{
  if (m_probes.size() != m_metresPerUnit.size())
    throw std::invalid_argument("revolution tracker: one unit factor per probe is needed");
  if (m_settings.samplesPerRevolution < 8)
    throw std::invalid_argument("revolution tracker: at least 8 samples per revolution");
  if (m_settings.pulsesPerRevolution < 1)
    throw std::invalid_argument("revolution tracker: pulses per revolution must be >= 1");
  if (!(m_settings.learnS > 0.0))
    throw std::invalid_argument("revolution tracker: the learning time must be positive");
  const std::size_t m = m_settings.samplesPerRevolution;
  m_kernel1.resize(m);
  m_kernel2.resize(m);
  for (std::size_t k = 0; k < m; ++k)
  {
    const double theta = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(m);
    m_kernel1[k] = std::polar(2.0 / static_cast<double>(m), -theta);
    m_kernel2[k] = std::polar(2.0 / static_cast<double>(m), -2.0 * theta);
  }
  m_probeBuffers.resize(m_probes.size());
  m_polarity = m_settings.polarity;
}

std::optional<double> RevolutionTracker::threshold() const
{
  return m_learned ? std::optional<double>(m_threshold) : std::nullopt;
}

std::vector<double> RevolutionTracker::takePulseTimes()
{
  std::vector<double> out;
  out.swap(m_pulseTimes);
  return out;
}

void RevolutionTracker::resynchronise()
{
  m_running = false;
}

void RevolutionTracker::learn(double /*sampleRateHz*/)
{
  const auto [lo, hi] = std::minmax_element(m_kp.begin(), m_kp.end());
  const double range = *hi - *lo;
  if (!(range > 0.0))
    return; // flat so far: keep waiting
  double mean = 0.0;
  for (double v : m_kp)
    mean += v;
  mean /= static_cast<double>(m_kp.size());
  m_threshold = m_settings.threshold.value_or(0.5 * (*lo + *hi));
  if (m_polarity == PulsePolarity::Auto)
    m_polarity =
      mean > 0.5 * (*lo + *hi) ? PulsePolarity::NegativeGoing : PulsePolarity::PositiveGoing;
  m_sign = m_polarity == PulsePolarity::PositiveGoing ? 1.0 : -1.0;
  const double thr = m_sign * m_threshold;
  const double h = m_settings.hysteresisFraction * range;
  m_fire = thr + h;
  m_arm = thr - h;
  m_learned = true;
  m_armed = m_sign * m_kp.front() < m_arm;
  m_scanned = m_bufferStart + 1;
}

std::vector<TrackedRevolution> RevolutionTracker::push(
  double firstSampleTimeS,
  double sampleRateHz,
  std::span<const double> keyphasor,
  std::span<const std::span<const double>> probes,
  bool continuesPrevious)
{
  if (!(sampleRateHz > 0.0))
    throw std::invalid_argument("revolution tracker: sample rate must be positive");
  if (probes.size() != m_probes.size())
    throw std::invalid_argument("revolution tracker: " + std::to_string(probes.size()) +
                                " probe channels given, " + std::to_string(m_probes.size()) +
                                " expected");
  for (const auto& p : probes)
    if (p.size() != keyphasor.size())
      throw std::invalid_argument(
        "revolution tracker: probe and keyphasor chunks differ in length");
  std::vector<TrackedRevolution> out;
  if (keyphasor.empty())
    return out;
  if (!m_running || !continuesPrevious || sampleRateHz != m_rateHz)
  {
    m_running = true;
    m_rateHz = sampleRateHz;
    m_runStartTimeS = firstSampleTimeS;
    m_kp.clear();
    for (auto& b : m_probeBuffers)
      b.clear();
    m_bufferStart = 0;
    m_scanned = 1;
    m_lastPulse.reset();
    m_revolutionStart.reset();
    m_pulsesSinceRevolution = 0;
    m_lastWasContiguous = false;
    m_armed = m_learned && m_sign * keyphasor.front() < m_arm;
  }
  m_kp.insert(m_kp.end(), keyphasor.begin(), keyphasor.end());
  for (std::size_t p = 0; p < probes.size(); ++p)
    m_probeBuffers[p].insert(m_probeBuffers[p].end(), probes[p].begin(), probes[p].end());
  if (!m_learned)
  {
    if (static_cast<double>(m_kp.size()) < m_settings.learnS * sampleRateHz)
      return out;
    learn(sampleRateHz);
    if (!m_learned)
    {
      // Flat so far: keep only the last learning window.
      const auto keep = static_cast<std::size_t>(m_settings.learnS * sampleRateHz);
      if (m_kp.size() > 2 * keep)
      {
        const std::size_t drop = m_kp.size() - keep;
        m_kp.erase(m_kp.begin(), m_kp.begin() + static_cast<std::ptrdiff_t>(drop));
        for (auto& b : m_probeBuffers)
          b.erase(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(drop));
        m_bufferStart += static_cast<std::int64_t>(drop);
        m_scanned = m_bufferStart + 1;
      }
      return out;
    }
  }
  detect(out);
  trimBuffers();
  return out;
}

void RevolutionTracker::detect(std::vector<TrackedRevolution>& out)
{
  const std::int64_t end = m_bufferStart + static_cast<std::int64_t>(m_kp.size());
  const double thr = m_sign * m_threshold;
  for (std::int64_t i = std::max(m_scanned, m_bufferStart + 1); i < end; ++i)
  {
    const double s = m_sign * m_kp[static_cast<std::size_t>(i - m_bufferStart)];
    if (!m_armed)
    {
      if (s < m_arm)
        m_armed = true;
      continue;
    }
    if (s > m_fire)
    {
      m_armed = false;
      // Back to the crossing of the threshold itself, as Keyphasor.cpp does.
      std::int64_t j = i;
      while (j > m_bufferStart + 1 &&
             m_sign * m_kp[static_cast<std::size_t>(j - 1 - m_bufferStart)] > thr)
        --j;
      const double a = m_sign * m_kp[static_cast<std::size_t>(j - 1 - m_bufferStart)];
      const double b = m_sign * m_kp[static_cast<std::size_t>(j - m_bufferStart)];
      const double frac = b != a ? std::clamp((thr - a) / (b - a), 0.0, 1.0) : 0.0;
      onPulse(static_cast<double>(j - 1) + frac, out);
    }
  }
  m_scanned = end;
}

void RevolutionTracker::onPulse(double pos, std::vector<TrackedRevolution>& out)
{
  const int ppr = m_settings.pulsesPerRevolution;
  // Compared in seconds: the last period may have been counted at another sample rate (a rate
  // change resynchronises but keeps it), and in samples of the old rate every other pulse after
  // halving the rate would look like a glitch.
  if (m_lastPulse && m_lastPeriodSamples > 0.0 &&
      (pos - *m_lastPulse) / m_rateHz < m_settings.minIntervalFraction *
                                          (m_lastPeriodSamples / m_lastRateHz) /
                                          static_cast<double>(ppr))
  {
    ++m_glitches;
    return;
  }
  m_lastPulse = pos;
  m_pulseTimes.push_back(m_runStartTimeS + pos / m_rateHz);
  if (!m_revolutionStart)
  {
    m_revolutionStart = pos;
    m_pulsesSinceRevolution = 0;
    return;
  }
  if (++m_pulsesSinceRevolution < ppr)
    return;
  m_pulsesSinceRevolution = 0;
  const double start = *m_revolutionStart;
  const double period = pos - start;
  m_revolutionStart = pos;
  if (!(period > 0.0))
    return;
  const double speedRpm = 60.0 * m_rateHz / period;
  const double revStartS = m_runStartTimeS + start / m_rateHz;
  if (speedRpm < m_settings.minSpeedRpm)
  {
    m_lastWasContiguous = false;
    return;
  }
  // Revolutions lost to a gap are counted in the index, estimated from the gap and the last
  // known period, so that nothing is reported that was not measured.
  TrackedRevolution rev;
  RevolutionVectors& v = rev.vectors;
  if (!m_lastWasContiguous && m_lastPeriodSamples > 0.0 && m_nextIndex > 0)
  {
    const double gapS = revStartS - m_lastRevolutionEndS;
    const double lost = std::round(gapS / (m_lastPeriodSamples / m_lastRateHz));
    if (lost > 0.0 && lost < 1e9)
      m_nextIndex += static_cast<std::uint64_t>(lost);
  }
  v.index = m_nextIndex++;
  v.timeS = revStartS;
  v.durationS = period / m_rateHz;
  v.speedRpm = speedRpm;
  v.probes = m_probes;
  v.contiguous = m_lastWasContiguous;
  v.oneX.resize(m_probes.size());
  v.twoX.resize(m_probes.size());
  const std::size_t m = m_settings.samplesPerRevolution;
  if (m_settings.keepWaveforms)
    rev.waveformsM.assign(m_probes.size(), std::vector<double>(m));
  for (std::size_t p = 0; p < m_probes.size(); ++p)
  {
    const auto& x = m_probeBuffers[p];
    std::complex<double> s1(0.0, 0.0), s2(0.0, 0.0);
    for (std::size_t k = 0; k < m; ++k)
    {
      const double at = start + period * static_cast<double>(k) / static_cast<double>(m);
      const auto i = static_cast<std::int64_t>(at);
      const double f = at - static_cast<double>(i);
      const auto local = static_cast<std::size_t>(i - m_bufferStart);
      const double value =
        local + 1 < x.size() ? x[local] + f * (x[local + 1] - x[local]) : x[local];
      s1 += value * m_kernel1[k];
      s2 += value * m_kernel2[k];
      if (m_settings.keepWaveforms)
        rev.waveformsM[p][k] = value * m_metresPerUnit[p];
    }
    v.oneX[p] = s1 * m_metresPerUnit[p];
    v.twoX[p] = s2 * m_metresPerUnit[p];
  }
  m_lastPeriodSamples = period;
  m_lastRateHz = m_rateHz;
  m_lastRevolutionEndS = m_runStartTimeS + pos / m_rateHz;
  m_lastWasContiguous = true;
  out.push_back(std::move(rev));
}

void RevolutionTracker::trimBuffers()
{
  const std::int64_t end = m_bufferStart + static_cast<std::int64_t>(m_kp.size());
  const double longestRevolution =
    60.0 / m_settings.minSpeedRpm * m_rateHz * static_cast<double>(m_settings.pulsesPerRevolution);
  if (m_revolutionStart && static_cast<double>(end) - *m_revolutionStart > longestRevolution)
  {
    // Too slow to be a revolution: start again at the next pulse.
    m_revolutionStart.reset();
    m_lastWasContiguous = false;
  }
  std::int64_t keepFrom =
    m_revolutionStart ? static_cast<std::int64_t>(*m_revolutionStart) - 1 : end - 1024;
  keepFrom = std::max(keepFrom, m_bufferStart);
  const auto drop = static_cast<std::size_t>(keepFrom - m_bufferStart);
  if (drop < 8192 && drop * 2 < m_kp.size())
    return; // erase in larger steps
  m_kp.erase(m_kp.begin(), m_kp.begin() + static_cast<std::ptrdiff_t>(drop));
  for (auto& b : m_probeBuffers)
    b.erase(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(drop));
  m_bufferStart = keepFrom;
}

} // namespace rotortwin::signal
