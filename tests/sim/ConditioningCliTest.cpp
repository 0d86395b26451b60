/// `rotortwin-cli campbell` and `critical-speeds` on degenerate models (issue 13): a range given
/// downwards (6000:0:5) has the same critical speeds as 0:6000:5 (before, it had none); a rotor
/// without bearings answers with a warning on standard error and in the JSON `warnings`, and no
/// critical speed at 0 rpm; a model with a 10 um section answers (exit 0) where it used to stop
/// with "inverse iteration did not converge". Reference for the critical speeds: the same
/// command on the same model, upwards (exact agreement is expected: the same grid, reversed).
#include "CliRun.h"
#include "TestSupport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <functional>

class ConditioningCliTest : public QObject
{
  Q_OBJECT

private:
  static rotortwin::test::CliRun run(const QStringList& args)
  {
    return rotortwin::test::runCli(QStringLiteral(ROTORTWIN_CLI_PATH), args, 300000);
  }
  static QJsonObject json(const rotortwin::test::CliRun& r)
  {
    return QJsonDocument::fromJson(r.out).object();
  }
  static QString shipped()
  {
    return QString::fromStdString(rotortwin::test::modelPath("rk4-two-disk.rotor.json"));
  }
  /// The shipped two-disk model with its text changed by `edit`, written to the temp dir.
  QString variant(const QString& name, const std::function<void(QJsonObject&)>& edit)
  {
    QFile in(shipped());
    if (!in.open(QIODevice::ReadOnly))
      return {};
    QJsonObject doc = QJsonDocument::fromJson(in.readAll()).object();
    edit(doc);
    const QString path = m_dir.filePath(name);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly))
      return {};
    out.write(QJsonDocument(doc).toJson());
    return path;
  }
  QTemporaryDir m_dir;

private Q_SLOTS:
  void downwardRangeGivesTheSameCriticalSpeeds()
  {
    const auto up = run({ "campbell", shipped(), "--speeds-rpm", "0:6000:5", "--json" });
    const auto down = run({ "campbell", shipped(), "--speeds-rpm", "6000:0:5", "--json" });
    QCOMPARE(up.exitCode, 0);
    QCOMPARE(down.exitCode, 0);
    const QJsonArray a = json(up)["critical_speeds_rpm"].toArray();
    const QJsonArray b = json(down)["critical_speeds_rpm"].toArray();
    QVERIFY2(a.size() >= 2, up.out.left(300).constData());
    QCOMPARE(b.size(), a.size());
    for (int i = 0; i < a.size(); ++i)
      RT_COMPARE_REL(b[i].toDouble(), a[i].toDouble(), 1e-6);
  }

  /// Found by hand-made bad inputs (issue 13): a speed range of 1e7 points ran campbell and
  /// unbalance for hours without a word (one modal solution per speed, about 3 ms each on the
  /// shipped model). More than 1e5 speeds is refused before any work, with the count given.
  void hugeSpeedRangeIsRefusedAtOnce()
  {
    for (const char* command : { "campbell", "unbalance" })
    {
      const auto r = run({ command, shipped(), "--speeds-rpm", "0:6000:10000000" });
      QCOMPARE(r.exitCode, 2);
      QVERIFY2(r.err.contains("--speeds-rpm: 10000000 speeds would be as many solutions"),
               r.err.constData());
      QVERIFY2(r.err.contains("at most 100000"), r.err.constData());
    }
    // The largest allowed count still parses (one speed is enough to see it accepted).
    const auto ok = run({ "campbell", shipped(), "--speeds-rpm", "1000:1000:1" });
    QCOMPARE(ok.exitCode, 0);
  }

  /// Whole-number options are checked as numbers before they become integers (issue 13): a
  /// negative, fractional or huge value (1e30 does not fit a 64-bit integer: converting it is
  /// undefined behaviour, which GCC's UBSan does not check) is a usage error (exit 2) that names
  /// the option and its range.
  void wholeNumberOptionsAreCheckedBeforeConversion_data()
  {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("expected");
    const QString model =
      QString::fromStdString(rotortwin::test::modelPath("rk4-thesis.rotor.json"));
    const QString sample =
      QString::fromStdString(rotortwin::test::modelPath("rk4-thesis-simulated-sample.csv"));
    const QStringList crack{ "simulate", model,  "--speed-rpm",      "900",  "--duration",    "0.1",
                             "--rate",   "2000", "--crack-position", "0.28", "--crack-depth", "0.3",
                             "--out",    "OUT" };
    QTest::newRow("simulate --substeps 1e30")
      << (crack + QStringList{ "--substeps", "1e30" })
      << "--substeps must be a whole number from 1 to 1000 (it is 1e30)";
    QTest::newRow("simulate --substeps 1.5")
      << (crack + QStringList{ "--substeps", "1.5" })
      << "--substeps must be a whole number from 1 to 1000 (it is 1.5)";
    QTest::newRow("spectrum --averages 1e30")
      << QStringList{ "spectrum", sample, "--channel", "X1", "--averages", "1e30" }
      << "--averages must be a whole number from 1 to 1000000 (it is 1e30)";
    QTest::newRow("spectrum --peaks -1")
      << QStringList{ "spectrum", sample, "--channel", "X1", "--peaks", "-1" }
      << "--peaks must be a whole number from 1 to 1000000 (it is -1)";
    QTest::newRow("orbit --revolutions 1e300")
      << QStringList{ "orbit", sample, "--x", "X1", "--y", "Y1", "--revolutions", "1e300" }
      << "--revolutions must be above 0 and at most 1000000";
    QTest::newRow("montecarlo --seed 1e30")
      << QStringList{ "montecarlo", model, "--spec", "SPEC", "--seed", "1e30" }
      << "--seed must be a whole number from 0 to 9007199254740992 (it is 1e30)";
    QTest::newRow("montecarlo --samples -1")
      << QStringList{ "montecarlo", model, "--spec", "SPEC", "--samples", "-1" }
      << "--samples must be a whole number from 1 to 10000000 (it is -1)";
  }

  void wholeNumberOptionsAreCheckedBeforeConversion()
  {
    QFETCH(QStringList, args);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString spec = dir.filePath(QStringLiteral("spec.json"));
    {
      QFile f(spec);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(R"({"speeds_rpm": [1200], "parameters": []})");
    }
    args.replaceInStrings(QStringLiteral("OUT"), dir.filePath(QStringLiteral("out.csv")));
    args.replaceInStrings(QStringLiteral("SPEC"), spec);
    const auto r = run(args);
    QVERIFY2(r.err.contains(expected.toUtf8()), r.err.constData());
    QCOMPARE(r.exitCode, 2);
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("out.csv"))));
  }

  void rotorWithoutBearingsIsWarned()
  {
    const QString path =
      variant("free.rotor.json", [](QJsonObject& d) { d["bearings"] = QJsonArray(); });
    const auto r = run({ "critical-speeds", path, "--max-rpm", "6000", "--json" });
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains("warning: bearings: the rotor has no bearing"), r.err.constData());
    const QJsonArray warnings = json(r)["warnings"].toArray();
    QVERIFY(!warnings.isEmpty());
    QCOMPARE(warnings[0].toObject()["feature"].toString(), QStringLiteral("bearings"));
    for (const auto v : json(r)["critical_speeds_rpm"].toArray())
      QVERIFY2(v.toDouble() >= 1.0, qPrintable(QString("critical at %1 rpm").arg(v.toDouble())));
    // The modal listing calls the 0 Hz modes rigid-body modes instead of printing a damping.
    const auto modal = run({ "modal", path });
    QCOMPARE(modal.exitCode, 0);
    QVERIFY2(modal.out.contains("rigid body"), modal.out.constData());
  }

  /// Soft undamped bearings (100 N/m, no damping): the command answers (it used to stop with
  /// "inverse iteration did not converge"), warns about the missing damping, and prints the
  /// round-off damping of the undamped modes as 0, not as -0.00000 (which reads as unstable).
  void softUndampedBearingsAnswer()
  {
    const QString path = variant("soft.rotor.json",
                                 [](QJsonObject& d)
                                 {
                                   QJsonArray bearings = d["bearings"].toArray();
                                   for (int i = 0; i < bearings.size(); ++i)
                                   {
                                     QJsonObject b = bearings[i].toObject();
                                     b["kxx_n_per_m"] = 100;
                                     b["kyy_n_per_m"] = 100;
                                     b["cxx_n_s_per_m"] = 0;
                                     b["cyy_n_s_per_m"] = 0;
                                     bearings[i] = b;
                                   }
                                   d["bearings"] = bearings;
                                 });
    const auto r = run({ "critical-speeds", path, "--max-rpm", "6000" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("warning: bearings: the model has no damping"), r.err.constData());
    QVERIFY2(r.out.contains("95.8"), r.out.constData()); // rigid bounce sqrt(200 / 1.98 kg)
    QVERIFY2(!r.out.contains("-0.0000"), r.out.constData());
  }

  void tenMicronSectionAnswers()
  {
    const QString path = variant("short.rotor.json",
                                 [](QJsonObject& d)
                                 {
                                   QJsonObject s = d["sections"].toArray()[0].toObject();
                                   QJsonArray sections;
                                   for (double l : { 0.30, 1e-5, 0.32 - 1e-5 })
                                   {
                                     s["length_m"] = l;
                                     sections.append(s);
                                   }
                                   d["sections"] = sections;
                                 });
    const auto r = run({ "campbell", path, "--speeds-rpm", "0:6000:5" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("warning: section 2:"), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(ConditioningCliTest)
#include "ConditioningCliTest.moc"
