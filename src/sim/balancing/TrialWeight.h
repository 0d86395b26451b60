#pragma once
/// Trial-weight bookkeeping, where real balancing goes wrong: what was put on (or taken off)
/// the rotor, where, and whether it is still there.
///
/// A trial of mass m at radius r and rig angle theta (the hole scale, BalancingFrame.h)
///   added:    adds the unbalance +m r e^{i theta};
///   removed:  (material drilled or a screw taken out at theta) adds -m r e^{i theta}, i.e. the
///             same as adding m at theta + 180 deg.
/// A trial left on stays on the rotor for the later runs and for the correction: the runs after
/// it carry it in their added unbalance, and the correction compensates it.

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace rotortwin::sim::balancing
{

enum class TrialAction
{
  Added,
  Removed
};
std::string toString(TrialAction action);

struct TrialWeight
{
  std::size_t plane = 0;
  double massKg = 0.0;
  double radiusM = 0.030;
  double angleDeg = 0.0; ///< rig frame (hole scale)
  TrialAction action = TrialAction::Added;
  /// Stays on the rotor after its run (for the next runs and the correction).
  bool leftOn = false;

  /// The unbalance it adds [kg m], rig frame.
  std::complex<double> unbalanceKgM() const;
  /// "12.0 g at 30 mm, 45.0 deg (hole scale), added, removed after its run"
  std::string describe(const std::vector<std::string>& planeNames) const;
};

/// The added unbalance per plane of each run of the lab procedure: run 0 the reference (nothing
/// added), run k (k >= 1) with trial k-1 on, plus every earlier trial left on.
std::vector<Eigen::VectorXcd> addedPerRun(const std::vector<TrialWeight>& trials,
                                          std::size_t planes);
/// The unbalance still on the rotor after the last trial run: every trial left on.
Eigen::VectorXcd leftOnAfterTrials(const std::vector<TrialWeight>& trials, std::size_t planes);

} // namespace rotortwin::sim::balancing
