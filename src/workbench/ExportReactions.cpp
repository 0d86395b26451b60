#include "workbench/ExportReactions.h"

#include "views/ChartViewBase.h"
#include "views/ShaftView.h"

#include <QAction>
#include <QFileDialog>
#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>
#include <QTabWidget>

namespace rotortwin::workbench
{

ReportExportReaction::ReportExportReaction(QAction* action,
                                           QMainWindow* window,
                                           std::function<ReportInput()> currentInput)
  : ActionReaction(action)
  , m_window(window)
  , m_currentInput(std::move(currentInput))
{
}

bool ReportExportReaction::exportReport(const QString& path, QString* error) const
{
  return writeReport(m_currentInput(), path, error);
}

void ReportExportReaction::triggered()
{
  const QString path = QFileDialog::getSaveFileName(
    m_window, tr("Export report"), QString(), tr("PDF (*.pdf);;HTML (*.html)"));
  if (path.isEmpty())
    return;
  QString error;
  if (!exportReport(path, &error))
    QMessageBox::warning(m_window, tr("Report"), error);
  else
    m_window->statusBar()->showMessage(tr("Report written to %1").arg(path), 5000);
}

ViewExportReaction::ViewExportReaction(QAction* action, QMainWindow* window, Views views)
  : ActionReaction(action)
  , m_window(window)
  , m_views(std::move(views))
{
}

void ViewExportReaction::triggered()
{
  QString error;
  const int tab = m_views.tabs->currentIndex();
  if (tab == m_views.shaftTab)
  {
    const QString path = QFileDialog::getSaveFileName(
      m_window, tr("Export 3D view"), QString(), tr("PNG image (*.png)"));
    if (!path.isEmpty() && !m_views.shaftView()->exportPng(path, &error))
      QMessageBox::warning(m_window, tr("Export"), error);
    return;
  }
  auto* chart = m_views.chartOfTab(tab);
  if (!chart)
    return;
  const QString path = QFileDialog::getSaveFileName(
    m_window,
    tr("Export view"),
    QString(),
    tr("PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV data (*.csv)"));
  if (path.isEmpty())
    return;
  bool ok = false;
  if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive))
    ok = chart->exportSvg(path, &error);
  else if (path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive))
    ok = chart->exportPdf(path, &error);
  else if (path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive))
    ok = chart->exportCsv(path, &error);
  else
    ok = chart->exportPng(path, &error);
  if (!ok)
    QMessageBox::warning(m_window, tr("Export"), error);
}

} // namespace rotortwin::workbench
