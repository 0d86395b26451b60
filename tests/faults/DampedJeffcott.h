#pragma once
/// A Jeffcott rotor with damped, flexible supports, for the time-domain fault tests: a 0.5 m,
/// 10 mm steel shaft of negligible mass (density 1 kg/m3), a 1 kg disk of negligible inertia
/// at mid-span, two bearings at the ends with k = 2e5 N/m and c = 500 N s/m in x and y, probes
/// X and Y at the disk. Closed forms (simply supported Timoshenko beam, centre load F):
///     deflection at the disk = F (L^3 / (48 E I) + L / (4 kappa G A) + 1 / (2 k_b))
/// (bending, shear, and the mean of the two bearings' F / 2 / k_b), first critical speed about
/// sqrt(k_eq / m) with k_eq = 1 / (that flexibility).
#include "model/Rotor.h"

#include <cmath>

namespace rotortwin::test
{

struct DampedJeffcott
{
  static constexpr double kLengthM = 0.5;
  static constexpr double kDiameterM = 0.01;
  static constexpr double kE = 200e9;
  static constexpr double kNu = 0.3;
  static constexpr double kBearingK = 2e5;
  static constexpr double kBearingC = 500.0;
  static constexpr double kDiskKg = 1.0;

  static model::Rotor rotor(double maxElementLengthM = 0.0125)
  {
    model::Rotor r;
    r.name = "damped Jeffcott";
    r.materials.push_back({ "light steel", kE, kE / (2.0 * (1.0 + kNu)), 1.0 });
    r.sections.push_back({ kLengthM, kDiameterM, kDiameterM, 0.0, 0.0, "light steel" });
    r.disks.push_back({ "disk", 0.5 * kLengthM, kDiskKg, 1e-7, 1e-7, std::nullopt });
    model::BearingCoefficients c;
    c.kxxNPerM = c.kyyNPerM = kBearingK;
    c.cxxNsPerM = c.cyyNsPerM = kBearingC;
    r.bearings.push_back({ "A", 0.0, {}, { c } });
    r.bearings.push_back({ "B", kLengthM, {}, { c } });
    r.probes.push_back({ "X", 0.5 * kLengthM, 0.0 });
    r.probes.push_back({ "Y", 0.5 * kLengthM, 90.0 });
    r.maxElementLengthM = maxElementLengthM;
    return r;
  }

  /// Static flexibility at the disk for a load at the disk [m/N].
  static double flexibilityMPerN()
  {
    const double pi = 3.14159265358979323846;
    const double I = pi * std::pow(kDiameterM, 4) / 64.0;
    const double A = pi * kDiameterM * kDiameterM / 4.0;
    const double G = kE / (2.0 * (1.0 + kNu));
    const double kappa = 6.0 * (1.0 + kNu) / (7.0 + 6.0 * kNu); // Cowper, solid circle
    return std::pow(kLengthM, 3) / (48.0 * kE * I) + kLengthM / (4.0 * kappa * G * A) +
           1.0 / (2.0 * kBearingK);
  }
};

} // namespace rotortwin::test
