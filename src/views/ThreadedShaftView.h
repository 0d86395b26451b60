#pragma once
/// The 3D shaft drawn off the GUI thread (the Live panel's view, and the main window's 3D tab
/// through ShaftView): the shaft, disks, bearings and probes with a deflection (ShaftMotion: a
/// harmonic shape turning at the playback speed, or time samples played in a loop), orbit
/// trails at the probes, left drag to turn, wheel to zoom, double-click to reset. Frames are
/// rendered by a ShaftFrameRenderer on its own thread and shown as images; the GUI thread only asks
/// for frames (the newest request wins while one is being drawn) and paints the finished image.
/// Until the first frame is there (VTK's first render compiles its shaders: about a second with
/// software OpenGL) the view says so; the first frame is drawn even while the view is hidden, so
/// that a view made early (a tab not yet shown) is ready when it is first shown.

#include "views/ShaftScene.h"

#include <QImage>
#include <QPoint>
#include <QRectF>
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
  const ShaftGeometry& shaft() const { return m_geometry; }
  /// The deflection; unless setAutoScale(false) the amplitude is scaled so the largest
  /// displacement is drawn at kAutoScaleFraction of the shaft length. The animation phase is
  /// kept (a live view's new revolution goes on turning).
  void setMotion(const ShaftMotion& motion);
  const ShaftMotion& motion() const { return m_motion; }
  /// Turn the deflection at the playback speed (default on).
  void setAnimated(bool on);
  bool isAnimated() const;
  /// Playback speed: animation cycles (harmonic) or recorded seconds (time samples) per second
  /// (default 0.5).
  void setPlaybackSpeed(double speed);
  double playbackSpeed() const { return m_cyclesPerS; }
  /// Show the motion at one phase in [0, 1) of its loop (0 = phase angle 0 / sample 0).
  void setAnimationPhase(double phase);
  double animationPhase() const { return m_phase; }
  /// Drawn displacement = scale x true displacement.
  void setAmplitudeScale(double scale);
  void setAutoScale(bool on) { m_autoScale = on; }
  void setTrailsVisible(bool visible);
  bool trailsVisible() const { return m_trailsVisible; }
  /// The motion's label above the image (default shown; ShaftView shows it in its tool bar).
  void setCaptionVisible(bool visible);
  /// Back to the home view: a 3/4 view of the whole rotor fitted to the view. Until the user
  /// turns or zooms, the home view follows the view's size.
  void resetCamera();

  /// Waits for the renderer to draw what is set now and returns that image (the first frame
  /// takes about a second with software OpenGL); null when there is no OpenGL. For tests and
  /// for an export when no frame is shown yet.
  QImage renderNow();
  /// The visible parts' bounding box projected into the view, in fractions of its width and
  /// height (0..1 is inside; y up), for the camera of what is set now (waits like renderNow).
  QRectF projectedRotorBounds();

  /// Frames shown so far, the newest one, and the render times [ms] (of the first frame, and
  /// the longest of the others), measured on the renderer's thread.
  int framesShown() const { return m_framesShown; }
  QImage frame() const { return m_image; }
  double firstRenderMs() const { return m_firstRenderMs; }
  double longestRenderMs() const { return m_longestRenderMs; }
  /// Longest paint of a frame on the GUI thread [ms].
  double longestPaintMs() const { return m_longestPaintMs; }
  /// A frame is being drawn or asked for. While the deflection is animated and a frame takes
  /// longer than kFrameIntervalMs (software OpenGL on a loaded machine) this stays true.
  bool isRendering() const { return m_busy || m_wanted; }
  /// A mark for everything set so far (camera moves, size, motion): the serial of the request
  /// that will carry it. hasShown(mark) is true once a frame of that request or a newer one is
  /// shown, whether or not the animation has asked for more frames since.
  quint64 frameMark() const { return m_wanted ? m_serial + 1 : m_serial; }
  bool hasShown(quint64 mark) const { return m_framesShown > 0 && m_shownSerial >= mark; }
  /// The frame pipeline's state in words (frames and serials shown and asked for, busy, asked,
  /// visible, failure), for a test's failure message and a bug report.
  QString renderState() const;
  /// Why nothing is drawn (no OpenGL), empty otherwise.
  QString failure() const { return m_failure; }
  double amplitudeScale() const { return m_scale; }

  static constexpr double kAutoScaleFraction = 0.08;
  static constexpr int kFrameIntervalMs = 100;

Q_SIGNALS:
  /// The animation phase moved (by playing or setAnimationPhase).
  void phaseChanged(double phase);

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
  /// The request for what is set now; takes the pending camera moves and geometry.
  ShaftFrameRequest takeRequest();
  void onFrame(const QImage& image, double renderMs, bool first, quint64 serial);
  QRect imageRect() const;
  double imageAspect() const;

  ShaftGeometry m_geometry;
  ShaftMotion m_motion;
  double m_scale = 1.0;
  bool m_autoScale = true;
  bool m_trailsVisible = true;
  bool m_cameraAtHome = true; ///< not turned or zoomed since the last reset
  quint64 m_serial = 0;       ///< of the last request
  quint64 m_shownSerial = 0;  ///< of the image shown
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
