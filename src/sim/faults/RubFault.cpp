#include "sim/faults/RubFault.h"

#include "sim/HarmonicLoad.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"

#include <cmath>
#include <stdexcept>

namespace rotortwin::sim::faults
{

RubRun simulateRub(const model::Rotor& rotor,
                   const RubParameters& rub,
                   const RubRunOptions& options)
{
  if (!(rub.clearanceM > 0.0) || !(rub.contactStiffnessNPerM > 0.0) ||
      !(rub.frictionCoefficient >= 0.0))
    throw std::invalid_argument("rub: clearance and contact stiffness must be positive, "
                                "friction >= 0");
  if (!(options.durationS > 0.0) || !(options.sampleRateHz > 0.0) || options.substeps < 1)
    throw std::invalid_argument("rub: duration, sample rate and substeps must be positive");
  AssemblyOptions ao;
  ao.maxElementLengthM = options.maxElementLengthM;
  RotorAssembler a(rotor, ao);
  const SystemMatrices m = a.at(options.speedRpm);
  const double omega = radPerSFromRpm(options.speedRpm);
  const Eigen::Index n = m.M.rows();
  const Eigen::MatrixXd D = m.C + omega * m.G;
  const double dt = 1.0 / (options.sampleRateHz * options.substeps);
  const Eigen::MatrixXd keff = m.K + (2.0 / dt) * D + (4.0 / (dt * dt)) * m.M;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(keff);
  // Unbalance forcing f(t) = Re(F e^{i Omega t}).
  Eigen::VectorXcd F = Eigen::VectorXcd::Zero(n);
  const auto loads = unbalanceLoads(rotor);
  if (!loads.empty())
    for (const auto& hf : assembleForcing(loads, n, [&](double z, Dof d) { return a.dofAt(z, d); }))
      if (hf.order == 1)
        F = hf.at(omega);
  const auto ix = static_cast<Eigen::Index>(a.dofAt(rub.positionM, Dof::X));
  const auto iy = static_cast<Eigen::Index>(a.dofAt(rub.positionM, Dof::Y));
  const Eigen::MatrixXd rows = allProbeRows(a);
  auto contact = [&](const Eigen::VectorXd& q, bool* touching)
  {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
    const double x = q(ix), y = q(iy);
    const double r = std::hypot(x, y);
    *touching = r > rub.clearanceM;
    if (*touching)
    {
      const double fn = rub.contactStiffnessNPerM * (r - rub.clearanceM);
      const double nx = x / r, ny = y / r;
      f(ix) = -fn * nx + rub.frictionCoefficient * fn * ny;
      f(iy) = -fn * ny - rub.frictionCoefficient * fn * nx;
    }
    return f;
  };
  auto force = [&](double t) -> Eigen::VectorXd { return (F * std::polar(1.0, omega * t)).real(); };
  const auto samples =
    static_cast<Eigen::Index>(std::llround(options.durationS * options.sampleRateHz));
  RubRun out;
  out.sampleRateHz = options.sampleRateHz;
  for (const auto& p : rotor.probes)
    out.probes.push_back(p.name);
  out.probeSignals.resize(samples, rows.rows());
  out.contactXY.resize(samples, 2);
  // Start on the linear steady-state orbit (no start-up transient): q0 = Re Q, v0 = Re(i W Q).
  const Eigen::VectorXcd q0 =
    F.isZero() ? Eigen::VectorXcd::Zero(n).eval() : solveHarmonic(m, F, omega, 1);
  Eigen::VectorXd q = q0.real();
  Eigen::VectorXd v = (std::complex<double>(0.0, omega) * q0).real();
  bool touching = false;
  Eigen::VectorXd acc = m.M.ldlt().solve(force(0.0) - m.K * q - D * v);
  double t = 0.0;
  for (Eigen::Index s = 0; s < samples; ++s)
  {
    out.probeSignals.row(s) = (rows * q).transpose();
    out.contactXY(s, 0) = q(ix);
    out.contactXY(s, 1) = q(iy);
    bool anyContact = false;
    for (int k = 0; k < options.substeps; ++k)
    {
      const Eigen::VectorXd fc = contact(q + dt * v, &touching);
      anyContact = anyContact || touching;
      t += dt;
      const Eigen::VectorXd rhs = force(t) + fc +
                                  m.M * ((4.0 / (dt * dt)) * q + (4.0 / dt) * v + acc) +
                                  D * ((2.0 / dt) * q + v);
      const Eigen::VectorXd qNew = lu.solve(rhs);
      const Eigen::VectorXd vNew = (2.0 / dt) * (qNew - q) - v;
      acc = (4.0 / (dt * dt)) * (qNew - q) - (4.0 / dt) * v - acc;
      q = qNew;
      v = vNew;
    }
    if (!q.allFinite())
      throw std::runtime_error("rub: the integration diverged (reduce the step: more substeps, or "
                               "a softer contact)");
    if (anyContact)
      ++out.contactSamples;
  }
  return out;
}

} // namespace rotortwin::sim::faults
