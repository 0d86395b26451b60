#include "twin/RunFromSim.h"

#include "sim/ModelConditioning.h"

namespace rotortwin::twin
{
namespace
{
std::vector<std::complex<double>> shapeOf(const Eigen::VectorXcd& shape,
                                          const sim::DofLayout& layout,
                                          sim::Dof dof)
{
  std::vector<std::complex<double>> out;
  if (shape.size() == 0)
    return out;
  for (std::size_t n = 0; n < layout.nodeCount; ++n)
  {
    const auto i = static_cast<Eigen::Index>(layout.index(n, dof));
    out.push_back(i < shape.size() ? shape(i) : std::complex<double>{});
  }
  return out;
}
} // namespace

ModesRun modesRunOf(const sim::ModalAnalysis& analysis,
                    double speedRpm,
                    std::size_t count,
                    bool withShapes)
{
  const sim::RotorAssembler& assembler = analysis.assembler();
  ModesRun run;
  run.speedRpm = speedRpm;
  run.solver = analysis.solver() == sim::ModalSolver::Full ? "full" : "reduced";
  run.dofs = assembler.layout().size();
  run.nodePositionsM = assembler.mesh().nodePositionsM;
  const bool free = sim::laterallyFree(assembler);
  for (const sim::ComplexMode& m : analysis.modesAt(speedRpm, count, withShapes))
  {
    RunMode o;
    o.naturalFrequencyHz = m.naturalFrequencyHz;
    o.dampedFrequencyHz = m.dampedFrequencyHz;
    o.dampingRatio = m.dampingRatio;
    o.logDecrement = m.logDecrement;
    o.whirl = m.whirl;
    o.whirlIndex = m.whirlIndex;
    o.overdamped = m.overdamped;
    o.rigidBody = free && m.naturalFrequencyHz < 0.01;
    o.eigenvalue = m.eigenvalue;
    o.shapeX = shapeOf(m.shape, assembler.layout(), sim::Dof::X);
    o.shapeY = shapeOf(m.shape, assembler.layout(), sim::Dof::Y);
    run.modes.push_back(std::move(o));
  }
  return run;
}

RunCriticalSpeed runCriticalSpeedOf(const sim::CriticalSpeed& c)
{
  RunCriticalSpeed s;
  s.speedRpm = c.speedRpm;
  s.order = c.order;
  s.track = c.track;
  s.whirl = c.whirl;
  s.dampedFrequencyHz = c.frequencyHz;
  s.dampingRatio = c.dampingRatio;
  s.logDecrement = c.logDecrement;
  s.refinedOnFullModel = c.refinedOnFullModel;
  return s;
}

std::vector<RunCriticalSpeed> runCriticalSpeedsOf(const std::vector<sim::CriticalSpeed>& list)
{
  std::vector<RunCriticalSpeed> out;
  for (const auto& c : list)
    out.push_back(runCriticalSpeedOf(c));
  return out;
}

CampbellRun campbellRunOf(const sim::CampbellDiagram& diagram,
                          const std::vector<int>& orders,
                          const std::vector<sim::CriticalSpeed>& critical)
{
  CampbellRun run;
  run.speedsRpm = diagram.speedsRpm;
  run.orders = orders;
  for (const sim::CampbellTrack& t : diagram.tracks)
  {
    RunCampbellTrack track;
    track.whirl = t.whirl;
    for (const sim::CampbellPoint& p : t.points)
    {
      track.naturalFrequencyHz.push_back(p.naturalFrequencyHz);
      track.dampedFrequencyHz.push_back(p.dampedFrequencyHz);
      track.dampingRatio.push_back(p.dampingRatio);
      track.logDecrement.push_back(p.logDecrement);
      track.whirlPerSpeed.push_back(p.whirl);
    }
    run.tracks.push_back(std::move(track));
  }
  run.criticalSpeeds = runCriticalSpeedsOf(critical);
  return run;
}

} // namespace rotortwin::twin
