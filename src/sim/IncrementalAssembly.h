#pragma once
/// The system matrices of a rotor that differs from a reference rotor only in parameters that
/// leave the mesh and the shaft alone, built without re-meshing or re-assembling the shaft:
///
///   bearing coefficients   K, C  += BearingElement(rotor) on the bearing node (per speed)
///   disk mass and inertias M, G  += RigidDiskElement(rotor) - RigidDiskElement(reference)
///   unbalance magnitude and phase: the load vector only
///
/// (DOF order and signs: RotorSystem.h; lateral DOFs only, no torsion, as the updater
/// assembles.) Used by the model updater's vector targets and their sensitivities
/// dR/dp = Cp Z^-1 (dF/dp - dZ/dp Q), with one factorization of Z per speed.

#include "model/Rotor.h"
#include "sim/RotorAssembler.h"
#include "sim/SparseHarmonicSolver.h"

#include <memory>
#include <string>
#include <vector>

namespace rotortwin::sim
{

class IncrementalAssembly
{
public:
  /// Meshes and assembles the reference rotor once.
  explicit IncrementalAssembly(const model::Rotor& reference);

  /// True when every path (ParameterPath text, "+"-joined parts included) is a bearing
  /// coefficient, a disk mass or inertia, or an unbalance magnitude or phase.
  static bool covers(const std::vector<std::string>& paths);

  /// M, C, G, K of `rotor` (the reference with covered parameters changed) at speedRpm.
  sim::SparseSystem at(const model::Rotor& rotor, double speedRpm) const;
  /// The 1x unbalance load vector of `rotor` at omega (forward pattern, HarmonicLoad.h).
  Eigen::VectorXcd unbalanceLoad(const model::Rotor& rotor, double omegaRadPerS) const;
  /// The same on any assembler whose mesh has nodes at the rotor's unbalances.
  static Eigen::VectorXcd unbalanceLoadOf(const RotorAssembler& assembler,
                                          const model::Rotor& rotor,
                                          double omegaRadPerS);
  /// Probe rows (model probe order) as a complex matrix.
  const Eigen::MatrixXcd& probeRows() const { return m_probeRows; }
  const RotorAssembler& assembler() const { return *m_assembler; }

private:
  model::Rotor m_reference;
  std::unique_ptr<RotorAssembler> m_assembler;
  sim::SparseSystem m_shaft; ///< reference speed-independent part (shaft, disks)
  std::vector<std::size_t> m_diskNodes;
  Eigen::MatrixXcd m_probeRows;
};

} // namespace rotortwin::sim
