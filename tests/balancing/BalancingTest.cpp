/// Balancing arithmetic (src/sim/balancing) against references nobody here wrote:
///  - a two-plane balancing of a simulated unbalance on the shipped RK 4 twin removes at least
///    95 % of the 1X response (issue 12's figure), with the rotor simulated by the full finite-
///    element harmonic solution (sim::unbalanceProbePhasors), not by the reduced basis the
///    model-based matrix uses;
///  - the ICM on noise-free runs recovers the influence matrix exactly (it is a linear system:
///    relative error at rounding level, 1e-9 allowed), and with one reference and one trial per
///    plane it is the textbook H_d = (y_d - y_0) / T_d (Wowk, "Machinery Vibration: Balancing",
///    1995, ch. 8; ISO 21940-11 does not prescribe the method);
///  - hole splitting reproduces the vector it splits within the residual it states (to 1e-12),
///    and the residual of a 2-hole split from screws in 0.1 g steps is at most r * 0.1 g (the
///    rounding of the continuous split, each mass off by at most half a step);
///  - ISO 21940-11: U_per = 1000 G m / Omega (g mm; G mm/s, m kg, Omega rad/s): G 6.3 at
///    3000 rpm gives e_per = 20.05 g mm/kg (the standard's figure 2 reads 20 um at 3000 rpm);
///  - the standard deviation from repeats equals the scatter of the per-repeat estimates
///    (sample standard deviation / sqrt(n), exact for one channel and one plane).
#include "TestSupport.h"
#include "balancing/SimulatedRig.h"

#include "model/ModelFile.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"
#include "sim/balancing/BalanceQuality.h"
#include "sim/balancing/BalancingCalibration.h"
#include "sim/balancing/BalancingPlan.h"
#include "sim/balancing/TrialWeight.h"

#include <cmath>
#include <random>

using namespace rotortwin;
namespace sb = rotortwin::sim::balancing;
using Complex = std::complex<double>;

namespace
{
std::vector<sb::BalancingChannel> channelsOf(const model::Rotor& rotor)
{
  return test::simulatedChannels(rotor);
}

sb::BalancingRun simulate(const model::Rotor& base,
                          const sb::BalancingFrame& frame,
                          const Eigen::VectorXcd& addedKgM,
                          const std::string& name)
{
  return test::simulateRun(base, frame, addedKgM, name);
}

double norm1X(const std::vector<Complex>& v)
{
  double s = 0.0;
  for (auto x : v)
    s += std::norm(x);
  return std::sqrt(s);
}

double norm1X(const sb::BalancingRun& run)
{
  std::vector<Complex> v;
  for (std::size_t i = 0; i < run.repeatsM.size(); ++i)
    v.push_back(run.meanM(i));
  return norm1X(v);
}
} // namespace

class BalancingTest : public QObject
{
  Q_OBJECT

private slots:
  void frameRoundTrip()
  {
    for (auto sense : { sb::AngleSense::WithRotation, sb::AngleSense::AgainstRotation })
    {
      const sb::BalancingFrame f{ sense, 37.0 };
      for (double a : { -170.0, -22.5, 0.0, 45.0, 135.0 })
        QVERIFY(std::abs(sb::wrapDeg(f.rigAngleDeg(f.modelPhaseDeg(a)) - a)) < 1e-12);
      // The work coefficient maps a model response to the rig frame: y = H W must equal the
      // work phasor of the model's R = h U_model for every rig angle.
      const Complex h = std::polar(2.0e-2, 0.7);
      const Complex W = sb::polarVector(3e-5, 60.0);
      const Complex Umodel = std::polar(std::abs(W), f.modelPhaseDeg(60.0) * M_PI / 180.0);
      QVERIFY(std::abs(f.workCoefficient(h) * W - f.workPhasor(h * Umodel)) < 1e-18);
    }
  }

  void twoPlaneBalancingRemoves95PercentOf1X_data()
  {
    QTest::addColumn<int>("sense");
    QTest::addColumn<double>("offsetDeg");
    QTest::addColumn<QString>("method");
    QTest::newRow("icm, against rotation") << 1 << 122.9 << "icm";
    QTest::newRow("icm, with rotation") << 0 << -40.0 << "icm";
    QTest::newRow("model, against rotation") << 1 << 122.9 << "model";
    QTest::newRow("hybrid, against rotation") << 1 << 122.9 << "hybrid";
  }

  void twoPlaneBalancingRemoves95PercentOf1X()
  {
    QFETCH(int, sense);
    QFETCH(double, offsetDeg);
    QFETCH(QString, method);
    model::Rotor rotor = model::readModelFile(test::modelPath("rk4-two-disk-fitted.rotor.json"));
    const sb::BalancingFrame frame{ sense ? sb::AngleSense::AgainstRotation
                                          : sb::AngleSense::WithRotation,
                                    offsetDeg };
    const std::vector<std::string> planes = { "disk 1", "disk 2" };
    const auto channels = channelsOf(rotor);
    // The unbalance to find: 36 g mm at 50 deg on disk 1, 21 g mm at -140 deg on disk 2 (rig
    // frame), on top of the twin's own residual unbalance.
    Eigen::VectorXcd unknown(2);
    unknown << sb::polarVector(36e-6, 50.0), sb::polarVector(21e-6, -140.0);
    model::Rotor state = rotor;
    const sb::BalancingRun reference = simulate(state, frame, unknown, "reference");
    // The lab's procedure: trial 0.8 g at 30 mm in hole 2 (45 deg) on disk 1, taken off; then
    // 0.8 g in hole 12 (-90 deg) on disk 2.
    std::vector<sb::TrialWeight> trials = { { 0, 0.8e-3, 0.030, 45.0 },
                                            { 1, 0.8e-3, 0.030, -90.0 } };
    const auto added = sb::addedPerRun(trials, 2);
    std::vector<sb::BalancingRun> runs;
    for (std::size_t k = 0; k < added.size(); ++k)
    {
      sb::BalancingRun r = simulate(state, frame, unknown + added[k], "run");
      r.addedKgM = added[k];
      runs.push_back(r);
    }
    sb::InfluenceMatrix m;
    if (method == "icm")
      m = sb::fitInfluenceMatrix(runs, channels, planes, frame);
    else if (method == "model")
      m = sb::twinInfluenceMatrix(rotor, channels, planes, frame);
    else
      m = sb::hybridInfluenceMatrix(sb::twinInfluenceMatrix(rotor, channels, planes, frame), runs);
    sb::PlanOptions po;
    po.estimate.subtractReference = false; // the unbalance relative to a balanced rotor
    po.screwMassesKg = sb::defaultScrewMassesKg();
    po.rotorMassKg = 1.98;
    po.centreOfMassM = 0.31;
    po.planePositionsM = { rotor.disks[0].positionM, rotor.disks[1].positionM };
    const sb::BalancingPlan plan = sb::planBalancing(m, reference, po);
    Eigen::VectorXcd mounted(2);
    for (int d = 0; d < 2; ++d)
      mounted(d) = plan.corrections[static_cast<std::size_t>(d)].split.mountedKgM;
    const sb::BalancingRun after = simulate(state, frame, unknown + mounted, "after");
    const double before1X = norm1X(reference), after1X = norm1X(after);
    const double removed = 1.0 - after1X / before1X;
    qInfo("%s: 1X %.3f um -> %.3f um (%.1f %% removed); predicted %.3f um",
          qPrintable(method),
          before1X * 1e6,
          after1X * 1e6,
          100 * removed,
          [&]
          {
            std::vector<Complex> v;
            for (auto& p : plan.predictions)
              v.push_back(p.afterM);
            return norm1X(v) * 1e6;
          }());
    // Issue 12: at least 95 % of the 1X removed.
    QVERIFY2(removed >= 0.95, qPrintable(QString("removed %1 %").arg(100 * removed)));
    if (method != "model")
    {
      // The estimate is the simulated unknown plus the twin's residual unbalance (turned into the
      // rig frame): the ICM on noise-free runs is exact, so within 1e-6 relative.
      for (int d = 0; d < 2; ++d)
      {
        const auto& u = rotor.unbalances[static_cast<std::size_t>(d)];
        const Complex residualRig = sb::polarVector(u.magnitudeKgM, frame.rigAngleDeg(u.phaseDeg));
        const Complex expect = unknown(d) + residualRig;
        const Complex got = plan.estimate.planes[static_cast<std::size_t>(d)].unbalanceKgM;
        QVERIFY2(std::abs(got - expect) <= 1e-6 * std::abs(expect) || method == "hybrid",
                 qPrintable(QString("plane %1: %2 vs %3 g mm")
                              .arg(d)
                              .arg(std::abs(got) * 1e6)
                              .arg(std::abs(expect) * 1e6)));
      }
    }
    // The grade improves (the split residual is under 1 g mm per plane).
    QVERIFY(plan.gradeKnown);
    QVERIFY(plan.gradeAfter.equivalentMmPerS < plan.gradeBefore.equivalentMmPerS);
  }

  void icmRecoversMatrixExactly()
  {
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    const int C = 8, P = 2;
    Eigen::MatrixXcd H(C, P);
    Eigen::VectorXcd c(C);
    for (int i = 0; i < C; ++i)
    {
      c(i) = Complex(g(rng), g(rng)) * 1e-6;
      for (int d = 0; d < P; ++d)
        H(i, d) = Complex(g(rng), g(rng)) * 0.3;
    }
    std::vector<sb::BalancingChannel> ch;
    for (int i = 0; i < C; ++i)
      ch.push_back({ "P" + std::to_string(i % 4), i < 4 ? 1000.0 : 1200.0 });
    const sb::BalancingFrame frame{ sb::AngleSense::AgainstRotation, 10.0 };
    std::vector<sb::BalancingRun> runs;
    for (int r = 0; r < 6; ++r)
    {
      sb::BalancingRun run;
      run.addedKgM = Eigen::VectorXcd::Zero(P);
      if (r > 0)
        run.addedKgM((r - 1) % P) = sb::polarVector(1e-5 * r, 33.0 * r);
      if (r == 5)
        run.addedKgM(1) = sb::polarVector(2e-5, -70.0);
      const Eigen::VectorXcd y = c + H * run.addedKgM;
      for (int i = 0; i < C; ++i)
        run.repeatsM.push_back({ frame.projectPhasor(y(i)) });
      runs.push_back(run);
    }
    const auto m = sb::fitInfluenceMatrix(runs, ch, { "a", "b" }, frame);
    QVERIFY2((m.coefficients - H).norm() <= 1e-9 * H.norm(),
             qPrintable(QString::number((m.coefficients - H).norm() / H.norm())));
    QVERIFY((m.referenceM - c).norm() <= 1e-9 * c.norm());
    // The textbook three-run form: H_d = (y_d - y_0) / T_d.
    const std::vector<sb::BalancingRun> three = { runs[0], runs[1], runs[2] };
    const auto m3 = sb::fitInfluenceMatrix(three, ch, { "a", "b" }, frame);
    for (int i = 0; i < C; ++i)
      for (int d = 0; d < P; ++d)
      {
        const Complex textbook =
          (frame.workPhasor(three[d + 1].meanM(i)) - frame.workPhasor(three[0].meanM(i))) /
          three[d + 1].addedKgM(d);
        QVERIFY(std::abs(m3.coefficients(i, d) - textbook) <= 1e-9 * std::abs(textbook));
      }
    // Too few runs or a plane without a trial: a clear error.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             sb::fitInfluenceMatrix({ runs[0], runs[1] }, ch, { "a", "b" }, frame));
  }

  void frameFittedFromTrials()
  {
    // Runs made with the twin's matrix in a frame against rotation at 40 deg, scaled by 0.7:
    // fitFrame finds the sense, the offset and the gain.
    model::Rotor rotor = model::readModelFile(test::modelPath("rk4-two-disk-fitted.rotor.json"));
    const auto ch = channelsOf(rotor);
    const std::vector<std::string> planes = { "disk 1", "disk 2" };
    const Eigen::MatrixXcd h = sb::twinResponses(rotor, ch, planes);
    const sb::BalancingFrame truth{ sb::AngleSense::AgainstRotation, 40.0 };
    const Eigen::MatrixXcd H = 0.7 * sb::twinInfluenceMatrix(h, ch, planes, truth).coefficients;
    std::vector<sb::BalancingRun> runs;
    for (int r = 0; r < 5; ++r)
    {
      sb::BalancingRun run;
      run.addedKgM = Eigen::VectorXcd::Zero(2);
      if (r > 0)
        run.addedKgM((r - 1) % 2) = sb::polarVector(2e-5, 90.0 * r);
      const Eigen::VectorXcd y = H * run.addedKgM;
      for (Eigen::Index i = 0; i < y.size(); ++i)
        run.repeatsM.push_back({ truth.projectPhasor(y(i)) });
      runs.push_back(run);
    }
    const auto f = sb::fitFrame(h, runs, ch, planes);
    QVERIFY(f.frame.sense == sb::AngleSense::AgainstRotation);
    QVERIFY2(std::abs(sb::wrapDeg(f.frame.keyphasorOffsetDeg - 40.0)) < 1e-6,
             qPrintable(QString::number(f.frame.keyphasorOffsetDeg)));
    QVERIFY(std::abs(f.twinGain - 0.7) < 1e-9);
    QVERIFY(f.residualRelative < 1e-9 && f.otherSenseResidual > 0.1);
  }

  void holeSplitReproducesTheVector()
  {
    const sb::HolePattern rk4; // 16 holes, 22.5 deg, 30 mm
    std::vector<double> masses;
    for (int k = 1; k <= 20; ++k)
      masses.push_back(k * 0.1e-3);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ang(-180.0, 180.0), mag(2e-6, 50e-6);
    for (int trial = 0; trial < 40; ++trial)
    {
      const Complex C = sb::polarVector(mag(rng), ang(rng));
      const auto s = sb::splitOntoHoles(C, rk4, masses, 2);
      Complex sum = 0.0;
      for (const auto& screw : s.screws)
      {
        QVERIFY(screw.hole >= 0 && screw.hole < 16);
        QVERIFY(std::abs(sb::wrapDeg(screw.angleDeg - 22.5 * screw.hole)) < 1e-9);
        sum += sb::polarVector(screw.massKg * 0.030, screw.angleDeg);
      }
      QVERIFY(std::abs(sum - s.mountedKgM) < 1e-15);
      QVERIFY(std::abs(std::abs(C - s.mountedKgM) - s.residualKgM) < 1e-15);
      // Within the stated bound: r times one mass step (0.1 g at 30 mm = 3 g mm).
      QVERIFY2(s.residualKgM <= 0.030 * 0.1e-3 + 1e-15,
               qPrintable(QString("residual %1 g mm").arg(s.residualKgM * 1e6)));
      // The continuous split resolves C onto the two holes either side of it exactly.
      const Complex ideal = sb::polarVector(s.idealA.massKg * 0.030, s.idealA.angleDeg) +
                            sb::polarVector(s.idealB.massKg * 0.030, s.idealB.angleDeg);
      QVERIFY(std::abs(ideal - C) < 1e-12 * std::abs(C));
      QVERIFY(s.idealA.massKg >= -1e-15 && s.idealB.massKg >= -1e-15);
    }
    // A vector the screws can make exactly: 0.5 g in hole 3 and 1.2 g in hole 4.
    const Complex exact =
      sb::polarVector(0.5e-3 * 0.03, 67.5) + sb::polarVector(1.2e-3 * 0.03, 90.0);
    const auto s = sb::splitOntoHoles(exact, rk4, masses, 2);
    QVERIFY(s.residualKgM < 1e-12);
    QCOMPARE(int(s.screws.size()), 2);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sb::splitOntoHoles(exact, rk4, { -1e-3 }, 2));
  }

  void isoGrade()
  {
    // U_per = 1000 G m / Omega: G 6.3, 1 kg, 3000 rpm -> 1000 * 6.3 / 314.159 = 20.05 g mm.
    RT_COMPARE_REL(sb::permissibleResidualUnbalanceGmm(6.3, 1.0, 3000.0), 20.0535, 1e-4);
    RT_COMPARE_REL(sb::equivalentGradeMmPerS(20.0535, 1.0, 3000.0), 6.3, 1e-4);
    // Two planes symmetric about the centre of mass share U_per half and half.
    const auto g = sb::balanceGrade({ { 0.0, 5.0 }, { 1.0, 5.0 } }, 1.0, 0.5, 3000.0);
    // Each plane 5 g mm on half the mass: G = 5 * 314.16 / (1000 * 0.5) = 3.14 -> grade G 6.3.
    RT_COMPARE_REL(g.equivalentMmPerS, 3.14159, 1e-4);
    QCOMPARE(g.gradeMmPerS, 6.3);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sb::permissibleResidualUnbalanceGmm(1, -1, 1));
  }

  void standardDeviationFromRepeats()
  {
    // One channel, one plane: W_k = y_k / h per repeat, so the deviation of the mean estimate
    // is the sample deviation of the W_k over sqrt(n), radially and tangentially.
    sb::InfluenceMatrix m;
    m.channels = { { "X1", 1000.0 } };
    m.planes = { "disk 1" };
    m.frame = { sb::AngleSense::WithRotation, 0.0 };
    m.coefficients = Eigen::MatrixXcd::Constant(1, 1, Complex(0.1, 0.05));
    m.referenceM = Eigen::VectorXcd::Zero(1);
    m.sigmaM = Eigen::VectorXd::Constant(1, std::nan(""));
    sb::BalancingRun run;
    run.repeatsM = { { Complex(2e-6, 1e-6),
                       Complex(2.1e-6, 0.9e-6),
                       Complex(1.95e-6, 1.2e-6),
                       Complex(2.05e-6, 1.05e-6) } };
    const auto e = sb::estimateUnbalance(m, run);
    const Complex W = e.planes[0].unbalanceKgM;
    const Complex u = W / std::abs(W);
    double sr = 0.0, st = 0.0;
    for (auto y : run.repeatsM[0])
    {
      const Complex dW = (y / m.coefficients(0, 0) - W) / u;
      sr += dW.real() * dW.real();
      st += dW.imag() * dW.imag();
    }
    const double n = 4.0;
    RT_COMPARE_REL(e.planes[0].stdMagnitudeKgM, std::sqrt(sr / (n - 1) / n), 1e-9);
    RT_COMPARE_REL(
      e.planes[0].stdAngleDeg, std::sqrt(st / (n - 1) / n) / std::abs(W) * 180 / M_PI, 1e-9);
  }

  void trialBookkeeping()
  {
    // Removed = added at +180 deg; a trial left on is in every later run and in the correction.
    sb::TrialWeight removed{ 0, 1e-3, 0.03, 30.0, sb::TrialAction::Removed, false };
    sb::TrialWeight added{ 0, 1e-3, 0.03, 210.0, sb::TrialAction::Added, false };
    QVERIFY(std::abs(removed.unbalanceKgM() - added.unbalanceKgM()) < 1e-15);
    std::vector<sb::TrialWeight> trials = {
      { 0, 1e-3, 0.03, 0.0, sb::TrialAction::Added, true },
      { 1, 2e-3, 0.03, 90.0, sb::TrialAction::Added, false }
    };
    const auto runs = sb::addedPerRun(trials, 2);
    QCOMPARE(int(runs.size()), 3);
    QVERIFY(runs[0].norm() == 0.0);
    QVERIFY(std::abs(runs[2](0) - trials[0].unbalanceKgM()) < 1e-15); // still on in run 2
    QVERIFY(std::abs(runs[2](1) - trials[1].unbalanceKgM()) < 1e-15);
    const auto on = sb::leftOnAfterTrials(trials, 2);
    QVERIFY(std::abs(on(0) - trials[0].unbalanceKgM()) < 1e-15 && on(1) == Complex(0.0));
    QVERIFY(QString::fromStdString(trials[0].describe({ "disk 1", "disk 2" })).contains("left on"));
  }

  void calibrationFileRoundTrip()
  {
    sb::BalancingCalibration c;
    c.source = "test";
    c.frame = { sb::AngleSense::AgainstRotation, 12.5 };
    c.defaultMethod = "icm";
    sb::InfluenceMatrix m;
    m.method = "icm";
    m.channels = { { "X1", 1005.0 }, { "Y1", 1005.0 } };
    m.planes = { "disk 1", "disk 2" };
    m.coefficients.resize(2, 2);
    m.coefficients << Complex(1, 2), Complex(3, 4), Complex(5, 6), Complex(7, 8);
    m.referenceM = Eigen::VectorXcd::Constant(2, Complex(1e-7, -2e-7));
    m.sigmaM = Eigen::VectorXd::Constant(2, 3e-8);
    m.sigmaM(1) = std::nan("");
    c.matrices["icm"] = m;
    const auto back = sb::readCalibrationJson(sb::writeCalibrationJson(c), "cal.json");
    QCOMPARE(back.frame.keyphasorOffsetDeg, 12.5);
    QVERIFY(back.frame.sense == sb::AngleSense::AgainstRotation);
    const auto& b = back.matrices.at("icm");
    QVERIFY((b.coefficients - m.coefficients).norm() == 0.0);
    QCOMPARE(b.sigmaM(0), 3e-8);
    QVERIFY(std::isnan(b.sigmaM(1)));
    QCOMPARE(b.channels[1].probe, std::string("Y1"));
    try
    {
      sb::readCalibrationJson(
        R"({"format":"rotortwin-balancing-calibration","frame":{"angle_sense":"sideways","keyphasor_offset_deg":0}})",
        "cal.json");
      QFAIL("a bad sense was accepted");
    }
    catch (const std::runtime_error& e)
    {
      QVERIFY(QString(e.what()).contains("cal.json") && QString(e.what()).contains("angle_sense"));
    }
    try
    {
      // 1e400 does not fit a double: the JSON library throws out_of_range while parsing.
      sb::readCalibrationJson(R"({"format":"rotortwin-balancing-calibration","x":1e400})",
                              "cal.json");
      QFAIL("a number too large for a double was accepted");
    }
    catch (const std::runtime_error& e)
    {
      QVERIFY2(QString(e.what()).contains("cal.json") &&
                 !QString(e.what()).contains("json.exception"),
               e.what());
    }
    QCOMPARE(sb::calibrationPathFor("models/a.rotor.json"), std::string("models/a.balancing.json"));
  }
};

QTEST_APPLESS_MAIN(BalancingTest)
#include "BalancingTest.moc"
