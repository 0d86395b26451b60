#include "views/ThreadedShaftView.h"

#include "views/ShaftFrameRenderer.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace rotortwin::views
{

namespace
{
/// Points of a harmonic orbit trail (one full cycle), and samples of a time-response trail.
constexpr int kTrailPoints = 73;
constexpr std::size_t kTimeTrailSamples = 400;

double interpolate(const std::vector<double>& z, const std::vector<double>& v, double at)
{
  if (z.empty() || v.size() < z.size())
    return 0.0;
  if (at <= z.front())
    return v.front();
  if (at >= z.back())
    return v[z.size() - 1];
  const auto i = static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), at) - z.begin());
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
  const auto i = static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), at) - z.begin());
  const double u = (at - z[i - 1]) / (z[i] - z[i - 1]);
  return v[i - 1] + u * (v[i] - v[i - 1]);
}
} // namespace

ThreadedShaftView::ThreadedShaftView(QWidget* parent)
  : QWidget(parent)
  , m_label(new QLabel(this))
  , m_timer(new QTimer(this))
{
  setMinimumSize(200, 150);
  setAttribute(Qt::WA_OpaquePaintEvent);
  m_label->setMinimumWidth(40);
  m_label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  m_label->setAutoFillBackground(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_label);
  layout->addStretch(1);
  setToolTip(tr("Left drag: turn; wheel: zoom; double-click: reset the view"));

  m_renderer = new ShaftFrameRenderer;
  m_renderer->moveToThread(&m_thread);
  connect(m_renderer,
          &ShaftFrameRenderer::frameReady,
          this,
          [this](const QImage& image, double renderMs, bool first, quint64 serial)
          {
            m_busy = false;
            onFrame(image, renderMs, first, serial);
          });
  connect(m_renderer,
          &ShaftFrameRenderer::failed,
          this,
          [this](const QString& why)
          {
            m_failure = why;
            m_busy = false;
            update();
          });
  m_thread.setObjectName(QStringLiteral("shaft renderer"));
  m_thread.start();
  ShaftFrameRenderer* renderer = m_renderer;
  QMetaObject::invokeMethod(renderer, [renderer] { renderer->lowerPriority(); });
  m_timer->setInterval(kFrameIntervalMs);
  connect(m_timer,
          &QTimer::timeout,
          this,
          [this]
          {
            const qint64 now = QDateTime::currentMSecsSinceEpoch();
            const double dt = std::clamp((now - m_lastTickMs) / 1000.0, 0.0, 0.25);
            m_lastTickMs = now;
            double loopS = 1.0; // one harmonic cycle
            if (m_motion.kind == ShaftMotion::Kind::TimeSamples && m_motion.sampleRateHz > 0.0)
              loopS =
                std::max(1e-6, static_cast<double>(m_motion.sampleCount()) / m_motion.sampleRateHz);
            m_phase = std::fmod(m_phase + dt * m_cyclesPerS / loopS, 1.0);
            Q_EMIT phaseChanged(m_phase);
            if (isVisible() && m_motion.kind != ShaftMotion::Kind::None)
              requestFrame();
          });
  m_lastTickMs = QDateTime::currentMSecsSinceEpoch();
  m_timer->start();
}

ThreadedShaftView::~ThreadedShaftView()
{
  // The renderer's GL objects go on its own thread (it may still be drawing a frame).
  ShaftFrameRenderer* r = m_renderer;
  QMetaObject::invokeMethod(
    r, [r] { r->release(); }, Qt::BlockingQueuedConnection);
  m_thread.quit();
  m_thread.wait();
  delete m_renderer;
}

void ThreadedShaftView::setShaft(const ShaftGeometry& geometry)
{
  if (geometry == m_geometry && !geometry.sections.empty())
    return;
  m_geometry = geometry;
  m_newGeometry = geometry;
  requestFrame();
}

void ThreadedShaftView::setMotion(const ShaftMotion& motion)
{
  m_motion = motion;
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
  if (m_autoScale && maxDisp > 0.0 && std::isfinite(maxDisp))
    m_scale = kAutoScaleFraction * std::max(m_geometry.lengthM(), 1e-3) / maxDisp;
  const QString text = m_motion.label.isEmpty()
                         ? QString()
                         : m_motion.label + tr("   scale x%1").arg(m_scale, 0, 'g', 3);
  m_label->setText(text);
  m_label->setToolTip(text);
  requestFrame();
}

void ThreadedShaftView::setAnimated(bool on)
{
  if (on && !m_timer->isActive())
    m_lastTickMs = QDateTime::currentMSecsSinceEpoch();
  on ? m_timer->start() : m_timer->stop();
}

bool ThreadedShaftView::isAnimated() const
{
  return m_timer->isActive();
}

void ThreadedShaftView::setPlaybackSpeed(double speed)
{
  if (speed > 0.0 && std::isfinite(speed))
    m_cyclesPerS = speed;
}

void ThreadedShaftView::setAnimationPhase(double phase)
{
  if (!std::isfinite(phase))
    return;
  m_phase = phase - std::floor(phase);
  Q_EMIT phaseChanged(m_phase);
  requestFrame();
}

void ThreadedShaftView::setAmplitudeScale(double scale)
{
  if (!(scale >= 0.0) || !std::isfinite(scale))
    return;
  m_scale = scale;
  requestFrame();
}

void ThreadedShaftView::setTrailsVisible(bool visible)
{
  m_trailsVisible = visible;
  requestFrame();
}

void ThreadedShaftView::setCaptionVisible(bool visible)
{
  m_label->setVisible(visible);
  requestFrame();
}

void ThreadedShaftView::resetCamera()
{
  m_resetCamera = true;
  m_cameraAtHome = true;
  m_azimuthDeg = m_elevationDeg = 0.0;
  m_zoom = 1.0;
  requestFrame();
}

QImage ThreadedShaftView::renderNow()
{
  if (!m_renderer || !m_failure.isEmpty() || m_geometry.sections.empty())
    return m_image;
  ShaftFrameRequest r = takeRequest();
  m_wanted = false;
  QImage image;
  double ms = 0.0;
  bool first = false;
  ShaftFrameRenderer* renderer = m_renderer;
  // Queued behind a frame being drawn; that frame's image is then older than this one and
  // dropped when it arrives.
  QMetaObject::invokeMethod(
    renderer,
    [renderer, &r, &image, &ms, &first] { image = renderer->draw(r, &ms, &first); },
    Qt::BlockingQueuedConnection);
  if (!image.isNull())
    onFrame(image, ms, first, r.serial);
  return image;
}

QRectF ThreadedShaftView::projectedRotorBounds()
{
  renderNow();
  std::array<double, 4> b{};
  const double aspect = imageAspect();
  ShaftFrameRenderer* renderer = m_renderer;
  QMetaObject::invokeMethod(
    renderer,
    [renderer, aspect, &b] { b = renderer->projectedBounds(aspect); },
    Qt::BlockingQueuedConnection);
  return QRectF(QPointF(b[0], b[1]), QPointF(b[2], b[3]));
}

double ThreadedShaftView::imageAspect() const
{
  const QRect area = imageRect();
  return area.height() > 0 ? double(area.width()) / area.height() : 1.0;
}

QString ThreadedShaftView::renderState() const
{
  return QStringLiteral("%1 frames shown (newest of request %2, %3 x %4 px), last request %5, "
                        "drawing %6, asked %7, visible %8, failure \"%9\"")
    .arg(m_framesShown)
    .arg(m_shownSerial)
    .arg(m_image.width())
    .arg(m_image.height())
    .arg(m_serial)
    .arg(m_busy ? QStringLiteral("yes") : QStringLiteral("no"))
    .arg(m_wanted ? QStringLiteral("yes") : QStringLiteral("no"))
    .arg(isVisible() ? QStringLiteral("yes") : QStringLiteral("no"))
    .arg(m_failure);
}

QRect ThreadedShaftView::imageRect() const
{
  const int top = m_label->isVisible() ? m_label->height() : 0;
  return QRect(0, top, width(), std::max(1, height() - top));
}

void ThreadedShaftView::requestFrame()
{
  // Sent from the event loop, so that what one GUI turn changes (a shaft and its motion) goes
  // in one frame.
  m_wanted = true;
  if (!m_busy && !m_dispatchPosted)
  {
    m_dispatchPosted = true;
    QTimer::singleShot(0,
                       this,
                       [this]
                       {
                         m_dispatchPosted = false;
                         if (!m_busy)
                           dispatch();
                       });
  }
}

void ThreadedShaftView::dispatch()
{
  // While hidden only the first frame is drawn (it compiles VTK's shaders, so the view is
  // ready when it is first shown).
  // Nothing is drawn before there is a shaft (the first frame shows it, the note stays until).
  if (!m_renderer || m_busy || !m_wanted || !m_failure.isEmpty() || m_geometry.sections.empty() ||
      (!isVisible() && m_framesShown > 0))
    return;
  m_wanted = false;
  ShaftFrameRequest r = takeRequest();
  m_busy = true;
  ShaftFrameRenderer* renderer = m_renderer;
  QMetaObject::invokeMethod(
    renderer, [renderer, r = std::move(r)] { renderer->render(r); }, Qt::QueuedConnection);
}

ShaftFrameRequest ThreadedShaftView::takeRequest()
{
  ShaftFrameRequest r;
  r.geometry = std::move(m_newGeometry);
  m_newGeometry.reset();
  r.resetCamera = m_resetCamera;
  r.azimuthDeg = m_azimuthDeg;
  r.elevationDeg = m_elevationDeg;
  r.zoom = m_zoom;
  r.trailsVisible = m_trailsVisible;
  r.serial = ++m_serial;
  m_resetCamera = false;
  m_azimuthDeg = m_elevationDeg = 0.0;
  m_zoom = 1.0;
  const qreal dpr = devicePixelRatioF();
  const QRect area = imageRect();
  r.sizePx = QSize(std::max(8, int(area.width() * dpr)), std::max(8, int(area.height() * dpr)));
  r.extraRadiusM = kAutoScaleFraction * std::max(m_geometry.lengthM(), 0.0);
  const std::vector<double>& z = m_geometry.nodePositionsM;
  const std::size_t n = z.size();
  r.x.assign(n, 0.0);
  r.y.assign(n, 0.0);
  r.trails.assign(m_geometry.probes.size(), {});
  if (m_motion.kind == ShaftMotion::Kind::Harmonic && m_motion.x.size() >= n &&
      m_motion.y.size() >= n)
  {
    // Drawn displacement at the phase theta: scale * Re(X e^{i theta}).
    const std::complex<double> e = std::polar(1.0, 2.0 * std::numbers::pi * m_phase);
    for (std::size_t i = 0; i < n; ++i)
    {
      r.x[i] = m_scale * (m_motion.x[i] * e).real();
      r.y[i] = m_scale * (m_motion.y[i] * e).real();
    }
    for (std::size_t p = 0; p < m_geometry.probes.size(); ++p)
    {
      const double zp = m_geometry.probes[p].positionM;
      const auto X = interpolate(z, m_motion.x, zp);
      const auto Y = interpolate(z, m_motion.y, zp);
      for (int k = 0; k < kTrailPoints; ++k)
      {
        const auto ek = std::polar(1.0, 2.0 * std::numbers::pi * k / (kTrailPoints - 1));
        r.trails[p].push_back({ m_scale * (X * ek).real(), m_scale * (Y * ek).real() });
      }
    }
  }
  else if (m_motion.kind == ShaftMotion::Kind::TimeSamples && m_motion.sampleCount() > 0)
  {
    // Sample k of the loop at this phase; the trails hold the last kTimeTrailSamples samples.
    const std::size_t count = m_motion.sampleCount();
    const std::size_t k = std::min(count - 1, static_cast<std::size_t>(m_phase * count));
    auto row =
      [&](const std::vector<std::vector<double>>& s, std::size_t j, std::vector<double>& out)
    {
      for (std::size_t i = 0; i < n && i < s[j].size(); ++i)
        out[i] = m_scale * s[j][i];
    };
    row(m_motion.xSamples, k, r.x);
    if (k < m_motion.ySamples.size())
      row(m_motion.ySamples, k, r.y);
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
        r.trails[p].push_back({ interpolate(z, xs, zp), interpolate(z, ys, zp) });
      }
    }
  }
  return r;
}

void ThreadedShaftView::onFrame(const QImage& image, double renderMs, bool first, quint64 serial)
{
  if (serial < m_shownSerial)
  {
    dispatch();
    return;
  }
  m_shownSerial = serial;
  m_image = image;
  ++m_framesShown;
  if (first)
    m_firstRenderMs = renderMs;
  else
    m_longestRenderMs = std::max(m_longestRenderMs, renderMs);
  update();
  dispatch();
}

void ThreadedShaftView::paintEvent(QPaintEvent*)
{
  QElapsedTimer clock;
  clock.start();
  QPainter p(this);
  const QRect area = imageRect();
  if (!m_image.isNull())
  {
    p.drawImage(area, m_image);
  }
  else
  {
    p.fillRect(rect(), QColor(237, 240, 245));
    p.setPen(palette().color(QPalette::WindowText));
    const QString text =
      m_failure.isEmpty()
        ? tr("Preparing the 3D view: its first OpenGL render runs on a thread of its own (about "
             "a second with software OpenGL); the session goes on meanwhile.")
        : m_failure;
    p.drawText(area.adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, text);
  }
  m_longestPaintMs = std::max(m_longestPaintMs, clock.nsecsElapsed() * 1e-6);
}

void ThreadedShaftView::resizeEvent(QResizeEvent* event)
{
  QWidget::resizeEvent(event);
  // The home view follows the view's shape until the user moves the camera.
  if (m_cameraAtHome)
    m_resetCamera = true;
  requestFrame();
}

void ThreadedShaftView::showEvent(QShowEvent* event)
{
  QWidget::showEvent(event);
  requestFrame();
}

void ThreadedShaftView::mousePressEvent(QMouseEvent* event)
{
  m_dragFrom = event->position().toPoint();
  m_cameraAtHome = false;
  event->accept();
}

void ThreadedShaftView::mouseMoveEvent(QMouseEvent* event)
{
  if (!(event->buttons() & Qt::LeftButton))
    return;
  const QPoint now = event->position().toPoint();
  const QPoint d = now - m_dragFrom;
  m_dragFrom = now;
  // Half a degree per pixel, like a trackball camera.
  m_azimuthDeg -= 0.5 * d.x();
  m_elevationDeg += 0.5 * d.y();
  requestFrame();
  event->accept();
}

void ThreadedShaftView::mouseDoubleClickEvent(QMouseEvent* event)
{
  resetCamera();
  event->accept();
}

void ThreadedShaftView::wheelEvent(QWheelEvent* event)
{
  const int delta = event->angleDelta().y();
  if (delta == 0)
    return;
  m_zoom *= std::pow(1.1, delta / 120.0);
  m_cameraAtHome = false;
  requestFrame();
  event->accept();
}

} // namespace rotortwin::views
