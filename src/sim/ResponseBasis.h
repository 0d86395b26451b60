#pragma once
/// A reduced basis for the forced-response analyses: the undamped, non-rotating modes of
/// (K_s, M) with K_s = (K + K^T)/2 at a reference speed (no gyroscopics, no damping),
/// mass-normalised (Phi^T M Phi = I), optionally augmented by static correction vectors.
///
/// A static correction vector is K_s^-1 f for a load pattern f, with its modal part removed and
/// M-normalised ("modal truncation augmentation"): it carries the quasi-static response of the
/// truncated high modes to that load, which makes a handful of modes accurate for forced
/// response. The projected system is Phi^T (M, C, G, K) Phi; it keeps the gyroscopic,
/// damping and cross-coupling terms of the full model, only the space is smaller.
///
/// Coupling corrections (couplingCorrections): the gyroscopic and damping forces of a kept mode,
/// Omega G phi_i and C phi_i, load the truncated modes too; their quasi-static response
/// K_s^-1 G phi_i and K_s^-1 C phi_i (modal part removed, M-normalised) is the residual
/// flexibility of the truncated modes to those forces (Craig's static correction applied to the
/// coupling terms, cf. Friswell et al., Dynamics of Rotating Machines, 2010, on modal truncation
/// of gyroscopic systems). Without it a gyroscopic rotor's forced response is off by the
/// truncated tilting modes' share: 0.94 % at 300 rad/s on Friswell's Example 5.9.2 with
/// 8 modes + load corrections; with it 5e-8 (tests/response/RotorResponseTest.cpp).
///
/// A correction whose Rayleigh quotient exceeds (1000 x the highest kept mode frequency)^2 is
/// dropped: it is the local deflection at a nearly rigid support and only adds a stiff mode.
///
/// Singular K (free-free or torsional rigid-body modes) is handled by a spectral shift: the
/// eigenproblem solved is (K_s + s M) phi = (w^2 + s) M phi, s = (2 pi * 1 Hz)^2.

#include "sim/ResponseSystem.h"

#include <Eigen/Dense>

#include <vector>

namespace rotortwin::sim
{

struct ResponseBasisOptions
{
  /// Number of modes kept (lowest first). Zero: keep every mode below cutoffRadPerS.
  int modeCount = 0;
  /// Keep modes with natural frequency below this [rad/s] when modeCount is zero.
  double cutoffRadPerS = 0.0;
  /// With the cut-off: keep at least this many modes.
  int minModeCount = 0;
  /// Speed [rad/s] at which K is taken for the eigenproblem (matters for speed-dependent
  /// bearings only).
  double referenceOmegaRadPerS = 0.0;
  /// Load patterns for static correction vectors (each of system size); may be empty.
  std::vector<Eigen::VectorXd> correctionLoads;
  /// Add the coupling corrections K_s^-1 G phi_i and K_s^-1 C phi_i of every kept mode (after
  /// the load corrections; those already in the span are dropped).
  bool couplingCorrections = false;
};

class ResponseBasis
{
public:
  /// Throws std::invalid_argument when M is not positive definite or no mode is selected.
  static ResponseBasis compute(const ResponseSystem& system, const ResponseBasisOptions& options);

  /// n x r, columns mass-normalised and M-orthogonal: modes first, then corrections.
  const Eigen::MatrixXd& vectors() const { return m_vectors; }
  Eigen::Index size() const { return m_vectors.cols(); }
  int modeCount() const { return m_modeCount; }
  int correctionCount() const { return static_cast<int>(m_vectors.cols()) - m_modeCount; }
  /// Undamped natural frequencies of the kept modes [rad/s], ascending.
  const Eigen::VectorXd& modalFrequenciesRadPerS() const { return m_frequencies; }
  /// Every undamped natural frequency of the full system [rad/s] (for reporting the cut-off).
  const Eigen::VectorXd& allFrequenciesRadPerS() const { return m_allFrequencies; }

private:
  Eigen::MatrixXd m_vectors;
  Eigen::VectorXd m_frequencies, m_allFrequencies;
  int m_modeCount = 0;
};

} // namespace rotortwin::sim
