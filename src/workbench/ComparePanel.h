#pragma once
/// Compare panel: measured against model, probe by probe, at the measured speed: 1x amplitude
/// and phase lag of each, the amplitude error (X_model - X_meas) / X_meas * 100 %, and the
/// thesis' accuracy ratio chi = X_true / X_model (X_true the measured amplitude; chi = 1 is a
/// perfect model, chi > 1 the model under-predicts). A bar chart shows the residuals.

#include "workbench/MeasurementSummary.h"
#include "workbench/SteadyStateModel.h"

#include <QWidget>

class QLabel;
class QTableWidget;
class QChartView;

namespace rotortwin::workbench
{

struct ComparisonRow
{
  QString probe;
  double measuredM = 0.0;
  double modelM = 0.0;
  double measuredPhaseDeg = 0.0;
  double modelPhaseDeg = 0.0;
  double errorPercent = 0.0;
  double chi = 0.0;
  /// Phase difference measured - model lag wrapped to (-180, 180] (core/Conventions.h: every
  /// difference in RotorTwin is measured minus model, as in the residual monitor).
  double phaseErrorDeg = 0.0;
};

/// Rows for every measured probe the model also has. Measured amplitudes in a length unit are
/// converted to metres; probes in other units (volts) are skipped with a note.
QVector<ComparisonRow> compareProbes(const MeasurementSummary& measured,
                                     const SteadyStateResult& model,
                                     QStringList* notes = nullptr);

class ComparePanel : public QWidget
{
  Q_OBJECT

public:
  enum Column
  {
    ColProbe,
    ColMeasured,
    ColModel,
    ColError,
    ColChi,
    ColMeasuredPhase,
    ColModelPhase,
    ColPhaseError,
    ColumnCount
  };

  explicit ComparePanel(QWidget* parent = nullptr);

  void setComparison(const QString& logName,
                     const MeasurementSummary& measured,
                     const SteadyStateResult& model);
  /// Nothing to compare (the active log has no keyphasor or no probe): the table empties, so
  /// no other log's numbers stay under the new log's name.
  void clearComparison(const QString& reason);
  const QVector<ComparisonRow>& rows() const { return m_rows; }
  /// The log and its speed that rows() were computed from (empty while there are no rows).
  const QString& logName() const { return m_logName; }
  double speedRpm() const { return m_speedRpm; }
  QTableWidget* table() const { return m_table; }
  QChartView* residualChart() const { return m_chart; }

private:
  QLabel* m_title;
  QTableWidget* m_table;
  QChartView* m_chart;
  QLabel* m_notes;
  QVector<ComparisonRow> m_rows;
  QString m_logName;
  double m_speedRpm = 0.0;
};

} // namespace rotortwin::workbench
