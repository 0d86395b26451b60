#include "model/Mesh.h"
#include "model/MeshLimits.h"

#include "model/ModelFile.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rotortwin::model
{

namespace
{
/// Two axial positions closer than this are the same node [m].
constexpr double kNodeToleranceM = 1e-9;

std::string formatMetres(double v)
{
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(6);
  out << v << " m";
  return out.str();
}

} // namespace

std::size_t Mesh::nodeAt(double positionM) const
{
  const auto it =
    std::lower_bound(nodePositionsM.begin(), nodePositionsM.end(), positionM - kNodeToleranceM);
  if (it == nodePositionsM.end() || std::abs(*it - positionM) > kNodeToleranceM)
    throw std::out_of_range("no mesh node at z = " + formatMetres(positionM));
  return static_cast<std::size_t>(it - nodePositionsM.begin());
}

namespace
{

/// "737 TB", "2.1 GB", "512 MB".
std::string bytesText(double bytes)
{
  const char* units[] = { "bytes", "KB", "MB", "GB", "TB", "PB", "EB" };
  std::size_t u = 0;
  while (bytes >= 1000.0 && u + 1 < std::size(units))
  {
    bytes /= 1000.0;
    ++u;
  }
  std::ostringstream s;
  s << std::setprecision(bytes < 10.0 ? 2 : 3) << bytes << ' ' << units[u];
  if (u + 1 == std::size(units) && bytes >= 1000.0)
    return "more than 1000 EB";
  return s.str();
}

std::string numberText(double v)
{
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

} // namespace

std::optional<std::string> meshSizeProblem(double shaftLengthM, double maxElementLengthM)
{
  if (!(shaftLengthM > 0.0) || !(maxElementLengthM > 0.0) || !std::isfinite(shaftLengthM))
    return std::nullopt; // validated elsewhere
  // In double: a length of 1e-300 m would overflow any integer count.
  const double elements = std::ceil(shaftLengthM / maxElementLengthM - 1e-9);
  if (elements <= static_cast<double>(kMaxMeshElements))
    return std::nullopt;
  const double dofs = 4.0 * (elements + 1.0);
  const double matrixBytes = 4.0 * dofs * dofs * 8.0;
  return numberText(maxElementLengthM) + " m on a " + numberText(shaftLengthM) + " m shaft gives " +
         numberText(elements) + " elements, more than the " + std::to_string(kMaxMeshElements) +
         " the solvers hold (the full model's matrices alone would need " + bytesText(matrixBytes) +
         "); use at least " + numberText(shaftLengthM / static_cast<double>(kMaxMeshElements)) +
         " m";
}

Mesh buildMesh(const Rotor& rotor, double maxElementLengthM)
{
  const double maxLength = maxElementLengthM > 0.0 ? maxElementLengthM : rotor.maxElementLengthM;
  if (!(std::isfinite(maxLength) && maxLength > 0.0))
    throw ModelError("<rotor>",
                     { { "/max_element_length_m", "must be a positive finite length" } });
  if (auto issues = validate(rotor); !issues.empty())
    throw ModelError("<rotor>", std::move(issues));

  // Section boundaries: z_0 = 0, z_{i+1} = z_i + L_i.
  std::vector<double> boundaries{ 0.0 };
  for (const auto& s : rotor.sections)
    boundaries.push_back(boundaries.back() + s.lengthM);
  const double length = boundaries.back();
  if (const auto problem = meshSizeProblem(length, maxLength))
    throw ModelError("<rotor>", { { "/max_element_length_m", *problem } });

  // Every position that must carry a node. Positions are clamped into [0, L] (validate() accepts
  // them within the tolerance of the shaft) and a position within the tolerance of a section
  // boundary is snapped to it, so that no element straddles a boundary.
  std::vector<double> keys = boundaries;
  auto addKey = [&](double z)
  {
    z = std::clamp(z, 0.0, length);
    for (double b : boundaries)
      if (std::abs(z - b) <= kNodeToleranceM)
        z = b;
    keys.push_back(z);
  };
  for (const auto& d : rotor.disks)
    addKey(d.positionM);
  for (const auto& b : rotor.bearings)
    addKey(b.positionM);
  for (const auto& p : rotor.probes)
    addKey(p.positionM);
  for (const auto& u : rotor.unbalances)
    addKey(u.positionM);
  if (rotor.drive)
    addKey(rotor.drive->couplingPositionM);
  std::sort(keys.begin(), keys.end());
  std::vector<double> unique;
  for (double z : keys)
    if (unique.empty() || z - unique.back() > kNodeToleranceM)
      unique.push_back(z);
    else if (std::find(boundaries.begin(), boundaries.end(), z) != boundaries.end())
      unique.back() = z; // a boundary wins over a key point within the tolerance of it

  // Split each span between key points into the fewest equal elements no longer than maxLength.
  Mesh mesh;
  mesh.nodePositionsM.push_back(unique.front());
  std::size_t section = 0;
  for (std::size_t k = 0; k + 1 < unique.size(); ++k)
  {
    const double a = unique[k];
    const double b = unique[k + 1];
    const double span = b - a;
    // The relative slack keeps a span of exactly n * maxLength at n elements despite rounding.
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(span / maxLength - 1e-9)));
    for (std::size_t j = 1; j <= n; ++j)
    {
      const double zLeft = mesh.nodePositionsM.back();
      const double zRight = j == n ? b : a + span * static_cast<double>(j) / static_cast<double>(n);
      const double zMid = 0.5 * (zLeft + zRight);
      while (section + 1 < rotor.sections.size() && zMid > boundaries[section + 1])
        ++section;
      const ShaftSection& s = rotor.sections[section];
      // Linear taper: d(z) = d_start + (d_end - d_start) (z - z_start) / L, taken at mid-element.
      const double t = (zMid - boundaries[section]) / s.lengthM;
      MeshElement e;
      e.first = mesh.nodePositionsM.size() - 1;
      e.lengthM = zRight - zLeft;
      e.outerDiameterM = s.outerDiameterStartM + t * (s.outerDiameterEndM - s.outerDiameterStartM);
      e.innerDiameterM = s.innerDiameterStartM + t * (s.innerDiameterEndM - s.innerDiameterStartM);
      e.material = rotor.findMaterial(s.material);
      mesh.elements.push_back(e);
      mesh.nodePositionsM.push_back(zRight);
    }
  }
  return mesh;
}

} // namespace rotortwin::model
