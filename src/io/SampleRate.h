#pragma once
/// The one rule every reader applies to a sample rate (or sample interval) that a file states
/// or implies: a rate must be a finite, positive number of hertz between 1e-6 Hz (one sample
/// in 11.6 days) and 1e10 Hz (10 GS/s, beyond any rig or oscilloscope export). Anything else
/// is a damaged or misread field, never a rate to compute with.

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace rotortwin::io
{

constexpr double kMinPlausibleSampleRateHz = 1e-6;
constexpr double kMaxPlausibleSampleRateHz = 1e10;

/// The number as a person reads it ("12000", "1e+300", "nan").
inline std::string rateText(double value)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

/// Why `rateHz` cannot be a sample rate, in the user's words ("is not a finite number", ...),
/// or nullopt when it can.
inline std::optional<std::string> implausibleSampleRate(double rateHz)
{
  if (!std::isfinite(rateHz))
    return std::string("is not a finite number");
  if (!(rateHz > 0.0))
    return std::string("is not positive");
  if (rateHz > kMaxPlausibleSampleRateHz)
    return std::string("is above 1e10 Hz, beyond any recording");
  if (rateHz < kMinPlausibleSampleRateHz)
    return std::string("is below 1e-6 Hz (one sample in 11.6 days)");
  return std::nullopt;
}

/// The same for a sample interval (seconds per sample), e.g. LabVIEW's Delta_X or UFF's
/// abscissa increment.
inline std::optional<std::string> implausibleSampleInterval(double intervalS)
{
  if (!std::isfinite(intervalS))
    return std::string("is not a finite number");
  if (!(intervalS > 0.0))
    return std::string("is not positive");
  if (auto why = implausibleSampleRate(1.0 / intervalS))
    return "gives a sample rate of " + rateText(1.0 / intervalS) + " Hz, which " + *why;
  return std::nullopt;
}

} // namespace rotortwin::io
