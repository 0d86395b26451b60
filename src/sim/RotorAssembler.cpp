#include "sim/RotorAssembler.h"
#include "core/Conventions.h"

#include "sim/BearingElement.h"
#include "sim/RigidDiskElement.h"
#include "sim/TimoshenkoBeamElement.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotortwin::sim
{

/// Assembly of M q'' + (C + Omega G) q' + K q = f (signs and DOF order: RotorSystem.h).
///   shaft elements  -> M, G, K (TimoshenkoBeamElement.h; torsion adds GJ/L and rho J to phiZ)
///   rigid disks     -> M, G    (RigidDiskElement.h; Ip also on phiZ)
///   drive           -> motor inertia on the appended motor DOF, coupling inertia on phiZ of the
///                      coupling node, coupling stiffness/damping between them:
///                      K += kc [1 -1; -1 1], C += cc [1 -1; -1 1] on (phiZ_coupling, motor)
///   bearings        -> K, C per speed (BearingElement.h), not stored in the base matrices.
///   shaft damping   -> Rayleigh C_e = alpha M_e + beta K_e into C (fixed frame); rotating
///                      damping C_r = eta / (2 pi f_eta) K_e (lateral) into C and
///                      K_c = -C_r S into the circulatory matrix (model/Rotor.h Material);
///   modal damping   -> C += M Phi diag(2 zeta omega_r) Phi^T M over the undamped modes of
///                      the standing rotor with its bearing stiffness at 0 rpm.
struct RotorAssembler::Impl
{
  model::Rotor rotor;
  model::Mesh mesh;
  AssemblyOptions options;
  DofLayout layout;
  SystemMatrices base;         ///< speed-independent part
  Eigen::MatrixXd circulatory; ///< K_c, per rad/s
  bool rotatingDamping = false;
  std::vector<std::size_t> bearingNodes;

  std::size_t nodeAt(double positionM) const
  {
    const auto& z = mesh.nodePositionsM;
    for (std::size_t i = 0; i < z.size(); ++i)
      if (std::abs(z[i] - positionM) <= 1e-9)
        return i;
    throw std::out_of_range("no mesh node at z = " + std::to_string(positionM) + " m");
  }

  void assemble();
  void addModalDamping();
};

namespace
{
void requireFinite(double value, const std::string& what, bool positive, bool allowZero = false)
{
  if (!std::isfinite(value) || (positive && (allowZero ? value < 0 : value <= 0)))
    throw std::invalid_argument(what + " = " + std::to_string(value) + " is not " +
                                (positive ? (allowZero ? "non-negative" : "positive") : "finite"));
}
} // namespace

void RotorAssembler::Impl::assemble()
{
  const std::size_t nodes = mesh.nodeCount();
  if (nodes < 2 || mesh.elements.size() + 1 != nodes)
    throw std::invalid_argument("rotor mesh needs at least one element and nodes = elements + 1");
  layout.nodeCount = nodes;
  layout.torsion = options.torsion;
  layout.motorDof = options.torsion && rotor.drive.has_value();
  const auto n = static_cast<Eigen::Index>(layout.size());
  base.M = Eigen::MatrixXd::Zero(n, n);
  base.G = Eigen::MatrixXd::Zero(n, n);
  base.K = Eigen::MatrixXd::Zero(n, n);
  base.C = Eigen::MatrixXd::Zero(n, n);
  circulatory = Eigen::MatrixXd::Zero(n, n);
  rotatingDamping = false;

  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
  {
    const auto& el = mesh.elements[e];
    const std::string where = "mesh element " + std::to_string(e);
    if (!el.material)
      throw std::invalid_argument(where + " has no material");
    BeamSection s;
    s.lengthM = el.lengthM;
    s.outerDiameterM = el.outerDiameterM;
    s.innerDiameterM = el.innerDiameterM;
    s.youngsModulusPa = el.material->youngsModulusPa;
    s.shearModulusPa = el.material->shearModulusPa;
    s.densityKgPerM3 = el.material->densityKgPerM3;
    s.shearCoefficient = rotor.shearCoefficient;
    requireFinite(s.lengthM, where + " length", true);
    requireFinite(s.outerDiameterM, where + " outer diameter", true);
    requireFinite(s.youngsModulusPa, "material '" + el.material->name + "' E", true);
    requireFinite(s.shearModulusPa, "material '" + el.material->name + "' G", true);
    requireFinite(s.densityKgPerM3, "material '" + el.material->name + "' density", true);
    const TimoshenkoBeamElement beam(s);
    const model::Material& mat = *el.material;
    requireFinite(mat.rayleighAlphaPerS, "material '" + mat.name + "' Rayleigh alpha", true, true);
    requireFinite(mat.rayleighBetaS, "material '" + mat.name + "' Rayleigh beta", true, true);
    requireFinite(mat.lossFactor, "material '" + mat.name + "' loss factor", true, true);
    if (mat.lossFactor > 0.0)
      requireFinite(
        mat.lossFactorFrequencyHz, "material '" + mat.name + "' loss factor frequency", true);
    // Equivalent viscous rotating damping per unit stiffness [s]: eta / (2 pi f_eta).
    const double rotatingBetaS =
      mat.lossFactor > 0.0 ? mat.lossFactor / (2.0 * std::acos(-1.0) * mat.lossFactorFrequencyHz)
                           : 0.0;
    if (rotatingBetaS > 0.0)
      rotatingDamping = true;
    // Element DOF k (0..7) -> global: node first + k / 4, lateral DOF k % 4.
    auto global = [&](int k)
    {
      return static_cast<Eigen::Index>(
        layout.index(el.first + static_cast<std::size_t>(k / 4), static_cast<Dof>(k % 4)));
    };
    // S turns each node's (x, y) and (thetaX, thetaY) by +90 deg about +z: S (a, b) = (-b, a).
    // Rotating damping in the fixed frame: f = -C_r q' + Omega C_r S q (the damper sees the
    // velocity relative to the spinning shaft), so K_c = -C_r S. C_r commutes with S: the
    // element's strain energy does not change when the deformed shaft is turned about z.
    Eigen::Matrix<double, 8, 8> S = Eigen::Matrix<double, 8, 8>::Zero();
    for (int k = 0; k < 8; k += 2)
    {
      S(k, k + 1) = -1.0;
      S(k + 1, k) = 1.0;
    }
    const Eigen::Matrix<double, 8, 8> Cr = rotatingBetaS * beam.stiffness();
    const Eigen::Matrix<double, 8, 8> Kc = -Cr * S;
    const Eigen::Matrix<double, 8, 8> Ce =
      mat.rayleighAlphaPerS * beam.mass() + mat.rayleighBetaS * beam.stiffness() + Cr;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
      {
        base.M(global(i), global(j)) += beam.mass()(i, j);
        base.K(global(i), global(j)) += beam.stiffness()(i, j);
        base.G(global(i), global(j)) += beam.gyroscopic()(i, j);
        base.C(global(i), global(j)) += Ce(i, j);
        circulatory(global(i), global(j)) += Kc(i, j);
      }
    if (layout.torsion)
    {
      const Eigen::Index t[2] = { static_cast<Eigen::Index>(layout.index(el.first, Dof::PhiZ)),
                                  static_cast<Eigen::Index>(
                                    layout.index(el.first + 1, Dof::PhiZ)) };
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
        {
          base.M(t[i], t[j]) += beam.torsionalMass()(i, j);
          base.K(t[i], t[j]) += beam.torsionalStiffness()(i, j);
          base.C(t[i], t[j]) += mat.rayleighAlphaPerS * beam.torsionalMass()(i, j) +
                                mat.rayleighBetaS * beam.torsionalStiffness()(i, j);
        }
    }
  }

  for (std::size_t d = 0; d < rotor.disks.size(); ++d)
  {
    const auto& disk = rotor.disks[d];
    const std::string where = "disk '" + disk.name + "'";
    requireFinite(disk.massKg, where + " mass", true);
    requireFinite(disk.diametralInertiaKgM2, where + " diametral inertia", true, true);
    requireFinite(disk.polarInertiaKgM2, where + " polar inertia", true, true);
    const std::size_t node = nodeAt(disk.positionM);
    const RigidDiskElement element{ disk.massKg, disk.diametralInertiaKgM2, disk.polarInertiaKgM2 };
    const auto i0 = static_cast<Eigen::Index>(layout.index(node, Dof::X));
    base.M.block<4, 4>(i0, i0) += element.mass();
    base.G.block<4, 4>(i0, i0) += element.gyroscopic();
    if (layout.torsion)
    {
      const auto t = static_cast<Eigen::Index>(layout.index(node, Dof::PhiZ));
      base.M(t, t) += disk.polarInertiaKgM2;
    }
  }

  if (layout.motorDof)
  {
    const auto& drive = *rotor.drive;
    requireFinite(drive.motorInertiaKgM2, "drive motor inertia", true);
    requireFinite(drive.couplingInertiaKgM2, "drive coupling inertia", true, true);
    requireFinite(drive.couplingStiffnessNmPerRad, "drive coupling stiffness", true);
    requireFinite(drive.couplingDampingNmsPerRad, "drive coupling damping", true, true);
    const auto s =
      static_cast<Eigen::Index>(layout.index(nodeAt(drive.couplingPositionM), Dof::PhiZ));
    const auto m = static_cast<Eigen::Index>(layout.motorIndex());
    base.M(m, m) += drive.motorInertiaKgM2;
    base.M(s, s) += drive.couplingInertiaKgM2;
    const Eigen::Index idx[2] = { s, m };
    const double sign[2][2] = { { 1, -1 }, { -1, 1 } };
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
      {
        base.K(idx[i], idx[j]) += sign[i][j] * drive.couplingStiffnessNmPerRad;
        base.C(idx[i], idx[j]) += sign[i][j] * drive.couplingDampingNmsPerRad;
      }
  }

  bearingNodes.clear();
  for (const auto& b : rotor.bearings)
  {
    if (b.coefficients.empty())
      throw std::invalid_argument("bearing '" + b.name + "' has no coefficients");
    bearingNodes.push_back(nodeAt(b.positionM));
  }
  addModalDamping();
}

void RotorAssembler::Impl::addModalDamping()
{
  const double zeta = rotor.modalDampingRatio;
  if (zeta == 0.0)
    return;
  if (!std::isfinite(zeta) || zeta < 0.0 || zeta >= 1.0)
    throw std::invalid_argument("modal damping ratio = " + std::to_string(zeta) +
                                " is not within 0 .. 1");
  // Undamped modes of the standing rotor: K0 = shaft + bearings at 0 rpm (symmetric part; the
  // cross-coupled terms are not an elastic potential), K0 Phi = M Phi Omega^2, Phi^T M Phi = I.
  // C_modal = M Phi diag(2 zeta omega_r) Phi^T M gives Phi^T C_modal Phi = diag(2 zeta omega_r):
  // each mode alone is a 1-DOF oscillator with damping ratio zeta.
  Eigen::MatrixXd K0 = base.K;
  for (std::size_t b = 0; b < rotor.bearings.size(); ++b)
  {
    const BearingElement element{ rotor.bearings[b].at(0.0) };
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        K0(static_cast<Eigen::Index>(layout.index(bearingNodes[b], static_cast<Dof>(i))),
           static_cast<Eigen::Index>(layout.index(bearingNodes[b], static_cast<Dof>(j)))) +=
          element.stiffness()(i, j);
  }
  K0 = (0.5 * (K0 + K0.transpose())).eval();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K0, base.M);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("modal damping: the undamped eigenproblem did not converge");
  const Eigen::VectorXd omega = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Eigen::MatrixXd MPhi = base.M * es.eigenvectors();
  base.C += MPhi * (2.0 * zeta * omega).asDiagonal() * MPhi.transpose();
}

RotorAssembler::RotorAssembler(const model::Rotor& rotor,
                               const model::Mesh& mesh,
                               AssemblyOptions options)
  : m_impl(std::make_unique<Impl>())
{
  m_impl->rotor = rotor;
  m_impl->mesh = mesh;
  m_impl->options = options;
  // Re-point the elements' materials from the caller's rotor to our copy.
  for (auto& el : m_impl->mesh.elements)
  {
    if (!el.material)
      continue;
    const model::Material* own = m_impl->rotor.findMaterial(el.material->name);
    if (!own)
      throw std::invalid_argument("mesh refers to material '" + el.material->name +
                                  "' that the rotor does not define");
    el.material = own;
  }
  m_impl->assemble();
}

RotorAssembler::~RotorAssembler() = default;

const model::Rotor& RotorAssembler::rotor() const
{
  return m_impl->rotor;
}
const model::Mesh& RotorAssembler::mesh() const
{
  return m_impl->mesh;
}
const DofLayout& RotorAssembler::layout() const
{
  return m_impl->layout;
}
const SystemMatrices& RotorAssembler::speedIndependent() const
{
  return m_impl->base;
}
std::size_t RotorAssembler::nodeAt(double positionM) const
{
  return m_impl->nodeAt(positionM);
}

std::vector<BearingStamp> RotorAssembler::bearingStamps(double speedRpm) const
{
  std::vector<BearingStamp> stamps;
  stamps.reserve(m_impl->rotor.bearings.size());
  for (std::size_t b = 0; b < m_impl->rotor.bearings.size(); ++b)
  {
    const BearingElement element{ m_impl->rotor.bearings[b].at(speedRpm) };
    BearingStamp s;
    for (int k = 0; k < 4; ++k)
      s.dofs[static_cast<std::size_t>(k)] =
        m_impl->layout.index(m_impl->bearingNodes[b], static_cast<Dof>(k));
    s.K = element.stiffness();
    s.C = element.damping();
    stamps.push_back(s);
  }
  return stamps;
}

const Eigen::MatrixXd& RotorAssembler::circulatoryPerRadPerS() const
{
  return m_impl->circulatory;
}

bool RotorAssembler::hasRotatingDamping() const
{
  return m_impl->rotatingDamping;
}

SystemMatrices RotorAssembler::at(double speedRpm) const
{
  SystemMatrices m = m_impl->base;
  if (m_impl->rotatingDamping)
    m.K += radPerSFromRpm(speedRpm) * m_impl->circulatory;
  for (const auto& s : bearingStamps(speedRpm))
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
      {
        const auto r = static_cast<Eigen::Index>(s.dofs[static_cast<std::size_t>(i)]);
        const auto c = static_cast<Eigen::Index>(s.dofs[static_cast<std::size_t>(j)]);
        m.K(r, c) += s.K(i, j);
        m.C(r, c) += s.C(i, j);
      }
  return m;
}

bool RotorAssembler::speedDependent() const
{
  for (const auto& b : m_impl->rotor.bearings)
    if (b.coefficients.size() > 1 && b.speedsRpm.size() == b.coefficients.size())
      return true;
  return false;
}

Eigen::RowVectorXd RotorAssembler::probeRow(const model::Probe& probe) const
{
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(layout().size()));
  const std::size_t node = nodeAt(probe.positionM);
  const double a = probe.angleDeg * std::acos(-1.0) / 180.0;
  c(static_cast<Eigen::Index>(layout().index(node, Dof::X))) = std::cos(a);
  c(static_cast<Eigen::Index>(layout().index(node, Dof::Y))) = std::sin(a);
  return c;
}

std::size_t RotorAssembler::dofAt(double positionM, Dof dof) const
{
  return layout().index(nodeAt(positionM), dof);
}

std::vector<std::size_t> RotorAssembler::lateralDofs() const
{
  std::vector<std::size_t> dofs;
  for (std::size_t node = 0; node < layout().nodeCount; ++node)
    for (int k = 0; k < 4; ++k)
      dofs.push_back(layout().index(node, static_cast<Dof>(k)));
  return dofs;
}

} // namespace rotortwin::sim
