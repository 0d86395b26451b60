/// The tracking twin's filter (sim/estimation) on simulated runs of the RK 4 two-disk kit
/// (models/rk4-two-disk.rotor.json, 2 disk planes, 4 probes). The measured 1x vectors come from
/// the full finite-element model (SimulatedRun.h), never from the filter's reduced basis; the
/// noise level is the real campaign's revolution-to-revolution scatter (0.456 um). Expected
/// numbers and their sources:
///   - the true unbalances are the simulation's inputs; the step is 30 g mm (1 g in a balance
///     hole at 30 mm, the campaign's unit) at 5 s, and the figures are: detected within
///     2 s, estimated within 10 % and 10 deg;
///   - covariance coverage: for a consistent filter with circular errors, 2 (u - u*)^H P^-1
///     (u - u*) is chi-square with 2 x planes = 4 degrees of freedom, so 95 % of runs fall below
///     9.488 (chi-square table); over 200 runs the binomial 3-sigma band is 0.95 +- 0.046;
///   - speeds: the campaign's dwell speeds N1 1005 and N2 1206 rpm, and a slow run through
///     1000-1400 rpm; the step also on the three-disk thesis model (rk4-thesis.rotor.json).
#include "SimulatedRun.h"
#include "TestSupport.h"

#include "sim/estimation/UnbalanceTracker.h"

#include <cmath>

using namespace rotortwin;
using sim::estimation::UnbalanceTracker;
using sim::estimation::UnbalanceTrackerSettings;

namespace
{

model::Rotor twoDiskRotor()
{
  return model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
}

Eigen::VectorXcd residualUnbalance()
{
  Eigen::VectorXcd u(2);
  u << test::unbalanceGmm(12.0, 45.0), test::unbalanceGmm(20.0, 200.0);
  return u;
}

UnbalanceTrackerSettings testSettings()
{
  UnbalanceTrackerSettings s;
  s.maxSpeedRpm = 2500.0;
  s.learningS = 3.0;
  s.probeNoiseStdM = 1e-6;
  return s;
}

double angleDiffDeg(std::complex<double> a, std::complex<double> b)
{
  return std::abs(std::arg(a / b)) * 180.0 / std::numbers::pi;
}

} // namespace

class TrackingFilterTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// The influence table against the full model: |H_table - H_full| / max|H_full| at off-grid
  /// speeds (1005 and 1206 rpm, and 1659 and 1737 rpm at the two criticals, where the response
  /// changes fastest). Tolerance 1e-3: the basis' own accuracy (tests/response) plus the cubic
  /// interpolation error (O(h^4), h = 0.5 rpm).
  void influenceTableMatchesFullModel()
  {
    const model::Rotor rotor = twoDiskRotor();
    UnbalanceTracker tracker(rotor, testSettings());
    const test::FullModelResponse full(rotor);
    for (const double rpm : { 1005.3, 1206.7, 1659.1, 1737.9 })
    {
      const auto h = tracker.influence().at(rpm);
      Eigen::MatrixXcd fullH(h.probes.rows(), 2);
      Eigen::MatrixXcd fullX(h.stationX.rows(), 2);
      for (Eigen::Index d = 0; d < 2; ++d)
      {
        Eigen::VectorXcd unit = Eigen::VectorXcd::Zero(2), probes, sx, sy;
        unit(d) = 1.0;
        full.at(rpm, unit, probes, sx, sy);
        fullH.col(d) = probes;
        fullX.col(d) = sx;
      }
      const double err = (h.probes - fullH).cwiseAbs().maxCoeff() / fullH.cwiseAbs().maxCoeff();
      const double errX = (h.stationX - fullX).cwiseAbs().maxCoeff() / fullX.cwiseAbs().maxCoeff();
      QVERIFY2(err < 1e-3,
               qPrintable(QStringLiteral("%1 rpm: probe influence error %2 of the "
                                         "largest entry (tolerance 1e-3)")
                            .arg(rpm)
                            .arg(err)));
      QVERIFY2(errX < 1e-3,
               qPrintable(QStringLiteral("%1 rpm: station influence error %2").arg(rpm).arg(errX)));
    }
  }

  /// A constant unbalance in both planes: the estimate converges to the truth and the
  /// covariance covers it (single run within 3 sigma; coverage over 200 runs, see the header).
  void constantUnbalanceConverges()
  {
    const model::Rotor rotor = twoDiskRotor();
    UnbalanceTrackerSettings s = testSettings();
    s.learningS = 1e9; // the whole run is learning: no detection, R as given
    s.probeNoiseStdM = test::kCampaignNoiseStdM;
    const test::FullModelResponse full(rotor);
    const Eigen::VectorXcd truth = residualUnbalance();
    test::SimulatedRunSpec spec;
    spec.durationS = 10.0;
    spec.unbalance = [&](double) { return truth; };
    spec.speedRpm = [](double t) { return 1206.0 + 1.5 * std::sin(2.0 * t); };

    // One long run: converged within 3 sigma, sigma below 0.5 g mm.
    {
      UnbalanceTracker tracker(rotor, s);
      sim::estimation::TrackingStep last;
      for (const auto& r : test::simulateRun(full, spec))
        last = tracker.add(r.timeS, r.speedRpm, r.oneX, r.twoX);
      for (Eigen::Index d = 0; d < 2; ++d)
      {
        const auto& e = last.planes[static_cast<std::size_t>(d)];
        const double err = std::abs(e.unbalanceKgM - truth(d));
        QVERIFY2(err < 3.0 * e.stdKgM,
                 qPrintable(QStringLiteral("plane %1: error %2 g mm, std %3 g mm")
                              .arg(d)
                              .arg(err * 1e6)
                              .arg(e.stdKgM * 1e6)));
        QVERIFY2(e.stdKgM < 0.5e-6,
                 qPrintable(
                   QStringLiteral("plane %1: std %2 g mm after 10 s").arg(d).arg(e.stdKgM * 1e6)));
      }
    }
    // Coverage: 200 short runs (2 s, 40 revolutions at 1206 rpm) with different noise.
    spec.durationS = 2.0;
    spec.speedRpm = [](double) { return 1206.0; };
    int covered = 0;
    const int runs = 200;
    // The filter itself, with the tracker's influence table (building a tracker per run would
    // only repeat the same table).
    UnbalanceTracker tracker(rotor, s);
    const Eigen::VectorXd R = Eigen::VectorXd::Constant(4, std::pow(test::kCampaignNoiseStdM, 2));
    for (int k = 0; k < runs; ++k)
    {
      spec.seed = 1000u + static_cast<unsigned>(k);
      sim::estimation::UnbalanceKalmanFilter filter(Eigen::VectorXcd::Zero(2), s.initialStdKgM);
      double last = 0.0;
      for (const auto& r : test::simulateRun(full, spec))
      {
        filter.predict(std::pow(s.randomWalkStdKgMPerSqrtS, 2), r.timeS - last);
        last = r.timeS;
        filter.update(tracker.influence().at(r.speedRpm).probes, r.oneX, R);
      }
      const Eigen::VectorXcd e = filter.estimateKgM() - truth;
      const double nees = 2.0 * e.dot(filter.covarianceKgM2().ldlt().solve(e)).real();
      covered += nees < 9.488;
    }
    const double fraction = covered / double(runs);
    qInfo("covariance coverage: 95 %% ellipse holds the truth in %d of %d runs", covered, runs);
    QVERIFY2(
      std::abs(fraction - 0.95) <= 0.046,
      qPrintable(
        QStringLiteral("95 %% ellipse covers the truth in %1 of %2 runs").arg(covered).arg(runs)));
  }

  void unbalanceStep_data()
  {
    QTest::addColumn<double>("startRpm");
    QTest::addColumn<double>("endRpm");
    QTest::addColumn<double>("tauS");
    QTest::newRow("N1 1005 rpm") << 1005.0 << 1005.0 << 0.0;
    QTest::newRow("N2 1206 rpm") << 1206.0 << 1206.0 << 0.0;
    QTest::newRow("run 1000-1400 rpm") << 1000.0 << 1400.0 << 0.0;
    // The response settling into the new steady state, as a first-order approach with the
    // twin's first-mode time constant 1 / (zeta omega_n) = 1 / (0.029 x 2 pi x 27.7 Hz) =
    // 0.198 s (zeta and the frequency as the model file states them), and a slower 0.5 s.
    QTest::newRow("N2 1206 rpm, settling 0.2 s") << 1206.0 << 1206.0 << 0.198;
    QTest::newRow("N2 1206 rpm, settling 0.5 s") << 1206.0 << 1206.0 << 0.5;
  }

  /// 30 g mm at 90 deg added on disk 2 at 5 s over a residual unbalance in both planes:
  /// no finding before the step, one "unbalance_change" finding at disk 2 within 2 s, and 2 s
  /// after the step the estimated change is within 10 % and 10 deg of the 30 g mm at 90 deg;
  /// also while the response settles into its new steady state (one finding, not one per
  /// revolution of the transient).
  void unbalanceStep()
  {
    QFETCH(double, startRpm);
    QFETCH(double, endRpm);
    QFETCH(double, tauS);
    const model::Rotor rotor = twoDiskRotor();
    const test::FullModelResponse full(rotor);
    const std::complex<double> step = test::unbalanceGmm(30.0, 90.0);
    test::SimulatedRunSpec spec;
    spec.durationS = 12.0;
    spec.speedRpm = [=](double t) { return startRpm + (endRpm - startRpm) * t / 12.0; };
    spec.unbalance = [&](double t)
    {
      Eigen::VectorXcd u = residualUnbalance();
      if (t >= 5.0)
        u(1) += step * (tauS > 0 ? 1.0 - std::exp(-(t - 5.0) / tauS) : 1.0);
      return u;
    };
    UnbalanceTracker tracker(rotor, testSettings());
    std::vector<sim::estimation::TrackingFinding> findings;
    std::complex<double> beforeStep, twoSecondsAfter;
    double stdAfter = 0.0;
    for (const auto& r : test::simulateRun(full, spec))
    {
      const auto result = tracker.add(r.timeS, r.speedRpm, r.oneX, r.twoX);
      for (const auto& f : result.findings)
        findings.push_back(f);
      if (r.timeS < 5.0)
        beforeStep = result.planes[1].unbalanceKgM;
      if (r.timeS <= 7.0)
      {
        twoSecondsAfter = result.planes[1].unbalanceKgM;
        stdAfter = result.planes[1].stdKgM;
      }
    }
    QVERIFY(tracker.learned());
    // One change: its report at the alarm and, settleS later, the same change settled.
    QCOMPARE(findings.size(), std::size_t(2));
    QVERIFY(!findings[0].settled && findings[1].settled);
    QCOMPARE(findings[1].location, findings[0].location);
    qInfo("settled: %s", findings[1].evidence.c_str());
    QCOMPARE(findings[1].onsetTimeS, findings[0].onsetTimeS);
    RT_COMPARE_REL(std::abs(findings[1].change), std::abs(step), 0.10);
    QVERIFY(angleDiffDeg(findings[1].change, step) <= 10.0);
    const auto& f = findings.front();
    QCOMPARE(f.kind, std::string("unbalance_change"));
    QCOMPARE(f.location, std::string("disk 2"));
    QVERIFY2(f.timeS >= 5.0 && f.timeS <= 7.0,
             qPrintable(QStringLiteral("detected at %1 s").arg(f.timeS)));
    QVERIFY2(f.onsetTimeS >= 5.0 - 0.07 && f.onsetTimeS <= f.timeS,
             qPrintable(QStringLiteral("onset at %1 s").arg(f.onsetTimeS)));
    const std::complex<double> change = twoSecondsAfter - beforeStep;
    qInfo("step found at %.3f s (onset %.3f s) in %s; change at 7 s %.2f g mm at %.1f deg "
          "(std %.2f g mm); finding's step %.2f g mm at %.1f deg",
          f.timeS,
          f.onsetTimeS,
          f.location.c_str(),
          std::abs(change) * 1e6,
          std::arg(change) * 180 / std::numbers::pi,
          stdAfter * 1e6,
          std::abs(f.change) * 1e6,
          std::arg(f.change) * 180 / std::numbers::pi);
    RT_COMPARE_REL(std::abs(change), std::abs(step), 0.10);
    QVERIFY2(angleDiffDeg(change, step) <= 10.0,
             qPrintable(QStringLiteral("change at %1 deg, expected 90 +- 10")
                          .arg(std::arg(change) * 180 / std::numbers::pi)));
    // Without settling: the finding's own step estimate (from the revolutions up to the
    // alarm), and the total unbalance 2 s after the step against the truth within 3 sigma.
    if (tauS == 0.0)
    {
      // The finding's own step estimate (from the revolutions up to the alarm).
      RT_COMPARE_REL(std::abs(f.change), std::abs(step), 0.10);
      QVERIFY(angleDiffDeg(f.change, step) <= 10.0);
      // The total unbalance 2 s after the step against the truth, within 3 sigma.
      const double err = std::abs(twoSecondsAfter - (residualUnbalance()(1) + step));
      QVERIFY2(
        err < 3.0 * stdAfter,
        qPrintable(
          QStringLiteral("disk 2 error %1 g mm, std %2 g mm").arg(err * 1e6).arg(stdAfter * 1e6)));
    }
    QVERIFY(!f.evidence.empty());
    qInfo("evidence: %s", f.evidence.c_str());
  }

  void unbalanceStepThreeDisks_data()
  {
    QTest::addColumn<int>("plane");
    QTest::newRow("D1") << 0;
    QTest::newRow("D2") << 1;
    QTest::newRow("D3") << 2;
  }

  /// The same step on the three-disk thesis model (models/rk4-thesis.rotor.json, 6 probes) at
  /// 1206 rpm, in each plane in turn; the influence's condition number is 60 there (disks 2 and
  /// 3 are 110 mm apart, docs/tracking-filter.md), yet the step is placed in the right plane
  /// and estimated within the 10 % and 10 deg 2 s later.
  void unbalanceStepThreeDisks()
  {
    QFETCH(int, plane);
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    const test::FullModelResponse full(rotor);
    const std::complex<double> step = test::unbalanceGmm(30.0, 90.0);
    test::SimulatedRunSpec spec;
    spec.durationS = 8.0;
    spec.unbalance = [&](double t)
    {
      Eigen::VectorXcd u(3);
      u << test::unbalanceGmm(12.0, 45.0), test::unbalanceGmm(20.0, 200.0),
        test::unbalanceGmm(8.0, 300.0);
      if (t >= 5.0)
        u(plane) += step;
      return u;
    };
    UnbalanceTracker tracker(rotor, testSettings());
    std::vector<sim::estimation::TrackingFinding> findings;
    std::complex<double> before, after;
    for (const auto& r : test::simulateRun(full, spec))
    {
      const auto result = tracker.add(r.timeS, r.speedRpm, r.oneX, r.twoX);
      for (const auto& f : result.findings)
        findings.push_back(f);
      if (r.timeS < 5.0)
        before = result.planes[static_cast<std::size_t>(plane)].unbalanceKgM;
      if (r.timeS <= 7.0)
        after = result.planes[static_cast<std::size_t>(plane)].unbalanceKgM;
    }
    QCOMPARE(findings.size(), std::size_t(2)); // the alarm and the settled report
    QVERIFY(findings[1].settled);
    QCOMPARE(findings[0].location, rotor.disks[static_cast<std::size_t>(plane)].name);
    QVERIFY(findings[0].timeS >= 5.0 && findings[0].timeS <= 7.0);
    RT_COMPARE_REL(std::abs(after - before), std::abs(step), 0.10);
    QVERIFY(angleDiffDeg(after - before, step) <= 10.0);
  }

  void healthyRunRaisesNothing_data()
  {
    QTest::addColumn<double>("startRpm");
    QTest::addColumn<double>("endRpm");
    QTest::addColumn<double>("durationS");
    QTest::newRow("120 s at 1206 rpm") << 1206.0 << 1206.0 << 120.0;
    QTest::newRow("30 s run-up 800-2400 rpm through both criticals") << 800.0 << 2400.0 << 30.0;
  }

  /// No finding on a healthy run: the detector's false-alarm rate (Wald: one in about 8e6
  /// revolutions, InnovationCusum.h) also holds where the twin's reduced basis differs most from
  /// the full model that made the data, through the criticals at 1659 and 1737 rpm.
  void healthyRunRaisesNothing()
  {
    QFETCH(double, startRpm);
    QFETCH(double, endRpm);
    QFETCH(double, durationS);
    const model::Rotor rotor = twoDiskRotor();
    const test::FullModelResponse full(rotor);
    test::SimulatedRunSpec spec;
    spec.durationS = durationS;
    spec.speedRpm = [=](double t) { return startRpm + (endRpm - startRpm) * t / durationS; };
    const Eigen::VectorXcd truth = residualUnbalance();
    spec.unbalance = [&](double) { return truth; };
    UnbalanceTrackerSettings s = testSettings();
    s.learningS = 10.0;
    UnbalanceTracker tracker(rotor, s);
    std::size_t findings = 0, revolutions = 0;
    for (const auto& r : test::simulateRun(full, spec))
    {
      findings += tracker.add(r.timeS, r.speedRpm, r.oneX, r.twoX).findings.size();
      ++revolutions;
    }
    QVERIFY(tracker.learned());
    QVERIFY2(
      findings == 0,
      qPrintable(
        QStringLiteral("%1 findings in %2 healthy revolutions").arg(findings).arg(revolutions)));
  }

  /// The deflection at the disks and bearings (no probe there) from the estimate against the
  /// full model's response to the true unbalance: within 3 sigma plus 1 % (basis accuracy).
  void stationDeflectionFollowsTruth()
  {
    const model::Rotor rotor = twoDiskRotor();
    const test::FullModelResponse full(rotor);
    test::SimulatedRunSpec spec;
    spec.durationS = 6.0;
    const Eigen::VectorXcd truth = residualUnbalance();
    spec.unbalance = [&](double) { return truth; };
    UnbalanceTracker tracker(rotor, testSettings());
    sim::estimation::TrackingStep last;
    test::SimulatedRevolution lastRev;
    for (const auto& r : test::simulateRun(full, spec))
    {
      last = tracker.add(r.timeS, r.speedRpm, r.oneX, r.twoX);
      lastRev = r;
    }
    QCOMPARE(last.stations.size(), std::size_t(4)); // 2 disks, 2 bearings
    for (std::size_t s = 0; s < last.stations.size(); ++s)
    {
      const auto& d = last.stations[s];
      const auto ex = std::abs(d.x - lastRev.stationX(static_cast<Eigen::Index>(s)));
      const auto ey = std::abs(d.y - lastRev.stationY(static_cast<Eigen::Index>(s)));
      QVERIFY2(ex <= 3 * d.xStdM + 0.01 * std::abs(lastRev.stationX(static_cast<Eigen::Index>(s))),
               qPrintable(QStringLiteral("%1 x: error %2 um, std %3 um")
                            .arg(QString::fromStdString(d.station))
                            .arg(ex * 1e6)
                            .arg(d.xStdM * 1e6)));
      QVERIFY2(ey <= 3 * d.yStdM + 0.01 * std::abs(lastRev.stationY(static_cast<Eigen::Index>(s))),
               qPrintable(QStringLiteral("%1 y: error %2 um, std %3 um")
                            .arg(QString::fromStdString(d.station))
                            .arg(ey * 1e6)
                            .arg(d.yStdM * 1e6)));
    }
    QCOMPARE(last.stations[0].station, std::string("disk 1"));
  }

  /// Learned thresholds follow the stated rule: sigma sqrt(ln(1/alpha)), sigma the noise; a
  /// 2x step of 5 um at probe 2 after learning is a "2x_change" finding there after
  /// persistRevolutions revolutions, and nothing else is reported.
  void twoXStepIsFoundAtItsProbe()
  {
    const model::Rotor rotor = twoDiskRotor();
    const test::FullModelResponse full(rotor);
    test::SimulatedRunSpec spec;
    spec.durationS = 8.0;
    const Eigen::VectorXcd truth = residualUnbalance();
    spec.unbalance = [&](double) { return truth; };
    spec.twoX = [](double t)
    {
      Eigen::VectorXcd v = Eigen::VectorXcd::Constant(4, std::complex<double>(1e-6, 0.5e-6));
      if (t >= 5.0)
        v(2) += std::complex<double>(0, -5e-6);
      return v;
    };
    UnbalanceTracker tracker(rotor, testSettings());
    std::vector<sim::estimation::TrackingFinding> findings;
    double threshold = 0;
    for (const auto& r : test::simulateRun(full, spec))
    {
      const auto step = tracker.add(r.timeS, r.speedRpm, r.oneX, r.twoX);
      for (const auto& f : step.findings)
        findings.push_back(f);
      if (!step.learning)
        threshold = step.residuals[4 + 2].thresholdM;
    }
    // Rule: sqrt(ln(1e4)) = 3.035 times the 0.456 um scatter = 1.38 um; the learned sigma from
    // about 30 revolutions is within 30 % of it (chi-square with 60 dof: +-26 % at 3 sigma).
    RT_COMPARE_REL(threshold, 3.035 * test::kCampaignNoiseStdM, 0.30);
    QCOMPARE(findings.size(), std::size_t(1));
    QCOMPARE(findings[0].kind, std::string("2x_change"));
    QCOMPARE(findings[0].location, tracker.probeNames()[2]);
    QVERIFY(findings[0].timeS >= 5.0 && findings[0].timeS < 5.5);
  }

  /// A probe that stops measuring (NaN) is left out; the others still update.
  void missingProbeIsSkipped()
  {
    const model::Rotor rotor = twoDiskRotor();
    UnbalanceTracker tracker(rotor, testSettings());
    const test::FullModelResponse full(rotor);
    Eigen::VectorXcd y, sx, sy;
    full.at(1206.0, residualUnbalance(), y, sx, sy);
    y(1) = std::complex<double>(std::nan(""), 0);
    const auto step = tracker.add(0.0, 1206.0, y);
    QVERIFY(step.updated);
    QCOMPARE(step.measured, 3);
    QVERIFY(std::isnan(step.innovation(1).real()));
    QVERIFY(step.planes[0].stdKgM < tracker.settings().initialStdKgM);
  }

  void badInputIsRefused()
  {
    const model::Rotor rotor = twoDiskRotor();
    UnbalanceTracker tracker(rotor, testSettings());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             tracker.add(0.0, 1200.0, Eigen::VectorXcd::Zero(3)));
    tracker.add(1.0, 1200.0, Eigen::VectorXcd::Zero(4));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             tracker.add(0.5, 1200.0, Eigen::VectorXcd::Zero(4)));
    // Above the twin's range: the revolution only ages the estimate, and says so.
    const auto step = tracker.add(2.0, 9000.0, Eigen::VectorXcd::Zero(4));
    QVERIFY(!step.updated);
    QVERIFY(step.note.find("maximum speed") != std::string::npos);
    UnbalanceTrackerSettings bad = testSettings();
    bad.learningS = -1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, UnbalanceTracker(rotor, bad));
  }
};

QTEST_APPLESS_MAIN(TrackingFilterTest)
#include "TrackingFilterTest.moc"
