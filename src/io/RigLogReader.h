#pragma once
/// Reading a rig log from any supported file: the one entry point the CLI, the workbench and
/// the analyses use.
///
///   io::ReadOptions options;
///   options.sampleRateHz = 12000.0;            // only when the file does not say
///   io::RigLog log = io::readRigLog("run3.mat", options);
///
/// Formats, chosen by extension and, where the extension is unknown, by content:
///   .csv .tsv .txt .dat  delimited text (CsvReader.h)
///   .mat                 MATLAB v4/v5/v7.3 through libmatio (MatReader.h)
///   .lvm                 LabVIEW measurement text (LvmReader.h)
///   .uff .unv .uf        Universal File datasets 58/58b with 151 and 164 (UffFile.h)
///   .wav (and other libsndfile formats: .flac .aiff)  (WavReader.h)
/// Every reader throws RigLogError (RigLogError.h) naming the file, line or byte offset and
/// column for bad input; ImportCancelled when cancelled. A file that ends before the data its
/// header promises (a .mat variable, a WAV data chunk, an LVM segment, a UFF dataset) is refused
/// (RigLogProblem::Truncated), never completed with zeros or stale memory; messages name what is
/// wrong in the file and leave the hint on how to fix it (an option, a field) to the front end,
/// by RigLogError::problem(). tests/io/TruncationTest.cpp cuts every real file at many offsets.
/// A sample rate or interval that a file states or implies must be plausible (SampleRate.h:
/// finite, positive, 1e-6 to 1e10 Hz), else the error names the field and its line; channels
/// of unequal length (separate MAT variables or UFF functions) are kept at their own lengths,
/// never padded, and RigLog::warnings says that they differ. tests/io/InconsistencyTest.cpp
/// checks each reader against each class of inconsistent file.

#include "io/ChannelMap.h"
#include "io/RigLog.h"
#include "io/RigLogError.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace rotortwin::io
{

struct ReadOptions
{
  /// Sample rate for files that do not carry one (CSV without a time column, CWRU .mat files
  /// outside the known-dataset rule). 0 = take it from the file; a reader that finds none
  /// throws RigLogError saying so. When the file has a time column, a stated rate that
  /// disagrees with it by more than 0.5 % is an error.
  double sampleRateHz = 0.0;
  /// Force a format ("csv", "mat", "lvm", "uff", "wav"); empty = by extension and content.
  std::string format;
  /// Applied to the log after reading (renames, scales, places probes, sets the keyphasor).
  std::optional<ChannelMap> channelMap;
  /// Called now and then with bytes read so far and the file size; return false to cancel.
  std::function<bool(std::uint64_t bytesDone, std::uint64_t bytesTotal)> progress;
  /// Set (from any thread) to cancel; checked as often as progress is called.
  const std::atomic<bool>* cancel = nullptr;
  /// Variables a format cannot represent as channels (a .mat struct, cell or char array) are
  /// an error naming them; with this set they are skipped and listed in RigLog::warnings.
  bool skipUnsupported = false;
  /// CSV only: field delimiter (',', ';', '\t', ' ' for any run of blanks); 0 = detect.
  char csvDelimiter = 0;
  /// CSV only: decimal separator ('.' or ','); 0 = detect.
  char csvDecimal = 0;
};

/// Read the log at `path` with the reader its extension (or content) calls for, then apply
/// options.channelMap. Never returns a log without channels or spectra.
RigLog readRigLog(const std::string& path, const ReadOptions& options = {});

/// The format readRigLog would pick for `path` ("csv", "mat", "lvm", "uff", "wav"); throws
/// RigLogError when the file is of no known kind.
std::string detectRigLogFormat(const std::string& path);

} // namespace rotortwin::io
