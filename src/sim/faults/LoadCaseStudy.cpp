// The JSON library's type and range errors carry the JSON pointer of the value at fault, which
// model::plainJsonError puts into words. The library keeps this variant in its own ABI-tagged
// namespace, so this file links beside files built without it.
#define JSON_DIAGNOSTICS 1

#include "sim/faults/LoadCaseStudy.h"
#include "core/Conventions.h"
#include "model/JsonErrorText.h"

#include "sim/BearingElement.h"
#include "sim/HarmonicLoad.h"
#include "sim/ParameterPath.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

namespace rotortwin::sim::faults
{

using nlohmann::json;

std::vector<LoadCase> thesisLoadCases(const model::Rotor& rotor)
{
  if (rotor.bearings.size() != 2)
    throw std::invalid_argument("the thesis load cases LC1..LC5 need a model with two bearings (" +
                                std::to_string(rotor.bearings.size()) + " in '" + rotor.name +
                                "')");
  return {
    { "LC1",
      "both bearings, kxx and kyy (k1 = k2)",
      { "bearings/*/kxx_n_per_m+bearings/*/kyy_n_per_m" } },
    { "LC2", "bearing 1 (index 0) kxx", { "bearings/0/kxx_n_per_m" } },
    { "LC3", "bearing 2 (index 1) kxx", { "bearings/1/kxx_n_per_m" } },
    { "LC4", "bearing 1 (index 0) kyy", { "bearings/0/kyy_n_per_m" } },
    { "LC5", "bearing 2 (index 1) kyy", { "bearings/1/kyy_n_per_m" } },
  };
}

LoadCase thesisLoadCase(const model::Rotor& rotor, const std::string& name)
{
  for (const LoadCase& c : thesisLoadCases(rotor))
    if (c.name == name)
      return c;
  throw std::invalid_argument("unknown load case '" + name + "' (LC1..LC5)");
}

std::vector<double> thesisIncrements()
{
  return { 1.05, 1.10, 1.15, 1.20, 1.25, 1.30 };
}

MeasuredAmplitudes digestMeasured20Hz()
{
  return { 1200.0,
           { "X1", "Y1", "X2", "Y2", "X3", "Y3" },
           { 0.029e-3, 0.028e-3, 0.052e-3, 0.049e-3, 0.0123e-3, 0.0149e-3 } };
}

namespace
{
void phasorsToItem(const Eigen::VectorXcd& r, SweepItem& item)
{
  for (Eigen::Index p = 0; p < r.size(); ++p)
  {
    item.amplitudeM.push_back(std::abs(r(p)));
    item.phaseDeg.push_back(phaseLagDeg(r(p)));
  }
}
} // namespace

LoadCaseStudy::LoadCaseStudy(model::Rotor rotor, SweepConfig config)
  : m_rotor(std::move(rotor))
  , m_config(std::move(config))
{
  if (!(m_config.speedRpm > 0.0) || !std::isfinite(m_config.speedRpm))
    throw std::invalid_argument("sweep: speed_rpm must be positive and finite");
  if (m_config.increments.empty())
    throw std::invalid_argument("sweep: no increments");
  for (double f : m_config.increments)
    if (!(f > 0.0) || !std::isfinite(f))
      throw std::invalid_argument("sweep: increment " + std::to_string(f) +
                                  " must be positive and finite");
  for (const LoadCase& c : m_config.cases)
  {
    bool fast = true;
    for (const std::string& p : c.paths)
    {
      sim::ParameterPath(p, m_rotor); // validates
      fast = fast && everyAddressAffectsOnly(
                       { p }, { AddressEffect::BearingCoefficients, AddressEffect::UnbalanceLoad });
    }
    m_caseFast.push_back(fast);
  }
  for (const auto& p : m_rotor.probes)
    m_probes.push_back(p.name);
  auto assembler = std::make_shared<const RotorAssembler>(m_rotor);
  m_probeRows = allProbeRows(*assembler).cast<std::complex<double>>();
  m_zNoBearings = SparseSystem::fromDense(assembler->speedIndependent())
                    .dynamicStiffness(radPerSFromRpm(m_config.speedRpm), 1);
  m_assembler = std::move(assembler);
}

std::size_t LoadCaseStudy::itemCount() const
{
  return 1 + m_config.cases.size() * m_config.increments.size();
}

model::Rotor LoadCaseStudy::scaledRotor(std::size_t index, SweepItem& item) const
{
  if (index >= itemCount())
    throw std::out_of_range("sweep item " + std::to_string(index) + " out of range");
  item.index = index;
  model::Rotor rotor = m_rotor;
  if (index > 0)
  {
    const std::size_t c = (index - 1) / m_config.increments.size();
    const std::size_t j = (index - 1) % m_config.increments.size();
    item.caseIndex = static_cast<std::ptrdiff_t>(c);
    item.factor = m_config.increments[j];
    for (const std::string& p : m_config.cases[c].paths)
      sim::ParameterPath(p, rotor).scale(rotor, item.factor);
  }
  return rotor;
}

SweepItem LoadCaseStudy::runItemPlain(std::size_t index) const
{
  SweepItem item;
  const model::Rotor rotor = scaledRotor(index, item);
  RotorAssembler assembler(rotor);
  phasorsToItem(unbalanceProbePhasors(assembler, m_config.speedRpm), item);
  return item;
}

SweepItem LoadCaseStudy::runItem(std::size_t index) const
{
  SweepItem item;
  const model::Rotor rotor = scaledRotor(index, item);
  if (item.caseIndex >= 0 && !m_caseFast[static_cast<std::size_t>(item.caseIndex)])
  {
    // Geometry, material or disk parameters: a new mesh and assembly, sparse solve.
    RotorAssembler assembler(rotor);
    const auto n = static_cast<Eigen::Index>(assembler.layout().size());
    const auto forcing = assembleForcing(
      unbalanceLoads(rotor), n, [&](double z, Dof d) { return assembler.dofAt(z, d); });
    const double omega = radPerSFromRpm(m_config.speedRpm);
    Eigen::VectorXcd r = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(rotor.probes.size()));
    for (const HarmonicForcing& f : forcing)
      if (f.order == 1)
      {
        const SparseHarmonicFactorization lu(
          SparseSystem::fromDense(assembler.at(m_config.speedRpm)), omega, 1);
        r = allProbeRows(assembler).cast<std::complex<double>>() * lu.solve(f.at(omega));
      }
    phasorsToItem(r, item);
    return item;
  }
  // Shaft and disks as assembled once; this item's bearings stamped onto Z at the study speed:
  // Z += K_b + i Omega C_b on each bearing node's (x, y, thetaX, thetaY).
  const double omega = radPerSFromRpm(m_config.speedRpm);
  const auto n = static_cast<Eigen::Index>(m_assembler->layout().size());
  const auto forcing = assembleForcing(
    unbalanceLoads(rotor), n, [&](double z, Dof d) { return m_assembler->dofAt(z, d); });
  Eigen::VectorXcd r = Eigen::VectorXcd::Zero(m_probeRows.rows());
  for (const HarmonicForcing& f : forcing)
  {
    if (f.order != 1)
      continue;
    const std::vector<BearingStamp> stamps = m_assembler->bearingStamps(m_config.speedRpm);
    std::vector<Eigen::Triplet<std::complex<double>>> t;
    for (std::size_t b = 0; b < stamps.size(); ++b)
    {
      const BearingElement element{ rotor.bearings[b].at(m_config.speedRpm) };
      const Eigen::Matrix4d kb = element.stiffness(), cb = element.damping();
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (kb(i, j) != 0.0 || cb(i, j) != 0.0)
            t.emplace_back(static_cast<int>(stamps[b].dofs[static_cast<std::size_t>(i)]),
                           static_cast<int>(stamps[b].dofs[static_cast<std::size_t>(j)]),
                           std::complex<double>(kb(i, j), omega * cb(i, j)));
    }
    SparseMatrixC bearings(n, n);
    bearings.setFromTriplets(t.begin(), t.end());
    const SparseHarmonicFactorization lu(SparseMatrixC(m_zNoBearings + bearings));
    r = m_probeRows * lu.solve(f.at(omega));
  }
  phasorsToItem(r, item);
  return item;
}

std::vector<SweepItem> LoadCaseStudy::run(const Shard& shard) const
{
  std::vector<SweepItem> items;
  for (std::size_t i = 0; i < itemCount(); ++i)
    if (shard.owns(i))
      items.push_back(runItem(i));
  return items;
}

SweepResult finishSweep(const SweepConfig& config,
                        std::vector<std::string> probes,
                        std::vector<SweepItem> items,
                        const std::optional<MeasuredAmplitudes>& measured)
{
  const std::size_t total = 1 + config.cases.size() * config.increments.size();
  std::sort(items.begin(),
            items.end(),
            [](const SweepItem& a, const SweepItem& b) { return a.index < b.index; });
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].index != i)
      throw std::invalid_argument("sweep item " + std::to_string(i) +
                                  (items[i].index < i ? " is duplicated" : " is missing"));
  if (items.size() != total)
    throw std::invalid_argument("sweep has " + std::to_string(items.size()) + " of " +
                                std::to_string(total) + " items (a shard is missing)");
  SweepResult result;
  result.config = config;
  result.probes = std::move(probes);
  result.items = std::move(items);
  result.measured = measured;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const SweepItem& item : result.items)
  {
    std::vector<double> err(result.probes.size(), nan);
    if (measured)
      for (std::size_t p = 0; p < result.probes.size(); ++p)
        for (std::size_t m = 0; m < measured->probes.size(); ++m)
          if (measured->probes[m] == result.probes[p] && measured->amplitudeM[m] > 0.0)
            err[p] =
              (item.amplitudeM[p] - measured->amplitudeM[m]) / measured->amplitudeM[m] * 100.0;
    result.errorPercent.push_back(err);
  }
  const SweepItem& base = result.items.front();
  const std::size_t nInc = config.increments.size();
  // Lowest and highest increment of each case (by factor value).
  const auto lo =
    static_cast<std::size_t>(std::min_element(config.increments.begin(), config.increments.end()) -
                             config.increments.begin());
  const auto hi =
    static_cast<std::size_t>(std::max_element(config.increments.begin(), config.increments.end()) -
                             config.increments.begin());
  for (std::size_t c = 0; c < config.cases.size(); ++c)
  {
    TornadoRow row;
    row.caseName = config.cases[c].name;
    const SweepItem& a = result.items[1 + c * nInc + lo];
    const SweepItem& b = result.items[1 + c * nInc + hi];
    for (std::size_t p = 0; p < result.probes.size(); ++p)
    {
      const double b0 = std::max(base.amplitudeM[p], 1e-300);
      row.lowChangePercent.push_back((a.amplitudeM[p] - base.amplitudeM[p]) / b0 * 100.0);
      row.highChangePercent.push_back((b.amplitudeM[p] - base.amplitudeM[p]) / b0 * 100.0);
      row.swingPercent = std::max(row.swingPercent, std::abs(row.highChangePercent.back()));
    }
    result.tornado.push_back(row);
  }
  std::stable_sort(result.tornado.begin(),
                   result.tornado.end(),
                   [](const TornadoRow& a, const TornadoRow& b)
                   { return a.swingPercent > b.swingPercent; });
  return result;
}

namespace
{
json numberOrNull(double v)
{
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json configJson(const SweepConfig& config)
{
  json cases = json::array();
  for (const LoadCase& c : config.cases)
    cases.push_back({ { "name", c.name }, { "description", c.description }, { "paths", c.paths } });
  return { { "speed_rpm", config.speedRpm },
           { "cases", cases },
           { "increments", config.increments } };
}

SweepConfig configFromJson(const json& j)
{
  SweepConfig c;
  c.speedRpm = j.at("speed_rpm").get<double>();
  c.increments = j.at("increments").get<std::vector<double>>();
  for (const json& lc : j.at("cases"))
    c.cases.push_back({ lc.at("name").get<std::string>(),
                        lc.value("description", ""),
                        lc.at("paths").get<std::vector<std::string>>() });
  return c;
}

json measuredJson(const std::optional<MeasuredAmplitudes>& m)
{
  if (!m)
    return nullptr;
  return { { "speed_rpm", m->speedRpm },
           { "probes", m->probes },
           { "amplitude_m", m->amplitudeM },
           { "amplitude_kind", "zero_to_peak" } };
}

std::optional<MeasuredAmplitudes> measuredFromJson(const json& j)
{
  if (j.is_null())
    return std::nullopt;
  return MeasuredAmplitudes{ j.at("speed_rpm").get<double>(),
                             j.at("probes").get<std::vector<std::string>>(),
                             j.at("amplitude_m").get<std::vector<double>>() };
}

json itemJson(const SweepItem& item)
{
  return { { "index", item.index },
           { "case", item.caseIndex },
           { "factor", item.factor },
           { "amplitude_m", item.amplitudeM },
           { "phase_deg", item.phaseDeg } };
}

SweepItem itemFromJson(const json& j)
{
  SweepItem item;
  item.index = j.at("index").get<std::size_t>();
  item.caseIndex = j.at("case").get<std::ptrdiff_t>();
  item.factor = j.at("factor").get<double>();
  item.amplitudeM = j.at("amplitude_m").get<std::vector<double>>();
  item.phaseDeg = j.at("phase_deg").get<std::vector<double>>();
  return item;
}
} // namespace

std::string sweepShardJson(const SweepConfig& config,
                           const std::vector<std::string>& probes,
                           const std::vector<SweepItem>& items,
                           const Shard& shard,
                           const std::optional<MeasuredAmplitudes>& measured)
{
  json doc{ { "format", "rotortwin-study" },
            { "kind", "sweep-shard" },
            { "shard", { { "index", shard.index }, { "count", shard.count } } },
            { "config", configJson(config) },
            { "probes", probes },
            { "measured", measuredJson(measured) } };
  json arr = json::array();
  for (const SweepItem& item : items)
    arr.push_back(itemJson(item));
  doc["items"] = arr;
  return doc.dump(1, ' ', false, json::error_handler_t::replace);
}

std::string sweepResultJson(const SweepResult& r)
{
  json doc{ { "format", "rotortwin-study" },          { "kind", "sweep" },
            { "config", configJson(r.config) },       { "probes", r.probes },
            { "measured", measuredJson(r.measured) }, { "amplitude_kind", "zero_to_peak" } };
  json items = json::array();
  for (std::size_t i = 0; i < r.items.size(); ++i)
  {
    json it = itemJson(r.items[i]);
    it["case_name"] = r.items[i].caseIndex < 0
                        ? std::string("baseline")
                        : r.config.cases[static_cast<std::size_t>(r.items[i].caseIndex)].name;
    json err = json::array();
    for (double e : r.errorPercent[i])
      err.push_back(numberOrNull(e));
    it["error_percent"] = err;
    items.push_back(it);
  }
  doc["items"] = items;
  json tornado = json::array();
  for (const TornadoRow& t : r.tornado)
    tornado.push_back({ { "case", t.caseName },
                        { "low_change_percent", t.lowChangePercent },
                        { "high_change_percent", t.highChangePercent },
                        { "swing_percent", t.swingPercent } });
  doc["tornado"] = tornado;
  return doc.dump(1, ' ', false, json::error_handler_t::replace);
}

std::string sweepResultCsv(const SweepResult& r)
{
  std::string out = "case,factor";
  for (const auto& p : r.probes)
    out += "," + p + "_amplitude_mm";
  for (const auto& p : r.probes)
    out += "," + p + "_error_percent";
  out += "\n";
  char buf[64];
  for (std::size_t i = 0; i < r.items.size(); ++i)
  {
    const SweepItem& it = r.items[i];
    out += it.caseIndex < 0 ? std::string("baseline")
                            : r.config.cases[static_cast<std::size_t>(it.caseIndex)].name;
    std::snprintf(buf, sizeof buf, ",%.4f", it.factor);
    out += buf;
    for (double a : it.amplitudeM)
    {
      std::snprintf(buf, sizeof buf, ",%.6g", a * 1e3);
      out += buf;
    }
    for (double e : r.errorPercent[i])
    {
      if (std::isfinite(e))
        std::snprintf(buf, sizeof buf, ",%.3f", e);
      else
        std::snprintf(buf, sizeof buf, ",");
      out += buf;
    }
    out += "\n";
  }
  return out;
}

SweepResult mergeSweepShards(const std::vector<std::string>& texts,
                             const std::vector<std::string>& fileNames)
{
  if (texts.empty())
    throw std::invalid_argument("merge: no shard files");
  std::optional<json> config, probes, measured;
  std::vector<SweepItem> items;
  for (std::size_t f = 0; f < texts.size(); ++f)
  {
    const std::string& name = f < fileNames.size() ? fileNames[f] : "shard " + std::to_string(f);
    json doc;
    try
    {
      doc = json::parse(texts[f]);
      if (doc.value("kind", "") != "sweep-shard")
        throw std::invalid_argument("not a sweep shard (kind '" + doc.value("kind", "") + "')");
      if (!config)
      {
        config = doc.at("config");
        probes = doc.at("probes");
        measured = doc.at("measured");
      }
      else if (doc.at("config") != *config || doc.at("probes") != *probes ||
               doc.at("measured") != *measured)
        throw std::invalid_argument("its config differs from the first shard's");
      for (const json& it : doc.at("items"))
        items.push_back(itemFromJson(it));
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
  return finishSweep(configFromJson(*config),
                     probes->get<std::vector<std::string>>(),
                     std::move(items),
                     measuredFromJson(*measured));
}

} // namespace rotortwin::sim::faults
