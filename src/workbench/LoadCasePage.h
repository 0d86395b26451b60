#pragma once
/// The Faults window's load-case page: the thesis' sensitivity study (LC1..LC5 or any
/// ParameterPath) as an editor of the twin's options (twin::LoadCaseSweepOptions: cases,
/// increments, speed, and the measured run it is compared with); its typed result
/// (sim::faults::SweepResult) as a table of per-probe 1x amplitude and error against the
/// measured run (CSV export) and the sensitivities as a tornado chart.

#include "sim/faults/LoadCaseStudy.h"
#include "twin/LoadCaseSweep.h"
#include "workbench/FaultsPageSupport.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace rotortwin::views
{
class TornadoView;
}

namespace rotortwin::workbench
{

class LoadCasePage : public QWidget
{
  Q_OBJECT

public:
  /// What the study's amplitudes are compared with (data of the "measuredSource" combo).
  enum MeasuredSource
  {
    MeasuredFromLog,
    MeasuredThesisDigest,
    MeasuredNone
  };

  LoadCasePage(FaultsPageContext context, int page, QWidget* parent = nullptr);

  const std::optional<sim::faults::SweepResult>& result() const { return m_sweep; }
  /// The load-case table as CSV (sim::faults::sweepResultCsv), written atomically.
  bool exportCsv(const QString& path, QString* error = nullptr) const;
  /// The model changed: new parameter choices; the thesis cases when the table is empty.
  void refreshModel();
  void setRunning(bool running);

public Q_SLOTS:
  void run();

private:
  void setThesisCases();
  void addCase(const QString& name, const QString& paths, const QString& description);
  /// The table's checked cases and the increments as the study's options; empty with the
  /// reason said on the page when they are not usable.
  std::optional<sim::faults::SweepConfig> configFromWidgets();
  void showSweep();
  void showTornado();

  FaultsPageContext m_context;
  int m_page;
  PageMessage* m_message;
  QTableWidget* m_caseTable;
  QComboBox* m_casePath;
  QLineEdit* m_increments;
  QComboBox* m_measuredSource;
  QDoubleSpinBox* m_speed;
  QPushButton* m_run;
  QPushButton* m_exportCsv;
  QComboBox* m_tornadoProbe;
  QTableWidget* m_table;
  views::TornadoView* m_tornado;
  std::optional<sim::faults::SweepResult> m_sweep;
};

} // namespace rotortwin::workbench
