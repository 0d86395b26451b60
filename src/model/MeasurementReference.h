#pragma once
/// The measurements a model file names (its `measurements` field, docs/model-format.md): vector
/// tables the model is compared with, by path relative to the model file. They belong to the
/// file, not to the rotor's physics: model::Rotor does not carry them; these functions read and
/// write them beside it. The model layer keeps the references as text; the twin layer reads the
/// tables (twin/AttachedMeasurements.h).

#include "model/Rotor.h"

#include <string>
#include <vector>

namespace rotortwin::model
{

/// The 1X runout of one probe's track in a measurement (mechanical and electrical runout of a
/// raw, not runout-compensated channel): a vector that turns with the shaft, in the project's
/// phasor convention (reading r(t) = Re(R e^{i Omega t}), t = 0 at the keyphasor pulse), given
/// as amplitude [m, zero-to-peak] and Bently phase lag [deg] (arg R = -lag). Where the model is
/// compared with that measurement, R is added to the model's 1X at the probe.
struct ProbeRunout
{
  std::string probe;
  double amplitudeM = 0.0;
  double phaseLagDeg = 0.0;

  bool operator==(const ProbeRunout&) const = default;
};

/// One measurement the model is compared with.
struct MeasurementReference
{
  std::string name;
  /// The vector table, relative to the model file's folder (or absolute).
  std::string vectorsPath;
  /// A shipped mapping's name ("rk4-campaign-runup", ...), a mapping file relative to the model
  /// file's folder, or empty: recognised from the table's header.
  std::string mapping;
  /// Only the rows whose run name (the mapping's run columns joined by '/') starts with this;
  /// empty: every row.
  std::string runPrefix;
  std::vector<ProbeRunout> runout1x;

  bool operator==(const MeasurementReference&) const = default;
};

/// The `measurements` of a model file's text (the whole file is read and checked as
/// readModelJson does; throws ModelError naming the file and field).
std::vector<MeasurementReference> readMeasurementReferencesJson(const std::string& jsonText,
                                                                const std::string& fileName);
/// The same from a file.
std::vector<MeasurementReference> readMeasurementReferences(const std::string& path);

/// writeModelJson with the `measurements` field (omitted when empty).
std::string writeModelJson(const Rotor& rotor,
                           const std::vector<MeasurementReference>& measurements);
/// writeModelFile with the `measurements` field (same atomic write).
void writeModelFile(const Rotor& rotor,
                    const std::string& path,
                    const std::vector<MeasurementReference>& measurements);

} // namespace rotortwin::model
