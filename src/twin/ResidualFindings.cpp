#include "twin/ResidualFindings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace rotortwin::twin
{

using sim::faults::ProbeOrderResidual;

namespace
{
/// How far past its thresholds a residual is: the larger of e / threshold and |dphi| / phase
/// threshold.
double exceedance(const ProbeOrderResidual& r)
{
  double x = r.thresholdM > 0.0 ? r.residualM / r.thresholdM : 0.0;
  if (r.phaseValid && r.phaseThresholdDeg > 0.0)
    x = std::max(x, std::abs(r.phaseDifferenceDeg) / r.phaseThresholdDeg);
  return x;
}
} // namespace

std::vector<signal::Finding> residualFindings(const std::vector<ProbeOrderResidual>& residuals,
                                              double speedRpm)
{
  std::map<int, const ProbeOrderResidual*> worst;
  std::map<int, int> count, total, phaseCount;
  for (const auto& r : residuals)
  {
    ++total[r.order];
    if (!r.exceeded)
      continue;
    ++count[r.order];
    if (r.phaseExceeded)
      ++phaseCount[r.order];
    auto& w = worst[r.order];
    if (w == nullptr || exceedance(r) > exceedance(*w))
      w = &r;
  }
  std::vector<signal::Finding> out;
  for (const auto& [order, r] : worst)
  {
    signal::Finding f;
    f.kind = order == 1 ? "unbalance" : (order <= 3 ? "misalignment" : "looseness");
    const double x = std::max(exceedance(*r), 1.0);
    // Spread over probes adds confidence: a fault seen at every probe is not a sensor issue.
    const double spread = static_cast<double>(count[order]) / static_cast<double>(total[order]);
    f.confidence = std::clamp((1.0 - 1.0 / x) * (0.5 + 0.5 * spread), 0.0, 1.0);
    char buf[600];
    std::snprintf(buf,
                  sizeof buf,
                  "%dx residual against the twin %.3g um at %s (threshold %.3g um; measured "
                  "%.3g um, twin %.3g um); %d of %d probes exceed",
                  order,
                  r->residualM * 1e6,
                  r->probe.c_str(),
                  r->thresholdM * 1e6,
                  r->measuredM * 1e6,
                  r->twinM * 1e6,
                  count[order],
                  total[order]);
    f.evidence = buf;
    if (r->phaseValid)
    {
      std::snprintf(buf,
                    sizeof buf,
                    "; phase %.1f deg against the twin's %.1f deg: a change of %+.1f deg "
                    "(threshold %.1f deg)%s",
                    r->measuredPhaseDeg,
                    r->twinPhaseDeg,
                    r->phaseDifferenceDeg,
                    r->phaseThresholdDeg,
                    r->phaseExceeded ? ", exceeded" : "");
      f.evidence += buf;
      if (phaseCount[order] > 0 && !r->amplitudeExceeded)
      {
        std::snprintf(buf,
                      sizeof buf,
                      "; the amplitude is within its threshold (%.3g um of %.3g um): the "
                      "phase change is the evidence%s",
                      r->amplitudeResidualM * 1e6,
                      r->amplitudeThresholdM * 1e6,
                      order == 1 ? " (the unbalance moved to another angle)" : "");
        f.evidence += buf;
      }
    }
    if (order == 2)
      f.evidence += "; 2x also fits a breathing crack (2x peaks near half the first critical "
                    "speed)";
    if (order == 3)
      f.evidence += "; 3x also fits looseness";
    f.channel = r->probe;
    f.frequencyHz = order * speedRpm / 60.0;
    out.push_back(f);
  }
  signal::sortByConfidence(out);
  return out;
}

} // namespace rotortwin::twin
