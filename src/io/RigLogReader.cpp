#include "io/RigLogReader.h"

#include "io/CsvReader.h"
#include "io/LvmReader.h"
#include "io/MatReader.h"
#include "io/UffFile.h"
#include "io/WavReader.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace rotortwin::io
{
namespace
{

std::string lowerExtension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(),
                 ext.end(),
                 ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string formatFromContent(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw RigLogError(path, "cannot open file");
  char head[256] = {};
  in.read(head, sizeof head);
  const auto n = static_cast<std::size_t>(in.gcount());
  if (n == 0)
    throw RigLogError(path, "empty file");
  const std::string_view h(head, n);
  if (h.rfind("MATLAB", 0) == 0)
    return "mat";
  if (h.rfind("LabVIEW Measurement", 0) == 0)
    return "lvm";
  if (n >= 12 && (h.rfind("RIFF", 0) == 0 || h.rfind("RF64", 0) == 0) && h.substr(8, 4) == "WAVE")
    return "wav";
  if (h.rfind("fLaC", 0) == 0 || h.rfind("FORM", 0) == 0)
    return "wav";
  // UFF: a line holding only -1 (right-justified in 6 columns) starts every dataset.
  std::size_t i = h.find_first_not_of(" \t\r\n");
  if (i != std::string_view::npos && h.substr(i, 2) == "-1")
  {
    const std::size_t j = i + 2;
    if (j >= n || h[j] == '\n' || h[j] == '\r' || h[j] == ' ')
      return "uff";
  }
  // Text that is not one of the above: delimited text.
  std::size_t printable = 0;
  for (char c : h)
    if (std::isprint(static_cast<unsigned char>(c)) || c == '\n' || c == '\r' || c == '\t')
      ++printable;
  if (printable == n)
    return "csv";
  throw RigLogError(path,
                    "unknown file format (neither CSV/TSV text, MATLAB, LabVIEW LVM, UFF "
                    "nor WAV)");
}

} // namespace

std::string detectRigLogFormat(const std::string& path)
{
  const std::string ext = lowerExtension(path);
  if (ext == ".mat")
    return "mat";
  if (ext == ".lvm")
    return "lvm";
  if (ext == ".uff" || ext == ".unv" || ext == ".uf")
    return "uff";
  if (ext == ".wav" || ext == ".flac" || ext == ".aif" || ext == ".aiff")
    return "wav";
  if (ext == ".csv" || ext == ".tsv")
    return "csv";
  return formatFromContent(path);
}

RigLog readRigLog(const std::string& path, const ReadOptions& options)
{
  if (!std::filesystem::exists(path))
    throw RigLogError(path, "no such file");
  if (std::filesystem::is_directory(path))
    throw RigLogError(path, "is a directory, not a log file");
  const std::string format = options.format.empty() ? detectRigLogFormat(path) : options.format;
  RigLog log;
  if (format == "mat")
    log = readMat(path, options);
  else if (format == "csv")
    log = readCsv(path, options);
  else if (format == "uff")
    log = readUff(path, options);
  else if (format == "wav")
    log = readWav(path, options);
  else if (format == "lvm")
    log = readLvm(path, options);
  else
    throw RigLogError(path, "format \"" + format + "\" is not one of csv, mat, lvm, uff, wav");
  if (log.channels.empty() && log.spectra.empty())
    throw RigLogError(path, "no channels or spectra in the file");
  log.sourcePath = path;
  // Channels of one rate but unequal length are kept as they are (never padded or cut to one
  // length), and the user is told.
  for (std::size_t i = 1; i < log.channels.size(); ++i)
  {
    const Channel& a = log.channels.front();
    const Channel& b = log.channels[i];
    if (a.sampleRateHz == b.sampleRateHz && a.samples.size() != b.samples.size())
      log.warnings.push_back(path + ": channels differ in length (\"" + a.name + "\" " +
                             std::to_string(a.samples.size()) + " samples, \"" + b.name + "\" " +
                             std::to_string(b.samples.size()) +
                             "); each is kept as it is, none is padded");
  }
  if (options.channelMap)
    options.channelMap->apply(log);
  return log;
}

} // namespace rotortwin::io
