#include "sim/faults/BreathingCrack.h"
#include "core/Conventions.h"

#include "sim/HarmonicLoad.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"
#include "sim/TimoshenkoBeamElement.h"
#include "sim/faults/TimeSeriesForce.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace rotortwin::sim::faults
{

namespace
{
using Matrix8 = Eigen::Matrix<double, 8, 8>;
using Vector8 = Eigen::Matrix<double, 8, 1>;

/// T(theta): fixed (x, y, thetaX, thetaY) per node to rotating (xi, eta, thetaXi, thetaEta).
Matrix8 rotation(double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  Matrix8 T = Matrix8::Zero();
  for (int node = 0; node < 2; ++node)
    for (int pair = 0; pair < 2; ++pair)
    {
      const int i = 4 * node + 2 * pair;
      T(i, i) = c;
      T(i, i + 1) = s;
      T(i + 1, i) = -s;
      T(i + 1, i + 1) = c;
    }
  return T;
}
} // namespace

CrackSectionLoss crackSectionLoss(double depthRatio)
{
  if (!(depthRatio >= 0.0) || !(depthRatio < 1.0))
    throw std::invalid_argument("breathing crack: depth ratio a/D must be in [0, 1)");
  if (depthRatio == 0.0)
    return {};
  // Unit radius. The uncracked part is xi <= 1 - 2 a/D; with xi = -cos(phi), phi in
  // [0, phiMax], strip width w = 2 sin(phi), dxi = sin(phi) dphi (smooth integrands).
  const double phiMax = std::acos(std::clamp(2.0 * depthRatio - 1.0, -1.0, 1.0));
  const int n = 4000; // Simpson, even: integrands are trigonometric polynomials (error ~1e-14)
  double area = 0.0, first = 0.0, second = 0.0, across = 0.0;
  for (int k = 0; k <= n; ++k)
  {
    const double phi = phiMax * k / n;
    const double wgt = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const double s = std::sin(phi), xi = -std::cos(phi), w = 2.0 * s;
    area += wgt * w * s;
    first += wgt * xi * w * s;
    second += wgt * xi * xi * w * s;
    across += wgt * w * w * w / 12.0 * s;
  }
  const double scale = phiMax / (3.0 * n);
  area *= scale;
  first *= scale;
  second *= scale;
  across *= scale;
  const double full = kPi / 4.0;
  const double iEta = second - first * first / area; // about the centroidal axis along eta
  const double iXi = across;                         // about the xi axis (symmetry axis)
  return { std::max(0.0, 1.0 - iEta / full), std::max(0.0, 1.0 - iXi / full) };
}

CrackRun simulateBreathingCrack(const model::Rotor& rotor,
                                const BreathingCrackParameters& crack,
                                const CrackRunOptions& options)
{
  if (!std::isfinite(crack.angleDeg) || !std::isfinite(crack.positionM))
    throw std::invalid_argument("breathing crack: position and angle must be finite");
  const CrackSectionLoss loss = crackSectionLoss(crack.depthRatio);
  if (!(options.durationS > 0.0) || !(options.sampleRateHz > 0.0) || options.substeps < 1 ||
      !(options.speedRpm >= 0.0) || !std::isfinite(options.speedRpm) ||
      !std::isfinite(options.durationS) || !std::isfinite(options.sampleRateHz))
    throw std::invalid_argument(
      "breathing crack: speed >= 0, duration, rate and substeps > 0 required");
  AssemblyOptions ao;
  ao.maxElementLengthM = options.maxElementLengthM;
  const RotorAssembler a(rotor, ao);
  const model::Mesh& mesh = a.mesh();
  const auto& z = mesh.nodePositionsM;
  std::size_t e = mesh.elements.size();
  for (std::size_t k = 0; k < mesh.elements.size(); ++k)
  {
    const double z0 = z[mesh.elements[k].first], z1 = z0 + mesh.elements[k].lengthM;
    if (crack.positionM >= z0 - 1e-12 &&
        (crack.positionM < z1 || (k + 1 == mesh.elements.size() && crack.positionM <= z1 + 1e-12)))
    {
      e = k;
      break;
    }
  }
  if (e == mesh.elements.size())
    throw std::invalid_argument("breathing crack: position " + std::to_string(crack.positionM) +
                                " m is not on the shaft");
  const model::MeshElement& el = mesh.elements[e];
  if (el.innerDiameterM > 0.0 && crack.depthRatio > 0.0)
    throw std::invalid_argument("breathing crack: the element at the crack is hollow; the "
                                "section loss is for solid shafts");
  BeamSection bs;
  bs.lengthM = el.lengthM;
  bs.outerDiameterM = el.outerDiameterM;
  bs.innerDiameterM = el.innerDiameterM;
  bs.youngsModulusPa = el.material->youngsModulusPa;
  bs.shearModulusPa = el.material->shearModulusPa;
  bs.densityKgPerM3 = el.material->densityKgPerM3;
  bs.shearCoefficient = rotor.shearCoefficient;
  const Matrix8 ke = TimoshenkoBeamElement(bs).stiffness();
  // dK in the rotating frame: plane xi-z on element DOFs {0, 3, 4, 7}, plane eta-z on
  // {1, 2, 5, 6} (the element matrix has no coupling between the planes).
  Matrix8 dKrot = Matrix8::Zero();
  const int xiPlane[4] = { 0, 3, 4, 7 }, etaPlane[4] = { 1, 2, 5, 6 };
  for (int i : xiPlane)
    for (int j : xiPlane)
      dKrot(i, j) = loss.bendingXi * ke(i, j);
  for (int i : etaPlane)
    for (int j : etaPlane)
      dKrot(i, j) = loss.bendingEta * ke(i, j);
  const bool cracked = crack.depthRatio > 0.0;

  const SystemMatrices m = a.at(options.speedRpm);
  const double omega = radPerSFromRpm(options.speedRpm);
  const Eigen::Index n = m.M.rows();
  const Eigen::MatrixXd D = m.C + omega * m.G;
  const double h = 1.0 / (options.sampleRateHz * options.substeps);
  std::array<Eigen::Index, 8> dofs{};
  for (int node = 0; node < 2; ++node)
    for (int d = 0; d < 4; ++d)
      dofs[static_cast<std::size_t>(4 * node + d)] = static_cast<Eigen::Index>(
        a.layout().index(el.first + static_cast<std::size_t>(node), static_cast<Dof>(d)));

  // Forcing f(t) = B u(t), B = [Re F, Im F, f_g], u = [cos Omega t, -sin Omega t, 1] (the
  // columns of harmonicTimeForcing, so a depth of 0 reproduces the linear Newmark run).
  Eigen::VectorXcd F = Eigen::VectorXcd::Zero(n);
  if (options.includeUnbalance)
  {
    const auto loads = unbalanceLoads(rotor);
    if (!loads.empty())
      for (const auto& hf :
           assembleForcing(loads, n, [&](double zz, Dof d) { return a.dofAt(zz, d); }))
        if (hf.order == 1)
          F = hf.at(omega);
  }
  const Eigen::VectorXd fg =
    options.gravity ? gravityLoad(a, options.gravityMPerS2) : Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd B(n, 3);
  B.col(0) = F.real();
  B.col(1) = F.imag();
  B.col(2) = fg;
  auto inputsAt = [omega](double t, Eigen::VectorXd& u)
  {
    u(0) = std::cos(omega * t);
    u(1) = -std::sin(omega * t);
    u(2) = 1.0;
  };

  // Healthy steady state: q = K^-1 f_g + Re(Q e^{i Omega t}), Q = Z(Omega)^-1 F.
  const Eigen::PartialPivLU<Eigen::MatrixXd> kLu(m.K);
  const Eigen::VectorXd qStatic = kLu.solve(fg);
  const Eigen::VectorXcd Q =
    F.isZero() ? Eigen::VectorXcd::Zero(n).eval() : solveHarmonic(m, F, omega, 1);
  const Eigen::MatrixXd rows = allProbeRows(a);

  // Mayes-Davies: psi from the static bending at the crack element.
  double psi = 0.0;
  if (crack.breathing == CrackBreathing::CosFunction)
  {
    const double kx = qStatic(dofs[7]) - qStatic(dofs[3]);    // d2x/dz2 * L
    const double ky = -(qStatic(dofs[6]) - qStatic(dofs[2])); // d2y/dz2 * L
    if (std::hypot(kx, ky) == 0.0)
      throw std::invalid_argument("breathing crack: the cos-function model needs a static "
                                  "bending at the crack (enable gravity)");
    psi = std::atan2(-ky, -kx);
  }
  const double theta0 = crack.angleDeg * kPi / 180.0;

  const Eigen::PartialPivLU<Eigen::MatrixXd> massLu(m.M);
  const Eigen::PartialPivLU<Eigen::MatrixXd> khat(m.K + (2.0 / h) * D + (4.0 / (h * h)) * m.M);
  // Z = Khat^-1 P and its rows at the element's DOFs (push-through identity:
  // (A - P C P^T)^-1 b = y + Z (I - C P^T Z)^-1 C P^T y, y = A^-1 b; C may be singular).
  Eigen::MatrixXd Z(n, 8);
  Matrix8 PtZ = Matrix8::Zero();
  if (cracked)
  {
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, 8);
    for (int j = 0; j < 8; ++j)
      P(dofs[static_cast<std::size_t>(j)], j) = 1.0;
    Z = khat.solve(P);
    for (int i = 0; i < 8; ++i)
      PtZ.row(i) = Z.row(dofs[static_cast<std::size_t>(i)]);
  }
  auto elementVector = [&](const Eigen::VectorXd& v)
  {
    Vector8 r;
    for (int i = 0; i < 8; ++i)
      r(i) = v(dofs[static_cast<std::size_t>(i)]);
    return r;
  };
  auto fixedLoss = [&](double theta, double f) -> Matrix8
  {
    const Matrix8 T = rotation(theta);
    return f * (T.transpose() * dKrot * T);
  };
  // Hinge: open when the crack mouth (+xi fibre) is in tension, d2xi/dz2 < 0.
  auto hingeOpen = [&](const Eigen::VectorXd& q, double theta)
  {
    const Vector8 r = rotation(theta) * elementVector(q);
    return r(7) - r(3) < 0.0;
  };
  auto openFraction = [&](const Eigen::VectorXd& q, double theta)
  {
    if (!cracked)
      return 0.0;
    if (crack.breathing == CrackBreathing::CosFunction)
      return 0.5 * (1.0 + std::cos(theta - psi));
    return hingeOpen(q, theta) ? 1.0 : 0.0;
  };
  auto applyCrack = [&](Eigen::VectorXd& x, double theta, double f)
  {
    const Matrix8 C = fixedLoss(theta, f);
    const Vector8 cy = C * elementVector(x);
    const Vector8 s = (Matrix8::Identity() - C * PtZ).partialPivLu().solve(cy);
    x.noalias() += Z * s;
  };

  const auto samples =
    static_cast<Eigen::Index>(std::llround(options.durationS * options.sampleRateHz));
  const Eigen::Index steps = samples * options.substeps;
  Eigen::VectorXd q = qStatic + Q.real();
  Eigen::VectorXd v = (std::complex<double>(0.0, omega) * Q).real();
  Eigen::VectorXd u(3);
  inputsAt(0.0, u);
  double f = openFraction(q, theta0);
  Eigen::MatrixXd K0 = m.K;
  if (f > 0.0)
  {
    Eigen::MatrixXd dk = Eigen::MatrixXd::Zero(n, n);
    const Matrix8 C = fixedLoss(theta0, f);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        dk(dofs[static_cast<std::size_t>(i)], dofs[static_cast<std::size_t>(j)]) = C(i, j);
    K0 -= dk;
  }
  Eigen::VectorXd acc = massLu.solve(B * u - D * v - K0 * q);

  CrackRun out;
  for (const auto& p : rotor.probes)
    out.probes.push_back(p.name);
  out.sampleRateHz = options.sampleRateHz;
  out.loss = loss;
  out.elementStartM = z[el.first];
  out.elementLengthM = el.lengthM;
  out.staticHealthyM = rows * qStatic;
  out.timeS.resize(samples + 1);
  out.probeSignals.resize(samples + 1, rows.rows());
  out.openFraction.resize(samples + 1);
  // Outputs as NewmarkIntegrator records them ([q; v] through padded rows).
  Eigen::MatrixXd outRows = Eigen::MatrixXd::Zero(rows.rows(), 2 * n);
  outRows.leftCols(n) = rows;
  Eigen::VectorXd state(2 * n);
  auto record = [&](Eigen::Index row, double t)
  {
    state.head(n) = q;
    state.tail(n) = v;
    out.timeS(row) = t;
    out.probeSignals.row(row) = (outRows * state).transpose();
    out.openFraction(row) = f;
  };
  record(0, 0.0);
  Eigen::VectorXd rhs(n), qNext(n), aNext(n);
  Eigen::Index sample = 0;
  for (Eigen::Index k = 1; k <= steps; ++k)
  {
    const double t = static_cast<double>(k) * h;
    const double theta = omega * t + theta0;
    inputsAt(t, u);
    rhs.noalias() = B * u;
    rhs.noalias() += m.M * ((4.0 / (h * h)) * q + (4.0 / h) * v + acc);
    rhs.noalias() += D * ((2.0 / h) * q + v);
    qNext = khat.solve(rhs);
    if (cracked)
    {
      const Eigen::VectorXd y = qNext;
      // Hinge: predict the state from the step's start, re-solve once if the end disagrees.
      f = openFraction(q, theta);
      if (f > 0.0)
        applyCrack(qNext, theta, f);
      if (crack.breathing == CrackBreathing::Hinge)
      {
        const double fEnd = hingeOpen(qNext, theta) ? 1.0 : 0.0;
        if (fEnd != f)
        {
          f = fEnd;
          qNext = y;
          if (f > 0.0)
            applyCrack(qNext, theta, f);
        }
      }
    }
    aNext = (4.0 / (h * h)) * (qNext - q) - (4.0 / h) * v - acc;
    v += (0.5 * h) * (acc + aNext);
    q.swap(qNext);
    acc.swap(aNext);
    if (k % options.substeps == 0)
    {
      ++sample;
      record(sample, t);
      if (!q.allFinite())
        throw std::runtime_error("breathing crack: the integration diverged (more substeps)");
    }
  }
  return out;
}

} // namespace rotortwin::sim::faults
