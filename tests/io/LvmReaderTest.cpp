// LabVIEW .lvm reader on the real cantilever FFT export and on small files written here.

#include "io/LvmReader.h"
#include "TestSupport.h"
#include "io/RigLogReader.h"

#include <QTemporaryDir>

#include <algorithm>
#include <fstream>

using namespace rotortwin;

namespace
{

const char* const kFileHeader = "LabVIEW Measurement\t\n"
                                "Writer_Version\t2\n"
                                "Reader_Version\t2\n"
                                "Separator\tTab\n"
                                "Decimal_Separator\t.\n"
                                "Multi_Headings\tYes\n"
                                "X_Columns\tOne\n"
                                "Time_Pref\tRelative\n"
                                "Date\t2024/03/01\n"
                                "Time\t10:00:00.5\n"
                                "***End_of_Header***\t\n"
                                "\t\n";

std::string segmentHeader(int samples, const char* deltaX = "0.001")
{
  return std::string("Channels\t2\t\t\n") + "Samples\t" + std::to_string(samples) + "\t" +
         std::to_string(samples) + "\t\n" + "Y_Unit_Label\tV\tV\t\n" +
         "X_Dimension\tTime\tTime\t\n" + "X0\t0.0\t0.0\t\n" + "Delta_X\t" + deltaX + "\t" + deltaX +
         "\t\n" + "***End_of_Header***\t\t\t\n" + "X_Value\tX1\tY1\tComment\n";
}

} // namespace

class LvmReaderTest : public QObject
{
  Q_OBJECT

private slots:
  // tests/data/real/cantilever-impulse-fft/FFT_data.lvm: README states 0.085333 Hz lines from
  // 0 to 12.8 kHz, magnitude in dB, unit g. The file has 150024 lines (wc -l): 23 header and
  // title lines, 150000 data rows (its Samples field), one blank line. Checked: 150000 lines,
  // spacing 0.085333 Hz (1e-6 relative), dB flagged, and the three largest peaks in the
  // bands around the stated natural frequencies 6.62, 41.4 and 117.5 Hz within 1 % of them.
  void cantileverFft()
  {
    const std::string path = test::dataPath("real/cantilever-impulse-fft/FFT_data.lvm");
    std::ifstream in(path, std::ios::binary);
    const auto newlines =
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
    QCOMPARE(newlines, 150024L);

    const io::RigLog log = io::readRigLog(path);
    QVERIFY(log.channels.empty());
    QCOMPARE(log.spectra.size(), std::size_t(1));
    const io::SpectrumChannel& s = log.spectra.front();
    QCOMPARE(s.name, std::string("Acceleration (FFT - (RMS))"));
    QCOMPARE(s.unit, std::string("g"));
    QVERIFY(s.magnitudeOnly);
    QVERIFY(s.decibel);
    QCOMPARE(static_cast<long>(s.values.size()), newlines - 23 - 1);
    QCOMPARE(s.frequencyHz.front(), 0.0);
    RT_COMPARE_REL(s.frequencyHz[1] - s.frequencyHz[0], 0.085333, 1e-6);
    RT_COMPARE_REL(s.frequencyHz.back(), 12799.914667, 1e-9);
    QCOMPARE(log.startTime, std::string("2022-05-18T15:22:14.1118097305297851562"));

    auto peakIn = [&](double lo, double hi)
    {
      double best = -1e300, at = 0.0;
      for (std::size_t i = 0; i < s.values.size(); ++i)
        if (s.frequencyHz[i] > lo && s.frequencyHz[i] < hi && s.values[i].real() > best)
        {
          best = s.values[i].real();
          at = s.frequencyHz[i];
        }
      return at;
    };
    RT_COMPARE_REL(peakIn(5.0, 8.0), 6.62, 0.01);
    RT_COMPARE_REL(peakIn(35.0, 48.0), 41.4, 0.01);
    RT_COMPARE_REL(peakIn(100.0, 130.0), 117.5, 0.01);
  }

  // Time-domain file with two segments (the second continues the first), one X column.
  // Exact: rate 1/0.001 = 1000 Hz, 5 samples, values as written.
  void timeSegments()
  {
    std::string t = kFileHeader + segmentHeader(3) + "0.000\t1.0\t-1.0\t\n0.001\t2.0\t-2.0\n" +
                    "0.002\t3.0\t-3.0\n\n" + segmentHeader(2) + "0.003\t4.0\t-4.0\n" +
                    "0.004\t5.0\t-5.0\n";
    const io::RigLog log = io::parseLvm(t, "mem.lvm");
    QCOMPARE(log.channels.size(), std::size_t(2));
    const io::Channel* x = log.find("X1");
    QVERIFY(x);
    QCOMPARE(x->unit, std::string("V"));
    QCOMPARE(x->sampleRateHz, 1000.0);
    QCOMPARE(x->samples, (std::vector<double>{ 1, 2, 3, 4, 5 }));
    QCOMPARE(log.find("Y1")->samples.back(), -5.0);
    QCOMPARE(log.startTime, std::string("2024-03-01T10:00:00.5"));
  }

  // Decimal comma and comma... LabVIEW writes Decimal_Separator "," with Tab separators.
  void decimalComma()
  {
    std::string head = kFileHeader;
    head.replace(head.find("Decimal_Separator\t."), 19, "Decimal_Separator\t,");
    std::string seg = segmentHeader(2, "0,5");
    seg.replace(seg.find("X0\t0.0\t0.0"), 11, "X0\t0,0\t0,0");
    const std::string t = head + seg + "0,0\t1,25\t-0,5\n0,5\t2,5\t1e-3\n";
    const io::RigLog log = io::parseLvm(t, "comma.lvm");
    QCOMPARE(log.find("X1")->sampleRateHz, 2.0);
    QCOMPARE(log.find("X1")->samples, (std::vector<double>{ 1.25, 2.5 }));
    QCOMPARE(log.find("Y1")->samples, (std::vector<double>{ -0.5, 1e-3 }));
  }

  void badInput_data()
  {
    QTest::addColumn<QString>("body");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("needle");
    // Line numbers: the file header is 12 lines, the segment header and title 8 more, so the
    // first data row is line 21.
    const std::string ok = kFileHeader + segmentHeader(2);
    QTest::newRow("text in a number column")
      << QString::fromStdString(ok + "0.000\t1.0\t-1.0\n0.001\tabc\t-2.0\n") << 22
      << "not a number";
    QTest::newRow("ragged row") << QString::fromStdString(ok + "0.000\t1.0\t-1.0\n0.001\t2.0\n")
                                << 22 << "ragged";
    QTest::newRow("NaN") << QString::fromStdString(ok + "0.000\t1.0\t-1.0\n0.001\tNaN\t2\n") << 22
                         << "NaN";
    QTest::newRow("X backwards") << QString::fromStdString(ok + "0.001\t1.0\t-1.0\n0.000\t2\t2\n")
                                 << 22 << "backwards";
    QTest::newRow("truncated (fewer rows than Samples)")
      << QString::fromStdString(ok + "0.000\t1.0\t-1.0\n") << 0 << "truncated";
    // Cut inside the last number ("-2.5" lost its ".5"): the row count still matches Samples,
    // but the row has no line break, which LabVIEW always writes.
    QTest::newRow("cut inside the last row")
      << QString::fromStdString(ok + "0.000\t1.0\t-1.0\n0.001\t2.0\t-2") << 22 << "cut short";
    QTest::newRow("truncated header")
      << QString::fromStdString(std::string(kFileHeader).substr(0, 60)) << 0 << "End_of_Header";
    QTest::newRow("duplicate channel names")
      << QString::fromStdString(kFileHeader +
                                segmentHeader(1).replace(segmentHeader(1).find("Y1"), 2, "X1") +
                                "0\t1\t2\n")
      << 20 << "duplicate";
    QTest::newRow("empty file") << QString() << 0 << "empty";
    QTest::newRow("not LVM") << "hello\n" << 1 << "LabVIEW";
  }

  // Every bad input: RigLogError naming the file, the line where known, and the problem.
  void badInput()
  {
    QFETCH(QString, body);
    QFETCH(int, line);
    QFETCH(QString, needle);
    try
    {
      io::parseLvm(body.toStdString(), "bad.lvm");
      QFAIL("expected RigLogError");
    }
    catch (const io::RigLogError& e)
    {
      QCOMPARE(e.file(), std::string("bad.lvm"));
      QVERIFY2(QString(e.what()).contains(needle, Qt::CaseInsensitive), e.what());
      if (line > 0)
        QVERIFY2(e.line() == static_cast<std::size_t>(line), e.what());
    }
  }
};

QTEST_GUILESS_MAIN(LvmReaderTest)
#include "LvmReaderTest.moc"
