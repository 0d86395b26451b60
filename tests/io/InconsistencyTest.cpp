// Inconsistent files, reader by reader (issue 13, item 3): a header that promises more than the
// body holds, channels of unequal length, a wrong sample-rate field (zero, negative, NaN,
// absurd), NaN and Inf samples, time stamps that repeat or go backwards. Each must be a
// RigLogError naming the file and the place (line, byte offset, element or field), or, where
// the format lets channels differ, a read that keeps what the file holds and says so in the
// log's warnings (documented in the reader's header). Never a log with filled-in samples.
//
// The files are made from the shared real data where the format allows: the CWRU 12 kHz
// inner-race record (its drive-end and fan-end samples go into CSV, LVM, UFF, WAV and MAT
// files), the cantilever .lvm itself, and the RK 4 run-up table. Classes a format cannot
// express are named in each function's comment.
//
// "Absurd" sample rates: above 1e10 Hz (10 GS/s, beyond any rig or scope export) or below
// 1e-6 Hz (one sample in 11.6 days) are refused by every reader (io/SampleRate.h).

#include "TestSupport.h"
#include "io/CsvReader.h"
#include "io/LvmReader.h"
#include "io/MatReader.h"
#include "io/MeasuredVectorsFile.h"
#include "io/RigLogReader.h"
#include "io/UffFile.h"
#include "io/VectorTable.h"
#include "io/WavReader.h"

#include <matio.h>

#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

using namespace rotortwin;

namespace
{

const std::filesystem::path kData = std::filesystem::path(ROTORTWIN_TEST_DATA_DIR) / "real";

std::string readBytes(const std::filesystem::path& p)
{
  std::ifstream in(p, std::ios::binary);
  return { std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>() };
}

void writeBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// The first n samples of the CWRU 12 kHz inner-race record's drive-end and fan-end channels.
struct RealSamples
{
  std::vector<double> de, fe;
  double rateHz = 0.0;
};

const RealSamples& cwru(std::size_t n = 4000)
{
  static RealSamples s = [n]
  {
    const io::RigLog log =
      io::readRigLog((kData / "cwru-bearing" / "12k_Drive_End_IR007_0_105.mat").string());
    RealSamples r;
    r.de.assign(log.find("X105_DE_time")->samples.begin(),
                log.find("X105_DE_time")->samples.begin() + static_cast<std::ptrdiff_t>(n));
    r.fe.assign(log.find("X105_FE_time")->samples.begin(),
                log.find("X105_FE_time")->samples.begin() + static_cast<std::ptrdiff_t>(n));
    r.rateHz = log.find("X105_DE_time")->sampleRateHz;
    return r;
  }();
  return s;
}

std::string number(double v)
{
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// What reading gave: the error (file, line, byte, message) or the log.
struct Outcome
{
  bool threw = false;
  std::string what, file;
  std::size_t line = 0;
  std::int64_t byteOffset = -1;
  io::RigLog log;
};

Outcome readAs(const std::string& path, const io::ReadOptions& options = {})
{
  Outcome o;
  try
  {
    o.log = io::readRigLog(path, options);
  }
  catch (const io::RigLogError& e)
  {
    o.threw = true;
    o.what = e.what();
    o.file = e.file();
    o.line = e.line();
    o.byteOffset = e.byteOffset();
  }
  return o;
}

/// How an error must say where the problem is.
enum class Place
{
  Line,       ///< a line number (text formats); `at` is the line when not 0
  Byte,       ///< a byte offset (binary formats)
  LineOrByte, ///< either (UFF 58b: ASCII records around binary data)
  InText,     ///< the message names it (`text`: an element, a variable, a field)
};

/// Checks a named error: the file, the place and a word of the problem.
#define EXPECT_NAMED_ERROR(outcome, path, place, at, needle)                                       \
  do                                                                                               \
  {                                                                                                \
    const Outcome& o_ = (outcome);                                                                 \
    QVERIFY2(o_.threw, qPrintable(QString("read without error: ") + (needle)));                    \
    QVERIFY2(o_.file == (path), qPrintable("wrong file in: " + QString::fromStdString(o_.what)));  \
    QVERIFY2(o_.what.find(needle) != std::string::npos,                                            \
             qPrintable(QString("'%1' not in: %2").arg(needle, QString::fromStdString(o_.what)))); \
    switch (place)                                                                                 \
    {                                                                                              \
      case Place::Line:                                                                            \
        QVERIFY2(o_.line > 0, qPrintable("no line in: " + QString::fromStdString(o_.what)));       \
        if ((at) != 0)                                                                             \
          QVERIFY2(                                                                                \
            o_.line == std::size_t(at),                                                            \
            qPrintable(                                                                            \
              QString("line %1 expected: %2").arg(at).arg(QString::fromStdString(o_.what))));      \
        break;                                                                                     \
      case Place::Byte:                                                                            \
        QVERIFY2(o_.byteOffset >= 0,                                                               \
                 qPrintable("no byte in: " + QString::fromStdString(o_.what)));                    \
        break;                                                                                     \
      case Place::LineOrByte:                                                                      \
        QVERIFY2(o_.line > 0 || o_.byteOffset >= 0,                                                \
                 qPrintable("no line or byte in: " + QString::fromStdString(o_.what)));            \
        break;                                                                                     \
      case Place::InText:                                                                          \
        break;                                                                                     \
    }                                                                                              \
  } while (false)

/// Replaces the first occurrence of `from` in `text` (which must hold it).
std::string replaced(std::string text, const std::string& from, const std::string& to)
{
  const auto at = text.find(from);
  if (at == std::string::npos)
    qFatal("replaced: '%s' not found", from.c_str());
  return text.replace(at, from.size(), to);
}

/// Line `n` (1-based) of `text` replaced by `line` (without its break).
std::string withLine(const std::string& text, std::size_t n, const std::string& line)
{
  std::size_t begin = 0;
  for (std::size_t i = 1; i < n; ++i)
    begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.substr(0, begin) + line + text.substr(end);
}

std::string lineOf(const std::string& text, std::size_t n)
{
  std::size_t begin = 0;
  for (std::size_t i = 1; i < n; ++i)
    begin = text.find('\n', begin) + 1;
  return text.substr(begin, text.find('\n', begin) - begin);
}

const char* const kBadRates[] = { "0", "-12000", "nan", "1e300", "1e-300" };

void writeMat(const std::string& path,
              mat_ft version,
              const std::vector<std::pair<std::string, std::vector<double>>>& vars)
{
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, version);
  QVERIFY(mat);
  for (const auto& [name, values] : vars)
  {
    size_t dims[2] = { values.size(), 1 };
    matvar_t* v = Mat_VarCreate(name.c_str(),
                                MAT_C_DOUBLE,
                                MAT_T_DOUBLE,
                                2,
                                dims,
                                const_cast<double*>(values.data()),
                                MAT_F_DONT_COPY_DATA);
    QVERIFY(v);
    QCOMPARE(Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE), 0);
    Mat_VarFree(v);
  }
  Mat_Close(mat);
}

} // namespace

class InconsistencyTest : public QObject
{
  Q_OBJECT

  QTemporaryDir m_dir;
  std::string path(const char* name) const { return m_dir.filePath(name).toStdString(); }

  /// The CWRU samples as a CSV log with a time column (12 kHz, 1/12000 s steps).
  std::string cwruCsv(std::size_t rows = 2000) const
  {
    std::string csv = "time,de,fe\n";
    for (std::size_t i = 0; i < rows; ++i)
      csv += number(static_cast<double>(i) / cwru().rateHz) + "," + number(cwru().de[i]) + "," +
             number(cwru().fe[i]) + "\n";
    return csv;
  }

  /// The CWRU samples as a LabVIEW time-series .lvm (one segment, two channels, one X column).
  std::string cwruLvm(std::size_t rows, const std::string& deltaX = "8.3333333333333331e-05") const
  {
    std::string lvm = "LabVIEW Measurement\t\nWriter_Version\t2\nReader_Version\t2\n"
                      "Separator\tTab\nDecimal_Separator\t.\nMulti_Headings\tYes\n"
                      "X_Columns\tOne\nTime_Pref\tRelative\nDate\t2024/03/01\n"
                      "Time\t10:00:00.5\n***End_of_Header***\t\n\t\n";
    lvm += "Channels\t2\t\t\nSamples\t" + std::to_string(rows) + "\t" + std::to_string(rows) +
           "\t\nY_Unit_Label\tg\tg\t\nX_Dimension\tTime\tTime\t\nX0\t0.0\t0.0\t\nDelta_X\t" +
           deltaX + "\t" + deltaX + "\t\n***End_of_Header***\t\t\t\nX_Value\tDE\tFE\tComment\n";
    for (std::size_t i = 0; i < rows; ++i)
      lvm += number(static_cast<double>(i) / cwru().rateHz) + "\t" + number(cwru().de[i]) + "\t" +
             number(cwru().fe[i]) + "\n";
    return lvm;
  }

  /// The CWRU samples as UFF 58 functions (time response, 12 kHz).
  io::UffFile cwruUff(std::size_t n = 1000) const
  {
    io::RigLog log;
    log.sourcePath = "cwru";
    for (const auto* name : { "DE", "FE" })
    {
      io::Channel c;
      c.name = name;
      c.unit = "g";
      c.sampleRateHz = cwru().rateHz;
      const auto& src = std::string(name) == "DE" ? cwru().de : cwru().fe;
      c.samples.assign(src.begin(), src.begin() + static_cast<std::ptrdiff_t>(n));
      log.channels.push_back(c);
    }
    return io::rigLogToUff(log);
  }

private slots:
  void initTestCase() { QVERIFY(m_dir.isValid()); }

  // CSV. Header promising more: a CSV header states no count (nothing to promise). Unequal
  // channels: a row with a field missing, in the middle and at the end. Rate: the comment rate
  // of a file without a time column, and a time column whose step gives an absurd rate.
  void csv()
  {
    const std::string base = cwruCsv();
    const std::string p = path("cwru.csv");
    writeBytes(p, base);
    Outcome whole = readAs(p);
    QVERIFY2(!whole.threw, whole.what.c_str());
    QCOMPARE(whole.log.channels.size(), std::size_t(2));
    QCOMPARE(whole.log.channels[0].samples.size(), std::size_t(2000));
    RT_COMPARE_REL(whole.log.channels[0].sampleRateHz, 12000.0, 1e-6);

    // Line n holds sample n - 2 (line 1 is the header).
    const std::string row501 = lineOf(base, 501);
    writeBytes(p, withLine(base, 501, row501.substr(0, row501.rfind(','))));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 501, "field");
    const std::string row2001 = lineOf(base, 2001);
    writeBytes(p, withLine(base, 2001, row2001.substr(0, row2001.rfind(','))));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 2001, "field");

    for (const char* rate : kBadRates)
    {
      std::string noTime = std::string("# sample rate: ") + rate + " Hz\nde,fe\n";
      for (std::size_t i = 0; i < 100; ++i)
        noTime += number(cwru().de[i]) + "," + number(cwru().fe[i]) + "\n";
      writeBytes(p, noTime);
      EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 1, "rate");
    }
    std::string tiny = "time,de\n";
    for (std::size_t i = 0; i < 100; ++i)
      tiny += number(static_cast<double>(i) * 1e-13) + "," + number(cwru().de[i]) + "\n";
    writeBytes(p, tiny);
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 0, "rate");

    auto withField = [&](std::size_t line, int column, const std::string& value)
    {
      std::string row = lineOf(base, line);
      std::vector<std::string> f;
      std::stringstream ss(row);
      for (std::string x; std::getline(ss, x, ',');)
        f.push_back(x);
      f[static_cast<std::size_t>(column)] = value;
      return withLine(base, line, f[0] + "," + f[1] + "," + f[2]);
    };
    writeBytes(p, withField(701, 1, "nan"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 701, "NaN");
    writeBytes(p, withField(901, 2, "-inf"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 901, "infinite");
    writeBytes(p, withField(301, 0, "nan"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 301, "NaN");
    writeBytes(p, withField(801, 0, lineOf(base, 800).substr(0, lineOf(base, 800).find(','))));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 801, "time");
    writeBytes(p, withField(1201, 0, "0.05"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 1201, "time");
  }

  // MAT v5 and v7.3. Header promising more: the real CWRU file with its first variable's row
  // count raised by one (v5: the layout check); a v7.3 file cut short. Unequal channels: MAT
  // variables are separate arrays, so each keeps its own length and the log's warnings say
  // that they differ (MatReader.h). Rate: an `fs` variable of 0, negative, NaN or absurd.
  // Time: a MAT file has no time axis (a time vector is a channel like any other).
  void mat()
  {
    std::string real = readBytes(kData / "cwru-bearing" / "12k_Drive_End_IR007_0_105.mat");
    // Level 5: header 128 bytes, then the first matrix: tag (8), array flags (16), dimensions
    // tag (8) and the dimensions (rows at byte 160, a 4-byte integer).
    std::uint32_t rows = 0;
    std::memcpy(&rows, real.data() + 160, 4);
    QVERIFY(rows > 1000);
    ++rows;
    std::memcpy(real.data() + 160, &rows, 4);
    const std::string cut = path("12k_Drive_End_IR007_0_105.mat");
    writeBytes(cut, real);
    EXPECT_NAMED_ERROR(readAs(cut), cut, Place::Byte, 0, "");

    for (mat_ft version : { MAT_FT_MAT5, MAT_FT_MAT73 })
    {
      const bool v73 = version == MAT_FT_MAT73;
      const std::string p = path(v73 ? "cwru-v73.mat" : "cwru-v5.mat");
      const std::vector<double>& de = cwru().de;
      std::vector<double> shortFe(cwru().fe.begin(), cwru().fe.begin() + 3000);
      writeMat(p, version, { { "de", de }, { "fe", shortFe }, { "fs", { 12000.0 } } });
      Outcome unequal = readAs(p);
      QVERIFY2(!unequal.threw, unequal.what.c_str());
      QCOMPARE(unequal.log.find("de")->samples.size(), std::size_t(4000));
      QCOMPARE(unequal.log.find("fe")->samples.size(), std::size_t(3000));
      QCOMPARE(unequal.log.find("fe")->samples, shortFe);
      bool warned = false;
      for (const auto& w : unequal.log.warnings)
        warned =
          warned || (w.find("\"fe\"") != std::string::npos && w.find("3000") != std::string::npos &&
                     w.find("4000") != std::string::npos);
      QVERIFY2(warned, "no warning that the channels differ in length");

      for (double rate : { 0.0, -12000.0, std::nan(""), 1e300, 1e-300 })
      {
        writeMat(p, version, { { "de", de }, { "fs", { rate } } });
        EXPECT_NAMED_ERROR(readAs(p), p, Place::InText, 0, "\"fs\"");
      }
      for (double bad : { std::nan(""), std::numeric_limits<double>::infinity() })
      {
        std::vector<double> x = de;
        x[1000] = bad;
        writeMat(p, version, { { "de", x }, { "fs", { 12000.0 } } });
        EXPECT_NAMED_ERROR(readAs(p), p, Place::InText, 0, "element 1001");
      }
      if (v73)
      {
        writeMat(p, version, { { "de", de }, { "fs", { 12000.0 } } });
        std::string bytes = readBytes(p);
        writeBytes(p, bytes.substr(0, bytes.size() - 1000));
        EXPECT_NAMED_ERROR(readAs(p), p, Place::Byte, 0, "cut short");
      }
    }
  }

  // LabVIEW .lvm: the real cantilever export (a spectrum: its X column is frequency) and the
  // CWRU samples as a time-series segment.
  void lvm()
  {
    const std::string real = readBytes(kData / "cantilever-impulse-fft" / "FFT_data.lvm");
    const std::string p = path("FFT_data.lvm");
    writeBytes(p, real);
    QVERIFY2(!readAs(p).threw, readAs(p).what.c_str());

    // Header promising more: Samples 150001 for 150000 rows.
    writeBytes(p, replaced(real, "Samples\t150000", "Samples\t150001"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::InText, 0, "150001");
    // The data rows start at line 24 (23 header and title lines).
    const std::size_t first = 24;
    QCOMPARE(lineOf(real, first), std::string("0.000000\t-76.981792"));
    // Unequal channels: a row without its value.
    writeBytes(p, withLine(real, first + 100, "8.533333"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, first + 100, "");
    // Rate (line spacing): Delta_X 0, negative, NaN; and one the X column contradicts.
    for (const char* dx : { "0", "-0.085333", "NaN" })
    {
      writeBytes(p, replaced(real, "Delta_X\t0.085333", std::string("Delta_X\t") + dx));
      EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, 21, "Delta_X");
    }
    // NaN and Inf values.
    auto xOf = [&](std::size_t line)
    {
      const std::string l = lineOf(real, line);
      return l.substr(0, l.find('\t'));
    };
    writeBytes(p, withLine(real, first + 200, xOf(first + 200) + "\tNaN"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, first + 200, "NaN");
    writeBytes(p, withLine(real, first + 300, xOf(first + 300) + "\tInf"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, first + 300, "");
    // X repeated and going backwards.
    const std::string prev = lineOf(real, first + 399);
    writeBytes(p, withLine(real, first + 400, prev.substr(0, prev.find('\t')) + "\t-100.0"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, first + 400, "");
    writeBytes(p, withLine(real, first + 500, "1.000000\t-100.0"));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Line, first + 500, "");

    // Time series from the CWRU samples: the same, and absurd or impossible sample intervals.
    const std::string ts = path("cwru.lvm");
    writeBytes(ts, cwruLvm(500));
    Outcome good = readAs(ts);
    QVERIFY2(!good.threw, good.what.c_str());
    RT_COMPARE_REL(good.log.channels[0].sampleRateHz, 12000.0, 1e-9);
    QCOMPARE(good.log.channels[0].samples.size(), std::size_t(500));
    for (const char* dx : { "0", "-8.3333333333333331e-05", "NaN", "1e-300", "1e300" })
    {
      std::string text = cwruLvm(500, dx);
      writeBytes(ts, text);
      EXPECT_NAMED_ERROR(readAs(ts), ts, Place::Line, 0, "");
    }
    writeBytes(ts, replaced(cwruLvm(500), "Samples\t500\t500", "Samples\t500\t600"));
    EXPECT_NAMED_ERROR(readAs(ts), ts, Place::InText, 0, "600");
  }

  // UFF 58 (ASCII) and 58b (binary), written from the CWRU samples by our writer. Header
  // promising more: record 7's number of values raised. Unequal channels: UFF functions are
  // separate datasets, each keeps its own length and the warnings say so. Rate: the abscissa
  // increment of a time response 0, negative, NaN or absurd. NaN/Inf in the data. Time: an
  // unevenly spaced time response whose abscissa repeats or goes back.
  void uff()
  {
    for (bool binary : { false, true })
    {
      const std::string p = path(binary ? "cwru.58b.uff" : "cwru.uff");
      io::UffFile file = cwruUff();
      writeBytes(p, io::formatUff(file, binary));
      Outcome good = readAs(p);
      QVERIFY2(!good.threw, good.what.c_str());
      QCOMPARE(good.log.channels.size(), std::size_t(2));
      RT_COMPARE_REL(good.log.channels[0].sampleRateHz, 12000.0, 1e-9);

      // Record 7 of the first function: "3I10,3E13.5", the number of values in columns 11-20.
      std::string text = io::formatUff(file, binary);
      const std::string count = "      1000";
      const auto r7 = text.find(count);
      QVERIFY(r7 != std::string::npos);
      text.replace(r7, count.size(), "      1001");
      writeBytes(p, text);
      EXPECT_NAMED_ERROR(readAs(p), p, binary ? Place::LineOrByte : Place::Line, 0, "");

      io::UffFile unequal = cwruUff();
      unequal.functions[1].values.resize(700);
      unequal.functions[1].x.resize(700);
      writeBytes(p, io::formatUff(unequal, binary));
      Outcome differ = readAs(p);
      QVERIFY2(!differ.threw, differ.what.c_str());
      QCOMPARE(differ.log.channels[1].samples.size(), std::size_t(700));
      bool warned = false;
      for (const auto& w : differ.log.warnings)
        warned =
          warned || (w.find("700") != std::string::npos && w.find("1000") != std::string::npos);
      QVERIFY2(warned, "no warning that the channels differ in length");

      for (double dx : { 0.0, -1.0 / 12000.0, std::nan(""), 1e-300, 1e300 })
      {
        io::UffFile f = cwruUff();
        f.functions[0].abscissaIncrement = dx;
        writeBytes(p, io::formatUff(f, binary));
        EXPECT_NAMED_ERROR(readAs(p), p, Place::InText, 0, "");
      }
      for (double bad : { std::nan(""), -std::numeric_limits<double>::infinity() })
      {
        io::UffFile f = cwruUff();
        f.functions[0].values[500] = bad;
        writeBytes(p, io::formatUff(f, binary));
        EXPECT_NAMED_ERROR(readAs(p), p, binary ? Place::LineOrByte : Place::Line, 0, "");
      }
      for (bool repeat : { true, false })
      {
        io::UffFile f = cwruUff();
        f.functions[0].evenSpacing = false;
        f.functions[0].x[300] = repeat ? f.functions[0].x[299] : f.functions[0].x[100];
        writeBytes(p, io::formatUff(f, binary));
        EXPECT_NAMED_ERROR(readAs(p), p, Place::InText, 0, "");
      }
    }
  }

  // WAV, written from the CWRU samples (32-bit float, 12 kHz, two channels). Header promising
  // more: the data chunk's size raised past the file's end. Unequal channels: a WAV frame holds
  // every channel, so a partial last frame is the only form (refused). Rate: the format
  // chunk's rate 0 (its byte rate kept), or one its byte rate contradicts. NaN/Inf samples.
  // Time: a WAV file has no time stamps.
  void wav()
  {
    io::RigLog log;
    for (const auto* name : { "DE", "FE" })
    {
      io::Channel c;
      c.name = name;
      c.sampleRateHz = 12000.0;
      c.samples = std::string(name) == "DE" ? cwru().de : cwru().fe;
      log.channels.push_back(c);
    }
    const std::string p = path("cwru.wav");
    io::writeWav(p, log);
    const std::string good = readBytes(p);
    QCOMPARE(readAs(p).log.channels[0].samples.size(), std::size_t(4000));
    auto u32At = [&](const std::string& b, std::size_t at)
    {
      std::uint32_t v = 0;
      std::memcpy(&v, b.data() + at, 4);
      return v;
    };
    auto setU32 = [&](std::string b, std::size_t at, std::uint32_t v)
    {
      std::memcpy(b.data() + at, &v, 4);
      return b;
    };
    const std::size_t data = good.find("data");
    QVERIFY(data != std::string::npos);
    writeBytes(p, setU32(good, data + 4, u32At(good, data + 4) + 64));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Byte, 0, "");
    writeBytes(p, setU32(good, data + 4, u32At(good, data + 4) - 4));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Byte, 0, "");
    const std::size_t fmt = good.find("fmt ");
    writeBytes(p, setU32(good, fmt + 12, 0));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Byte, 0, "rate");
    writeBytes(p, setU32(good, fmt + 12, 4000000000u));
    EXPECT_NAMED_ERROR(readAs(p), p, Place::Byte, 0, "");
    for (float bad : { std::nanf(""), std::numeric_limits<float>::infinity() })
    {
      std::string b = good;
      std::memcpy(b.data() + data + 8 + 4 * 2 * 1000, &bad, 4);
      writeBytes(p, b);
      EXPECT_NAMED_ERROR(readAs(p), p, Place::InText, 0, "frame 1001");
    }
  }

  // The RK 4 run-up table (a table of 1X vectors). Header promising more: a CSV header states
  // no count. Unequal columns: a row with a field missing. Rate: the table has none; its speed
  // field negative or NaN. NaN/Inf amplitudes and phases. Time: a run-up table is ordered by
  // speed, and a coast-down or a dwell repeats or lowers it legitimately: not an error.
  void vectorTable()
  {
    const std::string real = readBytes(std::filesystem::path(ROTORTWIN_MODELS_DIR) /
                                       "rk4-unbalance-campaign" / "runup_bode.csv");
    const std::string p = path("runup_bode.csv");
    const io::VectorColumnMapping mapping = io::shippedVectorMapping("rk4-campaign-runup");
    auto read = [&](const std::string& text) -> Outcome
    {
      Outcome o;
      try
      {
        io::parseVectorTable(text, p, mapping);
      }
      catch (const io::RigLogError& e)
      {
        o.threw = true;
        o.what = e.what();
        o.file = e.file();
        o.line = e.line();
      }
      return o;
    };
    QVERIFY2(!read(real).threw, read(real).what.c_str());
    const std::string row = lineOf(real, 10);
    writeBytes(p, real);
    EXPECT_NAMED_ERROR(
      read(withLine(real, 10, row.substr(0, row.rfind(',')))), p, Place::Line, 10, "fields");
    auto withField = [&](std::size_t line, std::size_t column, const std::string& value)
    {
      std::vector<std::string> f;
      std::stringstream ss(lineOf(real, line));
      for (std::string x; std::getline(ss, x, ',');)
        f.push_back(x);
      f[column] = value;
      std::string joined;
      for (std::size_t i = 0; i < f.size(); ++i)
        joined += (i ? "," : "") + f[i];
      return withLine(real, line, joined);
    };
    EXPECT_NAMED_ERROR(read(withField(20, 0, "-1037")), p, Place::Line, 20, "negative");
    EXPECT_NAMED_ERROR(read(withField(21, 0, "nan")), p, Place::Line, 21, "finite");
    EXPECT_NAMED_ERROR(read(withField(22, 1, "inf")), p, Place::Line, 22, "finite");
    EXPECT_NAMED_ERROR(read(withField(23, 2, "nan")), p, Place::Line, 23, "finite");
    EXPECT_NAMED_ERROR(read(withField(24, 1, "-0.05")), p, Place::Line, 24, "negative");
  }

  // The measured-vectors file (JSON): no samples and no rate; the speed is its time-like
  // field. NaN cannot be written in JSON; a number too large for a double, a negative speed or
  // amplitude are named by their JSON pointer.
  void vectorsFile()
  {
    const std::string p = path("vectors.json");
    auto read = [&](const std::string& text) -> Outcome
    {
      Outcome o;
      writeBytes(p, text);
      try
      {
        io::readMeasuredVectors(p);
      }
      catch (const io::RigLogError& e)
      {
        o.threw = true;
        o.what = e.what();
        o.file = e.file();
      }
      return o;
    };
    const std::string ok =
      R"({"vectors": [{"speed_rpm": 1206, "probe": "X1", "amplitude_m": 2.1e-5, "phase_deg": 30}]})";
    QVERIFY2(!read(ok).threw, read(ok).what.c_str());
    EXPECT_NAMED_ERROR(
      read(replaced(ok, "1206", "-1206")), p, Place::InText, 0, "/vectors/0/speed_rpm");
    // Too large for a double: the JSON parser stops at it, so the place is its line and column.
    EXPECT_NAMED_ERROR(read(replaced(ok, "1206", "1e400")), p, Place::InText, 0, "line 1, column");
    EXPECT_NAMED_ERROR(
      read(replaced(ok, "2.1e-5", "-2.1e-5")), p, Place::InText, 0, "/vectors/0/amplitude_m");
    EXPECT_NAMED_ERROR(read(replaced(ok, "30}", "1e999}")), p, Place::InText, 0, "line 1, column");
  }
};

QTEST_GUILESS_MAIN(InconsistencyTest)
#include "InconsistencyTest.moc"
