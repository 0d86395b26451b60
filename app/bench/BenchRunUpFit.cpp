/// Benchmark of the run-up fit (issue 11): the shipped RK 4 two-disk model fitted to the
/// measured raw 1X run-up of the RK 4 unbalance campaign, 1037-2610 rpm (210 vectors; bearing
/// stiffness per direction, modal damping, two disk positions, residual unbalance per disk and
/// the runout vector), the settings of tests/faults/RunUpFitTest.cpp.    goal < 2 s
/// Also the process CPU time of the best run: on a machine shared by other work the wall time
/// is the CPU time stretched by the load.
#include "BenchRegistry.h"

#include "io/VectorTable.h"
#include "model/ModelFile.h"
#include "sim/updating/RunUpFit.h"

#include <algorithm>
#include <ctime>

namespace rotortwin::bench
{
namespace
{
using namespace rotortwin::sim::updating;

nlohmann::json benchRunUpFit()
{
  const model::Rotor nominal = model::readModelFile(sourcePath("models/rk4-two-disk.rotor.json"));
  const io::VectorTable table =
    io::readVectorTable(sourcePath("tests/data/real/rk4-unbalance-campaign/runup_bode.csv"));
  std::vector<RunUpSample> samples;
  for (const auto& v : table.select("X1", 1))
    if (v.speedRpm >= 1037 && v.speedRpm <= 2610)
      samples.push_back({ v.speedRpm, v.phasorM });
  RunUpFitSettings s;
  s.paths = { "bearings/*/kxx_n_per_m", "bearings/*/kyy_n_per_m" };
  s.fitModalDamping = true;
  s.diskPositionToleranceM = 0.02;
  RunUpFitResult result;
  double cpuMs = 1e300;
  const double ms =
    bestOfMs(2,
             [&]
             {
               const std::clock_t c0 = std::clock();
               const RunUpFit fit(nominal, samples, s);
               result = fit.run();
               cpuMs =
                 std::min(cpuMs, 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
             });
  return { { "milliseconds", ms },
           { "cpu_milliseconds", cpuMs },
           { "goal_ms", 2000 },
           { "vectors", samples.size() },
           { "parameters", result.values.size() },
           { "iterations", result.iterations },
           { "model_evaluations", result.evaluations },
           { "cost_after", result.costAfter } };
}

const BenchRegistrar kRunUpFit{ { "runup_fit", &benchRunUpFit } };
} // namespace
} // namespace rotortwin::bench
