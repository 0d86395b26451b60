#pragma once
/// The one rule that pairs a model's probes into stations, for orbits, full spectra and the
/// probe-pair diagnosis in every front end: two probes whose axial positions differ by at most
/// kStationToleranceM and whose angles are not (nearly) parallel, |sin(a2 - a1)| >= 0.05 (the
/// limit of signal::toOrthogonal). Probes are taken in the model's order; each probe belongs to
/// one station at most, the first partner found after it. A pair's signals become orthogonal
/// x, y (spin from +x towards +y) through signal::toOrthogonal with the station's angles.

#include "model/Rotor.h"
#include "signal/ProbePair.h"

#include <string>
#include <vector>

namespace rotortwin::twin
{

/// Probes at most this far apart along the shaft sit at one station [m].
inline constexpr double kStationToleranceM = 1e-3;

struct ProbeStation
{
  std::size_t firstIndex = 0, secondIndex = 0; ///< indices into the model's probes
  std::string first;                           ///< the station's "X" probe (listed first)
  std::string second;                          ///< its "Y" probe
  signal::ProbePair angles;
  double positionM = 0.0;
};

std::vector<ProbeStation> probeStations(const model::Rotor& rotor);

} // namespace rotortwin::twin
