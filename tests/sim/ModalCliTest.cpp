/// `rotortwin-cli modal`, `campbell` and `critical-speeds` with --json, run through QProcess on a
/// model written by the test: a uniform steel shaft (1 m, 20 mm, E 200 GPa, 7850 kg/m^3) on
/// two bearings of 1e12 N/m at its ends, i.e. pinned-pinned. References, first bending mode
/// (k = pi / L, I = pi d^4 / 64, A = pi d^2 / 4):
///  - Euler-Bernoulli (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1):
///    f1 = k^2 sqrt(EI / rho A) / 2 pi = 39.643 Hz; the Timoshenko model with rotary inertia and
///    shear sits slightly below it: tolerance 0.2 %.
///  - Rayleigh beam spinning at Omega (rotary inertia rho I, gyroscopic 2 rho I Omega): the mode
///    sin(k z) whirls at a w^2 -+ b w - c = 0 with a = rho A + rho I k^2, b = 2 rho I k^2 Omega,
///    c = EI k^4, so forward minus backward is b / a: 0.049336 Hz at 6000 rpm (Genta, Dynamics of
///    Rotating Systems, 2005, ch. 5); tolerance 1 %.
///  - 1x critical speeds (w = Omega): forward sqrt(c / (rho A - rho I k^2)) = 2378.89 rpm,
///    backward sqrt(c / (rho A + 3 rho I k^2)) = 2377.72 rpm; tolerance 0.2 % and the whirl
///    labels must match (the two differ by 0.05 %).
///  - Torsion (--torsion): the shaft is free in torsion (bearings carry no torsional terms), so
///    besides the rigid rotation at 0 Hz its first torsional mode is the free-free bar's
///    f = sqrt(G / rho) / 2 L with G = E / 2 (1 + nu): 1565.18 Hz (Blevins, table 8-16);
///    tolerance 0.1 %, full and reduced solvers, and the lateral modes stay within 0.2 % of
///    Euler-Bernoulli (the full solver used to lose 0.6 % when the torsional K is singular).
/// Bad input: a missing file and a negative speed give a non-zero exit and a message naming them.
#include "CliRun.h"
#include "TestSupport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class ModalCliTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void modalMatchesEulerBernoulli();
  void campbellGyroscopicSplit();
  void criticalSpeedsOfTheSpinningShaft();
  void torsionOfTheFreeShaft_data();
  void torsionOfTheFreeShaft();
  void badInput();

private:
  using Run = rotortwin::test::CliRun;
  static Run run(const QStringList& args)
  {
    return rotortwin::test::runCli(QStringLiteral(ROTORTWIN_CLI_PATH), args, 120000);
  }
  static QJsonObject json(const Run& r)
  {
    QJsonParseError e;
    const QJsonDocument d = QJsonDocument::fromJson(r.out, &e);
    if (e.error != QJsonParseError::NoError)
      qWarning("not JSON: %s", r.out.left(200).constData());
    return d.object();
  }
  QTemporaryDir m_dir;
  QString m_model;
};

void ModalCliTest::initTestCase()
{
  QVERIFY(m_dir.isValid());
  m_model = m_dir.filePath(QStringLiteral("pinned.rotor.json"));
  QFile f(m_model);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(R"({"format": "rotortwin-model", "version": 1, "name": "pinned-pinned steel shaft",
 "max_element_length_m": 0.02,
 "materials": [{"name": "steel", "youngs_modulus_pa": 200e9, "poisson_ratio": 0.3,
                "density_kg_per_m3": 7850}],
 "sections": [{"length_m": 1.0, "outer_diameter_m": 0.02, "material": "steel"}],
 "bearings": [{"name": "L", "position_m": 0, "kxx_n_per_m": 1e12, "kyy_n_per_m": 1e12},
              {"name": "R", "position_m": 1.0, "kxx_n_per_m": 1e12, "kyy_n_per_m": 1e12}]})");
}

void ModalCliTest::modalMatchesEulerBernoulli()
{
  const Run r = run({ "modal", m_model, "--modes", "4", "--json" });
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QJsonArray modes = json(r)["modes"].toArray();
  QCOMPARE(modes.size(), 4);
  // Two planes: modes 1-2 are the first bending mode, 3-4 the second (4 f1, Blevins).
  for (int i = 0; i < 2; ++i)
    RT_COMPARE_REL(modes.at(i).toObject()["frequency_hz"].toDouble(), 39.643, 0.002);
  for (int i = 2; i < 4; ++i)
    RT_COMPARE_REL(modes.at(i).toObject()["frequency_hz"].toDouble(), 4.0 * 39.643, 0.002);
}

void ModalCliTest::campbellGyroscopicSplit()
{
  const Run r = run({ "campbell", m_model, "--speeds-rpm", "0:6000:3", "--modes", "2", "--json" });
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QJsonObject doc = json(r);
  QCOMPARE(doc["speeds_rpm"].toArray().size(), 3);
  const QJsonArray tracks = doc["modes"].toArray();
  QCOMPARE(tracks.size(), 2);
  double forward = 0.0, backward = 0.0;
  for (const auto& t : tracks)
  {
    const QJsonObject o = t.toObject();
    const double atTop = o["damped_frequency_hz"].toArray().at(2).toDouble();
    if (o["whirl"].toString() == QStringLiteral("forward"))
      forward = atTop;
    else if (o["whirl"].toString() == QStringLiteral("backward"))
      backward = atTop;
  }
  QVERIFY(forward > 0.0 && backward > 0.0);
  RT_COMPARE_REL(forward - backward, 0.049336, 0.01);
}

void ModalCliTest::criticalSpeedsOfTheSpinningShaft()
{
  const Run r = run({ "critical-speeds", m_model, "--max-rpm", "3000", "--json" });
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QJsonArray crit = json(r)["critical_speeds"].toArray();
  QCOMPARE(crit.size(), 2);
  for (const auto& c : crit)
  {
    const QJsonObject o = c.toObject();
    const bool forward = o["whirl"].toString() == QStringLiteral("forward");
    RT_COMPARE_REL(o["speed_rpm"].toDouble(), forward ? 2378.89 : 2377.72, 0.002);
  }
  QVERIFY(crit.at(0).toObject()["whirl"].toString() != crit.at(1).toObject()["whirl"].toString());
}

void ModalCliTest::torsionOfTheFreeShaft_data()
{
  QTest::addColumn<bool>("full");
  QTest::newRow("reduced") << false;
  QTest::newRow("full") << true;
}

void ModalCliTest::torsionOfTheFreeShaft()
{
  QFETCH(bool, full);
  QStringList args{ "modal", m_model, "--torsion", "--modes", "16", "--json" };
  if (full)
    args << "--full";
  const Run r = run(args);
  QVERIFY2(r.exitCode == 0, r.err.constData());
  const QJsonArray modes = json(r)["modes"].toArray();
  double torsionalHz = 0.0;
  int lateralChecked = 0;
  for (const auto& m : modes)
  {
    const QJsonObject o = m.toObject();
    const double f = o["frequency_hz"].toDouble();
    if (o["whirl"].toString() == QStringLiteral("torsional"))
    {
      if (f > 1.0)
        torsionalHz = f;
    }
    else if (lateralChecked < 2)
    {
      RT_COMPARE_REL(f, 39.643, 0.002);
      ++lateralChecked;
    }
  }
  QCOMPARE(lateralChecked, 2);
  RT_COMPARE_REL(torsionalHz, 1565.18, 0.001);
}

void ModalCliTest::badInput()
{
  Run r = run({ "modal", m_dir.filePath(QStringLiteral("absent.rotor.json")), "--json" });
  QVERIFY(r.exitCode != 0);
  QVERIFY2(r.err.contains("absent.rotor.json"), r.err.constData());
  r = run({ "campbell", m_model, "--speeds-rpm", "-100:100:3" });
  QVERIFY(r.exitCode != 0);
  QVERIFY2(r.err.contains("--speeds-rpm"), r.err.constData());
}

QTEST_GUILESS_MAIN(ModalCliTest)
#include "ModalCliTest.moc"
