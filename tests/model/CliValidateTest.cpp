/// `rotortwin-cli validate` through QProcess: a shipped model (exit 0, summary, JSON document)
/// and a broken one (exit 1, each issue with its JSON path on stderr, valid=false in JSON).
#include "TestSupport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace
{
struct Result
{
  int exitCode = -1;
  QString out;
  QString err;
};

Result runCli(const QStringList& args)
{
  QProcess p;
  p.start(QStringLiteral(ROTORTWIN_CLI_PATH), args);
  if (!p.waitForFinished(60000))
    return {};
  return { p.exitCode(),
           QString::fromUtf8(p.readAllStandardOutput()),
           QString::fromUtf8(p.readAllStandardError()) };
}

QString modelPath(const char* name)
{
  return QString::fromStdString(rotortwin::test::modelPath(name));
}
} // namespace

class CliValidateTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// The two-disk model: 0.62 m shaft meshed at 20 mm with nodes at 0, 0.03 (bearing), 0.11
  /// (probes), 0.15 (disk), 0.47, 0.51, 0.59, 0.62: spans 0.03 | 0.08 | 0.04 | 0.32 | 0.04 |
  /// 0.08 | 0.03 m give 2 + 4 + 2 + 16 + 2 + 4 + 2 = 32 elements, 33 nodes. Masses: disks
  /// 2 x 0.800 kg; shaft 7850 pi/4 0.01^2 0.62 = 0.38226 kg (tolerance 1e-4 relative).
  void goodModel()
  {
    const Result r = runCli({ QStringLiteral("validate"), modelPath("rk4-two-disk.rotor.json") });
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains(QStringLiteral(": valid")), qPrintable(r.out));
    QVERIFY(r.out.contains(QStringLiteral("33 nodes, 32 elements")));
    QVERIFY(r.err.isEmpty());

    const Result j = runCli({ QStringLiteral("validate"),
                              modelPath("rk4-two-disk.rotor.json"),
                              QStringLiteral("--json") });
    QCOMPARE(j.exitCode, 0);
    QJsonParseError error;
    const QJsonObject o = QJsonDocument::fromJson(j.out.toUtf8(), &error).object();
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(j.out));
    QCOMPARE(o.value(QStringLiteral("valid")).toBool(), true);
    QCOMPARE(o.value(QStringLiteral("issues")).toArray().size(), 0);
    QCOMPARE(o.value(QStringLiteral("node_count")).toInt(), 33);
    QCOMPARE(o.value(QStringLiteral("element_count")).toInt(), 32);
    RT_COMPARE_REL(o.value(QStringLiteral("disk_mass_kg")).toDouble(), 1.6, 1e-12);
    RT_COMPARE_REL(o.value(QStringLiteral("shaft_mass_kg")).toDouble(), 0.38226, 1e-4);
    RT_COMPARE_REL(o.value(QStringLiteral("mass_kg")).toDouble(), 1.98226, 1e-4);
    QCOMPARE(o.value(QStringLiteral("probes")).toArray().size(), 4);
    QCOMPARE(o.value(QStringLiteral("bearings")).toArray().size(), 2);
  }

  void thesisModel()
  {
    const Result r = runCli({ QStringLiteral("validate"), modelPath("rk4-thesis.rotor.json") });
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains(QStringLiteral("X3")));
  }

  void badModel()
  {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("bad.rotor.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "rotortwin-model", "version": 1, "name": "bad",
      "materials": [{"name": "steel", "youngs_modulus_pa": 2e11, "poisson_ratio": 0.3,
                     "density_kg_per_m3": 7850}],
      "sections": [{"length_m": 0.72, "outer_diameter_m": 0.01, "material": "steel"}],
      "disks": [{"name": "d", "position_m": 0.3, "mass_kg": -1, "polar_inertia_kg_m2": 0,
                 "diametral_inertia_kg_m2": 0}],
      "bearings": [{"name": "b", "position_m": 0.9, "kxx_n_per_m": 1e6}]})");
    f.close();

    const Result r = runCli({ QStringLiteral("validate"), path });
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(path + QStringLiteral(": /bearings/0/position_m: 0.9 m is outside "
                                                  "the shaft (0 .. 0.72 m)")),
             qPrintable(r.err));
    QVERIFY(r.err.contains(QStringLiteral("/disks/0/mass_kg")));
    QVERIFY(!r.out.contains(QStringLiteral("valid\n")));

    const Result j = runCli({ QStringLiteral("validate"), path, QStringLiteral("--json") });
    QCOMPARE(j.exitCode, 1);
    const QJsonObject o = QJsonDocument::fromJson(j.out.toUtf8()).object();
    QCOMPARE(o.value(QStringLiteral("valid")).toBool(true), false);
    const QJsonArray issues = o.value(QStringLiteral("issues")).toArray();
    QCOMPARE(issues.size(), 2);
    QCOMPARE(issues[0].toObject().value(QStringLiteral("path")).toString(),
             QStringLiteral("/disks/0/mass_kg"));
    QCOMPARE(issues[1].toObject().value(QStringLiteral("path")).toString(),
             QStringLiteral("/bearings/0/position_m"));
  }

  void missingFileAndUsage()
  {
    const Result r = runCli({ QStringLiteral("validate"), QStringLiteral("/nonexistent.json") });
    QCOMPARE(r.exitCode, 1);
    QVERIFY(r.err.contains(QStringLiteral("/nonexistent.json")));
    QCOMPARE(runCli({ QStringLiteral("validate") }).exitCode, 2);
    QCOMPARE(runCli({ QStringLiteral("validate"),
                      modelPath("rk4-thesis.rotor.json"),
                      QStringLiteral("--bogus") })
               .exitCode,
             2);
  }

  /// Found by hand-made bad inputs (issue 13): a folder given as a model read as "malformed
  /// JSON".
  void folderAsModel()
  {
    QTemporaryDir dir;
    const Result r = runCli({ QStringLiteral("validate"), dir.path() });
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(QStringLiteral("is a folder, not a model file")), qPrintable(r.err));
    QVERIFY2(!r.err.contains(QStringLiteral("malformed")), qPrintable(r.err));
  }

  /// Found by hand-made bad inputs (issue 13): a file name that is not valid UTF-8 (byte 0xFF)
  /// broke every --json command with the JSON library's type_error.316. The name goes through a
  /// shell (printf makes the byte; QProcess would re-encode it); the output must be JSON with
  /// the invalid byte replaced by U+FFFD.
  void nonUtf8FileNameInJsonOutput()
  {
    QTemporaryDir dir;
    QVERIFY(QFile::copy(modelPath("rk4-two-disk.rotor.json"), dir.filePath("plain.rotor.json")));
    QProcess p;
    p.setWorkingDirectory(dir.path());
    p.start(QStringLiteral("/bin/sh"),
            { QStringLiteral("-c"),
              QStringLiteral("n=$(printf 'm\\377.rotor.json') && cp plain.rotor.json \"$n\" && "
                             "exec \"$0\" validate \"$n\" --json"),
              QStringLiteral(ROTORTWIN_CLI_PATH) });
    QVERIFY(p.waitForFinished(60000));
    const QByteArray out = p.readAllStandardOutput();
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    QJsonParseError error;
    const QJsonObject o = QJsonDocument::fromJson(out, &error).object();
    QVERIFY2(error.error == QJsonParseError::NoError, out.constData());
    QVERIFY2(o.value(QStringLiteral("valid")).toBool(), out.constData());
    QVERIFY2(out.contains("m\xEF\xBF\xBD.rotor.json"), out.constData());
  }
};

QTEST_GUILESS_MAIN(CliValidateTest)
#include "CliValidateTest.moc"
