#pragma once
/// One entry point per parser, shared by the libFuzzer targets (tests/fuzz/Fuzz*.cpp, built
/// with the `fuzz` preset) and by the corpus replay test (tests/io/FuzzCorpusReplayTest.cpp,
/// built with the normal compiler). Bad input must end in RigLogError; anything else escaping
/// (another exception, a crash, a sanitizer report) is a bug. Each returns whether the input
/// read (the replay test checks that every seed does).

#include "io/ChannelMap.h"
#include "io/CsvReader.h"
#include "io/LvmReader.h"
#include "io/MatReader.h"
#include "io/MeasuredVectorsFile.h"
#include "io/RigLogError.h"
#include "io/UffFile.h"
#include "io/VectorTable.h"
#include "io/WavReader.h"
#include "model/Mesh.h"
#include "model/ModelFile.h"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

namespace rotortwin::fuzz
{

inline std::string_view asText(const std::uint8_t* data, std::size_t size)
{
  return { reinterpret_cast<const char*>(data), size };
}

inline bool fuzzCsv(const std::uint8_t* data, std::size_t size)
{
  io::ReadOptions options;
  // Half the inputs with a stated rate, so both rate paths are reached.
  options.sampleRateHz = size > 0 && (data[0] & 1) ? 1000.0 : 0.0;
  try
  {
    io::parseCsv(asText(data, size), "fuzz.csv", options);
  }
  catch (const io::RigLogError&)
  {
    return false;
  }
  return true;
}

inline bool fuzzLvm(const std::uint8_t* data, std::size_t size)
{
  try
  {
    io::parseLvm(asText(data, size), "fuzz.lvm");
  }
  catch (const io::RigLogError&)
  {
    return false;
  }
  return true;
}

inline bool fuzzUff(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const io::UffFile file = io::parseUff(asText(data, size), "fuzz.uff");
    io::uffToRigLog(file, "fuzz.uff");
    // What was read must also be writable and read back.
    for (bool binary : { false, true })
      io::parseUff(io::formatUff(file, binary), "fuzz-rewritten.uff");
  }
  catch (const io::RigLogError&)
  {
    return false;
  }
  return true;
}

inline bool fuzzChannelMap(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const io::ChannelMap map = io::ChannelMap::fromJson(asText(data, size), "fuzz.json");
    io::RigLog log;
    log.sourcePath = "fuzz.csv";
    log.channels.push_back({ "ai0", "V", 1000.0, 0.0, { 1.0, -2.0 }, std::nullopt });
    log.channels.push_back({ "ai1", "mV", 1000.0, 0.0, { 3.0, 4.0 }, std::nullopt });
    log.channels.push_back({ "acc_de", "g", 1000.0, 0.0, { 0.5 }, std::nullopt });
    map.apply(log);
    io::ChannelMap::fromJson(map.toJson(), "fuzz-rewritten.json");
  }
  catch (const io::RigLogError&)
  {
    return false;
  }
  return true;
}

/// The readers of binary formats (matio, libsndfile) read from a path: the input goes to a file
/// of this process in the temporary folder first.
inline std::string inputFile(const std::uint8_t* data, std::size_t size, const char* extension)
{
  const std::string path =
    "/tmp/rotortwin-fuzz-" + std::to_string(::getpid()) + "." + std::string(extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
    .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// MAT v5 and v7.3 (HDF5) files through matio.
inline bool fuzzMat(const std::uint8_t* data, std::size_t size)
{
  io::ReadOptions options;
  // Half the inputs (by length, so a mutation keeps most of them where they were) with a rate.
  options.sampleRateHz = size % 2 == 0 ? 12000.0 : 0.0;
  const std::string path = inputFile(data, size, "mat");
  bool read = false;
  try
  {
    io::readMat(path, options);
    read = true;
  }
  catch (const io::RigLogError&)
  {
  }
  ::unlink(path.c_str());
  return read;
}

/// WAV files through libsndfile; what was read must write and read back.
inline bool fuzzWav(const std::uint8_t* data, std::size_t size)
{
  const std::string path = inputFile(data, size, "wav");
  bool read = false;
  try
  {
    const io::RigLog log = io::readWav(path);
    io::writeWav(path, log);
    io::readWav(path);
    read = true;
  }
  catch (const io::RigLogError&)
  {
  }
  ::unlink(path.c_str());
  return read;
}

/// The model reader: a model that reads must also mesh (or be refused by the mesher with a
/// ModelError) and write back to text that reads again.
inline bool fuzzModel(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const model::Rotor rotor = model::readModelJson(std::string(asText(data, size)), "fuzz.json");
    model::buildMesh(rotor);
    model::readModelJson(model::writeModelJson(rotor), "fuzz-rewritten.json");
  }
  catch (const model::ModelError&)
  {
    return false;
  }
  return true;
}

/// The vector-table import (io/VectorTable.h): the first byte picks the mapping (detected from
/// the header, or one of the shipped ones), the rest is the CSV text. A table that reads must
/// write in the RotorTwin layout and read back with the same number of vectors.
inline bool fuzzVectorTable(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
    return false;
  const auto names = io::shippedVectorMappingNames();
  const std::size_t pick = data[0] % (names.size() + 1);
  const std::string_view text = asText(data + 1, size - 1);
  try
  {
    const std::optional<io::VectorColumnMapping> mapping =
      pick == 0 ? std::nullopt
                : std::optional<io::VectorColumnMapping>(io::shippedVectorMapping(names[pick - 1]));
    const io::VectorTable table = io::parseVectorTable(text, "fuzz.csv", mapping);
    const io::VectorTable again =
      io::parseVectorTable(io::formatVectorTable(table),
                           "fuzz-rewritten.csv",
                           io::shippedVectorMapping("rotortwin-vectors"));
    if (again.vectors.size() != table.vectors.size())
      __builtin_trap();
  }
  catch (const io::RigLogError&)
  {
    return false;
  }
  return true;
}

/// A vector-table column mapping file (JSON).
inline bool fuzzVectorMapping(const std::uint8_t* data, std::size_t size)
{
  try
  {
    io::parseVectorMapping(asText(data, size), "fuzz-mapping.json");
  }
  catch (const io::RigLogError&)
  {
    return false;
  }
  return true;
}

/// The measured-vectors side file (io/MeasuredVectorsFile.h) of identify-faults --vectors.
inline bool fuzzVectorsFile(const std::uint8_t* data, std::size_t size)
{
  try
  {
    for (const io::MeasuredVectorEntry& e :
         io::parseMeasuredVectors(asText(data, size), "fuzz.json"))
      if (!(e.amplitudeM >= 0.0) || e.order < 1 || e.probe.empty())
        __builtin_trap();
  }
  catch (const io::RigLogError&)
  {
    return false;
  }
  return true;
}

} // namespace rotortwin::fuzz
