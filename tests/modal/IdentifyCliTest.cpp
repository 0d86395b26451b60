/// `rotortwin-cli identify` on the real files in tests/data/real (run through QProcess):
///  - the cantilever magnitude spectrum (LabVIEW .lvm, dB): three peaks within 1 % of 6.62, 41.4,
///    117.5 Hz (the source's README), half-power damping positive;
///  - the Plexiglas FRF (.mat, complex H and f): LSCF modes near the peaks at 144, 333, 517 Hz
///    (the data set's README; 1 %), with --mass giving k = (2 pi fn)^2 m exactly;
///  - bad input: a missing file, a negative mass, LSCF on a magnitude spectrum, an unknown
///    method: a non-zero exit and a message naming the problem.
#include "CliRun.h"
#include "TestSupport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>

#include <cmath>
#include <numbers>

class IdentifyCliTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void cantileverJson();
  void cantileverDefaultsKeepLowModes();
  void plexiJsonWithMass();
  void readableTable();
  void impactCsvWithDoubleHit();
  void badInput();

private:
  using Run = rotortwin::test::CliRun;
  static Run run(const QStringList& args)
  {
    return rotortwin::test::runCli(QStringLiteral(ROTORTWIN_CLI_PATH), args, 120000);
  }
  static QString data(const char* rel)
  {
    return QString::fromStdString(rotortwin::test::dataPath(rel));
  }
};

void IdentifyCliTest::cantileverJson()
{
  const Run r = run({ "identify",
                      data("real/cantilever-impulse-fft/FFT_data.lvm"),
                      "--band",
                      "2:150",
                      "--modes",
                      "3",
                      "--json" });
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
  QCOMPARE(doc["input"].toString(), QStringLiteral("magnitude_spectrum"));
  QCOMPARE(doc["method"].toString(), QStringLiteral("halfpower"));
  const QJsonArray modes = doc["channels"].toArray().at(0).toObject()["modes"].toArray();
  QCOMPARE(modes.size(), 3);
  const double expected[] = { 6.62, 41.4, 117.5 }; // source README; tolerance 1 %
  for (int i = 0; i < 3; ++i)
  {
    const QJsonObject m = modes.at(i).toObject();
    RT_COMPARE_REL(m["frequency_hz"].toDouble(), expected[i], 0.01);
    QVERIFY(m["damping_ratio"].toDouble() > 0.0 && m["damping_ratio"].toDouble() < 0.05);
    QVERIFY(m.contains("amplitude") && m.contains("unit") && m.contains("stiffness_n_per_m"));
  }
}

void IdentifyCliTest::cantileverDefaultsKeepLowModes()
{
  // No --band, no --modes: the accelerometer spectrum ("g") is ranked by the displacement each
  // mode contributes, so the default eight modes hold the three the source's README names
  // (6.62, 41.4, 117.5 Hz; 1 %), the first of them first, instead of only the beam's 4th to 6th
  // modes (230, 380, 569 Hz), which are the tallest peaks in g. Window ripple below 6.6 Hz and
  // peaks 30 dB under the tallest are not reported.
  const Run r = run({ "identify", data("real/cantilever-impulse-fft/FFT_data.lvm"), "--json" });
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
  const QJsonArray modes = doc["channels"].toArray().at(0).toObject()["modes"].toArray();
  QCOMPARE(modes.size(), 8);
  RT_COMPARE_REL(modes.at(0).toObject()["frequency_hz"].toDouble(), 6.62, 0.01);
  for (double expected : { 41.4, 117.5 })
  {
    bool found = false;
    for (const auto& m : modes)
      found = found || std::abs(m.toObject()["frequency_hz"].toDouble() / expected - 1.0) < 0.01;
    QVERIFY2(found, qPrintable(QString("no mode within 1 % of %1 Hz").arg(expected)));
  }
}

void IdentifyCliTest::plexiJsonWithMass()
{
  const Run r = run({ "identify",
                      data("real/abravibe-plexi-frf/PlexiFRF.mat"),
                      "--method",
                      "lscf",
                      "--band",
                      "50:700",
                      "--mass",
                      "2.5",
                      "--json" });
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
  QCOMPARE(doc["input"].toString(), QStringLiteral("frf"));
  const QJsonObject ch = doc["channels"].toArray().at(0).toObject();
  // Synthesised FRF within 10 % RMS of the measured one in the band (see modal_realdata_test).
  QVERIFY(ch["fit_error"].toDouble() < 0.10);
  const QJsonArray modes = ch["modes"].toArray();
  for (double nominal : { 144.5, 332.7, 517.1 }) // peak-picked frequencies of the README's peaks
  {
    bool found = false;
    for (const auto& v : modes)
    {
      const QJsonObject m = v.toObject();
      const double f = m["frequency_hz"].toDouble();
      if (std::abs(f - nominal) > 0.01 * nominal)
        continue;
      found = true;
      const double zeta = m["damping_ratio"].toDouble();
      QVERIFY(zeta > 0.0 && zeta < 0.05);
      // k = (2 pi fn)^2 m with m = 2.5 kg, computed from the reported fn (1e-9 relative).
      const double w = 2.0 * std::numbers::pi * f;
      RT_COMPARE_REL(m["stiffness_n_per_m"].toDouble(), w * w * 2.5, 1e-9);
      RT_COMPARE_REL(m["damping_n_s_per_m"].toDouble(), 2.0 * 2.5 * zeta * w, 1e-9);
    }
    QVERIFY2(found, qPrintable(QStringLiteral("no mode near %1 Hz").arg(nominal)));
  }
}

void IdentifyCliTest::readableTable()
{
  const Run r = run({ "identify",
                      data("real/cantilever-impulse-fft/FFT_data.lvm"),
                      "--band",
                      "2:150",
                      "--modes",
                      "3",
                      "--method",
                      "peak" });
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QString text = QString::fromUtf8(r.out);
  QVERIFY(text.contains(QStringLiteral("magnitude_spectrum")));
  QVERIFY(text.contains(QStringLiteral("frequency Hz")));
  QVERIFY(text.contains(QStringLiteral("6.5")) || text.contains(QStringLiteral("6.6")));
}

void IdentifyCliTest::impactCsvWithDoubleHit()
{
  // A CSV impact test written here: 2 kHz, three hits 2 s apart on a one-mode structure
  // (20 Hz, zeta 0.02, unit modal mass; response by exact convolution with its impulse
  // response), the second a double hit. Expected: 3 hits, 2 valid, the mode at 20 Hz within
  // 0.5 % and zeta 0.02 within 5 %, k = (2 pi fn)^2 m for --mass 16.
  const double fs = 2000.0, pi = std::numbers::pi, wn = 2 * pi * 20.0, z = 0.02;
  const double wd = wn * std::sqrt(1 - z * z);
  const int n = 6 * 2000;
  std::vector<double> f(n, 0.0), x(n, 0.0);
  for (int hit : { 100, 4100, 4180, 8100 })
    for (int j = 0; j <= 4; ++j)
      f[hit + j] += (hit == 4180 ? 50.0 : 100.0) * std::sin(pi * j / 4.0);
  for (int j = 0; j < n; ++j)
    if (f[j] != 0.0)
      for (int i = j; i < n; ++i)
      {
        const double t = (i - j) / fs;
        x[i] += f[j] * std::exp(-z * wn * t) * std::sin(wd * t) / wd / fs;
      }
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("impact.csv"));
  {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
    QTextStream out(&file);
    out << "time [s],F [N],X1 [m]\n";
    out.setRealNumberPrecision(12);
    for (int i = 0; i < n; ++i)
      out << i / fs << "," << f[i] << "," << x[i] << "\n";
  }
  const Run r =
    run({ "identify", path, "--force", "F", "--band", "2:100", "--mass", "16", "--json" });
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
  QCOMPARE(doc["input"].toString(), QStringLiteral("impact"));
  QCOMPARE(doc["hits"].toArray().size(), 3);
  QCOMPARE(doc["valid_hits"].toInt(), 2);
  QVERIFY(doc["hits"].toArray().at(1).toObject()["problems"].toArray().contains(
    QStringLiteral("double hit")));
  const QJsonObject m =
    doc["channels"].toArray().at(0).toObject()["modes"].toArray().at(0).toObject();
  RT_COMPARE_REL(m["frequency_hz"].toDouble(), 20.0, 5e-3);
  RT_COMPARE_REL(m["damping_ratio"].toDouble(), 0.02, 0.05);
  const double w = 2 * pi * m["frequency_hz"].toDouble();
  RT_COMPARE_REL(m["stiffness_n_per_m"].toDouble(), w * w * 16.0, 1e-9);
  QCOMPARE(m["spread"].toObject()["frequency_hz"].toObject()["count"].toInt(), 2);
}

void IdentifyCliTest::badInput()
{
  Run r = run({ "identify", data("real/no-such-file.mat") });
  QVERIFY(r.exitCode != 0);
  QVERIFY(r.err.contains("no-such-file.mat"));
  r = run({ "identify", data("real/abravibe-plexi-frf/PlexiFRF.mat"), "--mass", "-3" });
  QCOMPARE(r.exitCode, 2);
  QVERIFY(r.err.contains("--mass"));
  r = run({ "identify", data("real/cantilever-impulse-fft/FFT_data.lvm"), "--method", "lscf" });
  QVERIFY(r.exitCode != 0);
  QVERIFY(r.err.contains("magnitude"));
  r = run({ "identify", data("real/abravibe-plexi-frf/PlexiFRF.mat"), "--method", "magic" });
  QCOMPARE(r.exitCode, 2);
  QVERIFY(r.err.contains("magic"));
  r = run({ "identify", data("real/abravibe-plexi-frf/PlexiFRF.mat"), "--method", "logdec" });
  QVERIFY(r.exitCode != 0);
  QVERIFY(r.err.contains("time record"));
}

QTEST_GUILESS_MAIN(IdentifyCliTest)
#include "IdentifyCliTest.moc"
