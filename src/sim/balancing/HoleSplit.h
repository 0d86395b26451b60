#pragma once
/// Splitting a correction vector onto what can be mounted: the tapped holes of a balancing disk
/// (the RK 4 disk: 16 holes at 22.5 deg on a 30 mm radius) and the screw masses the user has.
///
/// A screw of mass m in hole k (angle theta_k on the rig's hole scale, radius r) adds the
/// unbalance m r e^{i theta_k} (rig frame, BalancingFrame.h). The split chooses at most
/// `maxHoles` distinct holes, one screw each, from the user's masses, minimising the residual
///     |C - sum_k m_k r e^{i theta_k}|,
/// by exhaustive search (16 holes, 3 holes and 12 masses: 560 x 13^3 = 1.2 M sums, a few ms).
/// The continuous two-hole split (the vector resolved onto the two holes either side of it) is
/// reported as well: it is what a scale with any mass would give.

#include <complex>
#include <vector>

namespace rotortwin::sim::balancing
{

struct HolePattern
{
  int holeCount = 16;
  double radiusM = 0.030;
  double firstHoleAngleDeg = 0.0; ///< rig-frame angle of hole 0; hole k at first + k 360/count

  double holeAngleDeg(int hole) const { return firstHoleAngleDeg + hole * 360.0 / holeCount; }
};

struct HoleScrew
{
  int hole = 0;
  double angleDeg = 0.0;
  double massKg = 0.0;
};

struct HoleSplitResult
{
  std::vector<HoleScrew> screws;
  std::complex<double> mountedKgM; ///< what the screws add
  double residualKgM = 0.0;        ///< |C - mounted|
  /// Continuous split onto the two holes either side of C: the masses a scale would give.
  HoleScrew idealA, idealB;
};

/// Throws std::invalid_argument for a pattern without holes, a radius <= 0, a screw mass that is
/// not positive and finite, or maxHoles outside 1..4.
HoleSplitResult splitOntoHoles(std::complex<double> correctionKgM,
                               const HolePattern& pattern,
                               const std::vector<double>& screwMassesKg,
                               int maxHoles = 2);

} // namespace rotortwin::sim::balancing
