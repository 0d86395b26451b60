#pragma once
/// The one exception every rig-log reader, writer and channel map throws for bad input. Its
/// message reads "FILE:LINE:COLUMN: what" (or "FILE: byte OFFSET: what" for binary data), so a
/// user can go straight to the offending place.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace rotortwin::io
{

/// Where in a file a problem is. line and column are 1-based, 0 when not known; byteOffset is
/// set instead of line for binary formats.
struct FileLocation
{
  std::size_t line = 0;
  std::size_t column = 0;
  std::int64_t byteOffset = -1;
};

/// What kind of problem an error is, so that each front end can add its own hint on how to
/// fix it (the CLI names its option, the GUI the field of its Import panel). The message itself
/// stays neutral: it says what is wrong with the file, in the user's words, never how the code
/// or a front end is driven.
enum class RigLogProblem
{
  /// Bad or unreadable content; the message says everything.
  General,
  /// The file stores no sample rate and none was given.
  SampleRateMissing,
  /// A variable or dataset cannot become a channel (struct, cell, text, ...); readers can skip
  /// such variables on request.
  UnsupportedContent,
  /// The file ends before the data its own header promises (cut short, or still being
  /// written).
  Truncated,
};

class RigLogError : public std::runtime_error
{
public:
  using Location = FileLocation;

  RigLogError(std::string file,
              const std::string& what,
              Location where = Location{},
              RigLogProblem problem = RigLogProblem::General)
    : std::runtime_error(format(file, what, where))
    , m_file(std::move(file))
    , m_where(where)
    , m_reason(what)
    , m_problem(problem)
  {
  }
  RigLogError(std::string file, const std::string& what, RigLogProblem problem)
    : RigLogError(std::move(file), what, Location{}, problem)
  {
  }

  const std::string& file() const { return m_file; }
  std::size_t line() const { return m_where.line; }
  std::size_t column() const { return m_where.column; }
  std::int64_t byteOffset() const { return m_where.byteOffset; }
  /// The message without the location prefix.
  const std::string& reason() const { return m_reason; }
  RigLogProblem problem() const { return m_problem; }

private:
  static std::string format(const std::string& file, const std::string& what, Location where)
  {
    std::string text = file;
    if (where.line > 0)
    {
      text += ':';
      text += std::to_string(where.line);
      if (where.column > 0)
      {
        text += ':';
        text += std::to_string(where.column);
      }
    }
    else if (where.byteOffset >= 0)
    {
      text += ": byte ";
      text += std::to_string(where.byteOffset);
    }
    text += ": ";
    text += what;
    return text;
  }

  std::string m_file;
  Location m_where;
  std::string m_reason;
  RigLogProblem m_problem = RigLogProblem::General;
};

/// Thrown when the user cancelled an import (progress callback returned false or the cancel
/// flag was set). Nothing partial is returned.
class ImportCancelled : public RigLogError
{
public:
  explicit ImportCancelled(std::string file)
    : RigLogError(std::move(file), "import cancelled")
  {
  }
};

} // namespace rotortwin::io
