#pragma once
/// What a MAT v7.3 (HDF5) file stores of a variable, asked of libhdf5 directly, because matio
/// cannot say it: a chunked dataset whose writer stopped before every chunk was written (a
/// recorder killed mid-file, a copy cut off and mended by a repair tool) still opens, and
/// HDF5 returns the dataset's fill value (zeros) for the chunks that were never written, so the
/// variable would read as a signal that drops to zero. HDF5 knows which: the dataset's space is
/// then only partly allocated (H5Dget_space_status, H5D_SPACE_STATUS_PART_ALLOCATED), or not
/// at all. Contiguous and compact datasets are allocated whole when written.

#include <string>

namespace rotortwin::io
{

/// How much of a variable's data the file holds.
enum class Mat73Storage
{
  Whole,   ///< every chunk written (or contiguous/compact storage)
  Partial, ///< some chunks were never written: those read as the fill value
  None,    ///< none of its data was written
  Unknown  ///< not a dataset libhdf5 can open at the root (a struct, a damaged file)
};

/// The storage of the variable `name` (a dataset at the file's root) of the MAT v7.3 file at
/// `path`. Opens the file read-only on its own (not through matio's handle); errors of libhdf5
/// give Unknown, never an exception or a message on stderr.
Mat73Storage mat73VariableStorage(const std::string& path, const std::string& name);

} // namespace rotortwin::io
