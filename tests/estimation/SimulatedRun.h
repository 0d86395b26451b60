#pragma once
/// A simulated run of the RK 4 two-disk kit (models/rk4-two-disk.rotor.json) for the tracking
/// tests, one record per revolution, computed WITHOUT the tracking twin's reduced basis: the
/// 1x phasors are the steady-state response of the full finite-element model (the dense
/// dynamic stiffness of all DOFs, sim::solveHarmonic) to the true unbalance at that moment,
/// plus circular Gaussian noise per probe and revolution.
///
/// Noise level: 0.46 um (sqrt of E|v|^2), the revolution-to-revolution scatter of the real
/// RK 4 1x vector in the published campaign's top-speed dwell (tests/data/real ...
/// rk4-unbalance-campaign/runup_bode.csv, the 6085 revolutions above 4900 rpm: 1x mean
/// 0.78 um, complex standard deviation 0.456 um; computed when this test was written).
/// The step's transient (time constant 1 / (zeta omega_n), about 0.2 s) is not simulated: each
/// revolution is at its steady state.

#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"

#include <Eigen/Dense>

#include <complex>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <vector>

namespace rotortwin::test
{

constexpr double kCampaignNoiseStdM = 0.456e-6;

/// Unbalance m e e^{i phi} [kg m] from g mm and degrees.
inline std::complex<double> unbalanceGmm(double gmm, double deg)
{
  return std::polar(gmm * 1e-6, deg * std::numbers::pi / 180.0);
}

struct SimulatedRevolution
{
  double timeS = 0.0, speedRpm = 0.0;
  Eigen::VectorXcd oneX, twoX;
  /// Noise-free full-model response at the probes and the disk/bearing stations (x and y).
  Eigen::VectorXcd exactOneX, stationX, stationY;
  Eigen::VectorXcd trueUnbalanceKgM;
};

/// The full FE model's 1x response of `rotor` with the unbalance u (one per disk) at a speed.
class FullModelResponse
{
public:
  explicit FullModelResponse(const model::Rotor& rotor)
    : m_assembler(rotor)
    , m_rotor(rotor)
  {
    m_probeRows = sim::allProbeRows(m_assembler).cast<std::complex<double>>();
  }

  /// Probe phasors, and the stations' x and y phasors (the disks, then the bearings). The
  /// response to a unit unbalance per disk is kept per speed (linear in u).
  void at(double speedRpm,
          const Eigen::VectorXcd& u,
          Eigen::VectorXcd& probes,
          Eigen::VectorXcd& stationX,
          Eigen::VectorXcd& stationY) const
  {
    auto it = m_cache.find(speedRpm);
    if (it == m_cache.end())
    {
      const auto d = static_cast<Eigen::Index>(m_rotor.disks.size());
      Unit unit;
      for (Eigen::Index j = 0; j < d; ++j)
      {
        Eigen::VectorXcd e = Eigen::VectorXcd::Zero(d), p, x, y;
        e(j) = 1.0;
        solve(speedRpm, e, p, x, y);
        if (j == 0)
        {
          unit.probes.resize(p.size(), d);
          unit.x.resize(x.size(), d);
          unit.y.resize(y.size(), d);
        }
        unit.probes.col(j) = p;
        unit.x.col(j) = x;
        unit.y.col(j) = y;
      }
      it = m_cache.emplace(speedRpm, std::move(unit)).first;
    }
    probes = it->second.probes * u;
    stationX = it->second.x * u;
    stationY = it->second.y * u;
  }

  const model::Rotor& rotor() const { return m_rotor; }

private:
  struct Unit
  {
    Eigen::MatrixXcd probes, x, y;
  };

  void solve(double speedRpm,
             const Eigen::VectorXcd& u,
             Eigen::VectorXcd& probes,
             Eigen::VectorXcd& stationX,
             Eigen::VectorXcd& stationY) const
  {
    const auto n = static_cast<Eigen::Index>(m_assembler.layout().size());
    const double w = rotortwin::radPerSFromRpm(speedRpm);
    // Forward unbalance: F_x = m e Omega^2 e^{i phi}, F_y = -i F_x (HarmonicLoad.h).
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
    for (std::size_t d = 0; d < m_rotor.disks.size(); ++d)
    {
      const double z = m_rotor.disks[d].positionM;
      const std::complex<double> fx = w * w * u(static_cast<Eigen::Index>(d));
      f(static_cast<Eigen::Index>(m_assembler.dofAt(z, sim::Dof::X))) += fx;
      f(static_cast<Eigen::Index>(m_assembler.dofAt(z, sim::Dof::Y))) +=
        std::complex<double>(0, -1) * fx;
    }
    const Eigen::VectorXcd q = sim::solveHarmonic(m_assembler.at(speedRpm), f, w, 1);
    probes = m_probeRows * q;
    std::vector<double> z;
    for (const auto& d : m_rotor.disks)
      z.push_back(d.positionM);
    for (const auto& b : m_rotor.bearings)
      z.push_back(b.positionM);
    stationX.resize(static_cast<Eigen::Index>(z.size()));
    stationY.resize(static_cast<Eigen::Index>(z.size()));
    for (std::size_t s = 0; s < z.size(); ++s)
    {
      stationX(static_cast<Eigen::Index>(s)) =
        q(static_cast<Eigen::Index>(m_assembler.dofAt(z[s], sim::Dof::X)));
      stationY(static_cast<Eigen::Index>(s)) =
        q(static_cast<Eigen::Index>(m_assembler.dofAt(z[s], sim::Dof::Y)));
    }
  }

  sim::RotorAssembler m_assembler;
  mutable std::map<double, Unit> m_cache;
  model::Rotor m_rotor;
  Eigen::MatrixXcd m_probeRows;
};

struct SimulatedRunSpec
{
  double durationS = 12.0;
  /// Speed at time t [rpm].
  std::function<double(double)> speedRpm = [](double) { return 1206.0; };
  /// True unbalance per disk at time t [kg m].
  std::function<Eigen::VectorXcd(double)> unbalance;
  /// 2x phasor per probe at time t [m] (none: zero 2x plus noise).
  std::function<Eigen::VectorXcd(double)> twoX;
  double noiseStdM = kCampaignNoiseStdM;
  unsigned seed = 14;
};

/// One record per revolution: revolution k starts at t_k and lasts 60 / speed(t_k) s.
inline std::vector<SimulatedRevolution> simulateRun(const FullModelResponse& model,
                                                    const SimulatedRunSpec& spec)
{
  std::mt19937 rng(spec.seed);
  // Circular complex noise: real and imaginary parts each N(0, sigma^2 / 2).
  std::normal_distribution<double> normal(0.0, spec.noiseStdM / std::sqrt(2.0));
  const auto p = static_cast<Eigen::Index>(model.rotor().probes.size());
  auto noise = [&]
  {
    Eigen::VectorXcd v(p);
    for (Eigen::Index i = 0; i < p; ++i)
      v(i) = { normal(rng), normal(rng) };
    return v;
  };
  std::vector<SimulatedRevolution> run;
  for (double t = 0.0; t < spec.durationS;)
  {
    SimulatedRevolution r;
    r.timeS = t;
    r.speedRpm = spec.speedRpm(t);
    r.trueUnbalanceKgM = spec.unbalance(t);
    model.at(r.speedRpm, r.trueUnbalanceKgM, r.exactOneX, r.stationX, r.stationY);
    r.oneX = r.exactOneX + noise();
    r.twoX = (spec.twoX ? spec.twoX(t) : Eigen::VectorXcd(Eigen::VectorXcd::Zero(p))) + noise();
    run.push_back(std::move(r));
    t += 60.0 / run.back().speedRpm;
  }
  return run;
}

} // namespace rotortwin::test
