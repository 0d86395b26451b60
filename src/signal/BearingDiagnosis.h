#pragma once
/// Bearing fault detection from the envelope spectrum: lines at the defect frequencies
/// (BearingGeometry.h), their harmonics and sidebands, each tested against the local floor
/// (SpectralLineTest.h).
///
/// Signatures looked for (shaft speed fr):
///   outer race  BPFO and harmonics (the defect is fixed in the load zone: no modulation)
///   inner race  BPFI and harmonics with sidebands at +-fr (the defect turns through the load)
///   ball        2 x BSF and harmonics (a spall on a ball meets both races once per spin) with
///               sidebands at +-FTF (the ball is carried through the load zone at cage speed),
///               and the odd multiples of BSF (BSF, 3 BSF, ...: the two races are struck unequally
///               hard, so every other impact is weaker)
///   cage        FTF and harmonics
/// The fundamental is searched within +-slipFraction of its kinematic value; harmonics h >= 2
/// at h times the fundamental found, within a quarter of that (the ball's BSF lines at half the
/// 2 x BSF found). Defects are then ranked, and a weaker defect's lines that coincide with a
/// stronger detected defect's family (harmonics with up to three sidebands either side) are
/// attributed to the stronger one: an inner-race fault's shaft-rate sidebands fill every window
/// of the other defects.
///
/// Evidence score of one defect: detected when at least two of its harmonics, or its fundamental
/// and one sideband (for the ball also its fundamental and one BSF line), are significant. Score
/// 0.5 for the minimum, +0.15 per further harmonic, +0.1 per further sideband or BSF line, +0.1
/// when the fundamental stands 20 dB above the floor; at most 0.97.
///
/// Findings (calibration, tests/signal/BearingCalibrationTest.cpp): a part is named only when
/// its evidence is more than the minimum (score >= kNamedScore) and stands clear of every other
/// defect's (score - next score >= kNamedMargin); its confidence is then the score, and the
/// weaker detected families are listed in its evidence. Otherwise, when some defect is
/// detected, one finding of kind
/// "bearing_defect_type_unclear" says that a bearing defect's line family is there and lists the
/// candidates with their scores, confidence the highest score: weak evidence (best score below
/// kNamedScore) or conflicting evidence (two families within kNamedMargin, even two strong ones:
/// a combined defect is possible, but so is a family the rules misread) never names a part.

#include "signal/BearingGeometry.h"
#include "signal/Envelope.h"
#include "signal/Finding.h"
#include "signal/SpectralLineTest.h"
#include "signal/Spectrum.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rotortwin::signal
{

struct BearingDiagnosisOptions
{
  int harmonics = 3;
  /// Search window half-width as a fraction of each line's frequency (bearing slip, speed
  /// uncertainty); at least two bins.
  double slipFraction = 0.02;
  double falseAlarmProbability = 1e-3;
  /// Envelope band; empty = the band of largest spectral kurtosis among those at least
  /// 4 x BPFI wide starting above 10 x shaft speed.
  std::optional<Band> band;
  /// Envelope spectrum bin spacing; 0 = fr / 40.
  double resolutionHz = 0.0;
};

struct DefectLines
{
  std::string kind; ///< "bearing_outer_race", "bearing_inner_race", "bearing_ball", "bearing_cage"
  double fundamentalHz = 0.0;
  std::vector<LineTest> harmonics; ///< harmonic h = index + 1
  std::vector<LineTest> sidebands; ///< lower then upper, around each significant harmonic
  /// Ball only: BSF x (2h - 1), h = 1..harmonics (once per ball spin and its odd multiples).
  std::vector<LineTest> spinLines;
  int significantHarmonics = 0;
  int significantSidebands = 0;
  int significantSpinLines = 0;
  bool detected = false;
  double confidence = 0.0; ///< the evidence score above (0 when not detected)
};

/// Calibration of the findings (see above and BearingCalibrationTest).
inline constexpr double kNamedScore = 0.65;
inline constexpr double kNamedMargin = 0.2;

struct BearingDiagnosis
{
  Band band;
  bool bandFromKurtosis = false;
  double bandKurtosis = 0.0;
  Spectrum envelope;
  DefectOrders orders;
  std::vector<DefectLines> defects; ///< outer, inner, ball, cage
  /// Named defects, or one "bearing_defect_type_unclear"; most confident first.
  std::vector<Finding> findings;
};

/// The findings from the four tested defects (outer, inner, ball, cage; after attribution):
/// the calibration rule above. `band` and `channel` go into the evidence and the findings.
std::vector<Finding> bearingFindings(const std::vector<DefectLines>& defects,
                                     const Band& band,
                                     const std::string& channel = "");

/// Envelope analysis of x (sampled at fs, in `unit`) for a bearing of the given geometry on a
/// shaft turning at shaftHz. Throws std::invalid_argument on bad input.
BearingDiagnosis diagnoseBearing(std::span<const double> x,
                                 double sampleRateHz,
                                 double shaftHz,
                                 const BearingGeometry& geometry,
                                 const BearingDiagnosisOptions& options = {},
                                 const std::string& unit = "",
                                 const std::string& channel = "");

} // namespace rotortwin::signal
