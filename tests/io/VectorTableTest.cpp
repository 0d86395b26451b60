// Vector tables (processed 1X/nX measurements): the RK 4 unbalance campaign's two files open
// with their shipped mappings, and rows read by hand from the files and their README come out
// in the project's convention (metres zero-to-peak, Bently lag). Source of every expected
// number: tests/data/real/rk4-unbalance-campaign (M. Nouioua, KFUPM, MIT), the line named in
// each check, and its README (1 mil = 25.4 um; runup phase = angle of 2 mean(x e^{-j theta}),
// not conjugated; features 1X CONJUGATED). Tolerances: 1e-12 relative (the conversion is one
// multiplication of a correctly rounded number), 1e-9 deg for phases.

#include "io/VectorTable.h"
#include "TestSupport.h"
#include "io/RigLogError.h"

#include <QTemporaryDir>

#include <cmath>
#include <fstream>

using namespace rotortwin;

namespace
{
std::string campaign(const std::string& file)
{
  return test::dataPath("real/rk4-unbalance-campaign/" + file);
}

/// The error message of parsing `text` as a vector table, empty when it parses.
QString errorOf(const std::string& text, const std::optional<io::VectorColumnMapping>& m = {})
{
  try
  {
    io::parseVectorTable(text, "bad.csv", m);
  }
  catch (const io::RigLogError& e)
  {
    return QString::fromStdString(e.what());
  }
  return {};
}
} // namespace

class VectorTableTest : public QObject
{
  Q_OBJECT

private slots:
  void runupOpensWithItsShippedMapping()
  {
    const io::VectorTable t = io::readVectorTable(campaign("runup_bode.csv"));
    QCOMPARE(QString::fromStdString(t.mappingName), QStringLiteral("rk4-campaign-runup"));
    // README: 6921 rows, one 1X vector each, on plane 1 X by the author's default.
    QCOMPARE(t.vectors.size(), std::size_t(6921));
    QCOMPARE(t.probes().size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(t.probes()[0]), QStringLiteral("X1"));
    QVERIFY(!t.keyphasor.empty());

    // Line 2: 1037.1285546046429 rpm, 0.06579712262065256 mil, phase -80.34134411169603 deg
    // (the phasor's own angle), amp_1x_um 1.6712469145645747.
    const io::MeasuredVector& first = t.vectors.front();
    QCOMPARE(first.line, std::size_t(2));
    QCOMPARE(first.order, 1);
    RT_COMPARE_REL(first.speedRpm, 1037.1285546046429, 1e-15);
    RT_COMPARE_REL(first.amplitudeM(), 1.6712469145645747e-6, 1e-12);
    QVERIFY(std::abs(std::arg(first.phasorM) * 180 / M_PI - (-80.34134411169603)) < 1e-9);
    QVERIFY(std::abs(first.phaseLagDeg() - 80.34134411169603) < 1e-9);

    // Line 64: the raw per-revolution peak of the README, 20.56 um at 1665 rpm; the file has
    // 0.8093546392839478 mil (20.557607837812274 um) at -176.78919888591653 deg.
    const io::MeasuredVector& peak = t.vectors[62];
    QCOMPARE(peak.line, std::size_t(64));
    RT_COMPARE_REL(peak.speedRpm, 1665.2636379893277, 1e-15);
    RT_COMPARE_REL(peak.amplitudeM(), 20.557607837812274e-6, 1e-12);
    QVERIFY(std::abs(peak.phaseLagDeg() - 176.78919888591653) < 1e-9);
    double largest = 0.0;
    for (const auto& v : t.vectors)
      if (v.speedRpm < 2000)
        largest = std::max(largest, v.amplitudeM());
    RT_COMPARE_REL(largest, 20.557607837812274e-6, 1e-12);
  }

  void featuresOpenConjugatedBack()
  {
    const io::VectorTable t = io::readVectorTable(campaign("features-train.csv"));
    QCOMPARE(QString::fromStdString(t.mappingName), QStringLiteral("rk4-campaign-features"));
    // README: 408 rows, four probes each (plane1_x, plane1_y, plane2_x, plane2_y).
    QCOMPARE(t.rowRuns.size(), std::size_t(408));
    QCOMPARE(t.vectors.size(), std::size_t(4 * 408));
    QCOMPARE(t.probes().size(), std::size_t(4));

    // Line 2, A001 N1 acquisition 1: plane1_x_1x_re 0.04113101959596428, _im
    // 0.12515927390797926 mil (conjugated in the file), _amp 0.1317444671254781,
    // _phase 71.80795544549515 deg; rpm 1003.9801786635671; U1_re 3.0 g mm.
    const io::MeasuredVector& x1 = t.vectors[0];
    QCOMPARE(x1.line, std::size_t(2));
    QCOMPARE(QString::fromStdString(x1.probe), QStringLiteral("X1"));
    QCOMPARE(QString::fromStdString(t.rowRuns[x1.row]), QStringLiteral("A001/N1/1"));
    RT_COMPARE_REL(x1.speedRpm, 1003.9801786635671, 1e-15);
    RT_COMPARE_REL(x1.phasorM.real(), 0.04113101959596428 * 25.4e-6, 1e-12);
    RT_COMPARE_REL(x1.phasorM.imag(), -0.12515927390797926 * 25.4e-6, 1e-12);
    RT_COMPARE_REL(x1.amplitudeM(), 0.1317444671254781 * 25.4e-6, 1e-9);
    // conjugated back: the lag equals the file's (lead-sense) phase of the conjugate
    QVERIFY(std::abs(x1.phaseLagDeg() - 71.80795544549515) < 1e-6);
    QCOMPARE(t.attributeNumber(x1.row, "U1_re").value_or(-1), 3.0);
    QCOMPARE(t.attributeNumber(x1.row, "U2_re").value_or(-1), 0.0);

    // Line 50, A012 N1 acquisition 1: plane2_y_1x_re 0.061406024883016996, _im
    // 0.3439168096948091 mil, _amp 0.3493557955474465, _phase 79.87657007932003; U2_re 24.
    const io::MeasuredVector& y2 = t.vectors[(50 - 2) * 4 + 3];
    QCOMPARE(y2.line, std::size_t(50));
    QCOMPARE(QString::fromStdString(y2.probe), QStringLiteral("Y2"));
    RT_COMPARE_REL(y2.speedRpm, 1005.7392731828769, 1e-15);
    RT_COMPARE_REL(y2.amplitudeM(), 0.3493557955474465 * 25.4e-6, 1e-9);
    QVERIFY(std::abs(y2.phaseLagDeg() - 79.87657007932003) < 1e-6);
    QCOMPARE(t.attributeNumber(y2.row, "U2_re").value_or(-1), 24.0);
  }

  void writesAndReadsTheSameTable()
  {
    const io::VectorTable t = io::readVectorTable(campaign("runup_bode.csv"));
    QTemporaryDir dir;
    const std::string path = dir.filePath("runup.vectors.csv").toStdString();
    io::writeVectorTable(t, path);
    const io::VectorTable back = io::readVectorTable(path);
    QCOMPARE(QString::fromStdString(back.mappingName), QStringLiteral("rotortwin-vectors"));
    QCOMPARE(back.vectors.size(), t.vectors.size());
    QCOMPARE(back.keyphasor, t.keyphasor);
    for (std::size_t i = 0; i < t.vectors.size(); ++i)
    {
      QCOMPARE(back.vectors[i].speedRpm, t.vectors[i].speedRpm);
      QCOMPARE(back.vectors[i].probe, t.vectors[i].probe);
      QVERIFY(std::abs(back.vectors[i].phasorM - t.vectors[i].phasorM) <=
              1e-13 * std::abs(t.vectors[i].phasorM));
    }
  }

  void unitsScalesAndConventions_data()
  {
    QTest::addColumn<QString>("unit");
    QTest::addColumn<QString>("scale");
    QTest::addColumn<QString>("phase");
    QTest::addColumn<bool>("conjugated");
    QTest::addColumn<double>("amplitudeM"); // of the value 2 in the file
    QTest::addColumn<double>("lagDeg");     // of the phase 30 in the file
    QTest::newRow("mil pk lag") << "mil"
                                << "pk"
                                << "lag" << false << 50.8e-6 << 30.0;
    QTest::newRow("um pk-pk lag") << "um"
                                  << "pk-pk"
                                  << "lag" << false << 1e-6 << 30.0;
    QTest::newRow("mm pk lead") << "mm"
                                << "pk"
                                << "lead" << false << 2e-3 << 330.0;
    QTest::newRow("m pk-pk lead conj") << "m"
                                       << "pk-pk"
                                       << "lead" << true << 1.0 << 30.0;
    QTest::newRow("m pk lag conj") << "m"
                                   << "pk"
                                   << "lag" << true << 2.0 << 330.0;
  }
  void unitsScalesAndConventions()
  {
    QFETCH(QString, unit);
    QFETCH(QString, scale);
    QFETCH(QString, phase);
    QFETCH(bool, conjugated);
    QFETCH(double, amplitudeM);
    QFETCH(double, lagDeg);
    const std::string mapping = "{\"speed_column\": \"n\", \"unit\": \"" + unit.toStdString() +
                                "\", \"scale\": \"" + scale.toStdString() + "\", \"phase\": \"" +
                                phase.toStdString() +
                                "\", \"conjugated\": " + (conjugated ? "true" : "false") +
                                ", \"vectors\": [{\"probe\": \"X\", \"amplitude\": \"a\", "
                                "\"phase\": \"p\"}]}";
    const auto m = io::parseVectorMapping(mapping, "map.json");
    const auto t = io::parseVectorTable("n;a;p\n1200;2;30\n", "t.csv", m);
    QCOMPARE(t.vectors.size(), std::size_t(1));
    RT_COMPARE_REL(t.vectors[0].amplitudeM(), amplitudeM, 1e-14);
    QVERIFY2(std::abs(t.vectors[0].phaseLagDeg() - lagDeg) < 1e-9,
             qPrintable(QString::number(t.vectors[0].phaseLagDeg())));
  }

  void badRowsNameFileAndLine()
  {
    const auto runup = io::shippedVectorMapping("rk4-campaign-runup");
    const std::string head = "rpm,amp_1x,phase_1x_deg,amp_1x_um\n1000,0.1,20,2.54\n";
    QVERIFY(errorOf(head + "1010,abc,20,2.54\n", runup)
              .startsWith("bad.csv:3:2: column 'amp_1x' (amplitude): 'abc' is not a number"));
    QVERIFY(errorOf(head + "1010,,20,2.54\n", runup).startsWith("bad.csv:3:2:"));
    QVERIFY(errorOf(head + "1010,0.1,nan,2.54\n", runup).contains("bad.csv:3:3:"));
    QVERIFY(errorOf(head + "1010,0.1\n", runup).startsWith("bad.csv:3: row has 2 fields"));
    QVERIFY(errorOf(head + "1010,-0.1,20,2.54\n", runup).contains("is negative"));
    QVERIFY(errorOf("rpm,phase_1x_deg\n1000,20\n", runup).contains("column 'amp_1x'"));
    QVERIFY(errorOf("speed,x\n1,2\n").contains("matches no known vector table"));
    QVERIFY(errorOf("rpm,amp_1x,phase_1x_deg,amp_1x_um\n", runup).contains("no data rows"));
    // a mapping with a unit that is no displacement unit names the field
    try
    {
      io::parseVectorMapping(
        R"({"speed_column": "n", "unit": "inch", "scale": "pk", "vectors": [{"probe": "X", "amplitude": "a", "phase": "p"}]})",
        "m.json");
      QFAIL("an unknown unit was accepted");
    }
    catch (const io::RigLogError& e)
    {
      QVERIFY(QString(e.what()).startsWith("m.json: /unit: 'inch' is no displacement unit"));
    }
  }
};

QTEST_APPLESS_MAIN(VectorTableTest)
#include "VectorTableTest.moc"
