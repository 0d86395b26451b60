#pragma once
/// The rig's own angle frame for balancing, and how it meets the keyphasor.
///
/// A rig states where a weight sits by its hole scale: the angle theta of a tapped hole,
/// counted from the rig's 0 deg mark. The model (model/Rotor.h, HarmonicLoad.h) states an
/// unbalance by its phase phi from +x towards +y (the sense of spin) at the keyphasor pulse.
/// The two frames differ by
///   - the sense in which the hole scale counts (with or against the rotation), and
///   - the keyphasor offset: the model phase of the rig's 0 deg mark,
/// so that
///     phi = keyphasorOffsetDeg + s theta,   s = +1 (with rotation) or -1 (against rotation).
/// Bently practice counts both the phase lag and the weight angle against the rotation; the
/// RK 4 campaign's hole scale does too (its conjugated 1X phasors are linear in the added
/// unbalance written as |U| e^{i theta}), so AgainstRotation is the default.
///
/// Balancing arithmetic works on "work phasors": a measured vector R (project convention,
/// metres zero-to-peak, phase lag phi_lag = -arg R) is taken as y = R when the hole scale counts
/// with the rotation and y = conj(R) (|R| at the Bently phase lag) when it counts against it.
/// Then the response of a linear rotor to rig-frame unbalances W_d = |U_d| e^{i theta_d} is
///     y = sum_d H_d W_d,
/// with H_d = h_d e^{i offset} (with) or conj(h_d) e^{-i offset} (against), h_d the model's
/// response to a unit forward unbalance at phase 0 on plane d. Both senses give a linear
/// relation, so influence coefficients fitted from trial runs need the sense only to be
/// consistent; the model-based matrix needs the sense and the offset.

#include <complex>
#include <string>

namespace rotortwin::sim::balancing
{

enum class AngleSense
{
  WithRotation,   ///< the hole scale counts in the sense of spin
  AgainstRotation ///< the hole scale counts against the spin (Bently practice, the RK 4 kit)
};

std::string toString(AngleSense sense);
/// "with rotation" / "against rotation"; throws std::invalid_argument otherwise.
AngleSense parseAngleSense(const std::string& text);

struct BalancingFrame
{
  AngleSense sense = AngleSense::AgainstRotation;
  /// The model phase [deg, from +x towards +y at the keyphasor pulse] of the rig's 0 deg mark.
  double keyphasorOffsetDeg = 0.0;

  /// Model phase of a rig angle: phi = offset + s theta.
  double modelPhaseDeg(double rigAngleDeg) const;
  /// Rig angle of a model phase, wrapped to -180..180.
  double rigAngleDeg(double modelPhaseDeg) const;
  /// y = R (with) or conj(R) (against).
  std::complex<double> workPhasor(std::complex<double> projectPhasor) const;
  /// The inverse of workPhasor (it is its own inverse).
  std::complex<double> projectPhasor(std::complex<double> workPhasor) const
  {
    return this->workPhasor(workPhasor);
  }
  /// The work-frame influence coefficient of a model response h to a unit forward unbalance at
  /// phase 0: h e^{i offset} (with) or conj(h) e^{-i offset} (against).
  std::complex<double> workCoefficient(std::complex<double> modelResponse) const;
};

/// |magnitude| e^{i angle} (angle in degrees).
std::complex<double> polarVector(double magnitude, double angleDeg);
/// arg in degrees, -180..180.
double angleDegOf(std::complex<double> v);
/// Wraps an angle to -180..180 deg.
double wrapDeg(double angleDeg);

} // namespace rotortwin::sim::balancing
