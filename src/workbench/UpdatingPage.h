#pragma once
/// The Faults window's updating page: Levenberg-Marquardt on chosen parameters
/// (sim::updating::ModelUpdater: parameter paths and targets are its options) against the
/// project's identified modes and the log's measured 1x vectors; its typed result
/// (sim::updating::UpdateResult) as estimates with standard deviation, correlation, residuals
/// before/after and non-identifiability warnings. "Apply" makes one undoable model edit. The
/// bar follows the optimiser's iterations (UpdateOptions::progress) and Cancel stops it at its
/// next model evaluation (UpdateOptions::cancelRequested), keeping the previous result.

#include "sim/updating/ModelUpdater.h"
#include "workbench/FaultsPageSupport.h"

#include <QWidget>

#include <optional>

class QLineEdit;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace rotortwin::workbench
{

class UpdatingPage : public QWidget
{
  Q_OBJECT

public:
  UpdatingPage(FaultsPageContext context, int page, QWidget* parent = nullptr);

  const std::optional<sim::updating::UpdateResult>& result() const { return m_update; }
  /// Check exactly these parameter paths in the list (adding paths not listed).
  void setUpdateParameters(const QStringList& paths);
  /// The model changed: the parameter list again (checked paths kept) and the targets.
  void refreshModel();
  /// The project's identified modes changed: the targets again (choices kept).
  void refreshTargets();
  void setRunning(bool running);

public Q_SLOTS:
  void run();
  void apply();

private:
  QStringList checkedPaths() const;
  /// A running update's report (sim::updating::UpdateProgress): bar, its text and the status.
  void showProgress(const sim::updating::UpdateProgress& report);
  /// The measured vectors the fit used, beside their targets.
  void showUsedTargets(const std::vector<sim::updating::UpdateTarget>& targets);
  void showUpdate();

  FaultsPageContext m_context;
  int m_page;
  PageMessage* m_message;
  QListWidget* m_parameters;
  QLineEdit* m_extraPath;
  QTableWidget* m_targets;
  QPushButton* m_run;
  QPushButton* m_apply;
  QTableWidget* m_estimateTable;
  QTableWidget* m_correlationTable;
  QTableWidget* m_residualTable;
  QLabel* m_warnings;
  bool m_running = false;

  std::optional<sim::updating::UpdateResult> m_update;
  model::Rotor m_updateInput; ///< the rotor the update ran on
};

} // namespace rotortwin::workbench
