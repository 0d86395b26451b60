#include "sim/IncrementalAssembly.h"
#include "core/Conventions.h"

#include "sim/BearingElement.h"
#include "sim/HarmonicLoad.h"
#include "sim/ParameterPath.h"
#include "sim/ProbeReceptance.h"
#include "sim/RigidDiskElement.h"

#include <stdexcept>

#include <cmath>

namespace rotortwin::sim
{

IncrementalAssembly::IncrementalAssembly(const model::Rotor& reference)
  : m_reference(reference)
  , m_assembler(std::make_unique<RotorAssembler>(reference))
  , m_shaft(sim::SparseSystem::fromDense(m_assembler->speedIndependent()))
  , m_probeRows(sim::allProbeRows(*m_assembler).cast<std::complex<double>>())
{
  for (const auto& d : reference.disks)
    m_diskNodes.push_back(m_assembler->nodeAt(d.positionM));
}

bool IncrementalAssembly::covers(const std::vector<std::string>& paths)
{
  return everyAddressAffectsOnly(paths,
                                 { AddressEffect::BearingCoefficients,
                                   AddressEffect::DiskInertia,
                                   AddressEffect::UnbalanceLoad });
}

SparseSystem IncrementalAssembly::at(const model::Rotor& rotor, double speedRpm) const
{
  if (rotor.disks.size() != m_reference.disks.size() ||
      rotor.bearings.size() != m_reference.bearings.size())
    throw std::invalid_argument("incremental assembly: the rotor's disks or bearings differ");
  const auto n = static_cast<Eigen::Index>(m_assembler->layout().size());
  std::vector<Eigen::Triplet<double>> tm, tg, tk, tc;
  for (std::size_t d = 0; d < rotor.disks.size(); ++d)
  {
    const auto& a = rotor.disks[d];
    const auto& r = m_reference.disks[d];
    if (a.massKg == r.massKg && a.diametralInertiaKgM2 == r.diametralInertiaKgM2 &&
        a.polarInertiaKgM2 == r.polarInertiaKgM2)
      continue;
    const RigidDiskElement now{ a.massKg, a.diametralInertiaKgM2, a.polarInertiaKgM2 };
    const RigidDiskElement ref{ r.massKg, r.diametralInertiaKgM2, r.polarInertiaKgM2 };
    const Eigen::Matrix4d dm = now.mass() - ref.mass(), dg = now.gyroscopic() - ref.gyroscopic();
    const auto i0 = static_cast<int>(m_assembler->layout().index(m_diskNodes[d], Dof::X));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
      {
        if (dm(i, j) != 0.0)
          tm.emplace_back(i0 + i, i0 + j, dm(i, j));
        if (dg(i, j) != 0.0)
          tg.emplace_back(i0 + i, i0 + j, dg(i, j));
      }
  }
  const std::vector<BearingStamp> stamps = m_assembler->bearingStamps(speedRpm);
  for (std::size_t b = 0; b < stamps.size(); ++b)
  {
    const BearingElement element{ rotor.bearings[b].at(speedRpm) };
    const Eigen::Matrix4d kb = element.stiffness(), cb = element.damping();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
      {
        const auto r = static_cast<int>(stamps[b].dofs[static_cast<std::size_t>(i)]);
        const auto c = static_cast<int>(stamps[b].dofs[static_cast<std::size_t>(j)]);
        if (kb(i, j) != 0.0)
          tk.emplace_back(r, c, kb(i, j));
        if (cb(i, j) != 0.0)
          tc.emplace_back(r, c, cb(i, j));
      }
  }
  if (m_assembler->hasRotatingDamping())
  {
    // the circulatory term of rotating damping, K += Omega K_c (RotorAssembler.h)
    const double omega = radPerSFromRpm(speedRpm);
    const Eigen::MatrixXd& kc = m_assembler->circulatoryPerRadPerS();
    for (Eigen::Index c = 0; c < kc.cols(); ++c)
      for (Eigen::Index r = 0; r < kc.rows(); ++r)
        if (kc(r, c) != 0.0)
          tk.emplace_back(static_cast<int>(r), static_cast<int>(c), omega * kc(r, c));
  }
  auto plus = [n](const sim::SparseMatrixD& base, const std::vector<Eigen::Triplet<double>>& t)
  {
    if (t.empty())
      return base;
    sim::SparseMatrixD add(n, n);
    add.setFromTriplets(t.begin(), t.end());
    return sim::SparseMatrixD(base + add);
  };
  return { plus(m_shaft.M, tm), plus(m_shaft.C, tc), plus(m_shaft.G, tg), plus(m_shaft.K, tk) };
}

Eigen::VectorXcd IncrementalAssembly::unbalanceLoad(const model::Rotor& rotor, double omega) const
{
  return unbalanceLoadOf(*m_assembler, rotor, omega);
}

Eigen::VectorXcd IncrementalAssembly::unbalanceLoadOf(const RotorAssembler& assembler,
                                                      const model::Rotor& rotor,
                                                      double omega)
{
  const auto n = static_cast<Eigen::Index>(assembler.layout().size());
  const auto forcing = assembleForcing(
    unbalanceLoads(rotor), n, [&](double z, Dof d) { return assembler.dofAt(z, d); });
  for (const HarmonicForcing& f : forcing)
    if (f.order == 1)
      return f.at(omega);
  return Eigen::VectorXcd::Zero(n);
}

} // namespace rotortwin::sim
