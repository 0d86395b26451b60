/// The live twin through both front ends on the same replay gives the same per-revolution
/// numbers (issue 14): rotortwin-cli live (in a process, --batch 1 --json: one line per
/// revolution) and the workbench's code path (the Live panel's LiveSessionWorker with the
/// panel's replay factory, its per-revolution hook) on the shipped sample
/// (models/rk4-thesis-simulated-sample.csv: a `rotortwin-cli simulate` run of the RK 4 thesis
/// model at 1200 rpm, 3 s, six probes and a keyphasor) with the rk4-thesis model and 1 s of
/// learning. Compared per revolution: its index, the speed, the 1X amplitude and phase of every
/// probe, and the estimated unbalance of every disk plane (magnitude, angle, standard deviation).
/// Tolerance 1e-9 relative (1e-9 deg for angles): both make the same library calls
/// (twin::LiveTwinStream) on the same samples; the CLI's JSON prints 17 significant digits.
/// The external reference: the run was simulated at 1200 rpm with a keyphasor that steps between
/// samples (2560 Hz: 128 samples a revolution), so each revolution measures 128 +- 1 samples
/// (1200 rpm within 1200/127 - 1200 = 9.45 rpm) and their mean 1200 rpm within 0.5 rpm.
#include "CliRun.h"
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "signal/OrderTracking.h"
#include "twin/LiveTwinStream.h"
#include "workbench/LiveSessionWorker.h"

#include <nlohmann/json.hpp>

#include <QtTest>

#include <mutex>

using namespace rotortwin;

namespace
{
const QString kCli = QStringLiteral(ROTORTWIN_CLI_PATH);
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kSample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");

struct ProbeNumbers
{
  std::string name;
  double amplitudeM = 0.0, phaseDeg = 0.0;
};
struct PlaneNumbers
{
  std::string name;
  double gmm = 0.0, angleDeg = 0.0, stdGmm = 0.0;
};
struct RevolutionNumbers
{
  std::uint64_t index = 0;
  double speedRpm = 0.0;
  std::vector<ProbeNumbers> probes;
  std::vector<PlaneNumbers> planes;
};

void compareAngles(double a, double b, double tolDeg)
{
  double d = std::fmod(std::abs(a - b), 360.0);
  d = std::min(d, 360.0 - d);
  QVERIFY2(d <= tolDeg,
           qPrintable(QStringLiteral("%1 vs %2 deg").arg(a, 0, 'g', 17).arg(b, 0, 'g', 17)));
}
} // namespace

class LiveFrontEndsAgreeTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void perRevolutionNumbersAreTheSameInBoth()
  {
    // The CLI.
    const test::CliRun r =
      test::runCli(kCli,
                   { QStringLiteral("live"),
                     kModel,
                     QStringLiteral("--source"),
                     QStringLiteral("replay:") + kSample + QStringLiteral(",speed=max"),
                     QStringLiteral("--batch"),
                     QStringLiteral("1"),
                     QStringLiteral("--learn-s"),
                     QStringLiteral("1"),
                     QStringLiteral("--json") });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    std::vector<RevolutionNumbers> cli;
    for (const QByteArray& line : r.out.split('\n'))
    {
      if (line.trimmed().isEmpty())
        continue;
      const auto j = nlohmann::json::parse(line.toStdString());
      if (j.at("type") != "revolutions")
        continue;
      QCOMPARE(j.at("revolutions").get<int>(), 1);
      RevolutionNumbers n;
      n.index = j.at("first_revolution").get<std::uint64_t>();
      n.speedRpm = j.at("speed_rpm").get<double>();
      for (const auto& p : j.at("probes"))
        n.probes.push_back({ p.at("name").get<std::string>(),
                             p.at("amplitude_m").get<double>(),
                             p.at("phase_deg").get<double>() });
      QVERIFY(j.contains("tracking"));
      for (const auto& p : j.at("tracking").at("planes"))
        n.planes.push_back({ p.at("name").get<std::string>(),
                             p.at("unbalance_g_mm").get<double>(),
                             p.at("angle_deg").get<double>(),
                             p.at("std_g_mm").get<double>() });
      cli.push_back(std::move(n));
    }

    // The workbench: the Live panel's worker, with the panel's replay factory, as fast as it
    // goes (the CLI's speed=max).
    std::mutex mutex;
    std::vector<RevolutionNumbers> gui;
    workbench::LiveSessionSettings settings;
    settings.learningS = 1.0;
    settings.onRevolution = [&](const twin::LiveStreamRevolution& rev)
    {
      RevolutionNumbers n;
      const auto& v = rev.revolution.vectors;
      n.index = v.index;
      n.speedRpm = v.speedRpm;
      for (std::size_t p = 0; p < v.probes.size(); ++p)
        n.probes.push_back({ v.probes[p], std::abs(v.oneX[p]), signal::phaseLagDegOf(v.oneX[p]) });
      if (rev.tracked)
        for (const auto& pl : rev.tracked->planes)
          n.planes.push_back({ pl.plane, pl.magnitudeKgM * 1e6, pl.angleDeg, pl.stdKgM * 1e6 });
      std::lock_guard lock(mutex);
      gui.push_back(std::move(n));
    };
    workbench::LiveSessionWorker worker(model::readModelFile(kModel.toStdString()),
                                        workbench::LiveSessionWorker::replayFactory(kSample, 0.0),
                                        settings);
    worker.start();
    QTRY_VERIFY_WITH_TIMEOUT(worker.isFinished(), 120000);

    std::lock_guard lock(mutex);
    // 3 s at 1200 rpm: about 60 revolutions (the first pulse opens the first one).
    QVERIFY2(cli.size() >= 55, qPrintable(QString::number(cli.size())));
    QCOMPARE(gui.size(), cli.size());
    double speedSum = 0.0;
    for (std::size_t k = 0; k < cli.size(); ++k)
    {
      const auto& c = cli[k];
      const auto& g = gui[k];
      QCOMPARE(g.index, c.index);
      RT_COMPARE_REL(g.speedRpm, c.speedRpm, 1e-9);
      QVERIFY2(std::abs(c.speedRpm - 1200.0) < 9.5, qPrintable(QString::number(c.speedRpm)));
      speedSum += c.speedRpm;
      QCOMPARE(g.probes.size(), c.probes.size());
      QCOMPARE(c.probes.size(), std::size_t(6));
      for (std::size_t p = 0; p < c.probes.size(); ++p)
      {
        QCOMPARE(g.probes[p].name, c.probes[p].name);
        RT_COMPARE_REL(g.probes[p].amplitudeM, c.probes[p].amplitudeM, 1e-9);
        compareAngles(g.probes[p].phaseDeg, c.probes[p].phaseDeg, 1e-9);
      }
      QCOMPARE(g.planes.size(), c.planes.size());
      QCOMPARE(c.planes.size(), std::size_t(3)); // D1, D2, D3
      for (std::size_t p = 0; p < c.planes.size(); ++p)
      {
        QCOMPARE(g.planes[p].name, c.planes[p].name);
        RT_COMPARE_REL(g.planes[p].gmm, c.planes[p].gmm, 1e-9);
        RT_COMPARE_REL(g.planes[p].stdGmm, c.planes[p].stdGmm, 1e-9);
        compareAngles(g.planes[p].angleDeg, c.planes[p].angleDeg, 1e-9);
      }
    }
    const double meanRpm = speedSum / static_cast<double>(cli.size());
    QVERIFY2(std::abs(meanRpm - 1200.0) < 0.5, qPrintable(QString::number(meanRpm)));
  }
};

QTEST_GUILESS_MAIN(LiveFrontEndsAgreeTest)
#include "LiveFrontEndsAgreeTest.moc"
