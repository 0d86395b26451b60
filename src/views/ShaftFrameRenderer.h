#pragma once
/// Renders the 3D shaft (ShaftActors, VTK) into images on a thread of its own, so that neither
/// VTK's first OpenGL render (shader compilation: about a second under Mesa's llvmpipe) nor any
/// later frame (about 100 ms at 1400 x 800 under llvmpipe) runs on the GUI thread, and the window
/// showing it needs no OpenGL composition (a QOpenGLWidget makes Qt compose the whole window
/// through OpenGL at every update: 130-170 ms per update under llvmpipe, measured on the Live
/// panel). The renderer uses VTK's own offscreen render window (its own display connection and
/// OpenGL context), so even the loading of the OpenGL driver (340-460 ms for Qt's offscreen
/// surface on the GUI thread, measured) happens on the renderer's thread. Every VTK object is
/// made, used and destroyed on that thread.
///
/// The label text is not drawn into the image: the widget shows it (as Qt text, crisp at any
/// scale, and translated with the rest of the window).

#include "views/ShaftScene.h"

#include <QImage>
#include <QObject>
#include <QSize>
#include <QString>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace rotortwin::views
{

/// One frame: what is drawn, the image size, and the camera moves since the previous frame.
struct ShaftFrameRequest
{
  /// A new geometry (the actors are built again and the camera reset); empty: unchanged.
  std::optional<ShaftGeometry> geometry;
  /// Drawn displacement of every node [m] (already multiplied by the amplitude scale).
  std::vector<double> x, y;
  /// One polyline per probe station: drawn (x, y) of the shaft centre [m].
  std::vector<std::vector<std::array<double, 2>>> trails;
  /// Image size [device pixels].
  QSize sizePx;
  /// Extra radius the camera fit leaves for the deflection [m].
  double extraRadiusM = 0.0;
  bool trailsVisible = true;
  /// Increasing number of the request; the frame carries it back (a frame drawn for an older
  /// request than the one shown is dropped).
  quint64 serial = 0;
  bool resetCamera = false;
  /// Camera moves: turn about the view up and the horizontal axis [deg], zoom factor (> 1 in).
  double azimuthDeg = 0.0, elevationDeg = 0.0, zoom = 1.0;
};

class ShaftFrameRenderer : public QObject
{
  Q_OBJECT

public:
  ShaftFrameRenderer();
  ~ShaftFrameRenderer() override;

  /// On the renderer's thread: draw the request and emit frameReady, or failed when there is no
  /// OpenGL.
  void render(const ShaftFrameRequest& request);
  /// On the renderer's thread: draw the request and return the image (null when there is no
  /// OpenGL); frameReady is not emitted. For a caller that waits for the frame (export).
  QImage draw(const ShaftFrameRequest& request, double* renderMs = nullptr, bool* first = nullptr);
  /// On the renderer's thread: the visible parts' bounding box projected with the current
  /// camera, in fractions (0..1, origin bottom left) of a viewport of width / height `aspect`
  /// (left, bottom, right, top); all zero before the first frame.
  std::array<double, 4> projectedBounds(double aspect) const;
  /// On the renderer's thread, before its first render: lower its priority (nice kNice on
  /// Linux), so that software OpenGL's rendering yields the processor to the GUI thread and the
  /// live session's worker.
  void lowerPriority();
  static constexpr int kNice = 10;
  /// On the renderer's thread, before it ends: release VTK's OpenGL objects.
  void release();

Q_SIGNALS:
  /// The frame; renderMs is the wall time of the render; first marks the first frame (VTK's
  /// first render loads the driver and compiles its shaders).
  void frameReady(const QImage& image, double renderMs, bool first, quint64 serial);
  void failed(const QString& reason);

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

} // namespace rotortwin::views
