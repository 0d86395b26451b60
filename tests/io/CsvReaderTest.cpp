// CSV/TSV reader: dialect detection, time columns, units, bad input with line and column,
// streaming with progress and cancellation. Files are written here; expected values are the
// numbers written (exact: std::from_chars is correctly rounded, and %.17g round-trips).

#include "io/CsvReader.h"
#include "TestSupport.h"
#include "io/RigLogReader.h"

#include <QTemporaryDir>

#include <atomic>
#include <cstdio>
#include <fstream>

using namespace rotortwin;

class CsvReaderTest : public QObject
{
  Q_OBJECT

private slots:
  void dialects_data()
  {
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("rate");   // stated rate (0 = none)
    QTest::addColumn<QString>("first"); // name of the first channel
    QTest::addColumn<QString>("unit");  // its unit
    QTest::addColumn<double>("expectedRate");
    QTest::addColumn<double>("lastValue"); // last sample of the first channel
    QTest::addColumn<int>("channels");

    QTest::newRow("comma, header, time column, [unit]")
      << "time [s],X1 [mm],Y1 [mm]\n0,1.5,2\n0.001,2.5,3\n0.002,-3.5e-1,4\n"
      << 0.0 << "X1"
      << "mm" << 1000.0 << -0.35 << 2;
    QTest::newRow("semicolon, decimal comma, (unit)")
      << "Zeit (ms);Kraft (N)\n0,0;1,25\n0,5;2,5\n1,0;-0,75\n"
      << 0.0 << "Kraft"
      << "N" << 2000.0 << -0.75 << 1;
    QTest::newRow("tab, time in ms, CRLF") << "t [ms]\tacc\r\n10\t1\r\n20\t2\r\n30\t3\r\n"
                                           << 0.0 << "acc"
                                           << "" << 100.0 << 3.0 << 1;
    QTest::newRow("whitespace, no header, stated rate") << "  1.0   2.0\n  3.0   4.0\n  5.0   6.0\n"
                                                        << 50.0 << "ch1"
                                                        << "" << 50.0 << 5.0 << 2;
    QTest::newRow("comment rate, units row, quoted names")
      << "# sample rate: 2560 Hz\n\"a\",\"b\"\nV,g\n1,2\n3,4\n"
      << 0.0 << "a"
      << "V" << 2560.0 << 3.0 << 2;
    QTest::newRow("single column") << "x\n1\n2\n3\n4\n"
                                   << 10.0 << "x"
                                   << "" << 10.0 << 4.0 << 1;
    QTest::newRow("tab with decimal comma, blank trailing lines")
      << "time\tv\n0\t1,5\n0,25\t2,5\n\n\n"
      << 0.0 << "v"
      << "" << 4.0 << 2.5 << 1;
    QTest::newRow("stated rate agrees with time column") << "time,v\n0,1\n0.1,2\n0.2,3\n"
                                                         << 10.0 << "v"
                                                         << "" << 10.0 << 3.0 << 1;
  }

  void dialects()
  {
    QFETCH(QString, text);
    QFETCH(double, rate);
    QFETCH(QString, first);
    QFETCH(QString, unit);
    QFETCH(double, expectedRate);
    QFETCH(double, lastValue);
    QFETCH(int, channels);
    io::ReadOptions o;
    o.sampleRateHz = rate;
    const io::RigLog log = io::parseCsv(text.toStdString(), "mem.csv", o);
    QCOMPARE(static_cast<int>(log.channels.size()), channels);
    const io::Channel& c = log.channels.front();
    QCOMPARE(QString::fromStdString(c.name), first);
    QCOMPARE(QString::fromStdString(c.unit), unit);
    RT_COMPARE_REL(c.sampleRateHz, expectedRate, 1e-12);
    QCOMPARE(c.samples.back(), lastValue);
  }

  // Start offset from the time column (exact: 0.5 s from the first time stamp).
  void startOffset()
  {
    const io::RigLog log = io::parseCsv("time,v\n0.5,1\n0.75,2\n1.0,3\n", "mem.csv");
    QCOMPARE(log.channels.front().startOffsetS, 0.5);
    QCOMPARE(log.channels.front().sampleRateHz, 4.0);
  }

  // A last line without a line break may be a line cut short: it is read, and a warning with
  // its line number says that its last value may have lost digits. A file ending in a line
  // break gets no warning.
  void unterminatedLastLineWarns()
  {
    io::ReadOptions o;
    o.sampleRateHz = 10.0;
    const io::RigLog cut = io::parseCsv("a,b\n1,2\n3,4", "cut.csv", o);
    QCOMPARE(cut.channels.front().samples.size(), std::size_t(2));
    QCOMPARE(cut.warnings.size(), std::size_t(1));
    QVERIFY2(cut.warnings.front().find("cut.csv:3:") == 0, cut.warnings.front().c_str());
    QVERIFY2(cut.warnings.front().find("line break") != std::string::npos,
             cut.warnings.front().c_str());
    const io::RigLog whole = io::parseCsv("a,b\n1,2\n3,4\n", "whole.csv", o);
    QVERIFY(whole.warnings.empty());
  }

  void badInput_data()
  {
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("rate");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("needle");
    QTest::newRow("text in a number column") << "time,a,b\n0,1,2\n1,x7,3\n"
                                             << 0.0 << 3 << 2 << "not a number";
    QTest::newRow("ragged row (short)") << "time,a,b\n0,1,2\n1,2\n2,3,4\n"
                                        << 0.0 << 3 << 3 << "ragged";
    QTest::newRow("ragged row (long)") << "time,a,b\n0,1,2\n1,2,3,4\n" << 0.0 << 3 << 4 << "ragged";
    QTest::newRow("truncated last row")
      << "time,a,b\n0,1,2\n1,2,3\n2,3" << 0.0 << 4 << 3 << "truncated";
    QTest::newRow("NaN") << "time,a\n0,1\n1,nan\n" << 0.0 << 3 << 2 << "NaN";
    QTest::newRow("Inf") << "a\n1\ninf\n" << 5.0 << 3 << 1 << "infinite";
    QTest::newRow("empty field") << "time,a,b\n0,,2\n" << 0.0 << 2 << 2 << "empty value";
    QTest::newRow("duplicate channel names") << "time,a,a\n0,1,2\n" << 0.0 << 1 << 3 << "duplicate";
    QTest::newRow("time goes backwards") << "time,a\n0,1\n1,2\n0.5,3\n"
                                         << 0.0 << 4 << 1 << "backwards";
    QTest::newRow("time repeats") << "time,a\n0,1\n0,2\n" << 0.0 << 3 << 1 << "backwards";
    QTest::newRow("non-uniform time") << "time,a\n0,1\n1,2\n3,3\n"
                                      << 0.0 << 4 << 1 << "non-uniform";
    QTest::newRow("no rate") << "a,b\n1,2\n3,4\n" << 0.0 << 0 << 0 << "sample rate";
    QTest::newRow("rate disagrees") << "time,a\n0,1\n1,2\n" << 10.0 << 0 << 0 << "stated";
    QTest::newRow("empty file") << "" << 0.0 << 0 << 0 << "empty";
    QTest::newRow("only comments") << "# nothing\n\n" << 0.0 << 0 << 0 << "empty";
    QTest::newRow("header only") << "time,a\n" << 0.0 << 0 << 0 << "no data";
    QTest::newRow("bad time unit") << "time [furlong],a\n0,1\n" << 0.0 << 1 << 1 << "unit";
  }

  void badInput()
  {
    QFETCH(QString, text);
    QFETCH(double, rate);
    QFETCH(int, line);
    QFETCH(int, column);
    QFETCH(QString, needle);
    io::ReadOptions o;
    o.sampleRateHz = rate;
    try
    {
      io::parseCsv(text.toStdString(), "bad.csv", o);
      QFAIL("expected RigLogError");
    }
    catch (const io::RigLogError& e)
    {
      QCOMPARE(e.file(), std::string("bad.csv"));
      QVERIFY2(QString(e.what()).contains(needle, Qt::CaseInsensitive), e.what());
      QVERIFY2(e.line() == static_cast<std::size_t>(line), e.what());
      QVERIFY2(e.column() == static_cast<std::size_t>(column), e.what());
    }
  }

  // A file of about 12 MB in several 4 MiB blocks: every value comes back exactly, progress
  // ends at the file size, and lines spanning block boundaries are not lost.
  void streamingFile()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("big.csv").toStdString();
    const std::size_t rows = 300000;
    {
      std::FILE* f = std::fopen(path.c_str(), "wb");
      QVERIFY(f);
      std::fprintf(f, "time [s],X1 [V],Y1 [V]\n");
      for (std::size_t i = 0; i < rows; ++i)
        std::fprintf(f,
                     "%.17g,%.17g,%.17g\n",
                     static_cast<double>(i) * 1e-4,
                     std::sin(static_cast<double>(i) * 0.01),
                     1.0 / (1.0 + static_cast<double>(i)));
      std::fclose(f);
    }
    io::ReadOptions o;
    std::uint64_t last = 0, total = 0;
    int calls = 0;
    bool monotonic = true;
    o.progress = [&](std::uint64_t done, std::uint64_t all) -> bool
    {
      monotonic = monotonic && done >= last;
      last = done;
      total = all;
      ++calls;
      return true;
    };
    const io::RigLog log = io::readRigLog(path, o);
    QVERIFY(calls >= 3);
    QVERIFY(monotonic);
    QCOMPARE(last, total);
    QCOMPARE(log.channels.size(), std::size_t(2));
    const io::Channel* x = log.find("X1");
    QVERIFY(x);
    QCOMPARE(x->samples.size(), rows);
    for (std::size_t i = 0; i < rows; i += 997)
      QCOMPARE(x->samples[i], std::sin(static_cast<double>(i) * 0.01));
    QCOMPARE(log.find("Y1")->samples.back(), 1.0 / static_cast<double>(rows));
    RT_COMPARE_REL(x->sampleRateHz, 1e4, 1e-9);
    // Reserved from the file-size estimate: no more than 10 % slack after the import.
    QVERIFY(x->samples.capacity() <= rows + rows / 10);

    // Cancel from the callback, and from the flag.
    o.progress = [](std::uint64_t, std::uint64_t) { return false; };
    QVERIFY_THROWS_EXCEPTION(io::ImportCancelled, io::readRigLog(path, o));
    std::atomic<bool> cancel{ true };
    io::ReadOptions o2;
    o2.cancel = &cancel;
    QVERIFY_THROWS_EXCEPTION(io::ImportCancelled, io::readRigLog(path, o2));
  }

  // Extensions and content: .tsv and an unknown extension with CSV text both read as CSV.
  void dispatch()
  {
    QTemporaryDir dir;
    for (const char* name : { "a.tsv", "a.txt", "a.dat" })
    {
      const std::string path = dir.filePath(name).toStdString();
      std::ofstream(path) << "time\tv\n0\t1\n0.5\t2\n";
      QCOMPARE(io::detectRigLogFormat(path), std::string("csv"));
      QCOMPARE(io::readRigLog(path).channels.front().sampleRateHz, 2.0);
    }
    const std::string empty = dir.filePath("empty.csv").toStdString();
    std::ofstream(empty).flush();
    QVERIFY_THROWS_EXCEPTION(io::RigLogError, io::readRigLog(empty));
    QVERIFY_THROWS_EXCEPTION(io::RigLogError,
                             io::readRigLog(dir.filePath("missing.csv").toStdString()));
  }

  void detectDialect()
  {
    const io::CsvDialect d = io::detectCsvDialect("a;b\n1,5;2,5\n3,5;4\n");
    QCOMPARE(d.delimiter, ';');
    QCOMPARE(d.decimal, ',');
    QVERIFY(d.hasHeader);
    QCOMPARE(d.headerLines, std::size_t(1));
  }
};

QTEST_GUILESS_MAIN(CsvReaderTest)
#include "CsvReaderTest.moc"
