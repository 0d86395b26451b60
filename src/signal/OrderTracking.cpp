#include "signal/OrderTracking.h"
#include "core/Conventions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotortwin::signal
{

std::complex<double> SynchronousVector::phasor() const
{
  return phasorFromLag(amplitude, phaseLagDeg);
}

double phaseLagDegOf(std::complex<double> p)
{
  return rotortwin::phaseLagDeg(p);
}

SynchronousVector SynchronousVector::fromPhasor(int order, std::complex<double> p)
{
  SynchronousVector v;
  v.order = order;
  v.amplitude = std::abs(p);
  v.phaseLagDeg = phaseLagDegOf(p);
  return v;
}

SynchronousSignal resampleSynchronous(std::span<const double> x,
                                      double fs,
                                      const KeyphasorPulses& pulses,
                                      std::size_t samplesPerRevolution,
                                      double startOffsetS)
{
  if (!(fs > 0.0))
    throw std::invalid_argument("synchronous resampling: sample rate must be positive");
  if (samplesPerRevolution < 4)
    throw std::invalid_argument("synchronous resampling: need at least 4 samples per revolution");
  if (x.size() < 2)
    throw std::invalid_argument("synchronous resampling: signal too short");
  SynchronousSignal out;
  out.samplesPerRevolution = samplesPerRevolution;
  const std::size_t step = static_cast<std::size_t>(std::max(1, pulses.pulsesPerRevolution));
  const auto& t = pulses.timesS;
  const double lastSample = static_cast<double>(x.size() - 1);
  const double m = static_cast<double>(samplesPerRevolution);
  out.values.reserve((t.size() / step + 1) * samplesPerRevolution);
  for (std::size_t p = 0; p + step < t.size(); p += step)
  {
    const double t0 = t[p] - startOffsetS;
    const double t1 = t[p + step] - startOffsetS;
    if (!(t1 > t0) || t0 < 0.0 || t1 * fs > lastSample)
      continue;
    out.revolutionStartS.push_back(t[p]);
    out.revolutionSpeedRpm.push_back(60.0 / (t1 - t0));
    const double period = t1 - t0;
    for (std::size_t k = 0; k < samplesPerRevolution; ++k)
    {
      const double pos = (t0 + period * static_cast<double>(k) / m) * fs;
      const auto i = static_cast<std::size_t>(pos);
      const double f = pos - static_cast<double>(i);
      const double v = i + 1 < x.size() ? x[i] + f * (x[i + 1] - x[i]) : x[i];
      out.values.push_back(v);
    }
  }
  if (out.revolutions() == 0)
    throw std::invalid_argument("synchronous resampling: no complete revolution in the record");
  return out;
}

std::size_t VectorTrack::indexOf(int order) const
{
  const auto it = std::find(orders.begin(), orders.end(), order);
  if (it == orders.end())
    throw std::invalid_argument("vector track holds no order " + std::to_string(order));
  return static_cast<std::size_t>(it - orders.begin());
}

SynchronousVector VectorTrack::mean(int order, std::size_t first, std::size_t count) const
{
  const auto& p = phasors[indexOf(order)];
  if (first >= p.size())
    throw std::invalid_argument("vector track: revolution range is empty");
  const std::size_t last = count == 0 ? p.size() : std::min(p.size(), first + count);
  std::complex<double> s(0.0, 0.0);
  for (std::size_t r = first; r < last; ++r)
    s += p[r];
  return SynchronousVector::fromPhasor(order, s / static_cast<double>(last - first));
}

double VectorTrack::amplitudeSpread(int order) const
{
  const auto& p = phasors[indexOf(order)];
  if (p.size() < 2)
    return 0.0;
  double mean = 0.0, sq = 0.0;
  for (const auto& v : p)
    mean += std::abs(v);
  mean /= static_cast<double>(p.size());
  for (const auto& v : p)
    sq += (std::abs(v) - mean) * (std::abs(v) - mean);
  return std::sqrt(sq / static_cast<double>(p.size() - 1));
}

double VectorTrack::phaseSpreadDeg(int order) const
{
  const auto& p = phasors[indexOf(order)];
  if (p.empty())
    return 0.0;
  std::complex<double> s(0.0, 0.0);
  for (const auto& v : p)
    if (std::abs(v) > 0.0)
      s += v / std::abs(v);
  const double r = std::min(1.0, std::abs(s) / static_cast<double>(p.size()));
  // Circular standard deviation sqrt(-2 ln R).
  return r > 0.0 ? std::sqrt(-2.0 * std::log(r)) * 180.0 / std::numbers::pi : 180.0;
}

VectorTrack trackVectors(const SynchronousSignal& signal,
                         std::span<const int> orders,
                         const std::string& unit)
{
  const std::size_t m = signal.samplesPerRevolution;
  VectorTrack track;
  track.unit = unit;
  track.timeS = signal.revolutionStartS;
  track.speedRpm = signal.revolutionSpeedRpm;
  for (int n : orders)
  {
    if (n < 1 || 2 * static_cast<std::size_t>(n) >= m)
      throw std::invalid_argument("vector track: order " + std::to_string(n) +
                                  " must be >= 1 and below half the samples per revolution (" +
                                  std::to_string(m) + ")");
    track.orders.push_back(n);
  }
  // e^{-i n theta_k} for each order, theta_k = 2 pi k / m.
  std::vector<std::vector<std::complex<double>>> kernels;
  for (int n : track.orders)
  {
    std::vector<std::complex<double>> kern(m);
    for (std::size_t k = 0; k < m; ++k)
      kern[k] = std::polar(2.0 / static_cast<double>(m),
                           -2.0 * std::numbers::pi * static_cast<double>(n) *
                             static_cast<double>(k) / static_cast<double>(m));
    kernels.push_back(std::move(kern));
  }
  track.phasors.assign(track.orders.size(), {});
  for (std::size_t r = 0; r < signal.revolutions(); ++r)
  {
    const double* v = signal.values.data() + r * m;
    for (std::size_t i = 0; i < track.orders.size(); ++i)
    {
      std::complex<double> s(0.0, 0.0);
      const auto& kern = kernels[i];
      for (std::size_t k = 0; k < m; ++k)
        s += v[k] * kern[k];
      track.phasors[i].push_back(s);
    }
  }
  return track;
}

VectorTrack compensateRunout(const VectorTrack& track, std::span<const std::complex<double>> runout)
{
  if (runout.size() != track.orders.size())
    throw std::invalid_argument("runout compensation: " + std::to_string(runout.size()) +
                                " runout vectors for " + std::to_string(track.orders.size()) +
                                " orders");
  VectorTrack out = track;
  for (std::size_t i = 0; i < out.phasors.size(); ++i)
    for (auto& p : out.phasors[i])
      p -= runout[i];
  return out;
}

std::vector<std::complex<double>> slowRollRunout(const VectorTrack& track, double maxRpm)
{
  std::vector<std::complex<double>> runout(track.orders.size(), { 0.0, 0.0 });
  std::size_t count = 0;
  for (std::size_t r = 0; r < track.revolutions(); ++r)
  {
    if (track.speedRpm[r] > maxRpm)
      continue;
    ++count;
    for (std::size_t i = 0; i < track.orders.size(); ++i)
      runout[i] += track.phasors[i][r];
  }
  if (count == 0)
    throw std::invalid_argument("slow-roll runout: no revolution at or below " +
                                std::to_string(maxRpm) + " rpm");
  for (auto& v : runout)
    v /= static_cast<double>(count);
  return runout;
}

Spectrum orderSpectrum(const SynchronousSignal& signal,
                       std::size_t revolutionsPerBlock,
                       const SpectrumOptions& options,
                       const std::string& unit)
{
  if (revolutionsPerBlock < 1 || revolutionsPerBlock > signal.revolutions())
    throw std::invalid_argument("order spectrum: " + std::to_string(revolutionsPerBlock) +
                                " revolutions per block, the signal has " +
                                std::to_string(signal.revolutions()));
  SpectrumOptions o = options;
  o.segmentLength = revolutionsPerBlock * signal.samplesPerRevolution;
  o.averages = 1;
  // "Sample rate" = samples per revolution, so the axis comes out in orders.
  return amplitudeSpectrum(
    signal.values, static_cast<double>(signal.samplesPerRevolution), o, unit);
}

} // namespace rotortwin::signal
