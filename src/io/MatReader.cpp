#include "io/MatReader.h"

#include "io/MatFileLayout.h"

#include <matio.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <regex>

namespace rotortwin::io
{
namespace
{

thread_local std::string t_lastMatioMessage;

void matioLog(int /*level*/, char* message)
{
  t_lastMatioMessage = message ? message : "";
}

void installMatioLogger()
{
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("rotortwin", &matioLog); });
}

struct MatCloser
{
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer
{
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatPtr = std::unique_ptr<mat_t, MatCloser>;
using VarPtr = std::unique_ptr<matvar_t, VarFreer>;

const char* className(matio_classes c)
{
  switch (c)
  {
    case MAT_C_CELL:
      return "cell array";
    case MAT_C_STRUCT:
      return "struct";
    case MAT_C_OBJECT:
      return "object";
    case MAT_C_CHAR:
      return "char array";
    case MAT_C_SPARSE:
      return "sparse matrix";
    case MAT_C_FUNCTION:
      return "function handle";
    case MAT_C_OPAQUE:
      return "opaque object";
    case MAT_C_EMPTY:
      return "empty";
    default:
      return "numeric";
  }
}

bool isNumericClass(matio_classes c)
{
  switch (c)
  {
    case MAT_C_DOUBLE:
    case MAT_C_SINGLE:
    case MAT_C_INT8:
    case MAT_C_UINT8:
    case MAT_C_INT16:
    case MAT_C_UINT16:
    case MAT_C_INT32:
    case MAT_C_UINT32:
    case MAT_C_INT64:
    case MAT_C_UINT64:
      return true;
    default:
      return false;
  }
}

template<class T>
void copyAs(const void* src, std::size_t n, std::vector<double>& out)
{
  const T* p = static_cast<const T*>(src);
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = static_cast<double>(p[i]);
}

/// Element data of class c at src as doubles.
void toDoubles(matio_classes c, const void* src, std::size_t n, std::vector<double>& out)
{
  switch (c)
  {
    case MAT_C_DOUBLE:
      return copyAs<double>(src, n, out);
    case MAT_C_SINGLE:
      return copyAs<float>(src, n, out);
    case MAT_C_INT8:
      return copyAs<std::int8_t>(src, n, out);
    case MAT_C_UINT8:
      return copyAs<std::uint8_t>(src, n, out);
    case MAT_C_INT16:
      return copyAs<std::int16_t>(src, n, out);
    case MAT_C_UINT16:
      return copyAs<std::uint16_t>(src, n, out);
    case MAT_C_INT32:
      return copyAs<std::int32_t>(src, n, out);
    case MAT_C_UINT32:
      return copyAs<std::uint32_t>(src, n, out);
    case MAT_C_INT64:
      return copyAs<std::int64_t>(src, n, out);
    case MAT_C_UINT64:
      return copyAs<std::uint64_t>(src, n, out);
    default:
      out.clear();
  }
}

struct NumericVar
{
  std::string name;
  std::size_t rows = 0, cols = 0;
  bool complex = false;
  std::vector<double> re, im; // column-major, rows x cols
};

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
  installMatioLogger();
  t_lastMatioMessage.clear();
  if (!std::filesystem::exists(path))
    throw RigLogError(path, "no such file");
  // matio reads a variable that the file cuts short as if it were whole (zeros or stale memory
  // in place of the missing samples): refuse such a file before matio sees it.
  checkMatFileLayout(path);
  MatPtr mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat)
    throw RigLogError(path,
                      "not a readable MATLAB file" +
                        (t_lastMatioMessage.empty() ? "" : " (" + t_lastMatioMessage + ")"));

  // First pass: names and classes only.
  struct Info
  {
    std::string name;
    matio_classes cls;
    double claimedBytes = 0.0; ///< dims x element size, as the header says (not yet read)
  };
  std::vector<Info> infos;
  while (true)
  {
    VarPtr info(Mat_VarReadNextInfo(mat.get()));
    if (!info)
      break;
    double bytes =
      static_cast<double>(Mat_SizeOfClass(info->class_type)) * (info->isComplex ? 2.0 : 1.0);
    for (int d = 0; d < info->rank && info->dims; ++d)
      bytes *= static_cast<double>(info->dims[d]);
    infos.push_back({ info->name ? info->name : "", info->class_type, bytes });
  }
  // zlib (MAT v5 compressed, v7.3 deflate) packs at most about 1032:1: a variable whose
  // dimensions claim more than that of the file is a damaged header, and matio would try to
  // allocate it (fuzz_mat: a v7.3 dataset claiming 4.7 TB in a 4 KB file).
  std::error_code sizeError;
  const double fileBytes = static_cast<double>(std::filesystem::file_size(path, sizeError));
  if (infos.empty())
    throw RigLogError(path,
                      "no variables in the MATLAB file (empty, truncated or not a MAT "
                      "file)" +
                        (t_lastMatioMessage.empty() ? "" : ": " + t_lastMatioMessage));

  RigLog log;
  log.sourcePath = path;
  std::vector<NumericVar> vars;
  std::vector<std::string> names;
  for (const auto& inf : infos)
  {
    names.push_back(inf.name);
    if (!isNumericClass(inf.cls))
    {
      const std::string what = std::string("variable \"") + inf.name + "\" is a " +
                               className(inf.cls) + ", which cannot be a channel";
      if (!options.skipUnsupported)
        throw RigLogError(path, what, RigLogProblem::UnsupportedContent);
      log.warnings.push_back(path + ": " + what + "; skipped");
      continue;
    }
    if (!sizeError && inf.claimedBytes > 1032.0 * fileBytes + 1048576.0)
    {
      char claimed[32];
      std::snprintf(claimed, sizeof claimed, "%.3g", inf.claimedBytes);
      throw RigLogError(path,
                        "variable \"" + inf.name + "\" claims " + claimed +
                          " bytes, more than a file of " +
                          std::to_string(static_cast<std::uint64_t>(fileBytes)) +
                          " bytes can hold even compressed (a damaged file)");
    }
    t_lastMatioMessage.clear();
    VarPtr v(Mat_VarRead(mat.get(), inf.name.c_str()));
    if (!v || (!v->data && Mat_VarGetSize(v.get()) > 0))
      throw RigLogError(path,
                        "cannot read variable \"" + inf.name + "\" (truncated file?)" +
                          (t_lastMatioMessage.empty() ? "" : ": " + t_lastMatioMessage));
    if (v->rank > 2)
    {
      const std::string what = "variable \"" + inf.name + "\" has " + std::to_string(v->rank) +
                               " dimensions; only vectors and matrices become channels";
      if (!options.skipUnsupported)
        throw RigLogError(path, what, RigLogProblem::UnsupportedContent);
      log.warnings.push_back(path + ": " + what + "; skipped");
      continue;
    }
    NumericVar nv;
    nv.name = inf.name;
    nv.rows = v->dims[0];
    nv.cols = v->rank > 1 ? v->dims[1] : 1;
    const std::size_t n = nv.rows * nv.cols;
    if (n == 0)
    {
      log.warnings.push_back(path + ": variable \"" + inf.name + "\" is empty; skipped");
      continue;
    }
    nv.complex = v->isComplex != 0;
    if (nv.complex)
    {
      const auto* split = static_cast<const mat_complex_split_t*>(v->data);
      toDoubles(v->class_type, split->Re, n, nv.re);
      toDoubles(v->class_type, split->Im, n, nv.im);
    }
    else
      toDoubles(v->class_type, v->data, n, nv.re);
    vars.push_back(std::move(nv));
  }

  // Scalars (and the sample rate among them).
  std::optional<double> fileRate;
  for (const auto& v : vars)
    if (v.rows * v.cols == 1 && !v.complex)
    {
      log.scalars[v.name] = v.re[0];
      if (isRateName(v.name))
      {
        if (!(v.re[0] > 0.0) || !std::isfinite(v.re[0]))
          throw RigLogError(path,
                            "variable \"" + v.name + "\" states a sample rate of " +
                              std::to_string(v.re[0]) + " Hz; a rate must be a positive number");
        fileRate = v.re[0];
      }
    }

  // Frequency vectors: real vectors with a frequency name.
  const NumericVar* freq = nullptr;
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
