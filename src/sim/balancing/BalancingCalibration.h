#pragma once
/// A balancing calibration shipped beside a model (`NAME.balancing.json` next to
/// `NAME.rotor.json`): the rig frame (angle sense, keyphasor offset) and the influence matrices
/// trained on a campaign's trial runs, so that `rotortwin-cli balance` and the Balancing panel
/// can balance without trial runs of their own. The file (docs/balancing.md):
///   { "format": "rotortwin-balancing-calibration", "version": 1,
///     "source": "...", "notes": ["..."],
///     "frame": { "angle_sense": "against rotation", "keyphasor_offset_deg": -117.3 },
///     "default_method": "icm",
///     "planes": ["disk 1", "disk 2"],
///     "channels": [ { "probe": "X1", "speed_rpm": 1004.0 }, ... ],
///     "matrices": { "icm": { "coefficients_m_per_kg_m": [[[re, im], [re, im]], ...],
///                            "reference_m": [[re, im], ...], "sigma_m": [s, ...] }, ... } }
/// Coefficients are work-frame (BalancingFrame.h) metres per kg m; a missing sigma is null.

#include "sim/balancing/InfluenceMatrix.h"

#include <map>
#include <string>
#include <vector>

namespace rotortwin::sim::balancing
{

struct BalancingCalibration
{
  std::string source;
  std::vector<std::string> notes;
  BalancingFrame frame;
  std::string defaultMethod = "icm";
  std::map<std::string, InfluenceMatrix> matrices; ///< by method
};

std::string writeCalibrationJson(const BalancingCalibration& calibration);
/// Throws std::runtime_error naming `fileName` and the field on bad input.
BalancingCalibration readCalibrationJson(const std::string& text, const std::string& fileName);
/// `models/x.rotor.json` -> `models/x.balancing.json` (any other name: name + ".balancing.json").
std::string calibrationPathFor(const std::string& modelPath);

} // namespace rotortwin::sim::balancing
