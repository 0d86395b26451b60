#pragma once
/// Fault models for the steady-state (harmonic) twin. A fault either changes the model (a
/// bearing coefficient) or adds harmonic loads, as phasor vectors on the full DOF vector of
/// M q'' + (C + Omega G) q' + K q = f (RotorSystem.h order and signs):
///
///     f(t) = sum_n Re(F_n e^{i n Omega t}),   order n = 0 is a static load (F_0 real).
///
/// Signatures each model produces (thesis digest, "Fault modelling"):
///   UnbalanceFault        1x, forward; circular-ish orbits on isotropic bearings
///   MisalignmentFault     static preload + 2x (with some 1x) at the coupling; the orbit is
///                         offset and banana/figure-eight shaped
///   BowFault              1x, present already at slow roll (the probe sees the bow itself)
///   BearingChangeFault    no new harmonic: it changes the response of the others (e.g. -50 %)
///   ForceInputFault       A sin(wt+a) + B sin(2wt+b) + C sin(3wt+c) at a node, fixed direction
/// Time domain only (nonlinear or time-varying, no phasor model; not FaultModel subclasses):
///   rub                   RubFault.h: contact stiffness and friction at a clearance
///   crack                 BreathingCrack.h: breathing transverse crack (hinge or cos model);
///                         1x, 2x, 3x, the 2x peaking at half the first critical speed
///   force_time_series     TimeSeriesForce.h: a force at a node from a rig-log channel
/// The model file (model/ModelFile.h, rotortwin-model v1) has no fault section: faults are
/// given to the library or as CLI options (simulate --force-file ..., --gravity).

#include "model/Rotor.h"
#include "sim/RotorAssembler.h"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace rotortwin::sim::faults
{

struct FaultForcing
{
  int order = 1;
  Eigen::VectorXcd load; ///< full DOF vector [N, N m]
};

class FaultModel
{
public:
  virtual ~FaultModel() = default;
  /// Machine-readable kind, as in signal::Finding ("unbalance", "misalignment", "bent_shaft",
  /// "bearing_change", "force_input").
  virtual std::string kind() const = 0;
  virtual std::string description() const = 0;
  /// Change the rotor (default: nothing).
  virtual void modify(model::Rotor&) const {}
  /// Loads at spin speed omega [rad/s] on the (modified) assembled rotor (default: none).
  virtual std::vector<FaultForcing> forcing(const RotorAssembler&, double) const { return {}; }
};

/// Unbalances in several planes: F = m e Omega^2 (cos(Omega t + phi), sin(Omega t + phi)).
class UnbalanceFault : public FaultModel
{
public:
  explicit UnbalanceFault(std::vector<model::Unbalance> planes);
  std::string kind() const override { return "unbalance"; }
  std::string description() const override;
  std::vector<FaultForcing> forcing(const RotorAssembler& a, double omega) const override;

private:
  std::vector<model::Unbalance> m_planes;
};

/// Coupling misalignment as the reaction of a flexible coupling (the model stated here, in the
/// spirit of Sekhar and Prabhu, J. Sound Vib. 185(4), 1995, where misalignment enters as 2x
/// forces and moments at the coupling). A parallel offset d (direction psi from +x towards +y)
/// against a coupling of radial stiffness kr gives a force along psi,
///     F(t) = kr d (1 + e1 cos(Omega t) + e2 cos(2 Omega t)),
/// an angular misalignment alpha against the bending stiffness kb a moment about the axis
/// normal to psi, M(t) = kb alpha (1 + e1 cos(Omega t) + e2 cos(2 Omega t)). The static part is the
/// preload that offsets the orbit; e2 (default 0.5) the 2x ratio caused by the coupling's
/// twice-per-revolution stiffness variation, e1 (default 0.1) the 1x ratio. Both ratios are
/// model inputs, to be identified against measurements (FaultForceIdentifier).
struct MisalignmentParameters
{
  double couplingPositionM = 0.0;
  double parallelOffsetM = 0.0;
  double angularRad = 0.0;
  double directionDeg = 90.0;
  double radialStiffnessNPerM = 5e4;
  double bendingStiffnessNmPerRad = 50.0;
  double ratio1x = 0.1;
  double ratio2x = 0.5;
};

class MisalignmentFault : public FaultModel
{
public:
  explicit MisalignmentFault(MisalignmentParameters p);
  std::string kind() const override { return "misalignment"; }
  std::string description() const override;
  std::vector<FaultForcing> forcing(const RotorAssembler& a, double omega) const override;

private:
  MisalignmentParameters m_p;
};

/// Residual bow (Nicholas, Gunter and Allaire, J. Eng. Power 98, 1976): the shaft's unstressed
/// centre line is bent by u_b, rotating with the shaft. The elastic force is K_s (q - u_b), so
/// the bow acts as the 1x rotating load K_s u_b (K_s: the shaft and disks, no bearings) and q is
/// the total (measured) position: at slow roll q -> (K_s + K_b)^-1 K_s u_b, the bow itself on
/// stiff supports. Shape: a half sine between the two outermost bearings with peak amplitude
/// bowM at angle phaseDeg (from +x towards +y at t = 0), tangent-continued beyond them; or
/// any lateral shape given as a DOF vector (real: the bow's x and thetaY components; the y and
/// thetaX components of the rotating pattern follow as -i times them).
class BowFault : public FaultModel
{
public:
  BowFault(double bowM, double phaseDeg);
  /// shapeX: full DOF vector whose x and thetaY entries give the bow in the plane at phase 0.
  BowFault(Eigen::VectorXd shapeX, double phaseDeg);
  std::string kind() const override { return "bent_shaft"; }
  std::string description() const override;
  std::vector<FaultForcing> forcing(const RotorAssembler& a, double omega) const override;
  /// The complex bow phasor vector u_b on the assembled rotor.
  Eigen::VectorXcd bowPhasor(const RotorAssembler& a) const;

private:
  double m_bowM = 0.0;
  double m_phaseDeg = 0.0;
  Eigen::VectorXd m_shape;
};

/// A bearing coefficient change, e.g. -50 % stiffness of a faulty bearing (Nejad et al. 2014).
/// direction "x", "y" or "both"; the factors multiply kxx/kyy and cxx/cyy of every table entry.
class BearingChangeFault : public FaultModel
{
public:
  BearingChangeFault(std::size_t bearing,
                     std::string direction,
                     double stiffnessFactor,
                     double dampingFactor = 1.0);
  std::string kind() const override { return "bearing_change"; }
  std::string description() const override;
  void modify(model::Rotor& rotor) const override;

private:
  std::size_t m_bearing;
  std::string m_direction;
  double m_kFactor, m_cFactor;
};

/// f(t) = A sin(Omega t + a) + B sin(2 Omega t + b) + C sin(3 Omega t + c) along a fixed
/// direction (angleDeg from +x towards +y) at the node at positionM (the thesis' force vector at
/// a bearing). As phasors: A sin(w t + a) = Re(A e^{i(a - pi/2)} e^{i w t}).
struct ForceInputParameters
{
  double positionM = 0.0;
  double angleDeg = 0.0;
  double amplitudeN[3] = { 0.0, 0.0, 0.0 };
  double phaseRad[3] = { 0.0, 0.0, 0.0 };
};

class ForceInputFault : public FaultModel
{
public:
  explicit ForceInputFault(ForceInputParameters p);
  std::string kind() const override { return "force_input"; }
  std::string description() const override;
  std::vector<FaultForcing> forcing(const RotorAssembler& a, double omega) const override;

private:
  ForceInputParameters m_p;
};

/// Probe response of a rotor with faults at one speed: the static deflection (order 0) and the
/// phasors per order (model probe order, zero-to-peak phasor convention of HarmonicLoad.h).
/// The rotor's own unbalances are included when includeModelUnbalance is true.
struct FaultResponse
{
  double speedRpm = 0.0;
  Eigen::VectorXd staticM;
  std::vector<int> orders;
  std::vector<Eigen::VectorXcd> phasors; ///< one per order
  std::vector<std::string> probes;

  /// Reading of probe p at time t: static + sum_n Re(R_n e^{i n Omega t}).
  double readingAt(std::size_t probe, double timeS) const;
  /// Amplitude of one order at a probe (0 when the order is absent).
  double amplitudeM(std::size_t probe, int order) const;
};

FaultResponse faultResponse(const model::Rotor& rotor,
                            const std::vector<std::shared_ptr<FaultModel>>& faults,
                            double speedRpm,
                            bool includeModelUnbalance = false);

} // namespace rotortwin::sim::faults
