// The JSON library's type and range errors carry the JSON pointer of the value at fault, which
// model::plainJsonError puts into words. The library keeps this variant in its own ABI-tagged
// namespace, so this file links beside files built without it.
#define JSON_DIAGNOSTICS 1

#include "sim/faults/MonteCarloStudy.h"
#include "model/JsonErrorText.h"

#include "sim/IncrementalAssembly.h"
#include "sim/ParameterPath.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"
#include "sim/SparseHarmonicSolver.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace rotortwin::sim::faults
{

using nlohmann::json;

MonteCarloSpec parseMonteCarloSpec(const std::string& text, const std::string& fileName)
{
  MonteCarloSpec spec;
  try
  {
    const json j = json::parse(text);
    spec.speedsRpm = j.at("speeds_rpm").get<std::vector<double>>();
    if (j.contains("percentiles"))
      spec.percentiles = j.at("percentiles").get<std::vector<double>>();
    const json& params = j.at("parameters");
    for (std::size_t k = 0; k < params.size(); ++k)
    {
      const json& p = params[k];
      const std::string where = "/parameters/" + std::to_string(k);
      ParameterDistribution d;
      d.path = p.at("path").get<std::string>();
      d.kind = p.value("distribution", "normal");
      if (d.kind == "normal")
      {
        d.a = p.value("mean", 1.0);
        d.b = p.at("std").get<double>();
      }
      else if (d.kind == "uniform")
      {
        d.a = p.at("min").get<double>();
        d.b = p.at("max").get<double>();
        if (!(d.b > d.a))
          throw std::invalid_argument(where + ": max must exceed min");
      }
      else if (d.kind == "lognormal")
      {
        d.a = p.value("mu", 0.0);
        d.b = p.at("sigma").get<double>();
      }
      else
        throw std::invalid_argument(where + "/distribution: '" + d.kind +
                                    "' (normal, uniform, lognormal)");
      if (!std::isfinite(d.a) || !std::isfinite(d.b) || d.b < 0.0)
        throw std::invalid_argument(where + ": parameters must be finite, spread >= 0");
      spec.parameters.push_back(d);
    }
  }
  catch (const json::exception& e)
  {
    throw std::invalid_argument(fileName + ": " + model::plainJsonError(e.what(), text));
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(fileName + ": " + e.what());
  }
  if (spec.speedsRpm.empty())
    throw std::invalid_argument(fileName + ": /speeds_rpm is empty");
  for (double s : spec.speedsRpm)
    if (!(s > 0.0) || !std::isfinite(s))
      throw std::invalid_argument(fileName + ": /speeds_rpm: speeds must be positive");
  for (double p : spec.percentiles)
    if (!(p >= 0.0 && p <= 100.0))
      throw std::invalid_argument(fileName + ": /percentiles must lie in 0..100");
  return spec;
}

MonteCarloStudy::MonteCarloStudy(model::Rotor rotor, MonteCarloSpec spec)
  : m_rotor(std::move(rotor))
  , m_spec(std::move(spec))
{
  for (const auto& d : m_spec.parameters)
    sim::ParameterPath(d.path, m_rotor);
  if (m_spec.samples == 0)
    throw std::invalid_argument("montecarlo: samples must be >= 1");
  for (const auto& p : m_rotor.probes)
    m_probes.push_back(p.name);
  std::vector<std::string> paths;
  for (const auto& d : m_spec.parameters)
    paths.push_back(d.path);
  if (sim::IncrementalAssembly::covers(paths))
    m_incremental = std::make_shared<const sim::IncrementalAssembly>(m_rotor);
}

model::Rotor MonteCarloStudy::sampledRotor(std::size_t index, MonteCarloSample& s) const
{
  s.index = index;
  std::seed_seq seq{ static_cast<std::uint32_t>(m_spec.seed & 0xffffffffu),
                     static_cast<std::uint32_t>(m_spec.seed >> 32),
                     static_cast<std::uint32_t>(index & 0xffffffffu),
                     static_cast<std::uint32_t>(static_cast<std::uint64_t>(index) >> 32) };
  std::mt19937_64 rng(seq);
  model::Rotor rotor = m_rotor;
  for (const auto& d : m_spec.parameters)
  {
    double f = 1.0;
    if (d.kind == "normal")
      f = std::normal_distribution<double>(d.a, d.b)(rng);
    else if (d.kind == "uniform")
      f = std::uniform_real_distribution<double>(d.a, d.b)(rng);
    else
      f = std::exp(std::normal_distribution<double>(d.a, d.b)(rng));
    if (!(f > 0.0))
      throw std::invalid_argument("montecarlo sample " + std::to_string(index) + ": factor " +
                                  std::to_string(f) + " for '" + d.path +
                                  "' is not positive (narrow the distribution or use lognormal)");
    s.factors.push_back(f);
    sim::ParameterPath(d.path, rotor).scale(rotor, f);
  }
  return rotor;
}

MonteCarloSample MonteCarloStudy::runSample(std::size_t index) const
{
  MonteCarloSample s;
  const model::Rotor rotor = sampledRotor(index, s);
  std::unique_ptr<RotorAssembler> own;
  if (!m_incremental)
    own = std::make_unique<RotorAssembler>(rotor);
  for (double rpm : m_spec.speedsRpm)
  {
    const double omega = radPerSFromRpm(rpm);
    Eigen::VectorXcd r;
    if (m_incremental)
      r = m_incremental->probeRows() *
          SparseHarmonicFactorization(m_incremental->at(rotor, rpm), omega, 1)
            .solve(m_incremental->unbalanceLoad(rotor, omega));
    else
      r = allProbeRows(*own).cast<std::complex<double>>() *
          SparseHarmonicFactorization(SparseSystem::fromDense(own->at(rpm)), omega, 1)
            .solve(sim::IncrementalAssembly::unbalanceLoadOf(*own, rotor, omega));
    std::vector<double> amp;
    for (Eigen::Index p = 0; p < r.size(); ++p)
      amp.push_back(std::abs(r(p)));
    s.amplitudeM.push_back(amp);
  }
  return s;
}

MonteCarloSample MonteCarloStudy::runSamplePlain(std::size_t index) const
{
  MonteCarloSample s;
  const model::Rotor rotor = sampledRotor(index, s);
  RotorAssembler assembler(rotor);
  for (double rpm : m_spec.speedsRpm)
  {
    const Eigen::VectorXcd r = unbalanceProbePhasors(assembler, rpm);
    std::vector<double> amp;
    for (Eigen::Index p = 0; p < r.size(); ++p)
      amp.push_back(std::abs(r(p)));
    s.amplitudeM.push_back(amp);
  }
  return s;
}

std::vector<MonteCarloSample> MonteCarloStudy::run(const Shard& shard) const
{
  std::vector<MonteCarloSample> out;
  for (std::size_t i = 0; i < m_spec.samples; ++i)
    if (shard.owns(i))
      out.push_back(runSample(i));
  return out;
}

MonteCarloResult finishMonteCarlo(const MonteCarloSpec& spec,
                                  std::vector<std::string> probes,
                                  std::vector<MonteCarloSample> samples)
{
  std::sort(samples.begin(),
            samples.end(),
            [](const MonteCarloSample& a, const MonteCarloSample& b) { return a.index < b.index; });
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (samples[i].index != i)
      throw std::invalid_argument("montecarlo sample " + std::to_string(i) +
                                  (samples[i].index < i ? " is duplicated" : " is missing"));
  if (samples.size() != spec.samples)
    throw std::invalid_argument("montecarlo has " + std::to_string(samples.size()) + " of " +
                                std::to_string(spec.samples) + " samples (a shard is missing)");
  MonteCarloResult r;
  r.spec = spec;
  r.probes = std::move(probes);
  r.samples = std::move(samples);
  const std::size_t n = r.samples.size();
  std::vector<double> v(n);
  for (double pct : spec.percentiles)
  {
    std::vector<std::vector<double>> perSpeed;
    for (std::size_t s = 0; s < spec.speedsRpm.size(); ++s)
    {
      std::vector<double> perProbe;
      for (std::size_t p = 0; p < r.probes.size(); ++p)
      {
        for (std::size_t i = 0; i < n; ++i)
          v[i] = r.samples[i].amplitudeM[s][p];
        std::sort(v.begin(), v.end());
        const double pos = pct / 100.0 * static_cast<double>(n - 1);
        const auto lo = static_cast<std::size_t>(std::floor(pos));
        const std::size_t hi = std::min(lo + 1, n - 1);
        perProbe.push_back(v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]));
      }
      perSpeed.push_back(perProbe);
    }
    r.envelope.push_back(perSpeed);
  }
  return r;
}

namespace
{
json specJson(const MonteCarloSpec& spec)
{
  json params = json::array();
  for (const auto& d : spec.parameters)
    params.push_back(
      { { "path", d.path }, { "distribution", d.kind }, { "a", d.a }, { "b", d.b } });
  return { { "speeds_rpm", spec.speedsRpm },
           { "percentiles", spec.percentiles },
           { "samples", spec.samples },
           { "seed", spec.seed },
           { "parameters", params } };
}

MonteCarloSpec specFromJson(const json& j)
{
  MonteCarloSpec s;
  s.speedsRpm = j.at("speeds_rpm").get<std::vector<double>>();
  s.percentiles = j.at("percentiles").get<std::vector<double>>();
  s.samples = j.at("samples").get<std::size_t>();
  s.seed = j.at("seed").get<std::uint64_t>();
  for (const json& p : j.at("parameters"))
    s.parameters.push_back({ p.at("path").get<std::string>(),
                             p.at("distribution").get<std::string>(),
                             p.at("a").get<double>(),
                             p.at("b").get<double>() });
  return s;
}

json sampleJson(const MonteCarloSample& s)
{
  return { { "index", s.index }, { "factors", s.factors }, { "amplitude_m", s.amplitudeM } };
}
} // namespace

std::string monteCarloShardJson(const MonteCarloSpec& spec,
                                const std::vector<std::string>& probes,
                                const std::vector<MonteCarloSample>& samples,
                                const Shard& shard)
{
  json arr = json::array();
  for (const auto& s : samples)
    arr.push_back(sampleJson(s));
  json doc{ { "format", "rotortwin-study" },
            { "kind", "montecarlo-shard" },
            { "shard", { { "index", shard.index }, { "count", shard.count } } },
            { "spec", specJson(spec) },
            { "probes", probes },
            { "samples", arr } };
  return doc.dump(1, ' ', false, json::error_handler_t::replace);
}

std::string monteCarloResultJson(const MonteCarloResult& r)
{
  json arr = json::array();
  for (const auto& s : r.samples)
    arr.push_back(sampleJson(s));
  json env = json::array();
  for (std::size_t k = 0; k < r.envelope.size(); ++k)
    env.push_back({ { "percentile", r.spec.percentiles[k] }, { "amplitude_m", r.envelope[k] } });
  json doc{ { "format", "rotortwin-study" },
            { "kind", "montecarlo" },
            { "spec", specJson(r.spec) },
            { "probes", r.probes },
            { "amplitude_kind", "zero_to_peak" },
            { "envelope", env },
            { "samples", arr } };
  return doc.dump(1, ' ', false, json::error_handler_t::replace);
}

MonteCarloResult mergeMonteCarloShards(const std::vector<std::string>& texts,
                                       const std::vector<std::string>& fileNames)
{
  if (texts.empty())
    throw std::invalid_argument("merge: no shard files");
  std::optional<json> spec, probes;
  std::vector<MonteCarloSample> samples;
  for (std::size_t f = 0; f < texts.size(); ++f)
  {
    const std::string& name = f < fileNames.size() ? fileNames[f] : "shard " + std::to_string(f);
    try
    {
      const json doc = json::parse(texts[f]);
      if (doc.value("kind", "") != "montecarlo-shard")
        throw std::invalid_argument("not a montecarlo shard (kind '" + doc.value("kind", "") +
                                    "')");
      if (!spec)
      {
        spec = doc.at("spec");
        probes = doc.at("probes");
      }
      else if (doc.at("spec") != *spec || doc.at("probes") != *probes)
        throw std::invalid_argument("its spec differs from the first shard's");
      for (const json& s : doc.at("samples"))
        samples.push_back({ s.at("index").get<std::size_t>(),
                            s.at("factors").get<std::vector<double>>(),
                            s.at("amplitude_m").get<std::vector<std::vector<double>>>() });
    }
    catch (const json::exception& e)
    {
      throw std::invalid_argument(name + ": " + model::plainJsonError(e.what(), texts[f]));
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument(name + ": " + e.what());
    }
  }
  return finishMonteCarlo(
    specFromJson(*spec), probes->get<std::vector<std::string>>(), std::move(samples));
}

} // namespace rotortwin::sim::faults
