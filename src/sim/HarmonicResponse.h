#pragma once
/// Steady-state harmonic response of M q'' + (C + Omega G) q' + K q = Re(F e^{i n Omega t}):
///
///     Q = (K + i n Omega (C + Omega G) - (n Omega)^2 M)^-1 F(Omega),   q(t) = Re(Q e^{i n Omega
///     t})
///
/// (signs and DOF ordering of RotorSystem.h; phasor and phase-lag convention of HarmonicLoad.h).
/// The gyroscopic term is Omega G (spin speed), the excitation frequency n Omega. Solved either
/// on the full system or on a reduced basis (ResponseBasis): then Q = Phi (Phi^T Z Phi)^-1 Phi^T F.
///
/// Truncation error of a reduced solve (truncationErrorAt): one two-level correction step on the
/// full system, with Z the full dynamic stiffness and Q_r the reduced answer,
///     r = F - Z Q_r,   d = K_0^-1 r   (residual flexibility: the truncated modes respond
///                                      quasi-statically well below their frequencies),
///     d += Phi (Phi^T Z Phi)^-1 Phi^T (r - Z d)   (the kept modes' share of what is left),
/// and the estimate is |R d| / |R Q_r| over the outputs R (every DOF when there is none). K_0 is
/// K at the lowest breakpoint speed plus (2 pi 1 Hz)^2 M (a free-free rotor stays invertible).
/// Well below the truncated modes the step converges fast, so |R d| is close to the true error
/// (Friswell 5.9.2: 0.94 % true, 0.94 % estimated on an uncorrected basis).
///
/// correctedOutputsAt applies one such step to the reduced answer (the residual flexibility of
/// the truncated modes, iterated once: an error e becomes about e^2) and a second one only to
/// measure what is left, which it reports as the estimate. The full dynamic stiffness is formed
/// but never factorised: O(n^2) per speed against O(n^3) for the full solve.

#include "sim/HarmonicLoad.h"
#include "sim/ResponseSystem.h"

#include <Eigen/Dense>

#include <vector>

namespace rotortwin::sim
{

class HarmonicResponseSolver
{
public:
  /// outputRows: p x n (probe rows, reading = row q). basis: n x r, or empty for the full system.
  HarmonicResponseSolver(const ResponseSystem& system,
                         std::vector<HarmonicForcing> forcing,
                         Eigen::MatrixXd outputRows,
                         Eigen::MatrixXd basis = {});

  bool reduced() const { return m_basis.size() != 0; }
  /// Size of the system actually solved (n, or r when reduced).
  Eigen::Index workingSize() const { return m_system.size(); }
  Eigen::Index outputCount() const { return m_outputs.rows(); }
  /// The orders with a load, ascending.
  std::vector<int> orders() const;
  /// The system actually solved (the projected one when reduced).
  const ResponseSystem& workingSystem() const { return m_system; }

  /// Output phasors (probe readings) at spin speed omega for one order; zero when no load has
  /// that order. Throws std::runtime_error when the dynamic stiffness is singular.
  Eigen::VectorXcd outputsAt(double omegaRadPerS, int order) const;
  /// Phasors of every DOF of the full system.
  Eigen::VectorXcd dofAmplitudesAt(double omegaRadPerS, int order) const;
  /// Estimated relative error of the reduced answer at the outputs (see above); 0 for a full
  /// solve or an order without load. Costs a few n x n products, no n x n factorisation.
  double truncationErrorAt(double omegaRadPerS, int order) const;
  /// Output phasors of the reduced solve with one residual correction step (see above), and in
  /// *estimate the relative size of a further step (0 for a full solve).
  Eigen::VectorXcd correctedOutputsAt(double omegaRadPerS, int order, double* estimate) const;

private:
  struct CorrectedSolve
  {
    Eigen::VectorXcd q; ///< full DOF phasors after steps - 1 correction steps
    double estimate = 0.0;
  };
  /// The reduced solve followed by `steps` two-level steps; the last only measures.
  CorrectedSolve correctedSolve(double omega, int order, int steps) const;
  const HarmonicForcing* forcingOf(int order) const;
  Eigen::MatrixXcd workingDynamicStiffness(double omega, int order) const;
  Eigen::VectorXcd solveWorking(double omega, int order) const;

  ResponseSystem m_system;
  std::vector<HarmonicForcing> m_forcing; ///< in working coordinates
  Eigen::MatrixXcd m_outputs;             ///< in working coordinates
  Eigen::MatrixXd m_basis;
  // Kept for the truncation estimate of a reduced solver only.
  ResponseSystem m_full;
  std::vector<HarmonicForcing> m_fullForcing;
  Eigen::MatrixXd m_fullOutputs;
  Eigen::PartialPivLU<Eigen::MatrixXd> m_staticFlexibility;
};

} // namespace rotortwin::sim
