#pragma once
/// A 2D side view of the rotor as the model describes it: shaft sections drawn to their
/// diameters (exaggerated radially so a 10 mm shaft is visible on a 0.6 m rotor), disks,
/// bearings, probes and unbalances at their axial positions, and the finite-element nodes of
/// the mesh (model::buildMesh) as ticks with their z. Clicking a component selects it; the model
/// editor shows the selected component's table row.

#include "model/Rotor.h"

#include <QRectF>
#include <QWidget>

#include <vector>

namespace rotortwin::workbench
{

enum class ComponentKind
{
  None,
  Section,
  Disk,
  Bearing,
  Probe,
  Unbalance
};

struct ComponentRef
{
  ComponentKind kind = ComponentKind::None;
  int index = -1;
  bool operator==(const ComponentRef&) const = default;
};

class RotorSchematicWidget : public QWidget
{
  Q_OBJECT

public:
  explicit RotorSchematicWidget(QWidget* parent = nullptr);

  void setRotor(const model::Rotor& rotor);
  void setSelection(ComponentRef selection);
  ComponentRef selection() const { return m_selection; }
  /// The component drawn at a widget position (topmost: probes, unbalances, disks, bearings,
  /// then sections), or kind None.
  ComponentRef componentAt(const QPointF& position) const;
  /// Widget x coordinate of an axial position (for tests and hit testing).
  double xForPosition(double positionM) const;
  const std::vector<double>& nodePositionsM() const { return m_nodes; }

  /// A component name as drawn: its text and widget rectangle.
  struct Label
  {
    QString text;
    QRectF rect;
  };
  /// The names that are drawn at the current size, laid out so that no two overlap (bearings,
  /// then disks, then probes; a name with no free place is left out, its component keeps its
  /// tooltip and the model editor's table).
  std::vector<Label> labels() const;

  QSize sizeHint() const override { return { 600, 180 }; }
  QSize minimumSizeHint() const override { return { 300, 140 }; }

Q_SIGNALS:
  void componentSelected(rotortwin::workbench::ComponentRef component);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

private:
  double yCentre() const;
  double radiusScale() const;
  double diskHalfHeightPx(const model::Disk& disk) const;

  model::Rotor m_rotor;
  std::vector<double> m_nodes;
  QString m_meshError;
  ComponentRef m_selection;
};

} // namespace rotortwin::workbench
