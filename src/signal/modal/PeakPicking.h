#pragma once
/// Peak picking on a magnitude spectrum or FRF magnitude.
///
/// A peak is a local maximum of |H| whose topographic prominence (in dB: its height above the
/// higher of the two lowest points separating it from a higher peak on either side, or from the
/// end of the band) is at least minProminenceDb. Its frequency is refined by a parabola through
/// the three lines around the maximum on the dB scale (exact for a Gaussian peak, within a small
/// fraction of a line for resonances resolved by several lines).

#include <cstddef>
#include <limits>
#include <vector>

namespace rotortwin::signal
{

struct PeakPickingOptions
{
  double minFrequencyHz = 0.0;
  double maxFrequencyHz = std::numeric_limits<double>::infinity();
  /// At most this many peaks, the most prominent ones (then sorted by frequency).
  std::size_t maxPeaks = 10;
  double minProminenceDb = 6.0;
  /// Peaks closer than this keep only the more prominent one (0: no limit).
  double minSeparationHz = 0.0;
};

/// A peak found by prominence (not signal::SpectralPeak of Spectrum.h, which is a different
/// record: one name for two layouts broke the one-definition rule and corrupted memory).
struct ProminentPeak
{
  std::size_t index = 0;
  /// Interpolated frequency and magnitude (linear units of the input).
  double frequencyHz = 0.0;
  double magnitude = 0.0;
  double prominenceDb = 0.0;
};

/// Peaks of `magnitude` (linear, >= 0) over `frequencyHz` (ascending, uniformly or not).
/// Throws std::invalid_argument on mismatched sizes or non-finite values (naming the line).
std::vector<ProminentPeak> pickPeaks(const std::vector<double>& frequencyHz,
                                     const std::vector<double>& magnitude,
                                     const PeakPickingOptions& options = {});

/// Converts dB values (20 log10 of an amplitude) to linear amplitudes.
std::vector<double> fromDecibel(const std::vector<double>& dB);

} // namespace rotortwin::signal
