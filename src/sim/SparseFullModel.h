#pragma once
/// The full finite-element model of a rotor in sparse form, for many solves at nearby speeds
/// (the full-model polish of the critical speeds). The matrices of RotorAssembler are banded
/// (node-major DOFs; a shaft element couples two neighbouring nodes, a disk or bearing acts on
/// one), so the speed-independent part (shaft, disks, drive: M, G, K, C) and the circulatory
/// stiffness K_c are converted to sparse once, and each speed adds only its bearing stamps:
///
///     K(Omega) = K_0 + sum_b K_b(Omega) + Omega K_c,   C(Omega) = C_0 + sum_b C_b(Omega),
///
/// (RotorSystem.h signs). Copying and scanning the dense n x n matrices per speed, which is what
/// this saves, cost more than the sparse LU itself.

#include "sim/RotorAssembler.h"
#include "sim/SparseHarmonicSolver.h"

#include <vector>

namespace rotortwin::sim
{

struct ComplexMode;

class SparseFullModel
{
public:
  /// The assembler must outlive this object.
  explicit SparseFullModel(const RotorAssembler& assembler);

  const RotorAssembler& assembler() const { return m_assembler; }
  /// M, C, G, K with the given bearing stamps and, with rotating damping, Omega K_c in K.
  SparseSystem at(double speedRpm, const std::vector<BearingStamp>& bearings) const;

private:
  const RotorAssembler& m_assembler;
  SparseSystem m_base;
  SparseMatrixD m_circulatory; ///< K_c, empty without rotating damping
};

/// refineWithFullModel (ModalAnalysis.h) on the sparse full model: the same iteration, the
/// same result to rounding.
ComplexMode refineWithFullModel(const SparseFullModel& model,
                                double speedRpm,
                                const std::vector<BearingStamp>& bearings,
                                const ComplexMode& approximate);

} // namespace rotortwin::sim
