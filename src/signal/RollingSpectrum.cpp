#include "signal/RollingSpectrum.h"

#include <stdexcept>

namespace rotortwin::signal
{

RollingSpectrum::RollingSpectrum(RollingSpectrumSettings settings)
  : m_settings(std::move(settings))
{
  if (m_settings.segmentLength < 16)
    throw std::invalid_argument("rolling spectrum: at least 16 samples per segment");
  if (!(m_settings.hopS > 0.0))
    throw std::invalid_argument("rolling spectrum: the hop must be positive");
  m_ring.assign(m_settings.segmentLength, 0.0);
}

std::vector<TimedSpectrum> RollingSpectrum::push(double t0,
                                                 double fs,
                                                 std::span<const double> x,
                                                 bool continuesPrevious)
{
  std::vector<TimedSpectrum> out;
  if (!m_running || !continuesPrevious || fs != m_rateHz)
  {
    m_running = true;
    m_rateHz = fs;
    m_filled = 0;
    m_head = 0;
    m_nextDueS = t0 + static_cast<double>(m_settings.segmentLength) / fs;
  }
  const std::size_t n = m_settings.segmentLength;
  SpectrumOptions options;
  options.window.type = m_settings.window;
  options.segmentLength = n;
  options.averages = 1;
  std::vector<double> segment(n);
  for (std::size_t k = 0; k < x.size(); ++k)
  {
    m_ring[m_head] = x[k] * m_settings.scale;
    m_head = (m_head + 1) % n;
    m_filled = std::min(n, m_filled + 1);
    const double end = t0 + static_cast<double>(k + 1) / fs;
    if (m_filled == n && end >= m_nextDueS - 0.5 / fs)
    {
      for (std::size_t i = 0; i < n; ++i)
        segment[i] = m_ring[(m_head + i) % n];
      out.push_back({ end, amplitudeSpectrum(segment, fs, options, m_settings.unit) });
      m_nextDueS += m_settings.hopS;
      if (m_nextDueS < end)
        m_nextDueS = end + m_settings.hopS;
    }
  }
  m_expectedS = t0 + static_cast<double>(x.size()) / fs;
  return out;
}

} // namespace rotortwin::signal
