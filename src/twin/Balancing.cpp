#include "twin/Balancing.h"

#include "io/VectorTable.h"
#include "sim/balancing/BalancingCalibration.h"
#include "sim/balancing/BalancingInput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rotortwin::twin
{

namespace
{
namespace sb = sim::balancing;

std::string fmt(const char* format, double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::vector<sb::VectorRecord> readRecords(const BalancingStep& step,
                                          const std::string& what,
                                          const std::vector<std::string>& probes)
{
  if (step.path.empty())
    throw std::runtime_error(what + ": no vector file given");
  io::VectorTable table = io::readVectorTable(step.path);
  // The campaign's features file: its response to the added mass (docs/vector-tables.md).
  if (table.mappingName == "rk4-campaign-features")
    table = io::readVectorTable(step.path, io::shippedVectorMapping("rk4-campaign-response"));
  std::vector<sb::VectorRecord> out;
  for (const auto& v : table.vectors)
  {
    const std::string run = v.row < table.rowRuns.size() ? table.rowRuns[v.row] : std::string();
    if (v.order != 1 || (!step.run.empty() && run.rfind(step.run, 0) != 0))
      continue;
    if (!probes.empty() && std::find(probes.begin(), probes.end(), v.probe) == probes.end())
      continue;
    out.push_back({ v.probe, v.speedRpm, v.phasorM, run });
  }
  if (out.empty())
    throw std::runtime_error(
      step.run.empty()
        ? what + ": " + step.path + " holds no 1X vector of the probes chosen"
        : what + ": no row of " + step.path + " has a run name starting with '" + step.run + "'");
  return out;
}

void checkCancel(const std::atomic<bool>* cancel)
{
  if (cancel && cancel->load())
    throw BalancingCancelled();
}

/// The calibration matrix's rows for the measured channels and its columns for the planes.
sb::InfluenceMatrix restricted(const sb::InfluenceMatrix& cal,
                               const std::vector<sb::BalancingChannel>& channels,
                               const std::vector<std::string>& planes,
                               std::vector<std::size_t>& keep,
                               std::vector<std::string>& missing)
{
  sb::InfluenceMatrix m = cal;
  m.channels.clear();
  m.planes = planes;
  std::vector<Eigen::Index> rows, cols;
  for (const auto& p : planes)
  {
    const auto it = std::find(cal.planes.begin(), cal.planes.end(), p);
    if (it == cal.planes.end())
      throw std::runtime_error("the balancing calibration has no plane '" + p + "'");
    cols.push_back(it - cal.planes.begin());
  }
  for (std::size_t i = 0; i < channels.size(); ++i)
  {
    const int k = cal.findChannel(channels[i].probe, channels[i].speedRpm);
    if (k < 0)
    {
      missing.push_back(channels[i].probe + " at " + fmt("%.0f", channels[i].speedRpm) + " rpm");
      continue;
    }
    keep.push_back(i);
    rows.push_back(k);
    m.channels.push_back(channels[i]);
  }
  const auto R = static_cast<Eigen::Index>(rows.size());
  const auto P = static_cast<Eigen::Index>(cols.size());
  m.coefficients.resize(R, P);
  m.referenceM.resize(R);
  m.sigmaM.resize(R);
  for (Eigen::Index r = 0; r < R; ++r)
  {
    const Eigen::Index row = rows[static_cast<std::size_t>(r)];
    for (Eigen::Index d = 0; d < P; ++d)
      m.coefficients(r, d) = cal.coefficients(row, cols[static_cast<std::size_t>(d)]);
    m.referenceM(r) = cal.referenceM(row);
    m.sigmaM(r) = cal.sigmaM(row);
  }
  return m;
}
} // namespace

BalancingResult runBalancing(const BalancingOptions& in, const std::atomic<bool>* cancel)
{
  BalancingResult out;
  std::vector<std::string> planes = in.planes;
  if (planes.empty())
    for (const auto& d : in.rotor.disks)
      planes.push_back(d.name);
  if (planes.empty())
    throw std::runtime_error("the model has no disk to balance on");
  for (const auto& p : planes)
    if (std::none_of(in.rotor.disks.begin(),
                     in.rotor.disks.end(),
                     [&](const model::Disk& d) { return d.name == p; }))
    {
      std::string known;
      for (const auto& d : in.rotor.disks)
        known += (known.empty() ? "'" : ", '") + d.name + "'";
      throw std::invalid_argument("the model has no disk '" + p + "' (its disks: " + known + ")");
    }
  if (planes.size() == 2 && planes[0] == planes[1])
    throw std::invalid_argument("plane 1 and plane 2 are the same disk");

  // The calibration beside the model (or the one given).
  std::optional<sb::BalancingCalibration> calibration;
  {
    const std::string path =
      !in.calibrationPath.empty()
        ? in.calibrationPath
        : (in.modelPath.empty() ? std::string() : sb::calibrationPathFor(in.modelPath));
    if (!path.empty() && (!in.calibrationPath.empty() || std::filesystem::exists(path)))
    {
      std::ifstream file(path, std::ios::binary);
      if (!file)
        throw std::runtime_error(path + ": the balancing calibration cannot be read");
      std::ostringstream text;
      text << file.rdbuf();
      calibration = sb::readCalibrationJson(text.str(), path);
      out.calibrationSource = calibration->source.empty() ? path : calibration->source;
    }
  }
  const bool trialsGiven = !in.trialSteps.empty();
  std::string method = in.method.empty() ? (calibration ? "calibration" : "model") : in.method;
  if (method != "model" && method != "icm" && method != "hybrid" && method != "calibration")
    throw std::invalid_argument("method '" + method +
                                "' is none of model, icm, hybrid, calibration");
  if (method == "calibration" && !calibration)
    throw std::runtime_error("no balancing calibration beside the model (" +
                             sb::calibrationPathFor(in.modelPath) + "): choose another method");
  if (method == "calibration")
    method = calibration->defaultMethod;
  out.fromCalibration = (method == "icm" || method == "hybrid") && !trialsGiven;
  if (out.fromCalibration && !calibration)
    throw std::runtime_error("method " + method +
                             " needs trial runs or a balancing calibration beside the model (" +
                             sb::calibrationPathFor(in.modelPath) + ")");
  out.methodUsed = method;

  // The runs.
  out.stateIsReference = in.state.path.empty();
  const auto stateRecords = out.stateIsReference
                              ? readRecords(in.reference, "reference run", in.probes)
                              : readRecords(in.state, "state to balance", in.probes);
  checkCancel(cancel);
  std::vector<sb::BalancingChannel> channels = sb::channelsOf(stateRecords);
  sb::BalancingRun state = sb::runOf(stateRecords, channels);
  state.name = out.stateIsReference ? in.reference.path : in.state.path;
  if (!in.subtract.path.empty())
  {
    try
    {
      sb::subtractReference(
        state, sb::runOf(readRecords(in.subtract, "reference", in.probes), channels), channels);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::runtime_error(in.subtract.path + ": " + e.what());
    }
  }
  std::vector<sb::BalancingRun> runs;
  const auto added = sb::addedPerRun(in.trials, planes.size());
  if (trialsGiven)
  {
    runs.push_back(sb::runOf(readRecords(in.reference, "reference run", in.probes), channels));
    runs.back().addedKgM = added[0];
    for (std::size_t k = 0; k < in.trialSteps.size() && k < in.trials.size(); ++k)
    {
      runs.push_back(sb::runOf(
        readRecords(in.trialSteps[k], "trial on plane " + std::to_string(k + 1), in.probes),
        channels));
      runs.back().addedKgM = added[k + 1];
      checkCancel(cancel);
    }
  }

  // The frame.
  out.frame = sb::BalancingFrame{};
  out.frameSource = "default";
  if (calibration)
  {
    out.frame = calibration->frame;
    out.frameSource = "calibration";
  }
  if (in.frame)
  {
    out.frame = *in.frame;
    out.frameSource = "entered";
  }
  Eigen::MatrixXcd h;
  if (method != "icm" || in.fitFrame)
    h = sb::twinResponses(in.rotor, channels, planes);
  if (in.fitFrame && runs.size() > planes.size())
  {
    const auto f = sb::fitFrame(h, runs, channels, planes);
    out.frame = f.frame;
    out.frameSource = "fitted";
    out.twinGain = f.twinGain;
  }
  checkCancel(cancel);

  // The matrix.
  sb::InfluenceMatrix matrix;
  if (out.fromCalibration)
  {
    const auto it = calibration->matrices.find(method);
    if (it == calibration->matrices.end())
      throw std::runtime_error("the balancing calibration has no " + method + " matrix");
    std::vector<std::size_t> keep;
    matrix = restricted(it->second, channels, planes, keep, out.channelsWithoutCalibration);
    if (matrix.channels.empty())
      throw std::runtime_error("no probe and speed of the measurement is in the balancing "
                               "calibration");
    sb::BalancingRun sub;
    sub.name = state.name;
    for (auto i : keep)
      sub.repeatsM.push_back(state.repeatsM[i]);
    state = sub;
    channels = matrix.channels;
  }
  else if (method == "model")
    matrix = sb::twinInfluenceMatrix(h, channels, planes, out.frame);
  else
  {
    matrix = sb::fitInfluenceMatrix(runs, channels, planes, out.frame);
    if (method == "hybrid")
      matrix =
        sb::hybridInfluenceMatrix(sb::twinInfluenceMatrix(h, channels, planes, out.frame), runs);
  }
  checkCancel(cancel);

  sb::PlanOptions po;
  po.estimate.subtractReference = out.fromCalibration;
  po.estimate.useChannel.assign(channels.size(), true);
  po.estimate.channelWeights.assign(channels.size(), 1.0);
  for (std::size_t i = 0; i < channels.size(); ++i)
  {
    const auto key =
      std::make_pair(channels[i].probe, static_cast<int>(std::lround(channels[i].speedRpm)));
    if (const auto it = in.channelChoice.find(key); it != in.channelChoice.end())
    {
      po.estimate.useChannel[i] = it->second.first;
      po.estimate.channelWeights[i] = it->second.first ? std::max(it->second.second, 0.0) : 0.0;
    }
  }
  // Trials left on stay on for the correction when the state is the reference run (measured
  // before them); a state measured later already carries them.
  out.leftOnKgM = out.stateIsReference && trialsGiven
                    ? sb::leftOnAfterTrials(in.trials, planes.size())
                    : Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(planes.size()));
  po.leftOnKgM = out.leftOnKgM;
  po.holes = in.holes;
  po.screwMassesKg = in.screwMassesKg;
  po.maxHolesPerPlane = in.maxHolesPerPlane;
  const sb::RotorMass mass = sb::rotorMassOf(in.rotor);
  po.rotorMassKg = mass.massKg;
  po.centreOfMassM = mass.centreOfMassM;
  for (const auto& p : planes)
    for (const auto& d : in.rotor.disks)
      if (d.name == p)
        po.planePositionsM.push_back(d.positionM);
  out.plan = sb::planBalancing(matrix, state, po);
  out.channels = channels;
  out.rotorMassKg = mass.massKg;
  return out;
}

std::vector<std::string> bookkeepingLines(const BalancingOptions& in, const BalancingResult& r)
{
  std::vector<std::string> lines;
  lines.push_back("Angles are on the disk's hole scale, counted " +
                  std::string(r.frame.sense == sb::AngleSense::AgainstRotation
                                ? "against the rotation"
                                : "with the rotation") +
                  " from its 0 deg mark.");
  std::string source = r.frameSource == "calibration"
                         ? "from the balancing calibration (" + r.calibrationSource + ")"
                       : r.frameSource == "fitted"
                         ? "fitted from the trial runs (twin gain " + fmt("%.3f", r.twinGain) + ")"
                       : r.frameSource == "entered" ? std::string("as entered")
                                                    : std::string("assumed (no calibration)");
  lines.push_back("The keyphasor sees the 0 deg mark at " +
                  fmt("%.1f", r.frame.keyphasorOffsetDeg) + " deg (model frame), " + source + ".");
  for (std::size_t k = 0; k < in.trials.size() && k < in.trialSteps.size(); ++k)
  {
    const auto& t = in.trials[k];
    lines.push_back("Trial " + std::to_string(k + 1) + ": " + t.describe(in.planes) + ".");
  }
  if (r.fromCalibration)
    lines.push_back("The unbalance is the one added since the calibration's reference state.");
  lines.push_back("The correction is added: screw the masses listed into the holes. To remove "
                  "material instead, remove the same mass 180 deg away.");
  if (r.leftOnKgM.size() && r.leftOnKgM.norm() > 0.0)
    lines.push_back("Trial weights left on are part of the correction: do not take them off.");
  else
    lines.push_back("No trial weight is on the rotor at the correction.");
  return lines;
}

} // namespace rotortwin::twin
