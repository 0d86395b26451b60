#include "sim/ParameterPath.h"

#include <sstream>
#include <stdexcept>

namespace rotortwin::sim
{

namespace
{
std::vector<std::string> split(const std::string& text, char sep)
{
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, sep))
    parts.push_back(part);
  return parts;
}

std::size_t collectionSize(const model::Rotor& r, const std::string& c)
{
  if (c == "bearings")
    return r.bearings.size();
  if (c == "disks")
    return r.disks.size();
  if (c == "unbalances")
    return r.unbalances.size();
  if (c == "materials")
    return r.materials.size();
  return 0;
}

double* bearingField(model::BearingCoefficients& b, const std::string& key)
{
  if (key == "kxx_n_per_m")
    return &b.kxxNPerM;
  if (key == "kyy_n_per_m")
    return &b.kyyNPerM;
  if (key == "kxy_n_per_m")
    return &b.kxyNPerM;
  if (key == "kyx_n_per_m")
    return &b.kyxNPerM;
  if (key == "cxx_n_s_per_m")
    return &b.cxxNsPerM;
  if (key == "cyy_n_s_per_m")
    return &b.cyyNsPerM;
  if (key == "k_rot_x_n_m_per_rad")
    return &b.kRotXNmPerRad;
  if (key == "k_rot_y_n_m_per_rad")
    return &b.kRotYNmPerRad;
  if (key == "c_rot_x_n_m_s_per_rad")
    return &b.cRotXNmsPerRad;
  if (key == "c_rot_y_n_m_s_per_rad")
    return &b.cRotYNmsPerRad;
  return nullptr;
}
} // namespace

ParameterPath::ParameterPath(std::string text, const model::Rotor& rotor)
  : m_text(std::move(text))
{
  for (const std::string& one : split(m_text, '+'))
  {
    const auto parts = split(one, '/');
    if (parts.size() != 3)
      throw std::invalid_argument("parameter path '" + one +
                                  "': expected COLLECTION/INDEX/KEY, e.g. bearings/0/kxx_n_per_m");
    const std::size_t n = collectionSize(rotor, parts[0]);
    if (parts[0] != "bearings" && parts[0] != "disks" && parts[0] != "unbalances" &&
        parts[0] != "materials")
      throw std::invalid_argument("parameter path '" + one + "': unknown collection '" + parts[0] +
                                  "' (bearings, disks, unbalances, materials)");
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
  if (m_addresses.empty())
    throw std::invalid_argument("empty parameter path");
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
    return bearingField(table[entry], a.key);
  }
  if (a.collection == "disks")
  {
    auto& d = r.disks.at(a.index);
    if (a.key == "mass_kg")
      return &d.massKg;
    if (a.key == "polar_inertia_kg_m2")
      return &d.polarInertiaKgM2;
    if (a.key == "diametral_inertia_kg_m2")
      return &d.diametralInertiaKgM2;
    if (a.key == "position_m")
      return &d.positionM;
    return nullptr;
  }
  if (a.collection == "unbalances")
  {
    auto& u = r.unbalances.at(a.index);
    if (a.key == "magnitude_kg_m")
      return &u.magnitudeKgM;
    if (a.key == "phase_deg")
      return &u.phaseDeg;
    if (a.key == "position_m")
      return &u.positionM;
    return nullptr;
  }
  if (a.collection == "materials")
  {
    auto& m = r.materials.at(a.index);
    if (a.key == "youngs_modulus_pa")
      return &m.youngsModulusPa;
    if (a.key == "density_kg_per_m3")
      return &m.densityKgPerM3;
    if (a.key == "rayleigh_alpha_per_s")
      return &m.rayleighAlphaPerS;
    if (a.key == "rayleigh_beta_s")
      return &m.rayleighBetaS;
    if (a.key == "loss_factor")
      return &m.lossFactor;
    return nullptr;
  }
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
