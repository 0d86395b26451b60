#include "io/UffFile.h"

#include "io/AtomicFile.h"
#include "io/SampleRate.h"

#include "io/FileText.h"
#include "io/TextNumbers.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace rotortwin::io
{
namespace
{

bool isTerminator(std::string_view line)
{
  return text::trim(line) == "-1";
}

std::string field(std::string_view line, std::size_t begin, std::size_t width)
{
  if (begin >= line.size())
    return {};
  return std::string(text::trim(line.substr(begin, width)));
}

class UffParser
{
public:
  UffParser(std::string_view bytes, const std::string& source)
    : m_bytes(bytes)
    , m_cur(bytes)
    , m_source(source)
  {
  }

  UffFile run()
  {
    if (m_bytes.empty())
      throw RigLogError(m_source, "empty file");
    std::string_view line;
    while (m_cur.next(line))
    {
      if (text::trim(line).empty())
        continue;
      if (!isTerminator(line))
        fail("expected \"-1\" starting a dataset, found \"" + std::string(line.substr(0, 40)) +
             "\"");
      if (!m_cur.next(line))
        fail("file ends after \"-1\" (truncated file?)");
      const std::size_t numberLine = m_cur.lineNumber();
      const std::string_view head = text::trim(line);
      std::size_t digits = 0;
      while (digits < head.size() && std::isdigit(static_cast<unsigned char>(head[digits])))
        ++digits;
      double number = 0;
      if (digits == 0 ||
          text::parseNumber(head.substr(0, digits), '.', number) != text::NumberStatus::Ok)
        fail("bad dataset number \"" + std::string(head.substr(0, 20)) + "\"", 1);
      const bool binary = digits < head.size() && (head[digits] == 'b' || head[digits] == 'B');
      const int n = smallInt(number, "dataset number", 1);
      if (n == 58)
        m_file.functions.push_back(read58(line, binary, numberLine));
      else if (n == 151)
        m_file.header = read151();
      else if (n == 164)
        m_file.units = read164();
      else
      {
        m_file.skippedDatasets.push_back(n);
        skipToTerminator();
      }
    }
    if (m_file.functions.empty())
      throw RigLogError(m_source, "no dataset 58 (function data) in the universal file");
    return std::move(m_file);
  }

private:
  [[noreturn]] void fail(const std::string& what, std::size_t column = 0)
  {
    throw RigLogError(m_source, what, RigLogError::Location{ m_cur.lineNumber(), column });
  }

  void skipToTerminator()
  {
    std::string_view line;
    while (m_cur.next(line))
      if (isTerminator(line))
        return;
    fail("dataset has no closing \"-1\" (truncated file?)");
  }

  std::string_view record(const char* what)
  {
    std::string_view line;
    if (!m_cur.next(line))
      fail(std::string("file ends before ") + what + " (truncated file?)");
    if (isTerminator(line))
      fail(std::string("dataset ends before ") + what);
    return line;
  }

  int intField(std::string_view line, std::size_t begin, std::size_t width, const char* what)
  {
    const std::string f = field(line, begin, width);
    if (f.empty())
      return 0;
    double v = 0;
    if (text::parseNumber(f, '.', v) != text::NumberStatus::Ok || v != std::floor(v) ||
        std::abs(v) > 2e9)
      fail(std::string("bad ") + what + " \"" + f + "\"", begin + 1);
    return static_cast<int>(v);
  }

  /// A whole number of at most nine digits (the widest integer field of the layout, I10).
  int smallInt(double v, const std::string& what, std::size_t column = 0)
  {
    if (!(std::abs(v) <= 999999999.0) || v != std::floor(v))
      fail("bad " + what + " " + std::to_string(v) + " (expected a whole number)", column);
    return static_cast<int>(v);
  }

  /// Whitespace-separated numbers of a record, with Fortran 'D' exponents.
  std::vector<double> numbers(std::string_view line, std::size_t expected, const char* what)
  {
    std::vector<double> out;
    std::size_t i = 0;
    while (i < line.size())
    {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
        ++i;
      if (i >= line.size())
        break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
        ++j;
      std::string tok(line.substr(i, j - i));
      std::replace(tok.begin(), tok.end(), 'D', 'E');
      std::replace(tok.begin(), tok.end(), 'd', 'e');
      double v = 0;
      const auto st = text::parseNumber(tok, '.', v);
      if (st == text::NumberStatus::NonFinite)
        fail(std::string("bad number: NaN or infinite value \"") + tok.substr(0, 30) + "\" in " +
               what,
             i + 1);
      if (st != text::NumberStatus::Ok)
        fail(std::string("bad number \"") + tok.substr(0, 30) + "\" in " + what, i + 1);
      out.push_back(v);
      i = j;
    }
    if (out.size() < expected)
      fail(std::string(what) + " has " + std::to_string(out.size()) + " of " +
           std::to_string(expected) + " numbers");
    return out;
  }

  UffAxis axis(std::string_view line, const char* what)
  {
    UffAxis a;
    a.specificDataType = intField(line, 0, 10, what);
    a.lengthExponent = intField(line, 10, 5, what);
    a.forceExponent = intField(line, 15, 5, what);
    a.temperatureExponent = intField(line, 20, 5, what);
    a.label = field(line, 26, 20);
    a.unitLabel = field(line, 47, 20);
    return a;
  }

  UffFunction read58(std::string_view numberLine, bool binary, std::size_t numberLineNo)
  {
    UffFunction f;
    int byteOrder = 1, fpFormat = 2;
    std::int64_t nBytes = 0;
    if (binary)
    {
      // I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12 after the dataset number.
      const auto b = numberLine.find_first_of("bB");
      const auto v = numbers(numberLine.substr(b + 1), 4, "the 58b header line");
      byteOrder = smallInt(v[0], "58b byte ordering");
      fpFormat = smallInt(v[1], "58b floating-point format");
      if (!(v[3] >= 0.0 && v[3] <= 9.0e15) || v[3] != std::floor(v[3]))
        fail("bad 58b byte count " + std::to_string(v[3]));
      nBytes = static_cast<std::int64_t>(v[3]);
      if (byteOrder != 1 && byteOrder != 2)
        fail("58b byte ordering " + std::to_string(byteOrder) +
             " (expected 1 little or 2 big "
             "endian)");
      if (fpFormat != 2)
        fail("58b floating-point format " + std::to_string(fpFormat) + " is not IEEE 754 (2)");
      if (v[2] != 11)
        fail("58b header says " + std::to_string(smallInt(v[2], "58b ASCII line count")) +
             " ASCII lines; dataset 58 has 11");
      if (nBytes < 0)
        fail("58b negative byte count");
    }
    (void)numberLineNo;
    for (auto& id : f.idLines)
      id = std::string(text::trim(record("ID lines (records 1-5)")));
    const std::string_view r6 = record("record 6 (DOF identification)");
    f.functionType = intField(r6, 0, 5, "function type");
    f.functionId = intField(r6, 5, 10, "function id");
    f.versionNumber = intField(r6, 15, 5, "version number");
    f.loadCase = intField(r6, 20, 10, "load case");
    f.responseEntity = field(r6, 31, 10);
    f.responseNode = intField(r6, 41, 10, "response node");
    f.responseDirection = intField(r6, 51, 4, "response direction");
    f.referenceEntity = field(r6, 56, 10);
    f.referenceNode = intField(r6, 66, 10, "reference node");
    f.referenceDirection = intField(r6, 76, 4, "reference direction");
    const auto r7 = numbers(record("record 7 (data form)"), 5, "record 7 (data form)");
    f.ordinateDataType = smallInt(r7[0], "ordinate data type", 1);
    const double count = r7[1];
    f.evenSpacing = r7[2] != 0.0;
    f.abscissaMin = r7[3];
    f.abscissaIncrement = r7[4];
    f.zAxisValue = r7.size() > 5 ? r7[5] : 0.0;
    if (f.ordinateDataType != 2 && f.ordinateDataType != 4 && f.ordinateDataType != 5 &&
        f.ordinateDataType != 6)
      fail("ordinate data type " + std::to_string(f.ordinateDataType) + " (expected 2, 4, 5 or 6)",
           1);
    if (count < 1 || count != std::floor(count) || count > 1e9)
      fail("bad number of values " + std::to_string(count), 11);
    if (f.evenSpacing && !(f.abscissaIncrement > 0.0))
      fail("even abscissa spacing with increment " + std::to_string(f.abscissaIncrement), 44);
    f.abscissa = axis(record("record 8 (abscissa)"), "record 8 (abscissa)");
    f.ordinate = axis(record("record 9 (ordinate)"), "record 9 (ordinate)");
    f.denominator = axis(record("record 10 (denominator)"), "record 10 (denominator)");
    f.zAxis = axis(record("record 11 (z axis)"), "record 11 (z axis)");
    f.complex = f.ordinateDataType >= 5;
    const bool single = f.ordinateDataType == 2 || f.ordinateDataType == 5;
    const auto n = static_cast<std::size_t>(count);
    const std::size_t perPoint = (f.complex ? 2 : 1) + (f.evenSpacing ? 0 : 1);
    const std::size_t total = n * perPoint;

    std::vector<double> raw;
    if (binary)
    {
      const std::size_t width = single ? 4 : 8;
      const std::size_t start = m_cur.position();
      if (static_cast<std::uint64_t>(nBytes) < total * width)
        fail("58b header states " + std::to_string(nBytes) + " data bytes, " +
             std::to_string(total * width) + " needed for " + std::to_string(n) + " values");
      if (start + static_cast<std::size_t>(nBytes) > m_bytes.size())
      {
        RigLogError::Location where;
        where.byteOffset = static_cast<std::int64_t>(m_bytes.size());
        throw RigLogError(
          m_source,
          "binary data of dataset 58b ends early: " + std::to_string(m_bytes.size() - start) +
            " of " + std::to_string(nBytes) + " bytes (truncated file?)",
          where);
      }
      raw.reserve(total);
      const bool swap = (byteOrder == 1) != (std::endian::native == std::endian::little);
      for (std::size_t i = 0; i < total; ++i)
      {
        unsigned char b[8];
        std::memcpy(b, m_bytes.data() + start + i * width, width);
        if (swap)
          std::reverse(b, b + width);
        if (single)
        {
          float v;
          std::memcpy(&v, b, 4);
          raw.push_back(v);
        }
        else
        {
          double v;
          std::memcpy(&v, b, 8);
          raw.push_back(v);
        }
        if (!std::isfinite(raw.back()))
        {
          RigLogError::Location where;
          where.byteOffset = static_cast<std::int64_t>(start + i * width);
          throw RigLogError(m_source, "NaN or infinite value in 58b data", where);
        }
      }
      m_cur.seek(start + static_cast<std::size_t>(nBytes));
      // Then, on a line of its own (some writers omit the newline), the closing -1.
      std::string_view line;
      while (m_cur.next(line) && text::trim(line).empty())
      {
      }
      if (!isTerminator(line))
        fail("dataset 58b does not end in \"-1\" after its binary data");
    }
    else
    {
      // Every ASCII value takes at least two bytes (a digit and a separator).
      const std::size_t rest = m_bytes.size() - m_cur.position();
      if (total > rest / 2 + 1)
        fail("record 7 states " + std::to_string(total) + " data values; the " +
             std::to_string(rest) + " bytes left cannot hold them (truncated file?)");
      raw.reserve(total);
      std::string_view line;
      bool closed = false;
      while (m_cur.next(line))
      {
        if (isTerminator(line))
        {
          closed = true;
          break;
        }
        const auto v = numbers(line, 0, "record 12 (data)");
        raw.insert(raw.end(), v.begin(), v.end());
        if (raw.size() > total)
          fail("more data values than the " + std::to_string(total) + " record 7 states");
      }
      if (!closed)
        fail("dataset 58 has no closing \"-1\" (truncated file?)");
      if (raw.size() != total)
        fail("dataset 58 has " + std::to_string(raw.size()) + " data values, record 7 states " +
             std::to_string(total) + " (truncated?)");
    }
    f.x.resize(n);
    f.values.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const double* p = raw.data() + i * perPoint;
      std::size_t k = 0;
      f.x[i] =
        f.evenSpacing ? f.abscissaMin + f.abscissaIncrement * static_cast<double>(i) : p[k++];
      const double re = p[k++];
      const double im = f.complex ? p[k] : 0.0;
      f.values[i] = { re, im };
    }
    return f;
  }

  UffHeader read151()
  {
    UffHeader h;
    std::string_view line;
    while (m_cur.next(line))
    {
      if (isTerminator(line))
        return h;
      h.records.emplace_back(text::trim(line));
    }
    fail("dataset 151 has no closing \"-1\" (truncated file?)");
  }

  UffUnits read164()
  {
    UffUnits u;
    const std::string_view r1 = record("dataset 164 record 1");
    u.code = intField(r1, 0, 10, "units code");
    u.description = field(r1, 10, 20);
    u.temperatureMode = intField(r1, 30, 10, "temperature mode");
    std::vector<double> factors;
    std::string_view line;
    while (m_cur.next(line))
    {
      if (isTerminator(line))
      {
        if (factors.size() < 3)
          fail("dataset 164 has " + std::to_string(factors.size()) + " of 3 unit factors");
        u.lengthFactor = factors[0];
        u.forceFactor = factors[1];
        u.temperatureFactor = factors[2];
        if (factors.size() > 3)
          u.temperatureOffset = factors[3];
        if (!(u.lengthFactor > 0) || !(u.forceFactor > 0))
          fail("dataset 164 unit factors must be positive");
        return u;
      }
      const auto v = numbers(line, 0, "dataset 164 factors");
      factors.insert(factors.end(), v.begin(), v.end());
    }
    fail("dataset 164 has no closing \"-1\" (truncated file?)");
  }

  std::string_view m_bytes;
  text::LineCursor m_cur;
  const std::string& m_source;
  UffFile m_file;
};

bool usable(const std::string& s)
{
  return !s.empty() && s != "NONE";
}

std::string siUnitOf(int specificDataType)
{
  switch (specificDataType)
  {
    case 8:
      return "m";
    case 9:
    case 13:
      return "N";
    case 11:
      return "m/s";
    case 12:
      return "m/s^2";
    case 15:
      return "Pa";
    case 17:
      return "s";
    case 18:
      return "Hz";
    default:
      return {};
  }
}

int specificTypeOf(const std::string& unit)
{
  if (unit == "m" || unit == "mm" || unit == "um")
    return 8;
  if (unit == "m/s")
    return 11;
  if (unit == "m/s^2" || unit == "g")
    return 12;
  if (unit == "N")
    return 13;
  if (unit == "Pa")
    return 15;
  return 1;
}

std::string directionLabel(int d)
{
  static const char* const kLabels[] = { "", "X", "Y", "Z", "RX", "RY", "RZ" };
  if (d == 0 || std::abs(d) > 6)
    return "";
  return std::string(d > 0 ? "+" : "-") + kLabels[std::abs(d)];
}

std::string functionName(const UffFunction& f, std::size_t index)
{
  if (usable(f.idLines[0]))
    return f.idLines[0];
  std::string name = "pt" + std::to_string(f.responseNode) + directionLabel(f.responseDirection);
  if (f.referenceNode != 0)
    name += "/pt" + std::to_string(f.referenceNode) + directionLabel(f.referenceDirection);
  return name + "#" + std::to_string(index + 1);
}

void appendLine(std::string& out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void appendLine(std::string& out, const char* fmt, ...)
{
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  out.append(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

std::string fit(const std::string& s, std::size_t width)
{
  std::string out = s.empty() ? std::string("NONE") : s.substr(0, width);
  for (char& c : out)
    if (c == '\n' || c == '\r')
      c = ' ';
  return out;
}

} // namespace

UffFile parseUff(std::string_view bytes, const std::string& sourceName)
{
  return UffParser(bytes, sourceName).run();
}

std::string formatUff(const UffFile& file, bool binary)
{
  std::string out;
  if (file.header)
  {
    appendLine(out, "%6d\n%6d\n", -1, 151);
    for (const auto& r : file.header->records)
      appendLine(out, "%-80s\n", fit(r, 80).c_str());
    appendLine(out, "%6d\n", -1);
  }
  if (file.units)
  {
    const UffUnits& u = *file.units;
    appendLine(out, "%6d\n%6d\n", -1, 164);
    appendLine(out, "%10d%-20s%10d\n", u.code, fit(u.description, 20).c_str(), u.temperatureMode);
    appendLine(out,
               "%25.16E%25.16E%25.16E\n%25.16E\n",
               u.lengthFactor,
               u.forceFactor,
               u.temperatureFactor,
               u.temperatureOffset);
    appendLine(out, "%6d\n", -1);
  }
  for (const auto& f : file.functions)
  {
    const std::size_t n = f.values.size();
    const bool even = f.evenSpacing;
    const std::size_t perPoint = (f.complex ? 2 : 1) + (even ? 0 : 1);
    const std::size_t nBytes = n * perPoint * 8;
    appendLine(out, "%6d\n%6d", -1, 58);
    if (binary)
      appendLine(out,
                 "b%6d%6d%12d%12zu%6d%6d%12d%12d\n",
                 std::endian::native == std::endian::little ? 1 : 2,
                 2,
                 11,
                 nBytes,
                 0,
                 0,
                 0,
                 0);
    else
      out += "\n";
    for (const auto& id : f.idLines)
      appendLine(out, "%-80s\n", fit(id, 80).c_str());
    appendLine(out,
               "%5d%10d%5d%10d %-10s%10d%4d %-10s%10d%4d\n",
               f.functionType,
               f.functionId,
               f.versionNumber,
               f.loadCase,
               fit(f.responseEntity, 10).c_str(),
               f.responseNode,
               f.responseDirection,
               fit(f.referenceEntity, 10).c_str(),
               f.referenceNode,
               f.referenceDirection);
    appendLine(out,
               "%10d%10zu%10d%13.5E%13.5E%13.5E\n",
               f.complex ? 6 : 4,
               n,
               even ? 1 : 0,
               even ? f.abscissaMin : 0.0,
               even ? f.abscissaIncrement : 0.0,
               f.zAxisValue);
    for (const UffAxis* a : { &f.abscissa, &f.ordinate, &f.denominator, &f.zAxis })
      appendLine(out,
                 "%10d%5d%5d%5d %-20s %-20s\n",
                 a->specificDataType,
                 a->lengthExponent,
                 a->forceExponent,
                 a->temperatureExponent,
                 fit(a->label, 20).c_str(),
                 fit(a->unitLabel, 20).c_str());
    if (binary)
    {
      const std::size_t at = out.size();
      out.resize(at + nBytes);
      char* p = out.data() + at;
      for (std::size_t i = 0; i < n; ++i)
      {
        auto put = [&](double v)
        {
          std::memcpy(p, &v, 8);
          p += 8;
        };
        if (!even)
          put(f.x[i]);
        put(f.values[i].real());
        if (f.complex)
          put(f.values[i].imag());
      }
      out += "\n";
    }
    else
    {
      // Even: 4E20.12 per line. Uneven real: 2(E13.5,E20.12); uneven complex: E13.5,2E20.12.
      std::size_t onLine = 0;
      auto endLine = [&]
      {
        out += "\n";
        onLine = 0;
      };
      for (std::size_t i = 0; i < n; ++i)
      {
        if (even)
        {
          const double parts[2] = { f.values[i].real(), f.values[i].imag() };
          for (std::size_t k = 0; k < (f.complex ? 2u : 1u); ++k)
          {
            appendLine(out, "%20.11E", parts[k]);
            if (++onLine == 4)
              endLine();
          }
        }
        else if (f.complex)
        {
          appendLine(out, "%13.5E%20.11E%20.11E\n", f.x[i], f.values[i].real(), f.values[i].imag());
        }
        else
        {
          appendLine(out, "%13.5E%20.11E", f.x[i], f.values[i].real());
          if (++onLine == 2)
            endLine();
        }
      }
      if (onLine > 0)
        endLine();
    }
    appendLine(out, "%6d\n", -1);
  }
  return out;
}

void writeUffFile(const std::string& path, const UffFile& file, bool binary)
{
  const std::string bytes = formatUff(file, binary);
  try
  {
    writeFileAtomically(path, bytes);
  }
  catch (const FileWriteError& e)
  {
    throw RigLogError(path, e.reason());
  }
}

RigLog uffToRigLog(const UffFile& file, const std::string& sourceName)
{
  RigLog log;
  log.sourcePath = sourceName;
  if (file.header && file.header->records.size() >= 4)
    log.startTime = file.header->records[3];
  const bool convert =
    file.units && (file.units->lengthFactor != 1.0 || file.units->forceFactor != 1.0);
  for (std::size_t i = 0; i < file.functions.size(); ++i)
  {
    const UffFunction& f = file.functions[i];
    const std::string name = functionName(f, i);
    std::string unit = usable(f.ordinate.unitLabel) ? f.ordinate.unitLabel : "";
    if (usable(f.denominator.unitLabel))
      unit = (unit.find('/') != std::string::npos ? "(" + unit + ")" : unit) + "/" +
             f.denominator.unitLabel;
    double factor = 1.0;
    if (convert)
    {
      const int le = f.ordinate.lengthExponent - f.denominator.lengthExponent;
      const int fe = f.ordinate.forceExponent - f.denominator.forceExponent;
      factor =
        1.0 / (std::pow(file.units->lengthFactor, le) * std::pow(file.units->forceFactor, fe));
      if (factor != 1.0)
      {
        const std::string num = siUnitOf(f.ordinate.specificDataType);
        const std::string den = siUnitOf(f.denominator.specificDataType);
        if (!num.empty() && (den.empty() || !usable(f.denominator.unitLabel)))
          unit = num;
        else if (!num.empty())
          unit = (num.find('/') != std::string::npos ? "(" + num + ")" : num) + "/" + den;
        else
          log.warnings.push_back(sourceName + ": \"" + name +
                                 "\" converted to SI by dataset "
                                 "164, but its unit is unknown (specific data type " +
                                 std::to_string(f.ordinate.specificDataType) + ")");
      }
    }
    const bool timeData =
      f.functionType == 1 || (f.functionType == 0 && f.abscissa.specificDataType == 17);
    if (timeData)
    {
      if (f.complex)
        throw RigLogError(sourceName, "time response \"" + name + "\" has complex values");
      Channel c;
      c.name = name;
      c.unit = unit;
      double dt = f.abscissaIncrement;
      if (!f.evenSpacing)
      {
        if (f.x.size() < 2)
          throw RigLogError(sourceName, "time response \"" + name + "\" has one value");
        dt = (f.x.back() - f.x.front()) / static_cast<double>(f.x.size() - 1);
        for (std::size_t k = 1; k < f.x.size(); ++k)
          if (std::abs(f.x[k] - f.x[k - 1] - dt) > 0.01 * dt)
            throw RigLogError(sourceName,
                              "time response \"" + name + "\" is not uniformly sampled (value " +
                                std::to_string(k + 1) + ")");
      }
      if (auto why = implausibleSampleInterval(dt))
        throw RigLogError(sourceName,
                          "time response \"" + name + "\": its abscissa increment (record 7) of " +
                            rateText(dt) + " s " + *why);
      double rate = 1.0 / dt;
      if (std::abs(rate - std::round(rate)) < 5e-6 * rate)
        rate = std::round(rate);
      c.sampleRateHz = rate;
      c.startOffsetS = f.x.empty() ? 0.0 : f.x.front();
      c.samples.reserve(f.values.size());
      for (const auto& v : f.values)
        c.samples.push_back(v.real() * factor);
      log.channels.push_back(std::move(c));
    }
    else
    {
      SpectrumChannel s;
      s.name = name;
      s.unit = unit;
      s.frequencyHz = f.x;
      s.values = f.values;
      if (factor != 1.0)
        for (auto& v : s.values)
          v *= factor;
      s.magnitudeOnly = !f.complex;
      s.decibel = f.ordinate.label.find("dB") != std::string::npos ||
                  f.ordinate.unitLabel.find("dB") != std::string::npos;
      log.spectra.push_back(std::move(s));
    }
  }
  for (std::size_t a = 0; a < log.channels.size(); ++a)
    for (std::size_t b = a + 1; b < log.channels.size(); ++b)
      if (log.channels[a].name == log.channels[b].name)
        throw RigLogError(sourceName, "duplicate channel name \"" + log.channels[a].name + "\"");
  return log;
}

UffFile rigLogToUff(const RigLog& log)
{
  UffFile file;
  UffHeader h;
  h.records = { "NONE",      "RotorTwin rig log " + log.sourcePath,
                "RotorTwin", log.startTime.empty() ? std::string("NONE") : log.startTime,
                "NONE",      "NONE",
                "RotorTwin", "NONE" };
  file.header = h;
  file.units = UffUnits{};
  int id = 1;
  for (const auto& c : log.channels)
  {
    UffFunction f;
    f.idLines[0] = c.name;
    f.idLines[2] = log.startTime.empty() ? "NONE" : log.startTime;
    f.functionType = 1;
    f.functionId = id;
    f.responseNode = id++;
    f.evenSpacing = true;
    f.abscissaMin = c.startOffsetS;
    f.abscissaIncrement = c.sampleRateHz > 0 ? 1.0 / c.sampleRateHz : 0.0;
    f.abscissa = { 17, 0, 0, 0, "Time", "s" };
    f.ordinate = { specificTypeOf(c.unit), 0, 0, 0, "NONE", c.unit.empty() ? "NONE" : c.unit };
    f.complex = false;
    f.values.reserve(c.samples.size());
    for (double v : c.samples)
      f.values.emplace_back(v, 0.0);
    f.x.resize(c.samples.size());
    for (std::size_t i = 0; i < f.x.size(); ++i)
      f.x[i] = f.abscissaMin + f.abscissaIncrement * static_cast<double>(i);
    file.functions.push_back(std::move(f));
  }
  for (const auto& s : log.spectra)
  {
    UffFunction f;
    f.idLines[0] = s.name;
    f.functionType = s.magnitudeOnly ? 12 : 4;
    f.functionId = id;
    f.responseNode = id++;
    f.complex = !s.magnitudeOnly;
    f.x = s.frequencyHz;
    f.values = s.values;
    // Even spacing when the lines are uniform to 1e-9 (E13.5 keeps the increment to 6 digits;
    // otherwise the abscissa is written point by point).
    f.evenSpacing = s.frequencyHz.size() > 1;
    if (f.evenSpacing)
    {
      const double df = (s.frequencyHz.back() - s.frequencyHz.front()) /
                        static_cast<double>(s.frequencyHz.size() - 1);
      for (std::size_t i = 0; i < s.frequencyHz.size() && f.evenSpacing; ++i)
        f.evenSpacing =
          std::abs(s.frequencyHz[i] - (s.frequencyHz.front() + df * static_cast<double>(i))) <=
          1e-9 * std::max(1.0, std::abs(s.frequencyHz[i]));
      char buf[32];
      std::snprintf(buf, sizeof buf, "%13.5E", df);
      f.evenSpacing = f.evenSpacing && std::strtod(buf, nullptr) == df;
      f.abscissaMin = s.frequencyHz.front();
      f.abscissaIncrement = df;
    }
    f.abscissa = { 18, 0, 0, 0, "Frequency", "Hz" };
    std::string num = s.unit, den;
    const auto slash = s.unit.rfind('/');
    if (!s.magnitudeOnly && slash != std::string::npos && s.unit.front() == '(')
    {
      num = s.unit.substr(1, s.unit.find(')') - 1);
      den = s.unit.substr(slash + 1);
    }
    f.ordinate = { specificTypeOf(num),       0, 0, 0, s.decibel ? "dB" : "NONE",
                   num.empty() ? "NONE" : num };
    if (!den.empty())
      f.denominator = { specificTypeOf(den), 0, 0, 0, "NONE", den };
    file.functions.push_back(std::move(f));
  }
  return file;
}

RigLog readUff(const std::string& path, const ReadOptions& /*options*/)
{
  const std::string bytes = readWholeFile(path);
  return uffToRigLog(parseUff(bytes, path), path);
}

void writeUff(const std::string& path, const RigLog& log, bool binary)
{
  writeUffFile(path, rigLogToUff(log), binary);
}

} // namespace rotortwin::io
