#include "io/WavReader.h"

#include "io/WavFileLayout.h"

#include <sndfile.h>

#include <cmath>
#include <memory>

namespace rotortwin::io
{
namespace
{

struct SndCloser
{
  void operator()(SNDFILE* f) const { sf_close(f); }
};

} // namespace

RigLog readWav(const std::string& path, const ReadOptions& options)
{
  // libsndfile reads a data chunk that the file cuts short as a shorter whole file: check the
  // layout against the header first.
  const WavLayout layout = checkWavFileLayout(path);
  SF_INFO info{};
  std::unique_ptr<SNDFILE, SndCloser> f(sf_open(path.c_str(), SFM_READ, &info));
  if (!f)
    throw RigLogError(path, std::string("not a readable sound file: ") + sf_strerror(nullptr));
  if (info.channels < 1 || info.samplerate < 1)
    throw RigLogError(path, "sound file without channels or sample rate");
  if (info.frames <= 0)
    throw RigLogError(path, "sound file has no samples (empty or truncated)");
  // Normalised doubles: integer PCM to [-1, 1), float data as stored.
  sf_command(f.get(), SFC_SET_NORM_DOUBLE, nullptr, SF_TRUE);
  const auto nch = static_cast<std::size_t>(info.channels);
  RigLog log;
  log.sourcePath = path;
  log.channels.resize(nch);
  for (std::size_t c = 0; c < nch; ++c)
  {
    log.channels[c].name = "ch" + std::to_string(c + 1);
    log.channels[c].unit = "FS";
    log.channels[c].sampleRateHz = info.samplerate;
    log.channels[c].samples.reserve(static_cast<std::size_t>(info.frames));
  }
  std::vector<double> block(4096 * nch);
  sf_count_t done = 0;
  while (true)
  {
    const sf_count_t got = sf_readf_double(f.get(), block.data(), 4096);
    if (got <= 0)
      break;
    for (sf_count_t i = 0; i < got; ++i)
      for (std::size_t c = 0; c < nch; ++c)
      {
        const double v = block[static_cast<std::size_t>(i) * nch + c];
        if (!std::isfinite(v))
          throw RigLogError(path,
                            "NaN or infinite sample at frame " + std::to_string(done + i + 1) +
                              ", channel " + std::to_string(c + 1));
        log.channels[c].samples.push_back(v);
      }
    done += got;
    if (options.cancel && options.cancel->load())
      throw ImportCancelled(path);
  }
  if (done < info.frames)
    throw RigLogError(path,
                      "the sound data ends after " + std::to_string(done) + " of " +
                        std::to_string(info.frames) + " frames (the file was cut short)",
                      RigLogProblem::Truncated);
  if (layout.checked && !layout.lengthUnstated && static_cast<std::uint64_t>(done) != layout.frames)
    throw RigLogError(path,
                      "the header promises " + std::to_string(layout.frames) +
                        " frames of sound, " + std::to_string(done) + " could be read",
                      RigLogProblem::Truncated);
  if (layout.lengthUnstated)
    log.warnings.push_back(path +
                           ": the header does not state the length of the sound data "
                           "(a recording that was not closed properly); the " +
                           std::to_string(done) + " whole frames present were read");
  return log;
}

void writeWav(const std::string& path, const RigLog& log)
{
  if (log.channels.empty())
    throw RigLogError(path, "no channels to write");
  const double rate = log.channels.front().sampleRateHz;
  const std::size_t n = log.channels.front().samples.size();
  for (const auto& c : log.channels)
    if (c.sampleRateHz != rate || c.samples.size() != n)
      throw RigLogError(path,
                        "WAV needs channels of one rate and length; \"" + c.name + "\" differs");
  SF_INFO info{};
  info.channels = static_cast<int>(log.channels.size());
  info.samplerate = static_cast<int>(std::lround(rate));
  info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  std::unique_ptr<SNDFILE, SndCloser> f(sf_open(path.c_str(), SFM_WRITE, &info));
  if (!f)
    throw RigLogError(path, std::string("cannot write: ") + sf_strerror(nullptr));
  std::vector<double> frame(log.channels.size());
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t c = 0; c < frame.size(); ++c)
      frame[c] = log.channels[c].samples[i];
    if (sf_writef_double(f.get(), frame.data(), 1) != 1)
      throw RigLogError(path, "write failed");
  }
}

} // namespace rotortwin::io
