#pragma once
/// Checks that a RIFF/WAVE file holds the sound data its header promises, before libsndfile
/// reads it. libsndfile quietly shortens a data chunk that the file cuts short (a WAV cut to
/// 239 of its 8000 frames reads as a whole file of 239 frames), so the reader checks the
/// layout itself (Microsoft/IBM "Multimedia Programming Interface and Data Specifications
/// 1.0", 1991: RIFF chunks of id, 32-bit little-endian size and data padded to an even size).
///
/// Checked: every chunk ends inside the file; a "fmt " chunk comes before "data" and states
/// channels, sample rate and frame size that agree with each other (for PCM and IEEE float:
/// frame size = channels x bytes per sample, byte rate = sample rate x frame size); the data
/// chunk holds whole frames. A data size of 0 or 0xFFFFFFFF is the placeholder of a recorder
/// that was stopped before it wrote the size: then the frames present are read and
/// WavLayout::lengthUnstated says so. RF64/BW64 and non-RIFF files (FLAC, AIFF) are left to
/// libsndfile.

#include <cstdint>
#include <string>

namespace rotortwin::io
{

struct WavLayout
{
  /// True when the file was checked (RIFF/WAVE); false for what is left to libsndfile.
  bool checked = false;
  /// The data chunk gives no length (placeholder size); frames come from the bytes present.
  bool lengthUnstated = false;
  /// Whole frames the data chunk holds (what the header promises, or for lengthUnstated the
  /// whole frames present).
  std::uint64_t frames = 0;
};

/// Throws RigLogError (RigLogProblem::Truncated when the file ends early, General when the
/// header contradicts itself) with the byte offset of the chunk at fault.
WavLayout checkWavFileLayout(const std::string& path);

} // namespace rotortwin::io
