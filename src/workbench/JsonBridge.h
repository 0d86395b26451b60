#pragma once
/// Between the twin layer's JSON (nlohmann, twin::RunJson) and Qt's (QJsonValue), for the run
/// documents the project file embeds (Project.cpp). Numbers are copied as doubles (exact);
/// a non-finite number becomes null, as in JSON text.

#include "twin/RunDocument.h"

#include <QJsonValue>

namespace rotortwin::workbench
{

QJsonValue toQtJson(const twin::RunJson& value);
twin::RunJson fromQtJson(const QJsonValue& value);

} // namespace rotortwin::workbench
