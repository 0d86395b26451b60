#pragma once
/// Builds the matrices of M q'' + (C + Omega G) q' + K q = f (see RotorSystem.h for the DOF
/// ordering and signs) from a model::Rotor: Timoshenko shaft elements, rigid disks, linear
/// bearings, and for the torsional DOF the drive (motor inertia and coupling).
///
/// The shaft and disk parts do not depend on speed and are assembled once in the constructor;
/// bearing coefficients (constant or tabulated over speed) are added per call of at().

#include "sim/RotorSystem.h"

#include <Eigen/Dense>

#include <array>
#include <complex>
#include <memory>
#include <vector>

namespace rotortwin::sim
{

/// One bearing's contribution at one speed: K and C (see BearingElement.h) acting on the four
/// lateral DOFs (x, y, thetaX, thetaY) of its node, whose global indices are `dofs`.
struct BearingStamp
{
  std::array<std::size_t, 4> dofs{};
  Eigen::Matrix4d K = Eigen::Matrix4d::Zero();
  Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
};

class RotorAssembler
{
public:
  /// Meshes and assembles. The rotor is copied, so the assembler owns everything it refers to.
  /// Throws model::ModelError for an invalid rotor.
  explicit RotorAssembler(const model::Rotor& rotor, AssemblyOptions options = {});
  /// Assembles on a given mesh (its elements' materials must point into `rotor`; they are
  /// re-pointed to the assembler's copy). For validation and convergence studies.
  RotorAssembler(const model::Rotor& rotor, const model::Mesh& mesh, AssemblyOptions options = {});
  ~RotorAssembler();
  RotorAssembler(const RotorAssembler&) = delete;
  RotorAssembler& operator=(const RotorAssembler&) = delete;

  const model::Rotor& rotor() const;
  const model::Mesh& mesh() const;
  const DofLayout& layout() const;

  /// The matrices with bearing coefficients evaluated at speedRpm, and K including the
  /// circulatory term Omega K_c of rotating damping.
  SystemMatrices at(double speedRpm) const;
  /// K_c [N/m per rad/s]: the circulatory stiffness of rotating (internal) shaft damping per
  /// unit spin speed, K(Omega) = K + Omega K_c (model/Rotor.h Material). Zero without it. Not
  /// part of speedIndependent(): analyses that assemble from the parts add it themselves.
  const Eigen::MatrixXd& circulatoryPerRadPerS() const;
  /// True when any material has rotating damping (then K_c is not zero).
  bool hasRotatingDamping() const;
  /// The speed-independent part: shaft, disks, drive (M, G, and K, C without the bearings).
  const SystemMatrices& speedIndependent() const;
  /// The bearings at speedRpm, to be added to speedIndependent() K and C.
  std::vector<BearingStamp> bearingStamps(double speedRpm) const;
  /// Index of the node at this axial position (within 1e-9 m); throws std::out_of_range.
  std::size_t nodeAt(double positionM) const;
  /// Global indices of the lateral DOFs (x, y, thetaX, thetaY of every node), ascending.
  std::vector<std::size_t> lateralDofs() const;

  /// True when any bearing is tabulated over speed (then K and C change with speed).
  bool speedDependent() const;

  /// Row c such that a probe reading is c q (x cos a + y sin a at the probe's node).
  Eigen::RowVectorXd probeRow(const model::Probe& probe) const;
  /// Global index of a DOF at the node at this axial position (throws if no node there).
  std::size_t dofAt(double positionM, Dof dof) const;

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

} // namespace rotortwin::sim
