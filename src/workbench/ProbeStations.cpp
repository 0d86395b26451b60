#include "workbench/ProbeStations.h"

#include "twin/ProbeStations.h"
#include "twin/RunSignals.h"

namespace rotortwin::workbench
{
namespace
{
views::OrbitCurve toCurve(const twin::RunOrbit& o, const QString& name, views::CurveOrigin origin)
{
  views::OrbitCurve c;
  c.name = name;
  c.x = o.xM;
  c.y = o.yM;
  c.keyphasorIndices = o.keyphasorIndices;
  c.filtered = o.filtered;
  c.origin = origin;
  c.group = QString::fromStdString(o.group);
  return c;
}

twin::ProbeStation twinStation(const ProbeStation& station)
{
  twin::ProbeStation t;
  t.first = station.first;
  t.second = station.second;
  t.angles = station.angles;
  t.positionM = station.positionM;
  return t;
}
} // namespace

QString ProbeStation::label() const
{
  return QString::fromStdString(twin::stationLabel(twinStation(*this)));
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
  for (const twin::RunOrbit& o : twin::stationOrbits(twinStation(station),
                                                     first,
                                                     second,
                                                     sampleRateHz,
                                                     pulses,
                                                     name.toStdString(),
                                                     revolutions))
    out.push_back(toCurve(o, name, origin));
  return out;
}

signal::KeyphasorPulses pulsesFromShaftSpeed(std::span<const double> speed, double sampleRateHz)
{
  return twin::pulsesFromShaftSpeed(speed, sampleRateHz);
}

views::WaterfallData runUpMap(std::span<const double> x,
                              double sampleRateHz,
                              const signal::SpeedProfile* speed,
                              const QString& name,
                              const QString& unit)
{
  views::WaterfallData d =
    waterfallOfRun(twin::runUpMap(x, sampleRateHz, speed, name.toStdString()));
  d.name = name;
  d.unit = unit;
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
