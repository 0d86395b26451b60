#include "twin/Comparison.h"

#include "core/Conventions.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rotortwin::twin
{

ProbeComparison compareProbe(std::string probe,
                             std::complex<double> measuredM,
                             std::complex<double> modelM,
                             bool withPhase)
{
  ProbeComparison row;
  row.probe = std::move(probe);
  row.measuredM = std::abs(measuredM);
  row.modelM = std::abs(modelM);
  row.measuredPhaseDeg = phaseLagDeg(measuredM);
  row.modelPhaseDeg = phaseLagDeg(modelM);
  row.errorPercent = (row.modelM - row.measuredM) / row.measuredM * 100.0;
  row.chi = row.modelM > 0 ? row.measuredM / row.modelM : std::numeric_limits<double>::quiet_NaN();
  row.phaseDifferenceDeg = withPhase ? phaseDifferenceDeg(row.measuredPhaseDeg, row.modelPhaseDeg)
                                     : std::numeric_limits<double>::quiet_NaN();
  return row;
}

const OptionTable<ComparisonOptions>& comparisonOptionTable()
{
  static const OptionTable<ComparisonOptions> table{
    { "model-rpm",
      "Model speed",
      "speed of the model's response; 0 = the measured speed",
      "rpm",
      &ComparisonOptions::modelSpeedRpm,
      0.0,
      1e6 },
  };
  return table;
}

ComparisonResult compareWithModel(const io::RigLog& log,
                                  const model::Rotor& rotor,
                                  const ComparisonOptions& options,
                                  const std::vector<ProbeChannel>& mapping,
                                  std::string source)
{
  checkOptions(options, comparisonOptionTable());
  if (rotor.unbalances.empty())
    throw std::invalid_argument("the model has no unbalance: it has no 1x response to compare " +
                                std::string(source.empty() ? log.sourcePath : source) +
                                " with (add an unbalance to the model)");
  NxVectorOptions vectors = options.vectors;
  vectors.orders = { 1 };
  const NxVectorResult measured = measureNxVectors(log, rotor, vectors, mapping, source);
  ComparisonResult out;
  out.source = measured.source;
  out.speedRpm = measured.speedRpm;
  out.modelSpeedRpm = options.modelSpeedRpm > 0.0 ? options.modelSpeedRpm : measured.speedRpm;
  out.withPhase = measured.withPhase;
  out.notes = measured.notes;
  const sim::RotorAssembler assembler(rotor);
  const Eigen::VectorXcd model = sim::unbalanceProbePhasors(assembler, out.modelSpeedRpm);
  for (std::size_t p = 0; p < measured.probes.size(); ++p)
  {
    const ProbeVectors& v = measured.probes[p];
    if (!v.measured)
      continue;
    out.rows.push_back(compareProbe(
      v.probe, v.phasorM.front(), model(static_cast<Eigen::Index>(p)), measured.withPhase));
  }
  return out;
}

} // namespace rotortwin::twin
