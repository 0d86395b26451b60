#include "twin/AttachedMeasurements.h"

#include "core/Conventions.h"
#include "twin/ProbeStations.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rotortwin::twin
{

namespace
{
namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& modelFile, std::size_t index, const std::string& what)
{
  throw std::runtime_error((modelFile.empty() ? std::string("the model") : modelFile) +
                           ": measurements/" + std::to_string(index) + ": " + what);
}

std::optional<io::VectorColumnMapping> mappingFor(const model::MeasurementReference& ref,
                                                  const std::string& modelFile,
                                                  std::size_t index)
{
  if (ref.mapping.empty())
    return std::nullopt;
  for (const auto& n : io::shippedVectorMappingNames())
    if (n == ref.mapping)
      return io::shippedVectorMapping(n);
  const std::string path = resolveBesideModel(modelFile, ref.mapping);
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    std::string known;
    for (const auto& n : io::shippedVectorMappingNames())
      known += (known.empty() ? "" : ", ") + n;
    fail(modelFile,
         index,
         "mapping: '" + ref.mapping + "' is neither a shipped mapping (" + known +
           ") nor a mapping file (" + path + " cannot be read)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return io::parseVectorMapping(text.str(), path);
}
} // namespace

std::string resolveBesideModel(const std::string& modelFilePath, const std::string& reference)
{
  const fs::path ref(reference);
  if (ref.is_absolute())
    return ref.lexically_normal().string();
  const fs::path folder =
    modelFilePath.empty() ? fs::path() : fs::path(modelFilePath).parent_path();
  return (folder / ref).lexically_normal().string();
}

AttachedTable readAttachedMeasurement(const model::MeasurementReference& reference,
                                      std::size_t index,
                                      const std::string& modelFilePath)
{
  AttachedTable out;
  out.reference = reference;
  out.path = resolveBesideModel(modelFilePath, out.reference.vectorsPath);
  std::error_code ec;
  if (!fs::exists(out.path, ec))
    fail(modelFilePath,
         index,
         "vectors: the vector table " + out.path + " does not exist (the model names '" +
           out.reference.vectorsPath + "', relative to the model file's folder)");
  const auto mapping = mappingFor(out.reference, modelFilePath, index);
  out.table = io::readVectorTable(out.path, mapping);
  if (!out.reference.runPrefix.empty())
  {
    std::vector<io::MeasuredVector> kept;
    for (const auto& v : out.table.vectors)
      if (v.row < out.table.rowRuns.size() &&
          out.table.rowRuns[v.row].rfind(out.reference.runPrefix, 0) == 0)
        kept.push_back(v);
    if (kept.empty())
      fail(modelFilePath,
           index,
           "run_prefix: no row of " + out.path + " belongs to a run starting with '" +
             out.reference.runPrefix + "'");
    out.table.vectors = std::move(kept);
  }
  return out;
}

std::vector<RunUpCurve> runUpCurves(const io::VectorTable& table, double binRpm, double minSpanRpm)
{
  std::vector<RunUpCurve> out;
  for (const auto& probe : table.probes())
  {
    std::vector<io::MeasuredVector> v = table.select(probe, 1);
    if (v.empty())
      continue;
    std::stable_sort(
      v.begin(), v.end(), [](const auto& a, const auto& b) { return a.speedRpm < b.speedRpm; });
    if (v.back().speedRpm - v.front().speedRpm <= minSpanRpm)
      continue;
    RunUpCurve c;
    c.probe = probe;
    c.vectorsRead = v.size();
    for (std::size_t i = 0; i < v.size();)
    {
      // One bin: [floor(s / bin) bin, + bin).
      const double bin = std::floor(v[i].speedRpm / binRpm);
      std::size_t j = i;
      double speed = 0.0;
      std::complex<double> sum = 0.0;
      while (j < v.size() && std::floor(v[j].speedRpm / binRpm) == bin)
      {
        speed += v[j].speedRpm;
        sum += v[j].phasorM;
        ++j;
      }
      const double n = static_cast<double>(j - i);
      c.speedRpm.push_back(speed / n);
      c.phasorM.push_back(sum / n);
      i = j;
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<DwellOrbit> dwellOrbits(const io::VectorTable& table,
                                    const model::Rotor& rotor,
                                    std::size_t maxSpeeds)
{
  std::vector<DwellOrbit> out;
  for (const ProbeStation& st : probeStations(rotor))
  {
    // The 1X of both probes per row.
    struct Pair
    {
      double speedRpm = 0.0;
      std::complex<double> first, second;
    };
    std::map<std::size_t, std::pair<const io::MeasuredVector*, const io::MeasuredVector*>> byRow;
    for (const auto& v : table.vectors)
      if (v.order == 1)
      {
        if (v.probe == st.first)
          byRow[v.row].first = &v;
        else if (v.probe == st.second)
          byRow[v.row].second = &v;
      }
    std::vector<Pair> pairs;
    for (const auto& [row, p] : byRow)
      if (p.first && p.second)
        pairs.push_back(
          { 0.5 * (p.first->speedRpm + p.second->speedRpm), p.first->phasorM, p.second->phasorM });
    if (pairs.empty())
      continue;
    std::stable_sort(pairs.begin(),
                     pairs.end(),
                     [](const Pair& a, const Pair& b) { return a.speedRpm < b.speedRpm; });
    std::vector<DwellOrbit> station;
    for (std::size_t i = 0; i < pairs.size();)
    {
      std::size_t j = i + 1;
      while (j < pairs.size() && pairs[j].speedRpm - pairs[j - 1].speedRpm <=
                                   0.01 * std::max(pairs[j - 1].speedRpm, 1.0))
        ++j;
      DwellOrbit o;
      o.first = st.first;
      o.second = st.second;
      o.positionM = st.positionM;
      o.acquisitions = j - i;
      for (std::size_t k = i; k < j; ++k)
      {
        o.speedRpm += pairs[k].speedRpm;
        o.firstM += pairs[k].first;
        o.secondM += pairs[k].second;
      }
      const double n = static_cast<double>(o.acquisitions);
      o.speedRpm /= n;
      o.firstM /= n;
      o.secondM /= n;
      // p_k = x cos a_k + y sin a_k for both probes (signal/ProbePair.h), solved for x, y; the
      // relation is real and linear, so it holds for the phasors as for the signals.
      const double a1 = radFromDeg(st.angles.firstAngleDeg);
      const double a2 = radFromDeg(st.angles.secondAngleDeg);
      const double det = std::cos(a1) * std::sin(a2) - std::sin(a1) * std::cos(a2);
      o.xM = (std::sin(a2) * o.firstM - std::sin(a1) * o.secondM) / det;
      o.yM = (-std::cos(a2) * o.firstM + std::cos(a1) * o.secondM) / det;
      station.push_back(o);
      i = j;
    }
    if (station.size() > maxSpeeds)
      continue;
    out.insert(out.end(), station.begin(), station.end());
  }
  return out;
}

std::complex<double> runoutPhasorM(const model::ProbeRunout& runout)
{
  return phasorFromLag(runout.amplitudeM, runout.phaseLagDeg);
}

} // namespace rotortwin::twin
