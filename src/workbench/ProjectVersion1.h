#pragma once
/// Runs of project files of version 1, which kept each run's "data" in the layout the
/// workbench's analysis jobs wrote then, read into the typed results of today
/// (twin/RunResults.h). The unbalance and speed-control layouts are today's fields. Modes,
/// Campbell diagrams and critical speeds kept less than a run document holds; what follows
/// from what they kept is derived, what does not is left unknown (NaN):
/// - modes: solver "reduced" and 4 degrees of freedom per node (what version 1 always ran),
///   the eigenvalue lambda = -zeta omega_n + i omega_d (-omega_n when overdamped), the
///   logarithmic decrement 2 pi zeta / sqrt(1 - zeta^2), a rigid-body mode below 0.01 Hz; the
///   whirl index is unknown;
/// - Campbell: orders 1 and 2 (always, then), the damped frequencies; natural frequency, damping
///   ratio and logarithmic decrement per speed are unknown, and the track's one whirl stands for
///   every speed;
/// - critical speeds: the logarithmic decrement from the damping ratio; whether the speed was
///   refined on the full model is unknown; the speed range of a critical-speeds run from its
///   parameters (speed_from_rpm, speed_to_rpm).

#include "twin/RunResults.h"

#include <QJsonObject>
#include <QString>

#include <memory>

namespace rotortwin::workbench
{

/// Where a version-1 run's data and parameters stand, for the errors: a project file holds
/// both (".../runs/N/data", ".../runs/N/parameters"); a recovery set of version 1 kept the data
/// in a file of its own (RecoveryFiles) and the parameters in its project file.
struct Version1RunPlace
{
  QString dataFile;
  QString dataAt; ///< JSON path of the data in dataFile ("" when the file is the data)
  QString parametersFile;
  QString parametersAt;
};

/// Throws ProjectError naming the file and the field below `at` when a field is missing.
std::shared_ptr<const twin::RunResult> runResultOfVersion1(const QString& analysis,
                                                           const QJsonObject& data,
                                                           const QJsonObject& parameters,
                                                           const QString& fileName,
                                                           const QString& at);
/// The same for data and parameters at `place`; errors name the file the field is in.
std::shared_ptr<const twin::RunResult> runResultOfVersion1(const QString& analysis,
                                                           const QJsonObject& data,
                                                           const QJsonObject& parameters,
                                                           const Version1RunPlace& place);

} // namespace rotortwin::workbench
