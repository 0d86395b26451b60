#pragma once
/// Delimited text logs (CSV, TSV, semicolon- or blank-separated), streamed.
///
/// Detected from the first lines, unless ReadOptions fixes them:
/// - delimiter: tab, then semicolon, then comma, then runs of blanks, whichever splits every
///   sampled line into the same number (> 1) of fields; else one column;
/// - decimal separator: ',' when the delimiter is not a comma and numbers look like "1,25";
/// - header: the first line is a header when any of its fields is not a number; a second
///   non-numeric line right after it is read as a units row. Units may also sit in the
///   header: "X1 [mm]" or "X1 (mm)". Without a header the columns are named ch1, ch2, ...;
/// - lines starting with '#' or '%' before the data are comments; one saying
///   "sample rate: 10000" (or "fs = 10000", "sample_rate_hz: ...") gives the rate.
/// Time: a column named time, t, timestamp, zeit or x_value (any unit of s, ms, us, min) gives
/// the rate and start offset; it must increase (going backwards is an error with its line) and
/// be uniform (each step within 25 % of the first). Without one, the rate comes from
/// ReadOptions::sampleRateHz or a comment; when there is none the error says so.
/// Bad input (text in a number column, NaN/Inf, an empty field, ragged or truncated rows,
/// duplicate column names, an empty file) is a RigLogError with the line and column.
/// A last line without a line break is read (hand-written files often end so) with a warning
/// in RigLog::warnings naming the line: if the file was cut short, its last value may have lost
/// digits. Nothing is ever filled in: a cut inside a row leaves it ragged, which is an error.
///
/// Streaming: the file is read in 4 MiB blocks and parsed in place with std::from_chars; the
/// columns are reserved from the file size over the mean line length, so memory stays close
/// to the 8 bytes per number the log holds. progress / cancel from ReadOptions are honoured
/// after every block.

#include "io/RigLogReader.h"

#include <string>
#include <string_view>

namespace rotortwin::io
{

/// What the sniffer decided (exposed for tests and for `info`).
struct CsvDialect
{
  char delimiter = ','; ///< '\t', ';', ',', ' ' (any run of blanks) or 0 (one column)
  char decimal = '.';
  std::size_t headerLines = 0; ///< lines before the first data row (comments, header, units)
  bool hasHeader = false;
};

RigLog readCsv(const std::string& path, const ReadOptions& options = {});
/// The same on text in memory; `sourceName` names it in errors (fuzzing, tests).
RigLog parseCsv(std::string_view text,
                const std::string& sourceName,
                const ReadOptions& options = {});
/// Sniff the dialect from the first lines of a file.
CsvDialect detectCsvDialect(std::string_view head, const ReadOptions& options = {});

} // namespace rotortwin::io
