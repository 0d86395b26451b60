#pragma once
/// MATLAB .mat files (v4, v5 and v7.3/HDF5) through libmatio.
///
/// What becomes what:
/// - a real numeric vector (N x 1 or 1 x N, N > 1) becomes a Channel named after the variable;
///   a real N x M matrix (both > 1) becomes one channel per column (the longer dimension is
///   time), named "var(:,k)" with k from 1;
/// - a numeric scalar goes to RigLog::scalars (e.g. CWRU `X105RPM`);
/// - a complex vector becomes a SpectrumChannel when the file has a real frequency vector of
///   the same length named f, freq, frequency, fHz, freqHz or Frequency (in Hz);
/// - struct, cell, char, sparse, function-handle and object variables are an error naming
///   them (or, with ReadOptions::skipUnsupported, skipped and listed in RigLog::warnings).
/// Sample rate: ReadOptions::sampleRateHz, else a scalar named fs, Fs, FS, fsHz, sampleRate,
/// sample_rate or SampleRate in the file, else knownDatasetSampleRateHz(); when none applies
/// and the file holds channels, RigLogError says that the rate is missing and how to give it.
/// Cut or inconsistent files: the layout is checked against the headers before matio reads
/// anything (MatFileLayout.h), because matio fills a cut variable with zeros or stale memory.
/// v7.3 (HDF5) files are read by matio in a child process (MatIsolatedReader.h): libhdf5 can
/// crash or corrupt memory on a damaged file, and that must end the child, not the program.
/// Units: CWRU acceleration channels (`XnnnDE_time`, `XnnnFE_time`, `XnnnBA_time`) are in g
/// by that dataset's convention; other channels have no unit.

#include "io/RigLogReader.h"

#include <optional>
#include <string>
#include <vector>

namespace rotortwin::io
{

RigLog readMat(const std::string& path, const ReadOptions& options = {});

/// Sample rates of public datasets whose files do not store them (the rule stated in
/// tests/data/real/README.md): Case Western Reserve University bearing files, recognised by
/// their `XnnnDE_time` variables, are 12 kHz when the file name starts with "12k_" and 48 kHz
/// when it starts with "48k_" or "normal_" (the normal baseline was recorded at 48 kHz: its
/// sample count and spectrum only fit that rate). nullopt when no rule applies.
std::optional<double> knownDatasetSampleRateHz(const std::string& path,
                                               const std::vector<std::string>& variableNames);

} // namespace rotortwin::io
