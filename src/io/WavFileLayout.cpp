#include "io/WavFileLayout.h"

#include "io/RigLogError.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace rotortwin::io
{
namespace
{

std::uint32_t le32(const unsigned char* p)
{
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

std::uint16_t le16(const unsigned char* p)
{
  return static_cast<std::uint16_t>(p[0] | p[1] << 8);
}

FileLocation at(std::uint64_t offset)
{
  FileLocation l;
  l.byteOffset = static_cast<std::int64_t>(offset);
  return l;
}

constexpr std::uint32_t kUnstatedSize = 0xffffffffu;

} // namespace

WavLayout checkWavFileLayout(const std::string& path)
{
  std::error_code ec;
  const std::uint64_t fileBytes = std::filesystem::file_size(path, ec);
  if (ec)
    throw RigLogError(path, "cannot open file: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw RigLogError(path, "cannot open file");
  auto readAt = [&](std::uint64_t offset, std::size_t n)
  {
    std::vector<unsigned char> buf(n);
    in.clear();
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in.gcount()) != n)
      throw RigLogError(path, "read error", at(offset));
    return buf;
  };
  auto truncated = [&](std::uint64_t offset, const std::string& what)
  { throw RigLogError(path, what, at(offset), RigLogProblem::Truncated); };
  auto inconsistent = [&](std::uint64_t offset, const std::string& what)
  { throw RigLogError(path, what, at(offset), RigLogProblem::General); };

  WavLayout layout;
  if (fileBytes < 4)
    return layout;
  const auto magic = readAt(0, 4);
  if (std::memcmp(magic.data(), "RIFF", 4) != 0)
    return layout; // RF64, BW64, FLAC, AIFF, ...: libsndfile's business
  if (fileBytes < 12)
  {
    truncated(0, "the file ends inside its 12-byte RIFF header (the file was cut short)");
  }
  const auto riff = readAt(0, 12);
  if (std::memcmp(riff.data() + 8, "WAVE", 4) != 0)
    return layout;
  layout.checked = true;
  const std::uint32_t riffSize = le32(riff.data() + 4);

  bool haveFormat = false, haveData = false;
  std::uint16_t channels = 0, blockAlign = 0;
  std::uint32_t sampleRate = 0;
  std::uint64_t pos = 12;
  while (pos < fileBytes)
  {
    if (pos + 8 > fileBytes)
    {
      // A lone pad byte after the last chunk is harmless; a cut chunk header is not.
      if (fileBytes - pos == 1 && readAt(pos, 1)[0] == 0)
        break;
      truncated(pos, "the file ends inside the header of a chunk (the file was cut short)");
    }
    const auto head = readAt(pos, 8);
    const std::string id(reinterpret_cast<const char*>(head.data()), 4);
    const std::uint32_t size = le32(head.data() + 4);
    const std::uint64_t dataAt = pos + 8;
    const std::uint64_t present = fileBytes - dataAt;
    if (id == "data")
    {
      if (!haveFormat)
        inconsistent(pos, "the sound data comes before the format chunk that describes it");
      haveData = true;
      const bool unstated = size == kUnstatedSize || (size == 0 && present > 0);
      if (unstated)
      {
        layout.lengthUnstated = true;
        layout.frames = present / blockAlign;
        break;
      }
      if (size % blockAlign != 0)
        inconsistent(pos,
                     "the sound data chunk holds " + std::to_string(size) +
                       " bytes, not a whole number of " + std::to_string(blockAlign) +
                       "-byte frames");
      layout.frames = size / blockAlign;
      if (size > present)
        truncated(pos,
                  "the sound data is cut short: the header promises " +
                    std::to_string(layout.frames) + " frames (" + std::to_string(size) +
                    " bytes), the file holds " + std::to_string(present / blockAlign) +
                    " whole frames");
    }
    else if (size > present)
      truncated(pos,
                "the file ends inside its \"" + id + "\" chunk (" + std::to_string(size) +
                  " bytes promised, " + std::to_string(present) +
                  " present): the file was cut short");
    if (id == "fmt ")
    {
      if (size < 16)
        inconsistent(pos, "the format chunk is " + std::to_string(size) + " bytes, less than 16");
      const auto fmt = readAt(dataAt, 16);
      const std::uint16_t tag = le16(fmt.data());
      channels = le16(fmt.data() + 2);
      sampleRate = le32(fmt.data() + 4);
      const std::uint32_t byteRate = le32(fmt.data() + 8);
      blockAlign = le16(fmt.data() + 12);
      const std::uint16_t bits = le16(fmt.data() + 14);
      if (channels == 0)
        inconsistent(pos, "the format chunk states 0 channels");
      if (sampleRate == 0)
        inconsistent(pos, "the format chunk states a sample rate of 0 Hz");
      if (blockAlign == 0)
        inconsistent(pos, "the format chunk states a frame size of 0 bytes");
      const bool plain = tag == 1 || tag == 3 || tag == 0xfffe; // PCM, IEEE float, extensible
      if (plain)
      {
        const std::uint32_t frame = channels * ((bits + 7u) / 8u);
        if (bits == 0 || frame != blockAlign)
          inconsistent(pos,
                       "the format chunk is inconsistent: " + std::to_string(channels) +
                         " channels of " + std::to_string(bits) + " bits make " +
                         std::to_string(frame) + "-byte frames, it states " +
                         std::to_string(blockAlign));
        if (std::uint64_t{ sampleRate } * blockAlign != byteRate)
          inconsistent(pos,
                       "the format chunk is inconsistent: a sample rate of " +
                         std::to_string(sampleRate) + " Hz with " + std::to_string(blockAlign) +
                         "-byte frames makes " +
                         std::to_string(std::uint64_t{ sampleRate } * blockAlign) +
                         " bytes per second, it states " + std::to_string(byteRate));
      }
      haveFormat = true;
    }
    pos = dataAt + size + (size & 1u);
  }
  // The RIFF size last, so that a cut data chunk is reported as such. One byte of slack: the
  // pad byte of an odd-sized last chunk. A recorder that left the data size unstated left
  // this one too.
  if (!layout.lengthUnstated && riffSize != 0 && riffSize != kUnstatedSize &&
      std::uint64_t{ riffSize } + 8 > fileBytes + 1)
    truncated(0,
              "the file is cut short: its RIFF header says the file is " +
                std::to_string(std::uint64_t{ riffSize } + 8) + " bytes long, it holds " +
                std::to_string(fileBytes));
  if (!haveFormat)
    truncated(fileBytes, "the file has no format chunk (it was cut short or is damaged)");
  if (!haveData)
    truncated(fileBytes, "the file has no sound data chunk (it was cut short or is damaged)");
  return layout;
}

} // namespace rotortwin::io
