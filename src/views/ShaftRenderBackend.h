#pragma once
/// The VTK half of the 3D shaft view behind a plain interface. The VTK libraries are a third of
/// the program's shared libraries and most of the dynamic loader's start-up work, so they are
/// not linked into the programs: the module rotortwin_views_vtk (src/views/vtk) links them and is
/// loaded the first time a 3D view is made, i.e. when the user first opens a 3D tab. Before that
/// no VTK code runs and no VTK library is mapped.
///
/// The module is looked for where it is installed (LIBDIR/rotortwin beside BINDIR/rotortwin),
/// then where the build put it. It is never unloaded.

#include "views/ShaftScene.h"

#include <QImage>
#include <QString>

#include <array>
#include <memory>
#include <vector>

class QOpenGLWidget;
class QWidget;

namespace rotortwin::views
{

class ShaftRenderBackend
{
public:
  virtual ~ShaftRenderBackend() = default;

  /// The OpenGL widget showing the scene, a child of the parent given at creation (mouse:
  /// left drag turns, wheel zooms).
  virtual QOpenGLWidget* widget() const = 0;
  /// Build the actors for a geometry (replaces what was there).
  virtual void build(const ShaftGeometry& geometry) = 0;
  /// Drawn displacement of every node [m] (already multiplied by the amplitude scale).
  virtual void setDeflection(const std::vector<double>& x, const std::vector<double>& y) = 0;
  /// One polyline per probe station: drawn (x, y) positions of the shaft centre [m].
  virtual void setTrails(const std::vector<std::vector<std::array<double, 2>>>& trails) = 0;
  virtual void setTrailsVisible(bool visible) = 0;
  virtual void setLabel(const QString& text) = 0;
  /// A 3/4 view of every visible part, widened radially by extraRadiusM, fitted to a viewport of
  /// width / height `aspect`.
  virtual void resetCamera(double aspect, double extraRadiusM) = 0;
  /// The visible parts' bounding box projected to normalized viewport coordinates (x0, y0, x1,
  /// y1; 0..1, origin bottom left).
  virtual std::array<double, 4> projectedBounds(double aspect) const = 0;
};

struct ShaftFrameRequest;

/// The offscreen renderer of ShaftFrameRenderer (the Live panel's threaded 3D view): VTK's own
/// offscreen render window drawing one request into an image. Made, used and destroyed on the
/// renderer's thread.
class ShaftFrameBackend
{
public:
  virtual ~ShaftFrameBackend() = default;
  /// Draws the request; a null image when there is no OpenGL.
  virtual QImage render(const ShaftFrameRequest& request) = 0;
  /// Releases VTK's OpenGL objects (before the thread ends).
  virtual void release() = 0;
};

/// The module's entry points: `ShaftRenderBackend* NAME(QWidget* parent)` and
/// `ShaftFrameBackend* NAME()`.
inline constexpr const char* kShaftFrameBackendEntry = "rotortwin_create_shaft_frame_backend";
inline constexpr const char* kShaftRenderBackendEntry = "rotortwin_create_shaft_render_backend";

/// Loads the VTK module (once per process) and makes a backend whose widget is a child of
/// `parent`. Nullptr when the module cannot be loaded; *error then says why, in the user's words.
std::unique_ptr<ShaftRenderBackend> createShaftRenderBackend(QWidget* parent, QString* error);

/// Loads the VTK module (once per process; any thread) and makes an offscreen frame backend.
/// Nullptr when the module cannot be loaded; *error then says why.
std::unique_ptr<ShaftFrameBackend> createShaftFrameBackend(QString* error);

/// True once the VTK module has been loaded in this process (for tests of start-up work).
bool shaftRenderModuleLoaded();

} // namespace rotortwin::views
