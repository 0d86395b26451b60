#pragma once
/// A force at one node given as samples over time (a force channel of a rig log, read by the
/// caller: the sim layer does not depend on io), interpolated onto the integration steps of the
/// linear time response
///
///     M q'' + (C + Omega G) q' + K q = f_unbalance(t) + sum_j e_j(t) + f_g      (RotorSystem.h)
///
/// e_j(t) = (fx(t), fy(t)) on the x and y DOFs of the node at positionM, in N, x horizontal,
/// y vertical (prompt-common.md item 10). Between samples the force is linear in time (a
/// first-order hold, which is what the exact state-space integrator assumes and what Newmark
/// evaluates at its steps). Time: run time t = 0 is the first sample (sample time timeS[0]);
/// beyond the last sample the last value is held for at most one sample interval (a file of N
/// samples at rate fs covers N / fs seconds), later times are an error.
///
/// f_g is the optional gravity load: the weight of the consistent mass, f_g = -g M u_y with u_y
/// the rigid translation along +y (1 at every y DOF): exact for consistent and lumped masses.

#include "sim/RotorAssembler.h"
#include "sim/TimeResponse.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace rotortwin::sim::faults
{

class TimeSeriesForce
{
public:
  /// source names the data in messages (e.g. "run3.csv, channel 'F1'"). Throws
  /// std::invalid_argument naming source for: fewer than two samples, sizes that differ, a
  /// non-finite time or force (with the sample index and time), time not strictly increasing.
  TimeSeriesForce(std::string source,
                  double positionM,
                  std::vector<double> timeS,
                  std::vector<double> fxN,
                  std::vector<double> fyN);
  /// A force along a fixed direction, angleDeg from +x towards +y: (F cos a, F sin a).
  static TimeSeriesForce alongAngle(std::string source,
                                    double positionM,
                                    std::vector<double> timeS,
                                    const std::vector<double>& forceN,
                                    double angleDeg);
  /// Uniform sampling: sample k at k / sampleRateHz.
  static std::vector<double> uniformTimes(std::size_t samples, double sampleRateHz);

  const std::string& source() const { return m_source; }
  double positionM() const { return m_position; }
  /// Run time covered: [0, coveredS()] (last sample plus one interval).
  double coveredS() const;
  /// Throws std::invalid_argument naming the source when the run is longer than the data.
  void requireCovers(double durationS) const;
  /// The force at run time t [s] (linear interpolation); throws outside [0, coveredS()].
  Eigen::Vector2d at(double timeS) const;

private:
  std::string m_source;
  double m_position = 0.0;
  std::vector<double> m_t, m_fx, m_fy;
  mutable std::size_t m_cursor = 0; ///< last interval used (runs ask in increasing time)
};

struct ForcedRunOptions
{
  double speedRpm = 0.0;
  double durationS = 1.0;
  double sampleRateHz = 1000.0;
  /// As RotorSimulationOptions::modeCount: < 0 chooses (modes below 3 Omega, at least 8, plus
  /// static corrections for every load pattern and bearing), 0 the full system.
  int modeCount = -1;
  TimeIntegration method = TimeIntegration::Newmark;
  int substeps = 1;
  /// The model's unbalances as 1x loads.
  bool includeUnbalance = true;
  /// Add the weight f_g = -g M u_y.
  bool gravity = false;
  double gravityMPerS2 = 9.80665;
};

/// The gravity load vector -g M u_y of the assembled rotor (full DOF vector) [N, N m].
Eigen::VectorXd gravityLoad(const RotorAssembler& assembler, double gravityMPerS2 = 9.80665);

/// The time response of the assembled rotor to its unbalances (optional), the force series
/// and gravity (optional), from rest. Throws std::invalid_argument when a series does not
/// cover the run or sits where there is no node (messages name the series' source).
RotorSimulation simulateWithForces(const RotorAssembler& assembler,
                                   const std::vector<TimeSeriesForce>& forces,
                                   const ForcedRunOptions& options);

} // namespace rotortwin::sim::faults
