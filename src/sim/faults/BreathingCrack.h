#pragma once
/// Breathing transverse crack, time domain (the stiffness switches with the shaft angle or the
/// response, so there is no steady-state phasor model; like the rub it exists only here).
///
/// Frames: the crack turns with the shaft. Its depth direction xi (from the shaft surface
/// towards the centre is -xi; the crack mouth is on the +xi side) is at angle
/// theta(t) = Omega t + angleDeg from +x towards +y (spin about +z, RotorSystem.h). Rotating
/// coordinates per node: xi = c x + s y, eta = -s x + c y, and the same for the rotations
/// (thetaXi, thetaEta) from (thetaX, thetaY), c = cos theta, s = sin theta.
///
/// Stiffness loss: the crack sits in one shaft element (the one that contains positionM). When
/// open, that element's bending stiffness K_e (TimoshenkoBeamElement.h, plane xi-z on
/// (xi, thetaEta), plane eta-z on (eta, thetaXi)) loses the fractions
///     dXi  = 1 - I_eta' / I   (bending that moves the shaft along xi, across the crack front)
///     dEta = 1 - I_xi' / I    (bending along the crack front)
/// where I_eta', I_xi' are the second moments of the uncracked part of the circular section (a
/// straight crack front at depth a from the surface; the removed part is the circular segment
/// of height a, the reduced-section approximation of the open crack over the element's length,
/// so the element at the crack should be about one diameter long). K(t) = K - f(t) T^T dK T.
///
/// Breathing f(t), two classical models:
///   Hinge (Gasch, "A survey of the dynamic behaviour of a simple rotating shaft with a
///     transverse crack", J. Sound Vib. 160(2), 313-332, 1993): the crack is fully open when
///     the bending at the crack puts the crack mouth in tension, fully closed otherwise. The
///     fibre at +xi is in tension when the curvature d2xi/dz2 < 0; over the element it is
///     (thetaEta_2 - thetaEta_1) / L. Response dependent: decided at every step from the new
///     displacement (re-solved once when the step changes the state).
///   CosFunction (Mayes and Davies, "Analysis of the response of a multi-rotor-bearing system
///     containing a transverse crack in a rotor", J. Vib. Acoust. Stress Reliab. Des. 106(1),
///     139-145, 1984): f = (1 + cos(theta - psi)) / 2, psi the direction of the greatest
///     tension of the static (gravity) bending at the crack: a weight-dominated shaft; needs
///     gravity.
/// Both give 1x, 2x, 3x ... response; the 2x peaks when 2 Omega passes the first critical
/// speed wc (subharmonic resonance at Omega = wc / 2), the classic crack signature.
///
/// Integration: Newmark average acceleration on the full system (NewmarkIntegrator.h, same
/// arithmetic), K(t) at the end of each step, the time-varying part through the push-through
/// (Woodbury) identity on the element's 8 DOFs, so the factorisation of Khat is done once. Start:
/// the healthy steady state (static gravity deflection plus the unbalance orbit). A depth of 0
/// leaves K untouched: the run is then exactly the healthy linear Newmark response.

#include "model/Rotor.h"
#include "sim/RotorSystem.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace rotortwin::sim::faults
{

enum class CrackBreathing
{
  Hinge,
  CosFunction
};

struct BreathingCrackParameters
{
  double positionM = 0.0;
  /// Crack depth over the shaft diameter, 0 <= a / D < 1.
  double depthRatio = 0.0;
  /// Direction of the crack (its +xi axis) at t = 0, degrees from +x towards +y.
  double angleDeg = 0.0;
  CrackBreathing breathing = CrackBreathing::Hinge;
};

/// Fractions of the element's bending stiffness lost when the crack is open.
struct CrackSectionLoss
{
  double bendingXi = 0.0;
  double bendingEta = 0.0;
};

/// For a solid circular section; exactly zero for depth 0. Throws std::invalid_argument for a
/// depth ratio outside [0, 1).
CrackSectionLoss crackSectionLoss(double depthRatio);

struct CrackRunOptions
{
  double speedRpm = 600.0;
  double durationS = 2.0;
  double sampleRateHz = 5000.0;
  int substeps = 2;
  /// The weight as a constant load -g M u_y (TimeSeriesForce.h).
  bool gravity = true;
  double gravityMPerS2 = 9.80665;
  /// The model's unbalances as 1x loads.
  bool includeUnbalance = true;
  /// Mesh for the run (0: the model's own).
  double maxElementLengthM = 0.0;
};

struct CrackRun
{
  std::vector<std::string> probes;
  double sampleRateHz = 0.0;
  Eigen::VectorXd timeS;          ///< samples, from 0
  Eigen::MatrixXd probeSignals;   ///< samples x probes [m]
  Eigen::VectorXd openFraction;   ///< f at each sample, 0..1
  Eigen::VectorXd staticHealthyM; ///< K^-1 f_g at the probes (zero without gravity) [m]
  CrackSectionLoss loss;
  double elementStartM = 0.0, elementLengthM = 0.0;
};

/// Throws std::invalid_argument for bad parameters (naming them), a hollow shaft element at the
/// crack, the cos model without gravity, or a position outside the shaft; std::runtime_error
/// when the integration diverges.
CrackRun simulateBreathingCrack(const model::Rotor& rotor,
                                const BreathingCrackParameters& crack,
                                const CrackRunOptions& options);

} // namespace rotortwin::sim::faults
