/// Live-stream benchmarks: six probe channels and a keyphasor at 12.8 kHz, 20 s of a shaft at
/// 1500 rpm (1X, 2X and noise), in 0.1 s blocks as a source delivers them.
///   live_processing_6ch   stream monitor + revolution tracker (1X/2X, orbit waveforms) +
///                         rolling spectra of the 6 probes (4096 points every 0.25 s); the
///                         figure is the real-time factor (seconds of stream per second of CPU)
///                         on one core, goal >= 50
///   live_recording_6ch    the same stream through the recorder to a temporary file (CSV,
///                         float32 text, written once a second), real-time factor, goal >= 50
///   live_payload_6ch      binary MQTT payload encode + decode of the same blocks, factor
#include "BenchRegistry.h"

#include "io/BlockPayload.h"
#include "io/StreamMonitor.h"
#include "io/StreamRecorder.h"
#include "signal/RevolutionTracker.h"
#include "signal/RollingSpectrum.h"

#include <cmath>
#include <ctime>
#include <filesystem>
#include <numbers>
#include <random>

namespace rotortwin::bench
{

namespace
{
constexpr double kRateHz = 12800.0;
constexpr double kSeconds = 20.0;
constexpr std::size_t kFrames = 1280;

double cpuSeconds()
{
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

const std::vector<io::SampleBlock>& blocks()
{
  static const std::vector<io::SampleBlock> all = []
  {
    std::vector<io::SampleBlock> out;
    std::mt19937 rng(2);
    std::normal_distribution<double> noise(0.0, 0.3e-6);
    const auto count = static_cast<std::size_t>(kSeconds * kRateHz / kFrames);
    for (std::size_t b = 0; b < count; ++b)
    {
      io::SampleBlock block;
      block.sequence = b;
      block.sampleRateHz = kRateHz;
      block.firstSampleTimeS = static_cast<double>(b * kFrames) / kRateHz;
      for (const char* name : { "X1", "Y1", "X2", "Y2", "X3", "Y3" })
        block.channels.push_back({ name, "m" });
      block.channels.push_back({ "KP", "V" });
      block.samples.assign(7, std::vector<double>(kFrames));
      for (std::size_t k = 0; k < kFrames; ++k)
      {
        const double t = block.firstSampleTimeS + static_cast<double>(k) / kRateHz;
        const double turns = 25.0 * t;
        const double th = 2.0 * std::numbers::pi * turns;
        for (std::size_t c = 0; c < 6; ++c)
          block.samples[c][k] = 30e-6 * std::cos(th - 0.4 * static_cast<double>(c)) +
                                4e-6 * std::cos(2 * th - 0.1 * static_cast<double>(c)) + noise(rng);
        block.samples[6][k] = turns - std::floor(turns) < 0.05 ? -10.0 : -2.0;
      }
      out.push_back(std::move(block));
    }
    return out;
  }();
  return all;
}

nlohmann::json result(double cpuS, double wallMs, std::size_t revolutions = 0)
{
  nlohmann::json j;
  j["milliseconds"] = wallMs;
  j["cpu_seconds"] = cpuS;
  j["stream_seconds"] = kSeconds;
  j["channels"] = 7;
  j["sample_rate_hz"] = kRateHz;
  j["real_time_factor"] = kSeconds / cpuS;
  j["goal_real_time_factor"] = 50.0;
  j["goal_ms"] = 1000.0 * kSeconds / 50.0;
  if (revolutions)
    j["revolutions"] = revolutions;
  return j;
}

nlohmann::json benchProcessing()
{
  const auto& all = blocks();
  std::size_t revolutions = 0;
  double cpu = 1e300;
  const double wall = bestOfMs(
    3,
    [&]
    {
      const double c0 = cpuSeconds();
      io::StreamMonitor monitor;
      signal::RevolutionTracker tracker({ "X1", "Y1", "X2", "Y2", "X3", "Y3" },
                                        std::vector<double>(6, 1.0));
      std::vector<signal::RollingSpectrum> spectra(6);
      revolutions = 0;
      for (const auto& b : all)
      {
        const auto v = monitor.check(b, 0.0);
        std::vector<std::span<const double>> probes(b.samples.begin(), b.samples.begin() + 6);
        revolutions +=
          tracker
            .push(b.firstSampleTimeS, b.sampleRateHz, b.samples[6], probes, v.continuesPrevious)
            .size();
        for (std::size_t c = 0; c < 6; ++c)
          spectra[c].push(b.firstSampleTimeS, b.sampleRateHz, b.samples[c], v.continuesPrevious);
      }
      cpu = std::min(cpu, cpuSeconds() - c0);
    });
  return result(cpu, wall, revolutions);
}

nlohmann::json benchRecording()
{
  const auto& all = blocks();
  const auto dir = std::filesystem::temp_directory_path() / "rotortwin-bench-live";
  std::filesystem::create_directories(dir);
  double cpu = 1e300;
  int run = 0;
  std::uintmax_t bytes = 0;
  const double wall = bestOfMs(3,
                               [&]
                               {
                                 const auto path = dir / ("run" + std::to_string(run++) + ".csv");
                                 std::filesystem::remove(path);
                                 std::filesystem::remove(path.string() + ".events.txt");
                                 const double c0 = cpuSeconds();
                                 {
                                   io::StreamRecorder recorder(path.string());
                                   for (const auto& b : all)
                                     recorder.write(b, b.sequence > 0);
                                 }
                                 cpu = std::min(cpu, cpuSeconds() - c0);
                                 bytes = std::filesystem::file_size(path);
                               });
  std::filesystem::remove_all(dir);
  auto j = result(cpu, wall);
  j["file_bytes"] = bytes;
  return j;
}

nlohmann::json benchPayload()
{
  const auto& all = blocks();
  double cpu = 1e300;
  std::size_t bytes = 0;
  const double wall = bestOfMs(3,
                               [&]
                               {
                                 const double c0 = cpuSeconds();
                                 for (const auto& b : all)
                                 {
                                   const auto payload = io::encodeBlockBinary(b);
                                   bytes = payload.size();
                                   const auto back = io::decodeBlock(payload);
                                   if (back.frames() != b.frames())
                                     throw std::runtime_error("payload round trip lost samples");
                                 }
                                 cpu = std::min(cpu, cpuSeconds() - c0);
                               });
  auto j = result(cpu, wall);
  j["payload_bytes_per_block"] = bytes;
  return j;
}

const BenchRegistrar kProcessing{ { "live_processing_6ch", &benchProcessing } };
const BenchRegistrar kRecording{ { "live_recording_6ch", &benchRecording } };
const BenchRegistrar kPayload{ { "live_payload_6ch", &benchPayload } };
} // namespace

} // namespace rotortwin::bench
