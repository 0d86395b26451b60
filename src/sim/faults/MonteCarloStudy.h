#pragma once
/// Monte Carlo over model-parameter distributions with response envelopes.
///
/// Each parameter (a ParameterPath) is multiplied by a random factor drawn from its
/// distribution: normal(mean, std), uniform(min, max) or lognormal(mu, sigma) (factor =
/// exp(N(mu, sigma))). Sample i draws its factors from a std::mt19937_64 seeded by
/// std::seed_seq{seed, i}, so every sample depends on its index only and shards (Shard.h)
/// merge bit-identically. A sample's response is the 1x probe amplitude (zero-to-peak, m) of
/// the model's unbalances at each speed; the envelope gives percentiles per speed and probe
/// (linear interpolation between order statistics). Samples whose factors are not positive
/// (a normal tail) are rejected with an error, not clipped silently.

#include "model/Rotor.h"
#include "sim/faults/Shard.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rotortwin::sim
{
class IncrementalAssembly;
}

namespace rotortwin::sim::faults
{

struct ParameterDistribution
{
  std::string path;
  std::string kind = "normal"; ///< "normal", "uniform", "lognormal"
  double a = 1.0;              ///< mean / min / mu
  double b = 0.0;              ///< std / max / sigma
};

struct MonteCarloSpec
{
  std::vector<ParameterDistribution> parameters;
  std::vector<double> speedsRpm;
  std::vector<double> percentiles{ 5.0, 50.0, 95.0 };
  std::size_t samples = 100;
  std::uint64_t seed = 1;
};

/// Parse a spec file's JSON text:
/// {"speeds_rpm": [...], "percentiles": [5, 50, 95], "parameters": [
///    {"path": "bearings/*/kxx_n_per_m", "distribution": "normal", "mean": 1, "std": 0.1},
///    {"path": "...", "distribution": "uniform", "min": 0.9, "max": 1.1},
///    {"path": "...", "distribution": "lognormal", "mu": 0, "sigma": 0.1}]}
/// Throws std::invalid_argument naming the file and the field.
MonteCarloSpec parseMonteCarloSpec(const std::string& jsonText, const std::string& fileName);

struct MonteCarloSample
{
  std::size_t index = 0;
  std::vector<double> factors;
  std::vector<std::vector<double>> amplitudeM; ///< [speed][probe]
};

struct MonteCarloResult
{
  MonteCarloSpec spec;
  std::vector<std::string> probes;
  std::vector<MonteCarloSample> samples;
  /// envelope[percentile][speed][probe]
  std::vector<std::vector<std::vector<double>>> envelope;
};

class MonteCarloStudy
{
public:
  MonteCarloStudy(model::Rotor rotor, MonteCarloSpec spec);
  MonteCarloSample runSample(std::size_t index) const;
  std::vector<MonteCarloSample> run(const Shard& shard = {}) const;
  const std::vector<std::string>& probeNames() const { return m_probes; }
  const MonteCarloSpec& spec() const { return m_spec; }

  /// The same sample by the reference path (re-mesh, dense LU), for tests.
  MonteCarloSample runSamplePlain(std::size_t index) const;
  /// True when the samples take the fast path: every parameter leaves the mesh and the shaft
  /// alone (bearing coefficients, disk mass/inertia, unbalance magnitude/phase), so the shaft
  /// is assembled once and each sample only restamps those (sim/IncrementalAssembly.h)
  /// and solves sparsely (SparseHarmonicSolver.h). Otherwise each sample re-assembles.
  bool fastPath() const { return m_incremental != nullptr; }

private:
  model::Rotor m_rotor;
  MonteCarloSpec m_spec;
  std::vector<std::string> m_probes;
  std::shared_ptr<const sim::IncrementalAssembly> m_incremental;

  model::Rotor sampledRotor(std::size_t index, MonteCarloSample& sample) const;
};

MonteCarloResult finishMonteCarlo(const MonteCarloSpec& spec,
                                  std::vector<std::string> probes,
                                  std::vector<MonteCarloSample> samples);
std::string monteCarloShardJson(const MonteCarloSpec& spec,
                                const std::vector<std::string>& probes,
                                const std::vector<MonteCarloSample>& samples,
                                const Shard& shard);
std::string monteCarloResultJson(const MonteCarloResult& result);
MonteCarloResult mergeMonteCarloShards(const std::vector<std::string>& texts,
                                       const std::vector<std::string>& fileNames);

} // namespace rotortwin::sim::faults
