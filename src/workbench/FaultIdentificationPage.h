#pragma once
/// The Faults window's fault identification page: equivalent fault loads fitted at every node
/// (sim::faults::FaultForceIdentifier, complex least squares) for the chosen orders and loads,
/// with the thesis' Monte Carlo search beside it (sim::faults::MonteCarloSearchOptions); its
/// typed result (FaultIdentificationRun) as the residual map along the shaft and the best fit
/// in physical terms (g mm at an angle, N at a phase).

#include "sim/faults/FaultForceIdentifier.h"
#include "workbench/FaultsPageSupport.h"

#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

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

/// The options of one identification: which orders as which equivalent load, and the Monte
/// Carlo baseline when it is asked for.
struct FaultIdentificationOptions
{
  std::vector<std::pair<int, sim::faults::EquivalentLoad>> orders;
  bool monteCarlo = true;
  sim::faults::MonteCarloSearchOptions monteCarloOptions;
};

/// Results of one fault identification run (least squares, and the Monte Carlo baseline when
/// it was asked for), per harmonic order.
struct FaultIdentificationRun
{
  double speedRpm = 0.0;
  std::vector<sim::faults::OrderIdentification> leastSquares;
  std::vector<sim::faults::OrderIdentification> monteCarlo;
};

class FaultIdentificationPage : public QWidget
{
  Q_OBJECT

public:
  FaultIdentificationPage(FaultsPageContext context, int page, QWidget* parent = nullptr);

  const std::optional<FaultIdentificationRun>& result() const { return m_identification; }
  void setRunning(bool running);

public Q_SLOTS:
  void run();

private:
  FaultIdentificationOptions optionsFromWidgets() const;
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
  std::optional<FaultIdentificationRun> m_identification;
  QString m_identifiedLog; ///< the log the shown identification belongs to
};

} // namespace rotortwin::workbench
