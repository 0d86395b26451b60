#include "twin/ModelUpdate.h"

#include "core/Conventions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotortwin::twin
{

const OptionTable<ModelUpdateOptions>& modelUpdateOptionTable()
{
  static const OptionTable<ModelUpdateOptions> table{
    { "max-iterations",
      "Iterations at most",
      "Levenberg-Marquardt iterations at most",
      "",
      &ModelUpdateOptions::maxIterations,
      1,
      1000 },
  };
  return table;
}

void checkModelUpdateOptions(const ModelUpdateOptions& options)
{
  checkOptions(options, modelUpdateOptionTable());
}

std::vector<sim::updating::UpdateTarget> measuredVectorTargets(const model::Rotor& rotor,
                                                               const ModelUpdateInput& input,
                                                               double& speedRpm,
                                                               std::vector<std::string>& notes)
{
  std::vector<sim::updating::UpdateTarget> out;
  if (!input.log || input.logVectors.empty())
    return out;
  const std::string source = input.logSource.empty() ? input.log->sourcePath : input.logSource;
  const std::string noKeyphasor =
    source + ": no keyphasor channel: 1x vector targets need the phase from one (map it in the "
             "Import panel, or name it with --keyphasor)";
  if (!input.log->keyphasorChannel && input.vectors.keyphasorChannel.empty())
    throw std::runtime_error(noKeyphasor);
  if (rotor.unbalances.empty())
    throw std::runtime_error("the model has no unbalance: 1x vector targets compare the model's "
                             "unbalance response with " +
                             source + " (add one, or leave the vectors out)");
  NxVectorOptions measure = input.vectors;
  measure.orders = { 1 };
  const NxVectorResult v = measureNxVectors(*input.log, rotor, measure, input.mapping, source);
  if (!v.withPhase)
    throw std::runtime_error(noKeyphasor);
  speedRpm = v.speedRpm;
  notes.insert(notes.end(), v.notes.begin(), v.notes.end());
  for (const LogVectorTarget& wanted : input.logVectors)
  {
    const auto it = std::find_if(v.probes.begin(),
                                 v.probes.end(),
                                 [&](const ProbeVectors& p) { return p.probe == wanted.probe; });
    const std::complex<double> p =
      it == v.probes.end() ? std::complex<double>(NAN, NAN) : it->phasorM.front();
    if (it == v.probes.end() || !it->measured || !std::isfinite(p.real()) ||
        !std::isfinite(p.imag()) || !(std::abs(p) > 0.0))
    {
      notes.push_back("probe '" + wanted.probe + "': no 1x vector in " + source +
                      "; left out of the fit");
      continue;
    }
    sim::updating::UpdateTarget t;
    t.kind = sim::updating::UpdateTarget::Kind::Vector;
    t.weight = wanted.weight;
    t.probe = wanted.probe;
    t.speedRpm = v.speedRpm;
    t.amplitudeM = std::abs(p);
    t.phaseDeg = phaseLagDeg(p);
    out.push_back(t);
  }
  return out;
}

ModelUpdateRun updateModel(const model::Rotor& rotor,
                           const ModelUpdateInput& input,
                           const ModelUpdateOptions& options,
                           const ModelUpdateControl& control)
{
  checkModelUpdateOptions(options);
  if (input.parameterPaths.empty())
    throw std::invalid_argument("no model parameter to update");
  ModelUpdateRun run;
  run.targets = input.targets;
  const std::vector<sim::updating::UpdateTarget> measured =
    measuredVectorTargets(rotor, input, run.logSpeedRpm, run.notes);
  run.targets.insert(run.targets.end(), measured.begin(), measured.end());
  if (run.targets.empty())
    throw std::runtime_error(input.log && !input.logVectors.empty()
                               ? "no usable target: the log has none of the probes asked for"
                               : "no target to fit");
  const sim::updating::ModelUpdater updater(rotor, input.parameterPaths, run.targets);
  sim::updating::UpdateOptions o;
  o.maxIterations = options.maxIterations;
  o.progress = control.progress;
  o.cancelRequested = control.cancelRequested;
  run.result = updater.run(o);
  return run;
}

} // namespace rotortwin::twin
