#pragma once
/// Conventions every RotorTwin layer shares, in one header below all of them (docs/architecture.md,
/// "Conventions every layer shares"). Header-only, the C++ standard library only: model, signal,
/// sim, io, twin, the views, the workbench and both mains include it, so a speed, a phase or a
/// unit means the same in the CLI and the GUI.
///
/// Synchronous vectors (Bently Nevada convention): a component r(t) = A cos(n Omega t - phi) with
/// t = 0 at the keyphasor pulse, A zero-to-peak and phi the phase LAG in degrees 0..360 (the
/// angle from the pulse to the next positive peak of the component, in degrees of the nx cycle).
/// Its phasor is P = A e^{-i phi}, so r(t) = Re(P e^{i n Omega t}). Model and measurement use
/// the same phasor, so they compare directly.
///
/// Differences between a measurement and the model (compare panel, residual monitor, reports,
/// CLI): measured minus model, the residual convention of estimation (observation minus
/// prediction). A positive phase difference means the rig lags the model.

#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace rotortwin
{

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Speeds and angles

/// Spin speed: rpm to rad/s (Omega = 2 pi n / 60).
constexpr double radPerSFromRpm(double speedRpm) noexcept
{
  return speedRpm * (kPi / 30.0);
}

/// Spin speed: rad/s to rpm.
constexpr double rpmFromRadPerS(double omegaRadPerS) noexcept
{
  return omegaRadPerS * (30.0 / kPi);
}

/// Shaft (1x) frequency in Hz of a speed in rpm.
constexpr double hzFromRpm(double speedRpm) noexcept
{
  return speedRpm / 60.0;
}

constexpr double radFromDeg(double deg) noexcept
{
  return deg * (kPi / 180.0);
}

constexpr double degFromRad(double rad) noexcept
{
  return rad * (180.0 / kPi);
}

/// An angle in degrees wrapped into [0, 360).
inline double wrapDeg360(double deg)
{
  double d = std::fmod(deg, 360.0);
  if (d < 0.0)
    d += 360.0;
  // fmod of a tiny negative angle plus 360 rounds to 360 itself.
  return d >= 360.0 ? 0.0 : d;
}

/// An angle in degrees wrapped into (-180, 180]: the signed difference of two angles.
inline double wrapDeg180(double deg)
{
  double d = wrapDeg360(deg);
  return d > 180.0 ? d - 360.0 : d;
}

// ---------------------------------------------------------------------------------------------
// Synchronous vectors (Bently convention, see the top of this file)

/// Phase lag phi in degrees [0, 360) of a phasor P = A e^{-i phi}; 0 for P = 0.
inline double phaseLagDeg(std::complex<double> phasor)
{
  return wrapDeg360(-std::arg(phasor) * (180.0 / kPi));
}

/// The phasor P = A e^{-i phi} of an amplitude A (zero-to-peak) and a phase lag phi [deg].
inline std::complex<double> phasorFromLag(double amplitude, double phaseLagDeg)
{
  return std::polar(amplitude, -phaseLagDeg * (kPi / 180.0));
}

/// Measured minus model phase lag [deg] in (-180, 180] (the convention at the top of this file).
inline double phaseDifferenceDeg(double measuredLagDeg, double modelLagDeg)
{
  return wrapDeg180(measuredLagDeg - modelLagDeg);
}

/// Measured minus model phase lag [deg] in (-180, 180] of two phasors: with P = A e^{-i phi},
/// arg(P_measured conj(P_model)) = -(phi_measured - phi_model), already in (-pi, pi].
inline double phaseDifferenceDeg(std::complex<double> measured, std::complex<double> model)
{
  double d = -std::arg(measured * std::conj(model)) * (180.0 / kPi);
  if (d <= -180.0)
    d += 360.0;
  return d;
}

// ---------------------------------------------------------------------------------------------
// Units: the one table of channel units

/// What a channel unit measures.
enum class PhysicalQuantity
{
  Displacement, ///< SI unit m
  Velocity,     ///< m/s
  Acceleration, ///< m/s^2
  Force,        ///< N
  Voltage,      ///< V: a transducer's raw output, not a length
  Charge        ///< pC: a charge amplifier's input, not converted
};

/// How an amplitude is stated, from a suffix after the unit ("um pp", "mm/s rms").
/// A waveform sample carries no suffix: it is an instantaneous value. "pk" is zero-to-peak,
/// "pp" (also "pk-pk", "p-p") is peak-to-peak = 2 x zero-to-peak, "rms" is root-mean-square
/// (zero-to-peak / sqrt 2 for one sinusoidal component).
enum class AmplitudeScaling
{
  Instantaneous,
  ZeroToPeak,
  PeakToPeak,
  Rms
};

/// A unit read from the table: its quantity, the factor to its SI unit and the amplitude
/// scaling suffix it carried. value_SI = value * toSi (the scaling is not applied: a peak-to-peak
/// value stays peak-to-peak; see zeroToPeakFactor).
struct UnitScale
{
  PhysicalQuantity quantity = PhysicalQuantity::Displacement;
  double toSi = 1.0;
  AmplitudeScaling scaling = AmplitudeScaling::Instantaneous;
};

/// The SI unit text of a quantity ("m", "m/s", "m/s^2", "N", "V", "pC").
inline const char* siUnitOf(PhysicalQuantity q)
{
  switch (q)
  {
    case PhysicalQuantity::Displacement:
      return "m";
    case PhysicalQuantity::Velocity:
      return "m/s";
    case PhysicalQuantity::Acceleration:
      return "m/s^2";
    case PhysicalQuantity::Force:
      return "N";
    case PhysicalQuantity::Voltage:
      return "V";
    case PhysicalQuantity::Charge:
      return "pC";
  }
  return "";
}

/// Factor from a value stated with `scaling` to zero-to-peak, for one sinusoidal component:
/// 1 (pk, or an instantaneous sample), 1/2 (pp), sqrt 2 (rms).
inline double zeroToPeakFactor(AmplitudeScaling scaling)
{
  switch (scaling)
  {
    case AmplitudeScaling::PeakToPeak:
      return 0.5;
    case AmplitudeScaling::Rms:
      return std::numbers::sqrt2;
    default:
      return 1.0;
  }
}

namespace detail
{
struct UnitEntry
{
  std::string_view name;
  PhysicalQuantity quantity;
  double toSi;
};

/// The table. Displacement: m, mm, um (also µm in either code point, micron), mil (0.001 in =
/// 25.4 um, also mils). Velocity: m/s, mm/s, in/s (ips). Acceleration: m/s^2 (m/s2, m/s²),
/// g (standard gravity 9.80665 m/s^2). Force: N, kN, lbf. Voltage: V, mV, uV. Charge: pC.
/// A volt is never a length here: a probe in V becomes a displacement only through its
/// sensitivity (a channel map, e.g. 7.874 V/mm for a Bently Nevada 3300 8 mm probe, or the
/// import panel's scale), never through a sensitivity assumed on the side.
inline constexpr UnitEntry kUnits[] = {
  { "m", PhysicalQuantity::Displacement, 1.0 },
  { "mm", PhysicalQuantity::Displacement, 1e-3 },
  { "um", PhysicalQuantity::Displacement, 1e-6 },
  { "\xc2\xb5m", PhysicalQuantity::Displacement, 1e-6 }, // micro sign U+00B5
  { "\xce\xbcm", PhysicalQuantity::Displacement, 1e-6 }, // Greek mu U+03BC
  { "micron", PhysicalQuantity::Displacement, 1e-6 },
  { "mil", PhysicalQuantity::Displacement, 25.4e-6 },
  { "mils", PhysicalQuantity::Displacement, 25.4e-6 },
  { "m/s", PhysicalQuantity::Velocity, 1.0 },
  { "mm/s", PhysicalQuantity::Velocity, 1e-3 },
  { "in/s", PhysicalQuantity::Velocity, 25.4e-3 },
  { "ips", PhysicalQuantity::Velocity, 25.4e-3 },
  { "m/s^2", PhysicalQuantity::Acceleration, 1.0 },
  { "m/s2", PhysicalQuantity::Acceleration, 1.0 },
  { "m/s\xc2\xb2", PhysicalQuantity::Acceleration, 1.0 },
  { "g", PhysicalQuantity::Acceleration, 9.80665 },
  { "N", PhysicalQuantity::Force, 1.0 },
  { "kN", PhysicalQuantity::Force, 1e3 },
  { "lbf", PhysicalQuantity::Force, 4.4482216152605 },
  { "V", PhysicalQuantity::Voltage, 1.0 },
  { "mV", PhysicalQuantity::Voltage, 1e-3 },
  { "uV", PhysicalQuantity::Voltage, 1e-6 },
  { "pC", PhysicalQuantity::Charge, 1.0 },
};

inline bool endsWith(std::string_view s, std::string_view suffix)
{
  return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
} // namespace detail

/// The unit `unitText` from the one table: blanks are ignored, one pair of enclosing
/// parentheses is dropped ("(m/s^2)"), a trailing "pk", "pp", "pk-pk", "p-p" or "rms" is read as
/// the amplitude scaling. Case matters (mm is not Mm). Empty for a unit the table lacks.
inline std::optional<UnitScale> unitScale(std::string_view unitText)
{
  std::string u;
  for (char c : unitText)
    if (c != ' ' && c != '\t')
      u += c;
  UnitScale out;
  struct Suffix
  {
    std::string_view text;
    AmplitudeScaling scaling;
  };
  for (const Suffix& s : { Suffix{ "pk-pk", AmplitudeScaling::PeakToPeak },
                           Suffix{ "p-p", AmplitudeScaling::PeakToPeak },
                           Suffix{ "pp", AmplitudeScaling::PeakToPeak },
                           Suffix{ "pk", AmplitudeScaling::ZeroToPeak },
                           Suffix{ "rms", AmplitudeScaling::Rms } })
    if (detail::endsWith(u, s.text))
    {
      u.resize(u.size() - s.text.size());
      out.scaling = s.scaling;
      break;
    }
  if (u.size() > 2 && u.front() == '(' && u.back() == ')')
    u = u.substr(1, u.size() - 2);
  for (const auto& e : detail::kUnits)
    if (u == e.name)
    {
      out.quantity = e.quantity;
      out.toSi = e.toSi;
      return out;
    }
  return std::nullopt;
}

/// Metres per unit of a displacement unit (m, mm, um, mil, ...; a scaling suffix is allowed
/// and not applied); empty for anything that is not a length, volts included.
inline std::optional<double> metresPerUnit(std::string_view unitText)
{
  const auto u = unitScale(unitText);
  if (!u || u->quantity != PhysicalQuantity::Displacement)
    return std::nullopt;
  return u->toSi;
}

/// The sentence every front end shows for a channel whose unit is not a length, in the user's
/// words: what the unit is and how to make it one.
inline std::string notALengthText(const std::string& channel, const std::string& unit)
{
  const auto u = unitScale(unit);
  std::string text =
    "channel '" + channel + "' is in '" + unit + "', not a length (m, mm, um, mil)";
  if (u && u->quantity == PhysicalQuantity::Voltage)
    text += ": give the probe's sensitivity in a channel map or the import's scale (e.g. 7.874 "
            "V/mm for a Bently Nevada 3300 8 mm probe)";
  return text;
}

} // namespace rotortwin
