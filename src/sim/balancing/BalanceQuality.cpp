#include "sim/balancing/BalanceQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim::balancing
{

namespace
{
double omegaOf(double speedRpm)
{
  return speedRpm * std::numbers::pi / 30.0;
}

void check(double rotorMassKg, double speedRpm)
{
  if (!(rotorMassKg > 0.0) || !std::isfinite(rotorMassKg))
    throw std::invalid_argument("the rotor mass must be positive for a balance grade");
  if (!(speedRpm > 0.0) || !std::isfinite(speedRpm))
    throw std::invalid_argument("the speed must be positive for a balance grade");
}
} // namespace

double permissibleResidualUnbalanceGmm(double gradeMmPerS, double rotorMassKg, double speedRpm)
{
  check(rotorMassKg, speedRpm);
  return 1000.0 * gradeMmPerS * rotorMassKg / omegaOf(speedRpm);
}

double equivalentGradeMmPerS(double residualGmm, double rotorMassKg, double speedRpm)
{
  check(rotorMassKg, speedRpm);
  return residualGmm * omegaOf(speedRpm) / (1000.0 * rotorMassKg);
}

const std::vector<double>& standardGrades()
{
  static const std::vector<double> grades = {
    0.4, 1.0, 2.5, 6.3, 16, 40, 100, 250, 630, 1600, 4000
  };
  return grades;
}

BalanceGrade balanceGrade(const std::vector<PlaneShare>& planes,
                          double rotorMassKg,
                          double centreOfMassM,
                          double speedRpm)
{
  check(rotorMassKg, speedRpm);
  std::vector<double> share(planes.size(), 1.0);
  if (planes.size() == 2 && planes[1].positionM != planes[0].positionM)
  {
    const double z1 = planes[0].positionM, z2 = planes[1].positionM;
    const double f1 = std::clamp((z2 - centreOfMassM) / (z2 - z1), 0.3, 0.7);
    share = { f1, 1.0 - f1 };
  }
  else if (planes.size() > 2)
    std::fill(share.begin(), share.end(), 1.0 / static_cast<double>(planes.size()));
  BalanceGrade g;
  g.equivalentMmPerS = 0.0;
  for (std::size_t d = 0; d < planes.size(); ++d)
    g.equivalentMmPerS =
      std::max(g.equivalentMmPerS,
               equivalentGradeMmPerS(planes[d].residualGmm, rotorMassKg * share[d], speedRpm));
  g.gradeMmPerS = std::numeric_limits<double>::quiet_NaN();
  for (double G : standardGrades())
    if (g.equivalentMmPerS <= G * (1.0 + 1e-12))
    {
      g.gradeMmPerS = G;
      break;
    }
  const double U = permissibleResidualUnbalanceGmm(
    std::isfinite(g.gradeMmPerS) ? g.gradeMmPerS : standardGrades().back(), rotorMassKg, speedRpm);
  for (double s : share)
    g.permissibleGmm.push_back(U * s);
  return g;
}

} // namespace rotortwin::sim::balancing
