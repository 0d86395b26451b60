#pragma once
/// Balance quality of ISO 21940-11:2016 (formerly ISO 1940-1), "Procedures and tolerances for
/// rotors with rigid behaviour":
///   balance quality grade G = e_per Omega [mm/s], e_per the permissible specific unbalance
///   (residual unbalance per rotor mass, g mm/kg = um), Omega the maximum service speed [rad/s];
///   permissible residual unbalance U_per = 1000 G m / Omega [g mm], m the rotor mass [kg].
/// Grades step by a factor of 2.5: G 0.4, 1, 2.5, 6.3, 16, 40, 100, 250, 630, 1600, 4000.
/// Two correction planes share U_per by the lever rule of the rotor's centre of mass between
/// them (U_per,1 = U_per (z_2 - z_cg) / (z_2 - z_1), U_per,2 = U_per (z_cg - z_1) / (z_2 - z_1)),
/// each share within 0.3..0.7 U_per as the standard limits it; a state meets grade G when every
/// plane's residual is within its share. The standard states tolerances for rotors with rigid
/// behaviour: an RK 4 run at 0.6-0.73 of its first critical is not one, so the grade is an
/// indication of the residual unbalance, not a certificate.

#include <vector>

namespace rotortwin::sim::balancing
{

/// U_per [g mm] of grade G [mm/s] for a rotor of mass m [kg] at speed n [rpm].
double permissibleResidualUnbalanceGmm(double gradeMmPerS, double rotorMassKg, double speedRpm);
/// The equivalent grade G [mm/s] of a residual unbalance U [g mm]: G = U Omega / (1000 m).
double equivalentGradeMmPerS(double residualGmm, double rotorMassKg, double speedRpm);
/// The standard grades, ascending [mm/s].
const std::vector<double>& standardGrades();

struct PlaneShare
{
  double positionM = 0.0;
  double residualGmm = 0.0;
};

struct BalanceGrade
{
  double gradeMmPerS = 0.0; ///< the smallest standard grade met (NaN above G 4000)
  /// The exact grade the worst plane reaches: max over planes of U_d Omega / (1000 m_share,d),
  /// m_share,d the plane's share of the rotor mass (its lever-rule fraction of U_per).
  double equivalentMmPerS = 0.0;
  std::vector<double> permissibleGmm; ///< per plane, at the grade met
};

/// The grade of a state with residual unbalances per plane. Throws std::invalid_argument for a
/// mass or speed that is not positive.
BalanceGrade balanceGrade(const std::vector<PlaneShare>& planes,
                          double rotorMassKg,
                          double centreOfMassM,
                          double speedRpm);

} // namespace rotortwin::sim::balancing
