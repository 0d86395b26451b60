#pragma once
/// One shaft revolution of a live stream, as the per-revolution processing (RevolutionTracker.h)
/// hands it to the tracking twin, the CLI's `live` command and the workbench's Live panel.
///
/// A revolution runs from one keyphasor pulse's leading edge to the next (every
/// pulsesPerRevolution-th pulse); within it the speed is taken as constant, so the shaft angle
/// rises linearly from 0 to 2 pi (as in OrderTracking.h).
///
/// Phase convention (Bently, docs/architecture.md, shared by model and measurement): the nX
/// component of a probe's reading over the revolution is
///     r(t) = A cos(n theta(t) - phi),   theta = 0 at the keyphasor's leading edge,
/// A zero-to-peak in metres, phi the phase lag in degrees 0..360. It is stored as the phasor
///     P = A exp(-i phi),   so r = Re(P exp(i n theta)),
/// the same complex number sim::HarmonicResponse gives for a model probe (reading =
/// Re(R exp(i n Omega t))), so a measured and a predicted vector subtract directly into a
/// residual. |P| is the amplitude [m 0-pk], signal::phaseLagDegOf(P) the lag [deg].

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace rotortwin::signal
{

struct RevolutionVectors
{
  /// Revolutions counted since the stream started (0 first); keeps counting across a
  /// resynchronisation, so a gap in `index` means revolutions were lost (dropped blocks, a
  /// stall) and none were invented.
  std::uint64_t index = 0;
  /// Time of the keyphasor edge that starts the revolution [s] on the stream's clock (the
  /// sources' first-sample times, io/SampleStream.h).
  double timeS = 0.0;
  /// Length of the revolution [s] (pulse to pulse).
  double durationS = 0.0;
  /// Mean speed over the revolution [rpm] = 60 / durationS.
  double speedRpm = 0.0;
  /// Probe channel names, in the order of the vectors below (the stream's channel names).
  std::vector<std::string> probes;
  /// 1X phasor per probe [m, zero-to-peak], P = A exp(-i phi_lag).
  std::vector<std::complex<double>> oneX;
  /// 2X phasor per probe [m, zero-to-peak], phase lag in degrees of the 2X cycle.
  std::vector<std::complex<double>> twoX;
  /// True when the revolution follows the previous one without a gap (index - 1 ended where
  /// this one starts); false for the first revolution after a start or a resynchronisation.
  bool contiguous = false;
};

} // namespace rotortwin::signal
