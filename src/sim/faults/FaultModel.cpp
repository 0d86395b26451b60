#include "sim/faults/FaultModel.h"
#include "core/Conventions.h"

#include "sim/HarmonicLoad.h"
#include "sim/ProbeReceptance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace rotortwin::sim::faults
{

namespace
{
const std::complex<double> kI(0.0, 1.0);

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0)
{
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

void requireFinite(double v, const std::string& what)
{
  if (!std::isfinite(v))
    throw std::invalid_argument(what + " must be finite");
}
} // namespace

UnbalanceFault::UnbalanceFault(std::vector<model::Unbalance> planes)
  : m_planes(std::move(planes))
{
  for (const auto& u : m_planes)
  {
    requireFinite(u.magnitudeKgM, "unbalance '" + u.name + "' magnitude_kg_m");
    requireFinite(u.phaseDeg, "unbalance '" + u.name + "' phase_deg");
    if (u.magnitudeKgM < 0.0)
      throw std::invalid_argument("unbalance '" + u.name + "': magnitude must be >= 0");
  }
}

std::string UnbalanceFault::description() const
{
  std::string s = "unbalance in " + std::to_string(m_planes.size()) + " plane(s):";
  for (const auto& u : m_planes)
    s +=
      fmt(" %.4g g mm at %.1f deg at z = %.4f m;", u.magnitudeKgM * 1e6, u.phaseDeg, u.positionM);
  return s;
}

std::vector<FaultForcing> UnbalanceFault::forcing(const RotorAssembler& a, double omega) const
{
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(a.layout().size()));
  for (const auto& u : m_planes)
  {
    const std::complex<double> fx =
      u.magnitudeKgM * omega * omega * std::polar(1.0, u.phaseDeg * kPi / 180.0);
    f(static_cast<Eigen::Index>(a.dofAt(u.positionM, Dof::X))) += fx;
    f(static_cast<Eigen::Index>(a.dofAt(u.positionM, Dof::Y))) += -kI * fx;
  }
  return { { 1, f } };
}

MisalignmentFault::MisalignmentFault(MisalignmentParameters p)
  : m_p(p)
{
  requireFinite(p.parallelOffsetM, "misalignment parallel offset");
  requireFinite(p.angularRad, "misalignment angle");
  if (!(p.radialStiffnessNPerM >= 0.0) || !(p.bendingStiffnessNmPerRad >= 0.0))
    throw std::invalid_argument("misalignment: coupling stiffnesses must be >= 0");
}

std::string MisalignmentFault::description() const
{
  return fmt("coupling misalignment at z = %.4f m: parallel %.3g mm, angular %.3g deg",
             m_p.couplingPositionM,
             m_p.parallelOffsetM * 1e3,
             m_p.angularRad * 180.0 / kPi) +
         fmt(", 2x ratio %.2f, 1x ratio %.2f", m_p.ratio2x, m_p.ratio1x);
}

std::vector<FaultForcing> MisalignmentFault::forcing(const RotorAssembler& a, double) const
{
  const auto n = static_cast<Eigen::Index>(a.layout().size());
  const double psi = m_p.directionDeg * kPi / 180.0;
  const double force = m_p.radialStiffnessNPerM * m_p.parallelOffsetM;
  const double moment = m_p.bendingStiffnessNmPerRad * m_p.angularRad;
  const auto ix = static_cast<Eigen::Index>(a.dofAt(m_p.couplingPositionM, Dof::X));
  const auto iy = static_cast<Eigen::Index>(a.dofAt(m_p.couplingPositionM, Dof::Y));
  const auto itx = static_cast<Eigen::Index>(a.dofAt(m_p.couplingPositionM, Dof::ThetaX));
  const auto ity = static_cast<Eigen::Index>(a.dofAt(m_p.couplingPositionM, Dof::ThetaY));
  std::vector<FaultForcing> out;
  const double ratios[3] = { 1.0, m_p.ratio1x, m_p.ratio2x };
  for (int order = 0; order <= 2; ++order)
  {
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
    f(ix) = ratios[order] * force * std::cos(psi);
    f(iy) = ratios[order] * force * std::sin(psi);
    f(itx) = -ratios[order] * moment * std::sin(psi);
    f(ity) = ratios[order] * moment * std::cos(psi);
    out.push_back({ order, f });
  }
  return out;
}

BowFault::BowFault(double bowM, double phaseDeg)
  : m_bowM(bowM)
  , m_phaseDeg(phaseDeg)
{
  requireFinite(bowM, "bow amplitude");
  requireFinite(phaseDeg, "bow phase");
}

BowFault::BowFault(Eigen::VectorXd shapeX, double phaseDeg)
  : m_phaseDeg(phaseDeg)
  , m_shape(std::move(shapeX))
{
  if (!m_shape.allFinite())
    throw std::invalid_argument("bow shape must be finite");
}

std::string BowFault::description() const
{
  if (m_shape.size() != 0)
    return fmt("residual bow (given shape) at %.1f deg", m_phaseDeg);
  return fmt(
    "residual bow %.4g um (half sine between the bearings) at %.1f deg", m_bowM * 1e6, m_phaseDeg);
}

Eigen::VectorXcd BowFault::bowPhasor(const RotorAssembler& a) const
{
  const DofLayout& layout = a.layout();
  const auto n = static_cast<Eigen::Index>(layout.size());
  const std::complex<double> rot = std::polar(1.0, m_phaseDeg * kPi / 180.0);
  Eigen::VectorXcd u = Eigen::VectorXcd::Zero(n);
  const auto& z = a.mesh().nodePositionsM;
  double zA = 0.0, zB = a.rotor().shaftLengthM();
  if (a.rotor().bearings.size() >= 2)
  {
    zA = 1e300;
    zB = -1e300;
    for (const auto& b : a.rotor().bearings)
    {
      zA = std::min(zA, b.positionM);
      zB = std::max(zB, b.positionM);
    }
  }
  const double span = zB - zA;
  if (m_shape.size() == 0 && !(span > 0.0))
    throw std::invalid_argument("bow: the half-sine shape needs two bearings apart");
  if (m_shape.size() != 0 && m_shape.size() != n)
    throw std::invalid_argument("bow: shape has " + std::to_string(m_shape.size()) +
                                " entries, the model " + std::to_string(n));
  for (std::size_t k = 0; k < layout.nodeCount; ++k)
  {
    double s = 0.0, slope = 0.0;
    const auto ix = static_cast<Eigen::Index>(layout.index(k, Dof::X));
    const auto ity = static_cast<Eigen::Index>(layout.index(k, Dof::ThetaY));
    if (m_shape.size() != 0)
    {
      s = m_shape(ix);
      slope = m_shape(ity);
    }
    else if (z[k] < zA)
    {
      slope = m_bowM * kPi / span;
      s = slope * (z[k] - zA);
    }
    else if (z[k] > zB)
    {
      slope = -m_bowM * kPi / span;
      s = slope * (z[k] - zB);
    }
    else
    {
      s = m_bowM * std::sin(kPi * (z[k] - zA) / span);
      slope = m_bowM * kPi / span * std::cos(kPi * (z[k] - zA) / span);
    }
    // Rotating bow: x = s cos(Wt + b), y = s sin(Wt + b); thetaY = dx/dz, thetaX = -dy/dz.
    u(ix) = s * rot;
    u(static_cast<Eigen::Index>(layout.index(k, Dof::Y))) = -kI * s * rot;
    u(ity) = slope * rot;
    u(static_cast<Eigen::Index>(layout.index(k, Dof::ThetaX))) = kI * slope * rot;
  }
  return u;
}

std::vector<FaultForcing> BowFault::forcing(const RotorAssembler& a, double) const
{
  const Eigen::MatrixXd& ks = a.speedIndependent().K;
  return { { 1, ks.cast<std::complex<double>>() * bowPhasor(a) } };
}

BearingChangeFault::BearingChangeFault(std::size_t bearing,
                                       std::string direction,
                                       double stiffnessFactor,
                                       double dampingFactor)
  : m_bearing(bearing)
  , m_direction(std::move(direction))
  , m_kFactor(stiffnessFactor)
  , m_cFactor(dampingFactor)
{
  if (m_direction != "x" && m_direction != "y" && m_direction != "both")
    throw std::invalid_argument("bearing change: direction '" + m_direction + "' (x, y, both)");
  if (!(stiffnessFactor >= 0.0) || !(dampingFactor >= 0.0) || !std::isfinite(stiffnessFactor) ||
      !std::isfinite(dampingFactor))
    throw std::invalid_argument("bearing change: factors must be finite and >= 0");
}

std::string BearingChangeFault::description() const
{
  return "bearing " + std::to_string(m_bearing) + " " + m_direction +
         fmt(": stiffness %+.0f %%, damping %+.0f %%",
             (m_kFactor - 1.0) * 100.0,
             (m_cFactor - 1.0) * 100.0);
}

void BearingChangeFault::modify(model::Rotor& rotor) const
{
  if (m_bearing >= rotor.bearings.size())
    throw std::invalid_argument("bearing change: bearing " + std::to_string(m_bearing) +
                                " out of range (the model has " +
                                std::to_string(rotor.bearings.size()) + ")");
  for (auto& c : rotor.bearings[m_bearing].coefficients)
  {
    if (m_direction != "y")
    {
      c.kxxNPerM *= m_kFactor;
      c.cxxNsPerM *= m_cFactor;
    }
    if (m_direction != "x")
    {
      c.kyyNPerM *= m_kFactor;
      c.cyyNsPerM *= m_cFactor;
    }
  }
}

ForceInputFault::ForceInputFault(ForceInputParameters p)
  : m_p(p)
{
  for (int k = 0; k < 3; ++k)
  {
    requireFinite(p.amplitudeN[k], "force input amplitude");
    requireFinite(p.phaseRad[k], "force input phase");
  }
}

std::string ForceInputFault::description() const
{
  return fmt("force input at z = %.4f m, %.0f deg: ", m_p.positionM, m_p.angleDeg) +
         fmt(
           "A %.4g N, B %.4g N, C %.4g N", m_p.amplitudeN[0], m_p.amplitudeN[1], m_p.amplitudeN[2]);
}

std::vector<FaultForcing> ForceInputFault::forcing(const RotorAssembler& a, double) const
{
  const auto n = static_cast<Eigen::Index>(a.layout().size());
  const double th = m_p.angleDeg * kPi / 180.0;
  std::vector<FaultForcing> out;
  for (int k = 0; k < 3; ++k)
  {
    if (m_p.amplitudeN[k] == 0.0)
      continue;
    const std::complex<double> f = std::polar(m_p.amplitudeN[k], m_p.phaseRad[k] - kPi / 2.0);
    Eigen::VectorXcd v = Eigen::VectorXcd::Zero(n);
    v(static_cast<Eigen::Index>(a.dofAt(m_p.positionM, Dof::X))) = f * std::cos(th);
    v(static_cast<Eigen::Index>(a.dofAt(m_p.positionM, Dof::Y))) = f * std::sin(th);
    out.push_back({ k + 1, v });
  }
  return out;
}

double FaultResponse::readingAt(std::size_t probe, double t) const
{
  const double omega = radPerSFromRpm(speedRpm);
  double r = staticM.size() ? staticM(static_cast<Eigen::Index>(probe)) : 0.0;
  for (std::size_t k = 0; k < orders.size(); ++k)
    r += (phasors[k](static_cast<Eigen::Index>(probe)) * std::polar(1.0, orders[k] * omega * t))
           .real();
  return r;
}

double FaultResponse::amplitudeM(std::size_t probe, int order) const
{
  for (std::size_t k = 0; k < orders.size(); ++k)
    if (orders[k] == order)
      return std::abs(phasors[k](static_cast<Eigen::Index>(probe)));
  return 0.0;
}

FaultResponse faultResponse(const model::Rotor& healthy,
                            const std::vector<std::shared_ptr<FaultModel>>& faults,
                            double speedRpm,
                            bool includeModelUnbalance)
{
  if (!(speedRpm >= 0.0) || !std::isfinite(speedRpm))
    throw std::invalid_argument("fault response: speed must be finite and >= 0");
  model::Rotor rotor = healthy;
  for (const auto& f : faults)
    f->modify(rotor);
  if (!includeModelUnbalance)
    rotor.unbalances.clear();
  RotorAssembler assembler(rotor);
  const double omega = radPerSFromRpm(speedRpm);
  const auto n = static_cast<Eigen::Index>(assembler.layout().size());
  std::map<int, Eigen::VectorXcd> byOrder;
  auto add = [&](int order, const Eigen::VectorXcd& v)
  {
    auto it = byOrder.find(order);
    if (it == byOrder.end())
      byOrder.emplace(order, v);
    else
      it->second += v;
  };
  for (const auto& f : faults)
    for (const FaultForcing& ff : f->forcing(assembler, omega))
      add(ff.order, ff.load);
  if (includeModelUnbalance && !rotor.unbalances.empty())
    for (const auto& ff : UnbalanceFault(rotor.unbalances).forcing(assembler, omega))
      add(ff.order, ff.load);
  FaultResponse out;
  out.speedRpm = speedRpm;
  for (const auto& p : rotor.probes)
    out.probes.push_back(p.name);
  const Eigen::MatrixXcd rows = allProbeRows(assembler).cast<std::complex<double>>();
  out.staticM = Eigen::VectorXd::Zero(rows.rows());
  const SystemMatrices m = assembler.at(speedRpm);
  for (const auto& [order, load] : byOrder)
  {
    if (load.size() != n)
      throw std::logic_error("fault load of the wrong size");
    const Eigen::VectorXcd q = solveHarmonic(m, load, omega, order);
    if (order == 0)
      out.staticM = (rows * q).real();
    else
    {
      out.orders.push_back(order);
      out.phasors.push_back(rows * q);
    }
  }
  return out;
}

} // namespace rotortwin::sim::faults
