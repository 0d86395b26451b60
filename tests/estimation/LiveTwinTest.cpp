/// twin::LiveTwin, the live twin use case, fed with signal::RevolutionVectors as the live
/// stream's per-revolution processing hands them over. The run is TrackingFilterTest's (RK 4
/// two-disk kit, 1x from the full finite-element model, 0.456 um campaign noise, 30 g mm at
/// 90 deg added on disk 2 at 5 s; SimulatedRun.h states the sources). Expected: the issue's
/// figures (found within 2 s at disk 2, the change within 10 % and 10 deg), the channels matched
/// by name whatever their order (the same numbers to the last bit), a missing probe followed
/// without it and named, and bad input refused in the user's words.
#include "SimulatedRun.h"
#include "TestSupport.h"

#include "twin/LiveTwin.h"

#include <cmath>
#include <numbers>

using namespace rotortwin;

namespace
{

model::Rotor twoDiskRotor()
{
  return model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
}

twin::LiveTwinOptions testOptions()
{
  twin::LiveTwinOptions o;
  o.maxSpeedRpm = 2500.0;
  o.learningS = 3.0;
  return o;
}

std::vector<test::SimulatedRevolution> stepRun(const test::FullModelResponse& full)
{
  test::SimulatedRunSpec spec;
  spec.durationS = 10.0;
  spec.unbalance = [](double t)
  {
    Eigen::VectorXcd u(2);
    u << test::unbalanceGmm(12.0, 45.0), test::unbalanceGmm(20.0, 200.0);
    if (t >= 5.0)
      u(1) += test::unbalanceGmm(30.0, 90.0);
    return u;
  };
  return test::simulateRun(full, spec);
}

/// The revolution as the stream gives it, channels in the order `order` (model probe indices;
/// -1 an extra channel the model does not have).
signal::RevolutionVectors vectorsOf(const test::SimulatedRevolution& r,
                                    std::uint64_t index,
                                    const std::vector<std::string>& modelProbes,
                                    const std::vector<int>& order)
{
  signal::RevolutionVectors v;
  v.index = index;
  v.timeS = r.timeS;
  v.speedRpm = r.speedRpm;
  v.durationS = 60.0 / r.speedRpm;
  v.contiguous = index > 0;
  for (const int i : order)
  {
    v.probes.push_back(i >= 0 ? modelProbes[static_cast<std::size_t>(i)] : "KP2");
    v.oneX.push_back(i >= 0 ? r.oneX(i) : std::complex<double>(1e-3, 0));
    v.twoX.push_back(i >= 0 ? r.twoX(i) : std::complex<double>(0, 0));
  }
  return v;
}

double angleDiffDeg(std::complex<double> a, std::complex<double> b)
{
  return std::abs(std::arg(a / b)) * 180.0 / std::numbers::pi;
}

} // namespace

class LiveTwinTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void stepFoundWithChannelsInAnyOrder()
  {
    const model::Rotor rotor = twoDiskRotor();
    const test::FullModelResponse full(rotor);
    const auto run = stepRun(full);
    twin::LiveTwin ordered(rotor, testOptions());
    twin::LiveTwin shuffled(rotor, testOptions());
    const auto& names = ordered.probeNames();
    std::vector<sim::estimation::TrackingFinding> findings;
    std::complex<double> before, after;
    double maxTwinErrorOverThreshold = 0.0;
    for (std::size_t k = 0; k < run.size(); ++k)
    {
      const auto a = ordered.add(vectorsOf(run[k], k, names, { 0, 1, 2, 3 }));
      const auto b = shuffled.add(vectorsOf(run[k], k, names, { 3, -1, 0, 2, 1 }));
      // Same numbers to the last bit whatever the channel order.
      QCOMPARE(a.planes[1].unbalanceKgM, b.planes[1].unbalanceKgM);
      QCOMPARE(a.probes[2].oneXResidualM, b.probes[2].oneXResidualM);
      QCOMPARE(a.probes.size(), std::size_t(4));
      QCOMPARE(a.stations.size(), std::size_t(4));
      for (const auto& f : a.findings)
        findings.push_back(f);
      if (run[k].timeS < 5.0)
        before = a.planes[1].unbalanceKgM;
      if (run[k].timeS <= 7.0)
        after = a.planes[1].unbalanceKgM;
      // The healthy twin at the measured speed, between learning and the step, predicts the
      // noise-free response within the residual threshold (1x prediction at measured speed).
      if (!a.learning && run[k].timeS < 5.0)
      {
        QVERIFY(!std::isnan(a.probes[0].oneXThresholdM));
        for (std::size_t p = 0; p < 4; ++p)
          maxTwinErrorOverThreshold = std::max(
            maxTwinErrorOverThreshold,
            std::abs(a.probes[p].twinOneXM - run[k].exactOneX(static_cast<Eigen::Index>(p))) /
              a.probes[p].oneXThresholdM);
      }
      // After the step the 1x residual at the probes near disk 2 exceeds its threshold.
      if (run[k].timeS > 5.2)
        QVERIFY(a.probes[2].oneXExceeded || a.probes[3].oneXExceeded);
    }
    QVERIFY2(maxTwinErrorOverThreshold < 0.5,
             qPrintable(QStringLiteral("healthy twin off the truth by %1 thresholds")
                          .arg(maxTwinErrorOverThreshold)));
    QCOMPARE(findings.size(), std::size_t(2)); // the alarm and the settled report
    QVERIFY(findings[1].settled);
    QCOMPARE(findings[0].location, std::string("disk 2"));
    QVERIFY(findings[0].timeS >= 5.0 && findings[0].timeS <= 7.0);
    const std::complex<double> step = test::unbalanceGmm(30.0, 90.0);
    RT_COMPARE_REL(std::abs(after - before), std::abs(step), 0.10);
    QVERIFY(angleDiffDeg(after - before, step) <= 10.0);
    // The extra channel is named once.
    QCOMPARE(shuffled.notes().size(), std::size_t(1));
    QVERIFY(shuffled.notes()[0].find("KP2") != std::string::npos);
  }

  /// Probe Y2 is not in the stream: the twin says so and still finds the step with X1, Y1, X2.
  void missingProbeIsFollowedWithout()
  {
    const model::Rotor rotor = twoDiskRotor();
    const test::FullModelResponse full(rotor);
    const auto run = stepRun(full);
    twin::LiveTwin live(rotor, testOptions());
    std::vector<sim::estimation::TrackingFinding> findings;
    for (std::size_t k = 0; k < run.size(); ++k)
    {
      const auto r = live.add(vectorsOf(run[k], k, live.probeNames(), { 0, 1, 2 }));
      QVERIFY(!r.probes[3].measured);
      for (const auto& f : r.findings)
        findings.push_back(f);
    }
    QCOMPARE(live.notes().size(), std::size_t(1));
    QVERIFY(live.notes()[0].find("Y2") != std::string::npos);
    QCOMPARE(findings.size(), std::size_t(2)); // the alarm and the settled report
    QCOMPARE(findings[0].location, std::string("disk 2"));
    QVERIFY(findings[0].timeS >= 5.0 && findings[0].timeS <= 7.0);
  }

  void badInputIsRefused()
  {
    const model::Rotor rotor = twoDiskRotor();
    twin::LiveTwinOptions bad = testOptions();
    bad.learningS = 0.0;
    try
    {
      twin::LiveTwin live(rotor, bad);
      QFAIL("a learning time of 0 s was accepted");
    }
    catch (const std::invalid_argument& e)
    {
      QVERIFY2(std::string(e.what()).find("Learning time") != std::string::npos, e.what());
    }
    twin::LiveTwin live(rotor, testOptions());
    signal::RevolutionVectors v;
    v.timeS = 0.0;
    v.speedRpm = 1200.0;
    v.probes = { "A", "B" };
    v.oneX = { 1e-6, 1e-6 };
    try
    {
      live.add(v);
      QFAIL("a revolution without any model probe was accepted");
    }
    catch (const std::invalid_argument& e)
    {
      const std::string what = e.what();
      QVERIFY2(what.find("X1") != std::string::npos && what.find("A, B") != std::string::npos,
               e.what());
    }
    v.probes = { "X1" };
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, live.add(v));
  }
};

QTEST_APPLESS_MAIN(LiveTwinTest)
#include "LiveTwinTest.moc"
