#pragma once
/// Use case "the measurements a model names": a model file may list vector tables it is
/// compared with (model::MeasurementReference, the `measurements` field of docs/model-format.md,
/// read by model::readMeasurementReferences),
/// each by its path relative to the model file. This reads them (io::readVectorTable with the
/// named or recognised mapping, rows filtered by run prefix) and turns them into what both front
/// ends show beside the model:
///  - run-up curves: per probe the 1X vectors against speed (Bode and polar), reduced to one
///    vector mean per speed bin where a long dwell repeats a speed;
///  - dwell orbits: per probe station (twin/ProbeStations.h) and dwell speed the 1X orbit
///    ellipse of the X/Y pair, x and y phasors from the vector mean of the two probes' 1X over
///    the acquisitions at that speed;
///  - the runout the model adds to its 1X where it is compared with a raw table.
/// Phasors in the project convention (io/VectorTable.h): reading Re(P e^{i Omega t}), t = 0 at
/// the keyphasor pulse, metres zero-to-peak.
///
/// Nothing is invented: a table that is missing or unreadable is an error naming the model's
/// field and the file; a probe without a partner gives no orbit.

#include "io/VectorTable.h"
#include "model/MeasurementReference.h"
#include "model/Rotor.h"

#include <atomic>
#include <complex>
#include <string>
#include <vector>

namespace rotortwin::twin
{

/// One table a model names, read.
struct AttachedTable
{
  model::MeasurementReference reference;
  std::string path; ///< the file read (resolved against the model file's folder)
  io::VectorTable table;
};

/// The path a model's reference names, resolved against the folder of `modelFilePath` (an
/// absolute reference stays as it is; an empty modelFilePath resolves against the current
/// folder).
std::string resolveBesideModel(const std::string& modelFilePath, const std::string& reference);

/// Reads `reference`, entry `index` of the measurements of the model file `modelFilePath`.
/// Throws std::runtime_error whose text names the model file, the field
/// (measurements/INDEX: vectors) and the table: a missing file, a mapping that is neither
/// shipped nor a file, a bad row (the reader's file and line), or a run prefix no row has.
AttachedTable readAttachedMeasurement(const model::MeasurementReference& reference,
                                      std::size_t index,
                                      const std::string& modelFilePath);

/// One probe's 1X against speed from a run-up table: vectors sorted by speed, with the vectors
/// of each `binRpm` wide speed bin that holds more than one replaced by their vector mean at
/// the bin's mean speed (the top-speed dwell of a run-up repeats one speed thousands of times).
struct RunUpCurve
{
  std::string probe;
  std::vector<double> speedRpm;
  std::vector<std::complex<double>> phasorM;
  std::size_t vectorsRead = 0; ///< before binning
};

/// The run-up curves of a table: every probe whose 1X vectors span more than `minSpanRpm`
/// (a dwell table's few speeds give none).
std::vector<RunUpCurve> runUpCurves(const io::VectorTable& table,
                                    double binRpm = 2.0,
                                    double minSpanRpm = 300.0);

/// The 1X orbit of one probe station at one dwell speed.
struct DwellOrbit
{
  std::string first, second; ///< the station's X and Y probes
  double positionM = 0.0;
  double speedRpm = 0.0;                ///< mean over the acquisitions
  std::size_t acquisitions = 0;         ///< rows averaged
  std::complex<double> firstM, secondM; ///< the probes' 1X, vector means
  std::complex<double> xM, yM;          ///< orthogonal x (horizontal), y (vertical) phasors
};

/// Dwell orbits of a table: the rows with the 1X of both probes of a station, grouped by speed
/// (a new group where the speed steps by more than 1 %). A table with more than `maxSpeeds`
/// such groups per station is a run-up, not a dwell: it gives no orbits.
std::vector<DwellOrbit> dwellOrbits(const io::VectorTable& table,
                                    const model::Rotor& rotor,
                                    std::size_t maxSpeeds = 8);

/// A runout as a phasor (amplitude e^{-i lag}).
std::complex<double> runoutPhasorM(const model::ProbeRunout& runout);

} // namespace rotortwin::twin
