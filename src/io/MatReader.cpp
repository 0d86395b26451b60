#include "io/MatReader.h"

#include "io/MatContents.h"
#include "io/MatFileLayout.h"
#include "io/MatIsolatedReader.h"
#include "io/SampleRate.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <regex>

namespace rotortwin::io
{
namespace
{

bool isFrequencyName(const std::string& n)
{
  static const char* const kNames[] = { "f",         "freq", "frequency", "fHz", "freqHz",
                                        "Frequency", "F",    "freq_hz",   "f_hz" };
  return std::find(std::begin(kNames), std::end(kNames), n) != std::end(kNames);
}

bool isRateName(const std::string& n)
{
  static const char* const kNames[] = {
    "fs", "Fs", "FS", "fsHz", "sampleRate", "sample_rate", "SampleRate", "sampling_rate"
  };
  return std::find(std::begin(kNames), std::end(kNames), n) != std::end(kNames);
}

const std::regex& cwruChannelPattern()
{
  static const std::regex re("X[0-9]+_?(DE|FE|BA)_time");
  return re;
}

} // namespace

std::optional<double> knownDatasetSampleRateHz(const std::string& path,
                                               const std::vector<std::string>& variableNames)
{
  const bool cwru =
    std::any_of(variableNames.begin(),
                variableNames.end(),
                [](const auto& n) { return std::regex_match(n, cwruChannelPattern()); });
  if (!cwru)
    return std::nullopt;
  const std::string file = std::filesystem::path(path).filename().string();
  auto startsWith = [&](const char* prefix) { return file.rfind(prefix, 0) == 0; };
  if (startsWith("12k_") || startsWith("12k "))
    return 12000.0;
  if (startsWith("48k_") || startsWith("48k ") || startsWith("normal_"))
    return 48000.0;
  return std::nullopt;
}

RigLog readMat(const std::string& path, const ReadOptions& options)
{
  if (!std::filesystem::exists(path))
    throw RigLogError(path, "no such file");
  // matio reads a variable that the file cuts short as if it were whole (zeros or stale memory
  // in place of the missing samples): refuse such a file before matio sees it.
  checkMatFileLayout(path);
  // libhdf5 can crash or corrupt memory on a damaged v7.3 file (fuzz_mat: a use-after-free in
  // H5O__attr_open_by_name): those files are read in a child process (MatIsolatedReader.h).
  MatContents contents;
  if (isMatHdf5File(path))
    readMatContentsIsolated(path, options, contents);
  else
    readMatContents(path, options.skipUnsupported, contents);

  RigLog log;
  log.sourcePath = path;
  log.warnings = std::move(contents.warnings);
  std::vector<MatVariable>& vars = contents.variables;
  const std::vector<std::string>& names = contents.variableNames;

  // Scalars (and the sample rate among them).
  std::optional<double> fileRate;
  for (const auto& v : vars)
    if (v.rows * v.cols == 1 && !v.complex)
    {
      log.scalars[v.name] = v.re[0];
      if (isRateName(v.name))
      {
        if (auto why = implausibleSampleRate(v.re[0]))
          throw RigLogError(path,
                            "variable \"" + v.name + "\" states a sample rate of " +
                              rateText(v.re[0]) + " Hz, which " + *why);
        fileRate = v.re[0];
      }
    }

  // Frequency vectors: real vectors with a frequency name.
  const MatVariable* freq = nullptr;
  for (const auto& v : vars)
    if (!v.complex && std::min(v.rows, v.cols) == 1 && v.rows * v.cols > 1 &&
        isFrequencyName(v.name))
      freq = &v;

  for (const auto& v : vars)
  {
    const std::size_t n = v.rows * v.cols;
    if (n == 1 || &v == freq)
      continue;
    const bool vector = std::min(v.rows, v.cols) == 1;
    if (v.complex)
    {
      if (!vector || !freq || freq->rows * freq->cols != n)
      {
        const std::string what = "complex variable \"" + v.name + "\" (" + std::to_string(v.rows) +
                                 " x " + std::to_string(v.cols) +
                                 ") has no frequency vector of its length (f, freq, ...)";
        if (!options.skipUnsupported)
          throw RigLogError(path, what, RigLogProblem::UnsupportedContent);
        log.warnings.push_back(path + ": " + what + "; skipped");
        continue;
      }
      for (std::size_t i = 0; i < n; ++i)
      {
        if (!std::isfinite(v.re[i]) || !std::isfinite(v.im[i]))
          throw RigLogError(path,
                            "variable \"" + v.name +
                              "\" has a non-finite value (NaN or Inf) at "
                              "element " +
                              std::to_string(i + 1));
        if (!std::isfinite(freq->re[i]) || (i > 0 && !(freq->re[i] > freq->re[i - 1])))
          throw RigLogError(path,
                            "frequency vector \"" + freq->name +
                              "\" does not increase at "
                              "element " +
                              std::to_string(i + 1) + " (" + std::to_string(freq->re[i]) + " Hz)");
      }
      SpectrumChannel s;
      s.name = v.name;
      s.frequencyHz = freq->re;
      s.values.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        s.values[i] = { v.re[i], v.im[i] };
      log.spectra.push_back(std::move(s));
      continue;
    }
    const bool cwru = std::regex_match(v.name, cwruChannelPattern());
    if (vector)
    {
      Channel c;
      c.name = v.name;
      c.unit = cwru ? "g" : "";
      c.samples = v.re;
      log.channels.push_back(std::move(c));
    }
    else
    {
      // Longer dimension is time.
      const bool columnsAreChannels = v.rows >= v.cols;
      const std::size_t nch = columnsAreChannels ? v.cols : v.rows;
      const std::size_t len = columnsAreChannels ? v.rows : v.cols;
      for (std::size_t k = 0; k < nch; ++k)
      {
        Channel c;
        c.name = v.name + (columnsAreChannels ? "(:," + std::to_string(k + 1) + ")"
                                              : "(" + std::to_string(k + 1) + ",:)");
        c.samples.resize(len);
        for (std::size_t i = 0; i < len; ++i)
          c.samples[i] = columnsAreChannels ? v.re[k * v.rows + i] : v.re[i * v.rows + k];
        log.channels.push_back(std::move(c));
      }
    }
  }

  // Non-finite samples are bad input, not data.
  for (const auto& c : log.channels)
    for (std::size_t i = 0; i < c.samples.size(); ++i)
      if (!std::isfinite(c.samples[i]))
        throw RigLogError(path,
                          "variable \"" + c.name +
                            "\" has a non-finite value (NaN or "
                            "Inf) at element " +
                            std::to_string(i + 1));

  if (!log.channels.empty())
  {
    double rate = options.sampleRateHz;
    if (rate <= 0.0 && fileRate)
      rate = *fileRate;
    if (rate <= 0.0)
      if (auto known = knownDatasetSampleRateHz(path, names))
        rate = *known;
    if (!(rate > 0.0) || !std::isfinite(rate))
      throw RigLogError(
        path, "the sample rate is not stored in this file", RigLogProblem::SampleRateMissing);
    for (auto& c : log.channels)
      c.sampleRateHz = rate;
  }
  if (log.channels.empty() && log.spectra.empty())
    throw RigLogError(path, "no vector variables that could become channels or spectra");
  return log;
}

} // namespace rotortwin::io
