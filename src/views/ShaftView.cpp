#include "views/ShaftView.h"

#include "views/ShaftRenderBackend.h"

#include <QCheckBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QImageWriter>
#include <QLabel>
#include <QOpenGLWidget>
#include <QSaveFile>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotortwin::views
{

namespace
{
constexpr int kFrameIntervalMs = 33;
/// Points of a harmonic orbit trail (one full cycle), and samples of a time-response trail.
constexpr int kHarmonicTrailPoints = 73;
constexpr std::size_t kTimeTrailSamples = 400;

double interpolate(const std::vector<double>& z, const std::vector<double>& v, double at)
{
  if (z.empty() || v.size() < z.size())
    return 0.0;
  if (at <= z.front())
    return v.front();
  if (at >= z.back())
    return v[z.size() - 1];
  const std::size_t i =
    static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), at) - z.begin());
  const double u = (at - z[i - 1]) / (z[i] - z[i - 1]);
  return v[i - 1] + u * (v[i] - v[i - 1]);
}

std::complex<double> interpolate(const std::vector<double>& z,
                                 const std::vector<std::complex<double>>& v,
                                 double at)
{
  if (z.empty() || v.size() < z.size())
    return {};
  if (at <= z.front())
    return v.front();
  if (at >= z.back())
    return v[z.size() - 1];
  const std::size_t i =
    static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), at) - z.begin());
  const double u = (at - z[i - 1]) / (z[i] - z[i - 1]);
  return v[i - 1] + u * (v[i] - v[i - 1]);
}
} // namespace

ShaftView::ShaftView(QWidget* parent)
  : QWidget(parent)
  , m_timer(new QTimer(this))
{
  QString moduleError;
  m_backend = createShaftRenderBackend(this, &moduleError);
  m_render = m_backend ? m_backend->widget() : nullptr;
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
  m_speedBox->setValue(m_speed);
  m_speedBox->setToolTip(
    tr("Playback speed: cycles per second (harmonic) or recorded seconds per second (time)"));
  connect(
    m_speedBox, &QDoubleSpinBox::valueChanged, this, [this](double v) { setPlaybackSpeed(v); });
  m_scaleBox = new QDoubleSpinBox(this);
  m_scaleBox->setRange(0.0, 1e9);
  m_scaleBox->setDecimals(1);
  m_scaleBox->setValue(m_scale);
  m_scaleBox->setToolTip(tr("Amplitude scale: drawn displacement / true displacement"));
  connect(m_scaleBox,
          &QDoubleSpinBox::valueChanged,
          this,
          [this](double v)
          {
            m_autoScale = false;
            setAmplitudeScale(v);
          });
  m_trailsBox = new QCheckBox(tr("Orbit trails"), this);
  m_trailsBox->setChecked(m_trails);
  connect(m_trailsBox, &QCheckBox::toggled, this, [this](bool on) { setTrailsVisible(on); });
  auto* reset = new QToolButton(this);
  reset->setText(tr("Reset view"));
  connect(reset, &QToolButton::clicked, this, [this] { resetCamera(); });
  m_label = new QLabel(this);
  // The motion's description is clipped rather than widening the window (full text in the
  // tooltip).
  m_label->setMinimumWidth(40);
  bar->addWidget(m_playButton);
  bar->addWidget(new QLabel(tr("Speed"), this));
  bar->addWidget(m_speedBox);
  bar->addWidget(new QLabel(tr("Scale"), this));
  bar->addWidget(m_scaleBox);
  bar->addWidget(m_trailsBox);
  bar->addWidget(reset);
  bar->addWidget(m_label, 1);
  layout->addLayout(bar);
  if (m_render)
  {
    layout->addWidget(m_render, 1);
    m_render->installEventFilter(this);
  }
  else
  {
    auto* missing = new QLabel(moduleError, this);
    missing->setWordWrap(true);
    missing->setAlignment(Qt::AlignCenter);
    layout->addWidget(missing, 1);
  }

  m_timer->setInterval(kFrameIntervalMs);
  connect(m_timer, &QTimer::timeout, this, [this] { advance(); });
}

ShaftView::~ShaftView() = default;

void ShaftView::setShaft(const ShaftGeometry& geometry)
{
  // A model edit that leaves the geometry as it was (live tuning of a bearing) keeps the
  // actors and the user's camera.
  if (geometry == m_geometry && !geometry.sections.empty())
    return;
  m_geometry = geometry;
  if (m_backend)
  {
    m_backend->build(m_geometry);
    m_backend->setTrailsVisible(m_trails);
  }
  resetCamera();
  updateScene();
}

void ShaftView::setMotion(const ShaftMotion& motion)
{
  m_motion = motion;
  if (m_autoScale)
  {
    double maxDisp = 0.0;
    if (m_motion.kind == ShaftMotion::Kind::Harmonic)
    {
      for (const auto& v : m_motion.x)
        maxDisp = std::max(maxDisp, std::abs(v));
      for (const auto& v : m_motion.y)
        maxDisp = std::max(maxDisp, std::abs(v));
    }
    else if (m_motion.kind == ShaftMotion::Kind::TimeSamples)
    {
      for (const auto& row : m_motion.xSamples)
        for (double v : row)
          maxDisp = std::max(maxDisp, std::abs(v));
      for (const auto& row : m_motion.ySamples)
        for (double v : row)
          maxDisp = std::max(maxDisp, std::abs(v));
    }
    if (maxDisp > 0.0 && std::isfinite(maxDisp))
      m_scale = kAutoScaleFraction * std::max(m_geometry.lengthM(), 1e-3) / maxDisp;
    const QSignalBlocker block(m_scaleBox);
    m_scaleBox->setValue(m_scale);
  }
  m_phase = 0.0;
  updateScene();
}

void ShaftView::play()
{
  if (m_motion.kind == ShaftMotion::Kind::None)
    return;
  m_lastTickMs = QDateTime::currentMSecsSinceEpoch();
  m_timer->start();
  updateControls();
}

void ShaftView::pause()
{
  m_timer->stop();
  updateControls();
}

bool ShaftView::isPlaying() const
{
  return m_timer->isActive();
}

void ShaftView::setPlaybackSpeed(double speed)
{
  if (!(speed > 0.0) || !std::isfinite(speed))
    return;
  m_speed = speed;
  const QSignalBlocker block(m_speedBox);
  m_speedBox->setValue(speed);
}

void ShaftView::setAmplitudeScale(double scale)
{
  if (!(scale >= 0.0) || !std::isfinite(scale))
    return;
  m_scale = scale;
  {
    const QSignalBlocker block(m_scaleBox);
    m_scaleBox->setValue(scale);
  }
  updateScene();
}

void ShaftView::setTrailsVisible(bool visible)
{
  m_trails = visible;
  if (m_backend)
    m_backend->setTrailsVisible(visible);
  const QSignalBlocker block(m_trailsBox);
  m_trailsBox->setChecked(visible);
  if (m_render)
    m_render->update();
}

void ShaftView::setAnimationPhase(double phase)
{
  if (!std::isfinite(phase))
    return;
  m_phase = phase - std::floor(phase);
  updateScene();
}

double ShaftView::viewAspect() const
{
  return m_render && m_render->height() > 0 ? double(m_render->width()) / m_render->height() : 1.0;
}

void ShaftView::resetCamera()
{
  // Room for the deflection drawn at the automatic scale (the largest displacement is drawn
  // at kAutoScaleFraction of the shaft length), whether or not a motion is shown yet.
  const double extra = kAutoScaleFraction * std::max(m_geometry.lengthM(), 0.0);
  m_cameraAtHome = true;
  if (!m_backend)
    return;
  m_backend->resetCamera(viewAspect(), extra);
  m_render->update();
}

QRectF ShaftView::projectedRotorBounds() const
{
  if (!m_backend)
    return {};
  const auto b = m_backend->projectedBounds(viewAspect());
  return QRectF(QPointF(b[0], b[1]), QPointF(b[2], b[3]));
}

bool ShaftView::eventFilter(QObject* watched, QEvent* event)
{
  if (m_render && watched == m_render)
  {
    switch (event->type())
    {
      case QEvent::MouseButtonPress:
      case QEvent::Wheel:
        m_cameraAtHome = false;
        break;
      case QEvent::Resize:
        // The home view follows the window's shape until the user moves the camera.
        if (m_cameraAtHome)
          resetCamera();
        break;
      default:
        break;
    }
  }
  return QWidget::eventFilter(watched, event);
}

QImage ShaftView::renderImage()
{
  return m_render ? m_render->grabFramebuffer() : QImage();
}

bool ShaftView::exportPng(const QString& path, QString* error)
{
  const QImage image = renderImage();
  QSaveFile file(path);
  const bool ok =
    !image.isNull() && file.open(QIODevice::WriteOnly) && image.save(&file, "PNG") && file.commit();
  if (!ok && error)
    *error = image.isNull() ? tr("The 3D view has no image to export (no OpenGL context?)")
                            : tr("Cannot write %1: %2").arg(path, file.errorString());
  return ok;
}

void ShaftView::advance()
{
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  const double elapsedS = std::clamp((now - m_lastTickMs) / 1000.0, 0.0, 0.25);
  m_lastTickMs = now;
  double loopS = 1.0; // one harmonic cycle
  if (m_motion.kind == ShaftMotion::Kind::TimeSamples && m_motion.sampleRateHz > 0.0)
    loopS = std::max(1e-6, static_cast<double>(m_motion.sampleCount()) / m_motion.sampleRateHz);
  setAnimationPhase(m_phase + elapsedS * m_speed / loopS);
}

void ShaftView::updateScene()
{
  const std::vector<double>& z = m_geometry.nodePositionsM;
  const std::size_t n = z.size();
  std::vector<double> x(n, 0.0), y(n, 0.0);
  std::vector<std::vector<std::array<double, 2>>> trails(m_geometry.probes.size());
  QString text = m_motion.label;

  if (m_motion.kind == ShaftMotion::Kind::Harmonic && m_motion.x.size() >= n &&
      m_motion.y.size() >= n)
  {
    const double theta = 2.0 * std::numbers::pi * m_phase;
    const std::complex<double> e = std::polar(1.0, theta);
    for (std::size_t i = 0; i < n; ++i)
    {
      x[i] = m_scale * (m_motion.x[i] * e).real();
      y[i] = m_scale * (m_motion.y[i] * e).real();
    }
    for (std::size_t p = 0; p < m_geometry.probes.size(); ++p)
    {
      const double zp = m_geometry.probes[p].positionM;
      const auto X = interpolate(z, m_motion.x, zp);
      const auto Y = interpolate(z, m_motion.y, zp);
      for (int k = 0; k < kHarmonicTrailPoints; ++k)
      {
        const auto ek = std::polar(1.0, 2.0 * std::numbers::pi * k / (kHarmonicTrailPoints - 1));
        trails[p].push_back({ m_scale * (X * ek).real(), m_scale * (Y * ek).real() });
      }
    }
    text += tr("   phase %1°").arg(360.0 * m_phase, 0, 'f', 0);
  }
  else if (m_motion.kind == ShaftMotion::Kind::TimeSamples && m_motion.sampleCount() > 0)
  {
    const std::size_t count = m_motion.sampleCount();
    const std::size_t k = std::min(count - 1, static_cast<std::size_t>(m_phase * count));
    auto row =
      [&](const std::vector<std::vector<double>>& s, std::size_t j, std::vector<double>& out)
    {
      for (std::size_t i = 0; i < n && i < s[j].size(); ++i)
        out[i] = m_scale * s[j][i];
    };
    row(m_motion.xSamples, k, x);
    if (k < m_motion.ySamples.size())
      row(m_motion.ySamples, k, y);
    const std::size_t first = k >= kTimeTrailSamples ? k - kTimeTrailSamples : 0;
    std::vector<double> xs(n), ys(n);
    for (std::size_t j = first; j <= k; ++j)
    {
      std::fill(xs.begin(), xs.end(), 0.0);
      std::fill(ys.begin(), ys.end(), 0.0);
      row(m_motion.xSamples, j, xs);
      if (j < m_motion.ySamples.size())
        row(m_motion.ySamples, j, ys);
      for (std::size_t p = 0; p < m_geometry.probes.size(); ++p)
      {
        const double zp = m_geometry.probes[p].positionM;
        trails[p].push_back({ interpolate(z, xs, zp), interpolate(z, ys, zp) });
      }
    }
    if (m_motion.sampleRateHz > 0.0)
      text += tr("   t = %1 s").arg(k / m_motion.sampleRateHz, 0, 'f', 4);
  }
  if (m_motion.kind != ShaftMotion::Kind::None)
    text += tr("   scale x%1").arg(m_scale, 0, 'g', 3);

  m_label->setText(text);
  m_label->setToolTip(text);
  if (!m_backend)
    return;
  m_backend->setDeflection(x, y);
  m_backend->setTrails(trails);
  m_backend->setLabel(text);
  m_render->update();
}

void ShaftView::updateControls()
{
  const QSignalBlocker block(m_playButton);
  m_playButton->setChecked(isPlaying());
  m_playButton->setText(isPlaying() ? tr("Pause") : tr("Play"));
}

} // namespace rotortwin::views
