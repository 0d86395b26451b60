#pragma once
/// Dense harmonic solves of the assembled rotor (the sparse ones: SparseHarmonicSolver.h).
/// Probe receptances of the assembled rotor at one spin speed and harmonic order: the complex
/// matrix P (probes x DOFs) that maps a phasor load vector F at order n to the probe phasors,
///
///     R = P F,   P = Cp Z^-1,   Z(n, Omega) = K + i n Omega (C + Omega G) - (n Omega)^2 M
///     (DynamicStiffness.h),
///
/// for M q'' + (C + Omega G) q' + K q = Re(F e^{i n Omega t}) (RotorSystem.h signs, phasor
/// convention of HarmonicLoad.h). Cp holds the probe rows (reading = x cos a + y sin a).
/// P is obtained from one LU of Z^T and one solve per probe, so every candidate load position
/// costs nothing extra: the column of P at a DOF is the probe response to a unit load there.
/// Order 0 is the static case (Z = K).

#include "core/Conventions.h"
#include "sim/DynamicStiffness.h"
#include "sim/RotorAssembler.h"

#include <Eigen/Dense>

#include <complex>

namespace rotortwin::sim
{

/// P = Cp Z^-1 (probes x DOFs). Throws std::runtime_error when Z is singular.
Eigen::MatrixXcd probeReceptance(const SystemMatrices& matrices,
                                 const Eigen::MatrixXd& probeRows,
                                 double omegaRadPerS,
                                 int order);

/// Full DOF response Q = Z^-1 F. Throws std::runtime_error when Z is singular.
Eigen::VectorXcd solveHarmonic(const SystemMatrices& matrices,
                               const Eigen::VectorXcd& load,
                               double omegaRadPerS,
                               int order);

/// Probe phasors (model probe order) of the rotor's unbalances at one speed: R = Cp Z^-1 F,
/// F the forward 1x unbalance forces (HarmonicLoad.h). Zero when the rotor has no unbalance.
Eigen::VectorXcd unbalanceProbePhasors(const RotorAssembler& assembler, double speedRpm);

/// The probe rows of every model probe (probes x DOFs).
Eigen::MatrixXd allProbeRows(const RotorAssembler& assembler);

} // namespace rotortwin::sim
