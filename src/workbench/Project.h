#pragma once
/// A RotorTwin project: everything a session of the workbench works on, saved as one JSON file
/// ("format": "rotortwin-project", "version": 2). The rotor model is embedded in the project in
/// the model file format (docs/model-format.md); logs are referenced by path together with the
/// channel mapping the user chose, so reopening a project re-reads them exactly as imported.

#include "model/Rotor.h"
#include "twin/RunResults.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QVector>

#include <atomic>
#include <memory>
#include <optional>
#include <stdexcept>

namespace rotortwin::workbench
{

/// What one log channel is in the rig: a displacement probe of the model, the keyphasor, or not
/// used. `scale` converts the file's values to `unit` (value_in_unit = scale * value_in_file),
/// e.g. 1/7.874 mm/V for a 200 mV/mil proximity probe read in volts.
struct ChannelMapping
{
  enum class Role
  {
    Unused,
    Probe,
    Keyphasor
  };
  QString channelName;
  Role role = Role::Unused;
  QString probeName; ///< a model::Probe name when role == Probe
  QString unit;
  double scale = 1.0;
};

/// A log in the project: the file and the mapping of its channels.
struct LogReference
{
  QString name; ///< shown in the panels; defaults to the file's base name
  QString path;
  QVector<ChannelMapping> channels;
  /// Sample rate the user gave for a file that carries none (0: the file's own).
  double sampleRateHz = 0.0;
  /// Logs the twin wrote itself (simulated samples) say so; they never pass for measurements.
  bool simulated = false;
};

/// One identified mode accepted from a hammer test into the project. Stiffness and damping are
/// the single-degree-of-freedom equivalents k = (2 pi fn)^2 m and c = 2 m zeta (2 pi fn) for the
/// mass the user stated (shown and editable in the modal panel).
struct IdentifiedMode
{
  QString logName;
  QString channelName;
  double naturalFrequencyHz = 0.0;
  double dampingRatio = 0.0;
  double massKg = 0.0;
  double stiffnessNPerM = 0.0;
  double dampingNsPerM = 0.0;
};

/// The result of one analysis run, kept in the project so runs are listed, named and compared.
/// `parameters` are the inputs as the simulation panel collects them (AnalysisJobs.h); the
/// result is typed (twin/RunResults.h) and written as a run document (twin/RunDocument.h) in
/// the project file, the same document `rotortwin-cli ... --json` prints.
struct RunRecord
{
  QString name;
  /// twin::analysisOf(*result): "modes", "campbell", "critical-speeds", "unbalance",
  /// "speed-control".
  QString analysis;
  QString createdUtc;
  QJsonObject parameters;
  /// Shared by the copies of a project (undo, autosave snapshots): a result never changes.
  /// Null only in a recovery copy whose result is in its own file (resultFile).
  std::shared_ptr<const twin::RunResult> result;
  /// Names the run's data file in the recovery folder while a session lasts (RecoveryFiles);
  /// not part of the project file.
  QString storageKey;
  /// In a recovery copy only: the file in the recovery folder that holds the result.
  QString resultFile;
};

/// A run of `result` (analysis set from it).
RunRecord runRecordOf(twin::RunResult result);

/// The run's result when it is a T (twin::ModesRun, twin::CampbellRun, ...), else null.
template<class T>
const T* runResultAs(const RunRecord& run)
{
  return run.result ? std::get_if<T>(run.result.get()) : nullptr;
}

struct Project
{
  model::Rotor rotor;
  /// The model file the rotor was first read from (informative; the project embeds the model).
  QString modelSourcePath;
  QVector<LogReference> logs;
  QVector<IdentifiedMode> modes;
  QVector<RunRecord> runs;
  /// Free-form view settings (which tab is open, axis scales, chosen report plots).
  QJsonObject viewSettings;
  /// The Balancing panel's last session: its steps, trial weights, frame, screws and the
  /// correction found (BalancingPanel::sessionJson); empty when none.
  QJsonObject balancing;
};

/// A project file that cannot be read: what() names the file and the JSON path at fault.
class ProjectError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Serialise / parse the project JSON. fileName is used in error messages only. Version 2 keeps
/// each run's result as a run document ("result"); files of version 1 ("data" in the layout
/// the workbench wrote then) are read and their runs converted (ProjectVersion1.h); another
/// version is refused naming it. `resultFilesAllowed`: runs may name a recovery file instead of
/// holding their result (RecoveryFiles only: "result_file" in version 2, a "data" of the one
/// key "recovery_data_file" in version 1); `versionRead` gets the file's version.
QByteArray writeProjectJson(const Project& project);
Project readProjectJson(const QByteArray& json,
                        const QString& fileName,
                        bool resultFilesAllowed = false,
                        int* versionRead = nullptr);

/// A run document (`rotortwin-cli modal|campbell|critical-speeds|unbalance --json`, `simulate
/// --speed-control --json`, or a run exported by
/// the workbench) read as a run named `name`; throws ProjectError naming the file and field.
RunRecord readRunDocumentFile(const QString& path, const QString& name);
/// The run's document as the CLI writes it (indented JSON).
QByteArray runDocumentJson(const RunRecord& run);

/// Read a project file; throws ProjectError naming the file on any problem.
Project readProjectFile(const QString& path,
                        bool resultFilesAllowed = false,
                        int* versionRead = nullptr);
/// Write atomically (QSaveFile: a temporary file beside `path`, renamed on commit), so a failed
/// write never destroys the previous file. Throws ProjectError naming the file on failure.
/// Written to a temporary file renamed over `path` (QSaveFile): a failure, or `cancel` set
/// before the rename, leaves the old file as it was (then JobCancelled is not thrown: the
/// function returns false).
bool writeProjectFile(const Project& project,
                      const QString& path,
                      const std::atomic<bool>* cancel = nullptr);

QString roleToString(ChannelMapping::Role role);
std::optional<ChannelMapping::Role> roleFromString(const QString& text);

} // namespace rotortwin::workbench
