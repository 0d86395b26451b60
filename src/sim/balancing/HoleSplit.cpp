#include "sim/balancing/HoleSplit.h"

#include "sim/balancing/BalancingFrame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim::balancing
{

namespace
{
using Complex = std::complex<double>;

struct Search
{
  const std::vector<Complex>* holeUnit = nullptr; ///< r e^{i theta_k}
  const std::vector<double>* masses = nullptr;
  Complex target;
  int maxHoles = 2;
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::pair<int, int>> bestChoice; ///< (hole, mass index)
  std::vector<std::pair<int, int>> choice;

  void run(int firstHole, Complex sum)
  {
    const double r = std::abs(target - sum);
    if (r < best - 1e-15)
    {
      best = r;
      bestChoice = choice;
    }
    if (static_cast<int>(choice.size()) == maxHoles)
      return;
    for (int k = firstHole; k < static_cast<int>(holeUnit->size()); ++k)
      for (int m = 0; m < static_cast<int>(masses->size()); ++m)
      {
        choice.emplace_back(k, m);
        run(k + 1,
            sum +
              (*masses)[static_cast<std::size_t>(m)] * (*holeUnit)[static_cast<std::size_t>(k)]);
        choice.pop_back();
      }
  }
};
} // namespace

HoleSplitResult splitOntoHoles(Complex correctionKgM,
                               const HolePattern& pattern,
                               const std::vector<double>& screwMassesKg,
                               int maxHoles)
{
  if (pattern.holeCount < 1)
    throw std::invalid_argument("the disk has no tapped holes");
  if (!(pattern.radiusM > 0.0) || !std::isfinite(pattern.radiusM))
    throw std::invalid_argument("the hole radius must be positive");
  if (maxHoles < 1 || maxHoles > 4)
    throw std::invalid_argument("the number of holes per plane must be 1 to 4");
  for (double m : screwMassesKg)
    if (!(m > 0.0) || !std::isfinite(m))
      throw std::invalid_argument("a screw mass must be a positive number of grams");
  std::vector<double> masses = screwMassesKg;
  std::sort(masses.begin(), masses.end());
  masses.erase(std::unique(masses.begin(), masses.end()), masses.end());

  std::vector<Complex> unit;
  for (int k = 0; k < pattern.holeCount; ++k)
    unit.push_back(polarVector(pattern.radiusM, pattern.holeAngleDeg(k)));

  HoleSplitResult result;
  Search s;
  s.holeUnit = &unit;
  s.masses = &masses;
  s.target = correctionKgM;
  s.maxHoles = maxHoles;
  if (!masses.empty())
    s.run(0, 0.0);
  else
    s.best = std::abs(correctionKgM);
  result.mountedKgM = 0.0;
  for (auto [k, m] : s.bestChoice)
  {
    HoleScrew screw{ k, wrapDeg(pattern.holeAngleDeg(k)), masses[static_cast<std::size_t>(m)] };
    result.screws.push_back(screw);
    result.mountedKgM += screw.massKg * unit[static_cast<std::size_t>(k)];
  }
  result.residualKgM = std::abs(correctionKgM - result.mountedKgM);

  // Continuous split onto the two holes either side of C: C = a u_k + b u_{k+1}, a, b >= 0.
  const double pitch = 360.0 / pattern.holeCount;
  double rel = std::fmod(angleDegOf(correctionKgM) - pattern.firstHoleAngleDeg, 360.0);
  if (rel < 0.0)
    rel += 360.0;
  const int k = static_cast<int>(std::floor(rel / pitch)) % pattern.holeCount;
  const int k1 = (k + 1) % pattern.holeCount;
  const double alpha = (rel - k * pitch) * std::numbers::pi / 180.0;
  const double beta = pitch * std::numbers::pi / 180.0;
  const double c = std::abs(correctionKgM) / pattern.radiusM;
  const double sinBeta = std::sin(beta);
  const double a = pattern.holeCount == 1 ? c : c * std::sin(beta - alpha) / sinBeta;
  const double b = pattern.holeCount == 1 ? 0.0 : c * std::sin(alpha) / sinBeta;
  result.idealA = { k, wrapDeg(pattern.holeAngleDeg(k)), a };
  result.idealB = { k1, wrapDeg(pattern.holeAngleDeg(k1)), b };
  return result;
}

} // namespace rotortwin::sim::balancing
