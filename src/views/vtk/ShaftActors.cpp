#include "views/vtk/ShaftActors.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkDoubleArray.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotortwin::views
{

namespace
{
/// Turns of the drawn bearing springs and their width relative to the shaft diameter.
constexpr int kSpringTurns = 6;
constexpr double kSpringWidthPerDiameter = 1.2;

vtkSmartPointer<vtkPolyData> polyline(std::size_t n)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i)
    points->SetPoint(static_cast<vtkIdType>(i), 0.0, 0.0, 0.0);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i)
    lines->InsertCellPoint(static_cast<vtkIdType>(i));
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  return actor;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  return actor;
}

/// Linear interpolation of per-node values at an axial position.
double interpolate(const std::vector<double>& z, const std::vector<double>& v, double at)
{
  if (z.empty() || v.size() < z.size())
    return 0.0;
  if (at <= z.front())
    return v.front();
  if (at >= z.back())
    return v[z.size() - 1];
  const auto it = std::upper_bound(z.begin(), z.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - z.begin());
  const double u = (at - z[i - 1]) / (z[i] - z[i - 1]);
  return v[i - 1] + u * (v[i] - v[i - 1]);
}
} // namespace

struct ShaftActors::Impl
{
  vtkRenderer* renderer = nullptr;
  ShaftGeometry geometry;
  std::vector<vtkSmartPointer<vtkProp>> props;

  vtkSmartPointer<vtkPolyData> centreline;
  std::vector<vtkSmartPointer<vtkActor>> disks;
  struct Spring
  {
    vtkSmartPointer<vtkPolyData> line;
    double z = 0.0;
    double topY = 0.0; ///< top face of the pedestal block
  };
  std::vector<Spring> springs;
  std::vector<vtkSmartPointer<vtkPolyData>> trails;
  std::vector<vtkSmartPointer<vtkActor>> trailActors;
  vtkSmartPointer<vtkTextActor> label;
  std::vector<double> x, y;

  void add(vtkProp* prop)
  {
    renderer->AddViewProp(prop);
    props.emplace_back(prop);
  }

  double shaftRadiusAt(double z) const
  {
    for (const ShaftTubeSection& s : geometry.sections)
      if (z >= s.zStartM - 1e-12 && z <= s.zEndM + 1e-12)
      {
        const double u = s.zEndM > s.zStartM ? (z - s.zStartM) / (s.zEndM - s.zStartM) : 0.0;
        return 0.5 * (s.outerDiameterStartM + u * (s.outerDiameterEndM - s.outerDiameterStartM));
      }
    return 0.5 * geometry.maxDiameterM();
  }

  void updateSprings()
  {
    const double d = std::max(geometry.maxDiameterM(), 1e-3);
    for (Spring& s : springs)
    {
      const double sx = interpolate(geometry.nodePositionsM, x, s.z);
      const double sy = interpolate(geometry.nodePositionsM, y, s.z) - shaftRadiusAt(s.z);
      vtkPoints* p = s.line->GetPoints();
      const vtkIdType n = p->GetNumberOfPoints();
      for (vtkIdType i = 0; i < n; ++i)
      {
        // A zig-zag from the block (i = 0) to the shaft (i = n - 1), straight end pieces.
        const double u = static_cast<double>(i) / (n - 1);
        const double px = u * sx;
        const double py = s.topY + u * (sy - s.topY);
        double offset = 0.0;
        if (i > 1 && i < n - 2)
          offset = ((i % 2) ? 0.5 : -0.5) * kSpringWidthPerDiameter * d;
        p->SetPoint(i, px + offset, py, s.z);
      }
      p->Modified();
    }
  }
};

ShaftActors::ShaftActors(vtkRenderer* renderer)
  : m_impl(std::make_unique<Impl>())
{
  m_impl->renderer = renderer;
}

ShaftActors::~ShaftActors()
{
  for (auto& p : m_impl->props)
    m_impl->renderer->RemoveViewProp(p);
}

void ShaftActors::build(const ShaftGeometry& geometry)
{
  Impl& d = *m_impl;
  for (auto& p : d.props)
    d.renderer->RemoveViewProp(p);
  d.props.clear();
  d.disks.clear();
  d.springs.clear();
  d.trails.clear();
  d.trailActors.clear();
  d.geometry = geometry;
  const std::size_t n = geometry.nodePositionsM.size();
  d.x.assign(n, 0.0);
  d.y.assign(n, 0.0);
  const double length = std::max(geometry.lengthM(), 1e-3);
  const double dMax = std::max(geometry.maxDiameterM(), 1e-3);

  // The undeflected axis, for reference.
  vtkNew<vtkLineSource> axis;
  axis->SetPoint1(0.0, 0.0, -0.03 * length);
  axis->SetPoint2(0.0, 0.0, 1.03 * length);
  auto axisActor = actorFor(axis->GetOutputPort(), 0.35, 0.35, 0.4);
  axisActor->GetProperty()->SetLineStipplePattern(0xf0f0);
  axisActor->GetProperty()->SetOpacity(0.6);
  d.add(axisActor);

  // The shaft: a tube along the deflected centreline, radius per node from its section.
  if (n >= 2)
  {
    d.centreline = polyline(n);
    vtkNew<vtkDoubleArray> radius;
    radius->SetName("radius");
    radius->SetNumberOfValues(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i)
    {
      d.centreline->GetPoints()->SetPoint(
        static_cast<vtkIdType>(i), 0.0, 0.0, geometry.nodePositionsM[i]);
      radius->SetValue(static_cast<vtkIdType>(i), d.shaftRadiusAt(geometry.nodePositionsM[i]));
    }
    d.centreline->GetPointData()->SetScalars(radius);
    vtkNew<vtkTubeFilter> tube;
    tube->SetInputData(d.centreline);
    tube->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
    tube->SetNumberOfSides(32);
    tube->CappingOn();
    auto shaft = actorFor(tube->GetOutputPort(), 0.62, 0.64, 0.68);
    shaft->GetProperty()->SetSpecular(0.4);
    shaft->GetProperty()->SetSpecularPower(30.0);
    d.add(shaft);
  }

  for (const ShaftDiskShape& disk : geometry.disks)
  {
    vtkNew<vtkCylinderSource> cyl;
    cyl->SetRadius(0.5 * std::max(disk.outerDiameterM, dMax * 1.5));
    cyl->SetHeight(std::max(disk.widthM, 1e-3));
    cyl->SetResolution(64);
    auto actor = actorFor(cyl->GetOutputPort(), 0.25, 0.45, 0.75);
    actor->RotateX(90.0); // cylinder axis from y to z
    actor->SetPosition(0.0, 0.0, disk.positionM);
    actor->GetProperty()->SetSpecular(0.3);
    d.add(actor);
    d.disks.push_back(actor);
  }

  double largestDisk = dMax;
  for (const ShaftDiskShape& disk : geometry.disks)
    largestDisk = std::max(largestDisk, disk.outerDiameterM);
  const double blockHeight = 0.25 * largestDisk + 2.0 * dMax;
  const double blockTop = -(0.5 * largestDisk + 0.5 * dMax);
  for (const ShaftBearingShape& b : geometry.bearings)
  {
    vtkNew<vtkCubeSource> block;
    block->SetXLength(4.0 * dMax);
    block->SetYLength(blockHeight);
    block->SetZLength(2.0 * dMax);
    block->SetCenter(0.0, blockTop - 0.5 * blockHeight, b.positionM);
    d.add(actorFor(block->GetOutputPort(), 0.45, 0.42, 0.38));
    Impl::Spring spring;
    spring.line = polyline(2 * kSpringTurns + 4);
    spring.z = b.positionM;
    spring.topY = blockTop;
    auto actor = actorFor(spring.line, 0.15, 0.15, 0.15);
    actor->GetProperty()->SetLineWidth(2.0);
    d.add(actor);
    d.springs.push_back(spring);
  }

  for (const ShaftProbeShape& p : geometry.probes)
  {
    const double a = p.angleDeg * std::numbers::pi / 180.0;
    const double bodyLength = 2.0 * dMax;
    const double gap = 0.5 * dMax + d.shaftRadiusAt(p.positionM);
    vtkNew<vtkCylinderSource> body;
    body->SetRadius(0.3 * dMax);
    body->SetHeight(bodyLength);
    body->SetResolution(24);
    auto actor = actorFor(body->GetOutputPort(), 0.95, 0.55, 0.1);
    // The cylinder's axis (y) turned to the probe's measuring direction (cos a, sin a, 0).
    actor->RotateZ(p.angleDeg - 90.0);
    const double r = gap + 0.5 * bodyLength;
    actor->SetPosition(r * std::cos(a), r * std::sin(a), p.positionM);
    d.add(actor);

    auto trail = polyline(2);
    auto trailActor = actorFor(trail, 0.85, 0.1, 0.1);
    trailActor->GetProperty()->SetLineWidth(2.5);
    d.add(trailActor);
    d.trails.push_back(trail);
    d.trailActors.push_back(trailActor);
  }

  d.label = vtkSmartPointer<vtkTextActor>::New();
  d.label->GetTextProperty()->SetFontSize(16);
  d.label->GetTextProperty()->SetColor(0.1, 0.1, 0.15);
  d.label->SetDisplayPosition(12, 12);
  d.add(d.label);

  d.updateSprings();
}

void ShaftActors::setDeflection(const std::vector<double>& x, const std::vector<double>& y)
{
  Impl& d = *m_impl;
  const std::size_t n = d.geometry.nodePositionsM.size();
  if (x.size() < n || y.size() < n)
    return;
  d.x.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
  d.y.assign(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n));
  if (d.centreline)
  {
    vtkPoints* p = d.centreline->GetPoints();
    for (std::size_t i = 0; i < n; ++i)
      p->SetPoint(static_cast<vtkIdType>(i), x[i], y[i], d.geometry.nodePositionsM[i]);
    p->Modified();
    d.centreline->Modified();
  }
  for (std::size_t k = 0; k < d.disks.size(); ++k)
  {
    const double z = d.geometry.disks[k].positionM;
    d.disks[k]->SetPosition(interpolate(d.geometry.nodePositionsM, d.x, z),
                            interpolate(d.geometry.nodePositionsM, d.y, z),
                            z);
  }
  d.updateSprings();
  for (auto& s : d.springs)
    s.line->Modified();
}

void ShaftActors::setTrails(const std::vector<std::vector<std::array<double, 2>>>& trails)
{
  Impl& d = *m_impl;
  for (std::size_t k = 0; k < d.trails.size() && k < trails.size(); ++k)
  {
    const auto& t = trails[k];
    const double z = d.geometry.probes[k].positionM;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    if (t.size() >= 2)
    {
      lines->InsertNextCell(static_cast<int>(t.size()));
      for (std::size_t i = 0; i < t.size(); ++i)
        lines->InsertCellPoint(points->InsertNextPoint(t[i][0], t[i][1], z));
    }
    d.trails[k]->SetPoints(points);
    d.trails[k]->SetLines(lines);
    d.trails[k]->Modified();
  }
}

void ShaftActors::setTrailsVisible(bool visible)
{
  for (auto& a : m_impl->trailActors)
    a->SetVisibility(visible);
}

void ShaftActors::setLabel(const QString& text)
{
  if (m_impl->label)
    m_impl->label->SetInput(text.toUtf8().constData());
}

namespace
{
using Vec3 = std::array<double, 3>;

Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 normalized(const Vec3& a)
{
  const double n = std::sqrt(dot(a, a));
  return n > 0.0 ? Vec3{ a[0] / n, a[1] / n, a[2] / n } : a;
}

/// The eight corners of a VTK bounds array (xmin, xmax, ymin, ymax, zmin, zmax).
std::array<Vec3, 8> corners(const double b[6])
{
  std::array<Vec3, 8> out;
  for (int i = 0; i < 8; ++i)
    out[i] = { b[(i & 1) ? 1 : 0], b[(i & 2) ? 3 : 2], b[(i & 4) ? 5 : 4] };
  return out;
}
} // namespace

void ShaftActors::resetCamera(double aspect, double extraRadiusM)
{
  Impl& d = *m_impl;
  vtkCamera* camera = d.renderer->GetActiveCamera();
  const double l = std::max(d.geometry.lengthM(), 1e-3);
  double b[6];
  d.renderer->ComputeVisiblePropBounds(b);
  if (!(b[1] >= b[0]) || !(b[3] >= b[2]) || !(b[5] >= b[4]))
  {
    b[0] = b[2] = -0.1 * l;
    b[1] = b[3] = 0.1 * l;
    b[4] = 0.0;
    b[5] = l;
  }
  b[0] -= extraRadiusM;
  b[1] += extraRadiusM;
  b[2] -= extraRadiusM;
  b[3] += extraRadiusM;
  if (!(aspect > 0.0) || !std::isfinite(aspect))
    aspect = 1.0;
  // A 3/4 view from the front right and above: x to the right-front, y up, z (the shaft axis)
  // across. Perspective camera looking along -u at the centre of the bounds; a corner at
  // offset q from the centre has right, up and toward-camera coordinates (q.r, q.v, q.u) and
  // is inside the frame when |q.r| <= (D - q.u) tan(h/2) and |q.v| <= (D - q.u) tan(a/2), with
  // D the camera distance, a the vertical view angle and tan(h/2) = aspect tan(a/2). The
  // smallest D meeting this for all corners, with 10 % of the frame left free, fits the rotor.
  const Vec3 centre{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const Vec3 u = normalized({ 1.1, 0.55, 0.75 });
  const Vec3 r = normalized(cross({ 0.0, 1.0, 0.0 }, u));
  const Vec3 v = cross(u, r);
  constexpr double kFillFraction = 0.9;
  const double tanV = std::tan(0.5 * camera->GetViewAngle() * std::numbers::pi / 180.0);
  const double tanH = aspect * tanV;
  double distance = 0.0;
  for (const Vec3& c : corners(b))
  {
    const Vec3 q{ c[0] - centre[0], c[1] - centre[1], c[2] - centre[2] };
    distance = std::max({ distance,
                          dot(q, u) + std::abs(dot(q, r)) / (kFillFraction * tanH),
                          dot(q, u) + std::abs(dot(q, v)) / (kFillFraction * tanV) });
  }
  distance = std::max(distance, 1e-3);
  camera->SetFocalPoint(centre[0], centre[1], centre[2]);
  camera->SetPosition(
    centre[0] + distance * u[0], centre[1] + distance * u[1], centre[2] + distance * u[2]);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->OrthogonalizeViewUp();
  d.renderer->ResetCameraClippingRange();
}

std::array<double, 4> ShaftActors::projectedBounds(double aspect) const
{
  Impl& d = *m_impl;
  double b[6];
  d.renderer->ComputeVisiblePropBounds(b);
  vtkMatrix4x4* m =
    d.renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
  std::array<double, 4> out{ 1e300, 1e300, -1e300, -1e300 };
  for (const Vec3& c : corners(b))
  {
    const double in[4] = { c[0], c[1], c[2], 1.0 };
    double p[4];
    m->MultiplyPoint(in, p);
    const double x = 0.5 * (p[0] / p[3] + 1.0);
    const double y = 0.5 * (p[1] / p[3] + 1.0);
    out[0] = std::min(out[0], x);
    out[1] = std::min(out[1], y);
    out[2] = std::max(out[2], x);
    out[3] = std::max(out[3], y);
  }
  return out;
}

} // namespace rotortwin::views
