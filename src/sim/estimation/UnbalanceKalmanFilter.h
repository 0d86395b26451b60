#pragma once
/// Kalman filter for the unbalance in every disk plane, on complex 1x phasors, one update per
/// shaft revolution: the force part of the augmented Kalman filter of Lourens et al.
/// (Mech. Syst. Signal Process. 27, 2012) with the modal state at its 1x steady state.
///
/// State (complex, one per disk plane d): u_d = m e e^{i phi} [kg m], the unbalance of plane d
/// at angle phi (from +x towards +y at the keyphasor, model/Rotor.h). Random walk:
///     u_k = u_{k-1} + w_k,   E[w w^H] = Q_k = q dt_k I   (q [kg^2 m^2 / s], dt_k the time since
///                                                        the previous revolution).
/// Measurement (complex, one per probe): the revolution's 1x reading phasors,
///     y_k = H(Omega_k) u_k + v_k,   E[v v^H] = R = diag(sigma_p^2)   [m^2],
/// H the twin's influence at the measured speed (PlaneInfluenceTable.h). Why the modal state
/// drops out: with the reduced coordinates p and r x r dynamic stiffness Z_r(Omega), the 1x
/// steady state is p = Z_r^{-1} Phi^T F u, so the AKF's state [p; u] is determined by u once
/// the transient of a change (time constant 1 / (zeta omega_n), a few revolutions on the RK 4)
/// has decayed; y = C p then gives y = H u with H = C Z_r^{-1} Phi^T F. The transient right
/// after a step is seen as measurement noise for those revolutions (docs/tracking-filter.md).
///
/// Noise is circular complex Gaussian (E[v v^T] = 0): for the phasor of a revolution of white
/// probe noise that holds, and the complex filter below is then the exact Kalman filter of the
/// equivalent real problem of twice the size.
///     S = H P H^H + R,  K = P H^H S^{-1},  u += K (y - H u),
///     P = (I - K H) P (I - K H)^H + K R K^H          (Joseph form, stays Hermitian PSD).
/// The normalised innovation squared NIS = nu^H S^{-1} nu is Gamma(m, 1) distributed (m the
/// number of probes that measured), i.e. 2 NIS ~ chi^2(2m), when the filter is consistent.

#include <Eigen/Dense>

#include <complex>

namespace rotortwin::sim::estimation
{

/// What one update saw.
struct UnbalanceFilterUpdate
{
  /// nu = y - H u_prior, in the probe order; NaN where the probe did not measure.
  Eigen::VectorXcd innovation;
  /// The prediction H u_prior [m].
  Eigen::VectorXcd prediction;
  /// nu^H S^{-1} nu over the probes that measured.
  double nis = 0.0;
  /// Number of probes used.
  int measured = 0;
  /// H^H S^{-1} nu (planes) and H^H S^{-1} H (planes x planes) over the probes used: the
  /// terms of the generalised likelihood ratio for a step in the unbalance (UnbalanceTracker.h).
  Eigen::VectorXcd informationInnovation;
  Eigen::MatrixXcd information;
};

class UnbalanceKalmanFilter
{
public:
  /// Throws std::invalid_argument for no plane, a size mismatch, or a prior that is not finite
  /// or not positive.
  UnbalanceKalmanFilter(const Eigen::VectorXcd& initialKgM, double initialStdKgM);

  /// Time update: P += q dt I. Throws std::invalid_argument for negative or non-finite values.
  void predict(double randomWalkVarianceKgM2PerS, double dtS);
  /// Measurement update with H (probes x planes) and y (probes); probes whose y is NaN or whose
  /// variance is not positive are skipped. Returns the innovation and NIS; with no probe it
  /// changes nothing (measured = 0).
  UnbalanceFilterUpdate update(const Eigen::MatrixXcd& influence,
                               const Eigen::VectorXcd& measuredM,
                               const Eigen::VectorXd& noiseVarianceM2);
  /// Add variance to the planes in `planes` (a change was detected there; see
  /// UnbalanceTracker.h), so that the next revolutions re-estimate them.
  void inflate(const Eigen::VectorXd& addedVarianceKgM2);

  const Eigen::VectorXcd& estimateKgM() const { return m_u; }
  const Eigen::MatrixXcd& covarianceKgM2() const { return m_P; }
  Eigen::Index planeCount() const { return m_u.size(); }

private:
  Eigen::VectorXcd m_u;
  Eigen::MatrixXcd m_P;
  // Work space of the update (kept to avoid allocating per revolution).
  Eigen::MatrixXcd m_H, m_S, m_PHt, m_K, m_IKH;
  Eigen::VectorXcd m_nu;
};

} // namespace rotortwin::sim::estimation
