#include "views/ChartPane.h"

#include "views/ChartViewBase.h"

#include <QAbstractAxis>
#include <QChart>
#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QLegend>
#include <QMouseEvent>
#include <QResizeEvent>
#include <QRubberBand>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace rotortwin::views
{

namespace
{
/// A drag shorter than this (pixels, both directions) is a click.
constexpr int kClickSlopPx = 4;
/// Zoom factor per wheel notch (120 eighths of a degree).
constexpr double kWheelZoomPerNotch = 0.8;
} // namespace

ChartPane::ChartPane(ChartViewBase* owner, int index, QChart* chart)
  : QChartView(chart)
  , m_owner(owner)
  , m_index(index)
{
  setRubberBand(QChartView::NoRubberBand);
  setRenderHint(QPainter::Antialiasing);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setDragMode(QGraphicsView::NoDrag);
}

void ChartPane::resizeEvent(QResizeEvent* event)
{
  QChartView::resizeEvent(event);
  // A chart in a dock or a small window: smaller legend, title and axis fonts and margins, so
  // the plot area keeps most of the pane.
  applyFontsFor(event->size());
}

bool ChartPane::isCompactSize(QSize size)
{
  return size.width() < 560 || size.height() < 320;
}

void ChartPane::applyFontsFor(QSize size)
{
  const int compact = isCompactSize(size) ? 1 : 0;
  if (compact == m_compact)
    return;
  m_compact = compact;
  applyFonts();
}

void ChartPane::applyFonts()
{
  if (m_compact < 0 || !chart())
    return;
  const bool compact = m_compact == 1;
  const QFont base = font();
  auto sized = [&base](double delta, bool bold = false)
  {
    QFont f = base;
    f.setPointSizeF(std::max(6.5, base.pointSizeF() + delta));
    f.setBold(bold);
    return f;
  };
  chart()->legend()->setFont(sized(compact ? -2.0 : 0.0));
  chart()->setTitleFont(sized(compact ? -1.5 : 0.5, true));
  for (QAbstractAxis* axis : chart()->axes())
  {
    axis->setLabelsFont(sized(compact ? -2.0 : -0.5));
    axis->setTitleFont(sized(compact ? -1.5 : 0.0));
  }
  applyMargins();
}

void ChartPane::setExtraHorizontalMargins(int leftPx, int rightPx)
{
  if (leftPx == m_extraLeftPx && rightPx == m_extraRightPx)
    return;
  m_extraLeftPx = leftPx;
  m_extraRightPx = rightPx;
  applyMargins();
}

void ChartPane::applyMargins()
{
  if (!chart())
    return;
  QMargins m = m_compact == 1 ? QMargins(2, 2, 8, 2) : QMargins(4, 4, 18, 4);
  m.setLeft(m.left() + m_extraLeftPx);
  m.setRight(m.right() + m_extraRightPx);
  chart()->setMargins(m);
}

void ChartPane::mousePressEvent(QMouseEvent* event)
{
  const QPoint pos = event->position().toPoint();
  if (event->button() == Qt::MiddleButton ||
      (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier)))
  {
    m_drag = Drag::Pan;
    m_lastPos = pos;
    setCursor(Qt::ClosedHandCursor);
    event->accept();
    return;
  }
  if (event->button() == Qt::LeftButton)
  {
    m_drag = Drag::Zoom;
    m_pressPos = pos;
    if (!m_band)
      m_band = new QRubberBand(QRubberBand::Rectangle, viewport());
    m_band->setGeometry(QRect(pos, QSize()));
    event->accept();
    return;
  }
  QChartView::mousePressEvent(event);
}

void ChartPane::mouseMoveEvent(QMouseEvent* event)
{
  const QPoint pos = event->position().toPoint();
  if (m_drag == Drag::Pan)
  {
    m_owner->panBy(m_index, QPointF(pos - m_lastPos));
    m_lastPos = pos;
    event->accept();
    return;
  }
  if (m_drag == Drag::Zoom && m_band)
  {
    const QRect r = QRect(m_pressPos, pos).normalized();
    m_band->setGeometry(r);
    if (r.width() > kClickSlopPx || r.height() > kClickSlopPx)
      m_band->show();
    event->accept();
    return;
  }
  QChartView::mouseMoveEvent(event);
}

void ChartPane::mouseReleaseEvent(QMouseEvent* event)
{
  const QPoint pos = event->position().toPoint();
  if (m_drag == Drag::Pan)
  {
    m_drag = Drag::None;
    unsetCursor();
    event->accept();
    return;
  }
  if (m_drag == Drag::Zoom)
  {
    m_drag = Drag::None;
    if (m_band)
      m_band->hide();
    const QRectF r = QRectF(QPointF(m_pressPos), QPointF(pos)).normalized();
    if (r.width() > kClickSlopPx && r.height() > kClickSlopPx)
      m_owner->zoomToRect(m_index, r);
    else if (std::abs(pos.x() - m_pressPos.x()) <= kClickSlopPx &&
             std::abs(pos.y() - m_pressPos.y()) <= kClickSlopPx &&
             m_owner->plotAreaPx(m_index).contains(QPointF(pos)))
      m_owner->onPlotClicked(m_index, m_owner->valueAt(m_index, QPointF(pos)), event->modifiers());
    event->accept();
    return;
  }
  QChartView::mouseReleaseEvent(event);
}

void ChartPane::mouseDoubleClickEvent(QMouseEvent* event)
{
  if (event->button() == Qt::LeftButton)
  {
    m_owner->resetZoom();
    event->accept();
    return;
  }
  QChartView::mouseDoubleClickEvent(event);
}

void ChartPane::wheelEvent(QWheelEvent* event)
{
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0.0)
  {
    event->ignore();
    return;
  }
  const double factor = std::pow(kWheelZoomPerNotch, notches);
  const bool xOnly = event->modifiers() & Qt::ShiftModifier;
  const bool yOnly = event->modifiers() & Qt::ControlModifier;
  m_owner->zoomAt(m_index, event->position(), factor, xOnly, yOnly);
  event->accept();
}

void ChartPane::keyPressEvent(QKeyEvent* event)
{
  const QRectF area = m_owner->plotAreaPx(m_index);
  const double stepX = area.width() * 0.1;
  const double stepY = area.height() * 0.1;
  switch (event->key())
  {
    case Qt::Key_Left:
      m_owner->panBy(m_index, QPointF(stepX, 0.0));
      break;
    case Qt::Key_Right:
      m_owner->panBy(m_index, QPointF(-stepX, 0.0));
      break;
    case Qt::Key_Up:
      m_owner->panBy(m_index, QPointF(0.0, stepY));
      break;
    case Qt::Key_Down:
      m_owner->panBy(m_index, QPointF(0.0, -stepY));
      break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      m_owner->zoomAt(m_index, area.center(), kWheelZoomPerNotch);
      break;
    case Qt::Key_Minus:
      m_owner->zoomAt(m_index, area.center(), 1.0 / kWheelZoomPerNotch);
      break;
    case Qt::Key_Home:
      m_owner->resetZoom();
      break;
    default:
      QChartView::keyPressEvent(event);
      return;
  }
  event->accept();
}

void ChartPane::contextMenuEvent(QContextMenuEvent* event)
{
  m_owner->showContextMenu(m_index, event->globalPos());
  event->accept();
}

} // namespace rotortwin::views
