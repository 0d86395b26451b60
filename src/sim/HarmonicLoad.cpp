#include "sim/HarmonicLoad.h"
#include "core/Conventions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

HarmonicLoad HarmonicLoad::fromUnbalance(const model::Unbalance& unbalance)
{
  HarmonicLoad load;
  load.name = unbalance.name;
  load.positionM = unbalance.positionM;
  load.quantity = LoadQuantity::Force;
  load.pattern = LoadPattern::Forward;
  load.order = 1;
  load.amplitude = unbalance.magnitudeKgM;
  load.phaseDeg = unbalance.phaseDeg;
  load.speedExponent = 2;
  return load;
}

std::vector<HarmonicLoad> unbalanceLoads(const model::Rotor& rotor)
{
  std::vector<HarmonicLoad> loads;
  for (const auto& u : rotor.unbalances)
    loads.push_back(HarmonicLoad::fromUnbalance(u));
  return loads;
}

void validateLoad(const HarmonicLoad& load)
{
  const std::string who = "harmonic load '" + load.name + "': ";
  if (load.order < 1)
    throw std::invalid_argument(who + "order must be >= 1");
  if (!std::isfinite(load.amplitude))
    throw std::invalid_argument(who + "amplitude is not finite");
  if (!std::isfinite(load.phaseDeg))
    throw std::invalid_argument(who + "phase_deg is not finite");
  if (!std::isfinite(load.positionM))
    throw std::invalid_argument(who + "position_m is not finite");
  if (load.speedExponent != 0 && load.speedExponent != 2)
    throw std::invalid_argument(who + "speed exponent must be 0 or 2");
}

std::vector<HarmonicForcing> assembleForcing(const std::vector<HarmonicLoad>& loads,
                                             Eigen::Index systemSize,
                                             const DofLocator& locate)
{
  using namespace std::complex_literals;
  std::map<int, HarmonicForcing> byOrder;
  for (const auto& load : loads)
  {
    validateLoad(load);
    auto [it, inserted] = byOrder.try_emplace(load.order);
    HarmonicForcing& f = it->second;
    if (inserted)
    {
      f.order = load.order;
      f.constant = Eigen::VectorXcd::Zero(systemSize);
      f.perOmegaSquared = Eigen::VectorXcd::Zero(systemSize);
    }
    Eigen::VectorXcd& target = load.speedExponent == 2 ? f.perOmegaSquared : f.constant;
    const std::complex<double> a =
      std::polar(load.amplitude, load.phaseDeg * std::numbers::pi / 180.0);
    const bool force = load.quantity == LoadQuantity::Force;
    const Dof dx = force ? Dof::X : Dof::ThetaX;
    const Dof dy = force ? Dof::Y : Dof::ThetaY;
    std::size_t ix = 0, iy = 0;
    try
    {
      ix = locate(load.positionM, dx);
      iy = locate(load.positionM, dy);
    }
    catch (const std::exception& e)
    {
      throw std::invalid_argument("harmonic load '" + load.name + "' at " +
                                  std::to_string(load.positionM) + " m: " + e.what());
    }
    if (ix >= static_cast<std::size_t>(systemSize) || iy >= static_cast<std::size_t>(systemSize))
      throw std::invalid_argument("harmonic load '" + load.name + "': DOF outside the system");
    const auto ex = static_cast<Eigen::Index>(ix);
    const auto ey = static_cast<Eigen::Index>(iy);
    switch (load.pattern)
    {
      case LoadPattern::FixedX:
        target[ex] += a;
        break;
      case LoadPattern::FixedY:
        target[ey] += a;
        break;
      case LoadPattern::Forward:
        target[ex] += a;
        target[ey] += -1.0i * a;
        break;
      case LoadPattern::Backward:
        target[ex] += a;
        target[ey] += 1.0i * a;
        break;
    }
  }
  std::vector<HarmonicForcing> result;
  for (auto& [order, f] : byOrder)
    result.push_back(std::move(f));
  return result;
}

double amplitudeOf(std::complex<double> phasor)
{
  return std::abs(phasor);
}

double phaseLagDegOf(std::complex<double> phasor)
{
  if (phasor == std::complex<double>(0.0, 0.0))
    return 0.0;
  const double deg = rotortwin::phaseLagDeg(phasor);
  return deg;
}

} // namespace rotortwin::sim
