#pragma once
/// Rolling amplitude spectra of a live channel, for the live spectrum and the waterfall: every
/// hopS of stream time, the amplitude spectrum (Spectrum.h: zero-to-peak, Hann window, mean
/// removed, amplitude-corrected) of the latest segmentLength samples. A break in the stream
/// (continuesPrevious false, another rate) starts the segment again, so no spectrum mixes
/// samples from both sides of a gap.

#include "signal/Spectrum.h"

#include <span>
#include <vector>

namespace rotortwin::signal
{

struct RollingSpectrumSettings
{
  /// Samples per spectrum (resolution fs / segmentLength).
  std::size_t segmentLength = 4096;
  /// Stream time between spectra [s].
  double hopS = 0.25;
  WindowType window = WindowType::Hann;
  /// Factor applied to the samples before the transform (e.g. metres per channel unit).
  double scale = 1.0;
  std::string unit;
};

/// One spectrum of the stream: the segment ends at endTimeS.
struct TimedSpectrum
{
  double endTimeS = 0.0;
  Spectrum spectrum;
};

class RollingSpectrum
{
public:
  explicit RollingSpectrum(RollingSpectrumSettings settings = {});
  std::vector<TimedSpectrum> push(double firstSampleTimeS,
                                  double sampleRateHz,
                                  std::span<const double> samples,
                                  bool continuesPrevious);

private:
  RollingSpectrumSettings m_settings;
  std::vector<double> m_ring; ///< the last segmentLength samples, oldest first after rotation
  std::size_t m_filled = 0;
  std::size_t m_head = 0;
  double m_rateHz = 0.0;
  double m_nextDueS = 0.0;
  double m_expectedS = 0.0;
  bool m_running = false;
};

} // namespace rotortwin::signal
