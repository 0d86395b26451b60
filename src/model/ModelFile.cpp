#include "model/ModelFile.h"
#include "model/AtomicFile.h"
#include "model/MeasurementReference.h"
#include "model/MemoryBudget.h"

#include "model/MeshLimits.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace rotortwin::model
{

namespace
{
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr const char* kFormat = "rotortwin-model";
constexpr int kVersion = 1;
/// Positions within this distance outside the shaft are accepted (the mesher clamps them) [m].
constexpr double kPositionToleranceM = 1e-9;

std::string num(double v)
{
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(6);
  out << v;
  return out.str();
}

std::string idx(const std::string& base, std::size_t i)
{
  return base + "/" + std::to_string(i);
}

// ---------------------------------------------------------------------------------------------
// The names of the JSON keys of one bearing coefficient set, in the order they are written.

struct CoefficientKey
{
  const char* key;
  double BearingCoefficients::*member;
  /// Direct terms (kxx, kyy, cxx, cyy and the rotational ones) must not be negative;
  /// cross-coupled terms may have either sign.
  bool direct;
};

const CoefficientKey kCoefficientKeys[] = {
  { "kxx_n_per_m", &BearingCoefficients::kxxNPerM, true },
  { "kxy_n_per_m", &BearingCoefficients::kxyNPerM, false },
  { "kyx_n_per_m", &BearingCoefficients::kyxNPerM, false },
  { "kyy_n_per_m", &BearingCoefficients::kyyNPerM, true },
  { "cxx_n_s_per_m", &BearingCoefficients::cxxNsPerM, true },
  { "cxy_n_s_per_m", &BearingCoefficients::cxyNsPerM, false },
  { "cyx_n_s_per_m", &BearingCoefficients::cyxNsPerM, false },
  { "cyy_n_s_per_m", &BearingCoefficients::cyyNsPerM, true },
  { "k_rot_x_n_m_per_rad", &BearingCoefficients::kRotXNmPerRad, true },
  { "k_rot_y_n_m_per_rad", &BearingCoefficients::kRotYNmPerRad, true },
  { "c_rot_x_n_m_s_per_rad", &BearingCoefficients::cRotXNmsPerRad, true },
  { "c_rot_y_n_m_s_per_rad", &BearingCoefficients::cRotYNmsPerRad, true },
};

/// True when a tabulated coefficient has the same value at every speed (it is then written as
/// one number, and its issues are reported at the key rather than at an array element).
bool constantColumn(const Bearing& b, double BearingCoefficients::*member)
{
  for (const auto& c : b.coefficients)
    if (!(c.*member == b.coefficients.front().*member))
      return false;
  return true;
}

/// The Poisson ratio to write for a material, when it reproduces the shear modulus exactly
/// (files written from a Poisson ratio keep it); otherwise the shear modulus is written.
std::optional<double> representablePoisson(const Material& m)
{
  if (m.shearModulusPa == 0.0 || !std::isfinite(m.shearModulusPa))
    return std::nullopt;
  const double nu = m.poissonRatio();
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(12);
  out << nu;
  double rounded = 0.0;
  std::istringstream in(out.str());
  in.imbue(std::locale::classic());
  in >> rounded;
  for (double candidate : { rounded, nu })
    if (m.youngsModulusPa / (2.0 * (1.0 + candidate)) == m.shearModulusPa)
      return candidate;
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Semantic validation of a Rotor, with the JSON paths the writer would give each field.

class Validator
{
public:
  explicit Validator(const Rotor& rotor)
    : m_rotor(rotor)
  {
  }

  std::vector<ModelIssue> run()
  {
    if (!std::isfinite(m_rotor.shearCoefficient) || m_rotor.shearCoefficient < 0.0 ||
        m_rotor.shearCoefficient > 1.0)
      add("/shear_coefficient",
          num(m_rotor.shearCoefficient) +
            " is not a shear coefficient (0 < kappa <= 1, or 0 for Cowper's value; 10/9 is the "
            "inverse, the form factor)");
    positive("/max_element_length_m", m_rotor.maxElementLengthM, "m");
    if (!std::isfinite(m_rotor.modalDampingRatio) || m_rotor.modalDampingRatio < 0.0 ||
        m_rotor.modalDampingRatio >= 1.0)
      add("/modal_damping_ratio",
          num(m_rotor.modalDampingRatio) + " is not a damping ratio (0 <= zeta < 1)");
    materials();
    sections();
    m_length = m_rotor.shaftLengthM();
    if (m_lengthValid)
      if (const auto problem = meshSizeProblem(m_length, m_rotor.maxElementLengthM))
        add("/max_element_length_m", *problem);
    disks();
    bearings();
    probes();
    unbalances();
    drive();
    return std::move(m_issues);
  }

private:
  void add(std::string path, std::string message)
  {
    m_issues.push_back({ std::move(path), std::move(message) });
  }

  bool finite(const std::string& path, double v)
  {
    if (std::isfinite(v))
      return true;
    add(path, "must be a finite number, not " + num(v));
    return false;
  }
  void positive(const std::string& path, double v, const std::string& unit)
  {
    if (finite(path, v) && !(v > 0.0))
      add(path, num(v) + (unit.empty() ? "" : " " + unit) + " must be greater than zero");
  }
  void nonNegative(const std::string& path, double v, const std::string& unit)
  {
    if (finite(path, v) && v < 0.0)
      add(path, num(v) + (unit.empty() ? "" : " " + unit) + " must not be negative");
  }
  void position(const std::string& path, double z)
  {
    if (!finite(path, z))
      return;
    if (m_lengthValid && (z < -kPositionToleranceM || z > m_length + kPositionToleranceM))
      add(path, num(z) + " m is outside the shaft (0 .. " + num(m_length) + " m)");
  }
  void material(const std::string& path, const std::string& name)
  {
    if (!m_rotor.findMaterial(name))
    {
      std::string known;
      for (const auto& m : m_rotor.materials)
        known += (known.empty() ? "" : ", ") + m.name;
      add(path,
          "unknown material '" + name + "'" +
            (known.empty() ? std::string(" (no materials defined)") : " (defined: " + known + ")"));
    }
  }
  void uniqueName(const std::string& path,
                  const std::string& name,
                  std::set<std::string>& seen,
                  const char* what)
  {
    if (name.empty())
      return;
    if (!seen.insert(name).second)
      add(path, std::string("duplicate ") + what + " name '" + name + "'");
  }

  void materials()
  {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < m_rotor.materials.size(); ++i)
    {
      const Material& m = m_rotor.materials[i];
      const std::string p = idx("/materials", i);
      if (m.name.empty())
        add(p + "/name", "a material needs a name");
      uniqueName(p + "/name", m.name, seen, "material");
      positive(p + "/youngs_modulus_pa", m.youngsModulusPa, "Pa");
      positive(p + "/density_kg_per_m3", m.densityKgPerM3, "kg/m3");
      nonNegative(p + "/rayleigh_alpha_per_s", m.rayleighAlphaPerS, "1/s");
      nonNegative(p + "/rayleigh_beta_s", m.rayleighBetaS, "s");
      nonNegative(p + "/loss_factor", m.lossFactor, "");
      if (m.lossFactor > 0.0 &&
          !(std::isfinite(m.lossFactorFrequencyHz) && m.lossFactorFrequencyHz > 0.0))
        add(p + "/loss_factor_frequency_hz",
            "a loss factor needs the whirl frequency it holds at (> 0 Hz; e.g. the first "
            "critical speed in Hz)");
      else if (m.lossFactor == 0.0 && m.lossFactorFrequencyHz != 0.0)
        nonNegative(p + "/loss_factor_frequency_hz", m.lossFactorFrequencyHz, "Hz");
      // G follows from E when the file gave a Poisson ratio, so G is judged only with a valid E.
      if (!(std::isfinite(m.youngsModulusPa) && m.youngsModulusPa > 0.0))
        continue;
      if (!(std::isfinite(m.shearModulusPa) && m.shearModulusPa > 0.0))
      {
        add(p + "/shear_modulus_pa", num(m.shearModulusPa) + " Pa must be greater than zero");
        continue;
      }
      const double nu = m.poissonRatio();
      if (!(nu > -1.0 && nu < 0.5))
      {
        if (representablePoisson(m))
          add(p + "/poisson_ratio", num(nu) + " is outside -1 < nu < 0.5");
        else
          add(p + "/shear_modulus_pa",
              num(m.shearModulusPa) + " Pa gives a Poisson ratio E/(2G) - 1 = " + num(nu) +
                " outside -1 < nu < 0.5");
      }
    }
  }

  /// A section is written with start/end diameters when its outer or its bore tapers, and with
  /// uniform ones otherwise (the writer does the same).
  static bool tapered(const ShaftSection& s)
  {
    return s.outerDiameterStartM != s.outerDiameterEndM ||
           s.innerDiameterStartM != s.innerDiameterEndM;
  }

  void diameterPair(const std::string& p,
                    const char* what,
                    double start,
                    double end,
                    bool taper,
                    bool outer)
  {
    const std::string base = p + "/" + what;
    auto check = [&](const std::string& path, double v)
    {
      if (outer)
        positive(path, v, "m");
      else
        nonNegative(path, v, "m");
    };
    if (!taper)
      check(base + "_m", start);
    else
    {
      check(base + "_start_m", start);
      check(base + "_end_m", end);
    }
  }

  void sections()
  {
    if (m_rotor.sections.empty())
    {
      add("/sections", "the shaft needs at least one section");
      m_lengthValid = false;
      return;
    }
    for (std::size_t i = 0; i < m_rotor.sections.size(); ++i)
    {
      const ShaftSection& s = m_rotor.sections[i];
      const std::string p = idx("/sections", i);
      positive(p + "/length_m", s.lengthM, "m");
      if (!(std::isfinite(s.lengthM) && s.lengthM > 0.0))
        m_lengthValid = false;
      const bool taper = tapered(s);
      diameterPair(p, "outer_diameter", s.outerDiameterStartM, s.outerDiameterEndM, taper, true);
      diameterPair(p, "inner_diameter", s.innerDiameterStartM, s.innerDiameterEndM, taper, false);
      const bool uniformInner = !taper;
      if (s.innerDiameterStartM >= s.outerDiameterStartM && s.outerDiameterStartM > 0.0)
        add(p + (uniformInner ? "/inner_diameter_m" : "/inner_diameter_start_m"),
            "inner diameter " + num(s.innerDiameterStartM) +
              " m must be smaller than the outer diameter " + num(s.outerDiameterStartM) + " m");
      else if (s.innerDiameterEndM >= s.outerDiameterEndM && s.outerDiameterEndM > 0.0)
        add(p + (uniformInner ? "/inner_diameter_m" : "/inner_diameter_end_m"),
            "inner diameter " + num(s.innerDiameterEndM) +
              " m must be smaller than the outer diameter " + num(s.outerDiameterEndM) + " m");
      material(p + "/material", s.material);
    }
  }

  void disks()
  {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < m_rotor.disks.size(); ++i)
    {
      const Disk& d = m_rotor.disks[i];
      const std::string p = idx("/disks", i);
      uniqueName(p + "/name", d.name, seen, "disk");
      position(p + "/position_m", d.positionM);
      if (d.geometry)
      {
        const DiskGeometry& g = *d.geometry;
        const std::size_t before = m_issues.size();
        const std::string gp = p + "/geometry";
        positive(gp + "/width_m", g.widthM, "m");
        positive(gp + "/outer_diameter_m", g.outerDiameterM, "m");
        nonNegative(gp + "/bore_diameter_m", g.boreDiameterM, "m");
        if (g.boreDiameterM >= g.outerDiameterM && g.outerDiameterM > 0.0)
          add(gp + "/bore_diameter_m",
              "bore " + num(g.boreDiameterM) + " m must be smaller than the outer diameter " +
                num(g.outerDiameterM) + " m");
        material(gp + "/material", g.material);
        const Material* m = m_rotor.findMaterial(g.material);
        if (m && m_issues.size() == before)
        {
          const DiskMassProperties e = diskMassProperties(g, m->densityKgPerM3);
          if (e.massKg != d.massKg || e.polarInertiaKgM2 != d.polarInertiaKgM2 ||
              e.diametralInertiaKgM2 != d.diametralInertiaKgM2)
            add(gp,
                "mass and inertias (" + num(d.massKg) + " kg, " + num(d.polarInertiaKgM2) + ", " +
                  num(d.diametralInertiaKgM2) + " kg m2) differ from those of the geometry (" +
                  num(e.massKg) + " kg, " + num(e.polarInertiaKgM2) + ", " +
                  num(e.diametralInertiaKgM2) +
                  " kg m2); recompute them with diskMassProperties or drop the geometry");
        }
      }
      else
      {
        positive(p + "/mass_kg", d.massKg, "kg");
        nonNegative(p + "/polar_inertia_kg_m2", d.polarInertiaKgM2, "kg m2");
        nonNegative(p + "/diametral_inertia_kg_m2", d.diametralInertiaKgM2, "kg m2");
        // Principal moments of a rigid body obey Ip <= Ix + Iy = 2 Id (equality: a flat disk).
        if (d.polarInertiaKgM2 > 2.0 * d.diametralInertiaKgM2 * (1.0 + 1e-9))
          add(p + "/polar_inertia_kg_m2",
              num(d.polarInertiaKgM2) + " kg m2 exceeds twice the diametral inertia (" +
                num(2.0 * d.diametralInertiaKgM2) + " kg m2), impossible for a rigid body");
      }
    }
  }

  void bearings()
  {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < m_rotor.bearings.size(); ++i)
    {
      const Bearing& b = m_rotor.bearings[i];
      const std::string p = idx("/bearings", i);
      uniqueName(p + "/name", b.name, seen, "bearing");
      position(p + "/position_m", b.positionM);
      const bool table = !b.speedsRpm.empty();
      if (b.coefficients.empty())
      {
        add(p, "a bearing needs its coefficients");
        continue;
      }
      if (!table && b.coefficients.size() != 1)
      {
        add(p + "/speeds_rpm",
            "coefficients at " + std::to_string(b.coefficients.size()) +
              " speeds but no speeds_rpm");
        continue;
      }
      if (table && b.speedsRpm.size() != b.coefficients.size())
      {
        add(p + "/speeds_rpm",
            std::to_string(b.speedsRpm.size()) + " speeds but " +
              std::to_string(b.coefficients.size()) + " coefficient sets");
        continue;
      }
      for (std::size_t k = 0; k < b.speedsRpm.size(); ++k)
      {
        const std::string sp = idx(p + "/speeds_rpm", k);
        if (finite(sp, b.speedsRpm[k]))
        {
          if (b.speedsRpm[k] < 0.0)
            add(sp, num(b.speedsRpm[k]) + " rpm must not be negative");
          else if (k > 0 && !(b.speedsRpm[k] > b.speedsRpm[k - 1]))
            add(sp,
                num(b.speedsRpm[k]) + " rpm does not follow " + num(b.speedsRpm[k - 1]) +
                  " rpm: speeds must be strictly ascending");
        }
      }
      for (const auto& key : kCoefficientKeys)
      {
        const bool single = !table || constantColumn(b, key.member);
        for (std::size_t k = 0; k < (single ? 1 : b.coefficients.size()); ++k)
        {
          const std::string cp = single ? p + "/" + key.key : idx(p + "/" + key.key, k);
          const double v = b.coefficients[k].*key.member;
          if (key.direct)
            nonNegative(cp, v, "");
          else
            finite(cp, v);
        }
      }
    }
  }

  void probes()
  {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < m_rotor.probes.size(); ++i)
    {
      const Probe& pr = m_rotor.probes[i];
      const std::string p = idx("/probes", i);
      if (pr.name.empty())
        add(p + "/name", "a probe needs a name");
      uniqueName(p + "/name", pr.name, seen, "probe");
      position(p + "/position_m", pr.positionM);
      finite(p + "/angle_deg", pr.angleDeg);
    }
  }

  void unbalances()
  {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < m_rotor.unbalances.size(); ++i)
    {
      const Unbalance& u = m_rotor.unbalances[i];
      const std::string p = idx("/unbalances", i);
      uniqueName(p + "/name", u.name, seen, "unbalance");
      position(p + "/position_m", u.positionM);
      nonNegative(p + "/magnitude_kg_m", u.magnitudeKgM, "kg m");
      finite(p + "/phase_deg", u.phaseDeg);
    }
  }

  void drive()
  {
    if (!m_rotor.drive)
      return;
    const Drive& d = *m_rotor.drive;
    positive("/drive/motor_inertia_kg_m2", d.motorInertiaKgM2, "kg m2");
    nonNegative("/drive/coupling_inertia_kg_m2", d.couplingInertiaKgM2, "kg m2");
    positive("/drive/coupling_stiffness_n_m_per_rad", d.couplingStiffnessNmPerRad, "N m/rad");
    nonNegative("/drive/coupling_damping_n_m_s_per_rad", d.couplingDampingNmsPerRad, "N m s/rad");
    position("/drive/coupling_position_m", d.couplingPositionM);
  }

  const Rotor& m_rotor;
  std::vector<ModelIssue> m_issues;
  double m_length = 0.0;
  bool m_lengthValid = true;
};

// ---------------------------------------------------------------------------------------------
// Parsing: structure and types, collecting every issue with its JSON path.

/// JSON Pointer escaping of one reference token (RFC 6901).
std::string escapeToken(const std::string& key)
{
  std::string out;
  for (char c : key)
  {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

const char* typeName(const Json& j)
{
  return j.is_number() ? "a number" : j.type_name();
}

class Reader
{
public:
  std::vector<ModelIssue> issues;
  /// Where validate() names a field by the key the writer would use but the file used another
  /// spelling of the same field (a uniform diameter as a start/end pair, G instead of nu, ...),
  /// the file's path for validate()'s path.
  std::map<std::string, std::string> aliases;
  /// The file's `measurements` (not part of the rotor).
  std::vector<MeasurementReference> measurements;

  void add(std::string path, std::string message)
  {
    issues.push_back({ std::move(path), std::move(message) });
  }

  /// Reports every key of obj not in `allowed` (unknown keys are rejected, so that a misspelt
  /// key never silently falls back to a default).
  void checkKeys(const Json& obj,
                 const std::string& path,
                 std::initializer_list<const char*> allowed)
  {
    for (const auto& item : obj.items())
    {
      // (Not a structured binding: clang 14 cannot capture one in a lambda.)
      const std::string& key = item.key();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }))
      {
        std::string list;
        for (const char* a : allowed)
          list += (list.empty() ? "" : ", ") + std::string(a);
        add(path + "/" + escapeToken(key),
            "unknown key '" + key + "' (expected one of: " + list + ")");
      }
    }
  }

  const Json* member(const Json& obj, const std::string& path, const char* key, bool required)
  {
    if (const auto it = obj.find(key); it != obj.end())
      return &*it;
    if (required)
      add(path + "/" + key, "missing");
    return nullptr;
  }

  /// A finite number (JSON has no NaN, but numbers too large for a double read as infinity).
  std::optional<double> numberValue(const Json& j, const std::string& path)
  {
    if (!j.is_number())
    {
      add(path, std::string("must be a number, not ") + typeName(j));
      return std::nullopt;
    }
    const double v = j.get<double>();
    if (!std::isfinite(v))
    {
      add(path, "must be a finite number");
      return std::nullopt;
    }
    return v;
  }

  double number(const Json& obj,
                const std::string& path,
                const char* key,
                bool required,
                double fallback = 0.0)
  {
    if (const Json* j = member(obj, path, key, required))
      if (const auto v = numberValue(*j, path + "/" + key))
        return *v;
    return fallback;
  }

  std::string string(const Json& obj, const std::string& path, const char* key, bool required)
  {
    if (const Json* j = member(obj, path, key, required))
    {
      if (j->is_string())
        return j->get<std::string>();
      add(path + "/" + key, std::string("must be a string, not ") + typeName(*j));
    }
    return {};
  }

  /// The array at obj[key] (or nullptr, with an issue when it is required or of the wrong type).
  const Json* array(const Json& obj, const std::string& path, const char* key, bool required)
  {
    const Json* j = member(obj, path, key, required);
    if (j && !j->is_array())
    {
      add(path + "/" + key, std::string("must be an array, not ") + typeName(*j));
      return nullptr;
    }
    return j;
  }

  bool isObject(const Json& j, const std::string& path)
  {
    if (j.is_object())
      return true;
    add(path, std::string("must be an object, not ") + typeName(j));
    return false;
  }

  Rotor rotor(const Json& root)
  {
    Rotor r;
    checkKeys(root,
              "",
              { "format",
                "version",
                "name",
                "notes",
                "shear_coefficient",
                "max_element_length_m",
                "modal_damping_ratio",
                "materials",
                "sections",
                "disks",
                "bearings",
                "probes",
                "unbalances",
                "drive",
                "measurements" });
    r.name = string(root, "", "name", true);
    if (const Json* notes = array(root, "", "notes", false))
      for (std::size_t i = 0; i < notes->size(); ++i)
      {
        if ((*notes)[i].is_string())
          r.notes.push_back((*notes)[i].get<std::string>());
        else
          add(idx("/notes", i), std::string("must be a string, not ") + typeName((*notes)[i]));
      }
    r.shearCoefficient = number(root, "", "shear_coefficient", false, 0.0);
    r.maxElementLengthM = number(root, "", "max_element_length_m", false, r.maxElementLengthM);
    r.modalDampingRatio = number(root, "", "modal_damping_ratio", false, 0.0);
    each(root,
         "materials",
         true,
         [&](const Json& j, const std::string& p) { r.materials.push_back(material(j, p)); });
    each(root,
         "sections",
         true,
         [&](const Json& j, const std::string& p) { r.sections.push_back(section(j, p)); });
    each(root,
         "disks",
         false,
         [&](const Json& j, const std::string& p) { r.disks.push_back(disk(j, p, r)); });
    each(root,
         "bearings",
         false,
         [&](const Json& j, const std::string& p) { r.bearings.push_back(bearing(j, p)); });
    each(root,
         "probes",
         false,
         [&](const Json& j, const std::string& p)
         {
           checkKeys(j, p, { "name", "position_m", "angle_deg" });
           Probe pr;
           pr.name = string(j, p, "name", true);
           pr.positionM = number(j, p, "position_m", true);
           pr.angleDeg = number(j, p, "angle_deg", true);
           r.probes.push_back(pr);
         });
    each(root,
         "unbalances",
         false,
         [&](const Json& j, const std::string& p)
         {
           checkKeys(j, p, { "name", "position_m", "magnitude_kg_m", "phase_deg" });
           Unbalance u;
           u.name = string(j, p, "name", false);
           u.positionM = number(j, p, "position_m", true);
           u.magnitudeKgM = number(j, p, "magnitude_kg_m", true);
           u.phaseDeg = number(j, p, "phase_deg", true);
           r.unbalances.push_back(u);
         });
    if (const Json* d = member(root, "", "drive", false); d && isObject(*d, "/drive"))
    {
      const std::string p = "/drive";
      checkKeys(*d,
                p,
                { "motor_inertia_kg_m2",
                  "coupling_inertia_kg_m2",
                  "coupling_stiffness_n_m_per_rad",
                  "coupling_damping_n_m_s_per_rad",
                  "coupling_position_m" });
      Drive drive;
      drive.motorInertiaKgM2 = number(*d, p, "motor_inertia_kg_m2", true);
      drive.couplingInertiaKgM2 = number(*d, p, "coupling_inertia_kg_m2", false, 0.0);
      drive.couplingStiffnessNmPerRad = number(*d, p, "coupling_stiffness_n_m_per_rad", true);
      drive.couplingDampingNmsPerRad = number(*d, p, "coupling_damping_n_m_s_per_rad", false, 0.0);
      drive.couplingPositionM = number(*d, p, "coupling_position_m", true);
      r.drive = drive;
    }
    each(root,
         "measurements",
         false,
         [&](const Json& j, const std::string& p)
         { measurements.push_back(measurement(j, p, r)); });
    return r;
  }

private:
  /// A runout belongs to a probe of this model (it is added to that probe's 1X).
  MeasurementReference measurement(const Json& j, const std::string& p, const Rotor& rotor)
  {
    checkKeys(j, p, { "name", "vectors", "mapping", "run_prefix", "runout_1x" });
    MeasurementReference m;
    m.name = string(j, p, "name", false);
    m.vectorsPath = string(j, p, "vectors", true);
    if (j.contains("vectors") && j["vectors"].is_string() && m.vectorsPath.empty())
      add(p + "/vectors", "must name a vector table file");
    m.mapping = string(j, p, "mapping", false);
    m.runPrefix = string(j, p, "run_prefix", false);
    if (const Json* a = array(j, p, "runout_1x", false))
      for (std::size_t i = 0; i < a->size(); ++i)
      {
        const std::string q = idx(p + "/runout_1x", i);
        if (!isObject((*a)[i], q))
          continue;
        checkKeys((*a)[i], q, { "probe", "amplitude_m", "phase_lag_deg" });
        ProbeRunout r;
        r.probe = string((*a)[i], q, "probe", true);
        r.amplitudeM = number((*a)[i], q, "amplitude_m", true);
        r.phaseLagDeg = number((*a)[i], q, "phase_lag_deg", true);
        if ((*a)[i].contains("probe") &&
            std::none_of(rotor.probes.begin(),
                         rotor.probes.end(),
                         [&](const Probe& pr) { return pr.name == r.probe; }))
          add(q + "/probe", "'" + r.probe + "' is no probe of this model");
        if (r.amplitudeM < 0.0)
          add(q + "/amplitude_m", "must not be negative");
        m.runout1x.push_back(r);
      }
    return m;
  }

  void each(const Json& root,
            const char* key,
            bool required,
            const std::function<void(const Json&, const std::string&)>& f)
  {
    if (const Json* a = array(root, "", key, required))
      for (std::size_t i = 0; i < a->size(); ++i)
      {
        const std::string p = idx(std::string("/") + key, i);
        if (isObject((*a)[i], p))
          f((*a)[i], p);
      }
  }

  Material material(const Json& j, const std::string& p)
  {
    checkKeys(j,
              p,
              { "name",
                "youngs_modulus_pa",
                "shear_modulus_pa",
                "poisson_ratio",
                "density_kg_per_m3",
                "rayleigh_alpha_per_s",
                "rayleigh_beta_s",
                "loss_factor",
                "loss_factor_frequency_hz" });
    Material m;
    m.name = string(j, p, "name", true);
    m.youngsModulusPa = number(j, p, "youngs_modulus_pa", true);
    m.densityKgPerM3 = number(j, p, "density_kg_per_m3", true);
    m.rayleighAlphaPerS = number(j, p, "rayleigh_alpha_per_s", false, 0.0);
    m.rayleighBetaS = number(j, p, "rayleigh_beta_s", false, 0.0);
    m.lossFactor = number(j, p, "loss_factor", false, 0.0);
    m.lossFactorFrequencyHz = number(j, p, "loss_factor_frequency_hz", false, 0.0);
    const bool hasG = j.contains("shear_modulus_pa");
    const bool hasNu = j.contains("poisson_ratio");
    if (hasG)
      aliases[p + "/poisson_ratio"] = p + "/shear_modulus_pa";
    else if (hasNu)
      aliases[p + "/shear_modulus_pa"] = p + "/poisson_ratio";
    if (hasG && hasNu)
      add(p + "/poisson_ratio", "give either shear_modulus_pa or poisson_ratio, not both");
    else if (hasG)
      m.shearModulusPa = number(j, p, "shear_modulus_pa", true);
    else if (hasNu)
    {
      const double nu = number(j, p, "poisson_ratio", true, 0.3);
      if (!(nu > -1.0 && nu < 0.5))
        add(p + "/poisson_ratio", num(nu) + " is outside -1 < nu < 0.5");
      else
        m.shearModulusPa = m.youngsModulusPa / (2.0 * (1.0 + nu));
    }
    else
      add(p + "/poisson_ratio", "missing (give poisson_ratio or shear_modulus_pa)");
    return m;
  }

  /// A diameter given either as `<what>_m` (uniform) or as `<what>_start_m` and `<what>_end_m`.
  void diameter(const Json& j,
                const std::string& p,
                const std::string& what,
                bool required,
                double& start,
                double& end)
  {
    const std::string uniform = what + "_m", s = what + "_start_m", e = what + "_end_m";
    const bool hasUniform = j.contains(uniform), hasStart = j.contains(s), hasEnd = j.contains(e);
    if (hasUniform && (hasStart || hasEnd))
    {
      add(p + "/" + (hasStart ? s : e), "give either " + uniform + " or " + s + " and " + e);
      return;
    }
    if (hasUniform)
    {
      aliases[p + "/" + s] = p + "/" + uniform;
      aliases[p + "/" + e] = p + "/" + uniform;
      start = end = number(j, p, uniform.c_str(), true);
      return;
    }
    if (hasStart || hasEnd)
    {
      aliases[p + "/" + uniform] = p + "/" + (hasStart ? s : e);
      start = number(j, p, s.c_str(), true);
      end = number(j, p, e.c_str(), true);
      return;
    }
    if (required)
      add(p + "/" + uniform, "missing (or give " + s + " and " + e + " for a taper)");
  }

  ShaftSection section(const Json& j, const std::string& p)
  {
    checkKeys(j,
              p,
              { "length_m",
                "outer_diameter_m",
                "outer_diameter_start_m",
                "outer_diameter_end_m",
                "inner_diameter_m",
                "inner_diameter_start_m",
                "inner_diameter_end_m",
                "material" });
    ShaftSection s;
    s.lengthM = number(j, p, "length_m", true);
    diameter(j, p, "outer_diameter", true, s.outerDiameterStartM, s.outerDiameterEndM);
    diameter(j, p, "inner_diameter", false, s.innerDiameterStartM, s.innerDiameterEndM);
    s.material = string(j, p, "material", true);
    return s;
  }

  Disk disk(const Json& j, const std::string& p, const Rotor& r)
  {
    checkKeys(j,
              p,
              { "name",
                "position_m",
                "mass_kg",
                "polar_inertia_kg_m2",
                "diametral_inertia_kg_m2",
                "geometry" });
    Disk d;
    d.name = string(j, p, "name", false);
    d.positionM = number(j, p, "position_m", true);
    if (const Json* g = member(j, p, "geometry", false))
    {
      for (const char* k : { "mass_kg", "polar_inertia_kg_m2", "diametral_inertia_kg_m2" })
        if (j.contains(k))
          add(p + "/" + k, "give either the geometry or mass_kg and the inertias, not both");
      const std::string gp = p + "/geometry";
      if (isObject(*g, gp))
      {
        checkKeys(*g, gp, { "width_m", "outer_diameter_m", "bore_diameter_m", "material" });
        DiskGeometry geometry;
        geometry.widthM = number(*g, gp, "width_m", true);
        geometry.outerDiameterM = number(*g, gp, "outer_diameter_m", true);
        geometry.boreDiameterM = number(*g, gp, "bore_diameter_m", false, 0.0);
        geometry.material = string(*g, gp, "material", true);
        // Materials are read before disks, so the density is known here.
        if (const Material* m = r.findMaterial(geometry.material))
        {
          const DiskMassProperties e = diskMassProperties(geometry, m->densityKgPerM3);
          d.massKg = e.massKg;
          d.polarInertiaKgM2 = e.polarInertiaKgM2;
          d.diametralInertiaKgM2 = e.diametralInertiaKgM2;
        }
        d.geometry = geometry;
      }
    }
    else
    {
      d.massKg = number(j, p, "mass_kg", true);
      d.polarInertiaKgM2 = number(j, p, "polar_inertia_kg_m2", true);
      d.diametralInertiaKgM2 = number(j, p, "diametral_inertia_kg_m2", true);
    }
    return d;
  }

  Bearing bearing(const Json& j, const std::string& p)
  {
    std::vector<const char*> allowed{ "name", "position_m", "speeds_rpm" };
    for (const auto& key : kCoefficientKeys)
      allowed.push_back(key.key);
    for (const auto& item : j.items())
      if (const std::string& key = item.key();
          std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }))
        add(p + "/" + escapeToken(key),
            "unknown key '" + key +
              "' (expected name, position_m, speeds_rpm and coefficients such as kxx_n_per_m, "
              "cxx_n_s_per_m, k_rot_x_n_m_per_rad, c_rot_x_n_m_s_per_rad)");
    Bearing b;
    b.name = string(j, p, "name", false);
    b.positionM = number(j, p, "position_m", true);
    std::size_t rows = 1;
    if (const Json* speeds = array(j, p, "speeds_rpm", false))
    {
      if (speeds->empty())
        add(p + "/speeds_rpm", "a table needs at least one speed");
      for (std::size_t k = 0; k < speeds->size(); ++k)
        b.speedsRpm.push_back(numberValue((*speeds)[k], idx(p + "/speeds_rpm", k)).value_or(0.0));
      rows = std::max<std::size_t>(1, speeds->size());
    }
    const bool table = j.contains("speeds_rpm");
    b.coefficients.assign(rows, BearingCoefficients{});
    bool any = false;
    for (const auto& key : kCoefficientKeys)
    {
      const Json* v = member(j, p, key.key, false);
      if (!v)
        continue;
      any = true;
      const std::string kp = p + "/" + key.key;
      if (v->is_array())
      {
        if (!table)
        {
          add(kp, "an array of values needs speeds_rpm");
          continue;
        }
        if (v->size() != b.speedsRpm.size())
        {
          add(kp,
              std::to_string(v->size()) + " values for " + std::to_string(b.speedsRpm.size()) +
                " speeds in speeds_rpm");
          continue;
        }
        for (std::size_t k = 0; k < v->size(); ++k)
          b.coefficients[k].*key.member = numberValue((*v)[k], idx(kp, k)).value_or(0.0);
      }
      else if (const auto x = numberValue(*v, kp))
      {
        // A single number in a table holds at every speed.
        for (auto& c : b.coefficients)
          c.*key.member = *x;
      }
    }
    if (!any)
      add(p + "/kxx_n_per_m", "a bearing needs at least one coefficient (kxx_n_per_m, ...)");
    return b;
  }
};

/// Drops the semantic issues at a path the structural pass already reported (or inside it, or
/// containing it), so that one bad field gives one message.
std::vector<ModelIssue> merge(std::vector<ModelIssue> structural, std::vector<ModelIssue> semantic)
{
  auto related = [](const std::string& a, const std::string& b)
  {
    const auto& shorter = a.size() < b.size() ? a : b;
    const auto& longer = a.size() < b.size() ? b : a;
    return longer.compare(0, shorter.size(), shorter) == 0 &&
           (longer.size() == shorter.size() || longer[shorter.size()] == '/');
  };
  for (auto& s : semantic)
    if (std::none_of(structural.begin(),
                     structural.end(),
                     [&](const ModelIssue& t)
                     { return !t.jsonPath.empty() && related(t.jsonPath, s.jsonPath); }))
      structural.push_back(std::move(s));
  return structural;
}

/// Line and column (both from 1) of a byte offset in text.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t offset)
{
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
  {
    if (text[i] == '\n')
    {
      ++line;
      column = 1;
    }
    else
      ++column;
  }
  return { line, column };
}

/// Nesting depth the model reader accepts. A model needs four or five levels (root, list,
/// entry, coefficient table, row); anything far deeper is not a model, and refusing it early
/// keeps the reader's memory linear in the file size.
constexpr int kMaxModelNestingDepth = 64;

/// Thrown by the first reading pass when the nesting exceeds kMaxModelNestingDepth.
struct TooDeeplyNested
{
  std::string path;
};

/// A first, DOM-free pass over the text (a SAX handler of the JSON library) that reports
/// duplicate keys (which nlohmann::json would otherwise resolve silently by keeping the last)
/// and refuses nesting deeper than kMaxModelNestingDepth. Each open object or array keeps only
/// its own token and keys, and the full path is built only for a report, so time and memory
/// are linear in the file size. (The library's callback parser, used before, scans the whole
/// parent array at the end of every object: 160000 probes took 6.5 s.)
class DuplicateKeyFinder
{
public:
  using string_t = Json::string_t;

  std::vector<ModelIssue> issues;

  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(Json::number_integer_t) { return value(); }
  bool number_unsigned(Json::number_unsigned_t) { return value(); }
  bool number_float(Json::number_float_t, const string_t&) { return value(); }
  bool string(string_t&) { return value(); }
  bool binary(Json::binary_t&) { return value(); }
  bool start_object(std::size_t) { return open(false); }
  bool start_array(std::size_t) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(string_t& k)
  {
    auto& top = m_frames.back();
    top.key = k;
    if (!top.keys.insert(top.key).second)
      issues.push_back({ path() + "/" + escapeToken(top.key), "duplicate key '" + top.key + "'" });
    return true;
  }
  /// Rethrows the library's own exception with its type (parse_error, out_of_range).
  template<class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& ex)
  {
    throw ex;
  }

private:
  struct Frame
  {
    bool array = false;
    std::size_t next = 0;
    std::string key;
    std::set<std::string> keys;
    /// This container's token in its parent ("/probes", "/3"; empty for the root).
    std::string token;
  };

  bool value()
  {
    childToken();
    return true;
  }
  bool open(bool array)
  {
    std::string token = childToken();
    if (m_frames.size() >= static_cast<std::size_t>(kMaxModelNestingDepth))
      throw TooDeeplyNested{ path() + token };
    m_frames.push_back({ array, 0, {}, {}, std::move(token) });
    return true;
  }
  bool close()
  {
    m_frames.pop_back();
    return true;
  }
  /// JSON pointer of the innermost open container.
  std::string path() const
  {
    std::string p;
    for (const auto& f : m_frames)
      p += f.token;
    return p;
  }
  /// The token of the next value in the innermost container (advances an array's index).
  std::string childToken()
  {
    if (m_frames.empty())
      return {};
    auto& top = m_frames.back();
    std::string token("/");
    token += top.array ? std::to_string(top.next++) : escapeToken(top.key);
    return token;
  }

  std::vector<Frame> m_frames;
};

// ---------------------------------------------------------------------------------------------
// Writing.

void coefficientsJson(const Bearing& b, OrderedJson& out)
{
  const bool table = !b.speedsRpm.empty();
  if (table)
    out["speeds_rpm"] = b.speedsRpm;
  for (const auto& key : kCoefficientKeys)
  {
    if (b.coefficients.empty())
      break;
    if (!table || constantColumn(b, key.member))
    {
      out[key.key] = b.coefficients.front().*key.member;
    }
    else
    {
      OrderedJson column = OrderedJson::array();
      for (const auto& c : b.coefficients)
        column.push_back(c.*key.member);
      out[key.key] = column;
    }
  }
}

/// nlohmann::json writes NaN and infinity as null, which would not read back: refuse them.
void rejectNonFinite(const OrderedJson& j, const std::string& path)
{
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::runtime_error("cannot write the model: " + (path.empty() ? "/" : path) +
                             " is not a finite number");
  if (j.is_object())
    for (const auto& [key, value] : j.items())
      rejectNonFinite(value, path + "/" + escapeToken(key));
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i)
      rejectNonFinite(j[i], idx(path, i));
}

void putDiameter(OrderedJson& out, const std::string& what, double start, double end, bool taper)
{
  if (!taper)
    out[what + "_m"] = start;
  else
  {
    out[what + "_start_m"] = start;
    out[what + "_end_m"] = end;
  }
}

} // namespace

std::vector<ModelIssue> validate(const Rotor& rotor)
{
  return Validator(rotor).run();
}

namespace
{
Rotor readModelJsonWith(const std::string& jsonText,
                        const std::string& fileName,
                        std::vector<MeasurementReference>* measurements)
{
  DuplicateKeyFinder duplicates;
  Json root;
  try
  {
    // Two linear passes: keys and depth first (nothing deep is ever built), then the DOM.
    Json::sax_parse(jsonText, &duplicates, Json::input_format_t::json, true, false);
    root = Json::parse(jsonText, nullptr, true, false);
  }
  catch (const TooDeeplyNested& e)
  {
    throw ModelError(fileName,
                     { { e.path,
                         "nested more than " + std::to_string(kMaxModelNestingDepth) +
                           " levels deep (a model needs four or five): not a RotorTwin model" } });
  }
  catch (const Json::parse_error& e)
  {
    // e.byte is the 1-based offset of the character that made the text invalid.
    const auto [line, column] = lineColumn(jsonText, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    // nlohmann's message starts "[json.exception.parse_error.101] parse error at line 1, column
    // 5: ..."; keep only the reason.
    if (const auto colon = what.find(": "); colon != std::string::npos)
      what = what.substr(colon + 2);
    throw ModelError(fileName,
                     { { "",
                         "line " + std::to_string(line) + ", column " + std::to_string(column) +
                           ": malformed JSON: " + what } });
  }
  catch (const Json::out_of_range& e)
  {
    // A number too large for a double ("number overflow parsing '1e400'"): JSON numbers must be
    // finite. nlohmann gives no offset here, so locate the quoted token in the text.
    std::string what = e.what();
    std::string where;
    const auto q1 = what.find('\'');
    const auto q2 = q1 == std::string::npos ? q1 : what.find('\'', q1 + 1);
    if (q2 != std::string::npos)
      if (const auto at = jsonText.find(what.substr(q1 + 1, q2 - q1 - 1)); at != std::string::npos)
      {
        const auto [line, column] = lineColumn(jsonText, at);
        where = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
      }
    if (const auto bracket = what.find("] "); bracket != std::string::npos)
      what = what.substr(bracket + 2);
    throw ModelError(fileName, { { "", where + what + " (numbers must be finite)" } });
  }
  if (!root.is_object())
    throw ModelError(
      fileName, { { "", std::string("the model must be a JSON object, not ") + typeName(root) } });
  const auto format = root.find("format");
  if (format == root.end())
    throw ModelError(fileName,
                     { { "/format",
                         "missing (expected \"rotortwin-model\"): is this a "
                         "RotorTwin model file?" } });
  if (!format->is_string() || format->get<std::string>() != kFormat)
    throw ModelError(fileName,
                     { { "/format", "is " + format->dump() + ", expected \"rotortwin-model\"" } });
  const auto version = root.find("version");
  if (version == root.end())
    throw ModelError(fileName, { { "/version", "missing (expected 1)" } });
  if (!version->is_number_integer() || version->get<long long>() != kVersion)
    throw ModelError(fileName,
                     { { "/version",
                         version->dump() + " is not supported; this build reads version " +
                           std::to_string(kVersion) } });

  Reader reader;
  Rotor rotor = reader.rotor(root);
  if (measurements)
    *measurements = reader.measurements;
  std::vector<ModelIssue> issues = std::move(duplicates.issues);
  for (auto& i : reader.issues)
    issues.push_back(std::move(i));
  std::vector<ModelIssue> semantic = validate(rotor);
  for (auto& issue : semantic)
    if (const auto it = reader.aliases.find(issue.jsonPath); it != reader.aliases.end())
      issue.jsonPath = it->second;
  issues = merge(std::move(issues), std::move(semantic));
  if (!issues.empty())
    throw ModelError(fileName, std::move(issues));
  return rotor;
}

std::string fileText(const std::string& path)
{
  // An ifstream opens a directory and then reads nothing, which would read as malformed JSON.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ModelError(path, { { "", "is a folder, not a model file" } });
  // Read whole and parsed into a tree first: refused from its size alone when that would not
  // fit (issue 13: nothing bounded a model file's size).
  if (const auto bytes = std::filesystem::file_size(path, ec); !ec)
    if (const std::string tooLarge = fileSizeProblem(bytes, kModelReadBytesPerFileByte);
        !tooLarge.empty())
      throw ModelError(path, { { "", tooLarge } });
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ModelError(path, { { "", std::string("cannot open: ") + std::strerror(errno) } });
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw ModelError(path, { { "", "read error" } });
  return text.str();
}
} // namespace

Rotor readModelJson(const std::string& jsonText, const std::string& fileName)
{
  return readModelJsonWith(jsonText, fileName, nullptr);
}

std::vector<MeasurementReference> readMeasurementReferencesJson(const std::string& jsonText,
                                                                const std::string& fileName)
{
  std::vector<MeasurementReference> out;
  readModelJsonWith(jsonText, fileName, &out);
  return out;
}

std::vector<MeasurementReference> readMeasurementReferences(const std::string& path)
{
  return readMeasurementReferencesJson(fileText(path), path);
}

Rotor readModelFile(const std::string& path)
{
  return readModelJson(fileText(path), path);
}

std::string writeModelJson(const Rotor& rotor)
{
  return writeModelJson(rotor, {});
}

void writeModelFile(const Rotor& rotor, const std::string& path)
{
  writeModelFile(rotor, path, {});
}

std::string writeModelJson(const Rotor& rotor,
                           const std::vector<MeasurementReference>& measurements)
{
  OrderedJson out;
  out["format"] = kFormat;
  out["version"] = kVersion;
  out["name"] = rotor.name;
  out["notes"] = rotor.notes;
  out["shear_coefficient"] = rotor.shearCoefficient;
  out["max_element_length_m"] = rotor.maxElementLengthM;
  if (rotor.modalDampingRatio != 0.0)
    out["modal_damping_ratio"] = rotor.modalDampingRatio;

  out["materials"] = OrderedJson::array();
  for (const auto& m : rotor.materials)
  {
    OrderedJson j;
    j["name"] = m.name;
    j["youngs_modulus_pa"] = m.youngsModulusPa;
    if (const auto nu = representablePoisson(m))
      j["poisson_ratio"] = *nu;
    else
      j["shear_modulus_pa"] = m.shearModulusPa;
    j["density_kg_per_m3"] = m.densityKgPerM3;
    if (m.rayleighAlphaPerS != 0.0)
      j["rayleigh_alpha_per_s"] = m.rayleighAlphaPerS;
    if (m.rayleighBetaS != 0.0)
      j["rayleigh_beta_s"] = m.rayleighBetaS;
    if (m.lossFactor != 0.0 || m.lossFactorFrequencyHz != 0.0)
    {
      j["loss_factor"] = m.lossFactor;
      j["loss_factor_frequency_hz"] = m.lossFactorFrequencyHz;
    }
    out["materials"].push_back(j);
  }

  out["sections"] = OrderedJson::array();
  for (const auto& s : rotor.sections)
  {
    OrderedJson j;
    j["length_m"] = s.lengthM;
    // A tapered section (outer or bore) is written with start and end values for both.
    const bool taper =
      s.outerDiameterStartM != s.outerDiameterEndM || s.innerDiameterStartM != s.innerDiameterEndM;
    putDiameter(j, "outer_diameter", s.outerDiameterStartM, s.outerDiameterEndM, taper);
    putDiameter(j, "inner_diameter", s.innerDiameterStartM, s.innerDiameterEndM, taper);
    j["material"] = s.material;
    out["sections"].push_back(j);
  }

  out["disks"] = OrderedJson::array();
  for (const auto& d : rotor.disks)
  {
    OrderedJson j;
    j["name"] = d.name;
    j["position_m"] = d.positionM;
    if (d.geometry)
    {
      OrderedJson g;
      g["width_m"] = d.geometry->widthM;
      g["outer_diameter_m"] = d.geometry->outerDiameterM;
      g["bore_diameter_m"] = d.geometry->boreDiameterM;
      g["material"] = d.geometry->material;
      j["geometry"] = g;
    }
    else
    {
      j["mass_kg"] = d.massKg;
      j["polar_inertia_kg_m2"] = d.polarInertiaKgM2;
      j["diametral_inertia_kg_m2"] = d.diametralInertiaKgM2;
    }
    out["disks"].push_back(j);
  }

  out["bearings"] = OrderedJson::array();
  for (const auto& b : rotor.bearings)
  {
    OrderedJson j;
    j["name"] = b.name;
    j["position_m"] = b.positionM;
    coefficientsJson(b, j);
    out["bearings"].push_back(j);
  }

  out["probes"] = OrderedJson::array();
  for (const auto& p : rotor.probes)
    out["probes"].push_back(OrderedJson{
      { "name", p.name }, { "position_m", p.positionM }, { "angle_deg", p.angleDeg } });

  out["unbalances"] = OrderedJson::array();
  for (const auto& u : rotor.unbalances)
    out["unbalances"].push_back(OrderedJson{ { "name", u.name },
                                             { "position_m", u.positionM },
                                             { "magnitude_kg_m", u.magnitudeKgM },
                                             { "phase_deg", u.phaseDeg } });

  if (rotor.drive)
  {
    const Drive& d = *rotor.drive;
    out["drive"] = OrderedJson{ { "motor_inertia_kg_m2", d.motorInertiaKgM2 },
                                { "coupling_inertia_kg_m2", d.couplingInertiaKgM2 },
                                { "coupling_stiffness_n_m_per_rad", d.couplingStiffnessNmPerRad },
                                { "coupling_damping_n_m_s_per_rad", d.couplingDampingNmsPerRad },
                                { "coupling_position_m", d.couplingPositionM } };
  }
  if (!measurements.empty())
  {
    out["measurements"] = OrderedJson::array();
    for (const auto& m : measurements)
    {
      OrderedJson j;
      if (!m.name.empty())
        j["name"] = m.name;
      j["vectors"] = m.vectorsPath;
      if (!m.mapping.empty())
        j["mapping"] = m.mapping;
      if (!m.runPrefix.empty())
        j["run_prefix"] = m.runPrefix;
      if (!m.runout1x.empty())
      {
        j["runout_1x"] = OrderedJson::array();
        for (const auto& r : m.runout1x)
          j["runout_1x"].push_back(OrderedJson{ { "probe", r.probe },
                                                { "amplitude_m", r.amplitudeM },
                                                { "phase_lag_deg", r.phaseLagDeg } });
      }
      out["measurements"].push_back(j);
    }
  }
  rejectNonFinite(out, "");
  return out.dump(2) + "\n";
}

void writeModelFile(const Rotor& rotor,
                    const std::string& path,
                    const std::vector<MeasurementReference>& measurements)
{
  writeFileAtomically(path, writeModelJson(rotor, measurements));
}

} // namespace rotortwin::model
