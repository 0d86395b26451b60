#include "workbench/ProbeStations.h"

#include "twin/ProbeStations.h"

#include "signal/Orbit.h"
#include "signal/OrderTracking.h"
#include "signal/SpectrumMap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace rotortwin::workbench
{
namespace
{
views::OrbitCurve toCurve(const signal::Orbit& o,
                          const QString& name,
                          const QString& group,
                          views::CurveOrigin origin)
{
  views::OrbitCurve c;
  c.name = name;
  c.x = o.x;
  c.y = o.y;
  c.keyphasorIndices = o.keyphasorIndices;
  c.filtered = o.order > 0;
  c.origin = origin;
  c.group = group;
  return c;
}
} // namespace

QString ProbeStation::label() const
{
  return QStringLiteral("z = %1 m").arg(positionM, 0, 'f', 3);
}

std::vector<ProbeStation> probeStations(const model::Rotor& rotor)
{
  // The one pairing rule (twin/ProbeStations.h), with the workbench's label.
  std::vector<ProbeStation> out;
  for (const twin::ProbeStation& t : twin::probeStations(rotor))
    out.push_back({ t.first, t.second, t.angles, t.positionM });
  return out;
}

std::vector<views::OrbitCurve> stationOrbits(const ProbeStation& station,
                                             std::span<const double> first,
                                             std::span<const double> second,
                                             double sampleRateHz,
                                             const signal::KeyphasorPulses* pulses,
                                             const QString& name,
                                             views::CurveOrigin origin,
                                             std::size_t revolutions)
{
  std::vector<views::OrbitCurve> out;
  const signal::OrthogonalSignals xy = signal::toOrthogonal(first, second, station.angles);
  const std::size_t n = xy.x.size();
  if (n < 2)
    return out;
  const QString group = station.label();
  const bool tracked = pulses && pulses->timesS.size() >= 2 && revolutions > 0;
  if (!tracked)
  {
    const auto count = std::min<std::size_t>(n, static_cast<std::size_t>(0.25 * sampleRateHz) + 1);
    out.push_back(
      toCurve(signal::rawOrbit(xy.x, xy.y, nullptr, n - count, count), name, group, origin));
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
      toCurve(signal::rawOrbit(xy.x, xy.y, pulses, firstSample, lastSample - firstSample + 1),
              name,
              group,
              origin));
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
    out.push_back(toCurve(o, name, group, origin));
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

views::WaterfallData runUpMap(std::span<const double> x,
                              double sampleRateHz,
                              const signal::SpeedProfile* speed,
                              const QString& name,
                              const QString& unit)
{
  views::WaterfallData d;
  d.name = name;
  d.unit = unit;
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
    d.rowTitle = QStringLiteral("Speed [rpm]");
    d.rows = map.speedRpm;
  }
  else
  {
    const std::size_t step = std::max(block / 4, (n - block) / 60);
    map = signal::waterfall(x, sampleRateHz, block, step, options, speed);
    d.rowTitle = QStringLiteral("Time [s]");
    d.rows = map.timeS;
  }
  d.frequencyHz = map.frequencyHz;
  d.amplitude = map.values;
  return d;
}

twin::RunOrbit runOrbitOf(const views::OrbitCurve& c)
{
  return { c.name.toStdString(), c.group.toStdString(), c.filtered, c.x, c.y, c.keyphasorIndices };
}

views::OrbitCurve orbitOfRun(const twin::RunOrbit& o)
{
  views::OrbitCurve c;
  c.name = QString::fromStdString(o.name);
  c.group = QString::fromStdString(o.group);
  c.filtered = o.filtered;
  c.x = o.xM;
  c.y = o.yM;
  c.keyphasorIndices = o.keyphasorIndices;
  c.origin = views::CurveOrigin::Model;
  return c;
}

twin::RunWaterfall runWaterfallOf(const views::WaterfallData& d)
{
  return { d.name.toStdString(), d.rowTitle.toStdString(), d.frequencyHz, d.rows, d.amplitude };
}

views::WaterfallData waterfallOfRun(const twin::RunWaterfall& w)
{
  views::WaterfallData d;
  d.name = QString::fromStdString(w.name);
  d.rowTitle = QString::fromStdString(w.rowTitle);
  d.frequencyHz = w.frequencyHz;
  d.rows = w.rows;
  d.amplitude = w.amplitudeM;
  return d;
}

} // namespace rotortwin::workbench
