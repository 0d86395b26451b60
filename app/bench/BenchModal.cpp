/// Modal benchmarks on models/rk4-two-disk.rotor.json meshed to 2 cm elements:
///   modal_one_speed_cold   assemble + reduced basis + complex modes at one speed (goal 5 ms)
///   campbell_200_speeds    Campbell 0-10,000 rpm at 200 speeds, MAC tracking (goal 100 ms)
///   campbell_cli_rk4_thesis  what `rotortwin-cli campbell models/rk4-thesis.rotor.json
///                          --speeds-rpm 0:10000:50` computes: read, assemble, reduced basis,
///                          Campbell at 50 speeds and its 1x critical speeds refined on the full
///                          model (issue 10: 100 times faster than ROSS 2.3's campbell + critical
///                          speeds on the same model; ROSS is not installed here, so its time is
///                          not measured in this run)
/// Each reports the reduced basis size and the largest relative error of the first 6 natural
/// frequencies against the full (dense first-order) model at the same speed(s). (Modes 7-8 of
/// this model are bearing-damping modes with zeta ~ 0.97 that the basis does not resolve.)
#include "BenchRegistry.h"

#include "model/ModelFile.h"
#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rotortwin::bench
{

namespace
{
constexpr std::size_t kCompared = 6;

model::Rotor benchRotor()
{
  return model::readModelFile(sourcePath("models/rk4-two-disk.rotor.json"));
}

sim::AssemblyOptions twoCm()
{
  sim::AssemblyOptions o;
  o.maxElementLengthM = 0.02;
  return o;
}

/// Compares the oscillatory modes in order (overdamped ones, which the reduced basis need not
/// reproduce one for one, are left out).
double maxRelativeError(std::vector<sim::ComplexMode> reduced, std::vector<sim::ComplexMode> full)
{
  std::erase_if(reduced, [](const sim::ComplexMode& m) { return m.overdamped; });
  std::erase_if(full, [](const sim::ComplexMode& m) { return m.overdamped; });
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min({ reduced.size(), full.size(), kCompared }); ++i)
    worst = std::max(worst,
                     std::abs(reduced[i].naturalFrequencyHz - full[i].naturalFrequencyHz) /
                       full[i].naturalFrequencyHz);
  return worst;
}

const BenchRegistrar kModalCold{
  { "modal_one_speed_cold",
    []
    {
      const auto rotor = benchRotor();
      std::vector<sim::ComplexMode> modes;
      std::size_t dofs = 0, basis = 0;
      const double ms = bestOfMs(5,
                                 [&]
                                 {
                                   const sim::RotorAssembler asmb(rotor, twoCm());
                                   const sim::ModalAnalysis a(asmb);
                                   modes = a.modesAt(3000.0, kCompared);
                                   dofs = asmb.layout().size();
                                   basis = static_cast<std::size_t>(a.basis()->size());
                                 });
      const sim::RotorAssembler asmb(rotor, twoCm());
      const sim::ModalAnalysis full(asmb, sim::ModalSolver::Full);
      std::vector<sim::ComplexMode> reference;
      const double fullMs = bestOfMs(1, [&] { reference = full.modesAt(3000.0, kCompared); });
      return nlohmann::json{ { "milliseconds", ms },
                             { "goal_ms", 5 },
                             { "speed_rpm", 3000 },
                             { "dofs", dofs },
                             { "reduced_basis_size", basis },
                             { "full_model_milliseconds", fullMs },
                             { "modes_compared", kCompared },
                             { "max_relative_frequency_error", maxRelativeError(modes, reference) },
                             { "first_frequency_hz",
                               modes.empty() ? 0.0 : modes[0].naturalFrequencyHz } };
    } }
};

const BenchRegistrar kCampbell{
  { "campbell_200_speeds",
    []
    {
      const auto rotor = benchRotor();
      const sim::RotorAssembler asmb(rotor, twoCm());
      std::vector<double> speeds;
      for (int i = 0; i < 200; ++i)
        speeds.push_back(10000.0 * i / 199);
      sim::CampbellDiagram d;
      const double ms = bestOfMs(3,
                                 [&]
                                 {
                                   const sim::ModalAnalysis a(asmb);
                                   d = sim::computeCampbell(a, speeds, { 8, 4 });
                                 });
      // Accuracy against the full model at 5 of the speeds.
      const sim::ModalAnalysis full(asmb, sim::ModalSolver::Full);
      const sim::ModalAnalysis reduced(asmb);
      double worst = 0.0;
      for (const double s : { 0.01, 2500.0, 5000.0, 7500.0, 10000.0 })
        worst = std::max(worst,
                         maxRelativeError(reduced.modesAt(s, kCompared, false),
                                          full.modesAt(s, kCompared, false)));
      return nlohmann::json{
        { "milliseconds", ms },           { "goal_ms", 100 },
        { "speeds", speeds.size() },      { "tracked_modes", d.tracks.size() },
        { "dofs", asmb.layout().size() }, { "reduced_basis_size", reduced.basis()->size() },
        { "modes_compared", kCompared },  { "max_relative_frequency_error", worst }
      };
    } }
};

const BenchRegistrar kCampbellCli{
  { "campbell_cli_rk4_thesis",
    []
    {
      std::vector<double> speeds;
      for (int i = 0; i < 50; ++i)
        speeds.push_back(10000.0 * i / 49);
      sim::CriticalSpeedOptions o;
      o.minRpm = speeds.front();
      o.maxRpm = speeds.back();
      o.gridSpeeds = speeds.size();
      o.modeCount = 6;
      std::vector<sim::CriticalSpeed> critical;
      double campbellMs = 0.0;
      const double ms = bestOfMs(
        5,
        [&]
        {
          const auto rotor = model::readModelFile(sourcePath("models/rk4-thesis.rotor.json"));
          const sim::RotorAssembler asmb(rotor);
          const sim::ModalAnalysis a(asmb);
          const auto t0 = std::chrono::steady_clock::now();
          const auto d = sim::computeCampbell(a, speeds, { 6, 4 });
          campbellMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
              .count();
          critical = sim::findCriticalSpeeds(a, d, o);
        });
      // The critical speeds alone (the part that was ~100 ms with dense LU on the full model).
      const auto rotor = model::readModelFile(sourcePath("models/rk4-thesis.rotor.json"));
      const sim::RotorAssembler asmb(rotor);
      const sim::ModalAnalysis a(asmb);
      const auto d = sim::computeCampbell(a, speeds, { 6, 4 });
      const double criticalMs = bestOfMs(5, [&] { critical = sim::findCriticalSpeeds(a, d, o); });
      nlohmann::json rpm = nlohmann::json::array();
      for (const auto& c : critical)
        rpm.push_back(c.speedRpm);
      return nlohmann::json{ { "milliseconds", ms },
                             { "campbell_milliseconds", campbellMs },
                             { "critical_speeds_milliseconds", criticalMs },
                             { "speeds", speeds.size() },
                             { "dofs", asmb.layout().size() },
                             { "critical_speeds_rpm", rpm },
                             { "goal", "100 x faster than ROSS 2.3 (not measured here)" } };
    } }
};

} // namespace
} // namespace rotortwin::bench
