#include "sim/ParameterPath.h"

#include <algorithm>
#include <span>
#include <stdexcept>

namespace rotortwin::sim
{

namespace
{
/// The parts of `text` between `separator`s, empty ones kept ("a++b" has three).
std::vector<std::string> partsKeepingEmpty(std::string_view text, char separator)
{
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true)
  {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    parts.emplace_back(text.substr(start, end - start));
    if (end == text.size())
      return parts;
    start = end + 1;
  }
}
} // namespace

std::vector<std::string> tiedAddresses(std::string_view path)
{
  return partsKeepingEmpty(path, '+');
}

AddressEffect addressEffect(std::string_view a)
{
  if (a.starts_with("bearings/"))
    return AddressEffect::BearingCoefficients;
  if (a.starts_with("disks/") && !a.ends_with("/position_m"))
    return AddressEffect::DiskInertia;
  if (a.starts_with("unbalances/") && (a.ends_with("/magnitude_kg_m") || a.ends_with("/phase_deg")))
    return AddressEffect::UnbalanceLoad;
  return AddressEffect::Other;
}

bool everyAddressAffectsOnly(const std::vector<std::string>& paths,
                             std::initializer_list<AddressEffect> allowed)
{
  for (const std::string& path : paths)
    for (const std::string& a : tiedAddresses(path))
      if (std::find(allowed.begin(), allowed.end(), addressEffect(a)) == allowed.end())
        return false;
  return true;
}

namespace
{
/// One key of a record and the member it addresses (the model file's JSON key, SI unit).
template<class Record>
struct FieldKey
{
  std::string_view key;
  double Record::*member;
};

constexpr FieldKey<model::BearingCoefficients> kBearingKeys[] = {
  { "kxx_n_per_m", &model::BearingCoefficients::kxxNPerM },
  { "kyy_n_per_m", &model::BearingCoefficients::kyyNPerM },
  { "kxy_n_per_m", &model::BearingCoefficients::kxyNPerM },
  { "kyx_n_per_m", &model::BearingCoefficients::kyxNPerM },
  { "cxx_n_s_per_m", &model::BearingCoefficients::cxxNsPerM },
  { "cyy_n_s_per_m", &model::BearingCoefficients::cyyNsPerM },
  { "k_rot_x_n_m_per_rad", &model::BearingCoefficients::kRotXNmPerRad },
  { "k_rot_y_n_m_per_rad", &model::BearingCoefficients::kRotYNmPerRad },
  { "c_rot_x_n_m_s_per_rad", &model::BearingCoefficients::cRotXNmsPerRad },
  { "c_rot_y_n_m_s_per_rad", &model::BearingCoefficients::cRotYNmsPerRad },
};

constexpr FieldKey<model::Disk> kDiskKeys[] = {
  { "mass_kg", &model::Disk::massKg },
  { "polar_inertia_kg_m2", &model::Disk::polarInertiaKgM2 },
  { "diametral_inertia_kg_m2", &model::Disk::diametralInertiaKgM2 },
  { "position_m", &model::Disk::positionM },
};

constexpr FieldKey<model::Unbalance> kUnbalanceKeys[] = {
  { "magnitude_kg_m", &model::Unbalance::magnitudeKgM },
  { "phase_deg", &model::Unbalance::phaseDeg },
  { "position_m", &model::Unbalance::positionM },
};

constexpr FieldKey<model::Material> kMaterialKeys[] = {
  { "youngs_modulus_pa", &model::Material::youngsModulusPa },
  { "density_kg_per_m3", &model::Material::densityKgPerM3 },
  { "rayleigh_alpha_per_s", &model::Material::rayleighAlphaPerS },
  { "rayleigh_beta_s", &model::Material::rayleighBetaS },
  { "loss_factor", &model::Material::lossFactor },
};

/// The member of `record` that `key` addresses; nullptr for a key the table does not have.
template<class Record>
double* fieldOf(Record& record, std::span<const FieldKey<Record>> table, std::string_view key)
{
  for (const auto& f : table)
    if (f.key == key)
      return &(record.*f.member);
  return nullptr;
}

/// The collections a path may name, in the order the error lists them.
constexpr std::string_view kCollections[] = { "bearings", "disks", "unbalances", "materials" };

std::size_t collectionSize(const model::Rotor& r, std::string_view c)
{
  if (c == "bearings")
    return r.bearings.size();
  if (c == "disks")
    return r.disks.size();
  if (c == "unbalances")
    return r.unbalances.size();
  return r.materials.size();
}

} // namespace

ParameterPath::ParameterPath(std::string text, const model::Rotor& rotor)
  : m_text(std::move(text))
{
  if (m_text.empty())
    throw std::invalid_argument("empty parameter path");
  for (const std::string& one : tiedAddresses(m_text))
  {
    const auto parts = partsKeepingEmpty(one, '/');
    if (parts.size() != 3)
      throw std::invalid_argument("parameter path '" + one +
                                  "': expected COLLECTION/INDEX/KEY, e.g. bearings/0/kxx_n_per_m");
    if (std::find(std::begin(kCollections), std::end(kCollections), parts[0]) ==
        std::end(kCollections))
      throw std::invalid_argument("parameter path '" + one + "': unknown collection '" + parts[0] +
                                  "' (bearings, disks, unbalances, materials)");
    const std::size_t n = collectionSize(rotor, parts[0]);
    std::vector<std::size_t> indices;
    if (parts[1] == "*")
    {
      for (std::size_t i = 0; i < n; ++i)
        indices.push_back(i);
    }
    else
    {
      std::size_t pos = 0;
      unsigned long idx = 0;
      try
      {
        idx = std::stoul(parts[1], &pos);
      }
      catch (const std::exception&)
      {
        pos = 0;
      }
      if (pos != parts[1].size() || parts[1].empty())
        throw std::invalid_argument("parameter path '" + one + "': index '" + parts[1] +
                                    "' is not a number or *");
      indices.push_back(idx);
    }
    if (indices.empty())
      throw std::invalid_argument("parameter path '" + one + "': the model has no " + parts[0]);
    for (std::size_t idx : indices)
    {
      if (idx >= n)
        throw std::invalid_argument("parameter path '" + one + "': index " + std::to_string(idx) +
                                    " out of range (the model has " + std::to_string(n) + " " +
                                    parts[0] + ")");
      Address a{ parts[0], idx, parts[2] };
      model::Rotor copy = rotor;
      if (locate(copy, a, 0) == nullptr)
        throw std::invalid_argument("parameter path '" + one + "': unknown key '" + parts[2] +
                                    "' for " + parts[0]);
      m_addresses.push_back(a);
    }
  }
}

std::size_t ParameterPath::tableSize(const model::Rotor& rotor, const Address& a) const
{
  return a.collection == "bearings" ? rotor.bearings[a.index].coefficients.size() : 1;
}

double* ParameterPath::locate(model::Rotor& r, const Address& a, std::size_t entry) const
{
  if (a.collection == "bearings")
  {
    auto& table = r.bearings.at(a.index).coefficients;
    if (entry >= table.size())
      return nullptr;
    return fieldOf<model::BearingCoefficients>(table[entry], kBearingKeys, a.key);
  }
  if (a.collection == "disks")
    return fieldOf<model::Disk>(r.disks.at(a.index), kDiskKeys, a.key);
  if (a.collection == "unbalances")
    return fieldOf<model::Unbalance>(r.unbalances.at(a.index), kUnbalanceKeys, a.key);
  if (a.collection == "materials")
    return fieldOf<model::Material>(r.materials.at(a.index), kMaterialKeys, a.key);
  return nullptr;
}
double ParameterPath::value(const model::Rotor& rotor) const
{
  model::Rotor& r = const_cast<model::Rotor&>(rotor); // locate only reads here
  const double* v = locate(r, m_addresses.front(), 0);
  if (v == nullptr)
    throw std::invalid_argument("parameter path '" + m_text + "' does not fit this model");
  return *v;
}

void ParameterPath::scale(model::Rotor& rotor, double factor) const
{
  for (const Address& a : m_addresses)
  {
    // Young's modulus scaling keeps Poisson's ratio: G scales with E.
    if (a.collection == "materials" && a.key == "youngs_modulus_pa")
      rotor.materials.at(a.index).shearModulusPa *= factor;
    for (std::size_t e = 0; e < tableSize(rotor, a); ++e)
      if (double* v = locate(rotor, a, e))
        *v *= factor;
  }
}

void ParameterPath::set(model::Rotor& rotor, double value) const
{
  for (const Address& a : m_addresses)
  {
    if (a.collection == "materials" && a.key == "youngs_modulus_pa")
    {
      auto& m = rotor.materials.at(a.index);
      m.shearModulusPa *= value / m.youngsModulusPa;
    }
    for (std::size_t e = 0; e < tableSize(rotor, a); ++e)
      if (double* v = locate(rotor, a, e))
        *v = value;
  }
}

} // namespace rotortwin::sim
