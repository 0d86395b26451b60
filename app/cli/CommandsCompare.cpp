/// `compare LOG --model MODEL [--rpm R] [--keyphasor NAME] [--model-rpm R] [--json]`: the measured
/// 1x vector of every probe against the model's 1x unbalance response, by the twin's one rule
/// (twin/Comparison.h, shared with the Compare panel): amplitude error (model - measured) /
/// measured, the accuracy ratio chi = measured / model, and the phase difference measured minus
/// model in (-180, 180] degrees when the log has a keyphasor.
#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "OptionBinding.h"

#include "io/RigLogReader.h"
#include "model/ModelFile.h"
#include "twin/Comparison.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace rotortwin::cli
{

namespace
{
using Json = nlohmann::ordered_json;

int runCompare(const Args& args)
{
  const std::string logPath = args.positional(0, "LOG");
  const model::Rotor rotor = model::readModelFile(args.required("model"));
  twin::ComparisonOptions options;
  readOptions(args, twin::nxVectorOptionTable(), options.vectors);
  readOptions(args, twin::comparisonOptionTable(), options);
  const io::RigLog log = io::readRigLog(logPath);
  twin::ComparisonResult r;
  try
  {
    r = twin::compareWithModel(log, rotor, options, {}, logPath);
  }
  catch (const twin::OptionError& e)
  {
    throw UsageError(e.what());
  }
  if (args.flag("json"))
  {
    Json j;
    j["file"] = logPath;
    j["model"] = rotor.name;
    j["speed_rpm"] = r.speedRpm;
    j["model_speed_rpm"] = r.modelSpeedRpm;
    j["with_phase"] = r.withPhase;
    j["amplitude_kind"] = "zero_to_peak";
    j["phase_convention"] = "lag from the keyphasor pulse, degrees; difference = measured - model "
                            "in (-180, 180]";
    Json rows = Json::array();
    for (const auto& c : r.rows)
      rows.push_back(
        { { "probe", c.probe },
          { "measured_m", c.measuredM },
          { "model_m", c.modelM },
          { "error_percent", jsonNumber(c.errorPercent) },
          { "chi", jsonNumber(c.chi) },
          { "measured_phase_deg", r.withPhase ? jsonNumber(c.measuredPhaseDeg) : nullptr },
          { "model_phase_deg", jsonNumber(c.modelPhaseDeg) },
          { "phase_difference_deg", jsonNumber(c.phaseDifferenceDeg) } });
    j["probes"] = rows;
    j["notes"] = r.notes;
    printJson(j);
    return 0;
  }
  std::printf("compare %s with %s: measured at %.1f rpm, model at %.1f rpm%s\n",
              logPath.c_str(),
              rotor.name.c_str(),
              r.speedRpm,
              r.modelSpeedRpm,
              r.withPhase ? "" : " (no keyphasor: amplitudes only)");
  std::printf("  probe      measured um  model um   error %%   chi     meas deg  model deg  "
              "diff deg\n");
  for (const auto& c : r.rows)
  {
    std::printf("  %-10s %10.3f  %9.3f  %7.1f  %6.3f",
                c.probe.c_str(),
                c.measuredM * 1e6,
                c.modelM * 1e6,
                c.errorPercent,
                c.chi);
    if (r.withPhase)
      std::printf(
        "  %8.1f  %9.1f  %+8.1f", c.measuredPhaseDeg, c.modelPhaseDeg, c.phaseDifferenceDeg);
    std::printf("\n");
  }
  for (const auto& n : r.notes)
    std::printf("  note: %s\n", n.c_str());
  return 0;
}

const CommandRegistrar kCompare{
  { "compare",
    "the measured 1x vector of every probe against the model's unbalance response: amplitude "
    "error, accuracy ratio and phase difference (measured minus model)",
    [](CommandLine& line)
    {
      line.positional("LOG", "the measured rig log");
      line.requiredValue("model", "MODEL", "the model (*.rotor.json)");
      declareOptions(line, twin::nxVectorOptionTable());
      declareOptions(line, twin::comparisonOptionTable());
      line.json();
    },
    &runCompare }
};

} // namespace

} // namespace rotortwin::cli
