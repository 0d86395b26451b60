#pragma once
/// What the Faults window's pages share: the context a page works in (the project, the chosen
/// log, the one job strip), the in-place message line of a page, the measured nx vectors of a
/// log at the model's probes, the parameters a user may pick, and small table helpers.
/// Phasors are A e^{-i phi} with A zero-to-peak in metres and phi the Bently phase lag.

#include "workbench/ProjectDocument.h"

#include <QLabel>
#include <QString>
#include <QStringList>

#include <complex>
#include <string>
#include <vector>

class QComboBox;
class QTableWidget;
class QTableWidgetItem;

namespace rotortwin::workbench
{

class FaultsJobStrip;

/// Where a page of the Faults window works: the project, the log chosen above the pages, and
/// the strip that runs one job at a time under them.
struct FaultsPageContext
{
  ProjectDocument* document = nullptr;
  QComboBox* logCombo = nullptr;
  FaultsJobStrip* jobs = nullptr;

  QString logName() const;
};

/// A page's message line: errors (naming what is missing) in bold red, notes in grey; hidden
/// while empty. Its objectName is "pageMessage" (one per page).
class PageMessage : public QLabel
{
  Q_OBJECT

public:
  explicit PageMessage(QWidget* parent);
  void say(const QString& text, bool error);
  bool isError() const { return property("error").toBool(); }
};

namespace faults
{

/// The measured nx vectors of a log at the model's probes (model probe order), in metres.
struct MeasuredVectors
{
  QString logName;
  double speedRpm = 0.0;
  std::size_t revolutions = 0;
  std::vector<std::string> probes;
  std::vector<std::complex<double>> oneX, twoX; ///< NaN where the log has no such probe
  std::size_t measured = 0;
  QStringList notes; ///< what was left out, and why
};

/// Runs on the worker: the 1x and 2x vectors at the model's probes through the twin's one
/// measurement (twin::measureNxVectors, its default samples per revolution). Throws
/// std::runtime_error naming what is missing.
MeasuredVectors measuredVectors(const LoadedLog& log, const model::Rotor& rotor);

/// What is missing for a study that needs the measured vectors; empty when nothing is.
QString missingForMeasured(const ProjectDocument& doc, const QString& logName);

/// A parameter a user may pick: every bearing coefficient, disk mass, unbalance and material
/// constant of the rotor, and the "every bearing" ties.
struct PathChoice
{
  QString path;
  QString label;
  /// Why the path cannot be used with this rotor ("" when it can): the entry is listed
  /// greyed out with this text, never dropped in silence.
  QString problem;
};
std::vector<PathChoice> parameterChoices(const model::Rotor& rotor);

/// The angle of z counter-clockwise from +x in degrees [0, 360) (not a phase lag).
double degOf(std::complex<double> z);
bool finite(std::complex<double> z);
/// Metres as micrometres with 2 or 3 decimals; "-" when not finite.
QString um(double metres);
QString num(double v, int digits = 4);
/// A read-only table cell (right-aligned when numeric).
QTableWidgetItem* cell(const QString& text, bool numeric = false);
/// Empties a table and gives it these column headers.
void prepareTable(QTableWidget* table, const QStringList& headers);

} // namespace faults

} // namespace rotortwin::workbench
