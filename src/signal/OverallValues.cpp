#include "signal/OverallValues.h"
#include "core/Conventions.h"

#include "signal/Fft.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace rotortwin::signal
{

OverallValues overallValues(std::span<const double> x)
{
  if (x.empty())
    throw std::invalid_argument("overall values: empty signal");
  OverallValues v;
  double lo = x[0], hi = x[0], sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    if (!std::isfinite(x[i]))
      throw std::invalid_argument("overall values: sample " + std::to_string(i) + " is not finite");
    lo = std::min(lo, x[i]);
    hi = std::max(hi, x[i]);
    sum += x[i];
  }
  const double n = static_cast<double>(x.size());
  v.mean = sum / n;
  double m2 = 0.0, m4 = 0.0;
  for (double s : x)
  {
    const double d = s - v.mean;
    m2 += d * d;
    m4 += d * d * d * d;
  }
  m2 /= n;
  m4 /= n;
  v.peakToPeak = hi - lo;
  v.peak = std::max(hi - v.mean, v.mean - lo);
  v.rms = std::sqrt(m2);
  v.crestFactor = v.rms > 0.0 ? v.peak / v.rms : 0.0;
  v.kurtosis = m2 > 0.0 ? m4 / (m2 * m2) : 0.0;
  return v;
}

std::string toString(Quantity q)
{
  switch (q)
  {
    case Quantity::Displacement:
      return "displacement";
    case Quantity::Velocity:
      return "velocity";
    case Quantity::Acceleration:
      return "acceleration";
  }
  return "displacement";
}

std::vector<double> convertQuantity(std::span<const double> x,
                                    double fs,
                                    Quantity from,
                                    Quantity to,
                                    double lo,
                                    double hi)
{
  if (x.size() < 4)
    throw std::invalid_argument("quantity conversion: signal too short");
  if (!(fs > 0.0))
    throw std::invalid_argument("quantity conversion: sample rate must be positive");
  if (!(lo >= 0.0 && hi > lo))
    throw std::invalid_argument("quantity conversion: band [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "] Hz is empty");
  const int k = static_cast<int>(to) - static_cast<int>(from); // differentiations
  if (k < 0 && lo <= 0.0)
    throw std::invalid_argument("quantity conversion: integration needs a band above 0 Hz");
  const std::size_t n = x.size();
  // No padding: it would break the periodicity the method relies on (FFTW takes any length).
  const std::size_t nfft = n;
  double mean = 0.0;
  for (double v : x)
  {
    if (!std::isfinite(v))
      throw std::invalid_argument("quantity conversion: non-finite sample");
    mean += v;
  }
  mean /= static_cast<double>(n);
  std::vector<double> buf(nfft, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    buf[i] = x[i] - mean;
  std::vector<std::complex<double>> spec;
  realFft(buf.data(), nfft, spec);
  const double df = fs / static_cast<double>(nfft);
  for (std::size_t b = 0; b < spec.size(); ++b)
  {
    const double f = static_cast<double>(b) * df;
    if (f < lo || f > hi || b == 0)
    {
      spec[b] = 0.0;
      continue;
    }
    const std::complex<double> iw(0.0, 2.0 * std::numbers::pi * f);
    spec[b] *= std::pow(iw, k);
    // A Nyquist bin must stay real for a real signal.
    if (nfft % 2 == 0 && b == nfft / 2)
      spec[b] = spec[b].real();
  }
  std::vector<double> out = inverseRealFft(spec, nfft);
  out.resize(n);
  return out;
}

std::optional<QuantityUnit> quantityOfUnit(const std::string& unitText)
{
  // The one unit table (core/Conventions.h); a scaling suffix ("pk", "pp", "rms") that spectra
  // add does not change the factor.
  const auto u = unitScale(unitText);
  if (!u)
    return std::nullopt;
  switch (u->quantity)
  {
    case PhysicalQuantity::Displacement:
      return QuantityUnit{ Quantity::Displacement, u->toSi };
    case PhysicalQuantity::Velocity:
      return QuantityUnit{ Quantity::Velocity, u->toSi };
    case PhysicalQuantity::Acceleration:
      return QuantityUnit{ Quantity::Acceleration, u->toSi };
    default:
      return std::nullopt; // force, voltage, charge: not a motion
  }
}

double rmsVelocityMmPerS(std::span<const double> x,
                         double fs,
                         const std::string& unit,
                         double lo,
                         double hi)
{
  const auto q = quantityOfUnit(unit);
  if (!q)
    throw std::invalid_argument("RMS velocity: unit '" + unit +
                                "' is not a displacement, velocity or acceleration unit");
  std::vector<double> si(x.begin(), x.end());
  for (auto& v : si)
    v *= q->toSi;
  const std::vector<double> v = convertQuantity(si, fs, q->quantity, Quantity::Velocity, lo, hi);
  double s = 0.0;
  for (double e : v)
    s += e * e;
  return 1e3 * std::sqrt(s / static_cast<double>(v.size()));
}

} // namespace rotortwin::signal
