#pragma once
/// The VTK actors of the 3D shaft view (tube, disks, bearing blocks and springs, probes, orbit
/// trails, label), updated per animation frame. No VTK header here: the renderer is only
/// forward-declared and the actors live in the implementation.

#include "views/ShaftScene.h"

#include <array>
#include <memory>
#include <vector>

class vtkRenderer;

namespace rotortwin::views
{

class ShaftActors
{
public:
  explicit ShaftActors(vtkRenderer* renderer);
  ~ShaftActors();

  /// Build the actors for a geometry (replaces what was there).
  void build(const ShaftGeometry& geometry);
  /// Drawn displacement of every node [m] (already multiplied by the amplitude scale).
  void setDeflection(const std::vector<double>& x, const std::vector<double>& y);
  /// One polyline per probe station: drawn (x, y) positions of the shaft centre [m].
  void setTrails(const std::vector<std::vector<std::array<double, 2>>>& trails);
  void setTrailsVisible(bool visible);
  void setLabel(const QString& text);
  /// Put the camera at a 3/4 view of the whole rotor: every visible part (shaft ends, disks,
  /// bearing blocks, probes), widened radially by `extraRadiusM` for the animated deflection,
  /// fits inside the central 90 % of a viewport of width / height `aspect`.
  void resetCamera(double aspect, double extraRadiusM = 0.0);
  /// The visible parts' bounding box corners projected to normalized viewport coordinates
  /// (0..1, origin bottom left) for the renderer's current camera and a viewport aspect.
  std::array<double, 4> projectedBounds(double aspect) const;

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

} // namespace rotortwin::views
