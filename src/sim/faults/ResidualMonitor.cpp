#include "sim/faults/ResidualMonitor.h"
#include "core/Conventions.h"

#include "sim/faults/FaultModel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rotortwin::sim::faults
{

namespace
{

/// mean + sigma * std of k >= 2 values, 2 x of one, at least floor; NaNs are left out (no
/// comparable value: the floor applies).
double learnedThreshold(const std::vector<double>& values, double sigma, double floor)
{
  std::vector<double> e;
  for (double v : values)
    if (std::isfinite(v))
      e.push_back(v);
  double t = 0.0;
  if (e.size() == 1)
    t = 2.0 * e[0];
  else if (e.size() > 1)
  {
    double mean = 0.0, var = 0.0;
    for (double v : e)
      mean += v / static_cast<double>(e.size());
    for (double v : e)
      var += (v - mean) * (v - mean) / static_cast<double>(e.size() - 1);
    t = mean + sigma * std::sqrt(var);
  }
  return std::max(t, floor);
}
} // namespace

ResidualMonitor::ResidualMonitor(std::vector<std::string> probes,
                                 std::vector<int> orders,
                                 bool magnitudeOnly,
                                 double sigmaFactor,
                                 double floorM,
                                 double phaseFloorDeg)
  : m_probes(std::move(probes))
  , m_orders(std::move(orders))
  , m_magnitudeOnly(magnitudeOnly)
  , m_sigma(sigmaFactor)
  , m_floor(floorM)
  , m_phaseFloor(phaseFloorDeg)
{
  if (m_probes.empty() || m_orders.empty())
    throw std::invalid_argument("residual monitor: needs at least one probe and one order");
  if (!(sigmaFactor > 0.0) || !(floorM >= 0.0) || !(phaseFloorDeg >= 0.0))
    throw std::invalid_argument(
      "residual monitor: sigma factor > 0, floor >= 0 and phase floor >= 0 required");
}

double ResidualMonitor::phaseDifference(std::complex<double> m, std::complex<double> t) const
{
  if (m_magnitudeOnly || !(std::abs(m) >= m_floor) || !(std::abs(t) >= m_floor) ||
      std::abs(m) == 0.0 || std::abs(t) == 0.0)
    return NAN;
  return phaseDifferenceDeg(m, t); // measured minus twin (core/Conventions.h)
}

double ResidualMonitor::residual(std::complex<double> m, std::complex<double> t) const
{
  return m_magnitudeOnly ? std::abs(std::abs(m) - std::abs(t)) : std::abs(m - t);
}

void ResidualMonitor::check(const NxRecord& r, const std::string& what) const
{
  if (r.value.size() != m_probes.size())
    throw std::invalid_argument(what + ": " + std::to_string(r.value.size()) +
                                " probes, expected " + std::to_string(m_probes.size()));
  for (const auto& v : r.value)
    if (v.size() != m_orders.size())
      throw std::invalid_argument(what + ": wrong number of orders");
}

void ResidualMonitor::learn(const std::vector<NxRecord>& healthy, const std::vector<NxRecord>& twin)
{
  if (healthy.empty() || healthy.size() != twin.size())
    throw std::invalid_argument("residual monitor: need healthy records with one twin record each");
  for (std::size_t k = 0; k < healthy.size(); ++k)
  {
    check(healthy[k], "healthy record " + std::to_string(k));
    check(twin[k], "twin record " + std::to_string(k));
  }
  m_threshold.assign(m_probes.size(), std::vector<double>(m_orders.size(), m_floor));
  m_ampThreshold = m_threshold;
  m_phaseThreshold.assign(m_probes.size(), std::vector<double>(m_orders.size(), m_phaseFloor));
  for (std::size_t p = 0; p < m_probes.size(); ++p)
    for (std::size_t o = 0; o < m_orders.size(); ++o)
    {
      std::vector<double> e, ea, ep;
      for (std::size_t k = 0; k < healthy.size(); ++k)
      {
        const auto m = healthy[k].value[p][o], t = twin[k].value[p][o];
        e.push_back(residual(m, t));
        ea.push_back(std::abs(std::abs(m) - std::abs(t)));
        ep.push_back(std::abs(phaseDifference(m, t)));
      }
      m_threshold[p][o] = learnedThreshold(e, m_sigma, m_floor);
      m_ampThreshold[p][o] = learnedThreshold(ea, m_sigma, m_floor);
      m_phaseThreshold[p][o] = learnedThreshold(ep, m_sigma, m_phaseFloor);
    }
}

std::vector<ProbeOrderResidual> ResidualMonitor::evaluate(const NxRecord& measured,
                                                          const NxRecord& twin) const
{
  check(measured, "measured record");
  check(twin, "twin record");
  std::vector<ProbeOrderResidual> out;
  for (std::size_t p = 0; p < m_probes.size(); ++p)
    for (std::size_t o = 0; o < m_orders.size(); ++o)
    {
      ProbeOrderResidual r;
      r.probe = m_probes[p];
      r.order = m_orders[o];
      r.measuredM = std::abs(measured.value[p][o]);
      r.twinM = std::abs(twin.value[p][o]);
      const auto m = measured.value[p][o], t = twin.value[p][o];
      r.residualM = residual(m, t);
      r.thresholdM = learned() ? m_threshold[p][o] : std::max(m_relative * r.twinM, m_floor);
      r.amplitudeResidualM = std::abs(std::abs(m) - std::abs(t));
      r.amplitudeThresholdM =
        learned() ? m_ampThreshold[p][o] : std::max(m_relative * r.twinM, m_floor);
      r.amplitudeExceeded =
        std::isfinite(r.amplitudeResidualM) && r.amplitudeResidualM > r.amplitudeThresholdM;
      r.measuredPhaseDeg = phaseLagDeg(m);
      r.twinPhaseDeg = phaseLagDeg(t);
      const double dphi = phaseDifference(m, t);
      r.phaseValid = std::isfinite(dphi);
      r.phaseDifferenceDeg = r.phaseValid ? dphi : 0.0;
      r.phaseThresholdDeg = learned() ? m_phaseThreshold[p][o] : std::max(30.0, m_phaseFloor);
      r.phaseExceeded = r.phaseValid && std::abs(dphi) > r.phaseThresholdDeg;
      r.exceeded = (std::isfinite(r.residualM) && r.residualM > r.thresholdM) || r.phaseExceeded;
      out.push_back(r);
    }
  return out;
}

NxRecord twinRecord(const FaultResponse& response, const std::vector<int>& orders)
{
  NxRecord rec;
  rec.speedRpm = response.speedRpm;
  for (std::size_t p = 0; p < response.probes.size(); ++p)
  {
    std::vector<std::complex<double>> v;
    for (int order : orders)
    {
      std::complex<double> z = 0.0;
      for (std::size_t k = 0; k < response.orders.size(); ++k)
        if (response.orders[k] == order)
          z = response.phasors[k](static_cast<Eigen::Index>(p));
      v.push_back(z);
    }
    rec.value.push_back(v);
  }
  return rec;
}

} // namespace rotortwin::sim::faults
