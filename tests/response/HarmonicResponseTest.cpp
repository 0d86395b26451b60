/// Steady-state harmonic response on hand-built systems with closed-form answers.
#include "MassChain.h"
#include "ResponseTestSystems.h"
#include "TestSupport.h"

#include "sim/HarmonicResponse.h"
#include "sim/ResponseBasis.h"
#include "sim/SpeedGrid.h"

#include <cmath>
#include <numbers>
#include <random>

using namespace rotortwin;
using rotortwin::test::pointMass;

namespace
{
constexpr double kPi = std::numbers::pi;

/// Closed form for a rotating unbalance m e on mass M (Den Hartog; Rao, Mechanical Vibrations,
/// 6th ed., eq. 3.83, 3.84): X = (m e / M) r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2), the
/// displacement lagging the force by atan2(2 zeta r, 1 - r^2). The thesis printed a minus sign
/// under the root (thesis-digest.md, "Known mistakes"); it is a plus.
double unbalanceAmplitude(double meOverM, double r, double zeta)
{
  return meOverM * r * r / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2));
}
double lagDeg(double r, double zeta)
{
  return std::atan2(2 * zeta * r, 1 - r * r) * 180.0 / kPi;
}
double wrap360(double deg)
{
  deg = std::fmod(deg, 360.0);
  return deg < 0 ? deg + 360.0 : deg;
}
double angleDiffDeg(double a, double b)
{
  double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
  return std::abs(d);
}
} // namespace

class HarmonicResponseTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// Damped 1-DOF unbalance response: amplitude and phase against the closed form above at
  /// r = 0.3 ... 3 (the point mass is isotropic, so x is exactly the 1-DOF problem).
  /// Tolerance 1e-10 relative (a 2x2 linear solve; only rounding differs).
  void unbalanceOneDofClosedForm()
  {
    const double m = 2.5, k = 4.0e5, zeta = 0.05, me = 3.0e-5, phaseDeg = 30.0;
    const double wn = std::sqrt(k / m);
    const auto system = pointMass(m, k, zeta);
    model::Unbalance u{ "u", 0.0, me, phaseDeg };
    auto forcing =
      sim::assembleForcing({ sim::HarmonicLoad::fromUnbalance(u) }, 2, &test::pointMassDof);
    sim::HarmonicResponseSolver solver(system, forcing, test::pointMassProbes());
    for (double r : { 0.3, 0.8, 1.0, 1.2, 3.0 })
    {
      const Eigen::VectorXcd y = solver.outputsAt(r * wn, 1);
      RT_COMPARE_REL(sim::amplitudeOf(y[0]), unbalanceAmplitude(me / m, r, zeta), 1e-10);
      RT_COMPARE_REL(sim::amplitudeOf(y[1]), unbalanceAmplitude(me / m, r, zeta), 1e-10);
      // x lags the force by the closed-form angle, the force leads by the unbalance angle;
      // y (a probe 90 degrees ahead in the spin direction) lags x by a further 90 degrees.
      const double expectedX = wrap360(lagDeg(r, zeta) - phaseDeg);
      QVERIFY2(
        angleDiffDeg(sim::phaseLagDegOf(y[0]), expectedX) < 1e-8,
        qPrintable(QString("phase x %1 expected %2").arg(sim::phaseLagDegOf(y[0])).arg(expectedX)));
      QVERIFY(angleDiffDeg(sim::phaseLagDegOf(y[1]), wrap360(expectedX + 90.0)) < 1e-8);
    }
    // At resonance the phase lag is exactly 90 degrees (plus the unbalance angle offset).
    QVERIFY(angleDiffDeg(sim::phaseLagDegOf(solver.outputsAt(wn, 1)[0]), 60.0) < 1e-8);
  }

  /// A 2x force fixed along x, F0 cos(2 Omega t): x = F0/k / sqrt((1 - (2r)^2)^2 + (4 zeta r)^2)
  /// lagging by atan2(4 zeta r, 1 - 4 r^2) (1-DOF receptance at frequency 2 Omega, Rao eq. 3.30);
  /// y stays at rest. Tolerance 1e-10 relative.
  void twoTimesFixedForce()
  {
    const double m = 1.0, k = 1.0e4, zeta = 0.02, f0 = 5.0;
    const double wn = std::sqrt(k / m);
    sim::HarmonicLoad load;
    load.name = "2x";
    load.pattern = sim::LoadPattern::FixedX;
    load.order = 2;
    load.amplitude = f0;
    auto forcing = sim::assembleForcing({ load }, 2, &test::pointMassDof);
    QCOMPARE(forcing.size(), std::size_t(1));
    QCOMPARE(forcing[0].order, 2);
    sim::HarmonicResponseSolver solver(pointMass(m, k, zeta), forcing, test::pointMassProbes());
    for (double r : { 0.2, 0.5, 0.7 })
    {
      const Eigen::VectorXcd y = solver.outputsAt(r * wn, 2);
      const double rr = 2 * r;
      RT_COMPARE_REL(sim::amplitudeOf(y[0]),
                     f0 / k / std::sqrt(std::pow(1 - rr * rr, 2) + std::pow(2 * zeta * rr, 2)),
                     1e-10);
      QVERIFY(angleDiffDeg(sim::phaseLagDegOf(y[0]), wrap360(lagDeg(rr, zeta))) < 1e-8);
      QVERIFY(std::abs(y[1]) < 1e-18);
      // Nothing at 1x: no load of that order.
      QCOMPARE(solver.outputsAt(r * wn, 1).norm(), 0.0);
    }
  }

  /// A backward rotating force excites the isotropic point mass into backward circular whirl:
  /// y leads x by 90 degrees (phase lag of y = lag of x - 90). Exact to 1e-8 degrees.
  void backwardLoadWhirlsBackward()
  {
    sim::HarmonicLoad load;
    load.pattern = sim::LoadPattern::Backward;
    load.amplitude = 1.0;
    auto forcing = sim::assembleForcing({ load }, 2, &test::pointMassDof);
    sim::HarmonicResponseSolver solver(
      pointMass(1.0, 100.0, 0.1), forcing, test::pointMassProbes());
    const Eigen::VectorXcd y = solver.outputsAt(5.0, 1);
    QVERIFY(angleDiffDeg(sim::phaseLagDegOf(y[1]), wrap360(sim::phaseLagDegOf(y[0]) - 90.0)) <
            1e-8);
  }

  /// Adaptive grid: zeta = 0.001, w_n = 104.7 rad/s between the points of a 21-point grid over
  /// 0..200 rad/s. The uniform grid sees under 5 % of the peak; refinement (with and without
  /// the modal hints) finds the peak amplitude (m e / M) / (2 zeta sqrt(1 - zeta^2)) at
  /// Omega = w_n / sqrt(1 - 2 zeta^2) (maximum of the closed form above) within 1e-6 relative.
  void adaptiveGridCatchesSharpPeak()
  {
    const double m = 1.0, wn = 104.7, zeta = 0.001, me = 1e-4;
    const auto system = pointMass(m, wn * wn * m, zeta);
    model::Unbalance u{ "u", 0.0, me, 0.0 };
    sim::HarmonicResponseSolver solver(
      system,
      sim::assembleForcing({ sim::HarmonicLoad::fromUnbalance(u) }, 2, &test::pointMassDof),
      test::pointMassProbes());
    const sim::OutputEvaluator eval = [&](double w) { return solver.outputsAt(w, 1); };
    std::vector<double> grid;
    for (int i = 0; i <= 20; ++i)
      grid.push_back(10.0 * i);
    const double peak = me / m / (2 * zeta * std::sqrt(1 - zeta * zeta));
    const double peakSpeed = wn / std::sqrt(1 - 2 * zeta * zeta);

    sim::SpeedGridOptions off;
    off.refine = false;
    const auto uniform = sim::sampleSpeedGrid(grid, eval, off);
    double uniformMax = 0;
    for (const auto& s : uniform)
      uniformMax = std::max(uniformMax, std::abs(s.outputs[0]));
    QVERIFY2(uniformMax < 0.05 * peak, "the coarse grid should miss the peak");

    for (bool hints : { false, true })
    {
      sim::SpeedGridOptions on;
      if (hints)
        on.hints = sim::resonanceHints(system, 1, 0.0, 200.0);
      const auto refined = sim::sampleSpeedGrid(grid, eval, on);
      QVERIFY(refined.size() > grid.size());
      QVERIFY(refined.size() < 400);
      double refinedMax = 0;
      for (const auto& s : refined)
        refinedMax = std::max(refinedMax, std::abs(s.outputs[0]));
      QVERIFY2(refinedMax > 0.95 * peak,
               qPrintable(QString("refined max %1 of peak %2").arg(refinedMax).arg(peak)));
      const auto peaks = sim::findPeaks(refined, eval);
      QCOMPARE(peaks.size(), std::size_t(2)); // x and y probes, one peak each
      RT_COMPARE_REL(std::abs(peaks[0].phasor), peak, 1e-6);
      RT_COMPARE_REL(peaks[0].omegaRadPerS, peakSpeed, 1e-6);
    }
    // The hint itself lands on the damped crossing (w_d = w_n sqrt(1 - zeta^2)) within 1e-6.
    const auto h = sim::resonanceHints(system, 1, 0.0, 200.0);
    QCOMPARE(h.size(), std::size_t(1));
    RT_COMPARE_REL(h[0].omegaRadPerS, wn * std::sqrt(1 - zeta * zeta), 1e-6);
    RT_COMPARE_REL(h[0].dampingRatio, zeta, 1e-6);
  }

  /// Reduced basis on a 40-DOF chain (20 masses in x and y, bearings at the ends, damping,
  /// a skew gyroscope-like coupling and a cross-coupled bearing):
  ///  - with every mode the reduced solve equals the full one (1e-9 relative: same space);
  ///  - with static corrections the quasi-static response (0.01 w1) is exact to 1e-6, since the
  ///    Galerkin solution is exact when K^-1 f lies in the basis; without them the truncation
  ///    error is ~5 %;
  ///  - over 0..0.9 w1 the corrected 6-mode basis stays within 2e-3 (measured 7.6e-4; a
  ///    regression bound) and at least 10x better than the uncorrected one.
  void reducedBasisMatchesFull()
  {
    const int masses = 20, n = 2 * masses;
    const sim::SystemMatrices s =
      test::massChain(masses, { .gyroscopic = true, .crossCouplingNPerM = 2e4 });
    const sim::ResponseSystem full(s);
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
    f[2 * 7] = 1.0;
    f[2 * 7 + 1] = std::complex<double>(0, -1.0);
    std::vector<sim::HarmonicForcing> forcing{ { 1, f, Eigen::VectorXcd::Zero(n) } };
    Eigen::MatrixXd probes = Eigen::MatrixXd::Zero(3, n);
    probes(0, 2 * 3) = 1;
    probes(1, 2 * 10 + 1) = 1;
    probes(2, 2 * 16) = 1;
    sim::HarmonicResponseSolver exact(full, forcing, probes);

    sim::ResponseBasisOptions all;
    all.modeCount = n;
    sim::HarmonicResponseSolver complete(
      full, forcing, probes, sim::ResponseBasis::compute(full, all).vectors());
    sim::ResponseBasisOptions few;
    few.modeCount = 6;
    const auto plain = sim::ResponseBasis::compute(full, few);
    few.correctionLoads = { f.real(), f.imag() };
    const auto basis = sim::ResponseBasis::compute(full, few);
    QCOMPARE(basis.modeCount(), 6);
    QCOMPARE(basis.correctionCount(), 2);
    const Eigen::MatrixXd orth = basis.vectors().transpose() * s.M * basis.vectors();
    QVERIFY((orth - Eigen::MatrixXd::Identity(8, 8)).norm() < 1e-10);
    sim::HarmonicResponseSolver corrected(full, forcing, probes, basis.vectors());
    sim::HarmonicResponseSolver uncorrected(full, forcing, probes, plain.vectors());
    const double w1 = basis.modalFrequenciesRadPerS()[0];
    auto relErr = [&](const sim::HarmonicResponseSolver& r, double w)
    {
      const Eigen::VectorXcd a = exact.outputsAt(w, 1);
      return (r.outputsAt(w, 1) - a).norm() / a.norm();
    };
    double worstCorrected = 0, worstPlain = 0;
    for (int i = 1; i <= 60; ++i)
    {
      const double w = 0.9 * w1 * i / 60.0;
      QVERIFY(relErr(complete, w) <= 1e-9);
      worstCorrected = std::max(worstCorrected, relErr(corrected, w));
      worstPlain = std::max(worstPlain, relErr(uncorrected, w));
    }
    QVERIFY2(relErr(corrected, 0.01 * w1) < 1e-6,
             qPrintable(QString("static error %1").arg(relErr(corrected, 0.01 * w1))));
    QVERIFY2(worstCorrected < 2e-3, qPrintable(QString("band error %1").arg(worstCorrected)));
    QVERIFY(worstPlain > 10 * worstCorrected);
  }

  /// Bad loads are refused with the load's name and field.
  void badLoadsAreRefused()
  {
    sim::HarmonicLoad load;
    load.name = "bad";
    load.order = 0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             sim::assembleForcing({ load }, 2, &test::pointMassDof));
    load.order = 1;
    load.amplitude = std::nan("");
    try
    {
      sim::assembleForcing({ load }, 2, &test::pointMassDof);
      QFAIL("NaN amplitude accepted");
    }
    catch (const std::invalid_argument& e)
    {
      QVERIFY(QString(e.what()).contains("bad"));
      QVERIFY(QString(e.what()).contains("amplitude"));
    }
  }
};

QTEST_GUILESS_MAIN(HarmonicResponseTest)
#include "HarmonicResponseTest.moc"
