#include "twin/RunSignals.h"

#include "signal/Orbit.h"
#include "signal/OrderTracking.h"
#include "signal/SpectrumMap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace rotortwin::twin
{
namespace
{
RunOrbit runOrbitOf(const signal::Orbit& o, const std::string& name, const std::string& group)
{
  return { name, group, o.order > 0, o.x, o.y, o.keyphasorIndices };
}
} // namespace

std::string stationLabel(const ProbeStation& station)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "z = %.3f m", station.positionM);
  return buffer;
}

std::vector<RunOrbit> stationOrbits(const ProbeStation& station,
                                    std::span<const double> first,
                                    std::span<const double> second,
                                    double sampleRateHz,
                                    const signal::KeyphasorPulses* pulses,
                                    const std::string& name,
                                    std::size_t revolutions)
{
  std::vector<RunOrbit> out;
  const signal::OrthogonalSignals xy = signal::toOrthogonal(first, second, station.angles);
  const std::size_t n = xy.x.size();
  if (n < 2)
    return out;
  const std::string group = stationLabel(station);
  const bool tracked = pulses && pulses->timesS.size() >= 2 && revolutions > 0;
  if (!tracked)
  {
    const auto count = std::min<std::size_t>(n, static_cast<std::size_t>(0.25 * sampleRateHz) + 1);
    out.push_back(runOrbitOf(signal::rawOrbit(xy.x, xy.y, nullptr, n - count, count), name, group));
    return out;
  }
  // Whole revolutions inside the record: the last `revolutions` of them.
  const std::size_t pulseCount = pulses->timesS.size();
  const std::size_t revs = std::min(revolutions, pulseCount - 1);
  const double tStart = pulses->timesS[pulseCount - 1 - revs];
  const double tEnd = pulses->timesS[pulseCount - 1];
  const auto firstSample = static_cast<std::size_t>(std::floor(tStart * sampleRateHz));
  const auto lastSample = std::min(n - 1, static_cast<std::size_t>(std::ceil(tEnd * sampleRateHz)));
  if (firstSample < lastSample)
    out.push_back(
      runOrbitOf(signal::rawOrbit(xy.x, xy.y, pulses, firstSample, lastSample - firstSample + 1),
                 name,
                 group));
  const std::array<int, 1> orders = { 1 };
  const auto trackX =
    signal::trackVectors(signal::resampleSynchronous(xy.x, sampleRateHz, *pulses, 64), orders);
  const auto trackY =
    signal::trackVectors(signal::resampleSynchronous(xy.y, sampleRateHz, *pulses, 64), orders);
  const std::size_t r = std::min(trackX.revolutions(), trackY.revolutions());
  if (r > 0)
  {
    const std::size_t k = std::min(revs, r);
    const auto px = trackX.mean(1, r - k, k).phasor();
    const auto py = trackY.mean(1, r - k, k).phasor();
    signal::Orbit o = signal::filteredOrbit(px, py, 1, 128);
    // Close the ellipse for drawing.
    o.x.push_back(o.x.front());
    o.y.push_back(o.y.front());
    out.push_back(runOrbitOf(o, name, group));
  }
  return out;
}

signal::KeyphasorPulses pulsesFromShaftSpeed(std::span<const double> speed, double sampleRateHz)
{
  signal::KeyphasorPulses p;
  p.sampleRateHz = sampleRateHz;
  p.pulsesPerRevolution = 1;
  p.polarity = signal::PulsePolarity::NegativeGoing;
  if (speed.size() < 2 || !(sampleRateHz > 0.0))
    return p;
  const double h = 1.0 / sampleRateHz;
  const double turn = 2.0 * std::numbers::pi;
  double angle = 0.0;
  double nextPulse = turn;
  // t = 0 is at shaft angle zero: a pulse there when the shaft turns forwards from the start.
  if (speed[0] > 0.0)
  {
    p.timesS.push_back(0.0);
    p.sampleIndices.push_back(0);
  }
  for (std::size_t k = 1; k < speed.size(); ++k)
  {
    const double before = angle;
    angle += 0.5 * h * (speed[k - 1] + speed[k]);
    while (angle >= nextPulse && angle > before)
    {
      const double f = (nextPulse - before) / (angle - before);
      const double t = (static_cast<double>(k - 1) + f) * h;
      p.timesS.push_back(t);
      p.sampleIndices.push_back(f > 0.0 ? k : k - 1);
      nextPulse += turn;
    }
  }
  return p;
}

RunWaterfall runUpMap(std::span<const double> x,
                      double sampleRateHz,
                      const signal::SpeedProfile* speed,
                      const std::string& name)
{
  RunWaterfall d;
  d.name = name;
  const std::size_t n = x.size();
  if (n < 64 || !(sampleRateHz > 0.0))
    return d;
  std::size_t block = 64;
  while (block * 2 <= static_cast<std::size_t>(0.5 * sampleRateHz) && block * 2 <= n / 8)
    block *= 2;
  signal::SpectrumOptions options;
  options.scaling = signal::AmplitudeScaling::Peak;
  double lo = 0.0, hi = 0.0;
  if (speed && !speed->speedRpm.empty())
  {
    lo = *std::min_element(speed->speedRpm.begin(), speed->speedRpm.end());
    hi = *std::max_element(speed->speedRpm.begin(), speed->speedRpm.end());
  }
  const bool runUp = speed && hi > 0.0 && hi - lo > 0.05 * hi;
  signal::SpectrumMap map;
  if (runUp)
  {
    map = signal::cascade(x, sampleRateHz, block, *speed, (hi - lo) / 50.0, options);
    d.rowTitle = "Speed [rpm]";
    d.rows = map.speedRpm;
  }
  else
  {
    const std::size_t step = std::max(block / 4, (n - block) / 60);
    map = signal::waterfall(x, sampleRateHz, block, step, options, speed);
    d.rowTitle = "Time [s]";
    d.rows = map.timeS;
  }
  d.frequencyHz = map.frequencyHz;
  d.amplitudeM = map.values;
  return d;
}

} // namespace rotortwin::twin
