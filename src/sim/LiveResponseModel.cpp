#include "sim/LiveResponseModel.h"
#include "core/Conventions.h"

#include "sim/BearingElement.h"
#include "sim/DynamicStiffness.h"
#include "sim/HarmonicLoad.h"
#include "sim/MacTracking.h"
#include "sim/ModalAnalysis.h"
#include "sim/ModeTracking.h"
#include "sim/ResponseBasis.h"
#include "sim/ResponseSystem.h"
#include "sim/RigidDiskElement.h"
#include "sim/RotorAssembler.h"
#include "sim/SpeedGrid.h"
#include "sim/UnbalanceResponse.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

namespace
{
constexpr double kRpmToRadPerS = radPerSFromRpm(1.0);

double msSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool cancelled(const LiveResponseRequest& r)
{
  return r.cancel && r.cancel->load(std::memory_order_relaxed);
}

void requireFinite(double v, const std::string& what, bool nonNegative)
{
  if (!std::isfinite(v) || (nonNegative && v < 0))
    throw std::invalid_argument(what + " = " + std::to_string(v) + " is not " +
                                (nonNegative ? "finite and >= 0" : "finite"));
}

void checkBearing(const model::Bearing& b)
{
  const std::string who = "bearing '" + b.name + "'";
  if (b.coefficients.empty())
    throw std::invalid_argument(who + " has no coefficients");
  if (b.coefficients.size() > 1 && b.speedsRpm.size() != b.coefficients.size())
    throw std::invalid_argument(who + ": one speed per coefficient set needed");
  for (std::size_t i = 0; i < b.speedsRpm.size(); ++i)
  {
    requireFinite(b.speedsRpm[i], who + " table speed", true);
    if (i > 0 && !(b.speedsRpm[i] > b.speedsRpm[i - 1]))
      throw std::invalid_argument(who + ": table speeds must ascend");
  }
  for (const auto& c : b.coefficients)
  {
    const std::pair<const char*, double> fields[] = {
      { "kxx", c.kxxNPerM },        { "kxy", c.kxyNPerM },         { "kyx", c.kyxNPerM },
      { "kyy", c.kyyNPerM },        { "cxx", c.cxxNsPerM },        { "cxy", c.cxyNsPerM },
      { "cyx", c.cyxNsPerM },       { "cyy", c.cyyNsPerM },        { "kRotX", c.kRotXNmPerRad },
      { "kRotY", c.kRotYNmPerRad }, { "cRotX", c.cRotXNmsPerRad }, { "cRotY", c.cRotYNmsPerRad },
    };
    for (const auto& [name, value] : fields)
      requireFinite(value, who + " " + name, false);
  }
}

void checkDisk(const model::Disk& d)
{
  const std::string who = "disk '" + d.name + "'";
  requireFinite(d.massKg, who + " mass", true);
  requireFinite(d.polarInertiaKgM2, who + " polar inertia", true);
  requireFinite(d.diametralInertiaKgM2, who + " diametral inertia", true);
}

void checkUnbalance(const model::Unbalance& u)
{
  const std::string who = "unbalance '" + u.name + "'";
  requireFinite(u.magnitudeKgM, who + " magnitude", true);
  requireFinite(u.phaseDeg, who + " phase", false);
}

/// One reduced eigenpair of Q(lambda) p = 0 (oscillatory: Im lambda > 0).
struct ReducedMode
{
  std::complex<double> lambda;
  Eigen::VectorXcd p; ///< reduced coordinates (displacement part)
};
} // namespace

struct LiveResponseModel::Impl
{
  LiveResponseSettings settings;
  model::Rotor rotor; ///< current parameters
  model::Rotor built; ///< parameters the basis was built with
  std::unique_ptr<RotorAssembler> assembler;
  std::vector<std::string> probeNames;
  std::vector<double> nodePositions;
  Eigen::Index n = 0, r = 0;

  Eigen::MatrixXd phi;
  Eigen::MatrixXd Mr0, Gr0, Kshaft, Cshaft;   ///< reduced, bearings excluded
  std::vector<Eigen::MatrixXd> bearingRows;   ///< 4 x r per bearing
  std::vector<Eigen::MatrixXd> diskRows;      ///< 4 x r per disk
  std::vector<Eigen::VectorXd> unitUnbalance; ///< Phi^T of a 1 kg m unbalance at phase 0, per
                                              ///< unbalance: x part (real) and y part (imag)
  std::vector<Eigen::VectorXd> unitUnbalanceY;
  Eigen::MatrixXcd probeRows;   ///< p x r
  Eigen::MatrixXd xRows, yRows; ///< nodes x r
  Eigen::MatrixXd whirlSkew, whirlNorm;

  // Derived from the current parameters (rebuilt by refresh()).
  Eigen::MatrixXd Mr, Gr, KrConst, CrConst;
  bool identityMass = true;
  bool speedDependent = false;
  Eigen::VectorXcd forceR; ///< Phi^T F / Omega^2 (unbalance forcing per Omega^2)

  void refresh();
  void stiffnessDamping(double speedRpm, Eigen::MatrixXd& K, Eigen::MatrixXd& C) const;
  Eigen::VectorXcd solve(double speedRpm) const;
  std::vector<ReducedMode> modes(double speedRpm,
                                 std::size_t count,
                                 const Eigen::MatrixXd* compact = nullptr) const;
  Eigen::MatrixXd compactBasis(double speedRpm, std::size_t modeCount) const;
  bool continueMode(double speedRpm, ReducedMode& mode) const;
  Whirl whirlOf(const Eigen::VectorXcd& p, double* index) const;
};

void LiveResponseModel::Impl::refresh()
{
  // Mass and gyroscopic: the disks' change from the built values (zero when unchanged, so the
  // unedited model keeps M_r = M_r,0 exactly).
  Mr = Mr0;
  Gr = Gr0;
  for (std::size_t d = 0; d < rotor.disks.size(); ++d)
  {
    const auto& now = rotor.disks[d];
    const auto& was = built.disks[d];
    if (now.massKg == was.massKg && now.polarInertiaKgM2 == was.polarInertiaKgM2 &&
        now.diametralInertiaKgM2 == was.diametralInertiaKgM2)
      continue;
    const RigidDiskElement delta{ now.massKg - was.massKg,
                                  now.diametralInertiaKgM2 - was.diametralInertiaKgM2,
                                  now.polarInertiaKgM2 - was.polarInertiaKgM2 };
    Mr.noalias() += diskRows[d].transpose() * delta.mass() * diskRows[d];
    Gr.noalias() += diskRows[d].transpose() * delta.gyroscopic() * diskRows[d];
  }
  identityMass = Mr == Eigen::MatrixXd::Identity(r, r);
  // Constant bearings once; tabulated ones per speed.
  KrConst = Kshaft;
  CrConst = Cshaft;
  speedDependent = false;
  for (std::size_t b = 0; b < rotor.bearings.size(); ++b)
  {
    const auto& bearing = rotor.bearings[b];
    if (bearing.coefficients.size() > 1)
    {
      speedDependent = true;
      continue;
    }
    const BearingElement e{ bearing.coefficients.front() };
    KrConst.noalias() += bearingRows[b].transpose() * e.stiffness() * bearingRows[b];
    CrConst.noalias() += bearingRows[b].transpose() * e.damping() * bearingRows[b];
  }
  forceR = Eigen::VectorXcd::Zero(r);
  for (std::size_t u = 0; u < rotor.unbalances.size(); ++u)
  {
    const auto& ub = rotor.unbalances[u];
    // Forward 1x unbalance: Fx = m e e^{i phi}, Fy = -i m e e^{i phi} (HarmonicLoad.h), times
    // Omega^2.
    const std::complex<double> a =
      std::polar(ub.magnitudeKgM, ub.phaseDeg * std::numbers::pi / 180);
    forceR += a * unitUnbalance[u].cast<std::complex<double>>() +
              (std::complex<double>(0, -1) * a) * unitUnbalanceY[u].cast<std::complex<double>>();
  }
}

void LiveResponseModel::Impl::stiffnessDamping(double speedRpm,
                                               Eigen::MatrixXd& K,
                                               Eigen::MatrixXd& C) const
{
  K = KrConst;
  C = CrConst;
  if (!speedDependent)
    return;
  for (std::size_t b = 0; b < rotor.bearings.size(); ++b)
  {
    const auto& bearing = rotor.bearings[b];
    if (bearing.coefficients.size() <= 1)
      continue;
    const BearingElement e{ bearing.at(speedRpm) };
    K.noalias() += bearingRows[b].transpose() * e.stiffness() * bearingRows[b];
    C.noalias() += bearingRows[b].transpose() * e.damping() * bearingRows[b];
  }
}

Eigen::VectorXcd LiveResponseModel::Impl::solve(double speedRpm) const
{
  const double w = speedRpm * kRpmToRadPerS;
  Eigen::MatrixXd K, C;
  stiffnessDamping(speedRpm, K, C);
  Eigen::MatrixXcd Z;
  formDynamicStiffness(Mr, C, Gr, K, w, 1, Z);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Z);
  Eigen::VectorXcd p = lu.solve((w * w) * forceR);
  if (!p.allFinite())
    throw std::runtime_error("live response: the dynamic stiffness is singular at " +
                             std::to_string(speedRpm) + " rpm (an undamped resonance?)");
  return p;
}

Whirl LiveResponseModel::Impl::whirlOf(const Eigen::VectorXcd& p, double* index) const
{
  // Whirl index -2 Im(u_x^H u_y) / (|u_x|^2 + |u_y|^2) summed over the nodes (ModalAnalysis.h).
  const double num = -2.0 * (p.dot(whirlSkew * p)).imag();
  const double den = (p.dot(whirlNorm * p)).real();
  const double s = den > 0 ? num / den : 0.0;
  if (index)
    *index = s;
  return s > 1e-3 ? Whirl::Forward : s < -1e-3 ? Whirl::Backward : Whirl::Planar;
}

Eigen::MatrixXd LiveResponseModel::Impl::compactBasis(double speedRpm, std::size_t modeCount) const
{
  // Psi (r x m), M_r-orthonormal: the lowest modeCount undamped modes of the current reduced
  // model (symmetric part of K_r at speedRpm, M_r), plus the static response K_r^-1 Phi_b^T e
  // to a unit load on every bearing DOF with damping or cross-coupling, with its modal part
  // removed: those carry what the undamped modes miss of non-proportional bearing damping.
  Eigen::MatrixXd K, C;
  stiffnessDamping(speedRpm, K, C);
  const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ks, Mr);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("live response: the reduced undamped eigenproblem did not converge");
  const auto keep = std::min<Eigen::Index>(static_cast<Eigen::Index>(modeCount), r);
  std::vector<Eigen::VectorXd> columns;
  for (Eigen::Index i = 0; i < keep; ++i)
    columns.emplace_back(es.eigenvectors().col(i));
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
  const bool invertible = std::abs(lu.determinant()) > 0 && lu.rcond() > 1e-13;
  if (invertible)
    for (std::size_t b = 0; b < rotor.bearings.size(); ++b)
    {
      Eigen::Matrix4d Cb = Eigen::Matrix4d::Zero(), Kb = Eigen::Matrix4d::Zero();
      for (const auto& c : rotor.bearings[b].coefficients)
      {
        const BearingElement e{ c };
        Cb += e.damping().cwiseAbs();
        Kb += (e.stiffness() - e.stiffness().transpose()).cwiseAbs();
      }
      for (int i = 0; i < 4; ++i)
      {
        if (Cb.row(i).sum() + Cb.col(i).sum() + Kb.row(i).sum() == 0.0)
          continue;
        Eigen::VectorXd x = lu.solve(bearingRows[b].row(i).transpose());
        const double norm0 = std::sqrt(std::abs(x.dot(Mr * x)));
        for (int pass = 0; pass < 2; ++pass)
          for (const auto& c : columns)
            x -= c.dot(Mr * x) * c;
        const double norm = std::sqrt(std::abs(x.dot(Mr * x)));
        if (norm > 1e-8 * norm0 && static_cast<Eigen::Index>(columns.size()) < r)
          columns.push_back(x / norm);
      }
    }
  Eigen::MatrixXd psi(r, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j)
    psi.col(static_cast<Eigen::Index>(j)) = columns[j];
  return psi;
}

std::vector<ReducedMode> LiveResponseModel::Impl::modes(double speedRpm,
                                                        std::size_t count,
                                                        const Eigen::MatrixXd* compact) const
{
  const double w = speedRpm * kRpmToRadPerS;
  Eigen::MatrixXd K, C;
  stiffnessDamping(speedRpm, K, C);
  Eigen::MatrixXd D = C + w * Gr;
  bool identity = identityMass;
  if (compact)
  {
    // Psi is M_r-orthonormal, so Psi^T M_r Psi = I up to rounding.
    K = compact->transpose() * K * *compact;
    D = compact->transpose() * D * *compact;
    identity = true;
  }
  if (!identity)
  {
    const Eigen::LLT<Eigen::MatrixXd> llt(Mr);
    K = llt.solve(K);
    D = llt.solve(D);
  }
  const Eigen::Index size = K.rows();
  // z' = A z, z = (p, p'), A = [0 I; -M_r^-1 K_r, -M_r^-1 D_r].
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * size, 2 * size);
  A.topRightCorner(size, size).setIdentity();
  A.bottomLeftCorner(size, size) = -K;
  A.bottomRightCorner(size, size) = -D;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("live response: the eigenvalue solver did not converge at " +
                             std::to_string(speedRpm) + " rpm");
  std::vector<std::pair<double, Eigen::Index>> osc;
  for (Eigen::Index i = 0; i < 2 * size; ++i)
  {
    const auto l = es.eigenvalues()(i);
    const double mag = std::abs(l);
    if (mag >= 1e-6 && std::isfinite(mag) && l.imag() > 1e-9 * mag)
      osc.emplace_back(l.imag(), i);
  }
  std::sort(osc.begin(), osc.end());
  if (osc.size() > count)
    osc.resize(count);
  std::vector<ReducedMode> out;
  out.reserve(osc.size());
  for (const auto& [im, i] : osc)
  {
    Eigen::VectorXcd v = es.eigenvectors().col(i).head(size);
    if (compact)
      v = (compact->cast<std::complex<double>>() * v).eval();
    out.push_back({ es.eigenvalues()(i), std::move(v) });
  }
  return out;
}

bool LiveResponseModel::Impl::continueMode(double speedRpm, ReducedMode& mode) const
{
  // Nonlinear inverse iteration (as refineWithFullModel, on the reduced model):
  //   solve Q(l) x = Q'(l) u,  l <- l - (w^H u)/(w^H x),  u <- x / (w^H x).
  const double om = speedRpm * kRpmToRadPerS;
  Eigen::MatrixXd K, C;
  stiffnessDamping(speedRpm, K, C);
  const Eigen::MatrixXcd D = (C + om * Gr).cast<std::complex<double>>();
  const Eigen::MatrixXcd M = Mr.cast<std::complex<double>>();
  const Eigen::MatrixXcd Kc = K.cast<std::complex<double>>();
  std::complex<double> l = mode.lambda;
  const Eigen::VectorXcd w = mode.p / mode.p.squaredNorm();
  Eigen::VectorXcd u = mode.p / w.dot(mode.p);
  for (int k = 0; k < 30; ++k)
  {
    const Eigen::MatrixXcd Q = l * l * M + l * D + Kc;
    const Eigen::VectorXcd x = Q.partialPivLu().solve((2.0 * l * M + D) * u);
    const std::complex<double> wx = w.dot(x);
    if (!std::isfinite(std::abs(wx)) || std::abs(wx) == 0.0)
      return false;
    const std::complex<double> step = w.dot(u) / wx;
    l -= step;
    u = x / wx;
    if (std::abs(step) < 1e-12 * std::abs(l))
    {
      if (!(l.imag() > 0) || modalAssuranceCriterion(mode.p, u) < 0.9)
        return false;
      mode.lambda = l;
      mode.p = u;
      return true;
    }
  }
  return false;
}

LiveResponseModel::LiveResponseModel(const model::Rotor& rotor, LiveResponseSettings settings)
  : m_impl(std::make_unique<Impl>())
{
  Impl& m = *m_impl;
  if (!std::isfinite(settings.maxSpeedRpm) || settings.maxSpeedRpm < 0)
    throw std::invalid_argument("live response: maximum speed must be finite and >= 0 rpm");
  if (rotor.unbalances.empty())
    throw std::invalid_argument("live response: the model has no unbalance");
  if (rotor.probes.empty())
    throw std::invalid_argument("live response: the model has no probe");
  m.settings = settings;
  m.rotor = rotor;
  m.built = rotor;
  AssemblyOptions ao;
  ao.maxElementLengthM = settings.maxElementLengthM;
  m.assembler = std::make_unique<RotorAssembler>(rotor, ao);
  const RotorAssembler& a = *m.assembler;
  const ResponseSystem system = ResponseSystem::fromAssembler(a);
  m.n = system.size();
  m.nodePositions = a.mesh().nodePositionsM;
  const auto& layout = a.layout();

  // Basis: modes below the cut-off plus static corrections for the unbalance pattern and a unit
  // load on each DOF of every bearing node and every disk node (see the header).
  const auto loads = unbalanceLoads(rotor);
  auto forcing = assembleForcing(loads, m.n, [&](double z, Dof d) { return a.dofAt(z, d); });
  ResponseBasisOptions bo;
  bo.cutoffRadPerS = settings.cutoffFactor * std::max(settings.maxSpeedRpm, 1.0) * kRpmToRadPerS;
  bo.minModeCount = settings.minModes;
  bo.referenceOmegaRadPerS = 0.5 * settings.maxSpeedRpm * kRpmToRadPerS;
  for (const auto& f : forcing)
    for (const Eigen::VectorXcd* v : { &f.constant, &f.perOmegaSquared })
      if (v->norm() > 0)
      {
        bo.correctionLoads.push_back(v->real());
        bo.correctionLoads.push_back(v->imag());
      }
  auto unitLoadsAt = [&](double z)
  {
    for (int k = 0; k < 4; ++k)
      bo.correctionLoads.push_back(
        Eigen::VectorXd::Unit(m.n, static_cast<Eigen::Index>(a.dofAt(z, static_cast<Dof>(k)))));
  };
  for (const auto& b : rotor.bearings)
    unitLoadsAt(b.positionM);
  for (const auto& d : rotor.disks)
    unitLoadsAt(d.positionM);
  bo.couplingCorrections = true;
  const ResponseBasis basis = ResponseBasis::compute(system, bo);
  m.phi = basis.vectors();
  m.r = m.phi.cols();

  const SystemMatrices& base = a.speedIndependent();
  m.Mr0 = m.phi.transpose() * base.M * m.phi;
  m.Gr0 = m.phi.transpose() * base.G * m.phi;
  m.Kshaft = m.phi.transpose() * base.K * m.phi;
  m.Cshaft = m.phi.transpose() * base.C * m.phi;
  // M_r,0 is the identity up to rounding (M-orthonormal basis): make it exactly so, which lets
  // the eigenproblem skip the mass solve.
  if ((m.Mr0 - Eigen::MatrixXd::Identity(m.r, m.r)).cwiseAbs().maxCoeff() < 1e-10)
    m.Mr0.setIdentity();
  auto rowsAt = [&](double z)
  {
    Eigen::MatrixXd rows(4, m.r);
    for (int k = 0; k < 4; ++k)
      rows.row(k) = m.phi.row(static_cast<Eigen::Index>(a.dofAt(z, static_cast<Dof>(k))));
    return rows;
  };
  for (const auto& b : rotor.bearings)
    m.bearingRows.push_back(rowsAt(b.positionM));
  for (const auto& d : rotor.disks)
    m.diskRows.push_back(rowsAt(d.positionM));
  for (const auto& u : rotor.unbalances)
  {
    m.unitUnbalance.push_back(
      m.phi.row(static_cast<Eigen::Index>(a.dofAt(u.positionM, Dof::X))).transpose());
    m.unitUnbalanceY.push_back(
      m.phi.row(static_cast<Eigen::Index>(a.dofAt(u.positionM, Dof::Y))).transpose());
  }
  m.probeRows = (probeRows(a, &m.probeNames) * m.phi).cast<std::complex<double>>();
  const auto nodes = static_cast<Eigen::Index>(layout.nodeCount);
  m.xRows.resize(nodes, m.r);
  m.yRows.resize(nodes, m.r);
  for (std::size_t k = 0; k < layout.nodeCount; ++k)
  {
    m.xRows.row(static_cast<Eigen::Index>(k)) =
      m.phi.row(static_cast<Eigen::Index>(layout.index(k, Dof::X)));
    m.yRows.row(static_cast<Eigen::Index>(k)) =
      m.phi.row(static_cast<Eigen::Index>(layout.index(k, Dof::Y)));
  }
  const Eigen::MatrixXd P = m.xRows.transpose() * m.yRows;
  m.whirlSkew = 0.5 * (P - P.transpose());
  m.whirlNorm = m.xRows.transpose() * m.xRows + m.yRows.transpose() * m.yRows;
  m.refresh();
}

LiveResponseModel::~LiveResponseModel() = default;

bool LiveResponseModel::sameStructure(const model::Rotor& a, const model::Rotor& b)
{
  if (a.materials != b.materials || a.sections != b.sections || a.probes != b.probes ||
      a.shearCoefficient != b.shearCoefficient || a.maxElementLengthM != b.maxElementLengthM ||
      a.disks.size() != b.disks.size() || a.bearings.size() != b.bearings.size() ||
      a.unbalances.size() != b.unbalances.size())
    return false;
  for (std::size_t i = 0; i < a.disks.size(); ++i)
    if (a.disks[i].positionM != b.disks[i].positionM)
      return false;
  for (std::size_t i = 0; i < a.bearings.size(); ++i)
    if (a.bearings[i].positionM != b.bearings[i].positionM)
      return false;
  for (std::size_t i = 0; i < a.unbalances.size(); ++i)
    if (a.unbalances[i].positionM != b.unbalances[i].positionM)
      return false;
  return true;
}

void LiveResponseModel::setBearing(std::size_t index, const model::Bearing& bearing)
{
  auto& bearings = m_impl->rotor.bearings;
  if (index >= bearings.size())
    throw std::invalid_argument("live response: no bearing " + std::to_string(index));
  if (bearing.positionM != bearings[index].positionM)
    throw std::invalid_argument("bearing '" + bearing.name +
                                "': position changed (needs a new model)");
  checkBearing(bearing);
  bearings[index] = bearing;
  m_impl->refresh();
}

void LiveResponseModel::setDisk(std::size_t index, const model::Disk& disk)
{
  auto& disks = m_impl->rotor.disks;
  if (index >= disks.size())
    throw std::invalid_argument("live response: no disk " + std::to_string(index));
  if (disk.positionM != disks[index].positionM)
    throw std::invalid_argument("disk '" + disk.name + "': position changed (needs a new model)");
  checkDisk(disk);
  disks[index] = disk;
  m_impl->refresh();
}

void LiveResponseModel::setUnbalance(std::size_t index, const model::Unbalance& unbalance)
{
  auto& list = m_impl->rotor.unbalances;
  if (index >= list.size())
    throw std::invalid_argument("live response: no unbalance " + std::to_string(index));
  if (unbalance.positionM != list[index].positionM)
    throw std::invalid_argument("unbalance '" + unbalance.name +
                                "': position changed (needs a new model)");
  checkUnbalance(unbalance);
  list[index] = unbalance;
  m_impl->refresh();
}

bool LiveResponseModel::applyEdits(const model::Rotor& rotor)
{
  if (!sameStructure(m_impl->rotor, rotor))
    return false;
  for (const auto& b : rotor.bearings)
    checkBearing(b);
  for (const auto& d : rotor.disks)
    checkDisk(d);
  for (const auto& u : rotor.unbalances)
    checkUnbalance(u);
  m_impl->rotor = rotor;
  m_impl->refresh();
  return true;
}

const model::Rotor& LiveResponseModel::rotor() const
{
  return m_impl->rotor;
}
const LiveResponseSettings& LiveResponseModel::settings() const
{
  return m_impl->settings;
}
bool LiveResponseModel::covers(double speedRpm) const
{
  return speedRpm <= m_impl->settings.maxSpeedRpm * (1.0 + 1e-12);
}
const std::vector<std::string>& LiveResponseModel::probeNames() const
{
  return m_impl->probeNames;
}
const std::vector<double>& LiveResponseModel::nodePositionsM() const
{
  return m_impl->nodePositions;
}
Eigen::Index LiveResponseModel::fullSize() const
{
  return m_impl->n;
}
Eigen::Index LiveResponseModel::reducedSize() const
{
  return m_impl->r;
}

Eigen::VectorXcd LiveResponseModel::probePhasorsAt(double speedRpm) const
{
  return m_impl->probeRows * m_impl->solve(speedRpm);
}

PlaneInfluence LiveResponseModel::planeInfluenceAt(double speedRpm) const
{
  const Impl& m = *m_impl;
  if (!std::isfinite(speedRpm) || speedRpm < 0 || !covers(speedRpm))
    throw std::invalid_argument("live response: speed " + std::to_string(speedRpm) +
                                " rpm is outside 0 .. the model's maximum speed " +
                                std::to_string(m.settings.maxSpeedRpm) + " rpm");
  const double w = speedRpm * kRpmToRadPerS;
  Eigen::MatrixXd K, C;
  m.stiffnessDamping(speedRpm, K, C);
  Eigen::MatrixXcd Z;
  formDynamicStiffness(m.Mr, C, m.Gr, K, w, 1, Z);
  const auto disks = static_cast<Eigen::Index>(m.diskRows.size());
  // Forward unit unbalance at disk d: F_x = Omega^2, F_y = -i Omega^2 (HarmonicLoad.h).
  Eigen::MatrixXcd forcing(m.r, disks);
  const std::complex<double> minusI(0, -1);
  for (Eigen::Index d = 0; d < disks; ++d)
    forcing.col(d) =
      (w * w) *
      (m.diskRows[static_cast<std::size_t>(d)].row(0).transpose().cast<std::complex<double>>() +
       minusI *
         m.diskRows[static_cast<std::size_t>(d)].row(1).transpose().cast<std::complex<double>>());
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Z);
  const Eigen::MatrixXcd p = lu.solve(forcing);
  if (!p.allFinite())
    throw std::runtime_error("live response: the dynamic stiffness is singular at " +
                             std::to_string(speedRpm) + " rpm (an undamped resonance?)");
  PlaneInfluence out;
  out.speedRpm = speedRpm;
  out.probes = m.probeRows * p;
  const auto stations = disks + static_cast<Eigen::Index>(m.bearingRows.size());
  out.stationX.resize(stations, disks);
  out.stationY.resize(stations, disks);
  for (Eigen::Index s = 0; s < stations; ++s)
  {
    const Eigen::MatrixXd& rows = s < disks ? m.diskRows[static_cast<std::size_t>(s)]
                                            : m.bearingRows[static_cast<std::size_t>(s - disks)];
    out.stationX.row(s) = rows.row(0).cast<std::complex<double>>() * p;
    out.stationY.row(s) = rows.row(1).cast<std::complex<double>>() * p;
  }
  return out;
}

std::vector<std::string> LiveResponseModel::stationNames() const
{
  std::vector<std::string> names;
  for (const auto& d : m_impl->rotor.disks)
    names.push_back(d.name);
  for (const auto& b : m_impl->rotor.bearings)
    names.push_back(b.name);
  return names;
}

void LiveResponseModel::computeSweep(const LiveResponseRequest& request, LiveResponse& out) const
{
  const Impl& m = *m_impl;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> speeds = request.speedsRpm;
  for (double s : speeds)
    if (!std::isfinite(s) || s < 0)
      throw std::invalid_argument("live response: speeds must be finite and >= 0 rpm");
  if (!std::isfinite(request.operatingSpeedRpm) || request.operatingSpeedRpm < 0)
    throw std::invalid_argument("live response: operating speed must be finite and >= 0 rpm");
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
  const double top = std::max(speeds.empty() ? 0.0 : speeds.back(), request.operatingSpeedRpm);
  if (!covers(top))
    throw std::invalid_argument("live response: " + std::to_string(top) +
                                " rpm is above the model's maximum speed " +
                                std::to_string(m.settings.maxSpeedRpm) + " rpm");
  const auto p = m.probeRows.rows();
  out.speedsRpm = speeds;
  out.probePhasors.resize(static_cast<Eigen::Index>(speeds.size()), p);
  out.operatingSpeedRpm = request.operatingSpeedRpm;
  for (std::size_t i = 0; i < speeds.size(); ++i)
  {
    if (cancelled(request))
    {
      out.cancelled = true;
      return;
    }
    out.probePhasors.row(static_cast<Eigen::Index>(i)) =
      (m.probeRows * m.solve(speeds[i])).transpose();
  }
  const Eigen::VectorXcd q = m.solve(request.operatingSpeedRpm);
  out.operatingProbePhasors = m.probeRows * q;
  out.operatingNodeX = m.xRows.cast<std::complex<double>>() * q;
  out.operatingNodeY = m.yRows.cast<std::complex<double>>() * q;

  // Peaks: interior amplitude maxima above 5 % of each probe's largest (as findPeaks).
  out.peaks.clear();
  std::vector<SpeedGridSample> samples;
  if (request.polishPeaks)
    for (std::size_t i = 0; i < speeds.size(); ++i)
      samples.push_back({ speeds[i] * kRpmToRadPerS,
                          out.probePhasors.row(static_cast<Eigen::Index>(i)).transpose(),
                          false });
  if (request.polishPeaks)
  {
    const OutputEvaluator evaluate = [&](double w)
    { return Eigen::VectorXcd(m.probeRows * m.solve(w / kRpmToRadPerS)); };
    for (const auto& pk : findPeaks(samples, evaluate))
      out.peaks.push_back({ static_cast<std::size_t>(pk.output),
                            pk.omegaRadPerS / kRpmToRadPerS,
                            std::abs(pk.phasor) });
  }
  else
    for (Eigen::Index j = 0; j < p; ++j)
    {
      const Eigen::VectorXd a = out.probePhasors.col(j).cwiseAbs();
      const double largest = a.size() ? a.maxCoeff() : 0.0;
      for (Eigen::Index i = 1; i + 1 < a.size(); ++i)
      {
        if (!(a(i) > a(i - 1) && a(i) >= a(i + 1)) || a(i) < 0.05 * largest)
          continue;
        // Vertex of the parabola through the three points (non-uniform spacing allowed).
        const double x0 = speeds[static_cast<std::size_t>(i - 1)],
                     x1 = speeds[static_cast<std::size_t>(i)],
                     x2 = speeds[static_cast<std::size_t>(i + 1)];
        const double d1 = (a(i) - a(i - 1)) / (x1 - x0), d2 = (a(i + 1) - a(i)) / (x2 - x1);
        const double curv = (d2 - d1) / (x2 - x0);
        double x = x1, y = a(i);
        if (curv < 0)
        {
          x = 0.5 * (x0 + x1) - d1 / (2.0 * curv);
          x = std::clamp(x, x0, x2);
          // Newton form: p(x) = a(i-1) + d1 (x - x0) + curv (x - x0)(x - x1).
          y = a(i - 1) + d1 * (x - x0) + curv * (x - x0) * (x - x1);
        }
        out.peaks.push_back({ static_cast<std::size_t>(j), x, y });
      }
    }
  std::sort(out.peaks.begin(),
            out.peaks.end(),
            [](const LivePeak& a, const LivePeak& b) { return a.speedRpm < b.speedRpm; });
  out.responseMs = msSince(t0);
}

namespace
{
/// The live model's reduced modes for the one tracking routine (ModeTracking.h): on the compact
/// basis (Campbell) or the whole reduced basis (critical speeds), continued between trial speeds
/// by inverse iteration.
class LiveModes : public ModeSource
{
public:
  LiveModes(const LiveResponseModel::Impl& model, const Eigen::MatrixXd* compact)
    : m_model(model)
    , m_compact(compact)
  {
  }

  std::vector<ComplexMode> modesAt(double speedRpm, std::size_t count) const override
  {
    std::vector<ComplexMode> out;
    for (const ReducedMode& r : m_model.modes(speedRpm, count, m_compact))
      out.push_back(modeOf(r));
    return out;
  }

  ComplexMode follow(double speedRpm,
                     const ComplexMode& from,
                     std::size_t candidates) const override
  {
    ReducedMode next{ from.eigenvalue, from.coordinates };
    if (m_model.continueMode(speedRpm, next))
      return modeOf(next);
    return ModeSource::follow(speedRpm, from, candidates);
  }

private:
  ComplexMode modeOf(const ReducedMode& r) const
  {
    ComplexMode m;
    m.eigenvalue = r.lambda;
    const double wn = std::abs(r.lambda);
    m.naturalFrequencyHz = wn / kTwoPi;
    m.dampedFrequencyHz = r.lambda.imag() / kTwoPi;
    m.dampingRatio = -r.lambda.real() / wn;
    m.logDecrement = std::abs(m.dampingRatio) >= 1.0
                       ? std::numeric_limits<double>::infinity()
                       : kTwoPi * m.dampingRatio / std::sqrt(1.0 - m.dampingRatio * m.dampingRatio);
    m.whirl = m_model.whirlOf(r.p, &m.whirlIndex);
    m.coordinates = r.p;
    return m;
  }

  const LiveResponseModel::Impl& m_model;
  const Eigen::MatrixXd* m_compact;
};
} // namespace

void LiveResponseModel::computeCampbell(const LiveResponseRequest& request, LiveResponse& out) const
{
  const Impl& m = *m_impl;
  const auto t0 = std::chrono::steady_clock::now();
  out.campbell = {};
  if (request.campbellSpeedsRpm.empty())
    return;
  if (request.campbellModes == 0)
    throw std::invalid_argument("live response: Campbell mode count must be positive");
  for (double s : request.campbellSpeedsRpm)
    if (!std::isfinite(s) || s < 0 || !covers(s))
      throw std::invalid_argument("live response: Campbell speed " + std::to_string(s) +
                                  " rpm is outside 0 .. the model's maximum speed");
  Eigen::MatrixXd psi;
  if (request.compactCampbell)
  {
    const auto [lo, hi] =
      std::minmax_element(request.campbellSpeedsRpm.begin(), request.campbellSpeedsRpm.end());
    psi = m.compactBasis(0.5 * (*lo + *hi), request.campbellModes + request.extraCandidates);
  }
  const LiveModes source(m, request.compactCampbell ? &psi : nullptr);
  out.campbell = trackCampbell(source,
                               request.campbellSpeedsRpm,
                               { request.campbellModes, request.extraCandidates },
                               "live response",
                               request.cancel,
                               &out.cancelled);
  if (!out.cancelled)
    out.campbellMs = msSince(t0);
}

void LiveResponseModel::computeCriticalSpeeds(const LiveResponseRequest& request,
                                              LiveResponse& out) const
{
  const auto t0 = std::chrono::steady_clock::now();
  out.criticalSpeeds.clear();
  const CampbellDiagram& d = out.campbell;
  if (!request.criticalSpeeds || d.tracks.empty() || d.speedsRpm.size() < 2 || out.cancelled)
    return;
  CriticalSearch search; // bracketCriticalSpeeds checks the tolerance and the orders
  search.orders = request.criticalOrders;
  search.toleranceRpm = request.criticalToleranceRpm;
  search.candidates = request.campbellModes + request.extraCandidates;
  search.cancel = request.cancel;
  out.criticalSpeeds =
    bracketCriticalSpeeds(LiveModes(*m_impl, nullptr), d, search, &out.cancelled);
  if (!out.cancelled)
    out.criticalMs = msSince(t0);
}

LiveResponse LiveResponseModel::evaluate(const LiveResponseRequest& request) const
{
  LiveResponse out;
  computeSweep(request, out);
  if (out.cancelled)
    return out;
  computeCampbell(request, out);
  if (out.cancelled)
    return out;
  computeCriticalSpeeds(request, out);
  return out;
}

} // namespace rotortwin::sim
