/// `rotortwin-cli balance`: where the unbalance is and what to mount (sim/balancing), and
/// `rotortwin-cli balance-campaign`: the identification of a labelled campaign's known
/// unbalances by the three methods, scored (the table in docs/balancing.md).
#include "BalanceInput.h"
#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "core/Conventions.h"
#include "io/AtomicFile.h"
#include "model/ModelFile.h"
#include "sim/balancing/BalancingCalibration.h"
#include "sim/balancing/BalancingPlan.h"
#include "sim/balancing/CampaignScores.h"
#include "twin/Balancing.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace rotortwin::cli
{

namespace
{
namespace sb = sim::balancing;
using nlohmann::ordered_json;
using Complex = std::complex<double>;

std::vector<std::string> planesOf(const Args& args, const model::Rotor& rotor)
{
  std::vector<std::string> planes;
  if (auto p = args.value("planes"))
    planes = splitList(*p);
  else
    for (const auto& d : rotor.disks)
      planes.push_back(d.name);
  if (planes.empty())
    throw UsageError("--planes: name at least one disk to balance on");
  for (const auto& name : planes)
    if (std::none_of(rotor.disks.begin(),
                     rotor.disks.end(),
                     [&](const model::Disk& d) { return d.name == name; }))
    {
      std::string known;
      for (const auto& d : rotor.disks)
        known += (known.empty() ? "'" : ", '") + d.name + "'";
      throw UsageError("--planes: the model has no disk '" + name + "' (its disks: " + known + ")");
    }
  return planes;
}

std::vector<double> screwMassesOf(const Args& args)
{
  if (auto s = args.value("screws-g"))
  {
    std::vector<double> out;
    for (const auto& item : splitList(*s))
    {
      const double g = parseNumber(item, "--screws-g");
      if (!(g > 0.0))
        throw UsageError("--screws-g: a screw mass must be positive grams, not '" + item + "'");
      out.push_back(g * 1e-3);
    }
    return out;
  }
  return sb::defaultScrewMassesKg();
}

int runBalance(const Args& args)
{
  const std::string modelPath = args.positional(0, "MODEL");
  const std::string vectorsPath = args.positional(1, "VECTORS");
  twin::BalancingOptions o;
  o.rotor = model::readModelFile(modelPath);
  o.modelPath = modelPath;
  o.planes = planesOf(args, o.rotor);
  o.calibrationPath = args.value("calibration").value_or("");
  o.method = args.value("method").value_or("");
  if (!o.method.empty() && o.method != "model" && o.method != "icm" && o.method != "hybrid")
    throw UsageError("--method: '" + o.method + "' is none of model, icm, hybrid");
  if (!o.method.empty() && o.method != "model" && o.calibrationPath.empty() &&
      !std::filesystem::exists(sb::calibrationPathFor(modelPath)))
    throw UsageError("--method " + o.method + ": no balancing calibration beside the model (" +
                     sb::calibrationPathFor(modelPath) +
                     "); give one with --calibration or use --method model");
  const std::string runPrefix = args.value("run").value_or("");
  o.state = { vectorsPath, runPrefix };
  if (auto ref = args.value("reference"))
    o.subtract = { *ref, "" };
  if (auto probes = args.value("probes"))
    o.probes = splitList(*probes);
  o.screwMassesKg = screwMassesOf(args);
  o.maxHolesPerPlane = static_cast<int>(args.wholeNumber("max-holes", 2, 1, 1000));
  twin::BalancingResult r;
  try
  {
    r = twin::runBalancing(o);
  }
  catch (const std::runtime_error& e)
  {
    const std::string what = e.what();
    if (!runPrefix.empty() && what.find("run name starting with") != std::string::npos)
      throw UsageError("--run: " + what);
    if (what.find("holds no 1X vector of the probes chosen") != std::string::npos &&
        args.value("probes"))
      throw UsageError("--probes: " + what);
    throw;
  }
  const std::string method = r.methodUsed;
  const auto& plan = r.plan;
  const auto& channels = r.channels;
  const auto& missing = r.channelsWithoutCalibration;
  const sb::BalancingFrame frame = r.frame;
  const double rotorMassKg = r.rotorMassKg;
  std::string bookkeeping;
  for (const auto& line : twin::bookkeepingLines(o, r))
    bookkeeping += (bookkeeping.empty() ? "" : " ") + line;

  const std::string senseText = sb::toString(frame.sense);
  if (args.flag("json"))
  {
    ordered_json j;
    j["model"] = modelPath;
    j["vectors"] = vectorsPath;
    j["method"] = method;
    j["frame"] = { { "angle_sense", senseText },
                   { "keyphasor_offset_deg", frame.keyphasorOffsetDeg },
                   { "source",
                     r.frameSource == "calibration" ? r.calibrationSource : r.frameSource } };
    j["bookkeeping"] = bookkeeping;
    j["condition_number"] = plan.estimate.conditionNumber;
    j["residual_relative"] = plan.estimate.residualRelative;
    auto pj = ordered_json::array();
    for (std::size_t d = 0; d < plan.estimate.planes.size(); ++d)
    {
      const auto& e = plan.estimate.planes[d];
      const auto& c = plan.corrections[d];
      auto holes = ordered_json::array();
      for (const auto& s : c.split.screws)
        holes.push_back(
          { { "hole", s.hole }, { "angle_deg", s.angleDeg }, { "mass_g", s.massKg * 1e3 } });
      const auto num = [](double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(); };
      pj.push_back({ { "name", e.plane },
                     { "unbalance_g_mm", e.magnitudeGmm() },
                     { "unbalance_angle_deg", e.angleDeg() },
                     { "unbalance_g_mm_std", num(e.stdMagnitudeKgM * 1e6) },
                     { "unbalance_angle_deg_std", num(e.stdAngleDeg) },
                     { "correction",
                       { { "g_mm", std::abs(c.correctionKgM) * 1e6 },
                         { "angle_deg", sb::angleDegOf(c.correctionKgM) },
                         { "holes", holes },
                         { "residual_g_mm", c.split.residualKgM * 1e6 } } } });
    }
    j["planes"] = pj;
    auto vj = ordered_json::array();
    for (const auto& p : plan.predictions)
      vj.push_back({ { "probe", p.channel.probe },
                     { "speed_rpm", p.channel.speedRpm },
                     { "before_um", std::abs(p.beforeM) * 1e6 },
                     { "before_phase_lag_deg", phaseLagDeg(p.beforeM) },
                     { "after_um", std::abs(p.afterM) * 1e6 },
                     { "after_phase_lag_deg", phaseLagDeg(p.afterM) } });
    j["predicted"] = vj;
    if (plan.gradeKnown)
      j["iso_21940_11"] = { { "rotor_mass_kg", rotorMassKg },
                            { "speed_rpm", plan.serviceSpeedRpm },
                            { "grade_before_mm_s", plan.gradeBefore.gradeMmPerS },
                            { "equivalent_before_mm_s", plan.gradeBefore.equivalentMmPerS },
                            { "grade_after_mm_s", plan.gradeAfter.gradeMmPerS },
                            { "equivalent_after_mm_s", plan.gradeAfter.equivalentMmPerS } };
    j["channels_without_calibration"] = missing;
    printJson(j, JsonLayout::Compact);
    return 0;
  }

  std::cout << "Balancing " << vectorsPath << (runPrefix.empty() ? "" : " (run " + runPrefix + ")")
            << " with the " << method << " influence matrix (" << channels.size()
            << " probe vectors, condition number " << fmt("%.1f", plan.estimate.conditionNumber)
            << ")\n";
  std::cout << "Bookkeeping: " << bookkeeping << "\n";
  for (std::size_t d = 0; d < plan.estimate.planes.size(); ++d)
  {
    const auto& e = plan.estimate.planes[d];
    const auto& c = plan.corrections[d];
    std::cout << "  " << e.plane << ": unbalance " << fmt("%.2f", e.magnitudeGmm()) << " g mm ("
              << fmt("+- %.2f", e.stdMagnitudeKgM * 1e6) << ") at " << fmt("%.1f", e.angleDeg())
              << " deg (" << fmt("+- %.1f", e.stdAngleDeg) << ")\n";
    std::cout << "    correction " << fmt("%.2f", std::abs(c.correctionKgM) * 1e6) << " g mm at "
              << fmt("%.1f", sb::angleDegOf(c.correctionKgM)) << " deg:";
    if (c.split.screws.empty())
      std::cout << " nothing to mount";
    for (const auto& s : c.split.screws)
      std::cout << " " << fmt("%.2f g", s.massKg * 1e3) << " in hole " << s.hole << " ("
                << fmt("%.1f deg", s.angleDeg) << ")";
    std::cout << "; residual " << fmt("%.2f", c.split.residualKgM * 1e6) << " g mm\n";
  }
  if (plan.gradeKnown)
    std::cout << "ISO 21940-11 at " << fmt("%.0f", plan.serviceSpeedRpm) << " rpm, rotor "
              << fmt("%.2f", rotorMassKg) << " kg: G "
              << fmt("%.3g", plan.gradeBefore.equivalentMmPerS) << " (grade G "
              << fmt("%g", plan.gradeBefore.gradeMmPerS) << ") before, G "
              << fmt("%.3g", plan.gradeAfter.equivalentMmPerS) << " (grade G "
              << fmt("%g", plan.gradeAfter.gradeMmPerS) << ") after\n";
  std::cout << "Predicted 1X after the correction (um 0-pk at phase lag deg):\n";
  for (const auto& p : plan.predictions)
    std::cout << "  " << p.channel.probe << " " << fmt("%6.0f", p.channel.speedRpm)
              << " rpm: " << fmt("%7.3f", std::abs(p.beforeM) * 1e6) << " at "
              << fmt("%5.1f", phaseLagDeg(p.beforeM)) << " -> "
              << fmt("%7.3f", std::abs(p.afterM) * 1e6) << " at "
              << fmt("%5.1f", phaseLagDeg(p.afterM)) << "\n";
  if (!missing.empty())
  {
    std::cout << "Not in the calibration (left out):";
    for (const auto& m : missing)
      std::cout << " " << m << ";";
    std::cout << "\n";
  }
  return 0;
}

std::string polar(Complex gmm)
{
  return fmt("%.1f", std::abs(gmm)) + " @ " + fmt("%.0f", sb::angleDegOf(gmm));
}

/// The markdown report of a campaign's scores.
std::string campaignMarkdown(const sb::CampaignScores& s,
                             const std::vector<sb::MethodSummary>& repeatability,
                             int resamples,
                             const std::string& features,
                             const std::string& modelPath,
                             double priorStd)
{
  std::ostringstream o;
  o << "Made by `rotortwin-cli balance-campaign " << features << " " << modelPath
    << " --out <this file>` from the shared files only.\n\n";
  o << "Rig frame fitted to the " << s.trialConditions
    << " trial conditions (single-disk weights and the baseline): hole scale counted "
    << sb::toString(s.frame.frame.sense) << ", keyphasor offset "
    << fmt("%.1f", s.frame.frame.keyphasorOffsetDeg) << " deg, twin gain "
    << fmt("%.3f", s.frame.twinGain) << " (measured over modelled response), relative residual "
    << fmt("%.3f", s.frame.residualRelative)
    << " (other sense: " << fmt("%.3f", s.frame.otherSenseResidual)
    << "). ICM condition number over both speeds: " << fmt("%.2f", s.icmConditionNumber)
    << ". Hybrid prior relative standard deviation " << fmt("%.2f", priorStd) << ".\n\n";
  o << "| method | RMSE g mm | MAE g mm | magnitude RMSE g mm | phase error deg (U >= 24 g mm) | "
       "R2 "
       "| points |\n|---|---|---|---|---|---|---|\n";
  o << "| author's ICM (published, whole campaign) | 8.81 | 6.46 | | 22.9 | 0.623 | |\n";
  for (const auto& m : s.summaries)
    o << "| " << m.method << (m.method == "icm" ? " (leave-one-condition-out)" : "") << " | "
      << fmt("%.2f", m.rmseGmm) << " | " << fmt("%.2f", m.maeGmm) << " | "
      << fmt("%.2f", m.magnitudeRmseGmm) << " | " << fmt("%.1f", m.phaseErrorDeg) << " ("
      << m.phasePoints << ") | " << fmt("%.3f", m.r2) << " | " << m.points << " |\n";
  if (!repeatability.empty())
  {
    o << "\nRepeatability of these figures (standard deviation over " << resamples
      << " bootstrap resamplings of the repeated acquisitions, seed 12):\n\n| method | RMSE | MAE "
         "| magnitude RMSE | phase error | R2 |\n|---|---|---|---|---|---|\n";
    for (const auto& m : repeatability)
      o << "| " << m.method << " | " << fmt("%.3f", m.rmseGmm) << " | " << fmt("%.3f", m.maeGmm)
        << " | " << fmt("%.3f", m.magnitudeRmseGmm) << " | " << fmt("%.2f", m.phaseErrorDeg)
        << " | " << fmt("%.4f", m.r2) << " |\n";
  }
  {
    double sum = 0.0;
    std::size_t n = 0;
    for (const auto& c : s.conditions)
      for (Eigen::Index d = 0; d < c.truthKgM.size(); ++d)
        if (std::abs(c.truthKgM(d)) > 0.0 && std::isfinite(c.stdMagnitudeKgM[0](d)))
        {
          sum += c.stdMagnitudeKgM[0](d) * 1e6;
          ++n;
        }
    if (n)
      o << "\nMean standard deviation of an ICM estimate's magnitude from the scatter of its "
           "condition's repeated acquisitions: "
        << fmt("%.2f", sum / static_cast<double>(n)) << " g mm.\n";
  }
  o << "\nPer condition (g mm @ deg on the hole scale; disk 1 / disk 2):\n\n";
  o << "| condition | config | truth | icm | model | hybrid |\n|---|---|---|---|---|---|\n";
  for (const auto& c : s.conditions)
  {
    o << "| " << c.name << " | " << c.config << " | " << polar(c.truthKgM(0) * 1e6) << " / "
      << polar(c.truthKgM(1) * 1e6);
    for (const auto& e : c.estimatesKgM)
      o << " | " << polar(e(0) * 1e6) << " / " << polar(e(1) * 1e6);
    o << " |\n";
  }
  return o.str();
}

int runBalanceCampaign(const Args& args)
{
  const std::string features = args.positional(0, "FEATURES");
  const std::string modelPath = args.positional(1, "MODEL");
  const model::Rotor rotor = model::readModelFile(modelPath);
  const io::VectorTable table = readBalancingTable(features);
  const auto channels = sb::channelsOf(recordsOf(table));
  const auto conditions = campaignConditions(table, channels);
  std::vector<std::string> planes;
  for (const auto& d : rotor.disks)
    planes.push_back(d.name);
  if (planes.size() != 2)
    throw std::runtime_error(modelPath + ": the campaign loads two disks; the model has " +
                             std::to_string(planes.size()));
  sb::CampaignScoreOptions so;
  so.hybridPriorRelativeStd = args.number("prior-std", so.hybridPriorRelativeStd);
  const Eigen::MatrixXcd h = sb::twinResponses(rotor, channels, planes);
  const sb::CampaignScores s = sb::scoreCampaign(conditions, h, channels, planes, so);
  const int resamples = static_cast<int>(args.wholeNumber("repeatability", 20, 0, 100000));
  const auto repeatability =
    resamples > 1 ? sb::summaryRepeatability(conditions, h, channels, planes, so, resamples)
                  : std::vector<sb::MethodSummary>{};
  const std::string md =
    campaignMarkdown(s, repeatability, resamples, features, modelPath, so.hybridPriorRelativeStd);
  if (auto out = args.value("out"))
    io::writeFileAtomically(*out, md);

  if (auto calPath = args.value("write-calibration"))
  {
    std::vector<sb::BalancingRun> trials;
    for (const auto& c : conditions)
      if (c.isTrial)
        trials.push_back(c.run);
    sb::BalancingCalibration cal;
    cal.source = std::filesystem::path(features).filename().string() + " (RK 4 campaign, " +
                 std::to_string(trials.size()) + " trial conditions)";
    cal.frame = s.frame.frame;
    const auto best =
      std::min_element(s.summaries.begin(),
                       s.summaries.end(),
                       [](const auto& a, const auto& b) { return a.rmseGmm < b.rmseGmm; });
    cal.defaultMethod = best->method;
    cal.notes = { "Trained by rotortwin-cli balance-campaign on every trial condition (single-disk "
                  "weights D1, D2 and the baseline) of the shared campaign; the default method "
                  "scored the lowest RMSE leave-one-condition-out (docs/balancing.md).",
                  "Coefficients in work phasors (docs/balancing.md): metres per kg m." };
    cal.matrices["icm"] = sb::fitInfluenceMatrix(trials, channels, planes, cal.frame);
    sb::HybridOptions ho;
    ho.priorRelativeStd = so.hybridPriorRelativeStd;
    cal.matrices["hybrid"] = sb::hybridInfluenceMatrix(
      sb::twinInfluenceMatrix(h, channels, planes, cal.frame), trials, ho);
    io::writeFileAtomically(*calPath, sb::writeCalibrationJson(cal));
  }

  if (args.flag("json"))
  {
    ordered_json j;
    j["features"] = features;
    j["model"] = modelPath;
    j["frame"] = { { "angle_sense", sb::toString(s.frame.frame.sense) },
                   { "keyphasor_offset_deg", s.frame.frame.keyphasorOffsetDeg },
                   { "twin_gain", s.frame.twinGain } };
    j["icm_condition_number"] = s.icmConditionNumber;
    auto sj = ordered_json::array();
    for (const auto& m : s.summaries)
      sj.push_back({ { "method", m.method },
                     { "rmse_g_mm", m.rmseGmm },
                     { "mae_g_mm", m.maeGmm },
                     { "magnitude_rmse_g_mm", m.magnitudeRmseGmm },
                     { "phase_error_deg", m.phaseErrorDeg },
                     { "r2", m.r2 },
                     { "points", m.points },
                     { "phase_points", m.phasePoints } });
    j["summary"] = sj;
    auto rj = ordered_json::array();
    for (const auto& m : repeatability)
      rj.push_back({ { "method", m.method },
                     { "rmse_g_mm", m.rmseGmm },
                     { "mae_g_mm", m.maeGmm },
                     { "magnitude_rmse_g_mm", m.magnitudeRmseGmm },
                     { "phase_error_deg", m.phaseErrorDeg },
                     { "r2", m.r2 } });
    j["repeatability_std"] = rj;
    j["repeatability_resamples"] = resamples;
    auto cj = ordered_json::array();
    for (const auto& c : s.conditions)
    {
      ordered_json e = ordered_json::object();
      for (std::size_t k = 0; k < s.methods.size(); ++k)
        e[s.methods[k]] = { { "disk1_g_mm", std::abs(c.estimatesKgM[k](0)) * 1e6 },
                            { "disk1_angle_deg", sb::angleDegOf(c.estimatesKgM[k](0)) },
                            { "disk2_g_mm", std::abs(c.estimatesKgM[k](1)) * 1e6 },
                            { "disk2_angle_deg", sb::angleDegOf(c.estimatesKgM[k](1)) } };
      cj.push_back({ { "condition", c.name }, { "config", c.config }, { "estimates", e } });
    }
    j["conditions"] = cj;
    printJson(j, JsonLayout::Compact);
  }
  else
  {
    std::cout << md;
  }
  return 0;
}

const CommandRegistrar balanceCommand{
  { "balance",
    "the unbalance per plane from 1X vectors and the screws to mount in the disk holes",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model (*.rotor.json)");
      line.positional("VECTORS", "the measured 1X vectors (a vector table)");
      line.value("reference", "VECTORS", "a run to subtract (e.g. the slow roll)");
      line.value("planes", "NAME,NAME", "the disks balanced on; default every disk");
      line.value("method",
                 "model|icm|hybrid",
                 "the twin's influence, measured influence coefficients, or both; default the "
                 "calibration's, else model");
      line.value("run", "PREFIX", "use the rows whose run name starts with PREFIX");
      line.value("probes", "P,P", "use only these probes");
      line.value("calibration", "FILE", "balancing calibration; default the one beside the model");
      line.value("screws-g", "G,G,...", "the screw masses at hand [g]; default the kit's");
      line.value("max-holes", "N", "holes used per plane at most; default 2");
      line.json();
    },
    &runBalance }
};
const CommandRegistrar balanceCampaignCommand{
  { "balance-campaign",
    "identify a labelled campaign's known unbalances by ICM, twin and hybrid, scored",
    [](CommandLine& line)
    {
      line.positional("FEATURES", "the campaign's labelled 1X vectors (a vector table)");
      line.positional("MODEL", "the rotor model with two disks (*.rotor.json)");
      line.value("out", "FILE.md", "write the scores as a Markdown table");
      line.value("write-calibration", "FILE", "write the balancing calibration learned");
      line.value("prior-std", "S", "hybrid: relative standard deviation of the twin prior");
      line.value("repeatability", "N", "bootstrap resamples of the scores; default 20");
      line.json();
    },
    &runBalanceCampaign }
};

} // namespace
} // namespace rotortwin::cli
