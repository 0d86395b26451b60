#include "views/ShaftView.h"

#include "views/ThreadedShaftView.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSaveFile>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace rotortwin::views
{

static_assert(ShaftView::kAutoScaleFraction == ThreadedShaftView::kAutoScaleFraction);

ShaftView::ShaftView(QWidget* parent)
  : QWidget(parent)
  , m_render(new ThreadedShaftView(this))
{
  // Plays on Play only (a software OpenGL frame costs a processor for ~0.1 s).
  m_render->setAnimated(false);
  m_render->setCaptionVisible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  m_playButton = new QToolButton(this);
  m_playButton->setText(tr("Play"));
  m_playButton->setCheckable(true);
  connect(m_playButton, &QToolButton::toggled, this, [this](bool on) { on ? play() : pause(); });
  m_speedBox = new QDoubleSpinBox(this);
  m_speedBox->setRange(0.01, 100.0);
  m_speedBox->setDecimals(2);
  m_speedBox->setValue(m_render->playbackSpeed());
  m_speedBox->setToolTip(
    tr("Playback speed: cycles per second (harmonic) or recorded seconds per second (time)"));
  connect(
    m_speedBox, &QDoubleSpinBox::valueChanged, this, [this](double v) { setPlaybackSpeed(v); });
  m_scaleBox = new QDoubleSpinBox(this);
  m_scaleBox->setRange(0.0, 1e9);
  m_scaleBox->setDecimals(1);
  m_scaleBox->setValue(m_render->amplitudeScale());
  m_scaleBox->setToolTip(tr("Amplitude scale: drawn displacement / true displacement"));
  connect(m_scaleBox,
          &QDoubleSpinBox::valueChanged,
          this,
          [this](double v)
          {
            m_render->setAutoScale(false);
            setAmplitudeScale(v);
          });
  m_trailsBox = new QCheckBox(tr("Orbit trails"), this);
  m_trailsBox->setChecked(m_render->trailsVisible());
  connect(m_trailsBox, &QCheckBox::toggled, this, [this](bool on) { setTrailsVisible(on); });
  auto* reset = new QToolButton(this);
  reset->setText(tr("Reset view"));
  connect(reset, &QToolButton::clicked, this, [this] { resetCamera(); });
  m_label = new QLabel(this);
  // The motion's description is clipped rather than widening the window (full text in the
  // tooltip).
  m_label->setMinimumWidth(40);
  m_label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  bar->addWidget(m_playButton);
  bar->addWidget(new QLabel(tr("Speed"), this));
  bar->addWidget(m_speedBox);
  bar->addWidget(new QLabel(tr("Scale"), this));
  bar->addWidget(m_scaleBox);
  bar->addWidget(m_trailsBox);
  bar->addWidget(reset);
  bar->addWidget(m_label, 1);
  layout->addLayout(bar);
  layout->addWidget(m_render, 1);
  connect(m_render, &ThreadedShaftView::phaseChanged, this, [this] { updateLabel(); });
}

ShaftView::~ShaftView() = default;

void ShaftView::setShaft(const ShaftGeometry& geometry)
{
  // A model edit that leaves the geometry as it was (live tuning of a bearing) keeps the
  // user's camera; a new geometry goes back to the home view.
  m_render->setShaft(geometry);
}

const ShaftGeometry& ShaftView::shaft() const
{
  return m_render->shaft();
}

void ShaftView::setMotion(const ShaftMotion& motion)
{
  m_render->setMotion(motion);
  {
    const QSignalBlocker block(m_scaleBox);
    m_scaleBox->setValue(m_render->amplitudeScale());
  }
  m_render->setAnimationPhase(0.0);
  if (motion.kind == ShaftMotion::Kind::None)
    pause();
  updateLabel();
}

const ShaftMotion& ShaftView::motion() const
{
  return m_render->motion();
}

void ShaftView::play()
{
  if (motion().kind == ShaftMotion::Kind::None)
    return;
  m_render->setAnimated(true);
  updateControls();
}

void ShaftView::pause()
{
  m_render->setAnimated(false);
  updateControls();
}

bool ShaftView::isPlaying() const
{
  return m_render->isAnimated();
}

void ShaftView::setPlaybackSpeed(double speed)
{
  if (!(speed > 0.0) || !std::isfinite(speed))
    return;
  m_render->setPlaybackSpeed(speed);
  const QSignalBlocker block(m_speedBox);
  m_speedBox->setValue(speed);
}

double ShaftView::playbackSpeed() const
{
  return m_render->playbackSpeed();
}

void ShaftView::setAmplitudeScale(double scale)
{
  if (!(scale >= 0.0) || !std::isfinite(scale))
    return;
  m_render->setAmplitudeScale(scale);
  {
    const QSignalBlocker block(m_scaleBox);
    m_scaleBox->setValue(scale);
  }
  updateLabel();
}

double ShaftView::amplitudeScale() const
{
  return m_render->amplitudeScale();
}

void ShaftView::setAutoScale(bool on)
{
  m_render->setAutoScale(on);
}

void ShaftView::setTrailsVisible(bool visible)
{
  m_render->setTrailsVisible(visible);
  const QSignalBlocker block(m_trailsBox);
  m_trailsBox->setChecked(visible);
}

bool ShaftView::trailsVisible() const
{
  return m_render->trailsVisible();
}

void ShaftView::setAnimationPhase(double phase)
{
  m_render->setAnimationPhase(phase);
}

double ShaftView::animationPhase() const
{
  return m_render->animationPhase();
}

void ShaftView::resetCamera()
{
  m_render->resetCamera();
}

QRectF ShaftView::projectedRotorBounds() const
{
  return m_render->projectedRotorBounds();
}

QWidget* ShaftView::renderWidget() const
{
  return m_render;
}

QImage ShaftView::renderImage()
{
  return m_render->renderNow();
}

bool ShaftView::exportPng(const QString& path, QString* error)
{
  // The image shown (what the user sees; no wait for the renderer), or the first one.
  const QImage image = m_render->frame().isNull() ? m_render->renderNow() : m_render->frame();
  QSaveFile file(path);
  const bool ok =
    !image.isNull() && file.open(QIODevice::WriteOnly) && image.save(&file, "PNG") && file.commit();
  if (!ok && error)
    *error = image.isNull() ? tr("The 3D view has no image to export (no OpenGL context?)")
                            : tr("Cannot write %1: %2").arg(path, file.errorString());
  return ok;
}

void ShaftView::updateLabel()
{
  const ShaftMotion& m = motion();
  QString text = m.label;
  const double phase = animationPhase();
  if (m.kind == ShaftMotion::Kind::Harmonic)
    text += tr("   phase %1°").arg(360.0 * phase, 0, 'f', 0);
  else if (m.kind == ShaftMotion::Kind::TimeSamples && m.sampleCount() > 0 && m.sampleRateHz > 0.0)
  {
    const std::size_t count = m.sampleCount();
    const std::size_t k = std::min(count - 1, static_cast<std::size_t>(phase * count));
    text += tr("   t = %1 s").arg(k / m.sampleRateHz, 0, 'f', 4);
  }
  if (m.kind != ShaftMotion::Kind::None)
    text += tr("   scale x%1").arg(amplitudeScale(), 0, 'g', 3);
  m_label->setText(text);
  m_label->setToolTip(text);
}

void ShaftView::updateControls()
{
  const QSignalBlocker block(m_playButton);
  m_playButton->setChecked(isPlaying());
  m_playButton->setText(isPlaying() ? tr("Pause") : tr("Play"));
}

} // namespace rotortwin::views
