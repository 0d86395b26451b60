#pragma once
/// The critical speeds of the checked runs (and of the live model) as a table beside the
/// Campbell diagram: speed, excitation order, which mode (its Campbell track), whirl direction,
/// damping ratio and frequency of the mode there, and where the row comes from. Sortable by any
/// column (numbers as numbers); Ctrl+C (or the context menu) copies the selected rows, or the
/// whole table when none is selected, as tab-separated text with the header line.

#include "twin/RunResults.h"

#include <QTableWidget>

#include <vector>

namespace rotortwin::workbench
{

/// One critical speed: where the mode's damped natural frequency meets the n x line.
struct CriticalSpeedRow
{
  double speedRpm = 0.0;
  int order = 1;             ///< n of the n x excitation line
  int mode = 0;              ///< 1-based Campbell track of the mode; 0 when not known
  QString whirl;             ///< "forward", "backward", "planar"; empty when not known
  double dampingRatio = 0.0; ///< NaN when not known
  double frequencyHz = 0.0;  ///< the mode's damped frequency there (= n speedRpm / 60)
  QString source;            ///< the run's name, or the live model
};

/// The rows of a run's critical speeds (campbell and critical-speeds runs).
std::vector<CriticalSpeedRow> criticalSpeedRows(const std::vector<twin::RunCriticalSpeed>& speeds,
                                                const QString& source);

class CriticalSpeedTable : public QTableWidget
{
  Q_OBJECT

public:
  enum Column
  {
    ColSpeed,
    ColOrder,
    ColMode,
    ColWhirl,
    ColDamping,
    ColFrequency,
    ColSource,
    ColumnCount
  };

  explicit CriticalSpeedTable(QWidget* parent = nullptr);

  /// Shows these rows, keeping the user's sort column and order.
  void setRows(std::vector<CriticalSpeedRow> rows);
  const std::vector<CriticalSpeedRow>& rows() const { return m_rows; }
  /// The selected rows (all rows when none is selected) as tab-separated text, header first,
  /// in the order shown.
  QString copyText() const;
  void copyToClipboard() const;

protected:
  void keyPressEvent(QKeyEvent* event) override;
  void changeEvent(QEvent* event) override;

private:
  void retranslate();

  std::vector<CriticalSpeedRow> m_rows;
};

} // namespace rotortwin::workbench
