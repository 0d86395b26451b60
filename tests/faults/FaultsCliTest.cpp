/// The fault commands of rotortwin-cli through QProcess: sweep with shards and merge (the merged
/// file must equal the unsharded one byte for byte), identify-faults on vectors simulated by
/// the library, update never overwriting its input, and clear errors for bad input.
#include "CliRun.h"
#include "TestSupport.h"

#include "model/MeasurementReference.h"
#include "model/ModelFile.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

using namespace rotortwin;

namespace
{
using Run = test::CliRun;

Run cli(const QStringList& args)
{
  return test::runCli(ROTORTWIN_CLI, args);
}

std::string slurp(const QString& path)
{
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const QString kModel = QString::fromStdString(test::modelPath("rk4-thesis.rotor.json"));
} // namespace

class FaultsCliTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  /// fit-runup --out names the run-up it was fitted to in the written model's `measurements`
  /// (docs/model-format.md): relative to the written file when the table lies beside it or one
  /// folder up, with the mapping it was read with and the fitted runout of the probe.
  void fitRunUpNamesItsMeasurementInTheFittedModel()
  {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("data")));
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("models")));
    const QString table = dir.filePath(QStringLiteral("data/runup.csv"));
    QVERIFY(QFile::copy(
      QString::fromStdString(test::dataPath("real/rk4-unbalance-campaign/runup_bode.csv")), table));
    const QString out = dir.filePath(QStringLiteral("models/fitted.rotor.json"));
    const auto r =
      test::runCli(QStringLiteral(ROTORTWIN_CLI),
                   { QStringLiteral("fit-runup"),
                     QString::fromStdString(test::modelPath("rk4-two-disk.rotor.json")),
                     table,
                     QStringLiteral("--from-rpm"),
                     QStringLiteral("1037"),
                     QStringLiteral("--to-rpm"),
                     QStringLiteral("2610"),
                     QStringLiteral("--iterations"),
                     QStringLiteral("2"),
                     QStringLiteral("--out"),
                     out });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto refs = model::readMeasurementReferences(out.toStdString());
    QCOMPARE(refs.size(), std::size_t(1));
    QCOMPARE(refs[0].vectorsPath, std::string("../data/runup.csv"));
    QCOMPARE(refs[0].mapping, std::string("rk4-campaign-runup"));
    QCOMPARE(refs[0].runout1x.size(), std::size_t(1));
    QCOMPARE(refs[0].runout1x[0].probe, std::string("X1"));
    QVERIFY(refs[0].runout1x[0].amplitudeM > 0.0);
    // Written far from the table (three folders up from the written file): the path is absolute.
    QTemporaryDir other;
    QVERIFY(QDir(other.path()).mkpath(QStringLiteral("a/b")));
    const QString far = other.filePath(QStringLiteral("a/b/fitted.rotor.json"));
    const auto r2 =
      test::runCli(QStringLiteral(ROTORTWIN_CLI),
                   { QStringLiteral("fit-runup"),
                     QString::fromStdString(test::modelPath("rk4-two-disk.rotor.json")),
                     table,
                     QStringLiteral("--iterations"),
                     QStringLiteral("1"),
                     QStringLiteral("--out"),
                     far });
    QVERIFY2(r2.exitCode == 0, r2.err.constData());
    const auto farRefs = model::readMeasurementReferences(far.toStdString());
    QCOMPARE(farRefs.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(farRefs[0].vectorsPath), QFileInfo(table).absoluteFilePath());
  }

  void sweepShardsMergeByteIdentical()
  {
    QTemporaryDir dir;
    const QString whole = dir.filePath("whole.json");
    Run r = cli({ "sweep", kModel, "--case", "all", "--measured", "digest", "--out", whole });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QStringList shards;
    for (int k = 1; k <= 3; ++k)
    {
      const QString s = dir.filePath(QString("s%1.json").arg(k));
      r = cli({ "sweep",
                kModel,
                "--case",
                "all",
                "--measured",
                "digest",
                "--shard",
                QString("%1/3").arg(k),
                "--out",
                s });
      QVERIFY2(r.exitCode == 0, r.err.constData());
      shards << s;
    }
    const QString merged = dir.filePath("merged.json");
    r = cli(QStringList{ "merge" } + shards + QStringList{ "--out", merged });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(slurp(merged), slurp(whole));
    const auto j = nlohmann::json::parse(slurp(whole));
    QCOMPARE(j.at("tornado").size(), std::size_t(5));
    // A missing shard is named.
    r = cli({ "merge", shards[0], shards[1], "--out", dir.filePath("bad.json") });
    QVERIFY(r.exitCode != 0);
    QVERIFY(r.err.contains("missing"));
  }

  /// Found by hand-made bad inputs (issue 13): the side files (--vectors, --spec, --case,
  /// --measured) printed the JSON library's raw "[json.exception...]" text. Each error now
  /// names the file and the JSON pointer in plain words.
  void sideFileErrorsNameTheFileAndThePointer_data()
  {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("vectors: text for a number")
      << QStringList{ "identify-faults", kModel, "--vectors", "@" }
      << R"({"vectors": [{"speed_rpm": "fast", "probe": "X1", "amplitude_m": 1e-5}]})"
      << "/vectors/0/speed_rpm: must be a number, not a string";
    QTest::newRow("vectors: number overflow")
      << QStringList{ "identify-faults", kModel, "--vectors", "@" } << R"({"vectors": 1e400})"
      << "the number 1e400 is too large";
    QTest::newRow("spec: missing key")
      << QStringList{ "montecarlo", kModel, "--spec", "@", "--samples", "2" } << R"({})"
      << "missing key \"speeds_rpm\" at the top level";
    QTest::newRow("case: missing paths")
      << QStringList{ "sweep", kModel, "--case", "@", "--measured", "digest" }
      << R"({"cases": [{"name": "a"}]})"
      << "/cases/0: missing key \"paths\"";
    QTest::newRow("measured: wrong type")
      << QStringList{ "sweep", kModel, "--case", "LC1", "--measured", "@" }
      << R"({"speed_rpm": true, "amplitudes_m": {}})"
      << "/speed_rpm: must be a number, not true or false";
  }

  void sideFileErrorsNameTheFileAndThePointer()
  {
    QFETCH(QStringList, args);
    QFETCH(QString, text);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString file = dir.filePath("side.json");
    std::ofstream(file.toStdString()) << text.toStdString();
    args.replaceInStrings(QStringLiteral("@"), file);
    const Run r = cli(args);
    QVERIFY(r.exitCode != 0);
    QVERIFY2(r.err.contains(file.toUtf8()), r.err.constData());
    QVERIFY2(r.err.contains(expected.toUtf8()), r.err.constData());
    QVERIFY2(!r.err.contains("json.exception"), r.err.constData());
  }

  /// Found by hand-made bad inputs: a failed write printed "cannot replace the file: Success" and
  /// left a temporary file. Now the system's reason, and nothing left beside the target.
  void failedWriteGivesTheReasonAndLeavesNothing()
  {
    QTemporaryDir dir;
    const QString blocked = dir.filePath("out.json");
    QVERIFY(QDir(dir.path()).mkdir("out.json"));
    QFile inside(blocked + "/keep.txt");
    QVERIFY(inside.open(QIODevice::WriteOnly));
    inside.write("keep\n");
    inside.close();
    const Run r =
      cli({ "sweep", kModel, "--case", "LC1", "--measured", "digest", "--out", blocked });
    QVERIFY(r.exitCode != 0);
    QVERIFY2(r.err.contains("cannot replace the file: Is a directory"), r.err.constData());
    QVERIFY2(!r.err.contains("Success"), r.err.constData());
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
             QStringList{ "out.json" });
  }

  void identifyFaultsFindsTheUnbalance()
  {
    // 25 g mm at 30 deg on disk D2 (the model's own nominal unbalance replaced), 1x vectors at
    // three speeds from the library's steady-state solve: the CLI reports it at D2, within 5 %.
    model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    rotor.unbalances = { { "u", rotor.disks[1].positionM, 25e-6, 30.0 } };
    sim::RotorAssembler a(rotor);
    nlohmann::json vectors = nlohmann::json::array();
    for (double rpm : { 900.0, 1500.0, 2100.0 })
    {
      const Eigen::VectorXcd r = sim::unbalanceProbePhasors(a, rpm);
      for (Eigen::Index p = 0; p < r.size(); ++p)
        vectors.push_back({ { "speed_rpm", rpm },
                            { "order", 1 },
                            { "probe", rotor.probes[static_cast<std::size_t>(p)].name },
                            { "amplitude_m", std::abs(r(p)) },
                            { "phase_deg", -std::arg(r(p)) * 180.0 / 3.14159265358979323846 } });
    }
    QTemporaryDir dir;
    const QString vf = dir.filePath("vectors.json");
    std::ofstream(vf.toStdString()) << nlohmann::json{ { "vectors", vectors } }.dump();
    const Run r = cli({ "identify-faults", kModel, "--vectors", vf, "--method", "both", "--json" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto j = nlohmann::json::parse(r.out.toStdString());
    const auto& ls = j.at("identifications").at(0);
    QCOMPARE(ls.at("method").get<std::string>(), std::string("least-squares"));
    QCOMPARE(ls.at("best").at("position_m").get<double>(), rotor.disks[1].positionM);
    RT_COMPARE_REL(ls.at("best").at("unbalance_g_mm").get<double>(), 25.0, 0.05);
    QVERIFY(!j.at("findings").empty());
    QCOMPARE(j.at("findings").at(0).at("kind").get<std::string>(), std::string("unbalance"));
  }

  void identifyFaultsFindsTwoUnbalances()
  {
    // 20 g mm at 60 deg on D1 and 15 g mm at 200 deg on D3, 1x vectors at seven speeds to
    // 6000 rpm from the library's steady-state solve with 1 % complex noise (seeded).
    // `--faults auto --json` must report two faults, at the two disks, within 5 %, with the
    // F-test calling for the second; `--faults 3` is a usage error.
    model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    rotor.unbalances = { { "u1", rotor.disks[0].positionM, 20e-6, 60.0 },
                         { "u3", rotor.disks[2].positionM, 15e-6, 200.0 } };
    sim::RotorAssembler a(rotor);
    std::mt19937 rng(21);
    std::normal_distribution<double> gauss(0.0, 0.01);
    nlohmann::json vectors = nlohmann::json::array();
    for (double rpm : { 900.0, 1500.0, 1800.0, 2400.0, 3600.0, 4800.0, 6000.0 })
    {
      const Eigen::VectorXcd r = sim::unbalanceProbePhasors(a, rpm);
      for (Eigen::Index p = 0; p < r.size(); ++p)
      {
        const std::complex<double> v = r(p) * std::complex<double>(1.0 + gauss(rng), gauss(rng));
        vectors.push_back({ { "speed_rpm", rpm },
                            { "order", 1 },
                            { "probe", rotor.probes[static_cast<std::size_t>(p)].name },
                            { "amplitude_m", std::abs(v) },
                            { "phase_deg", -std::arg(v) * 180.0 / 3.14159265358979323846 } });
      }
    }
    QTemporaryDir dir;
    const QString vf = dir.filePath("vectors2.json");
    std::ofstream(vf.toStdString()) << nlohmann::json{ { "vectors", vectors } }.dump();
    Run r = cli({ "identify-faults", kModel, "--vectors", vf, "--faults", "auto", "--json" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto j = nlohmann::json::parse(r.out.toStdString());
    const auto& mf = j.at("multiple_faults").at(0);
    QVERIFY(mf.at("f_test").at("second_fault_needed").get<bool>());
    const auto& faults = mf.at("faults");
    QCOMPARE(faults.size(), std::size_t(2));
    QCOMPARE(faults.at(0).at("position_m").get<double>(), rotor.disks[0].positionM);
    QCOMPARE(faults.at(1).at("position_m").get<double>(), rotor.disks[2].positionM);
    RT_COMPARE_REL(faults.at(0).at("unbalance_g_mm").get<double>(), 20.0, 0.05);
    RT_COMPARE_REL(faults.at(1).at("unbalance_g_mm").get<double>(), 15.0, 0.05);
    QVERIFY(j.at("findings").at(0).at("evidence").get<std::string>().find("two faults") !=
            std::string::npos);
    r = cli({ "identify-faults", kModel, "--vectors", vf, "--faults", "2" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.contains("two-fault search (2415 pairs)") && r.out.contains("z = 0.4700 m"),
             r.out.constData());
    r = cli({ "identify-faults", kModel, "--vectors", vf, "--faults", "3" });
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--faults"));
  }

  void diagnoseTwinSeesAPhaseChange()
  {
    // models/rk4-thesis-simulated-sample.csv is a 1200 rpm run of rk4-thesis with its
    // unbalance at 0 deg (a time simulation, keyphasor KP). Against the same model every 1x
    // phase agrees within 2 deg and nothing is flagged; against a copy whose unbalance sits at
    // 40 deg (same magnitude) the amplitudes still agree, the linear model's 1x phases all lag
    // by 40 deg (within 2 deg), and the finding names the phase change as its evidence.
    const QString sample =
      QString::fromStdString(test::modelPath("rk4-thesis-simulated-sample.csv"));
    const auto diagnose = [&](const QString& model)
    {
      const Run r = cli({ "diagnose", sample, "--model", model, "--keyphasor", "KP", "--json" });
      if (r.exitCode != 0)
        qWarning("%s", r.err.constData());
      return nlohmann::json::parse(r.out.toStdString());
    };
    const auto healthy = diagnose(kModel);
    for (const auto& res : healthy.at("residuals"))
      if (res.at("order") == 1)
      {
        QVERIFY(std::abs(res.at("phase_difference_deg").get<double>()) < 2.0);
        QVERIFY(!res.at("exceeded").get<bool>());
      }
    QTemporaryDir dir;
    const QString moved = dir.filePath("moved.rotor.json");
    auto rotorJson = nlohmann::json::parse(slurp(kModel));
    rotorJson["unbalances"][0]["phase_deg"] = 40.0;
    std::ofstream(moved.toStdString()) << rotorJson.dump(1);
    const auto changed = diagnose(moved);
    int flagged = 0;
    for (const auto& res : changed.at("residuals"))
      if (res.at("order") == 1)
      {
        QVERIFY(std::abs(res.at("phase_difference_deg").get<double>() - 40.0) < 2.0);
        QVERIFY(!res.at("amplitude_exceeded").get<bool>());
        flagged += res.at("phase_exceeded").get<bool>() ? 1 : 0;
      }
    QCOMPARE(flagged, 6);
    bool phaseEvidence = false;
    for (const auto& f : changed.at("findings"))
      phaseEvidence =
        phaseEvidence ||
        f.at("evidence").get<std::string>().find("the phase change is the evidence") !=
          std::string::npos;
    QVERIFY(phaseEvidence);
  }

  void updateNeverOverwritesInputAndErrorsAreClear()
  {
    QTemporaryDir dir;
    const QString model = dir.filePath("m.rotor.json");
    QFile::copy(kModel, model);
    const QString targets = dir.filePath("t.json");
    std::ofstream(targets.toStdString())
      << R"({"targets": [{"kind": "frequency", "frequency_hz": 30.0, "direction": "y"}]})";
    Run r = cli({ "update",
                  model,
                  "--targets",
                  targets,
                  "--params",
                  "bearings/*/kyy_n_per_m",
                  "--out",
                  model });
    QCOMPARE(r.exitCode, 2);
    r = cli({ "update", model, "--targets", targets, "--params", "bearings/9/kyy_n_per_m" });
    QVERIFY(r.exitCode != 0);
    QVERIFY(r.err.contains("bearings/9"));
    r = cli({ "sweep", kModel, "--shard", "4/3" });
    QCOMPARE(r.exitCode, 2);
  }
};

QTEST_GUILESS_MAIN(FaultsCliTest)
#include "FaultsCliTest.moc"
