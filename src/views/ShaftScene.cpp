#include "views/ShaftScene.h"

#include "model/Mesh.h"
#include "model/Rotor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotortwin::views
{

namespace
{
/// Drawing assumptions for a disk the model gives by mass only.
constexpr double kAssumedDiskDensityKgPerM3 = 7850.0;
constexpr double kAssumedDiskWidthM = 0.025;
} // namespace

ShaftGeometry ShaftGeometry::fromRotor(const model::Rotor& rotor, const model::Mesh& mesh)
{
  ShaftGeometry g;
  double z = 0.0;
  for (const model::ShaftSection& s : rotor.sections)
  {
    g.sections.push_back(
      ShaftTubeSection{ z, z + s.lengthM, s.outerDiameterStartM, s.outerDiameterEndM });
    z += s.lengthM;
  }
  for (const model::Disk& d : rotor.disks)
  {
    ShaftDiskShape shape{ QString::fromStdString(d.name), d.positionM, 0.0, 0.0 };
    if (d.geometry)
    {
      shape.outerDiameterM = d.geometry->outerDiameterM;
      shape.widthM = d.geometry->widthM;
    }
    else
    {
      // m = rho pi w D^2 / 4  =>  D = sqrt(4 m / (rho pi w)).
      shape.widthM = kAssumedDiskWidthM;
      shape.outerDiameterM =
        std::sqrt(4.0 * std::max(d.massKg, 0.0) /
                  (kAssumedDiskDensityKgPerM3 * std::numbers::pi * shape.widthM));
    }
    g.disks.push_back(shape);
  }
  for (const model::Bearing& b : rotor.bearings)
    g.bearings.push_back(ShaftBearingShape{ QString::fromStdString(b.name), b.positionM });
  for (const model::Probe& p : rotor.probes)
    g.probes.push_back(ShaftProbeShape{ QString::fromStdString(p.name), p.positionM, p.angleDeg });
  g.nodePositionsM = mesh.nodePositionsM;
  return g;
}

} // namespace rotortwin::views
