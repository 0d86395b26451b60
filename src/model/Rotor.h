#pragma once
/// The rotor description: what a rig is, independent of how it is meshed or solved.
///
/// Coordinates (used by every layer of RotorTwin):
///   z  axial, along the shaft, in metres from the shaft's left end (z = 0 at the first section);
///   x  horizontal, y vertical, so that (x, y, z) is right-handed;
///   the shaft spins about +z at speed Omega > 0, i.e. from +x towards +y (counter-clockwise seen
///   from +z looking back at the origin). Forward whirl turns the same way as the spin.
/// All quantities are SI: m, kg, s, N, Pa, rad (angles stored in degrees say so in their name).

#include <optional>
#include <string>
#include <vector>

namespace rotortwin::model
{

/// Isotropic linear-elastic material. Either the shear modulus or Poisson's ratio is given in
/// the file; the other follows from G = E / (2 (1 + nu)).
///
/// Damping of the shaft elements made of it (docs/model-format.md, "Damping"):
///  - Rayleigh (proportional, non-rotating, as ROSS's shaft element alpha and beta):
///    C_e = alpha M_e + beta K_e, acting in the fixed frame like a bearing damper;
///  - hysteretic loss factor eta (rotating, or internal, damping of the material): it turns with
///    the shaft. It is modelled as the equivalent viscous rotating damping that dissipates per
///    cycle what eta does at the rotating-frame whirl frequency f_eta (lossFactorFrequencyHz):
///    C_r = eta / (2 pi f_eta) K_e. Seen from the fixed frame it adds C_r to C and the
///    circulatory stiffness Omega K_c, K_c = -C_r S (S turns (x, y) and (thetaX, thetaY) by
///    +90 deg), which destabilises forward whirl above the critical speed.
struct Material
{
  std::string name;
  double youngsModulusPa = 0.0;
  double shearModulusPa = 0.0;
  double densityKgPerM3 = 0.0;
  double rayleighAlphaPerS = 0.0;     ///< mass-proportional damping [1/s]
  double rayleighBetaS = 0.0;         ///< stiffness-proportional damping [s]
  double lossFactor = 0.0;            ///< hysteretic rotating damping eta [-]
  double lossFactorFrequencyHz = 0.0; ///< f_eta: where eta is made equivalent viscous [Hz]

  double poissonRatio() const { return youngsModulusPa / (2.0 * shearModulusPa) - 1.0; }

  bool operator==(const Material&) const = default;
};

/// One shaft section between two axial stations. Sections are consecutive: section i starts
/// where section i-1 ends. Diameters may differ at the two ends (a linear taper); an inner
/// diameter of zero is a solid shaft.
struct ShaftSection
{
  double lengthM = 0.0;
  double outerDiameterStartM = 0.0;
  double outerDiameterEndM = 0.0;
  double innerDiameterStartM = 0.0;
  double innerDiameterEndM = 0.0;
  std::string material;

  bool operator==(const ShaftSection&) const = default;
};

/// The geometry a rigid disk's mass and inertia may be computed from (a plain annulus):
/// m = rho pi w (do^2 - di^2) / 4, Ip = m (do^2 + di^2) / 8, Id = Ip / 2 + m w^2 / 12.
struct DiskGeometry
{
  double widthM = 0.0;
  double outerDiameterM = 0.0;
  double boreDiameterM = 0.0;
  std::string material;

  bool operator==(const DiskGeometry&) const = default;
};

/// A rigid disk at an axial position. Ip is the polar moment of inertia about the spin axis,
/// Id the diametral (transverse) moment about an axis through the centre of mass normal to z.
struct Disk
{
  std::string name;
  double positionM = 0.0;
  double massKg = 0.0;
  double polarInertiaKgM2 = 0.0;
  double diametralInertiaKgM2 = 0.0;
  /// Present when the file gave the geometry; mass and inertias were then computed from it.
  std::optional<DiskGeometry> geometry;

  bool operator==(const Disk&) const = default;
};

/// Linearised bearing coefficients at one speed.
/// Force on the shaft: f = -K q - C q', with q = (x, y) for the translational block
/// [kxx kxy; kyx kyy] and q = (thetaX, thetaY) for the rotational block, where thetaX is the
/// rotation about the x axis and thetaY about the y axis (right-hand rule). The rotational terms
/// model a bearing that resists tilting of the shaft (a long or paired bearing), as the thesis
/// rig's bushing elements did; common tools leave them out.
struct BearingCoefficients
{
  double kxxNPerM = 0.0, kxyNPerM = 0.0, kyxNPerM = 0.0, kyyNPerM = 0.0;
  double cxxNsPerM = 0.0, cxyNsPerM = 0.0, cyxNsPerM = 0.0, cyyNsPerM = 0.0;
  /// Rotational stiffness about x and about y [N m/rad].
  double kRotXNmPerRad = 0.0, kRotYNmPerRad = 0.0;
  /// Rotational damping about x and about y [N m s/rad].
  double cRotXNmsPerRad = 0.0, cRotYNmsPerRad = 0.0;

  bool operator==(const BearingCoefficients&) const = default;
};

/// A bearing at an axial position. Coefficients are constant (one entry, speedsRpm empty) or
/// tabulated over speed (speedsRpm ascending, one coefficient set per speed); between table
/// speeds they are interpolated linearly, outside the table they are held at the end values.
struct Bearing
{
  std::string name;
  double positionM = 0.0;
  std::vector<double> speedsRpm;
  std::vector<BearingCoefficients> coefficients;

  /// Coefficients at a speed (see interpolation rule above).
  BearingCoefficients at(double speedRpm) const;

  bool operator==(const Bearing&) const = default;
};

/// A displacement probe. It measures the shaft's displacement along a direction in the x-y
/// plane at angle angleDeg from +x towards +y: reading = x cos(a) + y sin(a).
struct Probe
{
  std::string name;
  double positionM = 0.0;
  double angleDeg = 0.0;

  bool operator==(const Probe&) const = default;
};

/// A rotating unbalance: m e [kg m] at an angular position phaseDeg (from +x towards +y at
/// t = 0). Force on the shaft: F = m e Omega^2 (cos(Omega t + phi), sin(Omega t + phi)).
struct Unbalance
{
  std::string name;
  double positionM = 0.0;
  double magnitudeKgM = 0.0;
  double phaseDeg = 0.0;

  bool operator==(const Unbalance&) const = default;
};

/// The drive train for the torsional degree of freedom: a motor rotor inertia joined to the
/// shaft at couplingPositionM through a torsionally flexible coupling.
struct Drive
{
  double motorInertiaKgM2 = 0.0;
  double couplingInertiaKgM2 = 0.0;
  double couplingStiffnessNmPerRad = 0.0;
  double couplingDampingNmsPerRad = 0.0;
  double couplingPositionM = 0.0;

  bool operator==(const Drive&) const = default;
};

/// A complete rotor: shaft, disks, bearings, probes, unbalances and the drive.
struct Rotor
{
  std::string name;
  /// Free-text notes: each assumption the sources did not state.
  std::vector<std::string> notes;
  std::vector<Material> materials;
  std::vector<ShaftSection> sections;
  std::vector<Disk> disks;
  std::vector<Bearing> bearings;
  std::vector<Probe> probes;
  std::vector<Unbalance> unbalances;
  std::optional<Drive> drive;
  /// Shear coefficient for the Timoshenko shaft elements; zero means "Cowper's value for the
  /// section" (solid circle: kappa = 6 (1 + nu) / (7 + 6 nu)).
  double shearCoefficient = 0.0;
  /// Longest shaft element the mesher may produce [m].
  double maxElementLengthM = 0.02;
  /// Modal damping ratio zeta_m added to every undamped mode of the standing rotor (bearing
  /// stiffness at 0 rpm): C += M Phi diag(2 zeta_m omega_r) Phi^T M, Phi mass-normalised. At a
  /// mode's resonance it alone limits the response to 1 / (2 zeta_m) times the static value.
  double modalDampingRatio = 0.0;

  /// Total shaft length: the sum of the section lengths.
  double shaftLengthM() const;
  /// The material with this name, or nullptr.
  const Material* findMaterial(const std::string& name) const;

  bool operator==(const Rotor&) const = default;
};

/// Mass and inertias of a rigid annular disk (see DiskGeometry for the formulas).
struct DiskMassProperties
{
  double massKg = 0.0;
  double polarInertiaKgM2 = 0.0;
  double diametralInertiaKgM2 = 0.0;
};

/// m = rho pi w (do^2 - di^2) / 4, Ip = m (do^2 + di^2) / 8, Id = Ip / 2 + m w^2 / 12.
DiskMassProperties diskMassProperties(const DiskGeometry& geometry, double densityKgPerM3);

/// Mass of the shaft [kg]: the exact volume of each (possibly tapered, i.e. conical-frustum)
/// section times its material's density. Sections with an unknown material count as zero.
double shaftMassKg(const Rotor& rotor);

/// Sum of the disk masses [kg].
double diskMassKg(const Rotor& rotor);

} // namespace rotortwin::model
