#pragma once
/// One entry point per kind of record for every identification method: a spectrum or FRF
/// (complex, or magnitude only), or a free decay in time.
///
///   Peak          frequencies of the most prominent peaks (damping not estimated: NaN)
///   HalfPower     peak frequencies, damping from the half-power bandwidth
///   LogDecrement  per peak of the decay's spectrum, band-passed log decrement in time
///   DampedSineFit per peak of the decay's spectrum, band-passed damped-sinusoid fit in time
///   Lscf          poles from an LSCF stabilisation diagram, residues by LSFD (complex data)
/// When the data went through an exponential window of time constant tauS, the damping the
/// window added is removed (correctExponentialWindow). Magnitude-only spectra allow Peak and
/// HalfPower only; time-domain methods need a decay.

#include "signal/modal/ModalResult.h"
#include "signal/modal/ModalSynthesis.h"
#include "signal/modal/StabilisationDiagram.h"

#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rotortwin::signal
{

enum class ModalMethod
{
  Peak,
  HalfPower,
  LogDecrement,
  DampedSineFit,
  Lscf
};

/// "peak", "halfpower" (or "half-power"), "logdec", "fit", "lscf"; throws std::invalid_argument
/// naming the text and the choices otherwise.
ModalMethod parseModalMethod(const std::string& text);
std::string toString(ModalMethod method);
/// True for methods that work on a spectrum (Peak, HalfPower, Lscf).
bool isFrequencyDomain(ModalMethod method);

struct IdentificationOptions
{
  ModalMethod method = ModalMethod::Lscf;
  /// Band searched; maxFrequencyHz 0 means up to the last line (or fs / 2).
  double minFrequencyHz = 0.0;
  double maxFrequencyHz = 0.0;
  /// At most this many modes, the strongest. Peak and half-power: the most prominent peaks, and
  /// for velocity or acceleration data their prominence in dB less 20 rankingDerivativeOrder
  /// log10(2 pi f). LSCF and the time-domain methods: modal peak height divided by
  /// (2 pi f)^rankingDerivativeOrder.
  std::size_t maxModes = 8;
  /// How many times the measured quantity is a time derivative of displacement: 0 for a
  /// displacement (receptance) spectrum, 1 for velocity (mobility), 2 for acceleration
  /// (accelerance). Ranking by the displacement a mode contributes keeps the low modes of an
  /// accelerometer hammer test: accelerance grows as f^2, so ranking by its own height keeps the
  /// highest modes instead (a 759 mm cantilever's 4th-6th modes over its 1st-3rd).
  int rankingDerivativeOrder = 0;
  double minProminenceDb = 10.0;
  /// LSCF: highest model order of the diagram (0: from the number of peaks in the band).
  std::size_t maxOrder = 0;
  StabilisationCriteria criteria;
  /// LSCF: a stable pole is kept as a mode when its modal peak |R| / (zeta wn) is at least this
  /// fraction of the measured |H| at its frequency (noise poles contribute far less).
  double minContribution = 0.1;
  /// LSCF: and its modal peak is at least this fraction of the strongest mode's (-60 dB).
  double minRelativePeak = 1e-3;
};

/// IdentificationOptions::rankingDerivativeOrder for a channel's unit: 0 displacement, 1 velocity,
/// 2 acceleration, from quantityOfUnit (OverallValues.h); an FRF's "per force" denominator
/// ("g/N", "(m/s^2)/N", "m/s/lbf") is ignored. 0 for units it does not know.
int rankingDerivativeOrderOfUnit(std::string unit);

struct IdentifiedModes
{
  std::vector<ModeEstimate> modes;
  /// LSCF only: the diagram and the fitted modal model with its relative fit error.
  std::optional<StabilisationDiagram> diagram;
  std::optional<ModalModel> model;
  double lowHz = 0.0;
  double highHz = 0.0;
  double fitError = 0.0;
};

/// Modes from a spectrum or FRF: values[k] at frequencyHz[k]; magnitudeOnly when the values are
/// real magnitudes (linear, not dB). Throws std::invalid_argument for a method the data cannot
/// support, mismatched sizes or non-finite values.
IdentifiedModes identifyFromSpectrum(const std::vector<double>& frequencyHz,
                                     const std::vector<std::complex<double>>& values,
                                     bool magnitudeOnly,
                                     const IdentificationOptions& options,
                                     double exponentialTauS = 0.0);

/// Modes from a free decay starting at (or just before) the impact.
IdentifiedModes identifyFromDecay(const std::vector<double>& decay,
                                  double sampleRateHz,
                                  const IdentificationOptions& options,
                                  double exponentialTauS = 0.0);

} // namespace rotortwin::signal
