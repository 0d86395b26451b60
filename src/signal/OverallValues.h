#pragma once
/// Overall (broadband) values of a signal and conversion between displacement, velocity and
/// acceleration over a stated band.

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rotortwin::signal
{

/// Statistics about the mean: peak = max |x - mean|, peakToPeak = max - min,
/// rms = sqrt(mean((x - mean)^2)), crestFactor = peak / rms, kurtosis = m4 / m2^2 (3 for
/// Gaussian noise, 1.5 for a sinusoid; not the excess kurtosis).
struct OverallValues
{
  double mean = 0.0;
  double peak = 0.0;
  double peakToPeak = 0.0;
  double rms = 0.0;
  double crestFactor = 0.0;
  double kurtosis = 0.0;
};

/// Throws std::invalid_argument for an empty or non-finite signal.
OverallValues overallValues(std::span<const double> x);

enum class Quantity
{
  Displacement,
  Velocity,
  Acceleration
};

std::string toString(Quantity q);

/// Differentiate or integrate x (in SI: m, m/s or m/s^2) from one quantity to another in the
/// frequency domain, keeping only [bandLowHz, bandHighHz]: X(f) (i 2 pi f)^k, k = +1 per
/// differentiation, -1 per integration, zero outside the band (a brick-wall band-pass; the
/// band must exclude 0 Hz when integrating). The record is treated as periodic (mean removed,
/// no padding): exact for sinusoids that complete whole cycles in the record, with leakage
/// otherwise (window or trim the record to whole cycles of the lowest line that matters).
std::vector<double> convertQuantity(std::span<const double> x,
                                    double sampleRateHz,
                                    Quantity from,
                                    Quantity to,
                                    double bandLowHz,
                                    double bandHighHz);

/// What a unit text measures and the factor to SI, from the one unit table of
/// core/Conventions.h (unitScale): "m", "mm", "um", "mil" (displacement), "m/s", "mm/s", "in/s"
/// (velocity), "m/s^2", "m/s2", "g" (acceleration, g = 9.80665 m/s^2). A trailing scaling
/// suffix ("pk", "pp", "rms") does not change the factor. Empty for units that are not a motion
/// (volts, newtons) or unknown.
struct QuantityUnit
{
  Quantity quantity = Quantity::Displacement;
  double toSi = 1.0;
};
std::optional<QuantityUnit> quantityOfUnit(const std::string& unit);

/// RMS velocity in mm/s over [bandLowHz, bandHighHz] (ISO 10816 / 20816: 10-1000 Hz) of a
/// signal in `unit` (any unit quantityOfUnit knows). Throws std::invalid_argument for an
/// unknown unit.
double rmsVelocityMmPerS(std::span<const double> x,
                         double sampleRateHz,
                         const std::string& unit,
                         double bandLowHz = 10.0,
                         double bandHighHz = 1000.0);

} // namespace rotortwin::signal
