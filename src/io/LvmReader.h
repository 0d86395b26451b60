#pragma once
/// LabVIEW measurement files (.lvm, text, Writer_Version 1 and 2).
///
/// Layout: "LabVIEW Measurement" then a file header of "Key<sep>value" lines ending in
/// ***End_of_Header***; then one or more segments, each a segment header (Channels, Samples,
/// Date, Time, Y_Unit_Label, X_Dimension, X0, Delta_X: one value per channel) ending in
/// ***End_of_Header***, a column title line ("X_Value", channel names, "Comment") and data
/// rows. Separator (Tab or Comma) and Decimal_Separator ('.' or ',') come from the file
/// header; X_Columns says whether there is no X column, one, or one per channel.
///
/// Time-domain channels get sampleRateHz = 1 / Delta_X and startOffsetS = X0; a following
/// segment with the same channel name and Delta_X continues it. A channel is frequency-domain
/// when its X_Dimension is Frequency or its title names a spectrum ("FFT", "Spectrum",
/// "Frequency Response", "PSD"): it becomes a SpectrumChannel with magnitudeOnly set, in the
/// Y_Unit_Label unit, and `decibel` set when the label or title says dB or when any magnitude
/// is negative (a linear magnitude cannot be: LabVIEW's "FFT - (RMS)" export in dB, like
/// tests/data/real/cantilever-impulse-fft/FFT_data.lvm, carries no dB label).
///
/// Cut files: LabVIEW ends every row with a line break, so a last data row without one was cut
/// inside (its last number may have lost digits) and is an error (RigLogProblem::Truncated), as
/// is a segment with fewer rows than its Samples field states.

#include "io/RigLogReader.h"

#include <string>
#include <string_view>

namespace rotortwin::io
{

RigLog readLvm(const std::string& path, const ReadOptions& options = {});
/// The same on text in memory; `sourceName` names it in errors (fuzzing, tests).
RigLog parseLvm(std::string_view text,
                const std::string& sourceName,
                const ReadOptions& options = {});

} // namespace rotortwin::io
