#include "io/LvmReader.h"

#include "io/SampleRate.h"

#include "io/FileText.h"
#include "io/TextNumbers.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace rotortwin::io
{
namespace
{

constexpr std::string_view kEndOfHeader = "***End_of_Header***";

bool startsWith(std::string_view s, std::string_view p)
{
  return s.substr(0, p.size()) == p;
}

bool containsNoCase(std::string_view s, std::string_view p)
{
  auto it = std::search(s.begin(),
                        s.end(),
                        p.begin(),
                        p.end(),
                        [](char a, char b)
                        {
                          return std::tolower(static_cast<unsigned char>(a)) ==
                                 std::tolower(static_cast<unsigned char>(b));
                        });
  return it != s.end();
}

std::vector<std::string_view> split(std::string_view line, char sep)
{
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true)
  {
    const std::size_t p = line.find(sep, start);
    out.push_back(text::trim(line.substr(start, p == std::string_view::npos ? p : p - start)));
    if (p == std::string_view::npos)
      break;
    start = p + 1;
  }
  return out;
}

bool blank(std::string_view line, char sep)
{
  for (char c : line)
    if (c != ' ' && c != '\t' && c != '\r' && c != sep)
      return false;
  return true;
}

struct SegmentHeader
{
  std::size_t channels = 0;
  std::vector<std::string> samples, yUnit, xDimension, x0, deltaX;
  std::string date, time;
  /// The line (1-based) of each key, for errors about its values.
  std::map<std::string, std::size_t> keyLines;

  std::size_t lineOf(const std::string& key) const
  {
    const auto it = keyLines.find(key);
    return it == keyLines.end() ? 0 : it->second;
  }
};

class LvmParser
{
public:
  LvmParser(std::string_view textIn, const std::string& source, const ReadOptions& options)
    : m_cursor(textIn)
    , m_source(source)
    , m_options(options)
  {
  }

  RigLog run()
  {
    m_log.sourcePath = m_source;
    std::string_view line;
    if (!m_cursor.next(line))
      throw RigLogError(m_source, "empty file");
    if (!startsWith(line, "LabVIEW Measurement"))
      fail("not a LabVIEW measurement file (first line is not \"LabVIEW Measurement\")", 1);
    readFileHeader();
    while (true)
    {
      // Skip blank lines between segments.
      bool more = false;
      while (m_cursor.next(line))
        if (!blank(line, m_sep))
        {
          more = true;
          break;
        }
      if (!more)
        break;
      m_cursor.unread();
      readSegment();
    }
    if (m_log.channels.empty() && m_log.spectra.empty())
      throw RigLogError(m_source, "no data rows (truncated file?)");
    return std::move(m_log);
  }

private:
  [[noreturn]] void fail(const std::string& what,
                         std::size_t column = 0,
                         RigLogProblem problem = RigLogProblem::General)
  {
    throw RigLogError(
      m_source, what, RigLogError::Location{ m_cursor.lineNumber(), column }, problem);
  }

  void readFileHeader()
  {
    std::string_view line;
    while (m_cursor.next(line))
    {
      if (startsWith(line, kEndOfHeader))
        return;
      const auto tab = line.find('\t');
      const std::string_view key = text::trim(line.substr(0, tab));
      const std::string_view value =
        tab == std::string_view::npos ? std::string_view{} : text::trim(line.substr(tab + 1));
      // Values may carry a trailing separator.
      const std::string v(split(value, '\t').front());
      if (key == "Separator")
      {
        if (v == "Tab")
          m_sep = '\t';
        else if (v == "Comma")
          m_sep = ',';
        else
          fail("unknown Separator \"" + v + "\" (expected Tab or Comma)", tab + 2);
      }
      else if (key == "Decimal_Separator")
      {
        if (v != "." && v != ",")
          fail("unknown Decimal_Separator \"" + v + "\"", tab + 2);
        m_decimal = v[0];
      }
      else if (key == "X_Columns")
        m_xColumns = v;
      else if (key == "Date")
        m_date = v;
      else if (key == "Time")
        m_time = v;
    }
    fail("file header has no ***End_of_Header*** (truncated file?)", 0, RigLogProblem::Truncated);
  }

  SegmentHeader readSegmentHeader()
  {
    SegmentHeader h;
    std::string_view line;
    bool sawKey = false;
    while (m_cursor.next(line))
    {
      if (startsWith(line, kEndOfHeader))
      {
        if (!sawKey)
          fail("empty segment header");
        return h;
      }
      if (blank(line, m_sep))
        continue;
      auto fields = split(line, m_sep);
      const std::string key(fields.front());
      std::vector<std::string> values;
      for (std::size_t i = 1; i < fields.size(); ++i)
        values.emplace_back(fields[i]);
      while (!values.empty() && values.back().empty())
        values.pop_back();
      sawKey = true;
      h.keyLines[key] = m_cursor.lineNumber();
      if (key == "Channels")
      {
        double n = 0;
        if (values.empty() || text::parseNumber(values[0], '.', n) != text::NumberStatus::Ok ||
            n < 1 || n > 100000 || n != std::floor(n))
          fail("bad Channels count", key.size() + 2);
        h.channels = static_cast<std::size_t>(n);
      }
      else if (key == "Samples")
        h.samples = values;
      else if (key == "Y_Unit_Label")
        h.yUnit = values;
      else if (key == "X_Dimension")
        h.xDimension = values;
      else if (key == "X0")
        h.x0 = values;
      else if (key == "Delta_X")
        h.deltaX = values;
      else if (key == "Date")
        h.date = values.empty() ? "" : values[0];
      else if (key == "Time")
        h.time = values.empty() ? "" : values[0];
    }
    fail(
      "segment header has no ***End_of_Header*** (truncated file?)", 0, RigLogProblem::Truncated);
  }

  /// Fails naming `line` (a header line) instead of the current one (0: the current one).
  [[noreturn]] void failAt(std::size_t line, const std::string& what)
  {
    if (line == 0)
      fail(what);
    throw RigLogError(m_source, what, RigLogError::Location{ line, 0 });
  }

  double headerNumber(const SegmentHeader& h,
                      const std::vector<std::string>& values,
                      std::size_t i,
                      const char* key,
                      double fallback)
  {
    if (i >= values.size() || values[i].empty())
      return fallback;
    double x = 0;
    if (text::parseNumber(values[i], m_decimal, x) != text::NumberStatus::Ok)
      failAt(h.lineOf(key), std::string("bad ") + key + " value \"" + values[i] + "\"");
    return x;
  }

  void readSegment()
  {
    const SegmentHeader h = readSegmentHeader();
    ++m_segment;
    std::string_view line;
    if (!m_cursor.next(line))
      fail("segment has no column title line (truncated file?)");
    const std::size_t titleLine = m_cursor.lineNumber();
    const auto titles = split(line, m_sep);

    // Columns: X_Value marks the X column of the Y columns after it; "Comment" is dropped.
    struct Column
    {
      std::string title;
      int xColumn = -1; // index into the row of its X values, -1 for none
      std::size_t index = 0;
    };
    std::vector<Column> ys;
    int currentX = -1;
    std::size_t used = 0;
    for (std::size_t i = 0; i < titles.size(); ++i)
    {
      const std::string t(titles[i]);
      if (t == "Comment" && i + 1 == titles.size())
        break;
      used = i + 1;
      if (t == "X_Value")
        currentX = static_cast<int>(i);
      else
        ys.push_back({ t.empty() ? "Untitled " + std::to_string(ys.size() + 1) : t, currentX, i });
    }
    if (ys.empty())
      fail("no channel columns in the title line");
    {
      std::map<std::string, int> seen;
      for (const auto& y : ys)
        if (seen[y.title]++ > 0)
          fail("duplicate channel name \"" + y.title + "\" in the title line", y.index + 1);
    }

    std::vector<std::vector<double>> yValues(ys.size());
    std::vector<double> xValues; // of the first X column
    std::vector<double> row(used);
    const bool haveX = ys.front().xColumn >= 0;
    std::size_t rows = 0;
    while (m_cursor.next(line))
    {
      if ((++rows & 0xffff) == 0 && m_options.cancel && m_options.cancel->load())
        throw ImportCancelled(m_source);
      if (blank(line, m_sep))
        break;
      const auto fields = split(line, m_sep);
      // A row starting with text is the next segment's header.
      double probe = 0;
      if (text::parseNumber(fields[0], m_decimal, probe) == text::NumberStatus::NotANumber &&
          !fields[0].empty())
      {
        m_cursor.unread();
        break;
      }
      // LabVIEW ends every row with a line break: a last row without one was cut inside, and
      // its last number may have lost digits.
      if (!m_cursor.lastLineTerminated())
        fail("the last data row has no line break at its end: the file was cut short inside "
             "it",
             0,
             RigLogProblem::Truncated);
      if (fields.size() < used)
        fail("row has " + std::to_string(fields.size()) + " fields, the title line (line " +
               std::to_string(titleLine) + ") has " + std::to_string(used) +
               " (ragged or truncated row)",
             fields.size() + 1);
      std::size_t column = 0;
      for (std::size_t i = 0; i < used; ++i)
      {
        const auto st = text::parseNumber(fields[i], m_decimal, row[i]);
        column = i + 1;
        if (st == text::NumberStatus::Empty)
          fail("empty value in column " + std::to_string(column) + " (" + std::string(titles[i]) +
                 ")",
               column);
        if (st == text::NumberStatus::NonFinite)
          fail("NaN or infinite value \"" + std::string(fields[i]) + "\" in column " +
                 std::to_string(column) + " (" + std::string(titles[i]) + ")",
               column);
        if (st != text::NumberStatus::Ok)
          fail("not a number: \"" + std::string(fields[i]) + "\" in column " +
                 std::to_string(column) + " (" + std::string(titles[i]) + ")",
               column);
      }
      if (haveX)
      {
        const double x = row[static_cast<std::size_t>(ys.front().xColumn)];
        if (!xValues.empty() && x <= xValues.back())
          fail("X_Value goes backwards or repeats (" + std::to_string(x) + " after " +
                 std::to_string(xValues.back()) + ")",
               static_cast<std::size_t>(ys.front().xColumn) + 1);
        xValues.push_back(x);
      }
      for (std::size_t k = 0; k < ys.size(); ++k)
        yValues[k].push_back(row[ys[k].index]);
    }
    const std::size_t n = yValues.front().size();
    if (n == 0)
      fail("segment " + std::to_string(m_segment) + " has no data rows");

    for (std::size_t k = 0; k < ys.size(); ++k)
    {
      if (k < h.samples.size() && !h.samples[k].empty())
      {
        const double stated = headerNumber(h, h.samples, k, "Samples", 0.0);
        if (stated != static_cast<double>(n))
          fail("segment " + std::to_string(m_segment) + " header states " + h.samples[k] +
                 " samples for \"" + ys[k].title + "\", the data has " + std::to_string(n) +
                 " (truncated file?)",
               0,
               RigLogProblem::Truncated);
      }
      const double x0 = headerNumber(h, h.x0, k, "X0", haveX ? xValues.front() : 0.0);
      // A stated Delta_X must be a usable interval; only a missing one is taken from the X
      // column (a zero or negative one was once replaced silently).
      const bool statedDx = k < h.deltaX.size() && !h.deltaX[k].empty();
      double dx = headerNumber(h, h.deltaX, k, "Delta_X", 0.0);
      if (statedDx && !(dx > 0.0))
        failAt(h.lineOf("Delta_X"),
               "Delta_X of \"" + ys[k].title + "\" is " + h.deltaX[k] +
                 ": an interval between samples must be positive");
      const bool ownX = haveX && ys[k].xColumn == ys.front().xColumn;
      const double xStep = ownX && xValues.size() > 1 ? (xValues.back() - xValues.front()) /
                                                          static_cast<double>(xValues.size() - 1)
                                                      : 0.0;
      if (!statedDx && xStep > 0.0)
        dx = xStep;
      if (statedDx && xStep > 0.0 && std::abs(dx - xStep) > 0.01 * xStep)
        failAt(h.lineOf("Delta_X"),
               "Delta_X of \"" + ys[k].title + "\" is " + h.deltaX[k] +
                 ", but its X column steps by " + rateText(xStep) + " on average");
      const std::string unit = k < h.yUnit.size() ? h.yUnit[k] : "";
      const std::string xDim = k < h.xDimension.size() ? h.xDimension[k] : "";
      const bool spectral = containsNoCase(xDim, "freq") || containsNoCase(ys[k].title, "fft") ||
                            containsNoCase(ys[k].title, "spectrum") ||
                            containsNoCase(ys[k].title, "frequency response") ||
                            containsNoCase(ys[k].title, "psd");
      if (spectral)
      {
        SpectrumChannel s;
        s.name = ys[k].title;
        if (m_segment > 1 && m_log.findSpectrum(s.name))
          s.name += " #" + std::to_string(m_segment);
        s.unit = unit;
        s.magnitudeOnly = true;
        s.values.reserve(n);
        bool negative = false;
        for (double v : yValues[k])
        {
          negative = negative || v < 0.0;
          s.values.emplace_back(v, 0.0);
        }
        s.decibel = negative || containsNoCase(unit, "db") || containsNoCase(ys[k].title, "db");
        if (haveX && ys[k].xColumn == ys.front().xColumn)
          s.frequencyHz = xValues;
        else
        {
          if (!(dx > 0.0))
            fail("no Delta_X for spectrum \"" + s.name + "\"");
          s.frequencyHz.resize(n);
          for (std::size_t i = 0; i < n; ++i)
            s.frequencyHz[i] = x0 + dx * static_cast<double>(i);
        }
        m_log.spectra.push_back(std::move(s));
        continue;
      }
      if (!(dx > 0.0))
        fail("no Delta_X (sample interval) for channel \"" + ys[k].title + "\"");
      if (auto why = implausibleSampleInterval(dx))
        failAt(h.lineOf("Delta_X"),
               "the sample interval of \"" + ys[k].title + "\" (Delta_X " + rateText(dx) + " s) " +
                 *why);
      if (haveX && ys[k].xColumn == ys.front().xColumn && xValues.size() > 2)
      {
        // Uniform sampling: every X within 1 % of an interval of its ideal place.
        for (std::size_t i = 0; i < xValues.size(); ++i)
          if (std::abs(xValues[i] - (xValues.front() + dx * static_cast<double>(i))) >
              0.01 * dx + 1e-12 * std::abs(xValues[i]))
            fail("X_Value is not uniformly sampled at data row " + std::to_string(i + 1) +
                 " of segment " + std::to_string(m_segment));
      }
      Channel* existing = nullptr;
      for (auto& c : m_log.channels)
        if (c.name == ys[k].title)
          existing = &c;
      if (existing && std::abs(existing->sampleRateHz * dx - 1.0) < 1e-9)
      {
        existing->samples.insert(existing->samples.end(), yValues[k].begin(), yValues[k].end());
        continue;
      }
      Channel c;
      c.name = existing ? ys[k].title + " #" + std::to_string(m_segment) : ys[k].title;
      c.unit = unit;
      c.sampleRateHz = 1.0 / dx;
      c.startOffsetS = x0;
      c.samples = std::move(yValues[k]);
      m_log.channels.push_back(std::move(c));
    }
    if (m_log.startTime.empty())
    {
      std::string date = h.date.empty() ? m_date : h.date;
      std::replace(date.begin(), date.end(), '/', '-');
      const std::string time = h.time.empty() ? m_time : h.time;
      if (!date.empty())
        m_log.startTime = time.empty() ? date : date + "T" + time;
    }
  }

  text::LineCursor m_cursor;
  const std::string& m_source;
  const ReadOptions& m_options;
  RigLog m_log;
  char m_sep = '\t';
  char m_decimal = '.';
  std::string m_xColumns = "One";
  std::string m_date, m_time;
  std::size_t m_segment = 0;
};

} // namespace

RigLog parseLvm(std::string_view textIn, const std::string& sourceName, const ReadOptions& options)
{
  return LvmParser(textIn, sourceName, options).run();
}

RigLog readLvm(const std::string& path, const ReadOptions& options)
{
  const std::string content = readWholeFile(path);
  if (content.empty())
    throw RigLogError(path, "empty file");
  return parseLvm(content, path, options);
}

} // namespace rotortwin::io
