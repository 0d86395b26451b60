/// `rotortwin-cli simulate MODEL --force-file F --force-channel NAME --force-position Z` through
/// QProcess: a step force from a CSV settles at the library's static deflection, a WAV channel
/// needs --force-scale, and bad input (missing channel, NaN sample, time going backwards, a
/// file shorter than the run, a unit that is not a force) is refused with the file and the
/// channel named.
#include "CliRun.h"
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/RotorAssembler.h"

#include <QProcess>
#include <QTemporaryDir>

#include <Eigen/Dense>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace rotortwin;

namespace
{
using Run = test::CliRun;

Run cli(const QStringList& args)
{
  return test::runCli(ROTORTWIN_CLI, args);
}

const QString kModel = QString::fromStdString(test::modelPath("rk4-thesis.rotor.json"));

/// CSV "t [s],F [N],V [V]" at 1 kHz; row `nanRow` gets NaN in F, row `backRow` a time that goes
/// backwards.
QString writeCsv(const QTemporaryDir& dir,
                 const char* name,
                 int rows,
                 double forceN,
                 int nanRow = -1,
                 int backRow = -1)
{
  const QString path = dir.filePath(name);
  std::ofstream out(path.toStdString());
  out << "t [s],F [N],V [V]\n";
  char line[96];
  for (int k = 0; k < rows; ++k)
  {
    const double t = (k == backRow ? k - 2 : k) * 1e-3;
    if (k == nanRow)
      std::snprintf(line, sizeof line, "%.6f,NaN,0.0\n", t);
    else
      std::snprintf(line, sizeof line, "%.6f,%.6f,1.0\n", t, forceN);
    out << line;
  }
  return path;
}

void expectFailure(const Run& r, const std::vector<std::string>& texts)
{
  QVERIFY2(r.exitCode != 0, "the command should have failed");
  const std::string err = r.err.toStdString();
  for (const auto& t : texts)
    QVERIFY2(err.find(t) != std::string::npos,
             qPrintable(QString::fromStdString("stderr lacks '" + t + "': " + err)));
}
} // namespace

class ForceFileCliTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void stepForceFromCsv()
  {
    // 20 N along +y (angle 90) at the first disk of the thesis model, 2 s, no unbalance,
    // Newmark on the reduced basis. The last probe sample must be within 2 % of the static
    // deflection K^-1 F of the library model at the disk's Y probe (the transient decays with
    // the model's bearing damping; 2 % allows for what is left of it after 2 s).
    QTemporaryDir dir;
    const QString csv = writeCsv(dir, "step.csv", 2001, 20.0);
    const model::Rotor rotor = model::readModelFile(kModel.toStdString());
    const double z = rotor.disks.front().positionM;
    const QString out = dir.filePath("out.csv");
    const Run r = cli({ "simulate",
                        kModel,
                        "--speed-rpm",
                        "600",
                        "--duration",
                        "2",
                        "--rate",
                        "1000",
                        "--out",
                        out,
                        "--method",
                        "newmark",
                        "--no-unbalance",
                        "--force-file",
                        csv,
                        "--force-channel",
                        "F",
                        "--force-angle",
                        "90",
                        "--force-position",
                        QString::number(z, 'g', 17),
                        "--json" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto j = nlohmann::json::parse(r.out.toStdString());
    QCOMPARE(j["force"]["position_m"].get<double>(), z);
    QVERIFY(j["force"]["source"].get<std::string>().find("channel 'F'") != std::string::npos);
    // Static reference from the library: K^-1 F at every probe.
    const sim::RotorAssembler a(rotor);
    const sim::SystemMatrices m = a.at(600.0);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(m.K.rows());
    f(static_cast<Eigen::Index>(a.dofAt(z, sim::Dof::Y))) = 20.0;
    const Eigen::VectorXd q = m.K.partialPivLu().solve(f);
    std::ifstream in(out.toStdString());
    std::string header, line, last;
    std::getline(in, header);
    while (std::getline(in, line))
      if (!line.empty())
        last = line;
    std::vector<double> values;
    std::stringstream ss(last);
    std::string cell;
    while (std::getline(ss, cell, ','))
      values.push_back(std::stod(cell));
    QCOMPARE(values.size(), rotor.probes.size() + 1);
    for (std::size_t p = 0; p < rotor.probes.size(); ++p)
    {
      const double expected = a.probeRow(rotor.probes[p]) * q;
      if (std::abs(expected) > 1e-7)
        RT_COMPARE_REL(values[p + 1], expected, 0.02);
    }
  }

  void breathingCrackRun()
  {
    // simulate --crack-position/--crack-depth on the thesis model with gravity: the JSON
    // reports the section loss of a/D = 0.3 (BreathingCrackTest checks the closed form at 0.5),
    // the crack breathes (mean open fraction 0.3 .. 0.7: the weight bends the shaft, the
    // crack opens about half a turn) and the CSV's last column is the open fraction. Depth 0:
    // no loss, never open. Bad depth and combinations are refused.
    QTemporaryDir dir;
    const QString out = dir.filePath("crack.csv");
    const QStringList base{ "simulate",   kModel,   "--speed-rpm",  "900",
                            "--duration", "0.5",    "--rate",       "2000",
                            "--out",      out,      "--gravity",    "--crack-position",
                            "0.28",       "--json", "--crack-depth" };
    Run r = cli(base + QStringList{ "0.3" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    auto j = nlohmann::json::parse(r.out.toStdString());
    QVERIFY(std::abs(j["crack"]["stiffness_loss_xi"].get<double>() - 0.5912) < 1e-3);
    const double open = j["crack"]["mean_open_fraction"].get<double>();
    QVERIFY2(open > 0.3 && open < 0.7, qPrintable(QString("open fraction %1").arg(open)));
    std::ifstream in(out.toStdString());
    std::string header;
    std::getline(in, header);
    QVERIFY(header.size() > 20 && header.substr(header.size() - 19) == "crack open fraction");
    r = cli(base + QStringList{ "0" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    j = nlohmann::json::parse(r.out.toStdString());
    QCOMPARE(j["crack"]["stiffness_loss_xi"].get<double>(), 0.0);
    QCOMPARE(j["crack"]["mean_open_fraction"].get<double>(), 0.0);
    expectFailure(cli(base + QStringList{ "1.2" }), { "--crack-depth" });
    expectFailure(cli(base + QStringList{ "0.3", "--modes", "8" }), { "full system" });
  }

  void refusesBadForceInput()
  {
    QTemporaryDir dir;
    const QString good = writeCsv(dir, "good.csv", 1001, 1.0);
    const QString nan = writeCsv(dir, "nan.csv", 1001, 1.0, 17);
    const QString back = writeCsv(dir, "back.csv", 1001, 1.0, -1, 40);
    const QString out = dir.filePath("o.csv");
    const QStringList base{ "simulate", kModel, "--speed-rpm", "600", "--duration",       "0.5",
                            "--rate",   "1000", "--out",       out,   "--force-position", "0" };
    // Missing channel: the file and the channel named, with the channels the file has.
    expectFailure(cli(base + QStringList{ "--force-file", good, "--force-channel", "Fz" }),
                  { good.toStdString(), "no channel 'Fz'", "F, V" });
    // NaN sample: the reader's message with file, line and column (row 17 is line 19 after
    // the header), and the channel.
    expectFailure(cli(base + QStringList{ "--force-file", nan, "--force-channel", "F" }),
                  { nan.toStdString() + ":19", "NaN", "channel 'F'" });
    // Time going backwards: the reader's message with the file, and the channel.
    expectFailure(cli(base + QStringList{ "--force-file", back, "--force-channel", "F" }),
                  { back.toStdString(), "channel 'F'" });
    // Shorter than the run: 1 s of data against 1.5 s.
    QStringList longer = base;
    longer[5] = "1.5";
    expectFailure(cli(longer + QStringList{ "--force-file", good, "--force-channel", "F" }),
                  { good.toStdString(), "channel 'F'", "shorter than the run" });
    // Not a force unit.
    expectFailure(cli(base + QStringList{ "--force-file", good, "--force-channel", "V" }),
                  { good.toStdString(), "channel 'V'", "unit 'V'" });
    // ... accepted with a scale (N per V).
    const Run scaled =
      cli(base + QStringList{ "--force-file", good, "--force-channel", "V", "--force-scale", "2" });
    QVERIFY2(scaled.exitCode == 0, scaled.err.constData());
    // No node at the position.
    QStringList off = base;
    off[11] = "0.0123456";
    expectFailure(cli(off + QStringList{ "--force-file", good, "--force-channel", "F" }),
                  { good.toStdString(), "channel 'F'", "no node" });
    // Options without a file.
    expectFailure(cli(base), { "--force-position needs --force-file" });
  }
};

QTEST_GUILESS_MAIN(ForceFileCliTest)
#include "ForceFileCliTest.moc"
