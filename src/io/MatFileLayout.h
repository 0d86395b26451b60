#pragma once
/// Checks that a MATLAB file holds every byte its own headers promise, before libmatio reads
/// it. matio takes a variable whose data is cut short for a whole one and fills the missing
/// part with zeros or with whatever memory it reused (a CWRU file cut at 1 MB read as 121265
/// samples per channel where 3701 were there), so the reader must not trust it with a file
/// that is shorter than its headers say.
///
/// What is checked, by layout (MATLAB "MAT-File Format", The MathWorks, 2019):
/// - level 5 (v5/v6/v7): after the 128-byte text header, each top-level data element (tag of
///   type and byte count, or the 4-byte "small element" form) must end inside the file. For an
///   uncompressed numeric matrix the array flags, dimensions and name are read too, and the
///   real (and imaginary) part must hold exactly rows x cols values of its stored type, inside
///   the element. A compressed element (miCOMPRESSED) is inflated and must end its zlib stream
///   within its bytes, its inflated matrix checked the same way.
/// - level 4: each matrix header (type, rows, columns, imaginary flag, name length) must be
///   followed by rows x cols values of its precision (twice for complex).
/// - v7.3 (HDF5 behind a 512-byte user block): the superblock's end-of-file address must not
///   lie beyond the end of the file.
/// Files of no such layout are left to matio (it gives its own error).

#include <string>

namespace rotortwin::io
{

/// Throws RigLogError (RigLogProblem::Truncated for a file that ends early, General for a
/// header that contradicts itself) naming the variable and the byte offset of its element.
void checkMatFileLayout(const std::string& path);

/// Whether the file's 128-byte MATLAB header says v7.3 (version 0x0200, in either byte order),
/// i.e. matio hands it to libhdf5. False for a file too short or unreadable.
bool isMatHdf5File(const std::string& path);

} // namespace rotortwin::io
