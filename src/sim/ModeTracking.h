#pragma once
/// The one Campbell-tracking and critical-speed routine, written against a source of complex
/// modes of a linear rotor model (full, reduced on a ModalBasis, or the live model's reduced
/// basis with its edits): ModalAnalysis (CampbellDiagram.h, CriticalSpeeds.h) and
/// LiveResponseModel both call it with their own ModeSource.
///
/// Campbell: the first speed's lowest modeCount oscillatory modes start the tracks; at each later
/// speed modeCount + extraCandidates modes are candidates, assigned to the tracks by MAC
/// (MacTracking.h), so lines may cross. Every speed is analysed at campbellAnalysisSpeed (0 rpm
/// at 0.01 rpm: the forward/backward pairs are separated and each track starts with a definite
/// whirl).
///
/// Critical speeds: the roots of g(Omega) = omega_d,track(Omega) - n Omega [rpm: 60 f_d - n s]
/// bracketed where g changes sign between grid speeds of the diagram, refined by Illinois regula
/// falsi (IllinoisRoot.h) with the mode at each trial speed continued from the last
/// (ModeSource::follow), then handed to ModeSource::finish (which may re-solve the root on a
/// full model). A mode of (nearly) 0 Hz crossing below 1 rpm is a rigid-body mode of a free-free
/// rotor, not a critical speed, and is left out; the same crossing found from two tracks (same
/// order and whirl within 2 x toleranceRpm) is reported once; roots outside the grid's range
/// (+- toleranceRpm) are dropped. Sorted by speed.

#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"

#include <atomic>
#include <memory>
#include <vector>

namespace rotortwin::sim
{

class SparseFullModel;

/// A critical speed's root and mode after ModeSource::finish.
struct FinishedRoot
{
  double speedRpm = 0.0;
  ComplexMode mode;
  /// True when speedRpm is the full model's (see CriticalSpeed::refinedOnFullModel).
  bool refinedOnFullModel = false;
};

/// The complex modes of one linear rotor model, as the tracking routine asks for them. Speeds
/// given to it are analysis speeds (campbellAnalysisSpeed applied) in rpm.
class ModeSource
{
public:
  virtual ~ModeSource() = default;
  /// The oscillatory modes at speedRpm, ascending damped frequency, at most count, each with its
  /// eigenvalue, frequencies, damping, whirl and MAC coordinates (ComplexMode::coordinates).
  virtual std::vector<ComplexMode> modesAt(double speedRpm, std::size_t count) const = 0;
  /// The mode at speedRpm that continues `from` (a trial speed of the root search). Default: the
  /// best MAC match among modesAt(speedRpm, candidates); throws std::runtime_error when there
  /// is no mode.
  virtual ComplexMode follow(double speedRpm,
                             const ComplexMode& from,
                             std::size_t candidates) const;
  /// The reported root and mode of a crossing found at rootRpm with `mode` (the mode of the
  /// last trial speed, which is rootRpm). Default: both as found, refinedOnFullModel false.
  virtual FinishedRoot finish(double rootRpm,
                              int order,
                              const ComplexMode& mode,
                              double toleranceRpm,
                              std::size_t candidates) const;
};

/// Index of the oscillatory mode of `modes` whose coordinates match `reference` best by MAC;
/// modes.size() when there is none.
std::size_t bestMacMatch(const std::vector<ComplexMode>& modes, const Eigen::VectorXcd& reference);

/// The modes of a ModalAnalysis (full or reduced solver): oscillatory modes of modesAt without
/// shapes; finish() takes the mode at the root with its shape, and with polishOnFullModel (a
/// reduced solver) re-solves the root on the full model by the secant method on g, each full
/// mode by nonlinear inverse iteration from the reduced one (refineWithFullModel), until the
/// step is below a tenth of the tolerance. When the full model's iteration does not converge
/// (an ill-conditioned model, ModelConditioning.h) the reduced root is kept.
class AnalysisModes : public ModeSource
{
public:
  /// The analysis must outlive this object.
  explicit AnalysisModes(const ModalAnalysis& analysis, bool polishOnFullModel = false);
  ~AnalysisModes() override;
  std::vector<ComplexMode> modesAt(double speedRpm, std::size_t count) const override;
  FinishedRoot finish(double rootRpm,
                      int order,
                      const ComplexMode& mode,
                      double toleranceRpm,
                      std::size_t candidates) const override;

private:
  const ModalAnalysis& m_analysis;
  /// The full model the roots are polished on (null without polishing).
  std::unique_ptr<SparseFullModel> m_full;
};

/// The Campbell diagram of `source` at speedsRpm (finite, any order; analysed in the given
/// order). Throws std::invalid_argument for no speeds, a zero mode count or a speed that is not
/// finite, std::runtime_error when a later speed has fewer modes than tracks (`who` starts the
/// messages). When *cancel becomes true (checked before each speed) it stops, sets *cancelled
/// and returns what is complete.
CampbellDiagram trackCampbell(const ModeSource& source,
                              const std::vector<double>& speedsRpm,
                              const CampbellOptions& options,
                              const char* who = "Campbell diagram",
                              const std::atomic<bool>* cancel = nullptr,
                              bool* cancelled = nullptr);

/// What bracketCriticalSpeeds searches for.
struct CriticalSearch
{
  std::vector<int> orders{ 1 };
  double toleranceRpm = 0.01;
  /// Modes solved per trial speed when a mode is matched by MAC.
  std::size_t candidates = 12;
  const std::atomic<bool>* cancel = nullptr;
};

/// The critical speeds of the tracks of `campbell` (computed from `source`, at least two speeds).
/// Throws std::invalid_argument for a non-positive tolerance or order. When *search.cancel
/// becomes true (checked per bracket) it stops, sets *cancelled and returns nothing.
std::vector<CriticalSpeed> bracketCriticalSpeeds(const ModeSource& source,
                                                 const CampbellDiagram& campbell,
                                                 const CriticalSearch& search,
                                                 bool* cancelled = nullptr);

} // namespace rotortwin::sim
