#pragma once
/// WAV (and the other formats libsndfile reads: FLAC, AIFF, ...) as a rig log.
///
/// Each audio channel becomes a Channel "ch1", "ch2", ... at the file's sample rate. Scale:
/// samples are read as doubles normalised to full scale, so integer PCM maps to [-1, 1)
/// (16-bit: x / 32768) and float files keep their values; the unit is "FS" (fraction of full
/// scale). A channel map's "scale" (for instance the recorder's volts at full scale) turns
/// them into physical units.
///
/// A file cut short is refused, never read as a shorter whole one: the RIFF layout is checked
/// against the header first (WavFileLayout.h), and every frame the header promises must be read.
/// The one partial read is a WAV whose data size is the placeholder of a recorder that was not
/// closed (0 or 0xFFFFFFFF): its whole frames are read and RigLog::warnings says so.

#include "io/RigLogReader.h"

namespace rotortwin::io
{

RigLog readWav(const std::string& path, const ReadOptions& options = {});
/// Write channels of one sample rate as 32-bit float WAV (values as they are, no scaling).
void writeWav(const std::string& path, const RigLog& log);

} // namespace rotortwin::io
