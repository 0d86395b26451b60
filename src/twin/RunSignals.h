#pragma once
/// From probe signals to the orbits and run-up maps a run keeps (twin/RunResults.h), shared by
/// the measured log and the model's speed-controlled run so both are treated alike, in every
/// front end: probe stations (twin/ProbeStations.h), their unfiltered and 1x-filtered orbits
/// with keyphasor marks (signal::rawOrbit, resampleSynchronous + trackVectors +
/// filteredOrbit), and run-up maps (signal::cascade against shaft speed when the speed changes,
/// signal::waterfall against time otherwise). Everything here calls the signal library; nothing
/// is computed on the side.

#include "signal/Keyphasor.h"
#include "twin/ProbeStations.h"
#include "twin/RunResults.h"

#include <span>
#include <string>
#include <vector>

namespace rotortwin::twin
{

/// "z = 0.330 m": the station's axial position, as orbits name their group.
std::string stationLabel(const ProbeStation& station);

/// The orbits of one station from its two probe signals (same length and clock, sampled at
/// sampleRateHz, values as they are): the unfiltered orbit over the last `revolutions`
/// revolutions with a dot at each keyphasor pulse, and the 1x-filtered orbit of the vector mean
/// over those revolutions with its dot at the pulse (shaft angle zero). Without pulses (or with
/// fewer than two) only the unfiltered orbit of the last quarter second, without dots. Every
/// orbit is named `name`, its group is stationLabel(station).
/// Throws std::invalid_argument from the signal library for mismatched signals.
std::vector<RunOrbit> stationOrbits(const ProbeStation& station,
                                    std::span<const double> first,
                                    std::span<const double> second,
                                    double sampleRateHz,
                                    const signal::KeyphasorPulses* pulses,
                                    const std::string& name,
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
/// at most an eighth of the record), Hann window, zero-to-peak amplitudes in the signal's unit.
/// Rows are titled "Speed [rpm]" or "Time [s]".
RunWaterfall runUpMap(std::span<const double> x,
                      double sampleRateHz,
                      const signal::SpeedProfile* speed,
                      const std::string& name);

} // namespace rotortwin::twin
