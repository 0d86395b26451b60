#include "sim/ModelConditioning.h"

#include "sim/RotorAssembler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace rotortwin::sim
{

namespace
{
/// Ratio above which a stiffness is numerically "rigid" against its surroundings (see header).
constexpr double kStiffRatio = 1e9;
/// Element length below this fraction of its diameter or its neighbour's length is flagged.
constexpr double kShortRatio = 1e-3;

std::string number(const char* format, double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

double secondMomentM4(const model::MeshElement& e)
{
  return std::numbers::pi / 64.0 * (std::pow(e.outerDiameterM, 4) - std::pow(e.innerDiameterM, 4));
}

/// Lateral stiffness of one element as a cantilever tip: bending and shear flexibility in
/// series, k = (l^3 / (3 E I) + l / (kappa G A))^-1 with kappa = 0.9 (order of magnitude only).
double elementStiffnessNPerM(const model::MeshElement& e)
{
  if (!e.material)
    return 0.0;
  const double area = std::numbers::pi / 4.0 *
                      (e.outerDiameterM * e.outerDiameterM - e.innerDiameterM * e.innerDiameterM);
  const double bending =
    std::pow(e.lengthM, 3) / (3.0 * e.material->youngsModulusPa * secondMomentM4(e));
  const double shear = e.lengthM / (0.9 * e.material->shearModulusPa * area);
  return 1.0 / (bending + shear);
}

/// Index (1-based, as the user counts) of the section holding axial position z.
std::size_t sectionAt(const model::Rotor& rotor, double z)
{
  double end = 0.0;
  for (std::size_t i = 0; i < rotor.sections.size(); ++i)
  {
    end += rotor.sections[i].lengthM;
    if (z < end)
      return i + 1;
  }
  return rotor.sections.size();
}

struct Support
{
  double kxx = 0, kyy = 0, rot = 0, damping = 0;
};

/// The largest coefficients of a bearing over its table.
Support supportOf(const model::Bearing& b)
{
  Support s;
  for (const auto& c : b.coefficients)
  {
    s.kxx = std::max(s.kxx, std::abs(c.kxxNPerM));
    s.kyy = std::max(s.kyy, std::abs(c.kyyNPerM));
    s.rot = std::max({ s.rot, std::abs(c.kRotXNmPerRad), std::abs(c.kRotYNmPerRad) });
    s.damping = std::max({ s.damping,
                           std::abs(c.cxxNsPerM),
                           std::abs(c.cyyNsPerM),
                           std::abs(c.cxyNsPerM),
                           std::abs(c.cyxNsPerM),
                           std::abs(c.cRotXNmsPerRad),
                           std::abs(c.cRotYNmsPerRad) });
  }
  return s;
}
} // namespace

bool laterallyFree(const RotorAssembler& assembler)
{
  double kx = 0, ky = 0;
  for (const auto& b : assembler.rotor().bearings)
  {
    const Support s = supportOf(b);
    kx += s.kxx;
    ky += s.kyy;
  }
  return !(kx > 0) || !(ky > 0);
}

std::vector<ConditioningWarning> conditioningWarnings(const RotorAssembler& assembler)
{
  const model::Rotor& rotor = assembler.rotor();
  const model::Mesh& mesh = assembler.mesh();
  std::vector<ConditioningWarning> warnings;

  // Lateral support.
  double kx = 0, ky = 0;
  std::vector<double> stiffPositions;
  bool rotational = false;
  for (const auto& b : rotor.bearings)
  {
    const Support s = supportOf(b);
    kx += s.kxx;
    ky += s.kyy;
    if (s.kxx > 0 || s.kyy > 0)
      stiffPositions.push_back(b.positionM);
    rotational = rotational || s.rot > 0;
  }
  if (rotor.bearings.empty())
    warnings.push_back({ "bearings",
                         "the rotor has no bearing: it is free-free, its rigid-body modes have "
                         "0 Hz and are not critical speeds (left out), and their damping is "
                         "round-off. Add the bearings to analyse the supported rotor." });
  else if (!(kx > 0) || !(ky > 0))
    warnings.push_back(
      { "bearings",
        std::string("no bearing has stiffness in ") +
          (!(kx > 0) && !(ky > 0) ? "x or y"
           : !(kx > 0)            ? "x"
                                  : "y") +
          ": the rotor is free-free in that plane, its rigid-body modes have 0 Hz and are not "
          "critical speeds (left out), and their damping is round-off. Give the bearings their "
          "stiffness (kxx_n_per_m, kyy_n_per_m)." });
  else
  {
    std::sort(stiffPositions.begin(), stiffPositions.end());
    const bool onePlace = stiffPositions.back() - stiffPositions.front() < 1e-9;
    if (onePlace && !rotational)
      warnings.push_back({ "bearings",
                           "the bearings hold the rotor at a single axial position without "
                           "rotational stiffness: it can tilt freely about it (a rigid-body "
                           "mode of 0 Hz, not a critical speed)." });
  }

  // Supports much stiffer than the shaft between the outer bearings.
  if (rotor.bearings.size() >= 1 && !mesh.elements.empty())
  {
    double zMin = std::numeric_limits<double>::infinity(), zMax = -zMin;
    for (const auto& b : rotor.bearings)
    {
      zMin = std::min(zMin, b.positionM);
      zMax = std::max(zMax, b.positionM);
    }
    double span = zMax - zMin;
    if (!(span > 0))
      span = rotor.shaftLengthM();
    double minEI = std::numeric_limits<double>::infinity();
    for (const auto& e : mesh.elements)
    {
      const double z0 = mesh.nodePositionsM[e.first], z1 = z0 + e.lengthM;
      if (e.material && z1 > zMin - 1e-12 && z0 < zMax + 1e-12)
        minEI = std::min(minEI, e.material->youngsModulusPa * secondMomentM4(e));
    }
    const double kShaft = 48.0 * minEI / std::pow(span, 3);
    if (std::isfinite(kShaft) && kShaft > 0)
      for (const auto& b : rotor.bearings)
      {
        const Support s = supportOf(b);
        const double k = std::max(s.kxx, s.kyy);
        if (k > kStiffRatio * kShaft)
          warnings.push_back(
            { "bearing '" + b.name + "'",
              "its stiffness " + number("%.3g", k) + " N/m is " + number("%.1e", k / kShaft) +
                " times the shaft's own (48 E I / L^3 = " + number("%.3g", kShaft) +
                " N/m): numerically stiff. It acts like a pinned support already at 100-1000 "
                "times, adds modes far above any speed of interest, and costs the low modes "
                "and damping ratios about " +
                number("%.0f", std::log10(k / kShaft) - 3) + " of their 15 digits; a value near " +
                number("%.0e", 1e3 * kShaft) + " N/m gives the same low modes." });
      }
  }

  // Very short elements.
  std::vector<std::size_t> flaggedSections;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i)
  {
    const auto& e = mesh.elements[i];
    double neighbour = 0;
    if (i > 0)
      neighbour = std::max(neighbour, mesh.elements[i - 1].lengthM);
    if (i + 1 < mesh.elements.size())
      neighbour = std::max(neighbour, mesh.elements[i + 1].lengthM);
    const bool shortForDiameter = e.lengthM < kShortRatio * e.outerDiameterM;
    const bool shortForNeighbour = e.lengthM < kShortRatio * neighbour;
    if (!shortForDiameter && !shortForNeighbour)
      continue;
    const std::size_t section = sectionAt(rotor, mesh.nodePositionsM[e.first] + 0.5 * e.lengthM);
    if (std::find(flaggedSections.begin(), flaggedSections.end(), section) != flaggedSections.end())
      continue;
    flaggedSections.push_back(section);
    double ratio = 1.0;
    const double k = elementStiffnessNPerM(e);
    for (std::size_t j : { i - 1, i + 1 })
      if (j < mesh.elements.size() && j != i)
        ratio = std::max(ratio, k / elementStiffnessNPerM(mesh.elements[j]));
    warnings.push_back(
      { "section " + std::to_string(section),
        "it makes a shaft element only " + number("%.3g", e.lengthM * 1e6) + " µm long (" +
          (shortForNeighbour ? number("%.1e", e.lengthM / neighbour) + " of its neighbour's length"
                             : number("%.1e", e.lengthM / e.outerDiameterM) + " of its diameter") +
          "), about " + number("%.0e", ratio) +
          " times stiffer than the elements next to it: the stiffness matrix is ill-conditioned "
          "and the modes lose digits. Merge it into the neighbouring section unless the step "
          "it models matters." });
  }

  // No damping at all.
  bool damped = rotor.modalDampingRatio > 0;
  for (const auto& b : rotor.bearings)
    damped = damped || supportOf(b).damping > 0;
  for (const auto& m : rotor.materials)
    damped = damped || m.rayleighAlphaPerS > 0 || m.rayleighBetaS > 0 || m.lossFactor > 0;
  if (!damped && !rotor.bearings.empty())
    warnings.push_back({ "bearings",
                         "the model has no damping (no bearing damping, no material or modal "
                         "damping): resonance amplitudes are unbounded and a response at a "
                         "critical speed cannot be computed." });
  return warnings;
}

} // namespace rotortwin::sim
