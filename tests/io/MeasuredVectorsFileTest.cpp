// The measured-vectors side file (io/MeasuredVectorsFile.h): what it reads, and each bad input
// as a RigLogError naming the file and the JSON pointer (or line:column) in plain words.
#include "io/MeasuredVectorsFile.h"
#include "TestSupport.h"
#include "io/RigLogError.h"

#include <QTemporaryDir>

using namespace rotortwin;

class MeasuredVectorsFileTest : public QObject
{
  Q_OBJECT

private slots:
  void readsEntriesWithDefaults()
  {
    const auto v = io::parseMeasuredVectors(
      R"({"vectors": [{"speed_rpm": 1200, "order": 2, "probe": "X1", "amplitude_m": 2.9e-5,
                       "phase_deg": 40}, {"speed_rpm": 900, "probe": "Y1", "amplitude_m": 0}]})",
      "v.json");
    QCOMPARE(v.size(), std::size_t(2));
    QCOMPARE(v[0].speedRpm, 1200.0);
    QCOMPARE(v[0].order, 2);
    QCOMPARE(v[0].probe, std::string("X1"));
    QCOMPARE(v[0].amplitudeM, 2.9e-5);
    QCOMPARE(v[0].phaseLagDeg, 40.0);
    // order 1 and phase 0 when absent.
    QCOMPARE(v[1].order, 1);
    QCOMPARE(v[1].phaseLagDeg, 0.0);
    QCOMPARE(v[1].pointer, std::string("/vectors/1"));
  }

  void badInput_data()
  {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("syntax") << R"({"vectors": [)"
                            << "v.json";
    QTest::newRow("not an object") << "[1, 2]"
                                   << "/: expected a JSON object";
    QTest::newRow("no list") << R"({"vectors": 3})"
                             << "/vectors: missing, or not a list";
    QTest::newRow("empty list") << R"({"vectors": []})"
                                << "/vectors: no vectors";
    QTest::newRow("text speed")
      << R"({"vectors": [{"speed_rpm": "x", "probe": "X1", "amplitude_m": 1}]})"
      << "/vectors/0/speed_rpm: must be a number, not a string";
    QTest::newRow("overflow") << R"({"vectors": [{"speed_rpm": 1e400}]})"
                              << "1e400";
    QTest::newRow("negative amplitude")
      << R"({"vectors": [{"speed_rpm": 1, "probe": "X1", "amplitude_m": -1e-6}]})"
      << "/vectors/0/amplitude_m: must not be negative";
    QTest::newRow("fractional order")
      << R"({"vectors": [{"speed_rpm": 1, "order": 1.5, "probe": "X1", "amplitude_m": 1e-6}]})"
      << "/vectors/0/order: must be a whole number";
    QTest::newRow("huge order")
      << R"({"vectors": [{"speed_rpm": 1, "order": 1e12, "probe": "X1", "amplitude_m": 1e-6}]})"
      << "/vectors/0/order: must be a whole number from 1 to 1000";
    QTest::newRow("no probe") << R"({"vectors": [{"speed_rpm": 1, "amplitude_m": 1e-6}]})"
                              << "/vectors/0/probe: must be the probe's name";
    QTest::newRow("missing amplitude") << R"({"vectors": [{"speed_rpm": 1, "probe": "X1"}]})"
                                       << "/vectors/0: missing \"amplitude_m\"";
  }

  void badInput()
  {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    try
    {
      io::parseMeasuredVectors(text.toStdString(), "v.json");
      QFAIL("accepted");
    }
    catch (const io::RigLogError& e)
    {
      QCOMPARE(QString::fromStdString(e.file()), QString("v.json"));
      QVERIFY2(QString(e.what()).contains(expected), e.what());
      QVERIFY2(!QString(e.what()).contains("json.exception"), e.what());
    }
  }

  void folderIsNotAVectorsFile()
  {
    QTemporaryDir dir;
    try
    {
      io::readMeasuredVectors(dir.path().toStdString());
      QFAIL("accepted");
    }
    catch (const io::RigLogError& e)
    {
      QVERIFY2(QString(e.what()).contains("is a folder, not a vectors file"), e.what());
    }
  }
};

QTEST_GUILESS_MAIN(MeasuredVectorsFileTest)
#include "MeasuredVectorsFileTest.moc"
