#pragma once
/// One-sided CUSUM (Page, Biometrika 41, 1954) on the normalised innovation squared of the
/// unbalance filter, to say when the machine stopped following its twin.
///
/// With m probes, a consistent filter gives NIS_k ~ Gamma(m, 1) (mean m, variance m). The
/// statistic
///     g_k = max(0, g_{k-1} + NIS_k - (1 + driftPerProbe) m)
/// drifts down at rate driftPerProbe * m per revolution while the filter is consistent and
/// climbs by about |H du|^2 / sigma^2 per revolution after a change du. An alarm is raised
/// when g_k > threshold. Wald's approximation gives the mean run length between false alarms:
/// exp(theta h), theta the positive root of E[exp(theta (NIS - (1 + c) m))] = 1, i.e.
/// -ln(1 - theta) = (1 + c) theta, independent of m: theta = 0.797 for c = 1, so h = 20 gives
/// about 8e6 revolutions (some 90 hours at 1500 rpm), h = 12 about 1.4e4.
/// The onset is the first revolution of the excursion that ended in the alarm (the revolution
/// after g was last zero).

#include <cstddef>

namespace rotortwin::sim::estimation
{

struct CusumSettings
{
  double driftPerProbe = 1.0;
  double threshold = 20.0;
};

class InnovationCusum
{
public:
  /// Throws std::invalid_argument for a negative drift or a threshold that is not positive.
  explicit InnovationCusum(CusumSettings settings = {});

  /// Adds one revolution (revolution counter `index`, NIS over `measured` probes); returns true
  /// on an alarm. The statistic is left as it is after an alarm: call reset().
  bool add(std::size_t index, double nis, int measured);
  void reset();

  double statistic() const { return m_g; }
  /// First revolution of the current excursion (meaningful while statistic() > 0).
  std::size_t onsetIndex() const { return m_onset; }
  const CusumSettings& settings() const { return m_settings; }

private:
  CusumSettings m_settings;
  double m_g = 0.0;
  std::size_t m_onset = 0;
};

} // namespace rotortwin::sim::estimation
