/// Benchmarks of the fault studies (goals from issue 5):
///   faults_load_cases      LC1-LC5 at six increments on the RK 4 thesis model   < 100 ms
///   faults_update          6-parameter update against 12 targets                < 1 s
///   faults_identify        fault identification over every node (1x, 5 speeds)  < 100 ms
///                          (receptance set-up included)
///   faults_identify_two    the same data, the two-fault search over every pair of nodes
///   faults_update_plain    the update by the reference path (re-mesh, dense LU, finite
///                          differences), for the before/after comparison
/// Each reports best-of wall time ("milliseconds") and thread CPU time ("cpu_ms"); the load-case
/// and identification benchmarks also time the reference (plain, dense) path.
#include "BenchRegistry.h"
#include "core/Conventions.h"

#include "model/ModelFile.h"
#include "sim/ParameterPath.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"
#include "sim/faults/FaultForceIdentifier.h"
#include "sim/faults/LoadCaseStudy.h"
#include "sim/updating/ModelUpdater.h"

#include <time.h>

namespace rotortwin::bench
{
namespace
{
using namespace rotortwin::sim;

model::Rotor thesisModel()
{
  return model::readModelFile(sourcePath("models/rk4-thesis.rotor.json"));
}

double threadCpuMs()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/// Best-of-repeats wall and thread-CPU milliseconds of f.
struct Timing
{
  double wallMs = 1e300, cpuMs = 1e300;
};
template<class F>
Timing timeBest(int repeats, F&& f)
{
  Timing t;
  for (int i = 0; i < repeats; ++i)
  {
    const double c0 = threadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    t.cpuMs = std::min(t.cpuMs, threadCpuMs() - c0);
    t.wallMs = std::min(t.wallMs, std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return t;
}

std::vector<updating::UpdateTarget> updateTargets(const std::vector<std::string>& paths,
                                                  const std::vector<double>& factors,
                                                  model::Rotor& truth)
{
  for (std::size_t k = 0; k < paths.size(); ++k)
    sim::ParameterPath(paths[k], truth).scale(truth, factors[k]);
  RotorAssembler assembler(truth);
  std::vector<updating::UpdateTarget> targets;
  for (double rpm : { 900.0, 1800.0 })
  {
    const Eigen::VectorXcd r = sim::unbalanceProbePhasors(assembler, rpm);
    for (Eigen::Index p = 0; p < r.size(); ++p)
    {
      updating::UpdateTarget t;
      t.kind = updating::UpdateTarget::Kind::Vector;
      t.speedRpm = rpm;
      t.probe = truth.probes[static_cast<std::size_t>(p)].name;
      t.amplitudeM = std::abs(r(p));
      t.phaseDeg = phaseLagDeg(r(p));
      targets.push_back(t);
    }
  }
  return targets;
}

const std::vector<std::string> kUpdatePaths{
  "bearings/0/kxx_n_per_m", "bearings/1/kxx_n_per_m", "bearings/0/kyy_n_per_m",
  "bearings/1/kyy_n_per_m", "disks/1/mass_kg",        "unbalances/0/magnitude_kg_m"
};
const std::vector<double> kUpdateFactors{ 1.2, 0.9, 0.85, 1.1, 1.05, 1.3 };

nlohmann::json updateBench(bool plain)
{
  const model::Rotor nominal = thesisModel();
  model::Rotor truth = nominal;
  const auto targets = updateTargets(kUpdatePaths, kUpdateFactors, truth);
  updating::ModelUpdater updater(nominal, kUpdatePaths, targets);
  updating::UpdateOptions options;
  if (plain)
  {
    updater.setFastAssembly(false);
    options.analyticSensitivities = false;
  }
  updating::UpdateResult res;
  const Timing t = timeBest(plain ? 1 : 3, [&] { res = updater.run(options); });
  double worst = 0.0;
  for (std::size_t k = 0; k < kUpdatePaths.size(); ++k)
    worst = std::max(
      worst,
      std::abs(res.parameters[k].value / sim::ParameterPath(kUpdatePaths[k], truth).value(truth) -
               1.0));
  return nlohmann::json{ { "milliseconds", t.wallMs },
                         { "cpu_ms", t.cpuMs },
                         { "goal_ms", 1000 },
                         { "parameters", kUpdatePaths.size() },
                         { "targets", targets.size() },
                         { "iterations", res.iterations },
                         { "worst_relative_error", worst },
                         { "path",
                           plain ? "plain (re-mesh, dense LU, finite differences)"
                                 : "fast (incremental sparse, analytic sensitivities)" } };
}

std::vector<faults::HarmonicMeasurement> identifyData(const RotorAssembler& assembler)
{
  std::vector<faults::HarmonicMeasurement> data;
  for (double rpm : { 900.0, 1200.0, 1500.0, 1800.0, 2400.0 })
    data.push_back({ rpm, 1, sim::unbalanceProbePhasors(assembler, rpm) });
  return data;
}

const BenchRegistrar kLoadCases{
  { "faults_load_cases",
    []
    {
      const model::Rotor rotor = thesisModel();
      faults::SweepConfig config{ 1200.0,
                                  faults::thesisLoadCases(rotor),
                                  faults::thesisIncrements() };
      std::size_t items = 0;
      // Set-up (the one assembly) included: a study is built and run per request.
      const Timing t =
        timeBest(5,
                 [&]
                 {
                   faults::LoadCaseStudy study(rotor, config);
                   const auto r = faults::finishSweep(
                     config, study.probeNames(), study.run(), faults::digestMeasured20Hz());
                   items = r.items.size();
                 });
      faults::LoadCaseStudy study(rotor, config);
      double worst = 0.0;
      const Timing plain =
        timeBest(1,
                 [&]
                 {
                   for (std::size_t i = 0; i < study.itemCount(); ++i)
                   {
                     const auto a = study.runItemPlain(i);
                     const auto b = study.runItem(i);
                     for (std::size_t p = 0; p < a.amplitudeM.size(); ++p)
                       worst = std::max(worst, std::abs(b.amplitudeM[p] / a.amplitudeM[p] - 1.0));
                   }
                 });
      return nlohmann::json{ { "milliseconds", t.wallMs },
                             { "cpu_ms", t.cpuMs },
                             { "goal_ms", 100 },
                             { "items", items },
                             { "plain_plus_fast_ms", plain.wallMs },
                             { "plain_plus_fast_cpu_ms", plain.cpuMs },
                             { "max_relative_difference_vs_plain", worst } };
    } }
};

const BenchRegistrar kUpdate{ { "faults_update", [] { return updateBench(false); } } };
const BenchRegistrar kUpdatePlain{ { "faults_update_plain", [] { return updateBench(true); } } };

const BenchRegistrar kIdentify{
  { "faults_identify",
    []
    {
      model::Rotor rotor = thesisModel();
      RotorAssembler assembler(rotor);
      const auto data = identifyData(assembler);
      std::size_t nodes = 0;
      double setupMs = 0.0;
      const Timing t = timeBest(
        5,
        [&]
        {
          const auto t0 = std::chrono::steady_clock::now();
          faults::FaultForceIdentifier id(assembler, data);
          setupMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                      .count();
          nodes = id.leastSquares(1, faults::EquivalentLoad::Unbalance).candidates.size();
        });
      const Timing dense = timeBest(
        1,
        [&]
        {
          faults::FaultForceIdentifier id(assembler, data, faults::ReceptanceSolver::Dense);
          nodes = id.leastSquares(1, faults::EquivalentLoad::Unbalance).candidates.size();
        });
      return nlohmann::json{ { "milliseconds", t.wallMs },
                             { "cpu_ms", t.cpuMs },
                             { "goal_ms", 100 },
                             { "nodes", nodes },
                             { "speeds", data.size() },
                             { "receptance_setup_ms_included", setupMs },
                             { "dense_path_ms", dense.wallMs },
                             { "dense_path_cpu_ms", dense.cpuMs } };
    } }
};

const BenchRegistrar kIdentifyTwo{
  { "faults_identify_two",
    []
    {
      model::Rotor rotor = thesisModel();
      RotorAssembler assembler(rotor);
      const auto data = identifyData(assembler);
      std::size_t pairs = 0;
      const Timing t = timeBest(3,
                                [&]
                                {
                                  faults::FaultForceIdentifier id(assembler, data);
                                  pairs =
                                    id.twoFaults(1, faults::EquivalentLoad::Unbalance).pairsTried;
                                });
      return nlohmann::json{ { "milliseconds", t.wallMs },
                             { "cpu_ms", t.cpuMs },
                             { "pairs", pairs },
                             { "speeds", data.size() } };
    } }
};

} // namespace
} // namespace rotortwin::bench
