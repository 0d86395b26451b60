#pragma once
/// The VTK half of the 3D shaft views (ShaftFrameRenderer, drawing on a thread of its own for
/// ThreadedShaftView and ShaftView) behind a plain interface. The VTK libraries are a third of
/// the program's shared libraries and most of the dynamic loader's start-up work, so they are
/// not linked into the programs: the module rotortwin_views_vtk (src/views/vtk) links them and is
/// loaded on the renderer's thread with the first frame of a 3D view. Before that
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

namespace rotortwin::views
{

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
  /// The visible parts' bounding box projected with the current camera to normalized viewport
  /// coordinates (x0, y0, x1, y1; 0..1, origin bottom left) of a viewport of width / height
  /// `aspect`.
  virtual std::array<double, 4> projectedBounds(double aspect) const = 0;
  /// Releases VTK's OpenGL objects (before the thread ends).
  virtual void release() = 0;
};

/// The module's entry point: `ShaftFrameBackend* NAME()`.
inline constexpr const char* kShaftFrameBackendEntry = "rotortwin_create_shaft_frame_backend";

/// Loads the VTK module (once per process; any thread) and makes an offscreen frame backend.
/// Nullptr when the module cannot be loaded; *error then says why.
std::unique_ptr<ShaftFrameBackend> createShaftFrameBackend(QString* error);

/// True once the VTK module has been loaded in this process (for tests of start-up work).
bool shaftRenderModuleLoaded();

} // namespace rotortwin::views
