#include "twin/LoadCaseSweep.h"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace rotortwin::twin
{

LoadCaseSweepResult runLoadCaseSweep(const model::Rotor& rotor,
                                     const LoadCaseSweepOptions& options,
                                     const io::RigLog* log,
                                     const std::string& source,
                                     const std::vector<ProbeChannel>& mapping,
                                     const JobControl& control)
{
  LoadCaseSweepResult out;
  sim::faults::SweepConfig config = options.sweep;
  std::optional<sim::faults::MeasuredAmplitudes> measured;
  if (options.measured == LoadCaseSweepOptions::Measured::ThesisDigest)
  {
    measured = sim::faults::digestMeasured20Hz();
    config.speedRpm = measured->speedRpm;
  }
  else if (options.measured == LoadCaseSweepOptions::Measured::Log)
  {
    if (!log)
      throw std::runtime_error("the load-case study is compared with a log, but none is given");
    if (!log->keyphasorChannel)
      throw std::runtime_error(source + ": no keyphasor channel: 1x vectors need one (map it in "
                                        "the import panel)");
    NxVectorOptions measure;
    measure.orders = { 1, 2 };
    const NxVectorResult v = measureNxVectors(*log, rotor, measure, mapping, source);
    out.notes = v.notes;
    config.speedRpm = v.speedRpm;
    sim::faults::MeasuredAmplitudes a;
    a.speedRpm = v.speedRpm;
    for (const auto& p : v.probes)
      if (std::isfinite(p.phasorM[0].real()) && std::isfinite(p.phasorM[0].imag()))
      {
        a.probes.push_back(p.probe);
        a.amplitudeM.push_back(std::abs(p.phasorM[0]));
      }
    measured = a;
  }
  const sim::faults::LoadCaseStudy study(rotor, config);
  std::vector<sim::faults::SweepItem> items;
  const std::size_t n = study.itemCount();
  for (std::size_t i = 0; i < n; ++i)
  {
    control.checkCancel();
    items.push_back(study.runItem(i));
    control.report(double(i + 1) / double(n));
  }
  out.sweep = sim::faults::finishSweep(config, study.probeNames(), std::move(items), measured);
  return out;
}

} // namespace rotortwin::twin
