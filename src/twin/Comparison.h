#pragma once
/// Use case "compare a log with the model": the measured 1x vector of every probe against the
/// model's 1x unbalance response at that probe, the one rule of rotortwin-cli compare and the
/// workbench's Compare panel.
///
/// Per probe (phasors P = A e^{-i phi}, A zero-to-peak [m], phi the Bently phase lag,
/// core/Conventions.h):
///   amplitude error   (A_model - A_measured) / A_measured * 100 %
///   accuracy ratio    chi = A_measured / A_model (the thesis' X_true / X_model: 1 is a perfect
///                     model, above 1 the model under-predicts; NaN for a zero model amplitude)
///   phase difference  phi_measured - phi_model wrapped to (-180, 180] (measured minus model, as
///                     everywhere in RotorTwin; positive when the rig lags the model), only with
///                     a keyphasor.
/// The measured vectors come from measureNxVectors (NxVectors.h, order 1), the model's from the
/// rotor's unbalances at the measured speed (or a speed given), on the full model
/// (sim::unbalanceProbePhasors).

#include "io/RigLog.h"
#include "model/Rotor.h"
#include "twin/NxVectors.h"

#include <complex>
#include <string>
#include <vector>

namespace rotortwin::twin
{

struct ProbeComparison
{
  std::string probe;
  double measuredM = 0.0;
  double modelM = 0.0;
  double measuredPhaseDeg = 0.0;
  double modelPhaseDeg = 0.0;
  double errorPercent = 0.0;
  double chi = 0.0;
  /// Measured minus model phase lag in (-180, 180]; NaN without a phase reference.
  double phaseDifferenceDeg = 0.0;
};

/// The comparison of one probe's measured and model 1x phasors [m] (withPhase false: the
/// measurement has amplitudes only, the phase difference is NaN).
ProbeComparison compareProbe(std::string probe,
                             std::complex<double> measuredM,
                             std::complex<double> modelM,
                             bool withPhase = true);

struct ComparisonOptions
{
  /// How the log's vectors are measured (orders are taken as 1).
  NxVectorOptions vectors;
  /// Speed of the model's response [rpm]; 0 = the measured speed.
  double modelSpeedRpm = 0.0;
};

/// The table every front end reads (OptionTable.h).
const OptionTable<ComparisonOptions>& comparisonOptionTable();

struct ComparisonResult
{
  std::string source;
  double speedRpm = 0.0;      ///< the measured speed
  double modelSpeedRpm = 0.0; ///< the model's response speed
  bool withPhase = false;
  std::vector<ProbeComparison> rows; ///< the measured probes, model probe order
  std::vector<std::string> notes;    ///< probes left out, and why
};

/// Throws like measureNxVectors (a log without any probe to measure), and
/// std::invalid_argument when the model has no unbalance (no response to compare with).
ComparisonResult compareWithModel(const io::RigLog& log,
                                  const model::Rotor& rotor,
                                  const ComparisonOptions& options = {},
                                  const std::vector<ProbeChannel>& mapping = {},
                                  std::string source = {});

} // namespace rotortwin::twin
