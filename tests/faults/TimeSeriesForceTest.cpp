/// Force input from a time series (sim/faults/TimeSeriesForce.h): a sine written to a CSV and
/// read back through src/io drives the same response as the analytic harmonic force
/// (sim::HarmonicLoad); a step settles at the static deflection K^-1 F of the closed-form
/// Jeffcott shaft; bad series are refused with their source named.
#include "DampedJeffcott.h"
#include "TestSupport.h"

#include "io/RigLogReader.h"
#include "sim/HarmonicLoad.h"
#include "sim/ResponseSystem.h"
#include "sim/RotorAssembler.h"
#include "sim/TimeResponse.h"
#include "sim/UnbalanceResponse.h"
#include "sim/faults/TimeSeriesForce.h"

#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace rotortwin;
using namespace rotortwin::sim;
using namespace rotortwin::sim::faults;

namespace
{
constexpr double kPi = 3.14159265358979323846;

template<typename F>
std::string writeCsv(const QTemporaryDir& dir, const char* name, double rate, int n, F force)
{
  const std::string path = dir.filePath(name).toStdString();
  std::ofstream out(path);
  out << "t [s],F [N]\n";
  char line[80];
  for (int k = 0; k < n; ++k)
  {
    std::snprintf(line, sizeof line, "%.9g,%.12g\n", k / rate, force(k / rate));
    out << line;
  }
  return path;
}

TimeSeriesForce seriesOf(const std::string& path, double positionM, double angleDeg)
{
  const io::RigLog log = io::readRigLog(path);
  const io::Channel* ch = log.find("F");
  if (ch == nullptr || ch->unit != "N")
    throw std::runtime_error("test CSV: no channel F in N");
  return TimeSeriesForce::alongAngle(
    path + ", channel 'F'",
    positionM,
    TimeSeriesForce::uniformTimes(ch->samples.size(), ch->sampleRateHz),
    ch->samples,
    angleDeg);
}

template<typename Fn>
void expectThrowNaming(Fn fn, const std::string& text)
{
  try
  {
    fn();
    QFAIL(qPrintable(QString::fromStdString("no exception; expected one naming " + text)));
  }
  catch (const std::invalid_argument& e)
  {
    QVERIFY2(std::string(e.what()).find(text) != std::string::npos, e.what());
  }
}
} // namespace

class TimeSeriesForceTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void sineFromFileMatchesHarmonicLoad()
  {
    // f_x(t) = 5 N cos(Omega t + 30 deg) at the disk, Omega = 1200 rpm (20 Hz), as samples at
    // 10 kHz in a CSV, against HarmonicLoad{FixedX, order 1, 5 N, 30 deg} through
    // harmonicTimeForcing. Same full system, Newmark with h = 1/8000 s (not a multiple of the
    // file's 1e-4 s, so the series is interpolated between samples), from rest, 0.5 s.
    // Tolerance: 1e-4 of the peak response; the linear interpolation error of a 20 Hz sine at
    // 10 kHz is (w dt)^2 / 8 = 2e-5 of its amplitude (and the CSV keeps 12 digits).
    QTemporaryDir dir;
    const double omega = 1200.0 * kPi / 30.0;
    const std::string path = writeCsv(
      dir, "sine.csv", 1e4, 5001, [&](double t) { return 5.0 * std::cos(omega * t + kPi / 6); });
    const model::Rotor rotor = test::DampedJeffcott::rotor();
    const RotorAssembler a(rotor);
    ForcedRunOptions o;
    o.speedRpm = 1200.0;
    o.durationS = 0.5;
    o.sampleRateHz = 4000.0;
    o.substeps = 2;
    o.modeCount = 0;
    o.includeUnbalance = false;
    const RotorSimulation fromFile = simulateWithForces(a, { seriesOf(path, 0.25, 0.0) }, o);

    HarmonicLoad load;
    load.name = "analytic";
    load.positionM = 0.25;
    load.pattern = LoadPattern::FixedX;
    load.amplitude = 5.0;
    load.phaseDeg = 30.0;
    const ResponseSystem system = ResponseSystem::fromAssembler(a);
    const auto forcing =
      assembleForcing({ load }, system.size(), [&](double z, Dof d) { return a.dofAt(z, d); });
    const TimeResponse response(system, omega, probeRows(a, nullptr));
    TimeResponseOptions to;
    to.method = TimeIntegration::Newmark;
    to.substeps = 2;
    const TimeSignals ref = response.run(harmonicTimeForcing(forcing, omega), 0.5, 4000.0, to);
    QCOMPARE(fromFile.traces.values.rows(), ref.values.rows());
    const double peak = ref.values.cwiseAbs().maxCoeff();
    QVERIFY(peak > 1e-5); // 5 N on ~3e-5 m/N, amplified: a response to compare
    const double diff = (fromFile.traces.values - ref.values).cwiseAbs().maxCoeff();
    qInfo("sine from file vs HarmonicLoad: max difference %.3g m, peak %.3g m (ratio %.2g)",
          diff,
          peak,
          diff / peak);
    QVERIFY2(diff <= 1e-4 * peak,
             qPrintable(QString("max difference %1 m against peak %2 m").arg(diff).arg(peak)));
  }

  void stepSettlesAtStaticDeflection()
  {
    // A 10 N step along +y (angle 90 deg) at the disk from t = 0, at rest, no unbalance, the
    // default reduced basis (modes plus static corrections) and the exact state-space
    // integrator: after 3 s (damping ratio ~0.02 at ~28 Hz, the transient is down to ~1e-4)
    // the mean of the last 0.5 s at probe Y is K^-1 F = F times the closed-form flexibility
    // (DampedJeffcott.h). Tolerance 1e-3 relative; X stays below 1e-3 of it.
    QTemporaryDir dir;
    const std::string path = writeCsv(dir, "step.csv", 1000.0, 3001, [](double) { return 10.0; });
    const model::Rotor rotor = test::DampedJeffcott::rotor();
    const RotorAssembler a(rotor);
    ForcedRunOptions o;
    o.speedRpm = 600.0;
    o.durationS = 3.0;
    o.sampleRateHz = 1000.0;
    o.method = TimeIntegration::StateSpace;
    o.includeUnbalance = false;
    const RotorSimulation run = simulateWithForces(a, { seriesOf(path, 0.25, 90.0) }, o);
    QVERIFY(run.basisSize > 0);
    const Eigen::Index tail = 500;
    const Eigen::Index rows = run.traces.values.rows();
    const double meanY = run.traces.values.col(1).tail(tail).mean();
    const double meanX = run.traces.values.col(0).tail(tail).mean();
    const double expected = 10.0 * test::DampedJeffcott::flexibilityMPerN();
    qInfo("step: mean Y %.6g m, closed form %.6g m (rel %.2g), basis %d",
          meanY,
          expected,
          meanY / expected - 1.0,
          static_cast<int>(run.basisSize));
    RT_COMPARE_REL(meanY, expected, 1e-3);
    QVERIFY(std::abs(meanX) < 1e-3 * expected);
    QVERIFY(rows == 3001);
  }

  void gravityIsTheWeight()
  {
    // Gravity alone (f_g = -g M u_y): the disk settles at -m g times the flexibility (the
    // shaft's own mass is 4e-5 kg: negligible). Full system, Newmark, 3 s. Tolerance 1e-3.
    const model::Rotor rotor = test::DampedJeffcott::rotor();
    const RotorAssembler a(rotor);
    const Eigen::VectorXd fg = gravityLoad(a, 9.81);
    double total = 0.0;
    for (std::size_t k = 0; k < a.layout().nodeCount; ++k)
      total += fg(static_cast<Eigen::Index>(a.layout().index(k, Dof::Y)));
    RT_COMPARE_REL(total, -9.81 * (1.0 + 1.0 * kPi * 0.25 * 1e-4 * 0.5), 1e-9);
    ForcedRunOptions o;
    o.speedRpm = 0.0;
    o.durationS = 3.0;
    o.sampleRateHz = 1000.0;
    o.modeCount = 0;
    o.includeUnbalance = false;
    o.gravity = true;
    o.gravityMPerS2 = 9.81;
    const RotorSimulation run = simulateWithForces(a, {}, o);
    RT_COMPARE_REL(run.traces.values.col(1).tail(500).mean(),
                   -9.81 * test::DampedJeffcott::flexibilityMPerN(),
                   1e-3);
  }

  void refusesBadSeriesNamingTheSource()
  {
    const std::string src = "rig7.csv, channel 'F1'";
    expectThrowNaming(
      [&] {
        TimeSeriesForce(src, 0.25, { 0.0, 1e-3, 2e-3 }, { 1.0, NAN, 1.0 }, { 0, 0, 0 });
      },
      "rig7.csv, channel 'F1': sample 1");
    expectThrowNaming(
      [&] {
        TimeSeriesForce(src, 0.25, { 0.0, 2e-3, 1e-3 }, { 1, 1, 1 }, { 0, 0, 0 });
      },
      "rig7.csv, channel 'F1': time is not increasing at sample 2");
    expectThrowNaming([&] { TimeSeriesForce(src, 0.25, { 0.0 }, { 1 }, { 0 }); },
                      "rig7.csv, channel 'F1'");
    // A 0.1 s file (100 samples at 1 kHz) against a 0.5 s run.
    const model::Rotor rotor = test::DampedJeffcott::rotor();
    const RotorAssembler a(rotor);
    const TimeSeriesForce shortSeries = TimeSeriesForce::alongAngle(
      src, 0.25, TimeSeriesForce::uniformTimes(100, 1000.0), std::vector<double>(100, 1.0), 0.0);
    QCOMPARE(shortSeries.coveredS(), 0.1);
    ForcedRunOptions o;
    o.durationS = 0.5;
    expectThrowNaming([&] { simulateWithForces(a, { shortSeries }, o); },
                      "rig7.csv, channel 'F1': the force data cover 0.1 s, shorter than the run");
    // Exactly covered: 0.1 s run on 100 samples at 1 kHz is accepted.
    o.durationS = 0.1;
    o.modeCount = 0;
    QCOMPARE(simulateWithForces(a, { shortSeries }, o).traces.values.rows(), Eigen::Index(101));
    // A position without a node.
    const TimeSeriesForce offNode = TimeSeriesForce::alongAngle(
      src, 0.2501, TimeSeriesForce::uniformTimes(200, 1000.0), std::vector<double>(200, 1.0), 0);
    expectThrowNaming([&] { simulateWithForces(a, { offNode }, o); },
                      "rig7.csv, channel 'F1': no node at z = 0.2501");
  }

  void interpolatesLinearly()
  {
    // Between samples the force is linear (first-order hold): midpoints are the mean of the
    // neighbours exactly (to round-off), asked in any order.
    const TimeSeriesForce s("unit", 0.0, { 1.0, 1.5, 2.5 }, { 0.0, 1.0, -1.0 }, { 2.0, 0.0, 4.0 });
    QCOMPARE(s.coveredS(), 2.5);
    QVERIFY(std::abs(s.at(1.0).x() - 0.0) < 1e-15);
    QVERIFY(std::abs(s.at(0.25).x() - 0.5) < 1e-15);
    QVERIFY(std::abs(s.at(0.25).y() - 1.0) < 1e-15);
    QVERIFY(std::abs(s.at(2.5).y() - 4.0) < 1e-15); // held for one interval past the end
    QVERIFY(std::abs(s.at(0.0).y() - 2.0) < 1e-15);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, s.at(2.6));
  }
};

QTEST_GUILESS_MAIN(TimeSeriesForceTest)
#include "TimeSeriesForceTest.moc"
