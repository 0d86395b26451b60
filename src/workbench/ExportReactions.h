#pragma once
/// File > Export report (HTML/PDF)... and File > Export current view (PNG/SVG/PDF/CSV)...: the
/// file dialogs and what is written, as small reaction classes over what the window shows.

#include "workbench/ActionReaction.h"

#include "workbench/ReportWriter.h"

#include <QCoreApplication>
#include <QObject>

#include <functional>

class QAction;
class QMainWindow;
class QTabWidget;

namespace rotortwin::views
{
class ChartViewBase;
class ShaftView;
} // namespace rotortwin::views

namespace rotortwin::workbench
{

/// Export report: writes the project, the measurement, the comparison and the current plots as
/// HTML (plots beside it) or PDF, by the chosen file's extension (writeReport).
class ReportExportReaction : public ActionReaction
{
  /// The texts keep the main window's translation context (translations/rotortwin_*.ts).
  Q_DECLARE_TR_FUNCTIONS(rotortwin::workbench::MainWindow)

public:
  /// `currentInput` gives the report's input as the window shows it now, its views up to date.
  ReportExportReaction(QAction* action,
                       QMainWindow* window,
                       std::function<ReportInput()> currentInput);
  /// Export to `path` without a dialog (HTML or PDF by extension).
  bool exportReport(const QString& path, QString* error = nullptr) const;

private:
  void triggered() override;
  QMainWindow* m_window;
  std::function<ReportInput()> m_currentInput;
};

/// Export current view: the chart of the current view tab as PNG, SVG, PDF or its data as CSV;
/// the 3D tab as a PNG of its picture.
class ViewExportReaction : public ActionReaction
{
  Q_DECLARE_TR_FUNCTIONS(rotortwin::workbench::MainWindow)

public:
  /// What the reaction asks of the window: the chart of a tab (up to date; null for a tab
  /// without one) and the 3D view of the tab `shaftTab` (made on first use).
  struct Views
  {
    QTabWidget* tabs = nullptr;
    int shaftTab = -1;
    std::function<views::ChartViewBase*(int tab)> chartOfTab;
    std::function<views::ShaftView*()> shaftView;
  };
  ViewExportReaction(QAction* action, QMainWindow* window, Views views);

private:
  void triggered() override;
  QMainWindow* m_window;
  Views m_views;
};

} // namespace rotortwin::workbench
