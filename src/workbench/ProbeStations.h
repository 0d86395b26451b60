#pragma once
/// From probe signals to what the orbit and waterfall views draw, shared by the measured log and
/// the model's speed-controlled run so both are treated alike: probe stations (two probes at one
/// axial position), their unfiltered and 1x-filtered orbits with keyphasor marks
/// (signal::rawOrbit, resampleSynchronous + trackVectors + filteredOrbit), and run-up maps
/// (signal::cascade against shaft speed when the speed changes, signal::waterfall against time
/// otherwise). Everything here calls the signal library; nothing is computed on the side.

#include "model/Rotor.h"
#include "signal/Keyphasor.h"
#include "signal/ProbePair.h"
#include "twin/RunResults.h"
#include "views/ViewData.h"

#include <QString>

#include <span>
#include <string>
#include <vector>

namespace rotortwin::workbench
{

/// Two probes at one axial position whose angles differ (mod 180 deg): the "X" (first) and
/// "Y" (second) of the pair in the order the model lists them, paired by the one rule of
/// twin/ProbeStations.h.
struct ProbeStation
{
  std::string first;
  std::string second;
  signal::ProbePair angles;
  double positionM = 0.0;
  QString label() const; ///< "z = 0.330 m"
};

std::vector<ProbeStation> probeStations(const model::Rotor& rotor);

/// The orbits of one station from its two probe signals (same length and clock, sampled at
/// sampleRateHz, already in the display unit): the unfiltered orbit over the last `revolutions`
/// revolutions with a dot at each keyphasor pulse, and the 1x-filtered orbit of the vector mean
/// over those revolutions with its dot at the pulse (shaft angle zero). Without pulses (or with
/// fewer than two) only the unfiltered orbit of the last quarter second, without dots.
/// Throws std::invalid_argument from the signal library for mismatched signals.
std::vector<views::OrbitCurve> stationOrbits(const ProbeStation& station,
                                             std::span<const double> first,
                                             std::span<const double> second,
                                             double sampleRateHz,
                                             const signal::KeyphasorPulses* pulses,
                                             const QString& name,
                                             views::CurveOrigin origin,
                                             std::size_t revolutions = 4);

/// Keyphasor pulses of a model run from its shaft speed samples [rad/s] (uniform at
/// sampleRateHz, t = 0 at the first): the shaft angle is the trapezoidal integral of the speed
/// from zero at t = 0, and a pulse is where it passes a whole turn (time interpolated linearly),
/// i.e. the keyphasor sits at shaft angle zero as the Bently convention has it.
signal::KeyphasorPulses pulsesFromShaftSpeed(std::span<const double> speedRadPerS,
                                             double sampleRateHz);

/// A run-up map of one signal: a cascade against speed (signal::cascade, rpm steps of 1/50 of
/// the speed range) when the keyphasor speed changes by more than 5 % over the record, else a
/// waterfall against time (signal::waterfall). Blocks of about half a second (a power of two,
/// at most an eighth of the record), Hann window, zero-to-peak amplitudes in `unit`.
views::WaterfallData runUpMap(std::span<const double> x,
                              double sampleRateHz,
                              const signal::SpeedProfile* speed,
                              const QString& name,
                              const QString& unit);

/// The typed forms kept in a run (twin/RunResults.h), values as they are (the unit is the
/// caller's); read back as the model's curves.
twin::RunOrbit runOrbitOf(const views::OrbitCurve& c);
views::OrbitCurve orbitOfRun(const twin::RunOrbit& o);
twin::RunWaterfall runWaterfallOf(const views::WaterfallData& d);
views::WaterfallData waterfallOfRun(const twin::RunWaterfall& w);

} // namespace rotortwin::workbench
