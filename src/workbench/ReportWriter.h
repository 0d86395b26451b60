#pragma once
/// The report: model parameters, identified modes, the chosen plots, the model-vs-measurement
/// table, and the ISO 10816-1 zone of every measured probe channel (RMS velocity 10-1000 Hz from
/// signal::rmsVelocityMmPerS, zone from signal::classifyZone, machine class I as for the RK 4),
/// written as HTML (plots as PNG files beside it) or PDF (QTextDocument through QPdfWriter).

#include "workbench/ComparePanel.h"
#include "workbench/MeasurementSummary.h"
#include "workbench/Project.h"
#include "workbench/ProjectDocument.h"
#include "workbench/SteadyStateModel.h"

#include <QPair>
#include <QString>
#include <QVector>

class QWidget;

namespace rotortwin::workbench
{

struct ReportInput
{
  const Project* project = nullptr;
  const MeasurementSummary* measured = nullptr;
  const SteadyStateResult* live = nullptr;
  QString activeLog;
  /// The measured log itself (for the ISO zones); may be null.
  const LoadedLog* log = nullptr;
  /// Model against measurement, with the log and speed these rows were computed from.
  QVector<ComparisonRow> comparison;
  QString comparisonLog;
  double comparisonSpeedRpm = 0.0;
  /// Plots to include: title and the widget to render.
  QVector<QPair<QString, QWidget*>> charts;
};

/// The report as HTML; images are referenced as "<imagePrefix>N.png".
QString reportHtml(const ReportInput& input, const QString& imagePrefix);

/// Write HTML (plots saved beside it as NAME_files/plotN.png) or PDF, by the path's extension.
bool writeReport(const ReportInput& input, const QString& path, QString* error = nullptr);

} // namespace rotortwin::workbench
