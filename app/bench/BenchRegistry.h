#pragma once
/// rotortwin-bench: each Bench*.cpp module registers benchmarks; main runs them (all, or those
/// named on the command line) and prints one JSON document: {"benchmarks": [{"name": ...,
/// "milliseconds": ..., "goal_ms": ..., ...extra fields}]}.

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rotortwin::bench
{

struct Benchmark
{
  std::string name;
  /// Returns a JSON object with at least "milliseconds" (measured on one core); may add
  /// "goal_ms" and any figures worth reporting (sizes, errors against the full model, ...).
  std::function<nlohmann::json()> run;
};

std::vector<Benchmark>& registry();

struct BenchRegistrar
{
  explicit BenchRegistrar(Benchmark b) { registry().push_back(std::move(b)); }
};

/// Best-of-`repeats` wall time of f in milliseconds.
template<class F>
double bestOfMs(int repeats, F&& f)
{
  double best = 1e300;
  for (int i = 0; i < repeats; ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return best;
}

/// Absolute path of a shipped file (models/...): below the installation's share/rotortwin when
/// this program runs installed (ROTORTWIN_BIN_TO_DATA from its own folder, so an unpacked
/// package works anywhere), else in the source tree (models/, tests/data/).
inline std::string sourcePath(const std::string& relative)
{
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error)
  {
    const auto installed = exe.parent_path() / ROTORTWIN_BIN_TO_DATA / relative;
    if (std::filesystem::exists(installed, error))
      return installed.lexically_normal().string();
  }
  return std::string(ROTORTWIN_SOURCE_DIR) + "/" + relative;
}

} // namespace rotortwin::bench
