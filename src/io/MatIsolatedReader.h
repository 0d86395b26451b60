#pragma once
/// MAT v7.3 (HDF5) files are read by libmatio in a child process, the small program
/// `rotortwin-mat73-reader`, which sends what it read back through a pipe.
///
/// Why: libhdf5 1.10.8 (Debian 12) does not survive every damaged file. fuzz_mat finds within
/// 20 s a heap-use-after-free inside it (H5O__attr_open_by_name under matio's
/// Mat_VarReadNextInfo), and HDF5's structure (superblock, object headers, B-trees, heaps,
/// attribute messages) is too large to validate completely before it is opened. In a child of
/// its own, whatever libhdf5 does to its memory cannot reach the program's: a crash, an abort
/// or a sanitizer report ends the child, and the reader says that the file is damaged. Nothing
/// read by a child that did not finish cleanly is used.
///
/// The child: no standard input, standard error discarded, no core file, at most
/// kMat73ReaderCpuSeconds of CPU time (HDF5 looping on a damaged file is stopped) and 1 GiB
/// plus 32 times the file's size of address space (at most 3/4 of the memory; not in an
/// AddressSanitizer build): libhdf5 sizes buffers from a damaged header (4.2 GB for 4.4 KB). It is
/// started with posix_spawn (no code runs between fork and exec, so it is safe from any thread
/// of the workbench). Cancel (ReadOptions::cancel or progress returning false) kills it.
///
/// Where the program is: $ROTORTWIN_MAT73_READER when set, else the installed place relative
/// to the running program (../libexec/rotortwin/ from bin/), else the build tree's.
///
/// The pipe carries a small binary stream in the machine's byte order (both ends are the same
/// build): "RTMAT73" 0x0A, a u32 version, then records, each a tag byte:
///   'N' u32 count, count x (u32 length, bytes)              every variable's name
///   'W' u32 length, bytes                                     a warning
///   'V' u32 length, name, u8 complex, u64 rows, u64 cols, rows*cols doubles (real part),
///       and as many again for the imaginary part when complex a numeric variable
///   'E' u8 problem, u64 line, u64 column, i64 byte offset, u32 length, reason
///                                                             the reader's error (RigLogError)
///   'Z'                                                       the end; the child exits 0
/// The parent checks every count against the file's size before trusting it.

#include "io/MatContents.h"
#include "io/RigLogReader.h"

#include <string>

namespace rotortwin::io
{

/// CPU seconds a child may spend on one file (a 2 GB v7.3 file reads in well under a minute).
constexpr int kMat73ReaderCpuSeconds = 600;

/// Reads `path` (a MAT v7.3 file) through the child program into `sink`. Throws RigLogError:
/// the reader's own error as the child found it, "the MAT v7.3 (HDF5) file is damaged ..." when
/// the child crashed or stopped early, or that the reader program is missing;
/// ImportCancelled when cancelled.
void readMatContentsIsolated(const std::string& path,
                             const ReadOptions& options,
                             MatContentsSink& sink);

/// The child program's body: `rotortwin-mat73-reader [--skip-unsupported] FILE` reads FILE with
/// readMatContents and writes the stream above to standard output. Returns the exit code.
int runMat73ReaderChild(int argc, char** argv);

} // namespace rotortwin::io
