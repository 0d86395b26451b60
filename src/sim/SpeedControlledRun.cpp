#include "sim/SpeedControlledRun.h"

#include "sim/ResponseBasis.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

SpeedControlledSystem SpeedControlledSystem::fromRotor(const model::Rotor& rotor,
                                                       double maxElementLengthM)
{
  if (!rotor.drive)
    throw std::invalid_argument("speed control needs a drive (motor inertia and coupling) in the "
                                "model: /drive is missing");
  AssemblyOptions ao;
  ao.torsion = true;
  ao.maxElementLengthM = maxElementLengthM;
  const RotorAssembler assembler(rotor, ao);
  const DofLayout& layout = assembler.layout();
  if (!layout.motorDof)
    throw std::invalid_argument("speed control: the assembly has no motor DOF (/drive)");
  const auto n = static_cast<Eigen::Index>(layout.size());
  std::vector<Eigen::Index> lateral, torsional;
  std::vector<Eigen::Index> lateralPosition(static_cast<std::size_t>(n), -1),
    torsionalPosition(static_cast<std::size_t>(n), -1);
  for (std::size_t d : assembler.lateralDofs())
    lateral.push_back(static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::find(lateral.begin(), lateral.end(), i) == lateral.end())
      torsional.push_back(i);
  for (std::size_t i = 0; i < lateral.size(); ++i)
    lateralPosition[static_cast<std::size_t>(lateral[i])] = static_cast<Eigen::Index>(i);
  for (std::size_t i = 0; i < torsional.size(); ++i)
    torsionalPosition[static_cast<std::size_t>(torsional[i])] = static_cast<Eigen::Index>(i);

  SpeedControlledSystem s;
  const ResponseSystem full = ResponseSystem::fromAssembler(assembler);
  s.lateral = full.restricted(lateral);
  const SystemMatrices at0 = full.at(0.0);
  s.torsion.M = at0.M(torsional, torsional);
  s.torsion.C = at0.C(torsional, torsional);
  s.torsion.K = at0.K(torsional, torsional);
  s.torsion.motorIndex = torsionalPosition[layout.motorIndex()];
  // Shaft speed weights: lumped polar inertia of each shaft node (row sums of Mt).
  s.torsion.shaftWeights = s.torsion.M.rowwise().sum();
  s.torsion.shaftWeights[s.torsion.motorIndex] = 0.0;
  const double total = s.torsion.shaftWeights.sum();
  if (!(total > 0.0))
    throw std::invalid_argument("speed control: the shaft has no polar inertia");
  s.torsion.shaftWeights /= total;

  for (const auto& u : rotor.unbalances)
  {
    RotatingUnbalance r;
    r.xDof = lateralPosition[assembler.dofAt(u.positionM, Dof::X)];
    r.yDof = lateralPosition[assembler.dofAt(u.positionM, Dof::Y)];
    r.angleDof = torsionalPosition[assembler.dofAt(u.positionM, Dof::PhiZ)];
    r.magnitudeKgM = u.magnitudeKgM;
    r.phaseRad = u.phaseDeg * std::numbers::pi / 180.0;
    s.unbalances.push_back(r);
  }
  for (const auto& load : bearingCorrectionLoads(assembler))
  {
    Eigen::Index dof = 0;
    load.maxCoeff(&dof);
    if (lateralPosition[static_cast<std::size_t>(dof)] >= 0)
      s.bearingDofs.push_back(lateralPosition[static_cast<std::size_t>(dof)]);
  }
  const Eigen::MatrixXd rows = sim::probeRows(assembler, &s.probeNames);
  s.probeRows = rows(Eigen::all, lateral);
  return s;
}

namespace
{
/// Newmark average-acceleration coefficients for step h.
struct Newmark
{
  double h, a0, a1;
  explicit Newmark(double step)
    : h(step)
    , a0(4.0 / (step * step))
    , a1(2.0 / step)
  {
  }
};
} // namespace

SpeedControlledRunResult runSpeedControlled(const SpeedControlledSystem& system,
                                            const SpeedControlledRunOptions& options)
{
  if (!options.referenceRadPerS)
    throw std::invalid_argument("speed control: no reference speed given");
  if (!(options.durationS > 0.0) || !std::isfinite(options.durationS))
    throw std::invalid_argument("speed control: duration must be positive");
  if (!(options.sampleRateHz > 0.0) || !std::isfinite(options.sampleRateHz))
    throw std::invalid_argument("speed control: sample rate must be positive");
  if (options.substeps < 1)
    throw std::invalid_argument("speed control: substeps must be >= 1");
  if (!std::isfinite(options.initialSpeedRadPerS) || !std::isfinite(options.dragNmsPerRad) ||
      options.dragNmsPerRad < 0)
    throw std::invalid_argument("speed control: initial speed and drag must be finite, drag >= 0");

  const TorsionalChain& tc = system.torsion;
  const Eigen::Index nt = tc.M.rows();
  const double J = system.driveInertiaKgM2();
  SpeedControlledRunResult result;
  SpeedControllerSettings gains = options.controller;
  if (gains.kp == 0.0 && gains.ki == 0.0)
  {
    const double limit = options.torqueLimitNm > 0 ? options.torqueLimitNm : 100.0 * J;
    gains = SpeedController::design(J, options.bandwidthHz, limit, options.controllerDampingRatio);
  }
  SpeedController controller(gains);
  result.controller = gains;

  const double h = 1.0 / (options.sampleRateHz * options.substeps);
  const auto steps =
    static_cast<Eigen::Index>(std::llround(options.durationS * options.sampleRateHz)) *
    options.substeps;
  const Newmark nm(h);

  // Torsion: constant matrices, drag as damping.
  const Eigen::MatrixXd Ct =
    tc.C + options.dragNmsPerRad * Eigen::MatrixXd(tc.shaftWeights.asDiagonal());
  const Eigen::PartialPivLU<Eigen::MatrixXd> torsionKhat(tc.K + nm.a1 * Ct + nm.a0 * tc.M);
  const Eigen::PartialPivLU<Eigen::MatrixXd> torsionMass(tc.M);
  Eigen::VectorXd th = Eigen::VectorXd::Zero(nt);
  Eigen::VectorXd om = Eigen::VectorXd::Constant(nt, options.initialSpeedRadPerS);
  const double dragTorque = options.dragNmsPerRad * options.initialSpeedRadPerS;
  controller.presetTorque(dragTorque); // bumpless start at the initial speed
  Eigen::VectorXd ft = Eigen::VectorXd::Zero(nt);
  ft[tc.motorIndex] = std::clamp(dragTorque, -gains.torqueLimitNm, gains.torqueLimitNm);
  Eigen::VectorXd al = torsionMass.solve(ft - Ct * om - tc.K * th);

  // Lateral: reduced basis unless asked otherwise.
  double maxSpeed = std::abs(options.initialSpeedRadPerS);
  for (int i = 0; i <= 100; ++i)
    maxSpeed = std::max(maxSpeed, std::abs(options.referenceRadPerS(options.durationS * i / 100)));
  const Eigen::Index nl = system.lateral.size();
  Eigen::MatrixXd basis;
  if (options.modeCount != 0)
  {
    ResponseBasisOptions bo;
    bo.referenceOmegaRadPerS = maxSpeed * 0.5;
    if (options.modeCount > 0)
      bo.modeCount = options.modeCount;
    else
    {
      bo.cutoffRadPerS = 3.0 * std::max(maxSpeed, 1.0);
      bo.minModeCount = 8;
    }
    for (const auto& u : system.unbalances)
    {
      bo.correctionLoads.push_back(Eigen::VectorXd::Unit(nl, u.xDof));
      bo.correctionLoads.push_back(Eigen::VectorXd::Unit(nl, u.yDof));
    }
    for (Eigen::Index d : system.bearingDofs)
      bo.correctionLoads.push_back(Eigen::VectorXd::Unit(nl, d));
    bo.couplingCorrections = true;
    basis = ResponseBasis::compute(system.lateral, bo).vectors();
    result.lateralBasisSize = basis.cols();
  }
  const ResponseSystem lat = basis.size() ? system.lateral.projected(basis) : system.lateral;
  const Eigen::MatrixXd probes =
    basis.size() ? Eigen::MatrixXd(system.probeRows * basis) : system.probeRows;
  // Unbalance force directions in working coordinates.
  std::vector<Eigen::VectorXd> ex, ey;
  for (const auto& u : system.unbalances)
  {
    ex.push_back(basis.size() ? Eigen::VectorXd(basis.row(u.xDof).transpose())
                              : Eigen::VectorXd::Unit(nl, u.xDof));
    ey.push_back(basis.size() ? Eigen::VectorXd(basis.row(u.yDof).transpose())
                              : Eigen::VectorXd::Unit(nl, u.yDof));
  }
  const Eigen::Index r = lat.size();
  auto unbalanceForce =
    [&](const Eigen::VectorXd& angle, const Eigen::VectorXd& speed, const Eigen::VectorXd& accel)
  {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(r);
    for (std::size_t i = 0; i < system.unbalances.size(); ++i)
    {
      const auto& u = system.unbalances[i];
      const double a = angle[u.angleDof] + u.phaseRad;
      const double w = speed[u.angleDof], dw = accel[u.angleDof];
      const double me = u.magnitudeKgM;
      f += me * (w * w * std::cos(a) + dw * std::sin(a)) * ex[i];
      f += me * (w * w * std::sin(a) - dw * std::cos(a)) * ey[i];
    }
    return f;
  };

  const Eigen::MatrixXd& Ml = lat.mass();
  const Eigen::MatrixXd& Gl = lat.gyroscopic();
  Eigen::MatrixXd Kl, Cl, Dl;
  double shaftSpeed = tc.shaftWeights.dot(om);
  double factSpeed = shaftSpeed;
  lat.stiffnessDampingAt(std::abs(factSpeed), Kl, Cl);
  Dl = Cl + factSpeed * Gl;
  Eigen::PartialPivLU<Eigen::MatrixXd> lateralKhat(Kl + nm.a1 * Dl + nm.a0 * Ml);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(r), v = Eigen::VectorXd::Zero(r);
  Eigen::VectorXd a = Ml.partialPivLu().solve(unbalanceForce(th, om, al) - Dl * v - Kl * q);

  const Eigen::Index samples = steps / options.substeps + 1;
  result.probes.timeS.resize(samples);
  result.probes.values.resize(samples, probes.rows());
  result.shaftSpeedRadPerS.resize(samples);
  result.motorSpeedRadPerS.resize(samples);
  result.referenceRadPerS.resize(samples);
  result.motorTorqueNm.resize(samples);
  double torque = ft[tc.motorIndex];
  auto record = [&](Eigen::Index row, double t)
  {
    result.probes.timeS[row] = t;
    result.probes.values.row(row) = (probes * q).transpose();
    result.shaftSpeedRadPerS[row] = shaftSpeed;
    result.motorSpeedRadPerS[row] = om[tc.motorIndex];
    result.referenceRadPerS[row] = options.referenceRadPerS(t);
    result.motorTorqueNm[row] = torque;
  };
  record(0, 0.0);

  Eigen::VectorXd rhsT(nt), thNext(nt), alNext(nt), rhsL(r), qNext(r), aNext(r);
  Eigen::Index sample = 0;
  for (Eigen::Index k = 1; k <= steps; ++k)
  {
    const double t0 = static_cast<double>(k - 1) * h, t = static_cast<double>(k) * h;
    // Controller (sampled, held over the step), then the torsional step.
    torque = controller.update(options.referenceRadPerS(t0), om[tc.motorIndex], h);
    ft.setZero();
    ft[tc.motorIndex] = torque;
    rhsT = ft + tc.M * (nm.a0 * th + 2.0 * nm.a1 * om + al) + Ct * (nm.a1 * th + om);
    thNext = torsionKhat.solve(rhsT);
    alNext = nm.a0 * (thNext - th) - 2.0 * nm.a1 * om - al;
    om += (0.5 * h) * (al + alNext);
    th.swap(thNext);
    al.swap(alNext);
    const double speedBefore = shaftSpeed;
    shaftSpeed = tc.shaftWeights.dot(om);
    const double mid = 0.5 * (speedBefore + shaftSpeed);
    // Lateral step at the mid-step speed.
    if (std::abs(mid - factSpeed) > 1e-3 * std::max(std::abs(factSpeed), 1.0))
    {
      factSpeed = mid;
      lat.stiffnessDampingAt(std::abs(factSpeed), Kl, Cl);
      Dl = Cl + factSpeed * Gl;
      lateralKhat.compute(Kl + nm.a1 * Dl + nm.a0 * Ml);
    }
    rhsL = unbalanceForce(th, om, al) - (mid - factSpeed) * (Gl * v);
    rhsL.noalias() += Ml * (nm.a0 * q + 2.0 * nm.a1 * v + a);
    rhsL.noalias() += Dl * (nm.a1 * q + v);
    qNext = lateralKhat.solve(rhsL);
    aNext = nm.a0 * (qNext - q) - 2.0 * nm.a1 * v - a;
    v += (0.5 * h) * (a + aNext);
    q.swap(qNext);
    a.swap(aNext);
    if (k % options.substeps == 0)
    {
      if (!q.allFinite() || !std::isfinite(shaftSpeed))
        throw std::runtime_error(
          "speed control: the solution is no longer finite at t = " + std::to_string(t) + " s");
      record(++sample, t);
    }
  }
  return result;
}

} // namespace rotortwin::sim
