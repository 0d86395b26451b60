#pragma once
/// The Faults window's fault identification page: an editor of the twin's options
/// (twin::FaultIdentificationOptions: orders and their equivalent loads, the thesis' Monte Carlo
/// search and its samples per node) and its typed result (twin::FaultIdentificationResult) as
/// the residual map along the shaft and the best fit in physical terms (g mm at an angle, N at
/// a phase).

#include "twin/FaultIdentification.h"
#include "workbench/FaultsPageSupport.h"

#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace rotortwin::views
{
class ResidualMapView;
}

namespace rotortwin::workbench
{

class FaultIdentificationPage : public QWidget
{
  Q_OBJECT

public:
  FaultIdentificationPage(FaultsPageContext context, int page, QWidget* parent = nullptr);

  const std::optional<twin::FaultIdentificationResult>& result() const { return m_identification; }
  void setRunning(bool running);

public Q_SLOTS:
  void run();

private:
  twin::FaultIdentificationOptions optionsFromWidgets() const;
  void showIdentification();

  FaultsPageContext m_context;
  int m_page;
  PageMessage* m_message;
  QCheckBox* m_order1;
  QCheckBox* m_order2;
  QComboBox* m_order2Load;
  QCheckBox* m_monteCarlo;
  QSpinBox* m_mcSamples;
  QPushButton* m_run;
  QTableWidget* m_table;
  views::ResidualMapView* m_residualMap;
  std::optional<twin::FaultIdentificationResult> m_identification;
  QString m_identifiedLog; ///< the log the shown identification belongs to
};

} // namespace rotortwin::workbench
