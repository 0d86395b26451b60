#pragma once
/// The 3D shaft drawn off the GUI thread, for views that update while data arrives (the Live
/// panel): the shaft, disks, bearings and probes with a harmonic deflection (ShaftMotion) turning
/// at the playback speed, orbit trails at the probes, left drag to turn, wheel to zoom,
/// double-click to reset. Frames are rendered by a ShaftFrameRenderer on its own thread and
/// shown as images; the GUI thread only asks for frames (the newest request wins while one is
/// being drawn) and paints the finished image. Until the first frame is there (VTK's first
/// render compiles its shaders: about a second with software OpenGL) the view says so; the
/// first frame is drawn even while the view is hidden, so that a view made early (a tab not yet
/// shown) is ready when it is first shown.

#include "views/ShaftScene.h"

#include <QImage>
#include <QPoint>
#include <QThread>
#include <QWidget>

#include <optional>

class QLabel;
class QTimer;

namespace rotortwin::views
{

class ShaftFrameRenderer;
struct ShaftFrameRequest;

class ThreadedShaftView : public QWidget
{
  Q_OBJECT

public:
  explicit ThreadedShaftView(QWidget* parent = nullptr);
  ~ThreadedShaftView() override;

  void setShaft(const ShaftGeometry& geometry);
  /// The deflection (a harmonic motion; other kinds show the shaft at rest); the amplitude is
  /// scaled so the largest displacement is drawn at kAutoScaleFraction of the shaft length.
  void setMotion(const ShaftMotion& motion);
  const ShaftMotion& motion() const { return m_motion; }
  /// Turn the deflection at the playback speed [cycles per second] (default on, 0.5).
  void setAnimated(bool on);

  /// Frames shown so far, the newest one, and the render times [ms] (of the first frame, and
  /// the longest of the others), measured on the renderer's thread.
  int framesShown() const { return m_framesShown; }
  QImage frame() const { return m_image; }
  double firstRenderMs() const { return m_firstRenderMs; }
  double longestRenderMs() const { return m_longestRenderMs; }
  /// Longest paint of a frame on the GUI thread [ms].
  double longestPaintMs() const { return m_longestPaintMs; }
  /// A frame is being drawn or asked for.
  bool isRendering() const { return m_busy || m_wanted; }
  /// Why nothing is drawn (no OpenGL), empty otherwise.
  QString failure() const { return m_failure; }
  double amplitudeScale() const { return m_scale; }

  static constexpr double kAutoScaleFraction = 0.08;
  static constexpr int kFrameIntervalMs = 100;

protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

private:
  void requestFrame();
  void dispatch();
  void onFrame(const QImage& image, double renderMs, bool first);
  QRect imageRect() const;

  ShaftGeometry m_geometry;
  ShaftMotion m_motion;
  double m_scale = 1.0;
  double m_phase = 0.0;
  double m_cyclesPerS = 0.5;
  qint64 m_lastTickMs = 0;
  QLabel* m_label = nullptr;
  QTimer* m_timer = nullptr;
  QThread m_thread;
  ShaftFrameRenderer* m_renderer = nullptr;
  /// Camera moves and a new geometry not yet sent.
  std::optional<ShaftGeometry> m_newGeometry;
  bool m_resetCamera = false;
  double m_azimuthDeg = 0.0, m_elevationDeg = 0.0, m_zoom = 1.0;
  bool m_busy = false;
  bool m_wanted = false;
  bool m_dispatchPosted = false;
  QPoint m_dragFrom;
  QImage m_image;
  int m_framesShown = 0;
  double m_firstRenderMs = 0.0, m_longestRenderMs = 0.0, m_longestPaintMs = 0.0;
  QString m_failure;
};

} // namespace rotortwin::views
