/// rotortwin-cli spectrum / orbit / vectors / diagnose, run as a user would (QProcess), on the
/// CWRU files and on a synthetic probe log written as a MATLAB v5 file.
#include "TestSupport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <matio.h>

#include <cmath>
#include <numbers>

namespace
{
struct Run
{
  int exitCode = -1;
  QByteArray out;
  QByteArray err;
};

Run cli(const QStringList& args)
{
  QProcess p;
  p.start(ROTORTWIN_CLI_PATH, args);
  p.waitForFinished(300000);
  return { p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError() };
}

QJsonObject json(const Run& r)
{
  QJsonParseError e;
  const auto doc = QJsonDocument::fromJson(r.out, &e);
  if (e.error != QJsonParseError::NoError)
    qWarning("not JSON: %s\nstderr: %s", r.out.left(400).constData(), r.err.constData());
  return doc.object();
}

QString cwru(const char* file)
{
  return QString::fromStdString(
    rotortwin::test::dataPath(std::string("real/cwru-bearing/") + file));
}

void writeVariable(mat_t* mat, const char* name, std::vector<double>& v)
{
  size_t dims[2] = { v.size(), 1 };
  matvar_t* var = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, v.data(), 0);
  Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE);
  Mat_VarFree(var);
}

/// 3 s at 10 kHz, 1200 rpm: keyphasor notch (leading edge at shaft angle 0), probes
/// x = 50 um cos(theta - 70 deg) + 10 um cos(2 theta - 150 deg), y = 50 um cos(theta - 160 deg):
/// a forward circular 1x orbit.
QString writeProbeLog(const QTemporaryDir& dir)
{
  const double fs = 10000.0, hz = 20.0, pi = std::numbers::pi;
  std::vector<double> kp(30000), x(30000), y(30000), rate{ fs };
  for (std::size_t i = 0; i < kp.size(); ++i)
  {
    const double turns = static_cast<double>(i) / fs * hz + 0.3;
    const double frac = turns - std::floor(turns);
    kp[i] = frac < 0.02 ? -10.0 : -2.0; // negative-going notch on a negative probe bias
    const double th = 2 * pi * turns;
    x[i] = 50e-6 * std::cos(th - 70 * pi / 180) + 10e-6 * std::cos(2 * th - 150 * pi / 180);
    y[i] = 50e-6 * std::cos(th - 160 * pi / 180);
  }
  const QString path = dir.filePath("probes.mat");
  mat_t* mat = Mat_CreateVer(path.toLocal8Bit().constData(), nullptr, MAT_FT_MAT5);
  writeVariable(mat, "kp", kp);
  writeVariable(mat, "x1", x);
  writeVariable(mat, "y1", y);
  writeVariable(mat, "fs", rate);
  Mat_Close(mat);
  return path;
}
} // namespace

class SignalCliTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void spectrumOfTheFaultyBearing()
  {
    const Run r = cli({ "spectrum",
                        cwru("12k_Drive_End_IR007_0_105.mat"),
                        "--channel",
                        "X105_DE_time",
                        "--averages",
                        "4",
                        "--scaling",
                        "rms",
                        "--json" });
    QCOMPARE(r.exitCode, 0);
    const QJsonObject j = json(r);
    QCOMPARE(j["unit"].toString(), QString("g rms"));
    QCOMPARE(j["frequency_hz"].toArray().size(), j["amplitude"].toArray().size());
    QVERIFY(j["peaks"].toArray().size() > 0);
    QCOMPARE(j["averages"].toInt(), 4);
    // 12 kHz: the spectrum ends at 6 kHz.
    QVERIFY(std::abs(j["frequency_hz"].toArray().last().toDouble() - 6000.0) < 1.0);
  }

  void diagnoseFindsTheInnerRace()
  {
    // Speed from the file's X105RPM (1797), geometry of the SKF 6205: the first bearing
    // finding is the inner race, at BPFI = 5.4152 x 29.95 Hz.
    const Run r = cli({ "diagnose",
                        cwru("12k_Drive_End_IR007_0_105.mat"),
                        "--channel",
                        "X105_DE_time",
                        "--bearing-geometry",
                        "9,0.3126,1.537,0",
                        "--json" });
    QCOMPARE(r.exitCode, 0);
    const QJsonObject j = json(r);
    QCOMPARE(j["speed_rpm"].toDouble(), 1797.0);
    QString firstBearing;
    for (const auto& f : j["findings"].toArray())
    {
      const QJsonObject o = f.toObject();
      QVERIFY(o.contains("evidence") && o["confidence"].toDouble() > 0.0 &&
              o["confidence"].toDouble() <= 1.0);
      if (firstBearing.isEmpty() && o["kind"].toString().startsWith("bearing_"))
      {
        firstBearing = o["kind"].toString();
        RT_COMPARE_REL(o["frequency_hz"].toDouble(), 5.4152 * 1797.0 / 60.0, 1e-4);
      }
    }
    QCOMPARE(firstBearing, QString("bearing_inner_race"));
    const QJsonObject ch = j["channels"].toArray()[0].toObject();
    QVERIFY(!ch["zone"].toString().isEmpty());
  }

  void diagnoseLeavesTheHealthyBearingAlone()
  {
    const Run r = cli({ "diagnose",
                        cwru("normal_0_97.mat"),
                        "--channel",
                        "X097_DE_time",
                        "--bearing-geometry",
                        "9,0.3126,1.537,0",
                        "--json" });
    QCOMPARE(r.exitCode, 0);
    for (const auto& f : json(r)["findings"].toArray())
      QVERIFY2(!f.toObject()["kind"].toString().startsWith("bearing_"),
               qPrintable(f.toObject()["evidence"].toString()));
  }

  void vectorsAndOrbitOfAProbeLog()
  {
    // 1x vectors: 50 um pk at 70 deg (x) and 160 deg (y) lag; the square keyphasor edge places
    // the pulse to half a sample (0.36 deg at 10 kHz and 1200 rpm): phase within 0.5 deg,
    // amplitude within 0.1 %.
    QTemporaryDir dir;
    const QString log = writeProbeLog(dir);
    const Run r = cli(
      { "vectors", log, "--keyphasor", "kp", "--orders", "1,2", "--channels", "x1,y1", "--json" });
    QCOMPARE(r.exitCode, 0);
    const QJsonObject j = json(r);
    RT_COMPARE_REL(j["speed_rpm"].toDouble(), 1200.0, 1e-3);
    const QJsonArray chans = j["channels"].toArray();
    QCOMPARE(chans.size(), 2);
    const QJsonObject x1 = chans[0].toObject()["vectors"].toArray()[0].toObject();
    QCOMPARE(x1["order"].toInt(), 1);
    RT_COMPARE_REL(x1["amplitude"].toDouble(), 50e-6, 1e-3);
    QVERIFY(std::abs(x1["phase_deg"].toDouble() - 70.0) < 0.5);
    const QJsonObject x2 = chans[0].toObject()["vectors"].toArray()[1].toObject();
    RT_COMPARE_REL(x2["amplitude"].toDouble(), 10e-6, 1e-3);
    QVERIFY(std::abs(x2["phase_deg"].toDouble() - 150.0) < 1.0);
    const QJsonObject y1 = chans[1].toObject()["vectors"].toArray()[0].toObject();
    QVERIFY(std::abs(y1["phase_deg"].toDouble() - 160.0) < 0.5);

    // 1x orbit: y lags x by 90 deg -> circle of radius 50 um, forward whirl.
    const Run o = cli(
      { "orbit", log, "--x", "x1", "--y", "y1", "--keyphasor", "kp", "--order", "1", "--json" });
    QCOMPARE(o.exitCode, 0);
    const QJsonObject oj = json(o);
    QCOMPARE(oj["shape"].toObject()["whirl"].toString(), QString("forward"));
    RT_COMPARE_REL(oj["shape"].toObject()["semi_major"].toDouble(), 50e-6, 2e-3);
    QCOMPARE(oj["keyphasor_indices"].toArray().size(), 1);
    // Unfiltered orbit over 5 revolutions carries 5 keyphasor marks (one per turn).
    const Run raw = cli({ "orbit", log, "--x", "x1", "--y", "y1", "--keyphasor", "kp", "--json" });
    QCOMPARE(raw.exitCode, 0);
    const int marks = json(raw)["keyphasor_indices"].toArray().size();
    QVERIFY(marks >= 4 && marks <= 6);
  }

  /// Found by hand-made bad inputs (issue 13): --samples-per-rev 1e7 took 4.8 GB. What would
  /// not fit in the machine is refused before resampling, with the figure. The probe log is
  /// 3 s at 20 rev/s: 60 keyphasor pulses. 1e12 samples per revolution over 60 revolutions of
  /// 2 channels, held twice (resampled and tracked): 2 x 8 B x 1e12 x 60 x 2 = 1.92e15 B,
  /// 1.92 PB, more than any machine this runs on.
  void vectorsRefuseWhatWouldNotFitInMemory()
  {
    QTemporaryDir dir;
    const QString log = writeProbeLog(dir);
    const Run r = cli({ "vectors",
                        log,
                        "--keyphasor",
                        "kp",
                        "--channels",
                        "x1,y1",
                        "--samples-per-rev",
                        "1000000000000" });
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--samples-per-rev 1000000000000"), qPrintable(r.err));
    QVERIFY2(r.err.contains("over 60 revolutions of 2 channels"), qPrintable(r.err));
    QVERIFY2(r.err.contains("would need about 1.92 PB"), qPrintable(r.err));
  }

  /// Found by hand-made bad inputs (issue 13): a log whose file name is not valid UTF-8 (byte
  /// 0xFF) broke the --json commands (the JSON library's type_error.316). The name goes through
  /// a shell (printf makes the byte; QProcess would re-encode it); each command's output must be
  /// JSON with the invalid byte replaced by U+FFFD (EF BF BD).
  void nonUtf8LogNameInJsonOutput_data()
  {
    QTest::addColumn<QString>("arguments");
    QTest::newRow("spectrum") << "spectrum \"$n\" --channel x1 --json";
    QTest::newRow("orbit") << "orbit \"$n\" --x x1 --y y1 --keyphasor kp --json";
    QTest::newRow("vectors") << "vectors \"$n\" --keyphasor kp --channels x1,y1 --json";
  }

  void nonUtf8LogNameInJsonOutput()
  {
    QFETCH(QString, arguments);
    QTemporaryDir dir;
    QVERIFY(QFile::rename(writeProbeLog(dir), dir.filePath("plain.mat")));
    QProcess p;
    p.setWorkingDirectory(dir.path());
    p.start(QStringLiteral("/bin/sh"),
            { QStringLiteral("-c"),
              QStringLiteral("n=$(printf 'log\\377.mat') && cp plain.mat \"$n\" && \"$0\" ") +
                arguments + QStringLiteral("; rc=$?; rm -f \"$n\"; exit $rc"),
              QStringLiteral(ROTORTWIN_CLI_PATH) });
    QVERIFY(p.waitForFinished(120000));
    const QByteArray out = p.readAllStandardOutput();
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    QJsonParseError error;
    QJsonDocument::fromJson(out, &error);
    QVERIFY2(error.error == QJsonParseError::NoError, out.left(400).constData());
    QVERIFY2(out.contains("log\xEF\xBF\xBD.mat"), out.left(400).constData());
  }

  void mistakesGiveClearErrors()
  {
    const Run missing = cli({ "spectrum", cwru("normal_0_97.mat"), "--channel", "nope" });
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(missing.err.contains("nope") && missing.err.contains("X097_DE_time"));
    const Run badWindow = cli(
      { "spectrum", cwru("normal_0_97.mat"), "--channel", "X097_DE_time", "--window", "square" });
    QCOMPARE(badWindow.exitCode, 2);
    QVERIFY(badWindow.err.contains("square"));
    const Run badGeometry =
      cli({ "diagnose", cwru("normal_0_97.mat"), "--bearing-geometry", "9,0.3" });
    QCOMPARE(badGeometry.exitCode, 2);
    QVERIFY(badGeometry.err.contains("bearing geometry"));
    const Run noFile = cli({ "spectrum", "/nonexistent/log.mat", "--channel", "a" });
    QVERIFY(noFile.exitCode != 0);
    QVERIFY(noFile.err.contains("/nonexistent/log.mat"));
  }
};

QTEST_GUILESS_MAIN(SignalCliTest)
#include "SignalCliTest.moc"
