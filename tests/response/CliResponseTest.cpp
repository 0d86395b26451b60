/// rotortwin-cli unbalance and simulate, run as a separate process (QProcess).
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

using namespace rotortwin;

namespace
{
struct Run
{
  int exitCode = -1;
  QByteArray out, err;
};

Run cli(const QStringList& args)
{
  QProcess p;
  p.start(QStringLiteral(ROTORTWIN_CLI), args);
  Run r;
  if (!p.waitForFinished(120000))
  {
    p.kill();
    return r;
  }
  r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

QString modelArg(const char* name)
{
  return QString::fromStdString(test::modelPath(name));
}
} // namespace

class CliResponseTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// `unbalance --json` on the shipped two-disk model: refined grid (more rows than asked, each
  /// with amplitude_m >= 0 and phase_deg in [0, 360)), and its numbers equal the library's
  /// (1e-9 relative: same computation, printed with full precision by nlohmann::json);
  /// --no-refine gives exactly the requested speeds.
  void unbalanceJson()
  {
    const Run r = cli(
      { "unbalance", modelArg("rk4-two-disk.rotor.json"), "--speeds-rpm", "0:4000:41", "--json" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto j = nlohmann::json::parse(r.out.toStdString());
    const auto& rows = j["orders"][0]["speeds"];
    QVERIFY(rows.size() > 41);
    for (const auto& row : rows)
      for (const auto& p : row["probes"])
      {
        QVERIFY(p["amplitude_m"].get<double>() >= 0.0);
        QVERIFY(p["phase_deg"].get<double>() >= 0.0 && p["phase_deg"].get<double>() < 360.0);
      }
    QVERIFY(!j["orders"][0]["peaks"].empty());

    const auto rotor = model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
    const sim::RotorAssembler assembler(rotor);
    const sim::UnbalanceResponse lib(assembler, sim::unbalanceLoads(rotor), 4000.0);
    const auto sweep = lib.sweep({ 1200.0 }).front();
    bool found = false;
    for (const auto& row : rows)
      if (std::abs(row["speed_rpm"].get<double>() - 1200.0) < 1e-9)
      {
        found = true;
        RT_COMPARE_REL(row["probes"][0]["amplitude_m"].get<double>(), sweep.amplitudeM(0, 0), 1e-9);
      }
    QVERIFY(found);

    const Run plain = cli({ "unbalance",
                            modelArg("rk4-two-disk.rotor.json"),
                            "--speeds-rpm",
                            "0:4000:41",
                            "--json",
                            "--no-refine" });
    QCOMPARE(plain.exitCode, 0);
    QCOMPARE(nlohmann::json::parse(plain.out.toStdString())["orders"][0]["speeds"].size(),
             std::size_t(41));
    // The readable table works too.
    const Run table =
      cli({ "unbalance", modelArg("rk4-thesis.rotor.json"), "--speeds-rpm", "0:3000:7" });
    QCOMPARE(table.exitCode, 0);
    QVERIFY(table.out.contains("peaks:"));
  }

  /// `simulate` writes the CSV (header with units, rate x duration + 1 rows); its --json 1x
  /// amplitude at X1 (last whole revolutions of the second half) equals the steady unbalance
  /// response within 1 % (the transient of the 27 Hz mode, zeta ~ 0.04, has decayed to 1e-3).
  void simulateCsvAndSummary()
  {
    QTemporaryDir dir;
    const QString out = dir.filePath("run.csv");
    const Run r = cli({ "simulate",
                        modelArg("rk4-two-disk.rotor.json"),
                        "--speed-rpm",
                        "1200",
                        "--duration",
                        "2",
                        "--rate",
                        "5000",
                        "--out",
                        out,
                        "--json" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    std::ifstream in(out.toStdString());
    std::string header;
    std::getline(in, header);
    QCOMPARE(QString::fromStdString(header), QString("t [s],X1 [m],Y1 [m],X2 [m],Y2 [m]"));
    int lines = 0;
    for (std::string line; std::getline(in, line);)
      ++lines;
    QCOMPARE(lines, 10001);
    const auto j = nlohmann::json::parse(r.out.toStdString());
    const auto rotor = model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
    const sim::RotorAssembler assembler(rotor);
    sim::UnbalanceResponseOptions o;
    o.reduced = false;
    o.refine = false;
    const auto sweep = sim::UnbalanceResponse(assembler, sim::unbalanceLoads(rotor), 1200.0, o)
                         .sweep({ 1200.0 })
                         .front();
    RT_COMPARE_REL(j["probes"][0]["amplitude_m"].get<double>(), sweep.amplitudeM(0, 0), 0.01);
    const double dphi = std::abs(
      std::fmod(j["probes"][0]["phase_deg"].get<double>() - sweep.phaseDeg(0, 0) + 540.0, 360.0) -
      180.0);
    QVERIFY2(dphi < 1.0, qPrintable(QString("phase differs by %1 deg").arg(dphi)));
  }

  /// --speed-control adds the speed and torque columns and reports the gains.
  void simulateWithSpeedControl()
  {
    QTemporaryDir dir;
    const QString out = dir.filePath("sc.csv");
    const Run r = cli({ "simulate",
                        modelArg("rk4-two-disk.rotor.json"),
                        "--speed-rpm",
                        "1500",
                        "--start-rpm",
                        "1400",
                        "--duration",
                        "1",
                        "--rate",
                        "2000",
                        "--out",
                        out,
                        "--speed-control",
                        "--json" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    std::ifstream in(out.toStdString());
    std::string header;
    std::getline(in, header);
    QVERIFY(QString::fromStdString(header).endsWith(
      "shaft speed [rpm],motor speed [rpm],motor torque [N m]"));
    const auto j = nlohmann::json::parse(r.out.toStdString());
    QVERIFY(j["speed_control"]["kp_nms_per_rad"].get<double>() > 0);
    QVERIFY(std::abs(j["speed_control"]["final_speed_rpm"].get<double>() - 1500.0) < 50.0);
  }

  /// Found by hand-made bad inputs (issue 13): simulate --out x.wav wrote CSV text into x.wav.
  /// A name that does not end in .csv is now refused before the run, and nothing is written.
  void simulateRefusesAnOutputThatIsNotCsv()
  {
    QTemporaryDir dir;
    const QString wav = dir.filePath("x.wav");
    const Run r = cli({ "simulate",
                        modelArg("rk4-two-disk.rotor.json"),
                        "--speed-rpm",
                        "600",
                        "--duration",
                        "0.1",
                        "--rate",
                        "1000",
                        "--out",
                        wav });
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("x.wav") && r.err.contains(".csv"), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(wav));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);
  }

  /// Errors: stderr and a non-zero exit; an existing output file survives a failed run.
  void errorsAreReported()
  {
    QTemporaryDir dir;
    const QString out = dir.filePath("keep.csv");
    {
      std::ofstream f(out.toStdString());
      f << "keep\n";
    }
    const Run missing = cli({ "simulate",
                              dir.filePath("nope.rotor.json"),
                              "--speed-rpm",
                              "100",
                              "--duration",
                              "1",
                              "--rate",
                              "100",
                              "--out",
                              out });
    QVERIFY(missing.exitCode != 0);
    QVERIFY(missing.err.contains("nope.rotor.json"));
    std::ifstream in(out.toStdString());
    std::string line;
    std::getline(in, line);
    QCOMPARE(QString::fromStdString(line), QString("keep"));

    const Run badRange =
      cli({ "unbalance", modelArg("rk4-two-disk.rotor.json"), "--speeds-rpm", "a:b" });
    QCOMPARE(badRange.exitCode, 2);
    QVERIFY(badRange.err.contains("--speeds-rpm"));
    const Run badRate = cli({ "simulate",
                              modelArg("rk4-two-disk.rotor.json"),
                              "--speed-rpm",
                              "100",
                              "--duration",
                              "1",
                              "--rate",
                              "-5",
                              "--out",
                              out });
    QCOMPARE(badRate.exitCode, 2);
    const Run badDir = cli({ "simulate",
                             modelArg("rk4-two-disk.rotor.json"),
                             "--speed-rpm",
                             "100",
                             "--duration",
                             "0.1",
                             "--rate",
                             "100",
                             "--out",
                             dir.filePath("no/such/dir/x.csv") });
    QCOMPARE(badDir.exitCode, 1);
    QVERIFY(badDir.err.contains("x.csv"));
  }
};

QTEST_GUILESS_MAIN(CliResponseTest)
#include "CliResponseTest.moc"
