#include "sim/estimation/InnovationCusum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotortwin::sim::estimation
{

InnovationCusum::InnovationCusum(CusumSettings settings)
  : m_settings(settings)
{
  if (!std::isfinite(settings.driftPerProbe) || settings.driftPerProbe < 0)
    throw std::invalid_argument("change detector: the drift must be finite and >= 0");
  if (!std::isfinite(settings.threshold) || !(settings.threshold > 0))
    throw std::invalid_argument("change detector: the threshold must be positive");
}

bool InnovationCusum::add(std::size_t index, double nis, int measured)
{
  if (measured <= 0 || !std::isfinite(nis))
    return false;
  if (m_g == 0.0)
    m_onset = index;
  m_g = std::max(0.0, m_g + nis - (1.0 + m_settings.driftPerProbe) * measured);
  return m_g > m_settings.threshold;
}

void InnovationCusum::reset()
{
  m_g = 0.0;
}

} // namespace rotortwin::sim::estimation
