#pragma once
/// Names that tell runs apart wherever they are listed (the run list, legends, the report): the
/// analysis, a number no other run of the project has, the first input that differs from the
/// previous run of the same analysis, and the time the run finished, e.g.
/// "Unbalance #3 (B1 outboard kxx 2.5e+06 N/m, 20:41:07)".

#include "model/Rotor.h"
#include "workbench/Project.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <QVector>

namespace rotortwin::workbench
{

/// The inputs a run depends on, flat and labelled as the user reads them ("B1 outboard kxx
/// [N/m]" -> value): every bearing's constant coefficients, disk masses and inertias,
/// unbalances, and the run's settings (speed range, operating speed, ...).
QJsonObject runInputs(const model::Rotor& rotor, const QJsonObject& parameters);

/// "kxx 2.5e+06 N/m": the first entry of `now` whose value differs from `before` (keys in
/// `now`'s order), or empty when none does.
QString firstDifference(const QJsonObject& before, const QJsonObject& now);

/// The name of a new run of `analysis` (a RunRecord::analysis id) with these inputs, given the
/// runs already in the project.
QString distinctRunName(const QVector<RunRecord>& runs,
                        const QString& analysis,
                        const QJsonObject& inputs,
                        const QDateTime& finishedLocal);

/// Key under which a run's inputs are kept in RunRecord::parameters.
inline constexpr const char* kRunInputsKey = "inputs";

} // namespace rotortwin::workbench
