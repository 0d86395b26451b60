/// `compare LOG --model MODEL [--rpm R] [--keyphasor NAME] [--model-rpm R] [--json]`: the measured
/// 1x vector of every probe against the model's 1x unbalance response, by the twin's one rule
/// (twin/Comparison.h, shared with the Compare panel): amplitude error (model - measured) /
/// measured, the accuracy ratio chi = measured / model, and the phase difference measured minus
/// model in (-180, 180] degrees when the log has a keyphasor.
#include "CommandRegistry.h"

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

Json number(double v)
{
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

int runCompare(const Args& args)
{
  const std::string logPath = args.positional(0, "LOG");
  const model::Rotor rotor = model::readModelFile(args.required("model"));
  twin::ComparisonOptions options;
  options.vectors.speedRpm = args.number("rpm", options.vectors.speedRpm);
  options.vectors.keyphasorChannel = args.value("keyphasor").value_or("");
  options.modelSpeedRpm = args.number("model-rpm", options.modelSpeedRpm);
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
      rows.push_back({ { "probe", c.probe },
                       { "measured_m", c.measuredM },
                       { "model_m", c.modelM },
                       { "error_percent", number(c.errorPercent) },
                       { "chi", number(c.chi) },
                       { "measured_phase_deg", r.withPhase ? number(c.measuredPhaseDeg) : nullptr },
                       { "model_phase_deg", number(c.modelPhaseDeg) },
                       { "phase_difference_deg", number(c.phaseDifferenceDeg) } });
    j["probes"] = rows;
    j["notes"] = r.notes;
    std::cout << j.dump(2) << "\n";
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
      line.value("rpm", "R", "shaft speed [rpm]; default from the keyphasor");
      line.value("keyphasor", "NAME", "keyphasor channel; default the one the log names");
      line.value("model-rpm", "R", "speed of the model's response [rpm]; default the measured");
      line.json();
    },
    &runCompare }
};

} // namespace

} // namespace rotortwin::cli
