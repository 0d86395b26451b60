/// Breathing crack in the time domain (sim/faults/BreathingCrack.h) on the damped Jeffcott
/// shaft of DampedJeffcott.h with gravity: the section loss against the closed form of a half
/// circle, depth 0 giving exactly the healthy linear Newmark response, the static deflection,
/// and the classic signature (Gasch 1993; Mayes and Davies 1984): 1x, 2x and 3x, with the 2x
/// peaking where 2 Omega meets the first critical speed (Omega = wc / 2).
#include "DampedJeffcott.h"
#include "TestSupport.h"

#include "sim/HarmonicLoad.h"
#include "sim/NewmarkIntegrator.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"
#include "sim/TimeResponse.h"
#include "sim/faults/BreathingCrack.h"
#include "sim/faults/TimeSeriesForce.h"

#include <cmath>
#include <complex>

using namespace rotortwin;
using namespace rotortwin::sim;
using namespace rotortwin::sim::faults;

namespace
{
// kPi: rotortwin::kPi (core/Conventions.h, through sim/ProbeReceptance.h).

/// nx amplitude of a signal over its last `revs` whole revolutions (DFT at n Omega).
double orderAmplitude(const CrackRun& run, int probe, double speedRpm, int order, int revs)
{
  const double omega = speedRpm * kPi / 30.0;
  const auto count =
    static_cast<Eigen::Index>(std::llround(revs * 2.0 * kPi / omega * run.sampleRateHz));
  const Eigen::Index n = run.timeS.size();
  std::complex<double> sum = 0.0;
  for (Eigen::Index k = n - count; k < n; ++k)
    sum += run.probeSignals(k, probe) * std::polar(1.0, -order * omega * run.timeS(k));
  return 2.0 * std::abs(sum) / static_cast<double>(count);
}

model::Rotor crackedJeffcott()
{
  model::Rotor r = test::DampedJeffcott::rotor();
  r.unbalances.push_back({ "u", 0.25, 1e-6, 0.0 }); // 1 g mm: 1x, weight dominates by 1e3
  return r;
}

double firstCriticalRpm()
{
  return std::sqrt(1.0 /
                   (test::DampedJeffcott::flexibilityMPerN() * test::DampedJeffcott::kDiskKg)) *
         30.0 / kPi;
}
} // namespace

class BreathingCrackTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void sectionLossOfAHalfCircle()
  {
    // a / D = 0.5 leaves a half disk: about the axis along the crack front through its
    // centroid I = (pi/8 - 8/(9 pi)) R^4, along the symmetry axis I = pi/8 R^4 (Roark, table
    // A.1). Losses 1 - I / (pi/4 R^4). Tolerance 1e-9 (Simpson on smooth integrands).
    const CrackSectionLoss half = crackSectionLoss(0.5);
    QVERIFY(std::abs(half.bendingXi - (1.0 - (kPi / 8.0 - 8.0 / (9.0 * kPi)) / (kPi / 4.0))) <
            1e-9);
    QVERIFY(std::abs(half.bendingEta - 0.5) < 1e-9);
    const CrackSectionLoss none = crackSectionLoss(0.0);
    QCOMPARE(none.bendingXi, 0.0);
    QCOMPARE(none.bendingEta, 0.0);
    // Monotonic in depth, and a shallow crack loses more across the front than along it.
    const CrackSectionLoss shallow = crackSectionLoss(0.2), deep = crackSectionLoss(0.4);
    QVERIFY(shallow.bendingXi > shallow.bendingEta && shallow.bendingEta > 0.0);
    QVERIFY(deep.bendingXi > shallow.bendingXi && deep.bendingEta > shallow.bendingEta);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, crackSectionLoss(1.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, crackSectionLoss(-0.1));
  }

  void depthZeroIsExactlyTheHealthyResponse()
  {
    // Depth 0: the same numbers as sim::NewmarkIntegrator on the linear system started on the
    // same steady state (static gravity plus unbalance orbit), bit for bit. And that response
    // stays on the closed-form steady state: mean at probe Y = -m g times the flexibility
    // (1e-3), and no transient (the 1x amplitude at X equals |Q| within 1e-3).
    const model::Rotor rotor = crackedJeffcott();
    BreathingCrackParameters crack;
    crack.positionM = 0.25;
    crack.depthRatio = 0.0;
    CrackRunOptions o;
    o.speedRpm = 900.0;
    o.durationS = 0.5;
    o.sampleRateHz = 2000.0;
    o.substeps = 2;
    o.gravityMPerS2 = 9.81;
    const CrackRun run = simulateBreathingCrack(rotor, crack, o);
    QCOMPARE(run.openFraction.cwiseAbs().maxCoeff(), 0.0);

    const RotorAssembler a(rotor);
    const SystemMatrices m = a.at(900.0);
    const double omega = 900.0 * kPi / 30.0;
    const Eigen::Index n = m.M.rows();
    const auto forcing =
      assembleForcing(unbalanceLoads(rotor), n, [&](double z, Dof d) { return a.dofAt(z, d); });
    const Eigen::VectorXcd F = forcing.front().at(omega);
    Eigen::MatrixXd B(n, 3);
    B.col(0) = F.real();
    B.col(1) = F.imag();
    B.col(2) = gravityLoad(a, 9.81);
    const Eigen::VectorXcd Q = solveHarmonic(m, F, omega, 1);
    const Eigen::VectorXd q0 = Eigen::PartialPivLU<Eigen::MatrixXd>(m.K).solve(B.col(2)) + Q.real();
    const Eigen::VectorXd v0 = (std::complex<double>(0.0, omega) * Q).real();
    const NewmarkIntegrator newmark(
      m.M, m.C + omega * m.G, m.K, B, allProbeRows(a), 1.0 / (o.sampleRateHz * o.substeps));
    const TimeSignals healthy = newmark.run(
      [omega](double t, Eigen::VectorXd& u)
      {
        u(0) = std::cos(omega * t);
        u(1) = -std::sin(omega * t);
        u(2) = 1.0;
      },
      static_cast<Eigen::Index>(o.durationS * o.sampleRateHz) * o.substeps,
      o.substeps,
      q0,
      v0);
    QCOMPARE(run.probeSignals.rows(), healthy.values.rows());
    QVERIFY(run.probeSignals == healthy.values);

    const double staticY =
      -9.81 * test::DampedJeffcott::kDiskKg * test::DampedJeffcott::flexibilityMPerN();
    RT_COMPARE_REL(run.staticHealthyM(1), staticY, 1e-3);
    RT_COMPARE_REL(run.probeSignals.col(1).mean(), staticY, 1e-3);
    RT_COMPARE_REL(orderAmplitude(run, 0, 900.0, 1, 5), std::abs(Q(a.dofAt(0.25, Dof::X))), 1e-3);
  }

  void hingeCrackGives1x2x3xWith2xPeakAtHalfCritical()
  {
    // a / D = 0.3 at mid-span (Gasch hinge). Speeds 0.35, 0.5 and 0.65 of the first critical
    // wc (closed form, about 1680 rpm). Required, at probe Y after 3 s (transient decayed):
    //  - 2x and 3x present: above 1 % of the static deflection's crack-induced change;
    //  - the 2x at wc/2 at least 3 times the 2x at 0.35 wc and at 0.65 wc (subharmonic
    //    resonance; a damping ratio of a few per cent gives a peak factor of ~10 over these);
    //  - the crack breathes: open about half of each revolution (0.3 .. 0.7 of the samples);
    //  - the mean (static) deflection lies between the healthy K^-1 f_g and 1.5 times it, and
    //    is larger than healthy (the open crack softens the shaft).
    const model::Rotor rotor = crackedJeffcott();
    const double wc = firstCriticalRpm();
    QVERIFY(wc > 1500.0 && wc < 1900.0);
    BreathingCrackParameters crack;
    crack.positionM = 0.25;
    crack.depthRatio = 0.3;
    CrackRunOptions o;
    o.durationS = 3.0;
    o.sampleRateHz = 2000.0;
    o.substeps = 2;
    double twoX[3] = {}, oneX = 0.0, threeX = 0.0, open = 0.0, meanY = 0.0, healthy = 0.0;
    const double fractions[3] = { 0.35, 0.5, 0.65 };
    for (int i = 0; i < 3; ++i)
    {
      o.speedRpm = fractions[i] * wc;
      const CrackRun run = simulateBreathingCrack(rotor, crack, o);
      const int revs = static_cast<int>(std::floor(o.speedRpm / 60.0)); // about 1 s
      twoX[i] = orderAmplitude(run, 1, o.speedRpm, 2, revs);
      if (i == 1)
      {
        oneX = orderAmplitude(run, 1, o.speedRpm, 1, revs);
        threeX = orderAmplitude(run, 1, o.speedRpm, 3, revs);
        const Eigen::Index tail = static_cast<Eigen::Index>(o.sampleRateHz);
        open = run.openFraction.tail(tail).mean();
        meanY = run.probeSignals.col(1).tail(tail).mean();
        healthy = run.staticHealthyM(1);
      }
    }
    qInfo("2x at 0.35/0.5/0.65 wc: %.3g %.3g %.3g um; 1x %.3g um, 3x %.3g um; open %.2f; "
          "mean %.4g um, healthy %.4g um",
          twoX[0] * 1e6,
          twoX[1] * 1e6,
          twoX[2] * 1e6,
          oneX * 1e6,
          threeX * 1e6,
          open,
          meanY * 1e6,
          healthy * 1e6);
    const double change = std::abs(meanY - healthy);
    QVERIFY(change > 0.0);
    QVERIFY(meanY < healthy && meanY > 1.5 * healthy); // both negative: sags more
    QVERIFY(oneX > 0.01 * change);
    QVERIFY(twoX[1] > 0.01 * change);
    QVERIFY(threeX > 0.01 * change);
    QVERIFY(twoX[1] > 3.0 * twoX[0]);
    QVERIFY(twoX[1] > 3.0 * twoX[2]);
    QVERIFY(open > 0.3 && open < 0.7);
  }

  void cosFunctionModelAgreesWithTheHinge()
  {
    // Mayes-Davies on a weight-dominated shaft: the cos function is the smooth version of the
    // hinge, opening fully when the crack faces down (psi = -90 deg here). Required at wc/2:
    // the same static change within 30 % and a 2x within a factor of 2 of the hinge's (the
    // two models differ in the harmonic content of f, not in its mean of 1/2).
    const model::Rotor rotor = crackedJeffcott();
    BreathingCrackParameters crack;
    crack.positionM = 0.25;
    crack.depthRatio = 0.3;
    CrackRunOptions o;
    o.durationS = 3.0;
    o.sampleRateHz = 2000.0;
    o.speedRpm = 0.5 * firstCriticalRpm();
    const int revs = static_cast<int>(std::floor(o.speedRpm / 60.0));
    const CrackRun hinge = simulateBreathingCrack(rotor, crack, o);
    crack.breathing = CrackBreathing::CosFunction;
    const CrackRun cosine = simulateBreathingCrack(rotor, crack, o);
    const Eigen::Index tail = static_cast<Eigen::Index>(o.sampleRateHz);
    const double dHinge = hinge.probeSignals.col(1).tail(tail).mean() - hinge.staticHealthyM(1);
    const double dCos = cosine.probeSignals.col(1).tail(tail).mean() - cosine.staticHealthyM(1);
    QVERIFY2(std::abs(dCos / dHinge - 1.0) < 0.3,
             qPrintable(QString("static change hinge %1, cos %2").arg(dHinge).arg(dCos)));
    const double r = orderAmplitude(cosine, 1, o.speedRpm, 2, revs) /
                     orderAmplitude(hinge, 1, o.speedRpm, 2, revs);
    QVERIFY2(r > 0.5 && r < 2.0, qPrintable(QString("2x cos / hinge %1").arg(r)));
    // Without gravity the cos model has no direction to open in: refused.
    o.gravity = false;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, simulateBreathingCrack(rotor, crack, o));
  }
};

QTEST_GUILESS_MAIN(BreathingCrackTest)
#include "BreathingCrackTest.moc"
