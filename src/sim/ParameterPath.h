#pragma once
/// Model parameters addressed by a path, as in the model file's JSON keys:
///
///   bearings/I/kxx_n_per_m, kyy_n_per_m, kxy_n_per_m, kyx_n_per_m,
///              cxx_n_s_per_m, cyy_n_s_per_m, k_rot_x_n_m_per_rad, k_rot_y_n_m_per_rad,
///              c_rot_x_n_m_s_per_rad, c_rot_y_n_m_s_per_rad
///   disks/I/mass_kg, polar_inertia_kg_m2, diametral_inertia_kg_m2, position_m
///   unbalances/I/magnitude_kg_m, phase_deg, position_m
///   materials/I/youngs_modulus_pa, density_kg_per_m3, rayleigh_alpha_per_s, rayleigh_beta_s,
///              loss_factor
///
/// I is an index or "*" (every entry). For a bearing tabulated over speed, reading a path gives
/// the first table entry and scaling multiplies every entry (the shape of the table is kept).
/// Several paths joined by "+" ("bearings/0/kxx_n_per_m+bearings/1/kxx_n_per_m") form one tied
/// parameter. Parameters are changed by a factor on their nominal value (scale), which is what
/// the load cases, Monte Carlo and the log-parametrised updating all need.

#include "model/Rotor.h"

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace rotortwin::sim
{

/// The single addresses of a tied path: the parts between the '+' signs, in order. Text that
/// starts or ends with '+', or has two in a row, gives an empty part there (which no address
/// matches). This is the one place the '+' of the grammar is read.
std::vector<std::string> tiedAddresses(std::string_view path);

/// What a change of one address touches in the assembled linear model (RotorSystem.h), which
/// decides whether a study may update the matrices incrementally instead of assembling anew.
enum class AddressEffect
{
  BearingCoefficients, ///< bearings/...: the bearing stamps K_b, C_b only
  DiskInertia,         ///< disks/I/ mass or inertia: the disk's M and G blocks only
  UnbalanceLoad,       ///< unbalances/I/ magnitude_kg_m or phase_deg: the forcing only
  Other,               ///< the mesh or the shaft matrices (positions, materials) or unknown
};

/// The effect of one single address ("disks/0/mass_kg"), read from its text alone.
AddressEffect addressEffect(std::string_view address);

/// True when every address of every path has one of the `allowed` effects.
bool everyAddressAffectsOnly(const std::vector<std::string>& paths,
                             std::initializer_list<AddressEffect> allowed);

class ParameterPath
{
public:
  /// Parses and checks the path against the rotor; throws std::invalid_argument naming the
  /// path and the part that is wrong (unknown key, index out of range).
  ParameterPath(std::string text, const model::Rotor& rotor);

  const std::string& text() const { return m_text; }
  /// The value at the first address (SI units of the key).
  double value(const model::Rotor& rotor) const;
  /// Multiply the value at every address by factor.
  void scale(model::Rotor& rotor, double factor) const;
  /// Set the value at every address (every table entry of a tabulated bearing gets it).
  void set(model::Rotor& rotor, double value) const;

private:
  struct Address
  {
    std::string collection;
    std::size_t index = 0;
    std::string key;
  };
  double* locate(model::Rotor& rotor, const Address& a, std::size_t tableEntry) const;
  std::size_t tableSize(const model::Rotor& rotor, const Address& a) const;

  std::string m_text;
  std::vector<Address> m_addresses;
};

} // namespace rotortwin::sim
