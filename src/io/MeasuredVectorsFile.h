#pragma once
/// The measured-vectors side file of `rotortwin-cli identify-faults --vectors` (and the other
/// commands that take measured nx vectors as JSON):
///   {"vectors": [{"speed_rpm": 1200, "order": 1, "probe": "X1",
///                 "amplitude_m": 2.9e-5, "phase_deg": 40}, ...]}
/// amplitude zero-to-peak in metres, phase a Bently lag in degrees (0 when absent), order 1
/// when absent. Which probes exist is the caller's question (the model's); this reader checks
/// only the file itself.

#include <string>
#include <string_view>
#include <vector>

namespace rotortwin::io
{

struct MeasuredVectorEntry
{
  double speedRpm = 0.0;
  int order = 1;
  std::string probe;
  double amplitudeM = 0.0;  ///< zero-to-peak, >= 0
  double phaseLagDeg = 0.0; ///< Bently lag
  std::string pointer;      ///< JSON pointer of the entry, e.g. "/vectors/3"
};

/// Parses the text; throws RigLogError naming `fileName` and the line:column (syntax) or the
/// JSON pointer of the value at fault. At least one vector.
std::vector<MeasuredVectorEntry> parseMeasuredVectors(std::string_view jsonText,
                                                      const std::string& fileName);
/// Reads the file at `path` (a folder or unreadable file: RigLogError with the reason).
std::vector<MeasuredVectorEntry> readMeasuredVectors(const std::string& path);

} // namespace rotortwin::io
