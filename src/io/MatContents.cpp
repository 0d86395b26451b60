#include "io/MatContents.h"
#include "io/Mat73Storage.h"

#include "io/RigLogError.h"

#include <matio.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>

namespace rotortwin::io
{
namespace
{

thread_local std::string t_lastMatioMessage;

/// matio's last message, first line only: libhdf5's error stack follows it line by line
/// ("file : ../../../src/H5FDint.c:182", "major: ..."), which says nothing to a user.
void matioLog(int /*level*/, char* message)
{
  t_lastMatioMessage = message ? message : "";
  const auto end = t_lastMatioMessage.find('\n');
  if (end != std::string::npos)
    t_lastMatioMessage.resize(end);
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

} // namespace

double maxMatVariableBytes(double fileBytes)
{
  return 1032.0 * fileBytes + 1048576.0;
}

void readMatContents(const std::string& path, bool skipUnsupported, MatContentsSink& sink)
{
  installMatioLogger();
  t_lastMatioMessage.clear();
  MatPtr mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat)
    throw RigLogError(path,
                      "not a readable MATLAB file" +
                        (t_lastMatioMessage.empty() ? "" : " (" + t_lastMatioMessage + ")"));

  const bool v73 = Mat_GetVersion(mat.get()) == MAT_FT_MAT73;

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
    // An empty dimension counts as 1: matio still sizes buffers by the other ones (fuzz_mat: a
    // level-4 header of 83886080 x 0 made it clear 2 GB for 20-80 s).
    for (int d = 0; d < info->rank && info->dims; ++d)
      bytes *= std::max(1.0, static_cast<double>(info->dims[d]));
    infos.push_back({ info->name ? info->name : "", info->class_type, bytes });
  }
  // A variable whose dimensions claim more than zlib can pack into the file is a damaged
  // header, and matio would try to allocate it (fuzz_mat: a v7.3 dataset claiming 4.7 TB in a
  // 4 KB file).
  std::error_code sizeError;
  const double fileBytes = static_cast<double>(std::filesystem::file_size(path, sizeError));
  if (infos.empty())
    throw RigLogError(path,
                      "no variables in the MATLAB file (empty, truncated or not a MAT "
                      "file)" +
                        (t_lastMatioMessage.empty() ? "" : ": " + t_lastMatioMessage));

  std::vector<std::string> names;
  for (const auto& inf : infos)
    names.push_back(inf.name);
  sink.names(names);
  for (const auto& inf : infos)
  {
    if (!isNumericClass(inf.cls))
    {
      const std::string what =
        std::string("variable \"") + inf.name + "\" " +
        (inf.cls == MAT_C_EMPTY ? std::string("is empty")
                                : std::string("is a ") + className(inf.cls)) +
        ", which cannot be a channel";
      if (!skipUnsupported)
        throw RigLogError(path, what, RigLogProblem::UnsupportedContent);
      sink.warning(path + ": " + what + "; skipped");
      continue;
    }
    if (!sizeError && inf.claimedBytes > maxMatVariableBytes(fileBytes))
    {
      char claimed[32];
      std::snprintf(claimed, sizeof claimed, "%.3g", inf.claimedBytes);
      throw RigLogError(path,
                        "variable \"" + inf.name + "\" claims " + claimed +
                          " bytes, more than a file of " +
                          std::to_string(static_cast<std::uint64_t>(fileBytes)) +
                          " bytes can hold even compressed (a damaged file)");
    }
    // v7.3: HDF5 hands the fill value (zeros) out for chunks that were never written; matio
    // cannot tell, so libhdf5 is asked (Mat73Storage.h) before the variable is read.
    if (v73)
    {
      const Mat73Storage storage = mat73VariableStorage(path, inf.name);
      if (storage == Mat73Storage::Partial || storage == Mat73Storage::None)
        throw RigLogError(path,
                          "variable \"" + inf.name + "\" is cut short: " +
                            (storage == Mat73Storage::None ? "none" : "only part") +
                            " of its data was written to the file (a recording stopped early, "
                            "or a damaged copy); the rest would read as zeros",
                          RigLogProblem::Truncated);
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
      if (!skipUnsupported)
        throw RigLogError(path, what, RigLogProblem::UnsupportedContent);
      sink.warning(path + ": " + what + "; skipped");
      continue;
    }
    MatVariable nv;
    nv.name = inf.name;
    nv.rows = v->dims[0];
    nv.cols = v->rank > 1 ? v->dims[1] : 1;
    const std::size_t n = nv.rows * nv.cols;
    if (n == 0)
    {
      sink.warning(path + ": variable \"" + inf.name + "\" is empty; skipped");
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
    sink.variable(std::move(nv));
  }
}

} // namespace rotortwin::io
