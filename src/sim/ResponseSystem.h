#pragma once
/// The linear system behind the forced-response analyses (harmonic and time response):
///
///     M q'' + (C(Omega) + Omega G) q' + K(Omega) q = f(t)
///
/// with the signs and DOF ordering of RotorSystem.h. M and G do not depend on speed. K and C
/// come from speed-dependent bearings: a bearing coefficient is linear in speed between its table
/// speeds and constant outside them, so K(Omega) and C(Omega) are exactly piecewise linear
/// between the union of all bearings' table speeds (the "breakpoints"). The family stores K and
/// C at each breakpoint and interpolates, which is exact and lets a reduced basis be projected
/// once instead of at every speed.
///
/// Speeds are in rad/s here (Omega); the interfaces that face the user take rpm.

#include "sim/RotorSystem.h"

#include <Eigen/Dense>

#include <vector>

namespace rotortwin::sim
{

class RotorAssembler;

class ResponseSystem
{
public:
  ResponseSystem() = default;
  /// A system whose K and C do not depend on speed.
  explicit ResponseSystem(const SystemMatrices& matrices);
  /// K and C sampled at ascending breakpoint speeds [rad/s] (K.size() == C.size() ==
  /// breakpoints.size() >= 1). Throws std::invalid_argument on inconsistent sizes.
  ResponseSystem(Eigen::MatrixXd M,
                 Eigen::MatrixXd G,
                 std::vector<double> breakpointsRadPerS,
                 std::vector<Eigen::MatrixXd> K,
                 std::vector<Eigen::MatrixXd> C);
  /// The assembled rotor: breakpoints are the union of the bearings' table speeds; the
  /// circulatory term of rotating damping is included (K(Omega) += Omega K_c).
  static ResponseSystem fromAssembler(const RotorAssembler& assembler);
  /// K_c, the stiffness per unit speed [rad/s] that K(Omega) adds (rotating damping):
  /// K(Omega) = K_interpolated(Omega) + Omega K_c. Empty (zero) by default.
  void setCirculatory(Eigen::MatrixXd circulatoryPerRadPerS);
  const Eigen::MatrixXd& circulatory() const { return m_Kc; }

  Eigen::Index size() const { return m_M.rows(); }
  const Eigen::MatrixXd& mass() const { return m_M; }
  const Eigen::MatrixXd& gyroscopic() const { return m_G; }
  bool speedDependent() const { return m_K.size() > 1; }
  const std::vector<double>& breakpointsRadPerS() const { return m_breaks; }

  /// K(Omega) and C(Omega) into preallocated matrices (no allocation when sized).
  void stiffnessDampingAt(double omegaRadPerS, Eigen::MatrixXd& K, Eigen::MatrixXd& C) const;
  /// All four matrices at a speed.
  SystemMatrices at(double omegaRadPerS) const;

  /// The Galerkin projection onto the columns of basis (n x r): Phi^T X Phi for every matrix.
  ResponseSystem projected(const Eigen::MatrixXd& basis) const;
  /// The rows and columns at these DOF indices (e.g. the lateral DOFs of a torsion model).
  ResponseSystem restricted(const std::vector<Eigen::Index>& dofs) const;

private:
  void interpolatedAt(double omegaRadPerS, Eigen::MatrixXd& K, Eigen::MatrixXd& C) const;

  Eigen::MatrixXd m_M, m_G;
  std::vector<double> m_breaks;
  std::vector<Eigen::MatrixXd> m_K, m_C;
  Eigen::MatrixXd m_Kc; ///< empty when there is no circulatory term
};

} // namespace rotortwin::sim
