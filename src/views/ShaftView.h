#pragma once
/// The 3D shaft view of the main window: the shaft as a tube along z with its sections'
/// diameters, disks, bearings (pedestal blocks with springs) and probes (with their measuring
/// direction), animating a mode shape or an operating deflection with play, pause, speed and
/// amplitude scale, orbit trails at the probes, mouse rotate (left drag), zoom (wheel) and reset
/// (double-click or Reset view). Exports PNG.
///
/// The picture is drawn by a ThreadedShaftView: VTK renders on a thread of its own into images,
/// so neither VTK's first OpenGL render (about a second under Mesa's llvmpipe) nor any frame runs
/// on the GUI thread, and the window holds no QOpenGLWidget (which makes Qt compose the whole
/// window through OpenGL at every update: 130-175 ms per update under llvmpipe, measured). This
/// class adds the tool bar.

#include "views/ShaftScene.h"

#include <QImage>
#include <QRectF>
#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QToolButton;
class QCheckBox;

namespace rotortwin::views
{

class ThreadedShaftView;

class ShaftView : public QWidget
{
  Q_OBJECT

public:
  explicit ShaftView(QWidget* parent = nullptr);
  ~ShaftView() override;

  void setShaft(const ShaftGeometry& geometry);
  const ShaftGeometry& shaft() const;
  /// Replace the motion (shown from phase 0); the amplitude scale is reset so the largest
  /// displacement is drawn at kAutoScaleFraction of the shaft length unless setAutoScale(false).
  void setMotion(const ShaftMotion& motion);
  const ShaftMotion& motion() const;

  void play();
  void pause();
  bool isPlaying() const;
  /// Playback speed: animation cycles (harmonic) or recorded seconds (time samples) per second.
  void setPlaybackSpeed(double speed);
  double playbackSpeed() const;
  /// Drawn displacement = scale x true displacement.
  void setAmplitudeScale(double scale);
  double amplitudeScale() const;
  void setAutoScale(bool on);
  void setTrailsVisible(bool visible);
  bool trailsVisible() const;

  /// Show the motion at one animation phase in [0, 1) of its loop (0 = phase angle 0 / sample 0).
  void setAnimationPhase(double phase);
  double animationPhase() const;

  /// Camera: a 3/4 view of the whole rotor (shaft ends, disks, bearings, probes) fitted to the
  /// view's width / height. Until the user turns or zooms, the fit follows the view's size.
  void resetCamera();
  /// The visible parts' bounding box projected into the 3D view, in fractions of its width and
  /// height (0..1 is inside; y up). Waits for the renderer (tests).
  QRectF projectedRotorBounds() const;

  /// The 3D image of what is set now (waits for the renderer: tests), and the PNG export of
  /// the image shown.
  QImage renderImage();
  bool exportPng(const QString& path, QString* error = nullptr);

  /// The widget showing the image (takes the mouse).
  QWidget* renderWidget() const;

  static constexpr double kAutoScaleFraction = 0.08;

private:
  void updateLabel();
  void updateControls();

  ThreadedShaftView* m_render = nullptr;
  QToolButton* m_playButton = nullptr;
  QDoubleSpinBox* m_speedBox = nullptr;
  QDoubleSpinBox* m_scaleBox = nullptr;
  QCheckBox* m_trailsBox = nullptr;
  QLabel* m_label = nullptr;
};

} // namespace rotortwin::views
