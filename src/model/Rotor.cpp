#include "model/Rotor.h"
#include "core/Conventions.h"

#include <algorithm>

namespace rotortwin::model
{

namespace
{
BearingCoefficients lerp(const BearingCoefficients& a, const BearingCoefficients& b, double t)
{
  auto mix = [t](double u, double v) { return u + t * (v - u); };
  BearingCoefficients r;
  r.kxxNPerM = mix(a.kxxNPerM, b.kxxNPerM);
  r.kxyNPerM = mix(a.kxyNPerM, b.kxyNPerM);
  r.kyxNPerM = mix(a.kyxNPerM, b.kyxNPerM);
  r.kyyNPerM = mix(a.kyyNPerM, b.kyyNPerM);
  r.cxxNsPerM = mix(a.cxxNsPerM, b.cxxNsPerM);
  r.cxyNsPerM = mix(a.cxyNsPerM, b.cxyNsPerM);
  r.cyxNsPerM = mix(a.cyxNsPerM, b.cyxNsPerM);
  r.cyyNsPerM = mix(a.cyyNsPerM, b.cyyNsPerM);
  r.kRotXNmPerRad = mix(a.kRotXNmPerRad, b.kRotXNmPerRad);
  r.kRotYNmPerRad = mix(a.kRotYNmPerRad, b.kRotYNmPerRad);
  r.cRotXNmsPerRad = mix(a.cRotXNmsPerRad, b.cRotXNmsPerRad);
  r.cRotYNmsPerRad = mix(a.cRotYNmsPerRad, b.cRotYNmsPerRad);
  return r;
}
} // namespace

BearingCoefficients Bearing::at(double speedRpm) const
{
  if (coefficients.empty())
    return {};
  if (speedsRpm.size() != coefficients.size() || coefficients.size() == 1)
    return coefficients.front();
  if (speedRpm <= speedsRpm.front())
    return coefficients.front();
  if (speedRpm >= speedsRpm.back())
    return coefficients.back();
  const auto upper = std::upper_bound(speedsRpm.begin(), speedsRpm.end(), speedRpm);
  const auto i = static_cast<std::size_t>(upper - speedsRpm.begin());
  const double t = (speedRpm - speedsRpm[i - 1]) / (speedsRpm[i] - speedsRpm[i - 1]);
  return lerp(coefficients[i - 1], coefficients[i], t);
}

double Rotor::shaftLengthM() const
{
  double length = 0.0;
  for (const auto& s : sections)
    length += s.lengthM;
  return length;
}

const Material* Rotor::findMaterial(const std::string& materialName) const
{
  for (const auto& m : materials)
    if (m.name == materialName)
      return &m;
  return nullptr;
}

DiskMassProperties diskMassProperties(const DiskGeometry& g, double densityKgPerM3)
{
  const double do2 = g.outerDiameterM * g.outerDiameterM;
  const double di2 = g.boreDiameterM * g.boreDiameterM;
  DiskMassProperties p;
  p.massKg = densityKgPerM3 * kPi * g.widthM * (do2 - di2) / 4.0;
  p.polarInertiaKgM2 = p.massKg * (do2 + di2) / 8.0;
  p.diametralInertiaKgM2 = p.polarInertiaKgM2 / 2.0 + p.massKg * g.widthM * g.widthM / 12.0;
  return p;
}

double shaftMassKg(const Rotor& rotor)
{
  // Integral over a section of (pi/4) d(z)^2 for d linear from a to b: (pi/4) L (a^2+ab+b^2)/3.
  const auto squareMean = [](double a, double b) { return (a * a + a * b + b * b) / 3.0; };
  double mass = 0.0;
  for (const auto& s : rotor.sections)
    if (const Material* m = rotor.findMaterial(s.material))
      mass += m->densityKgPerM3 * kPi / 4.0 * s.lengthM *
              (squareMean(s.outerDiameterStartM, s.outerDiameterEndM) -
               squareMean(s.innerDiameterStartM, s.innerDiameterEndM));
  return mass;
}

double diskMassKg(const Rotor& rotor)
{
  double mass = 0.0;
  for (const auto& d : rotor.disks)
    mass += d.massKg;
  return mass;
}

} // namespace rotortwin::model
