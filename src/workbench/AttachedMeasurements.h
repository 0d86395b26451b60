#pragma once
/// The measurements the open model names (twin/AttachedMeasurements.h), read on a worker when a
/// model or project is opened, and held in what the views draw beside the model: run-up curves
/// (Bode and polar, with the runout the model adds where it is compared with a raw channel) and
/// dwell orbits (1X ellipses at each probe station). A table that is missing or unreadable is
/// not shown and the problem names the file; nothing is filled in.

#include "model/Rotor.h"
#include "twin/AttachedMeasurements.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <complex>
#include <optional>
#include <vector>

namespace rotortwin::workbench
{

class JobRunner;

/// What the views show of the model's measurements (metres, project phasor convention).
struct AttachedMeasurementData
{
  struct RunUp
  {
    QString name;   ///< "X1 measured (runup_bode.csv)"
    QString probe;  ///< the model probe
    QString source; ///< the table's file name
    std::vector<double> speedRpm;
    std::vector<std::complex<double>> phasorM;
    /// The table's 1X runout at this probe (the model adds it to compare with a raw channel).
    std::optional<std::complex<double>> runoutM;
  };
  struct Orbit
  {
    QString source;
    twin::DwellOrbit orbit;
  };
  std::vector<RunUp> runUps;
  std::vector<Orbit> orbits;
  /// One line per table that could not be shown, naming the file.
  QStringList problems;
  /// One line per table shown: file, vectors, probes.
  QStringList shown;

  bool empty() const { return runUps.empty() && orbits.empty(); }
  /// Lowest and highest run-up speed [rpm] (0, 0 without run-ups).
  std::pair<double, double> runUpSpanRpm() const;
  /// Speeds [rpm] at which to draw the model beside the run-ups: every 50 rpm over their span,
  /// every 5 rpm where a run-up's amplitude is above a quarter of its peak (its resonances:
  /// the rig's half-power width is 130 rpm at 1648 rpm). Empty without run-ups.
  std::vector<double> comparisonSpeedsRpm() const;
  /// The highest dwell speed with an orbit [rpm], or nullopt.
  std::optional<double> dwellSpeedRpm() const;
};

/// Reads every measurement the model file `modelFilePath` names (model::readMeasurementReferences)
/// for `rotor` (the model as shown: its probe stations give the orbits); problems are
/// collected, not thrown. Pure computation: runs on a worker.
AttachedMeasurementData readAttachedMeasurements(const model::Rotor& rotor,
                                                 const QString& modelFilePath);

/// Reads a model's measurements on a worker; a newer load drops an older one's result.
class AttachedMeasurementLoader : public QObject
{
  Q_OBJECT

public:
  explicit AttachedMeasurementLoader(QObject* parent = nullptr);
  ~AttachedMeasurementLoader() override;

  /// Start reading the measurements the model file names (an empty path delivers an empty set
  /// at once).
  void load(const model::Rotor& rotor, const QString& modelFilePath);
  bool isLoading() const;

Q_SIGNALS:
  void loaded(const rotortwin::workbench::AttachedMeasurementData& data);

private:
  JobRunner* m_runner;
};

} // namespace rotortwin::workbench
