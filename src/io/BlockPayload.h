#pragma once
/// The payload of one sample block in an MQTT message (docs/live-streaming.md has the table):
///
/// Binary (little-endian throughout):
///   offset size  field
///   0      4     magic "RTSB"
///   4      2     format version, 1
///   6      2     channel count C (>= 1)
///   8      8     block sequence number (uint64): 0, 1, 2, ... per publisher
///   16     8     sample rate [Hz] (IEEE 754 double)
///   24     8     time of the first sample [s] (double, on the publisher's clock)
///   32     4     frames N per channel (uint32)
///   36     ...   C channel descriptors: name length (uint16) + UTF-8 name, unit length
///                (uint16) + UTF-8 unit
///   ...    4 C N samples (IEEE 754 float32), channel-major: N of channel 0, then channel 1...
/// The message ends there: shorter is truncated, longer is an error (both named).
///
/// JSON (UTF-8, one object; the first non-blank byte is '{'):
///   {"format": "rotortwin-block", "version": 1, "sequence": 12, "rate_hz": 12800,
///    "t0_s": 1.2, "channels": [{"name": "X1", "unit": "m"}, ...],
///    "samples": [[...channel 0...], [...channel 1...]]}
/// Missing or mistyped fields are errors naming the field.

#include "io/SampleStream.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rotortwin::io
{

/// Encode a block as the binary payload (samples rounded to float32).
std::vector<std::uint8_t> encodeBlockBinary(const SampleBlock& block);
/// Encode a block as the JSON payload (samples printed at float32 precision).
std::string encodeBlockJson(const SampleBlock& block);

/// Decode either payload (JSON when the first non-blank byte is '{'). Throws
/// std::runtime_error with a message naming what is wrong ("the payload ends at byte 40,
/// inside the name of channel 2", "field 'rate_hz' is missing").
SampleBlock decodeBlock(std::span<const std::uint8_t> payload);

} // namespace rotortwin::io
