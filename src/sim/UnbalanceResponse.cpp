#include "sim/UnbalanceResponse.h"
#include "core/Conventions.h"

#include "sim/RotorAssembler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

namespace
{
constexpr double kRpmToRadPerS = radPerSFromRpm(1.0);
}

Eigen::MatrixXd probeRows(const RotorAssembler& assembler, std::vector<std::string>* names)
{
  const auto& probes = assembler.rotor().probes;
  const auto n = static_cast<Eigen::Index>(assembler.layout().size());
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(probes.size()), n);
  for (std::size_t i = 0; i < probes.size(); ++i)
  {
    rows.row(static_cast<Eigen::Index>(i)) = assembler.probeRow(probes[i]);
    if (names)
      names->push_back(probes[i].name);
  }
  return rows;
}

std::vector<Eigen::VectorXd> bearingCorrectionLoads(const RotorAssembler& assembler)
{
  std::vector<double> speeds{ 0.0 };
  for (const auto& b : assembler.rotor().bearings)
    speeds.insert(speeds.end(), b.speedsRpm.begin(), b.speedsRpm.end());
  const auto n = static_cast<Eigen::Index>(assembler.layout().size());
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  for (double s : speeds)
    for (const auto& stamp : assembler.bearingStamps(s))
      for (int i = 0; i < 4; ++i)
        if (stamp.K.row(i).norm() + stamp.C.row(i).norm() + stamp.K.col(i).norm() +
              stamp.C.col(i).norm() >
            0.0)
          used[stamp.dofs[static_cast<std::size_t>(i)]] = true;
  std::vector<Eigen::VectorXd> loads;
  for (Eigen::Index i = 0; i < n; ++i)
    if (used[static_cast<std::size_t>(i)])
      loads.push_back(Eigen::VectorXd::Unit(n, i));
  return loads;
}

UnbalanceResponse::UnbalanceResponse(const RotorAssembler& assembler,
                                     std::vector<HarmonicLoad> loads,
                                     double maxSpeedRpm,
                                     UnbalanceResponseOptions options)
  : m_assembler(assembler)
  , m_options(std::move(options))
{
  if (loads.empty())
    throw std::invalid_argument("harmonic response: the model has no unbalance or load");
  if (!std::isfinite(maxSpeedRpm) || maxSpeedRpm < 0)
    throw std::invalid_argument("harmonic response: maximum speed must be finite and >= 0");
  const ResponseSystem system = ResponseSystem::fromAssembler(assembler);
  const auto n = system.size();
  auto forcing = assembleForcing(loads, n, [&](double z, Dof d) { return assembler.dofAt(z, d); });
  const Eigen::MatrixXd rows = probeRows(assembler, &m_probeNames);

  Eigen::MatrixXd basisVectors;
  if (m_options.reduced)
  {
    int maxOrder = 1;
    for (const auto& l : loads)
      maxOrder = std::max(maxOrder, l.order);
    ResponseBasisOptions bo;
    bo.cutoffRadPerS =
      m_options.cutoffFactor * maxOrder * std::max(maxSpeedRpm, 1.0) * kRpmToRadPerS;
    bo.referenceOmegaRadPerS = 0.5 * maxSpeedRpm * kRpmToRadPerS;
    for (const auto& f : forcing)
      for (const Eigen::VectorXcd* v : { &f.constant, &f.perOmegaSquared })
        if (v->norm() > 0)
        {
          bo.correctionLoads.push_back(v->real());
          bo.correctionLoads.push_back(v->imag());
        }
    for (auto& v : bearingCorrectionLoads(assembler))
      bo.correctionLoads.push_back(std::move(v));
    bo.modeCount = m_options.modeCount;
    bo.minModeCount = m_options.minModes;
    bo.couplingCorrections = true;
    m_basis = ResponseBasis::compute(system, bo);
    basisVectors = m_basis.vectors();
  }
  m_solver = std::make_unique<HarmonicResponseSolver>(
    system, std::move(forcing), rows, std::move(basisVectors));
}

UnbalanceResponse::~UnbalanceResponse() = default;

std::vector<HarmonicSweep> UnbalanceResponse::sweep(const std::vector<double>& speedsRpm) const
{
  std::vector<double> omegas;
  for (double s : speedsRpm)
  {
    if (!std::isfinite(s) || s < 0)
      throw std::invalid_argument("harmonic response: speeds must be finite and >= 0 rpm");
    omegas.push_back(s * kRpmToRadPerS);
  }
  std::sort(omegas.begin(), omegas.end());
  omegas.erase(std::unique(omegas.begin(), omegas.end()), omegas.end());
  std::vector<HarmonicSweep> sweeps;
  for (int order : m_solver->orders())
  {
    // A reduced solve gets one residual-flexibility correction step on the full model (the
    // estimate is what a second step would still change, kept per speed).
    std::vector<std::pair<double, double>> estimates;
    const OutputEvaluator evaluate = [&](double w)
    {
      if (!m_solver->reduced())
        return m_solver->outputsAt(w, order);
      double e = 0.0;
      Eigen::VectorXcd y = m_solver->correctedOutputsAt(w, order, &e);
      estimates.emplace_back(w, e);
      return y;
    };
    SpeedGridOptions grid = m_options.grid;
    grid.refine = m_options.refine;
    if (m_options.refine && m_options.resonanceHints && omegas.size() >= 2)
    {
      const auto hints =
        resonanceHints(m_solver->workingSystem(), order, omegas.front(), omegas.back());
      grid.hints.insert(grid.hints.end(), hints.begin(), hints.end());
    }
    const auto samples = sampleSpeedGrid(omegas, evaluate, grid);
    HarmonicSweep sw;
    sw.order = order;
    sw.probePhasors.resize(static_cast<Eigen::Index>(samples.size()), m_solver->outputCount());
    for (std::size_t i = 0; i < samples.size(); ++i)
    {
      sw.speedsRpm.push_back(samples[i].omegaRadPerS / kRpmToRadPerS);
      sw.added.push_back(samples[i].added);
      if (m_solver->outputCount() > 0)
        sw.probePhasors.row(static_cast<Eigen::Index>(i)) = samples[i].outputs.transpose();
    }
    for (const auto& p : findPeaks(samples, evaluate))
      sw.peaks.push_back({ static_cast<std::size_t>(p.output),
                           p.omegaRadPerS / kRpmToRadPerS,
                           amplitudeOf(p.phasor),
                           phaseLagDegOf(p.phasor) });
    for (const auto& [w, e] : estimates)
      if (!(e <= sw.truncationError))
      {
        sw.truncationError = e;
        sw.truncationErrorSpeedRpm = w / kRpmToRadPerS;
      }
    std::sort(sw.peaks.begin(),
              sw.peaks.end(),
              [](const auto& a, const auto& b) { return a.speedRpm < b.speedRpm; });
    sweeps.push_back(std::move(sw));
  }
  return sweeps;
}

} // namespace rotortwin::sim
