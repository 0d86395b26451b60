#include "workbench/SteadyStateModel.h"
#include "core/Conventions.h"

#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"
#include "sim/HarmonicLoad.h"
#include "sim/LiveResponseModel.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotortwin::workbench
{

std::vector<double> linearSpeeds(double first, double last, int count)
{
  std::vector<double> s;
  if (count <= 1)
    return { first };
  for (int i = 0; i < count; ++i)
    s.push_back(first + (last - first) * i / (count - 1));
  return s;
}

SteadyStateSession::SteadyStateSession() = default;
SteadyStateSession::~SteadyStateSession() = default;

SteadyStateResult SteadyStateSession::compute(const SteadyStateRequest& request)
{
  SteadyStateResult result;
  QElapsedTimer timer;
  timer.start();
  try
  {
    if (request.rotor.unbalances.empty())
    {
      result.error = "the model has no unbalance: add one in the model editor";
      return result;
    }
    // The sweep includes the operating speed (its point is on the Bode curve too).
    std::vector<double> speeds = request.speedsRpm;
    speeds.push_back(request.operatingSpeedRpm);
    std::sort(speeds.begin(), speeds.end());
    speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
    for (double s : speeds)
      if (!std::isfinite(s) || s < 0)
        throw std::invalid_argument("speeds must be finite and >= 0 rpm");
    const double top = std::max(speeds.back(), 1.0);
    if (!m_model || !m_model->covers(top) || !m_model->applyEdits(request.rotor))
    {
      m_model.reset();
      sim::LiveResponseSettings settings;
      settings.maxSpeedRpm = top;
      m_model = std::make_unique<sim::LiveResponseModel>(request.rotor, settings);
      ++m_builds;
    }
    sim::LiveResponseRequest live;
    live.speedsRpm = speeds;
    live.operatingSpeedRpm = request.operatingSpeedRpm;
    if (request.campbell && speeds.size() > 1)
    {
      live.campbellSpeedsRpm =
        linearSpeeds(speeds.front(), speeds.back(), std::max(2, request.campbellSpeeds));
      live.campbellModes = static_cast<std::size_t>(std::max(1, request.campbellModes));
    }
    const sim::LiveResponse r = m_model->evaluate(live);

    result.probeNames = m_model->probeNames();
    for (const auto& p : request.rotor.probes)
      result.probeAnglesDeg.push_back(p.angleDeg);
    result.speedsRpm = r.speedsRpm;
    for (Eigen::Index s = 0; s < r.probePhasors.rows(); ++s)
    {
      std::vector<std::complex<double>> row;
      for (Eigen::Index p = 0; p < r.probePhasors.cols(); ++p)
        row.push_back(r.probePhasors(s, p));
      result.probePhasors.push_back(std::move(row));
    }
    for (const auto& peak : r.peaks)
      result.peakSpeedsRpm.push_back(peak.speedRpm);
    result.operatingSpeedRpm = r.operatingSpeedRpm;
    for (Eigen::Index p = 0; p < r.operatingProbePhasors.size(); ++p)
      result.operatingProbePhasors.push_back(r.operatingProbePhasors(p));
    result.nodePositionsM = m_model->nodePositionsM();
    for (Eigen::Index k = 0; k < r.operatingNodeX.size(); ++k)
    {
      result.nodeX.push_back(r.operatingNodeX(k));
      result.nodeY.push_back(r.operatingNodeY(k));
    }
    result.campbellSpeedsRpm = r.campbell.speedsRpm;
    for (const auto& track : r.campbell.tracks)
    {
      SteadyStateResult::CampbellLine line;
      line.whirl = sim::toString(track.whirl);
      for (const auto& pt : track.points)
        line.frequencyHz.push_back(pt.dampedFrequencyHz);
      result.campbellLines.push_back(std::move(line));
    }
    for (const auto& c : r.criticalSpeeds)
    {
      result.criticalSpeedsRpm.push_back(c.speedRpm);
      result.criticalFrequenciesHz.push_back(c.frequencyHz);
    }
  }
  catch (const std::exception& e)
  {
    result = SteadyStateResult{};
    result.error = e.what();
  }
  result.computeMs = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  return result;
}

SteadyStateResult computeSteadyState(const SteadyStateRequest& request)
{
  if (!request.refine)
  {
    SteadyStateSession session;
    return session.compute(request);
  }
  SteadyStateResult result;
  QElapsedTimer timer;
  timer.start();
  try
  {
    const auto loads = sim::unbalanceLoads(request.rotor);
    if (loads.empty())
    {
      result.error = "the model has no unbalance: add one in the model editor";
      return result;
    }
    sim::RotorAssembler assembler(request.rotor);
    std::vector<double> speeds = request.speedsRpm;
    speeds.push_back(request.operatingSpeedRpm);
    std::sort(speeds.begin(), speeds.end());
    speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
    sim::UnbalanceResponseOptions options;
    options.refine = request.refine;
    options.resonanceHints = request.refine;
    options.grid.refine = request.refine;
    sim::UnbalanceResponse response(assembler, loads, speeds.back(), options);
    const auto sweeps = response.sweep(speeds);
    result.probeNames = response.probeNames();
    for (const auto& p : request.rotor.probes)
      result.probeAnglesDeg.push_back(p.angleDeg);
    for (const auto& sweep : sweeps)
    {
      if (sweep.order != 1)
        continue;
      result.speedsRpm = sweep.speedsRpm;
      for (Eigen::Index s = 0; s < sweep.probePhasors.rows(); ++s)
      {
        std::vector<std::complex<double>> row;
        for (Eigen::Index p = 0; p < sweep.probePhasors.cols(); ++p)
          row.push_back(sweep.probePhasors(s, p));
        result.probePhasors.push_back(std::move(row));
      }
      for (const auto& peak : sweep.peaks)
        result.peakSpeedsRpm.push_back(peak.speedRpm);
    }
    const double omega = radPerSFromRpm(request.operatingSpeedRpm);
    const Eigen::VectorXcd outputs = response.solver().outputsAt(omega, 1);
    for (Eigen::Index p = 0; p < outputs.size(); ++p)
      result.operatingProbePhasors.push_back(outputs(p));
    const Eigen::VectorXcd q = response.solver().dofAmplitudesAt(omega, 1);
    const auto& layout = assembler.layout();
    result.nodePositionsM = assembler.mesh().nodePositionsM;
    for (std::size_t n = 0; n < layout.nodeCount; ++n)
    {
      result.nodeX.push_back(q(static_cast<Eigen::Index>(layout.index(n, sim::Dof::X))));
      result.nodeY.push_back(q(static_cast<Eigen::Index>(layout.index(n, sim::Dof::Y))));
    }
    result.operatingSpeedRpm = request.operatingSpeedRpm;
    if (request.campbell && speeds.size() > 1)
    {
      sim::ModalAnalysis modal(assembler);
      const auto campbellSpeeds =
        linearSpeeds(speeds.front(), speeds.back(), std::max(2, request.campbellSpeeds));
      sim::CampbellOptions co;
      co.modeCount = static_cast<std::size_t>(request.campbellModes);
      const auto diagram = sim::computeCampbell(modal, campbellSpeeds, co);
      result.campbellSpeedsRpm = diagram.speedsRpm;
      for (const auto& track : diagram.tracks)
      {
        SteadyStateResult::CampbellLine line;
        line.whirl = sim::toString(track.whirl);
        for (const auto& pt : track.points)
          line.frequencyHz.push_back(pt.dampedFrequencyHz);
        result.campbellLines.push_back(std::move(line));
      }
      sim::CriticalSpeedOptions cso;
      cso.minRpm = speeds.front();
      cso.maxRpm = speeds.back();
      cso.gridSpeeds = static_cast<std::size_t>(std::max(2, request.campbellSpeeds));
      cso.modeCount = static_cast<std::size_t>(request.campbellModes);
      cso.polishWithFullModel = false;
      for (const auto& c : sim::findCriticalSpeeds(modal, cso))
      {
        result.criticalSpeedsRpm.push_back(c.speedRpm);
        result.criticalFrequenciesHz.push_back(c.frequencyHz);
      }
    }
  }
  catch (const std::exception& e)
  {
    result.error = e.what();
  }
  result.computeMs = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  return result;
}

} // namespace rotortwin::workbench
