#pragma once
/// Critical speeds: the spin speeds at which a tracked mode's damped natural frequency meets the
/// n x excitation line, i.e. the roots of
///     g(Omega) = omega_d,track(Omega) - n Omega.
/// A Campbell diagram on a grid (reduced basis, MAC tracking) brackets each root where g
/// changes sign between grid speeds; the root is then refined in the reduced model by the
/// Illinois variant of regula falsi, the mode at each trial speed chosen by MAC against the
/// track, to a bracket narrower than toleranceRpm. With polishWithFullModel the root is finally
/// re-solved on the full model by the secant method, each full mode obtained by inverse
/// iteration from the reduced one (refineWithFullModel), until the step is below
/// toleranceRpm: the reported speed is that of the full model, not read off the grid. When the
/// full model's iteration does not converge (an ill-conditioned model, ModelConditioning.h) the
/// reduced model's root is kept and refinedOnFullModel is false, instead of failing the whole
/// analysis.
///
/// A mode of (nearly) 0 Hz meets every n x line at 0 rpm: on a free-free rotor those are its
/// rigid-body modes, not critical speeds, and they are left out (a crossing below 1 rpm of a
/// mode under 1/60 Hz). The same crossing found from two tracks (same order and whirl within
/// 2 x toleranceRpm) is reported once.

#include "sim/CampbellDiagram.h"
#include "sim/ModalAnalysis.h"

#include <vector>

namespace rotortwin::sim
{

struct CriticalSpeed
{
  double speedRpm = 0.0;
  int order = 1;         ///< n of the n x line
  std::size_t track = 0; ///< index of the Campbell track
  Whirl whirl = Whirl::Planar;
  double frequencyHz = 0.0; ///< the mode's damped frequency there (= n speedRpm / 60)
  double dampingRatio = 0.0;
  double logDecrement = 0.0;
  double reducedSpeedRpm = 0.0; ///< the reduced model's root (before polishing)
  /// True when the speed is the full model's (a full-model analysis, or polished); false when
  /// the full model's iteration failed (see above) or polishing was not asked for.
  bool refinedOnFullModel = false;
};

struct CriticalSpeedOptions
{
  double minRpm = 0.0;
  double maxRpm = 10000.0;
  std::size_t gridSpeeds = 101;
  std::vector<int> orders{ 1 };
  std::size_t modeCount = 8;
  double toleranceRpm = 0.01;
  bool polishWithFullModel = true;
};

/// Critical speeds from an analysis (reduced or full solver), sorted by speed: the Campbell
/// diagram on options.gridSpeeds speeds from minRpm to maxRpm, then the overload below.
std::vector<CriticalSpeed> findCriticalSpeeds(const ModalAnalysis& analysis,
                                              const CriticalSpeedOptions& options = {});

/// Critical speeds bracketed on a Campbell diagram already computed from `analysis` (speeds
/// ascending, at least two; its tracks are the ones searched, so options.minRpm, maxRpm,
/// gridSpeeds and modeCount are taken from it), refined as above. `rotortwin-cli campbell`
/// reports the diagram and its critical speeds from one set of eigen solutions.
std::vector<CriticalSpeed> findCriticalSpeeds(const ModalAnalysis& analysis,
                                              const CampbellDiagram& campbell,
                                              const CriticalSpeedOptions& options);

} // namespace rotortwin::sim
