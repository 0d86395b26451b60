/// Live tuning, "edit to new data" for one slider step on the shipped RK 4 models
/// (models/rk4-thesis.rotor.json, models/rk4-two-disk.rotor.json), goal 16 ms:
///   live_tuning_<model>: a sim::LiveResponseModel built once; each edit moves bearing 1's kxx by
///     one step of the workbench's log slider (1000 steps over six decades, x10^0.006, up and
///     down alternately) and recomputes what the workbench draws: the 1x sweep at the 61 speeds
///     0..6000 rpm plus the 1200 rpm operating point, the 25-speed Campbell diagram (6 modes,
///     compact basis) and the 1x critical speeds. Reports the median and best over the edits,
///     wall and thread CPU time, and the CPU split (response, Campbell, critical speeds);
///   "rebuild_cpu_ms": the same figures computed the way the workbench did before (assemble,
///     UnbalanceResponse, ModalAnalysis, computeCampbell, findCriticalSpeeds from scratch).
#include "BenchRegistry.h"

#include "model/ModelFile.h"
#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"
#include "sim/HarmonicLoad.h"
#include "sim/LiveResponseModel.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

namespace rotortwin::bench
{
namespace
{

double threadCpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double wallMs()
{
  return std::chrono::duration<double, std::milli>(
           std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

std::vector<double> speedsFromTo(double first, double last, int count)
{
  std::vector<double> s;
  for (int i = 0; i < count; ++i)
    s.push_back(first + (last - first) * i / (count - 1));
  return s;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double best(const std::vector<double>& v)
{
  return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
}

nlohmann::json benchLiveTuning(const std::string& file)
{
  const model::Rotor rotor = model::readModelFile(sourcePath("models/" + file));
  sim::LiveResponseRequest request;
  request.speedsRpm = speedsFromTo(0, 6000, 61);
  request.operatingSpeedRpm = 1200.0;
  request.campbellSpeedsRpm = speedsFromTo(0, 6000, 25);
  request.campbellModes = 6;

  const double b0 = threadCpuMs();
  sim::LiveResponseModel live(rotor);
  const double buildCpu = threadCpuMs() - b0;
  (void)live.evaluate(request); // warm the caches

  const double step = std::pow(10.0, 6.0 / 1000.0);
  model::Rotor edited = rotor;
  std::vector<double> wall, cpu, response, campbell, critical;
  const int edits = 21;
  std::size_t criticalCount = 0;
  for (int e = 0; e < edits; ++e)
  {
    auto& k = edited.bearings[0].coefficients[0].kxxNPerM;
    k = e % 2 == 0 ? k * step : k / step;
    const double w0 = wallMs(), c0 = threadCpuMs();
    live.applyEdits(edited);
    sim::LiveResponse out;
    live.computeSweep(request, out);
    const double c1 = threadCpuMs();
    live.computeCampbell(request, out);
    const double c2 = threadCpuMs();
    live.computeCriticalSpeeds(request, out);
    const double c3 = threadCpuMs(), w3 = wallMs();
    wall.push_back(w3 - w0);
    cpu.push_back(c3 - c0);
    response.push_back(c1 - c0);
    campbell.push_back(c2 - c1);
    critical.push_back(c3 - c2);
    criticalCount = out.criticalSpeeds.size();
  }

  // The old path: everything from scratch per edit (one run).
  const double r0 = threadCpuMs();
  {
    sim::RotorAssembler assembler(edited);
    std::vector<double> speeds = request.speedsRpm;
    speeds.push_back(request.operatingSpeedRpm);
    std::sort(speeds.begin(), speeds.end());
    sim::UnbalanceResponseOptions o;
    o.refine = false;
    o.resonanceHints = false;
    o.grid.refine = false;
    sim::UnbalanceResponse response(assembler, sim::unbalanceLoads(edited), 6000.0, o);
    (void)response.sweep(speeds);
    sim::ModalAnalysis modal(assembler);
    sim::CampbellOptions co;
    co.modeCount = 6;
    (void)sim::computeCampbell(modal, request.campbellSpeedsRpm, co);
    sim::CriticalSpeedOptions cso;
    cso.minRpm = 0;
    cso.maxRpm = 6000;
    cso.gridSpeeds = 25;
    cso.modeCount = 6;
    cso.polishWithFullModel = false;
    (void)sim::findCriticalSpeeds(modal, cso);
  }
  const double rebuildCpu = threadCpuMs() - r0;

  return { { "milliseconds", median(wall) },
           { "cpu_ms", median(cpu) },
           { "best_ms", best(wall) },
           { "best_cpu_ms", best(cpu) },
           { "goal_ms", 16.0 },
           { "response_cpu_ms", median(response) },
           { "campbell_cpu_ms", median(campbell) },
           { "critical_cpu_ms", median(critical) },
           { "edits", edits },
           { "sweep_speeds", request.speedsRpm.size() + 1 },
           { "campbell_speeds", request.campbellSpeedsRpm.size() },
           { "critical_speeds_found", criticalCount },
           { "full_dofs", live.fullSize() },
           { "basis_size", live.reducedSize() },
           { "build_cpu_ms", buildCpu },
           { "rebuild_cpu_ms", rebuildCpu },
           { "campbell_basis",
             "compact (lowest 10 modes of the reduced model + bearing "
             "damping attachments)" } };
}

const BenchRegistrar thesis{ { "live_tuning_rk4_thesis",
                               [] { return benchLiveTuning("rk4-thesis.rotor.json"); } } };
const BenchRegistrar twoDisk{ { "live_tuning_rk4_two_disk",
                                [] { return benchLiveTuning("rk4-two-disk.rotor.json"); } } };

} // namespace
} // namespace rotortwin::bench
