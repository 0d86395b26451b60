#include "io/CsvReader.h"

#include "io/SampleRate.h"

#include "io/TextNumbers.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>

namespace rotortwin::io
{
namespace
{

constexpr std::size_t kBlockBytes = 4u << 20;
constexpr std::size_t kMaxLineBytes = 64u << 20;
constexpr std::size_t kSniffBytes = 64u << 10;
constexpr std::size_t kSniffLines = 32;

bool isBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r';
}

bool isBlankLine(std::string_view line)
{
  return std::all_of(line.begin(), line.end(), isBlank);
}

bool isComment(std::string_view line)
{
  const auto t = text::trim(line);
  return !t.empty() && (t[0] == '#' || t[0] == '%' || t.substr(0, 2) == "//");
}

std::string lower(std::string_view s)
{
  std::string out(s);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view unquote(std::string_view s)
{
  s = text::trim(s);
  if (s.size() >= 2 &&
      ((s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\'')))
    s = s.substr(1, s.size() - 2);
  return text::trim(s);
}

/// Split one line into fields (no allocation beyond the output vector).
void splitFields(std::string_view line, char delim, std::vector<std::string_view>& out)
{
  out.clear();
  if (delim == 0)
  {
    out.push_back(text::trim(line));
    return;
  }
  if (delim == ' ')
  {
    std::size_t i = 0;
    while (true)
    {
      while (i < line.size() && isBlank(line[i]))
        ++i;
      if (i >= line.size())
        break;
      std::size_t j = i;
      while (j < line.size() && !isBlank(line[j]))
        ++j;
      out.push_back(line.substr(i, j - i));
      i = j;
    }
    return;
  }
  std::size_t start = 0;
  while (true)
  {
    const std::size_t p = line.find(delim, start);
    if (p == std::string_view::npos)
    {
      out.push_back(text::trim(line.substr(start)));
      return;
    }
    out.push_back(text::trim(line.substr(start, p - start)));
    start = p + 1;
  }
}

bool looksDecimalComma(std::string_view f)
{
  // digits ',' digits, optionally signed / with exponent, and no '.'.
  if (f.find('.') != std::string_view::npos)
    return false;
  const auto c = f.find(',');
  return c != std::string_view::npos && c > 0 && c + 1 < f.size() &&
         std::isdigit(static_cast<unsigned char>(f[c - 1])) &&
         std::isdigit(static_cast<unsigned char>(f[c + 1])) &&
         f.find(',', c + 1) == std::string_view::npos;
}

/// "X1 [mm]" or "X1 (mm)" -> name "X1", unit "mm".
void splitNameUnit(std::string_view field, std::string& name, std::string& unit)
{
  field = unquote(field);
  unit.clear();
  if (!field.empty() && (field.back() == ']' || field.back() == ')'))
  {
    const char open = field.back() == ']' ? '[' : '(';
    const auto p = field.rfind(open);
    if (p != std::string_view::npos && p > 0)
    {
      unit = std::string(text::trim(field.substr(p + 1, field.size() - p - 2)));
      field = text::trim(field.substr(0, p));
    }
  }
  name = std::string(field);
}

bool isTimeName(const std::string& n)
{
  const std::string l = lower(n);
  return l == "time" || l == "t" || l == "timestamp" || l == "zeit" || l == "x_value" ||
         l == "time_s" || l == "t_s" || l == "seconds" || l.rfind("time ", 0) == 0;
}

/// Seconds per unit of a time column, 0 when unknown.
double timeUnitScale(const std::string& unit)
{
  const std::string u = lower(unit);
  if (u.empty() || u == "s" || u == "sec" || u == "seconds")
    return 1.0;
  if (u == "ms")
    return 1e-3;
  if (u == "us" || u == "\xc2\xb5s" || u == "\xce\xbcs")
    return 1e-6;
  if (u == "ns")
    return 1e-9;
  if (u == "min")
    return 60.0;
  return 0.0;
}

/// A number in a comment such as "# sample rate: 10000 Hz" or "% fs = 2560".
std::optional<double> rateFromComment(std::string_view line)
{
  const std::string l = lower(line);
  const bool mentions =
    l.find("sample rate") != std::string::npos || l.find("sample_rate") != std::string::npos ||
    l.find("samplerate") != std::string::npos || l.find("sampling rate") != std::string::npos ||
    l.find("fs") != std::string::npos;
  if (!mentions)
    return std::nullopt;
  const auto sep = l.find_first_of(":=");
  if (sep == std::string::npos)
    return std::nullopt;
  std::size_t b = sep + 1;
  while (b < l.size() && isBlank(l[b]))
    ++b;
  std::size_t e = b;
  while (e < l.size() && (std::isalnum(static_cast<unsigned char>(l[e])) || l[e] == '.' ||
                          l[e] == '+' || l[e] == '-'))
    ++e;
  std::string_view token = std::string_view(l).substr(b, e - b);
  if (token.size() > 2 && token.substr(token.size() - 2) == "hz")
    token.remove_suffix(2);
  double v = 0;
  switch (text::parseNumber(token, '.', v))
  {
    case text::NumberStatus::Ok:
      // Zero, negative or absurd: returned, so that the reader names the line (SampleRate.h).
      return v;
    case text::NumberStatus::NonFinite:
      return std::nan("");
    default:
      return std::nullopt;
  }
}

struct Sniffed
{
  CsvDialect dialect;
  std::vector<std::string> names, units;
  std::optional<double> commentRate;
  std::size_t commentRateLine = 0; ///< the comment's line, 1-based
  std::size_t firstLineBytes = 0;  ///< bytes of the head lines before the data
  double meanDataLineBytes = 0;
  bool sawData = false;
};

Sniffed sniff(std::string_view head, const ReadOptions& options, const std::string& source)
{
  Sniffed s;
  std::vector<std::string_view> lines;  // content lines after comments
  std::vector<std::size_t> lineNumbers; // their 1-based numbers
  std::vector<std::size_t> lineEnds;    // byte offsets just past them
  text::LineCursor cur(head);
  std::string_view line;
  bool inPreamble = true;
  std::size_t preambleLines = 0, preambleBytes = 0;
  while (lines.size() < kSniffLines && cur.next(line))
  {
    if (cur.position() == head.size() && head.back() != '\n' && lines.size() > 2)
      break; // incomplete last line of a block: not needed for sniffing
    if (inPreamble && (isBlankLine(line) || isComment(line)))
    {
      if (isComment(line))
        if (auto r = rateFromComment(line))
        {
          s.commentRate = r;
          s.commentRateLine = cur.lineNumber();
        }
      ++preambleLines;
      preambleBytes = cur.position();
      continue;
    }
    inPreamble = false;
    if (isBlankLine(line))
      continue;
    lines.push_back(line);
    lineNumbers.push_back(cur.lineNumber());
    lineEnds.push_back(cur.position());
  }
  if (lines.empty())
    throw RigLogError(source, "empty file (no data lines)");

  // Delimiter: the first candidate giving the same field count (> 1) on every sampled line
  // after the first (which may be a header with its own quirks, but must not have fewer).
  char delim = options.csvDelimiter;
  std::vector<std::string_view> fields;
  if (delim == 0)
  {
    const char candidates[] = { '\t', ';', ',', ' ' };
    delim = 0;
    // The first candidate that splits the first line into more than one field and gives
    // the same count on most sampled lines (a ragged row must not change the dialect).
    // When none agrees, a tab, semicolon or comma that splits the first line still wins: the
    // lines that do not match are then ragged rows (an error with their line), not the fields
    // of a one-column file (a file cut inside its first data row must not read as one column
    // named after the whole header).
    char firstSplitting = 0;
    for (char c : candidates)
    {
      splitFields(lines[0], c, fields);
      const std::size_t count = fields.size();
      if (count < 2)
        continue;
      if (firstSplitting == 0 && c != ' ')
        firstSplitting = c;
      std::size_t agree = 0;
      for (const auto& l : lines)
      {
        splitFields(l, c, fields);
        agree += fields.size() == count ? 1 : 0;
      }
      if (2 * agree > lines.size())
      {
        delim = c;
        break;
      }
    }
    if (delim == 0)
      delim = firstSplitting;
  }
  s.dialect.delimiter = delim;

  // Decimal separator.
  char decimal = options.csvDecimal;
  if (decimal == 0)
  {
    decimal = '.';
    if (delim != ',')
      for (std::size_t i = 1; i < lines.size() && decimal == '.'; ++i)
      {
        splitFields(lines[i], delim, fields);
        for (auto f : fields)
          if (looksDecimalComma(f))
          {
            decimal = ',';
            break;
          }
      }
    if (decimal == '.' && delim != ',' && lines.size() == 1)
    {
      splitFields(lines[0], delim, fields);
      for (auto f : fields)
        if (looksDecimalComma(f))
          decimal = ',';
    }
  }
  s.dialect.decimal = decimal;

  auto numericLine = [&](std::string_view l)
  {
    splitFields(l, delim, fields);
    for (auto f : fields)
    {
      double v = 0;
      const auto st = text::parseNumber(unquote(f), decimal, v);
      if (st == text::NumberStatus::NotANumber || st == text::NumberStatus::Empty)
        return false;
    }
    return true;
  };

  std::size_t dataStart = 0; // index into lines
  splitFields(lines[0], delim, fields);
  const std::size_t ncol = fields.size();
  if (!numericLine(lines[0]))
  {
    s.dialect.hasHeader = true;
    splitFields(lines[0], delim, fields);
    std::set<std::string> seen;
    for (std::size_t i = 0; i < fields.size(); ++i)
    {
      std::string name, unit;
      splitNameUnit(fields[i], name, unit);
      if (name.empty())
        name = "column " + std::to_string(i + 1);
      if (!seen.insert(name).second)
        throw RigLogError(source,
                          "duplicate column name \"" + name + "\"",
                          RigLogError::Location{ lineNumbers[0], i + 1 });
      s.names.push_back(name);
      s.units.push_back(unit);
    }
    dataStart = 1;
    // A units row right after the header: text only, no field a number.
    auto textOnlyLine = [&](std::string_view l)
    {
      splitFields(l, delim, fields);
      bool any = false;
      for (auto f : fields)
      {
        double v = 0;
        const auto st = text::parseNumber(unquote(f), decimal, v);
        if (st == text::NumberStatus::Ok || st == text::NumberStatus::NonFinite)
          return false;
        any = any || st == text::NumberStatus::NotANumber;
      }
      return any;
    };
    if (lines.size() > 1 && textOnlyLine(lines[1]))
    {
      splitFields(lines[1], delim, fields);
      if (fields.size() == ncol)
      {
        for (std::size_t i = 0; i < ncol; ++i)
          if (s.units[i].empty())
          {
            std::string u(unquote(fields[i]));
            if (u.size() >= 2 && (u.front() == '[' || u.front() == '('))
              u = u.substr(1, u.size() - 2);
            s.units[i] = u;
          }
        dataStart = 2;
      }
    }
  }
  else
  {
    for (std::size_t i = 0; i < ncol; ++i)
    {
      s.names.push_back("ch" + std::to_string(i + 1));
      s.units.emplace_back();
    }
  }
  if (dataStart > 0)
  {
    s.dialect.headerLines = lineNumbers[dataStart - 1];
    s.firstLineBytes = lineEnds[dataStart - 1];
  }
  else
  {
    s.dialect.headerLines = preambleLines;
    s.firstLineBytes = preambleBytes;
  }
  s.sawData = dataStart < lines.size();
  if (s.sawData)
  {
    const std::size_t startByte = dataStart > 0 ? lineEnds[dataStart - 1] : preambleBytes;
    s.meanDataLineBytes = static_cast<double>(lineEnds.back() - startByte) /
                          static_cast<double>(lines.size() - dataStart);
  }
  return s;
}

/// The streaming parser proper: fed blocks of complete lines.
class CsvParser
{
public:
  CsvParser(const std::string& source, const ReadOptions& options, std::uint64_t totalBytes)
    : m_source(source)
    , m_options(options)
    , m_totalBytes(totalBytes)
  {
  }

  /// Sniff from the head of the file and set up the columns.
  void begin(std::string_view head, bool headIsWholeFile)
  {
    if (head.size() >= 3 && head.substr(0, 3) == "\xEF\xBB\xBF")
    {
      head.remove_prefix(3);
      m_skipBom = true;
    }
    if (!headIsWholeFile && head.rfind('\n') == std::string_view::npos)
      throw RigLogError(m_source,
                        "first line longer than " + std::to_string(kSniffBytes) +
                          " bytes: not a delimited text log");
    Sniffed s =
      sniff(headIsWholeFile ? head : head.substr(0, head.rfind('\n') + 1), m_options, m_source);
    m_dialect = s.dialect;
    m_names = s.names;
    m_units = s.units;
    m_commentRate = s.commentRate;
    m_commentRateLine = s.commentRateLine;
    m_ncol = m_names.size();
    if (m_dialect.hasHeader)
      for (std::size_t i = 0; i < m_ncol; ++i)
        if (isTimeName(m_names[i]))
        {
          m_timeColumn = static_cast<long>(i);
          m_timeScale = timeUnitScale(m_units[i]);
          if (m_timeScale == 0.0)
            throw RigLogError(m_source,
                              "time column \"" + m_names[i] + "\" has unit \"" + m_units[i] +
                                "\"; expected s, ms, us, ns or min",
                              RigLogError::Location{ m_dialect.headerLines, i + 1 });
          break;
        }
    m_values.resize(m_ncol);
    // Reserve from the file size (plus 3 %), so that the columns do not grow by doubling.
    if (s.sawData && s.meanDataLineBytes > 0)
    {
      const double rows = static_cast<double>(m_totalBytes - std::min<std::uint64_t>(
                                                               m_totalBytes, s.firstLineBytes)) /
                            s.meanDataLineBytes * 1.03 +
                          16.0;
      const auto r = static_cast<std::size_t>(std::min(rows, 4.0e9));
      for (std::size_t c = 0; c < m_ncol; ++c)
        if (static_cast<long>(c) != m_timeColumn)
          m_values[c].reserve(r);
    }
    m_row.resize(m_ncol);
  }

  /// Parse the complete lines in [data, data+size); with `final`, a last line without '\n'
  /// too. Returns the bytes consumed.
  std::size_t feed(const char* data, std::size_t size, bool final)
  {
    const char* p = data;
    const char* end = data + size;
    if (m_skipBom && m_lineNo == 0 && size >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0)
      p += 3;
    while (p < end)
    {
      const char* nl =
        static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      if (!nl && !final)
        break;
      const char* lineEnd = nl ? nl : end;
      ++m_lineNo;
      if (m_lineNo > m_dialect.headerLines)
      {
        const std::size_t rowsBefore = m_rows;
        parseLine(p, lineEnd);
        if (!nl && m_rows > rowsBefore)
          m_unterminatedLastRow = m_lineNo;
      }
      p = nl ? nl + 1 : end;
    }
    return static_cast<std::size_t>(p - data);
  }

  RigLog finish()
  {
    if (m_rows == 0)
      throw RigLogError(
        m_source, "no data rows" + std::string(m_dialect.hasHeader ? " after the header" : ""));
    RigLog log;
    log.sourcePath = m_source;
    double rate = 0.0, start = 0.0;
    if (m_timeColumn >= 0)
    {
      if (m_rows < 2)
        throw RigLogError(m_source, "one row: a time column needs two to give a rate");
      rate = static_cast<double>(m_rows - 1) / (m_tLast - m_t0);
      start = m_t0;
      if (auto why = implausibleSampleRate(rate))
        throw RigLogError(m_source,
                          "the time column (from " + rateText(m_t0) + " to " + rateText(m_tLast) +
                            " s in " + std::to_string(m_rows) + " rows) gives a sample rate of " +
                            rateText(rate) + " Hz, which " + *why,
                          RigLogError::Location{ m_dialect.headerLines + 1,
                                                 static_cast<std::size_t>(m_timeColumn) + 1 });
      if (m_options.sampleRateHz > 0.0 &&
          std::abs(m_options.sampleRateHz - rate) > 0.005 * m_options.sampleRateHz)
        throw RigLogError(m_source,
                          "the time column gives " + std::to_string(rate) +
                            " Hz, but the stated sample rate is " +
                            std::to_string(m_options.sampleRateHz) + " Hz");
    }
    else if (m_options.sampleRateHz > 0.0)
      rate = m_options.sampleRateHz;
    else if (m_commentRate)
    {
      rate = *m_commentRate;
      if (auto why = implausibleSampleRate(rate))
        throw RigLogError(m_source,
                          "the comment states a sample rate of " + rateText(rate) + " Hz, which " +
                            *why,
                          RigLogError::Location{ m_commentRateLine, 0 });
    }
    else
      throw RigLogError(m_source,
                        "the file has no time column and states no sample rate",
                        RigLogProblem::SampleRateMissing);
    for (std::size_t c = 0; c < m_ncol; ++c)
    {
      if (static_cast<long>(c) == m_timeColumn)
        continue;
      Channel ch;
      ch.name = m_names[c];
      ch.unit = m_units[c];
      ch.sampleRateHz = rate;
      ch.startOffsetS = start;
      auto& v = m_values[c];
      if (v.capacity() > v.size() + v.size() / 16 + 1024)
        v.shrink_to_fit();
      ch.samples = std::move(v);
      log.channels.push_back(std::move(ch));
    }
    if (log.channels.empty())
      throw RigLogError(m_source, "only a time column, no channels");
    if (m_unterminatedLastRow > 0)
      log.warnings.push_back(m_source + ":" + std::to_string(m_unterminatedLastRow) +
                             ": the last line has no line break at its end; if the file was "
                             "cut short, the last value of that line may have lost digits");
    return log;
  }

  void reportProgress(std::uint64_t done)
  {
    if (m_options.cancel && m_options.cancel->load())
      throw ImportCancelled(m_source);
    if (m_options.progress && !m_options.progress(done, m_totalBytes))
      throw ImportCancelled(m_source);
  }

  const CsvDialect& dialect() const { return m_dialect; }

private:
  [[noreturn]] void fail(const std::string& what, std::size_t column)
  {
    throw RigLogError(m_source, what, RigLogError::Location{ m_lineNo, column });
  }

  std::string columnLabel(std::size_t c) const
  {
    return "column " + std::to_string(c + 1) + " (" + m_names[c] + ")";
  }

  [[noreturn]] void badField(std::string_view field, std::size_t c)
  {
    double v = 0;
    const auto st = text::parseNumber(unquote(field), m_dialect.decimal, v);
    if (st == text::NumberStatus::Empty)
      fail("empty value in " + columnLabel(c), c + 1);
    if (st == text::NumberStatus::NonFinite)
      fail("NaN or infinite value \"" + std::string(field) + "\" in " + columnLabel(c), c + 1);
    fail("not a number: \"" + std::string(field.substr(0, 40)) + "\" in " + columnLabel(c), c + 1);
  }

  void parseLine(const char* b, const char* e)
  {
    if (e > b && e[-1] == '\r')
      --e;
    // Blank lines (e.g. at the end) are skipped.
    const char* q = b;
    while (q < e && (*q == ' ' || *q == '\t'))
      ++q;
    if (q == e)
      return;
    if (*q == '#')
      return;

    std::size_t c = 0;
    const char d = m_dialect.delimiter;
    const char* p = b;
    if (d == ' ')
      p = q;
    while (true)
    {
      // Field [p, fe)
      const char* fe;
      if (d == 0)
        fe = e;
      else if (d == ' ')
      {
        fe = p;
        while (fe < e && *fe != ' ' && *fe != '\t')
          ++fe;
      }
      else
      {
        fe = static_cast<const char*>(std::memchr(p, d, static_cast<std::size_t>(e - p)));
        if (!fe)
          fe = e;
      }
      if (c >= m_ncol)
        fail("row has more than the " + std::to_string(m_ncol) + " fields of the " +
               (m_dialect.hasHeader ? "header" : "first row") + " (ragged row)",
             c + 1);
      // Trim blanks.
      const char* fb = p;
      const char* fz = fe;
      while (fb < fz && (*fb == ' ' || *fb == '\t'))
        ++fb;
      while (fz > fb && (fz[-1] == ' ' || fz[-1] == '\t'))
        --fz;
      double v;
      bool ok = false;
      if (m_dialect.decimal == '.' && fb < fz && *fb != '+')
      {
        const auto r = std::from_chars(fb, fz, v);
        ok = r.ec == std::errc() && r.ptr == fz && std::isfinite(v);
      }
      else
        ok = text::parseNumber(std::string_view(fb, static_cast<std::size_t>(fz - fb)),
                               m_dialect.decimal,
                               v) == text::NumberStatus::Ok;
      if (!ok)
        badField(std::string_view(fb, static_cast<std::size_t>(fz - fb)), c);
      m_row[c] = v;
      ++c;
      if (fe >= e)
        break;
      p = fe + 1;
      if (d == ' ')
      {
        while (p < e && (*p == ' ' || *p == '\t'))
          ++p;
        if (p >= e)
          break;
      }
    }
    if (c != m_ncol)
      fail("row has " + std::to_string(c) + " of the " + std::to_string(m_ncol) +
             " fields of the " + (m_dialect.hasHeader ? "header" : "first row") +
             " (ragged or truncated row)",
           c + 1);

    if (m_timeColumn >= 0)
    {
      const auto tc = static_cast<std::size_t>(m_timeColumn);
      const double t = m_row[tc] * m_timeScale;
      if (m_rows == 0)
        m_t0 = t;
      else
      {
        const double step = t - m_tLast;
        if (step <= 0.0)
          fail("time goes backwards or repeats: " + std::to_string(t) + " s after " +
                 std::to_string(m_tLast) + " s in " + columnLabel(tc),
               tc + 1);
        if (m_rows == 1)
          m_dt = step;
        else if (std::abs(step - m_dt) > 0.25 * m_dt + 1e-12 * std::abs(t))
          fail("non-uniform sampling: time step " + std::to_string(step) +
                 " s, the first "
                 "step was " +
                 std::to_string(m_dt) + " s (gap or jitter) in " + columnLabel(tc),
               tc + 1);
      }
      m_tLast = t;
    }
    for (std::size_t k = 0; k < m_ncol; ++k)
    {
      if (static_cast<long>(k) == m_timeColumn)
        continue;
      auto& col = m_values[k];
      if (col.size() == col.capacity())
        col.reserve(col.size() + col.size() / 4 + 1024);
      col.push_back(m_row[k]);
    }
    ++m_rows;
  }

  const std::string& m_source;
  const ReadOptions& m_options;
  std::uint64_t m_totalBytes;
  CsvDialect m_dialect;
  bool m_skipBom = false;
  std::vector<std::string> m_names, m_units;
  std::optional<double> m_commentRate;
  std::size_t m_commentRateLine = 0;
  std::size_t m_ncol = 0;
  long m_timeColumn = -1;
  double m_timeScale = 1.0;
  std::vector<std::vector<double>> m_values;
  std::vector<double> m_row;
  std::size_t m_lineNo = 0;
  std::size_t m_rows = 0;
  /// Line number of a last data row that ended without '\n' (0: none).
  std::size_t m_unterminatedLastRow = 0;
  double m_t0 = 0, m_tLast = 0, m_dt = 0;
};

struct FileCloser
{
  void operator()(std::FILE* f) const { std::fclose(f); }
};

} // namespace

CsvDialect detectCsvDialect(std::string_view head, const ReadOptions& options)
{
  return sniff(head, options, "text").dialect;
}

RigLog parseCsv(std::string_view textIn, const std::string& sourceName, const ReadOptions& options)
{
  if (textIn.empty())
    throw RigLogError(sourceName, "empty file");
  CsvParser parser(sourceName, options, textIn.size());
  parser.begin(textIn, true);
  parser.feed(textIn.data(), textIn.size(), true);
  return parser.finish();
}

RigLog readCsv(const std::string& path, const ReadOptions& options)
{
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec)
    throw RigLogError(path, "cannot open file: " + ec.message());
  if (size == 0)
    throw RigLogError(path, "empty file");
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f)
    throw RigLogError(path, "cannot open file");

  CsvParser parser(path, options, size);
  std::vector<char> buffer(kBlockBytes);
  std::size_t filled = std::fread(buffer.data(), 1, buffer.size(), f.get());
  bool eof = filled < buffer.size();
  parser.begin(std::string_view(buffer.data(), std::min(filled, kSniffBytes)),
               eof && filled <= kSniffBytes);
  std::uint64_t done = 0;
  while (true)
  {
    const std::size_t used = parser.feed(buffer.data(), filled, eof);
    done += used;
    parser.reportProgress(done);
    if (eof)
      break;
    // Keep the incomplete last line, refill behind it.
    const std::size_t rest = filled - used;
    if (rest == buffer.size())
    {
      if (buffer.size() >= kMaxLineBytes)
        throw RigLogError(path,
                          "a line longer than " + std::to_string(kMaxLineBytes >> 20) +
                            " MiB: not a delimited text log");
      buffer.resize(buffer.size() * 2);
    }
    std::memmove(buffer.data(), buffer.data() + used, rest);
    const std::size_t got = std::fread(buffer.data() + rest, 1, buffer.size() - rest, f.get());
    if (std::ferror(f.get()))
      throw RigLogError(
        path, "read error", RigLogError::Location{ 0, 0, static_cast<std::int64_t>(done) });
    filled = rest + got;
    eof = got < buffer.size() - rest;
  }
  return parser.finish();
}

} // namespace rotortwin::io
