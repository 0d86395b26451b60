/// The run document (twin/RunDocument.h): every result type written and read back equal to the
/// last bit (the reference is the value written: doubles compared with ==, after a round trip
/// through JSON text, since nlohmann writes the shortest form that parses back to the same
/// double), real results from the sim library on the shipped RK 4 model
/// (models/rk4-thesis.rotor.json) and made-up ones with awkward numbers (1/3, subnormals,
/// 1e300, +-infinity and NaN, which JSON writes as null); and the documents that must be
/// refused with the field named: a missing field, a newer or older schema version, a field of
/// the wrong kind, a number too large for a double, text that is not JSON.
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "twin/RunDocument.h"
#include "twin/RunFromSim.h"

#include <QtTest>

#include <limits>

using namespace rotortwin;
using namespace rotortwin::twin;

namespace
{
const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

model::Rotor shippedRotor()
{
  return model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
}

/// Written, dumped to text, parsed and read back.
RunResult throughText(const RunResult& r)
{
  return readRunDocumentText(writeRunDocument(r).dump(1), "run.json");
}

/// The message of the RunDocumentError reading `doc` throws (empty: it was read).
QString refusal(const RunJson& doc)
{
  try
  {
    readRunDocument(doc);
  }
  catch (const RunDocumentError& e)
  {
    return QString::fromUtf8(e.what());
  }
  return {};
}

UnbalanceRun madeUpUnbalance()
{
  UnbalanceRun u;
  u.speedsRpm = { 0.0, 1.0 / 3.0, 1200.0, 6000.0 };
  u.probes = { { "P1x",
                 { 0.0, 4.9406564584124654e-324, 1.2345678901234567e-5, 1e300 },
                 { 0.0, 359.99999999999994, 90.0, 1.0 / 7.0 },
                 { -2.5e-6, 3.0e-7 } },
               { "P1y", { 1e-9, 2e-9, 3e-9, 4e-9 }, { 1.0, 2.0, 3.0, 4.0 }, { 0.0, -0.0 } } };
  u.peakSpeedsRpm = { 1648.25, 1649.125 };
  u.operatingSpeedRpm = 1200.0;
  u.computeMs = 12.345;
  return u;
}

SpeedControlRun madeUpSpeedControl()
{
  SpeedControlRun s;
  s.sampleRateHz = 2048.0;
  s.durationS = 0.001953125;
  s.probes = { { "P1x", { 1e-6, -2e-6, 0.1 + 0.2 } }, { "P1y", { 0.0, 1.0 / 3.0, -1e-300 } } };
  s.shaftSpeedRpm = { 300.0, 300.5, 301.0 };
  s.referenceRpm = { 300.0, 301.0, 302.0 };
  s.motorTorqueNm = { 0.01, -0.02, 0.03 };
  s.controller = { 0.05, 0.3, 1.25, 2.5e-4 };
  s.finalSpeedRpm = 301.0;
  s.lateralBasisSize = 24;
  s.keyphasorTimesS = { 0.2, 0.4 };
  s.orbits = { { "orbit 1x", "P1x/P1y", true, { 1.0, 2.0 }, { 3.0, 4.0 }, { 0, 1 } } };
  s.waterfalls = {
    { "P1x", "Speed [rpm]", { 0.0, 5.0, 10.0 }, { 300.0, 301.0 }, { { 1, 2, 3 }, { 4, 5, 6 } } }
  };
  s.spectra = { { "P1x", { 0.0, 1.0 }, { 1e-7, 2e-7 } } };
  s.computeMs = 99.5;
  return s;
}
/// A cracked run under its weight with a force from a log: every optional part present.
TimeResponseRun madeUpTimeResponse()
{
  TimeResponseRun t;
  t.speedRpm = 900.0;
  t.sampleRateHz = 2000.0;
  t.durationS = 0.001;
  t.method = "newmark";
  t.unbalance = false;
  t.gravity = true;
  t.force = RunForce{ "hammer.csv, F", 0.125 };
  t.truncationErrorEstimate = 2.5e-5;
  t.crack = RunCrack{ 0.28, 0.3, 45.0, "cos", 0.5912, 0.25, 0.275, 0.0125 };
  t.systemDofs = 0;
  t.basisSize = 0;
  t.probes = { { "X1", { 1e-6, -2e-6, 0.1 + 0.2 } }, { "Y1", { 0.0, 1.0 / 3.0, -1e-300 } } };
  t.crackOpenFraction = { 0.0, 0.5, 1.0 };
  t.keyphasorTimesS = { 0.0667 };
  t.orbits = { { "X1/Y1", "z = 0.100 m", false, { 1.0, 2.0 }, { 3.0, 4.0 }, { 1 } } };
  t.waterfalls = { { "X1", "Time [s]", { 0.0, 5.0 }, { 0.0005 }, { { 1, 2 } } } };
  t.spectra = { { "X1", { 0.0, 1.0 }, { 1e-7, 2e-7 } } };
  t.computeMs = 7.25;
  return t;
}
} // namespace

class RunDocumentTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void modesOfTheShippedModelRoundTrip()
  {
    const model::Rotor rotor = shippedRotor();
    const sim::RotorAssembler assembler(rotor);
    const sim::ModalAnalysis analysis(assembler);
    ModesRun modes = modesRunOf(analysis, 1200.0, 8, true);
    modes.computeMs = 3.25;
    // 8 oscillatory modes, then the overdamped ones below the last (sim::ModalAnalysis::modesAt).
    QVERIFY(modes.modes.size() >= 8);
    QCOMPARE(modes.modes[0].shapeX.size(), modes.nodePositionsM.size());
    const RunResult back = throughText(modes);
    QVERIFY(std::holds_alternative<ModesRun>(back));
    QVERIFY(std::get<ModesRun>(back) == modes);
    QCOMPARE(analysisOf(back), std::string("modes"));
  }

  void campbellAndCriticalSpeedsOfTheShippedModelRoundTrip()
  {
    const model::Rotor rotor = shippedRotor();
    const sim::RotorAssembler assembler(rotor);
    const sim::ModalAnalysis analysis(assembler);
    std::vector<double> speeds;
    for (int i = 0; i <= 20; ++i)
      speeds.push_back(300.0 * i);
    const sim::CampbellDiagram diagram = sim::computeCampbell(analysis, speeds, { 6, 4 });
    sim::CriticalSpeedOptions o;
    o.minRpm = 0.0;
    o.maxRpm = 6000.0;
    o.gridSpeeds = speeds.size();
    o.orders = { 1, 2 };
    o.modeCount = 6;
    const auto critical = sim::findCriticalSpeeds(analysis, diagram, o);
    QVERIFY(!critical.empty());
    CampbellRun campbell = campbellRunOf(diagram, o.orders, critical);
    campbell.computeMs = 41.0;
    QVERIFY(std::get<CampbellRun>(throughText(campbell)) == campbell);

    CriticalSpeedsRun crit{ 0.0, 6000.0, { 1, 2 }, runCriticalSpeedsOf(critical), 7.5 };
    QVERIFY(std::get<CriticalSpeedsRun>(throughText(crit)) == crit);
    // The document holds the 1-based Campbell track as "mode", as rotortwin-cli always did.
    const RunJson doc = writeRunDocument(crit);
    QCOMPARE(doc.at("critical_speeds").at(0).at("mode").get<std::size_t>(), critical[0].track + 1);
    QCOMPARE(doc.at("critical_speeds_rpm").size(), critical.size());
  }

  void unbalanceAndSpeedControlRoundTripToTheLastBit()
  {
    const UnbalanceRun u = madeUpUnbalance();
    QVERIFY(std::get<UnbalanceRun>(throughText(u)) == u);
    const SpeedControlRun s = madeUpSpeedControl();
    QVERIFY(std::get<SpeedControlRun>(throughText(s)) == s);
    // Straight through the JSON value as well (no text in between), as the project code does.
    QVERIFY(std::get<SpeedControlRun>(readRunDocument(writeRunDocument(s))) == s);
  }

  void timeResponseRoundTripsAndIsCheckedForConsistency()
  {
    const TimeResponseRun t = madeUpTimeResponse();
    QVERIFY(std::get<TimeResponseRun>(throughText(t)) == t);
    // Without force and crack: both null, the open fraction empty, the estimate NaN as null.
    TimeResponseRun plain = t;
    plain.force.reset();
    plain.truncationErrorEstimate.reset();
    plain.crack.reset();
    plain.crackOpenFraction.clear();
    plain.method = "state-space";
    const RunJson doc = writeRunDocument(plain);
    QVERIFY(doc.at("force").is_null() && doc.at("crack").is_null());
    QVERIFY(doc.at("truncation_error_estimate").is_null());
    const auto back = std::get<TimeResponseRun>(throughText(plain));
    QVERIFY(back == plain);

    RunJson bad = writeRunDocument(t);
    bad["crack_open_fraction"].erase(0);
    QString why = refusal(bad);
    QVERIFY2(why.contains(QStringLiteral("/crack_open_fraction: has 2 values, expected 3")),
             qPrintable(why));
    bad = writeRunDocument(plain);
    bad["crack_open_fraction"] = RunJson::array({ 0.5, 0.5, 0.5 });
    why = refusal(bad);
    QVERIFY2(why.contains(QStringLiteral("/crack_open_fraction: expected an empty list")),
             qPrintable(why));
    bad = writeRunDocument(t);
    bad["probes"][1]["samples_m"].erase(0);
    why = refusal(bad);
    QVERIFY2(why.contains(QStringLiteral("/probes/1/samples_m: has 2 values, expected 3")),
             qPrintable(why));
    bad = writeRunDocument(t);
    bad["crack"]["model"] = "linear";
    why = refusal(bad);
    QVERIFY2(why.contains(QStringLiteral("/crack/model: expected")), qPrintable(why));
    bad = writeRunDocument(t);
    bad["method"] = "euler";
    why = refusal(bad);
    QVERIFY2(why.contains(QStringLiteral("/method: expected")), qPrintable(why));
    bad = writeRunDocument(t);
    bad.erase("gravity");
    why = refusal(bad);
    QVERIFY2(why.contains(QStringLiteral("/gravity: missing")), qPrintable(why));
  }

  void nonFiniteNumbersAreNullAndReadBackAsWhatTheyMean()
  {
    ModesRun m;
    m.nodePositionsM = { 0.0 };
    RunMode overdamped;
    overdamped.dampingRatio = 1.5;
    overdamped.overdamped = true;
    overdamped.logDecrement = kInf;
    overdamped.whirlIndex = kNaN;
    m.modes = { overdamped };
    const RunJson doc = writeRunDocument(m);
    QVERIFY(doc.at("modes").at(0).at("log_dec").is_null());
    QVERIFY(doc.at("modes").at(0).at("whirl_index").is_null());
    const ModesRun back = std::get<ModesRun>(throughText(m));
    // An overdamped mode's logarithmic decrement is +infinity (sim::ComplexMode); NaN stays NaN.
    QCOMPARE(back.modes[0].logDecrement, kInf);
    QVERIFY(std::isnan(back.modes[0].whirlIndex));
  }

  void missingFieldIsRefusedWithItsPath()
  {
    RunJson doc = writeRunDocument(madeUpUnbalance());
    doc["probes"][1].erase("phase_lag_deg");
    QString why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/probes/1/phase_lag_deg: missing")), qPrintable(why));
    doc = writeRunDocument(madeUpSpeedControl());
    doc["controller"].erase("ki_nm_per_rad");
    why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/controller/ki_nm_per_rad: missing")), qPrintable(why));
    doc = writeRunDocument(CriticalSpeedsRun{});
    doc.erase("compute_ms");
    why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/compute_ms: missing")), qPrintable(why));
  }

  void otherSchemaVersionsAreRefusedWithBothVersions()
  {
    RunJson doc = writeRunDocument(CriticalSpeedsRun{});
    doc["schema_version"] = kRunSchemaVersion + 1;
    QString why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/schema_version")) &&
               why.contains(QStringLiteral("newer")) &&
               why.contains(QString::number(kRunSchemaVersion + 1)) &&
               why.contains(QStringLiteral("(%1)").arg(kRunSchemaVersion)),
             qPrintable(why));
    doc["schema_version"] = 0;
    why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("older")), qPrintable(why));
    doc.erase("schema_version");
    why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/schema_version: missing")), qPrintable(why));
    doc["schema_version"] = kRunSchemaVersion;
    doc["format"] = "rotortwin-project";
    why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/format")), qPrintable(why));
  }

  void wrongKindsAndBadTextAreRefused()
  {
    RunJson doc = writeRunDocument(madeUpUnbalance());
    doc["speeds_rpm"][2] = "fast";
    QString why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/speeds_rpm/2: expected a number")), qPrintable(why));
    doc = writeRunDocument(madeUpUnbalance());
    doc["probes"][0]["amplitude_m"].erase(0);
    why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/probes/0/amplitude_m: has 3 values, expected 4")),
             qPrintable(why));
    doc = writeRunDocument(CriticalSpeedsRun{ 0, 1, { 1 }, { RunCriticalSpeed{} }, 1 });
    doc["critical_speeds"][0]["whirl"] = "sideways";
    why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("/critical_speeds/0/whirl: expected")), qPrintable(why));
    doc["analysis"] = "bode";
    why = refusal(doc);
    QVERIFY2(why.contains(QStringLiteral("unknown analysis \"bode\"")), qPrintable(why));

    for (const std::string text : { std::string("{\"format\": \"rotortwin-run\", \"x\": 1e400}"),
                                    std::string("{\"format\": "),
                                    std::string("[1, 2]") })
      try
      {
        readRunDocumentText(text, "broken.json");
        QFAIL("read a broken document");
      }
      catch (const RunDocumentError& e)
      {
        QVERIFY2(QString::fromUtf8(e.what()).startsWith(QStringLiteral("broken.json: ")), e.what());
      }
  }
};

QTEST_GUILESS_MAIN(RunDocumentTest)
#include "RunDocumentTest.moc"
