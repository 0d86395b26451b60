// Channel maps: JSON in and out, scaling by sensitivity (7.874 V/mm: the Bently Nevada 3300
// proximity probe sensitivity, 200 mV/mil), probes placed, keyphasor set; bad maps named.

#include "io/ChannelMap.h"
#include "TestSupport.h"
#include "io/CsvReader.h"
#include "io/RigLogReader.h"

#include <QTemporaryDir>

#include <fstream>

using namespace rotortwin;

namespace
{

const char* const kMap = R"({
  "rig": "RK4 lab rig",
  "channels": [
    { "channel": "ai0", "probe": "X1", "station": "1", "angle_deg": 45,
      "sensitivity": 7.874, "sensitivity_unit": "V/mm" },
    { "channel": "ai1", "probe": "Y1", "station": 1, "angle_deg": 135,
      "sensitivity": 200, "sensitivity_unit": "mV/mil" },
    { "channel": "ai6", "probe": "KP", "keyphasor": true },
    { "channel": "acc*", "scale": 9.80665, "unit": "m/s^2" },
    { "channel": "spare", "comment": "not wired" }
  ] })";

io::RigLog sampleLog()
{
  io::RigLog log;
  log.sourcePath = "run.csv";
  log.channels.push_back({ "ai0", "V", 1000.0, 0.0, { 7.874, -3.937 }, std::nullopt });
  log.channels.push_back({ "ai1", "mV", 1000.0, 0.0, { 200.0, 0.0 }, std::nullopt });
  log.channels.push_back({ "ai6", "V", 1000.0, 0.0, { 0.0, -10.0 }, std::nullopt });
  log.channels.push_back({ "acc_de", "g", 1000.0, 0.0, { 1.0, 2.0 }, std::nullopt });
  return log;
}

} // namespace

class ChannelMapTest : public QObject
{
  Q_OBJECT

private slots:
  // 7.874 V at 7.874 V/mm is 1 mm = 1e-3 m; 200 mV at 200 mV/mil is 1 mil = 25.4e-6 m;
  // 1 g = 9.80665 m/s^2 (standard gravity). Relative 1e-12.
  void applyScalesAndPlaces()
  {
    const io::ChannelMap map = io::ChannelMap::fromJson(kMap, "rig.json");
    QCOMPARE(map.rigName, std::string("RK4 lab rig"));
    io::RigLog log = sampleLog();
    map.apply(log);
    const io::Channel* x = log.find("X1");
    QVERIFY(x);
    QCOMPARE(x->unit, std::string("m"));
    RT_COMPARE_REL(x->samples[0], 1e-3, 1e-12);
    RT_COMPARE_REL(x->samples[1], -0.5e-3, 1e-12);
    QVERIFY(x->probe);
    QCOMPARE(x->probe->station, std::string("1"));
    QCOMPARE(x->probe->angleDeg, 45.0);
    QCOMPARE(x->probe->sourceChannel, std::string("ai0"));
    const io::Channel* y = log.find("Y1");
    QVERIFY(y);
    RT_COMPARE_REL(y->samples[0], 25.4e-6, 1e-12);
    QCOMPARE(y->probe->angleDeg, 135.0);
    QVERIFY(log.keyphasorChannel);
    QCOMPARE(log.channels[*log.keyphasorChannel].name, std::string("KP"));
    const io::Channel* acc = log.find("acc_de");
    QVERIFY(acc);
    QCOMPARE(acc->unit, std::string("m/s^2"));
    RT_COMPARE_REL(acc->samples[1], 2.0 * 9.80665, 1e-12);
    QCOMPARE(log.warnings.size(), std::size_t(1)); // "spare" matched nothing
  }

  void saveAndLoad()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("map.json").toStdString();
    const io::ChannelMap map = io::ChannelMap::fromJson(kMap, "rig.json");
    map.save(path);
    const io::ChannelMap back = io::ChannelMap::load(path);
    QCOMPARE(back.entries.size(), map.entries.size());
    io::RigLog a = sampleLog(), b = sampleLog();
    map.apply(a);
    back.apply(b);
    for (std::size_t i = 0; i < a.channels.size(); ++i)
    {
      QCOMPARE(b.channels[i].name, a.channels[i].name);
      QCOMPARE(b.channels[i].unit, a.channels[i].unit);
      QCOMPARE(b.channels[i].samples, a.channels[i].samples);
    }
  }

  // Through readRigLog: the map applies on import.
  void onImport()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("run.csv").toStdString();
    {
      std::ofstream out(path);
      out << "time [s],ai0 [V],ai6 [V]\n0,7.874,0\n0.001,0,5\n";
    }
    io::ReadOptions o;
    o.channelMap = io::ChannelMap::fromJson(kMap, "rig.json");
    const io::RigLog log = io::readRigLog(path, o);
    QVERIFY(log.find("X1"));
    RT_COMPARE_REL(log.find("X1")->samples[0], 1e-3, 1e-12);
    QCOMPARE(log.channels[log.keyphasorChannel.value()].name, std::string("KP"));
  }

  void badMaps_data()
  {
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("needle");
    QTest::newRow("malformed") << R"({"channels": [ {"channel": "a",, } ]})"
                               << "byte";
    QTest::newRow("not an object") << "[1,2]"
                                   << "object";
    QTest::newRow("no channels") << R"({"rig": "x"})"
                                 << "channels";
    QTest::newRow("unknown key") << R"({"channels": [{"channel": "a", "angel_deg": 4}]})"
                                 << "channels[0].angel_deg";
    QTest::newRow("missing channel") << R"({"channels": [{"probe": "X1"}]})"
                                     << "missing";
    QTest::newRow("bad sensitivity unit")
      << R"({"channels": [{"channel": "a", "sensitivity": 1, "sensitivity_unit": "V/furlong"}]})"
      << "unknown unit";
    QTest::newRow("scale and sensitivity")
      << R"({"channels": [{"channel": "a", "scale": 2, "sensitivity": 1, "sensitivity_unit": "V/mm"}]})"
      << "not both";
    QTest::newRow("zero scale") << R"({"channels": [{"channel": "a", "scale": 0}]})"
                                << "zero";
    QTest::newRow("angle as text") << R"({"channels": [{"channel": "a", "angle_deg": "x"}]})"
                                   << "number";
    QTest::newRow("duplicate probe")
      << R"({"channels": [{"channel": "a", "probe": "X1"}, {"channel": "b", "probe": "X1"}]})"
      << "duplicate";
    QTest::newRow("two keyphasors")
      << R"({"channels": [{"channel": "a", "keyphasor": true}, {"channel": "b", "keyphasor": true}]})"
      << "second keyphasor";
    // Found by fuzz_channelmap (issue 13): the library's out_of_range escaped fromJson.
    QTest::newRow("number overflow") << R"({"channels": 1e400})"
                                     << "line 1, column 14: the number 1e400 is too large";
    QTest::newRow("overflow in an entry") << R"({"channels": [{"channel": "a", "scale": -1e999}]})"
                                          << "-1e999 is too large";
  }

  void badMaps()
  {
    QFETCH(QString, json);
    QFETCH(QString, needle);
    try
    {
      io::ChannelMap::fromJson(json.toStdString(), "bad.json");
      QFAIL("expected RigLogError");
    }
    catch (const io::RigLogError& e)
    {
      QCOMPARE(e.file(), std::string("bad.json"));
      QVERIFY2(QString(e.what()).contains(needle), e.what());
      QVERIFY2(!QString(e.what()).contains("json.exception"), e.what());
    }
  }

  // Found by hand-made bad inputs: a folder given as a map read as malformed JSON.
  void folderIsNotAMap()
  {
    QTemporaryDir dir;
    try
    {
      io::ChannelMap::load(dir.path().toStdString());
      QFAIL("expected RigLogError");
    }
    catch (const io::RigLogError& e)
    {
      QVERIFY2(QString(e.what()).contains("is a folder"), e.what());
    }
  }

  // Applying: a unit that does not fit the sensitivity, and two channels mapped to one name;
  // the log is left as it was.
  void badApply()
  {
    io::ChannelMap map = io::ChannelMap::fromJson(
      R"({"channels": [{"channel": "ai0", "sensitivity": 7.874, "sensitivity_unit": "V/mm"}]})",
      "m.json");
    io::RigLog log = sampleLog();
    log.channels[0].unit = "g";
    QVERIFY_THROWS_EXCEPTION(io::RigLogError, map.apply(log));
    QCOMPARE(log.channels[0].samples[0], 7.874);
    io::ChannelMap clash =
      io::ChannelMap::fromJson(R"({"channels": [{"channel": "ai0", "probe": "ai1"}]})", "c.json");
    log = sampleLog();
    QVERIFY_THROWS_EXCEPTION(io::RigLogError, clash.apply(log));
    QCOMPARE(log.channels[0].name, std::string("ai0"));
  }
};

QTEST_GUILESS_MAIN(ChannelMapTest)
#include "ChannelMapTest.moc"
