#include "workbench/RotorSchematicWidget.h"

#include "model/Mesh.h"
#include "model/ModelFile.h"
#include "views/LabelLayout.h"

#include <QFontMetricsF>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace rotortwin::workbench
{
namespace
{
constexpr double kMarginPx = 40.0;
/// Width and diameter drawn for a disk given by mass only: a steel disk (7850 kg/m^3) 25 mm
/// wide of the diameter that mass needs, D = sqrt(4 m / (rho pi w)) (as the 3D view draws it).
constexpr double kDefaultDiskWidthM = 0.025;
double diskDiameterM(const rotortwin::model::Disk& d)
{
  if (d.geometry)
    return d.geometry->outerDiameterM;
  return std::sqrt(4.0 * std::max(d.massKg, 1e-6) / (7850.0 * M_PI * kDefaultDiskWidthM));
}
const QColor kSelected(230, 120, 0);
} // namespace

RotorSchematicWidget::RotorSchematicWidget(QWidget* parent)
  : QWidget(parent)
{
  setMouseTracking(false);
  setAutoFillBackground(true);
  setToolTip(tr("Click a section, disk, bearing, probe or unbalance to edit it"));
}

void RotorSchematicWidget::setRotor(const model::Rotor& rotor)
{
  m_rotor = rotor;
  m_nodes.clear();
  m_meshError.clear();
  try
  {
    m_nodes = model::buildMesh(m_rotor).nodePositionsM;
  }
  catch (const std::exception& e)
  {
    m_meshError = QString::fromStdString(e.what());
  }
  update();
}

void RotorSchematicWidget::setSelection(ComponentRef selection)
{
  m_selection = selection;
  update();
}

double RotorSchematicWidget::xForPosition(double positionM) const
{
  const double length = std::max(m_rotor.shaftLengthM(), 1e-6);
  return kMarginPx + positionM / length * (width() - 2 * kMarginPx);
}

double RotorSchematicWidget::yCentre() const
{
  return height() * 0.45;
}

double RotorSchematicWidget::radiusScale() const
{
  // The largest disk fills 70 % of the half height; a shaft is at least 3 px thick.
  double maxDiameter = 0.0;
  for (const auto& s : m_rotor.sections)
    maxDiameter = std::max({ maxDiameter, s.outerDiameterStartM, s.outerDiameterEndM });
  for (const auto& d : m_rotor.disks)
    maxDiameter = std::max(maxDiameter, diskDiameterM(d));
  if (maxDiameter <= 0.0)
    maxDiameter = 0.1;
  return 0.7 * yCentre() / (maxDiameter / 2.0);
}

ComponentRef RotorSchematicWidget::componentAt(const QPointF& p) const
{
  const double yc = yCentre();
  auto near = [&](double positionM, double tolerancePx)
  { return std::abs(p.x() - xForPosition(positionM)) <= tolerancePx; };
  for (int i = 0; i < static_cast<int>(m_rotor.probes.size()); ++i)
    if (near(m_rotor.probes[i].positionM, 6) && p.y() < yc - 10)
      return { ComponentKind::Probe, i };
  for (int i = 0; i < static_cast<int>(m_rotor.unbalances.size()); ++i)
    if (near(m_rotor.unbalances[i].positionM, 6) && std::abs(p.y() - (yc + 0.8 * yc)) < 10)
      return { ComponentKind::Unbalance, i };
  for (int i = 0; i < static_cast<int>(m_rotor.bearings.size()); ++i)
    if (near(m_rotor.bearings[i].positionM, 10) && p.y() > yc + 4)
      return { ComponentKind::Bearing, i };
  for (int i = 0; i < static_cast<int>(m_rotor.disks.size()); ++i)
    if (near(m_rotor.disks[i].positionM, 8))
      return { ComponentKind::Disk, i };
  double z = 0.0;
  for (int i = 0; i < static_cast<int>(m_rotor.sections.size()); ++i)
  {
    const double z1 = z + m_rotor.sections[i].lengthM;
    if (p.x() >= xForPosition(z) && p.x() <= xForPosition(z1) && std::abs(p.y() - yc) < 20)
      return { ComponentKind::Section, i };
    z = z1;
  }
  return {};
}

double RotorSchematicWidget::diskHalfHeightPx(const model::Disk& d) const
{
  return std::max(8.0, diskDiameterM(d) / 2 * radiusScale());
}

std::vector<RotorSchematicWidget::Label> RotorSchematicWidget::labels() const
{
  std::vector<Label> out;
  if (m_rotor.sections.empty())
    return out;
  const QFontMetricsF metrics(font());
  const double h = metrics.height();
  const double yc = yCentre();
  // The axis and its node count at the bottom stay clear.
  views::LabelLayout layout(QRectF(0, 0, width(), height() - 18));
  auto add = [&](const std::string& name, const std::vector<QRectF>& candidates)
  {
    if (const auto at = layout.place(candidates))
      out.push_back({ QString::fromStdString(name), *at });
  };
  auto sizeOf = [&](const std::string& name)
  { return QSizeF(metrics.horizontalAdvance(QString::fromStdString(name)) + 1, h); };
  // Bearings: centred under the ground line, then one line lower.
  for (const auto& b : m_rotor.bearings)
  {
    const QSizeF size = sizeOf(b.name);
    const double x = xForPosition(b.positionM);
    const double bottom = yc + 0.55 * yc;
    add(b.name,
        views::LabelLayout::stacked(
          QPointF(x - size.width() / 2, bottom + 2), size, QPointF(0, h), 2));
  }
  // Disks: centred above the disk, then further up, then beside it.
  for (const auto& d : m_rotor.disks)
  {
    const QSizeF size = sizeOf(d.name);
    const double x = xForPosition(d.positionM);
    const double top = yc - diskHalfHeightPx(d);
    auto candidates = views::LabelLayout::stacked(
      QPointF(x - size.width() / 2, top - h - 2), size, QPointF(0, -h), 2);
    candidates.push_back(QRectF(QPointF(x + 8, top), size));
    candidates.push_back(QRectF(QPointF(x - 8 - size.width(), top), size));
    add(d.name, candidates);
  }
  // Probes: along the top, right of the arrow, in as many rows as the arrows need.
  for (const auto& p : m_rotor.probes)
  {
    const QSizeF size = sizeOf(p.name);
    const double x = xForPosition(p.positionM);
    auto candidates = views::LabelLayout::stacked(QPointF(x + 3, 1), size, QPointF(0, h), 3);
    for (const QRectF& c :
         views::LabelLayout::stacked(QPointF(x - 3 - size.width(), 1), size, QPointF(0, h), 3))
      candidates.push_back(c);
    add(p.name, candidates);
  }
  return out;
}

void RotorSchematicWidget::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QPalette pal = palette();
  painter.fillRect(rect(), pal.base());
  const double yc = yCentre();
  const double scale = radiusScale();
  const QColor ink = pal.color(QPalette::Text);

  if (m_rotor.sections.empty())
  {
    painter.setPen(ink);
    painter.drawText(rect(), Qt::AlignCenter, tr("No shaft sections"));
    return;
  }

  // Centre line.
  painter.setPen(QPen(ink, 1, Qt::DashDotLine));
  painter.drawLine(QPointF(kMarginPx - 10, yc), QPointF(width() - kMarginPx + 10, yc));

  // Shaft sections as trapezoids (taper drawn as it is).
  double z = 0.0;
  for (int i = 0; i < static_cast<int>(m_rotor.sections.size()); ++i)
  {
    const auto& s = m_rotor.sections[i];
    const double x0 = xForPosition(z), x1 = xForPosition(z + s.lengthM);
    const double r0 = std::max(1.5, s.outerDiameterStartM / 2 * scale);
    const double r1 = std::max(1.5, s.outerDiameterEndM / 2 * scale);
    QPolygonF poly(
      { QPointF(x0, yc - r0), QPointF(x1, yc - r1), QPointF(x1, yc + r1), QPointF(x0, yc + r0) });
    const bool sel = m_selection == ComponentRef{ ComponentKind::Section, i };
    painter.setPen(QPen(sel ? kSelected : ink, sel ? 2 : 1));
    painter.setBrush(sel ? kSelected.lighter(160) : QColor(170, 175, 185));
    painter.drawPolygon(poly);
    z += s.lengthM;
  }

  // Disks.
  for (int i = 0; i < static_cast<int>(m_rotor.disks.size()); ++i)
  {
    const auto& d = m_rotor.disks[i];
    const double widthM = d.geometry ? d.geometry->widthM : kDefaultDiskWidthM;
    const double diameterM = diskDiameterM(d);
    const double w =
      std::max(4.0, widthM / std::max(m_rotor.shaftLengthM(), 1e-6) * (width() - 2 * kMarginPx));
    const double r = std::max(8.0, diameterM / 2 * scale);
    const double x = xForPosition(d.positionM);
    const bool sel = m_selection == ComponentRef{ ComponentKind::Disk, i };
    painter.setPen(QPen(sel ? kSelected : ink, sel ? 2 : 1));
    painter.setBrush(sel ? kSelected.lighter(150) : QColor(70, 110, 170));
    painter.drawRect(QRectF(x - w / 2, yc - r, w, 2 * r));
  }

  // Bearings: a triangle under the shaft standing on ground hatching.
  for (int i = 0; i < static_cast<int>(m_rotor.bearings.size()); ++i)
  {
    const auto& b = m_rotor.bearings[i];
    const double x = xForPosition(b.positionM);
    const double top = yc + 6;
    const double bottom = yc + 0.55 * yc;
    const bool sel = m_selection == ComponentRef{ ComponentKind::Bearing, i };
    painter.setPen(QPen(sel ? kSelected : ink, sel ? 2 : 1));
    painter.setBrush(sel ? kSelected.lighter(150) : QColor(120, 160, 90));
    painter.drawPolygon(
      QPolygonF({ QPointF(x, top), QPointF(x - 10, bottom), QPointF(x + 10, bottom) }));
    painter.drawLine(QPointF(x - 14, bottom), QPointF(x + 14, bottom));
  }

  // Probes: an arrow from above pointing at the shaft, with its angle.
  for (int i = 0; i < static_cast<int>(m_rotor.probes.size()); ++i)
  {
    const auto& pr = m_rotor.probes[i];
    const double x = xForPosition(pr.positionM);
    const bool sel = m_selection == ComponentRef{ ComponentKind::Probe, i };
    painter.setPen(QPen(sel ? kSelected : QColor(180, 40, 40), sel ? 3 : 2));
    const double tip = yc - 12;
    painter.drawLine(QPointF(x, 16), QPointF(x, tip));
    painter.drawLine(QPointF(x, tip), QPointF(x - 4, tip - 6));
    painter.drawLine(QPointF(x, tip), QPointF(x + 4, tip - 6));
  }

  // Unbalances: a dot under the shaft.
  for (int i = 0; i < static_cast<int>(m_rotor.unbalances.size()); ++i)
  {
    const double x = xForPosition(m_rotor.unbalances[i].positionM);
    const bool sel = m_selection == ComponentRef{ ComponentKind::Unbalance, i };
    painter.setPen(QPen(sel ? kSelected : ink, 1));
    painter.setBrush(sel ? kSelected : QColor(200, 150, 0));
    painter.drawEllipse(QPointF(x, yc + 0.8 * yc), 5, 5);
  }

  // Names of bearings, disks and probes, none over another.
  painter.setPen(ink);
  for (const Label& label : labels())
    painter.drawText(label.rect, Qt::AlignLeft | Qt::AlignTop, label.text);

  // Mesh nodes as ticks on the axis below.
  const double axisY = height() - 16;
  painter.setPen(QPen(ink, 1));
  painter.drawLine(QPointF(kMarginPx, axisY), QPointF(width() - kMarginPx, axisY));
  for (double zn : m_nodes)
  {
    const double x = xForPosition(zn);
    painter.drawLine(QPointF(x, axisY - 3), QPointF(x, axisY + 3));
  }
  painter.drawText(QPointF(4, axisY + 4), QStringLiteral("z"));
  const QString lengthText =
    tr("%1 nodes, L = %2 m").arg(m_nodes.size()).arg(m_rotor.shaftLengthM(), 0, 'f', 3);
  painter.drawText(QRectF(0, axisY + 2, width() - 4, 14), Qt::AlignRight, lengthText);
  if (!m_meshError.isEmpty())
  {
    painter.setPen(Qt::red);
    painter.drawText(QRectF(4, 2, width() - 8, 40), Qt::TextWordWrap, m_meshError);
  }
}

void RotorSchematicWidget::mousePressEvent(QMouseEvent* event)
{
  const ComponentRef hit = componentAt(event->position());
  setSelection(hit);
  Q_EMIT componentSelected(hit);
}

} // namespace rotortwin::workbench
