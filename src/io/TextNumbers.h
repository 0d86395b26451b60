#pragma once
/// Number parsing shared by the text readers: std::from_chars (exact, locale-free, no
/// allocation), with a decimal comma where the file uses one, and NaN/Inf told apart from
/// text so that the reader can say which it found.

#include <charconv>
#include <cstring>
#include <string_view>

namespace rotortwin::io::text
{

enum class NumberStatus
{
  Ok,
  NotANumber, ///< text that is no number at all
  NonFinite,  ///< "nan", "inf" and their kin: parsed, but not a measurement
  Empty,
};

inline std::string_view trim(std::string_view s)
{
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r'))
    ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r'))
    --e;
  return s.substr(b, e - b);
}

/// Parse all of `s` (already trimmed) as a double; `decimal` is '.' or ','.
inline NumberStatus parseNumber(std::string_view s, char decimal, double& value)
{
  if (s.empty())
    return NumberStatus::Empty;
  if (s[0] == '+' && s.size() > 1)
    s.remove_prefix(1);
  const char* first = s.data();
  const char* last = s.data() + s.size();
  char buffer[64];
  if (decimal == ',')
  {
    if (s.size() >= sizeof buffer)
      return NumberStatus::NotANumber;
    std::memcpy(buffer, s.data(), s.size());
    for (std::size_t i = 0; i < s.size(); ++i)
      if (buffer[i] == ',')
        buffer[i] = '.';
      else if (buffer[i] == '.')
        return NumberStatus::NotANumber; // a point in a decimal-comma file
    first = buffer;
    last = buffer + s.size();
  }
  const auto r = std::from_chars(first, last, value);
  if (r.ec == std::errc::result_out_of_range)
    return NumberStatus::NonFinite;
  if (r.ec != std::errc() || r.ptr != last)
    return NumberStatus::NotANumber;
  if (value != value || value - value != 0.0)
    return NumberStatus::NonFinite;
  return NumberStatus::Ok;
}

/// Splits text into lines ('\n', with a trailing '\r' removed), counting them from 1.
class LineCursor
{
public:
  explicit LineCursor(std::string_view text)
    : m_text(text)
  {
  }

  /// Next line into `line`; false at the end.
  bool next(std::string_view& line)
  {
    if (m_pos >= m_text.size())
      return false;
    const std::size_t nl = m_text.find('\n', m_pos);
    const std::size_t end = nl == std::string_view::npos ? m_text.size() : nl;
    line = m_text.substr(m_pos, end - m_pos);
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    m_lineStart = m_pos;
    m_lastTerminated = nl != std::string_view::npos;
    m_pos = nl == std::string_view::npos ? m_text.size() : nl + 1;
    ++m_line;
    return true;
  }
  /// Step back to the start of the line last returned (once).
  void unread()
  {
    m_pos = m_lineStart;
    --m_line;
  }
  std::size_t lineNumber() const { return m_line; }
  /// Whether the line last returned ended in '\n' (false for a last line cut short).
  bool lastLineTerminated() const { return m_lastTerminated; }
  /// Byte offset just past the last line returned.
  std::size_t position() const { return m_pos; }
  void seek(std::size_t pos) { m_pos = pos; }
  std::string_view rest() const { return m_text.substr(m_pos); }

private:
  std::string_view m_text;
  std::size_t m_pos = 0;
  std::size_t m_lineStart = 0;
  std::size_t m_line = 0;
  bool m_lastTerminated = true;
};

} // namespace rotortwin::io::text
