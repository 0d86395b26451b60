#pragma once
/// Per-revolution processing of a live stream: keyphasor pulses found incrementally as samples
/// arrive, and for each completed revolution the speed, the 1X and 2X vectors of every probe
/// (RevolutionVectors.h) and the revolution's waveform resampled at a fixed number of points
/// per revolution (for orbits).
///
/// The pulse detector is the Schmitt trigger of Keyphasor.h, run sample by sample: a pulse
/// fires when the (polarity-signed) signal passes threshold + h after having been below
/// threshold - h, and its time is the linearly interpolated crossing of the threshold itself.
/// The threshold (midway between the lowest and highest keyphasor value) and the polarity (a
/// pulse is a short excursion away from the mean) are learned from the first learnS seconds
/// of the stream, unless the settings fix them. A pulse closer to the previous one than
/// minIntervalFraction of the last revolution is a glitch and is dropped.
///
/// The vectors use the order-tracking arithmetic of OrderTracking.h on each revolution:
/// samplesPerRevolution points at shaft angles 2 pi k / S, linearly interpolated between raw
/// samples, then P_n = (2/S) sum_k v_k exp(-i n 2 pi k / S), scaled to metres by the probe's
/// metresPerUnit. On the same samples and pulses this gives the same vectors as the offline
/// path (signal::resampleSynchronous + trackVectors); tests/signal state how close.
///
/// Resynchronisation: push(..., continuesPrevious = false) (blocks lost, a clock jump, a rate
/// change) forgets the last pulse and the buffered samples, so no revolution ever spans a gap;
/// the next revolution starts at the next pulse. The learned levels are kept.

#include "signal/Keyphasor.h"
#include "signal/RevolutionVectors.h"

#include <complex>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rotortwin::signal
{

struct RevolutionTrackerSettings
{
  std::size_t samplesPerRevolution = 256;
  PulsePolarity polarity = PulsePolarity::Auto;
  std::optional<double> threshold;
  double hysteresisFraction = 0.1;
  /// Seconds of keyphasor signal from which threshold and polarity are learned.
  double learnS = 0.5;
  double minIntervalFraction = 0.5;
  int pulsesPerRevolution = 1;
  /// A revolution slower than this is not reported (the rotor stopped or a pulse was missed).
  double minSpeedRpm = 30.0;
  /// Keep the resampled waveform of each revolution (TrackedRevolution::waveformsM).
  bool keepWaveforms = true;
};

struct TrackedRevolution
{
  RevolutionVectors vectors;
  /// waveformsM[p][k]: probe p at shaft angle 2 pi k / S over the revolution [m].
  std::vector<std::vector<double>> waveformsM;
};

class RevolutionTracker
{
public:
  /// probes: channel names; metresPerUnit: the factor from each probe channel's unit to metres.
  /// Throws std::invalid_argument for mismatched lists or bad settings.
  RevolutionTracker(std::vector<std::string> probes,
                    std::vector<double> metresPerUnit,
                    RevolutionTrackerSettings settings = {});

  /// Feed a chunk of samples: firstSampleTimeS of its first sample, the rate, the keyphasor's
  /// samples and each probe's samples (probeSamples[p] has keyphasor.size() samples).
  /// continuesPrevious false resynchronises. Returns the revolutions completed by the chunk.
  std::vector<TrackedRevolution> push(double firstSampleTimeS,
                                      double sampleRateHz,
                                      std::span<const double> keyphasor,
                                      std::span<const std::span<const double>> probeSamples,
                                      bool continuesPrevious);

  /// Forget the last pulse and buffered samples (the next revolution starts at a new pulse).
  void resynchronise();

  const std::vector<std::string>& probes() const { return m_probes; }
  /// Learned (or given) trigger level and polarity; empty until learned.
  std::optional<double> threshold() const;
  PulsePolarity polarity() const { return m_polarity; }
  std::uint64_t revolutionsReported() const { return m_nextIndex; }
  std::uint64_t rejectedGlitches() const { return m_glitches; }
  /// Times [s] of every pulse taken (for tests and the bench; cleared by takePulseTimes).
  std::vector<double> takePulseTimes();

private:
  void learn(double sampleRateHz);
  void detect(std::vector<TrackedRevolution>& out);
  void onPulse(double positionSamples, std::vector<TrackedRevolution>& out);
  void trimBuffers();

  std::vector<std::string> m_probes;
  std::vector<double> m_metresPerUnit;
  RevolutionTrackerSettings m_settings;
  std::vector<std::complex<double>> m_kernel1, m_kernel2;

  // Buffers of contiguous samples; index 0 is global sample m_bufferStart of the current run.
  std::vector<double> m_kp;
  std::vector<std::vector<double>> m_probeBuffers;
  std::int64_t m_bufferStart = 0;
  std::int64_t m_scanned = 0;   ///< samples examined by the trigger (global index)
  double m_runStartTimeS = 0.0; ///< time of global sample 0 of the current run
  double m_rateHz = 0.0;
  bool m_running = false;

  bool m_learned = false;
  double m_threshold = 0.0, m_fire = 0.0, m_arm = 0.0, m_sign = 1.0;
  PulsePolarity m_polarity = PulsePolarity::Auto;
  bool m_armed = false;
  std::optional<double> m_lastPulse; ///< global sample position of the last accepted pulse
  int m_pulsesSinceRevolution = 0;
  std::optional<double> m_revolutionStart;
  double m_lastPeriodSamples = 0.0;
  double m_lastRateHz = 0.0;
  double m_lastRevolutionEndS = 0.0;
  bool m_lastWasContiguous = false;
  std::uint64_t m_nextIndex = 0;
  std::uint64_t m_glitches = 0;
  std::vector<double> m_pulseTimes;
};

} // namespace rotortwin::signal
