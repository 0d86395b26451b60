#pragma once
/// The 3D shaft view: the shaft as a tube along z with its sections' diameters, disks, bearings
/// (pedestal blocks with springs) and probes (with their measuring direction), animating a mode
/// shape or an operating deflection with play, pause, speed and amplitude scale, orbit trails at
/// the probes, mouse rotate (left drag) and zoom (wheel). Exports PNG.
///
/// Panels talk to this class only; the VTK types stay in the module it loads when the first
/// view is made (ShaftRenderBackend.h). When the module cannot be loaded, the view says so in
/// place of the picture.

#include "views/ShaftScene.h"

#include <QImage>
#include <QWidget>

#include <memory>

class QDoubleSpinBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;
class QCheckBox;
class QOpenGLWidget;

namespace rotortwin::views
{

class ShaftRenderBackend;

class ShaftView : public QWidget
{
  Q_OBJECT

public:
  explicit ShaftView(QWidget* parent = nullptr);
  ~ShaftView() override;

  void setShaft(const ShaftGeometry& geometry);
  const ShaftGeometry& shaft() const { return m_geometry; }
  /// Replace the motion; the amplitude scale is reset so the largest displacement is drawn at
  /// kAutoScaleFraction of the shaft length unless setAutoScale(false).
  void setMotion(const ShaftMotion& motion);
  const ShaftMotion& motion() const { return m_motion; }

  void play();
  void pause();
  bool isPlaying() const;
  /// Playback speed: animation cycles (harmonic) or recorded seconds (time samples) per second.
  void setPlaybackSpeed(double speed);
  double playbackSpeed() const { return m_speed; }
  /// Drawn displacement = scale x true displacement.
  void setAmplitudeScale(double scale);
  double amplitudeScale() const { return m_scale; }
  void setAutoScale(bool on) { m_autoScale = on; }
  void setTrailsVisible(bool visible);
  bool trailsVisible() const { return m_trails; }

  /// Show the motion at one animation phase in [0, 1) of its loop (0 = phase angle 0 / sample 0).
  void setAnimationPhase(double phase);
  double animationPhase() const { return m_phase; }

  /// Camera: a 3/4 view of the whole rotor (shaft ends, disks, bearings, probes) fitted to the
  /// view's width / height. Until the user turns or zooms, the fit follows the view's size.
  void resetCamera();
  /// The visible parts' bounding box projected into the 3D view, in fractions of its width and
  /// height (0..1 is inside; y up).
  QRectF projectedRotorBounds() const;

  /// The rendered 3D image (grabFramebuffer), and its export as PNG.
  QImage renderImage();
  bool exportPng(const QString& path, QString* error = nullptr);

  /// The OpenGL widget showing the scene (nullptr when the 3D module could not be loaded).
  QOpenGLWidget* renderWidget() const { return m_render; }

  static constexpr double kAutoScaleFraction = 0.08;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  double viewAspect() const;
  void advance();
  void updateScene();
  void updateControls();

  ShaftGeometry m_geometry;
  ShaftMotion m_motion;
  std::unique_ptr<ShaftRenderBackend> m_backend;
  QOpenGLWidget* m_render = nullptr;
  QTimer* m_timer = nullptr;
  QToolButton* m_playButton = nullptr;
  QDoubleSpinBox* m_speedBox = nullptr;
  QDoubleSpinBox* m_scaleBox = nullptr;
  QCheckBox* m_trailsBox = nullptr;
  QLabel* m_label = nullptr;
  double m_speed = 0.5;
  double m_scale = 1.0;
  bool m_autoScale = true;
  bool m_trails = true;
  bool m_cameraAtHome = true; ///< not turned or zoomed since the last reset
  double m_phase = 0.0;
  qint64 m_lastTickMs = 0;
};

} // namespace rotortwin::views
