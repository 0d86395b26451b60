/// Time response: exact state space, Newmark, reduced basis, against closed forms.
#include "MassChain.h"
#include "ResponseTestSystems.h"
#include "TestSupport.h"

#include "sim/HarmonicResponse.h"
#include "sim/NewmarkIntegrator.h"
#include "sim/ResponseBasis.h"
#include "sim/StateSpaceIntegrator.h"
#include "sim/TimeResponse.h"

#include <cmath>
#include <numbers>

using namespace rotortwin;

namespace
{
constexpr double kPi = std::numbers::pi;

Eigen::MatrixXd scalar(double v)
{
  return Eigen::MatrixXd::Constant(1, 1, v);
}

/// Free decay of m x'' + c x' + k x = 0 from x0, v0 = 0 (Rao, Mechanical Vibrations, eq. 2.72):
/// x = x0 e^{-zeta wn t} (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t).
double freeDecay(double t, double wn, double zeta)
{
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return std::exp(-zeta * wn * t) *
         (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
}

/// Response from rest to (F0/m) cos(wf t): steady part X cos(wf t - phi) with
/// X = F0/k / sqrt((1 - r^2)^2 + (2 zeta r)^2), phi = atan2(2 zeta r, 1 - r^2), plus the
/// homogeneous solution that makes x(0) = x'(0) = 0 (Rao eq. 3.35 with zero initial state).
double forcedFromRest(double t, double wn, double zeta, double wf, double f0OverK)
{
  const double r = wf / wn;
  const double X = f0OverK / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2));
  const double phi = std::atan2(2 * zeta * r, 1 - r * r);
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const double a = -X * std::cos(phi);
  const double b = (-X * wf * std::sin(phi) + zeta * wn * a) / wd;
  return X * std::cos(wf * t - phi) +
         std::exp(-zeta * wn * t) * (a * std::cos(wd * t) + b * std::sin(wd * t));
}
} // namespace

class TimeResponseTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// 1-DOF free decay, fn = 10 Hz, zeta = 0.02, 1 s at h = 1e-4 s, against the closed form.
  /// State space is exact up to rounding (tolerance 1e-9 of x0, dense and diagonal paths);
  /// Newmark's period error (w h)^2/12 per radian accumulates to about 2e-4 rad after 10
  /// periods (tolerance 1e-3 of x0), and it must exceed the state-space error.
  void freeDecayAgainstClosedForm()
  {
    const double m = 2.0, wn = 2 * kPi * 10.0, zeta = 0.02, h = 1e-4;
    const double k = m * wn * wn, c = 2 * zeta * m * wn;
    const Eigen::MatrixXd B = Eigen::MatrixXd::Zero(1, 0);
    const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(1, 1.0);
    const int steps = 10000;
    for (bool diagonal : { true, false })
    {
      sim::StateSpaceIntegrator ss(scalar(m),
                                   scalar(c),
                                   scalar(k),
                                   B,
                                   scalar(1.0),
                                   h,
                                   sim::StateSpaceIntegrator::Hold::First,
                                   diagonal);
      QCOMPARE(ss.diagonal(), diagonal);
      const auto r = ss.run({}, steps, 1, q0);
      double err = 0;
      for (Eigen::Index i = 0; i < r.timeS.size(); ++i)
        err = std::max(err, std::abs(r.values(i, 0) - freeDecay(r.timeS[i], wn, zeta)));
      QVERIFY2(err < 1e-9, qPrintable(QString("state-space error %1").arg(err)));
    }
    sim::NewmarkIntegrator nm(scalar(m), scalar(c), scalar(k), B, scalar(1.0), h);
    const auto r = nm.run({}, steps, 1, q0);
    double err = 0;
    for (Eigen::Index i = 0; i < r.timeS.size(); ++i)
      err = std::max(err, std::abs(r.values(i, 0) - freeDecay(r.timeS[i], wn, zeta)));
    QVERIFY2(err < 1e-3 && err > 1e-7, qPrintable(QString("Newmark error %1").arg(err)));
  }

  /// 1-DOF forced from rest by F0 cos(wf t), wf = 0.8 wn, against the closed form above.
  /// First-order hold errs only by the linear interpolation of the force, ~(wf h)^2/8 =
  /// 3e-6 of the load (tolerance 2e-5 of the steady amplitude); zero-order hold lags half a
  /// step (tolerance 1e-2); Newmark 1e-3.
  void forcedResponseAgainstClosedForm()
  {
    const double m = 1.0, wn = 2 * kPi * 8.0, zeta = 0.05, h = 1e-4, f0 = 3.0;
    const double k = m * wn * wn, c = 2 * zeta * m * wn, wf = 0.8 * wn;
    const Eigen::MatrixXd B = scalar(f0);
    const sim::InputFunction u = [&](double t, Eigen::VectorXd& v) { v[0] = std::cos(wf * t); };
    const double r = 0.8;
    const double X = f0 / k / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2));
    auto maxErr = [&](const sim::TimeSignals& s)
    {
      double e = 0;
      for (Eigen::Index i = 0; i < s.timeS.size(); ++i)
        e =
          std::max(e, std::abs(s.values(i, 0) - forcedFromRest(s.timeS[i], wn, zeta, wf, f0 / k)));
      return e / X;
    };
    const int steps = 20000;
    const double foh = maxErr(
      sim::StateSpaceIntegrator(scalar(m), scalar(c), scalar(k), B, scalar(1.0), h).run(u, steps));
    const double zoh = maxErr(
      sim::StateSpaceIntegrator(
        scalar(m), scalar(c), scalar(k), B, scalar(1.0), h, sim::StateSpaceIntegrator::Hold::Zero)
        .run(u, steps));
    const double newmark = maxErr(
      sim::NewmarkIntegrator(scalar(m), scalar(c), scalar(k), B, scalar(1.0), h).run(u, steps));
    QVERIFY2(foh < 2e-5, qPrintable(QString("FOH error %1").arg(foh)));
    QVERIFY2(zoh < 1e-2 && zoh > foh, qPrintable(QString("ZOH error %1").arg(zoh)));
    QVERIFY2(newmark < 1e-3, qPrintable(QString("Newmark error %1").arg(newmark)));
  }

  /// An undamped anisotropic rotor point mass with gyroscopic coupling, M q'' + Omega G q' +
  /// K q = 0: the energy 1/2 v^T M v + 1/2 q^T K q is constant (G is skew and does no work).
  /// The exact discretisation and Newmark (the trapezoidal rule preserves quadratic invariants
  /// of linear systems) both keep it to 1e-9 relative over 10^5 steps (rounding only).
  void undampedEnergyIsConserved()
  {
    Eigen::MatrixXd M(2, 2), K(2, 2), G(2, 2);
    M << 1.5, 0, 0, 1.5;
    K << 4e4, 0, 0, 9e4;
    G << 0, 0.4, -0.4, 0;
    const double omega = 300.0;
    const Eigen::MatrixXd D = omega * G;
    const Eigen::MatrixXd out = Eigen::MatrixXd::Identity(4, 4); // reads [q; v]
    Eigen::VectorXd q0(2), v0(2);
    q0 << 1e-3, -2e-4;
    v0 << 0.05, 0.1;
    auto energy = [&](const Eigen::RowVectorXd& s)
    {
      const Eigen::Vector2d q = s.head(2).transpose(), v = s.tail(2).transpose();
      return 0.5 * v.dot(M * v) + 0.5 * q.dot(K * q);
    };
    const Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2, 0);
    const sim::TimeSignals a =
      sim::StateSpaceIntegrator(M, D, K, B, out, 2e-4).run({}, 100000, 100, q0, v0);
    const sim::TimeSignals b =
      sim::NewmarkIntegrator(M, D, K, B, out, 2e-4).run({}, 100000, 100, q0, v0);
    const double e0 = energy(a.values.row(0));
    for (const auto* s : { &a, &b })
      for (Eigen::Index i = 0; i < s->timeS.size(); ++i)
        RT_COMPARE_REL(energy(s->values.row(i)), e0, 1e-9);
  }

  /// Constant-speed unbalance run of the damped point mass (fn = 5 Hz, zeta = 0.05, spin
  /// 1.3 wn) from rest: after 20 s the transient has decayed by e^{-31}, and the last 0.5 s
  /// equals the steady harmonic solution A cos(Omega t - phi) of HarmonicResponseSolver
  /// within 1e-5 of A (state space, FOH at 10 kHz) and 1e-3 (Newmark).
  void constantSpeedRunReachesHarmonicSolution()
  {
    const double m = 1.0, wn = 2 * kPi * 5.0, zeta = 0.05, omega = 1.3 * wn;
    const auto system = test::pointMass(m, m * wn * wn, zeta);
    model::Unbalance ub{ "u", 0.0, 2e-4, 75.0 };
    const auto forcing =
      sim::assembleForcing({ sim::HarmonicLoad::fromUnbalance(ub) }, 2, &test::pointMassDof);
    const sim::HarmonicResponseSolver harmonic(system, forcing, test::pointMassProbes());
    const Eigen::VectorXcd R = harmonic.outputsAt(omega, 1);
    const sim::TimeResponse response(system, omega, test::pointMassProbes());
    for (auto method : { sim::TimeIntegration::StateSpace, sim::TimeIntegration::Newmark })
    {
      sim::TimeResponseOptions opt;
      opt.method = method;
      const auto s = response.run(sim::harmonicTimeForcing(forcing, omega), 20.0, 10000.0, opt);
      QCOMPARE(s.timeS.size(), Eigen::Index(200001));
      double err = 0;
      for (Eigen::Index i = s.timeS.size() - 5000; i < s.timeS.size(); ++i)
        for (int j = 0; j < 2; ++j)
        {
          const double expected = std::abs(R[j]) * std::cos(omega * s.timeS[i] + std::arg(R[j]));
          err = std::max(err, std::abs(s.values(i, j) - expected) / std::abs(R[j]));
        }
      const double tol = method == sim::TimeIntegration::StateSpace ? 1e-5 : 1e-3;
      QVERIFY2(err < tol, qPrintable(QString("steady-state error %1").arg(err)));
    }
  }

  /// Reduced (6 modes + static corrections) against the full 40-DOF chain for a 1x forward
  /// load at 0.6 w1 from rest, 2 s at 5 kHz: RMS difference under 5e-3 of the full signals'
  /// RMS (regression bound, measured 1.8e-3: the load switched on at t = 0 also rings the
  /// truncated modes, which the harmonic test's steady state does not),
  /// and the complete basis reproduces the full model to 1e-8.
  void reducedBasisTimeResponse()
  {
    const int masses = 20, n = 2 * masses;
    const sim::SystemMatrices s = test::massChain(masses);
    const sim::ResponseSystem full(s);
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
    f[2 * 7] = 1.0;
    f[2 * 7 + 1] = std::complex<double>(0, -1.0);
    std::vector<sim::HarmonicForcing> forcing{ { 1, f, Eigen::VectorXcd::Zero(n) } };
    Eigen::MatrixXd probes = Eigen::MatrixXd::Zero(2, n);
    probes(0, 2 * 3) = 1;
    probes(1, 2 * 12 + 1) = 1;
    sim::ResponseBasisOptions bo;
    bo.modeCount = 6;
    bo.correctionLoads = { f.real(), f.imag() };
    const auto basis = sim::ResponseBasis::compute(full, bo);
    const double omega = 0.6 * basis.modalFrequenciesRadPerS()[0];
    const auto tf = sim::harmonicTimeForcing(forcing, omega);
    const auto a = sim::TimeResponse(full, omega, probes).run(tf, 2.0, 5000.0);
    const auto b = sim::TimeResponse(full, omega, probes, basis.vectors()).run(tf, 2.0, 5000.0);
    sim::ResponseBasisOptions all;
    all.modeCount = n;
    const auto c =
      sim::TimeResponse(full, omega, probes, sim::ResponseBasis::compute(full, all).vectors())
        .run(tf, 2.0, 5000.0);
    const double rms = std::sqrt(a.values.squaredNorm() / a.values.size());
    const double diff = std::sqrt((a.values - b.values).squaredNorm() / a.values.size());
    const double diffAll = std::sqrt((a.values - c.values).squaredNorm() / a.values.size());
    QVERIFY2(diff < 5e-3 * rms,
             qPrintable(QString("reduced RMS diff %1 of %2").arg(diff).arg(rms)));
    QVERIFY2(diffAll < 1e-8 * rms, qPrintable(QString("complete basis diff %1").arg(diffAll)));
  }

  /// Bad settings are refused with a message, never a crash.
  void badSettingsAreRefused()
  {
    const auto system = test::pointMass(1.0, 100.0, 0.1);
    const sim::TimeResponse r(system, 0.0, test::pointMassProbes());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, r.run({}, -1.0, 100.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, r.run({}, 1.0, 0.0));
    QVERIFY_THROWS_EXCEPTION(
      std::invalid_argument,
      sim::StateSpaceIntegrator(scalar(1), scalar(0), scalar(1), scalar(1), scalar(1), -1e-3));
  }
};

QTEST_GUILESS_MAIN(TimeResponseTest)
#include "TimeResponseTest.moc"
