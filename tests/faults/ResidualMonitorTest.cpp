/// Residual monitor against the twin: thresholds learned from healthy records, exceedances
/// turned into findings. Twin vectors: the shipped thesis model's 1x unbalance response at
/// 1200 rpm; "measurements" add seeded noise (healthy) and a fault response (faulty) computed
/// by the fault models.
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"
#include "sim/faults/FaultModel.h"
#include "sim/faults/ResidualMonitor.h"
#include "twin/ResidualFindings.h"

#include <random>

using namespace rotortwin;
using namespace rotortwin::sim::faults;
using rotortwin::twin::residualFindings;

namespace
{
constexpr double kPi = 3.14159265358979323846;

NxRecord recordOf(const FaultResponse& r, const std::vector<int>& orders)
{
  NxRecord rec;
  rec.speedRpm = r.speedRpm;
  for (std::size_t p = 0; p < r.probes.size(); ++p)
  {
    std::vector<std::complex<double>> v;
    for (int o : orders)
    {
      std::complex<double> z = 0.0;
      for (std::size_t k = 0; k < r.orders.size(); ++k)
        if (r.orders[k] == o)
          z = r.phasors[k](static_cast<Eigen::Index>(p));
      v.push_back(z);
    }
    rec.value.push_back(v);
  }
  return rec;
}

NxRecord plus(const NxRecord& a, const NxRecord& b)
{
  NxRecord c = a;
  for (std::size_t p = 0; p < c.value.size(); ++p)
    for (std::size_t o = 0; o < c.value[p].size(); ++o)
      c.value[p][o] += b.value[p][o];
  return c;
}

NxRecord noisy(const NxRecord& a, double sigmaM, std::mt19937& rng)
{
  std::normal_distribution<double> g(0.0, sigmaM);
  NxRecord c = a;
  for (auto& row : c.value)
    for (auto& v : row)
      v += std::complex<double>(g(rng), g(rng));
  return c;
}
/// A simulated rig log at constant speed: probe signals r_p(t) = sum_n Re(R_pn e^{i n W t})
/// plus white noise, and an RK 4 style keyphasor (notch: 0 V, -5 V over the first 10 degrees
/// of each revolution, shaft angle zero at the leading edge, t = 0 at a pulse).
struct SimulatedLog
{
  double rateHz = 10000.0;
  std::vector<std::vector<double>> probes;
  std::vector<double> keyphasor;
};

SimulatedLog simulateLog(const FaultResponse& r, double seconds, double noiseM, unsigned seed)
{
  SimulatedLog log;
  const double omega = r.speedRpm * kPi / 30.0;
  const auto n = static_cast<std::size_t>(seconds * log.rateHz);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noiseM);
  log.probes.assign(r.probes.size(), std::vector<double>(n));
  log.keyphasor.resize(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const double t = static_cast<double>(k) / log.rateHz;
    for (std::size_t p = 0; p < r.probes.size(); ++p)
      log.probes[p][k] = r.readingAt(p, t) + g(rng);
    const double angle = std::fmod(omega * t, 2.0 * kPi);
    log.keyphasor[k] = angle < 10.0 * kPi / 180.0 ? -5.0 : 0.0;
  }
  return log;
}

/// The log's nx vectors through the signal layer (keyphasor, synchronous resampling, vector
/// mean over all revolutions): what diagnose-twin measures.
NxRecord measuredRecord(const SimulatedLog& log, const std::vector<int>& orders)
{
  const signal::KeyphasorPulses pulses = signal::detectKeyphasor(log.keyphasor, log.rateHz);
  NxRecord rec;
  rec.speedRpm = signal::speedProfile(pulses).meanRpm();
  for (const auto& x : log.probes)
  {
    const signal::VectorTrack track =
      signal::trackVectors(signal::resampleSynchronous(x, log.rateHz, pulses, 128), orders, "m");
    std::vector<std::complex<double>> v;
    for (int o : orders)
      v.push_back(track.mean(o).phasor());
    rec.value.push_back(v);
  }
  return rec;
}

bool anyPhaseExceeded(const std::vector<ProbeOrderResidual>& rs)
{
  for (const auto& r : rs)
    if (r.phaseExceeded)
      return true;
  return false;
}
} // namespace

class ResidualMonitorTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void detectsUnbalanceAndMisalignment()
  {
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    const std::vector<int> orders{ 1, 2, 3 };
    const NxRecord twin = recordOf(faultResponse(rotor, {}, 1200.0, true), orders);
    std::vector<std::string> probes;
    for (const auto& p : rotor.probes)
      probes.push_back(p.name);
    ResidualMonitor monitor(probes, orders);
    std::mt19937 rng(3);
    std::vector<NxRecord> healthy, twins;
    for (int k = 0; k < 8; ++k)
    {
      healthy.push_back(noisy(twin, 0.3e-6, rng));
      twins.push_back(twin);
    }
    monitor.learn(healthy, twins);
    // A new healthy record: no finding (noise 0.3 um against thresholds of at least the 2 um
    // floor: the floor decides, 6.7 sigma).
    QVERIFY(residualFindings(monitor.evaluate(noisy(twin, 0.3e-6, rng), twin), 1200).empty());
    // An added 20 g mm unbalance on disk D1: a 1x finding "unbalance".
    auto unb = std::make_shared<UnbalanceFault>(
      std::vector<model::Unbalance>{ { "u", rotor.disks[0].positionM, 20e-6, 45.0 } });
    const NxRecord faulty1 =
      plus(noisy(twin, 0.3e-6, rng), recordOf(faultResponse(rotor, { unb }, 1200.0), orders));
    auto f1 = residualFindings(monitor.evaluate(faulty1, twin), 1200);
    QVERIFY(!f1.empty());
    QCOMPARE(f1.front().kind, std::string("unbalance"));
    QVERIFY(f1.front().confidence > 0.3);
    QCOMPARE(*f1.front().frequencyHz, 20.0);
    // A parallel misalignment of 0.3 mm at the coupling: a 2x finding "misalignment".
    MisalignmentParameters mp;
    mp.parallelOffsetM = 0.3e-3;
    auto mis = std::make_shared<MisalignmentFault>(mp);
    const NxRecord faulty2 =
      plus(noisy(twin, 0.3e-6, rng), recordOf(faultResponse(rotor, { mis }, 1200.0), orders));
    bool misalignment = false;
    for (const auto& f : residualFindings(monitor.evaluate(faulty2, twin), 1200))
      misalignment = misalignment || (f.kind == "misalignment" && *f.frequencyHz == 40.0);
    QVERIFY(misalignment);
  }

  void flagsAPhaseOnlyChangeOfTheUnbalance()
  {
    // The thesis model at 1200 rpm with its own unbalance (x 4); the "faulty" log has the same
    // unbalance moved by 40 degrees (same mass: every 1x amplitude is unchanged, every 1x phase
    // lag shifts by 40 degrees). Logs: 2 s at 10 kHz, 0.5 um noise, keyphasor; vectors by the
    // signal layer's order tracking. Thresholds learned from a healthy reference log (another
    // noise seed) with the complex monitor.
    // Required: the healthy log gives no finding; the phase-changed log gives a 1x
    // "unbalance" finding whose evidence names the phase change, with a phase difference of
    // -40 +- 2 degrees at every probe (lag measured minus twin; the 0.36 deg keyphasor edge
    // timing and noise stay well inside 2 deg) and no amplitude exceedance; the magnitude-only
    // monitor (the former diagnose-twin) does not see it at all.
    model::Rotor healthyRotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    QVERIFY(!healthyRotor.unbalances.empty());
    // 4 x the nominal 30 g mm on D2, so that every probe's 1x is well above the 2 um floor.
    for (auto& u : healthyRotor.unbalances)
      u.magnitudeKgM *= 4.0;
    model::Rotor moved = healthyRotor;
    for (auto& u : moved.unbalances)
      u.phaseDeg += 40.0;
    const std::vector<int> orders{ 1, 2, 3 };
    const FaultResponse twinResponse = faultResponse(healthyRotor, {}, 1200.0, true);
    const NxRecord twin = twinRecord(twinResponse, orders);
    std::vector<std::string> probes;
    for (const auto& p : healthyRotor.probes)
      probes.push_back(p.name);
    QString amplitudes;
    double smallest = 1e300;
    for (std::size_t p = 0; p < probes.size(); ++p)
    {
      smallest = std::min(smallest, std::abs(twin.value[p][0]));
      amplitudes += QString(" %1 um").arg(std::abs(twin.value[p][0]) * 1e6, 0, 'f', 2);
    }
    QVERIFY2(
      smallest > 5e-6,
      qPrintable("the twin's 1x must be well above the 2 um floor at every probe:" + amplitudes));

    const NxRecord reference = measuredRecord(simulateLog(twinResponse, 2.0, 0.5e-6, 11), orders);
    const NxRecord healthyLog = measuredRecord(simulateLog(twinResponse, 2.0, 0.5e-6, 12), orders);
    const NxRecord movedLog =
      measuredRecord(simulateLog(faultResponse(moved, {}, 1200.0, true), 2.0, 0.5e-6, 13), orders);
    QVERIFY(std::abs(movedLog.speedRpm - 1200.0) < 0.5);

    ResidualMonitor monitor(probes, orders);
    monitor.learn({ reference }, { twin });
    const auto healthyResiduals = monitor.evaluate(healthyLog, twin);
    QVERIFY(residualFindings(healthyResiduals, 1200.0).empty());
    QVERIFY(!anyPhaseExceeded(healthyResiduals));

    const auto residuals = monitor.evaluate(movedLog, twin);
    for (const auto& r : residuals)
      if (r.order == 1)
      {
        QVERIFY(r.phaseValid);
        QVERIFY2(
          std::abs(r.phaseDifferenceDeg + 40.0) < 2.0,
          qPrintable(
            QString("%1: dphi %2").arg(QString::fromStdString(r.probe)).arg(r.phaseDifferenceDeg)));
        QVERIFY(r.phaseExceeded);
        QVERIFY(!r.amplitudeExceeded);
      }
    const auto findings = residualFindings(residuals, 1200.0);
    QVERIFY(!findings.empty());
    QCOMPARE(findings.front().kind, std::string("unbalance"));
    qInfo("%s", findings.front().evidence.c_str());
    QVERIFY2(findings.front().evidence.find("the phase change is the evidence") !=
               std::string::npos,
             findings.front().evidence.c_str());

    ResidualMonitor magnitudes(probes, orders, true);
    magnitudes.learn({ reference }, { twin });
    QVERIFY(residualFindings(magnitudes.evaluate(movedLog, twin), 1200.0).empty());
  }

  void phaseDifferenceWrapsAround()
  {
    // Lags 1 deg (measured) against 359 deg (twin) differ by +2 deg, not -358; 181 against
    // 1 by 180 (the (-180, 180] convention). Amplitudes 10 um, above the 2 um floor.
    ResidualMonitor monitor({ "X1" }, { 1 });
    auto lag = [](double deg) { return std::polar(10e-6, -deg * kPi / 180.0); };
    NxRecord m, t;
    m.value = { { lag(1.0) } };
    t.value = { { lag(359.0) } };
    auto r = monitor.evaluate(m, t).front();
    QVERIFY(std::abs(r.phaseDifferenceDeg - 2.0) < 1e-9);
    QVERIFY(std::abs(r.measuredPhaseDeg - 1.0) < 1e-9 && std::abs(r.twinPhaseDeg - 359.0) < 1e-9);
    QVERIFY(!r.phaseExceeded); // 2 deg against the unlearned 30 deg
    m.value = { { lag(181.0) } };
    t.value = { { lag(1.0) } };
    r = monitor.evaluate(m, t).front();
    QVERIFY(std::abs(r.phaseDifferenceDeg - 180.0) < 1e-9);
    QVERIFY(r.phaseExceeded);
    // Below the amplitude floor the phase is not compared.
    m.value = { { std::polar(1e-6, 2.0) } };
    r = monitor.evaluate(m, t).front();
    QVERIFY(!r.phaseValid && !r.phaseExceeded);
  }

  void rejectsMismatchedRecords()
  {
    ResidualMonitor monitor({ "X1", "Y1" }, { 1 });
    NxRecord r;
    r.value = { { 1.0 } };
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, monitor.evaluate(r, r));
  }
};

QTEST_GUILESS_MAIN(ResidualMonitorTest)
#include "ResidualMonitorTest.moc"
