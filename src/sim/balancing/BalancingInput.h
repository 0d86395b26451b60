#pragma once
/// Measured 1X vectors as balancing runs, whatever file they came from: channels are the probes
/// at each speed (speeds within 2 % of each other are one speed, the mean of its vectors), the
/// vectors of one channel at one run its repeated acquisitions.

#include "model/Rotor.h"
#include "sim/balancing/InfluenceMatrix.h"

#include <complex>
#include <string>
#include <vector>

namespace rotortwin::sim::balancing
{

/// One measured 1X vector (project convention, metres zero-to-peak).
struct VectorRecord
{
  std::string probe;
  double speedRpm = 0.0;
  std::complex<double> phasorM;
  std::string run; ///< the run (acquisition) name of its row; may be empty
};

/// The channels of the vectors: probes in order of first appearance, speeds ascending.
std::vector<BalancingChannel> channelsOf(const std::vector<VectorRecord>& vectors);

/// The vectors as one run on these channels (a vector within 3 % of a channel's speed is a
/// repeat of it); vectors whose run does not start with `runPrefix` are left out (empty: all).
BalancingRun runOf(const std::vector<VectorRecord>& vectors,
                   const std::vector<BalancingChannel>& channels,
                   const std::string& runPrefix = {});

/// Subtracts the reference run's mean at each channel the run measured. Throws
/// std::invalid_argument naming the probe and speed when the reference lacks one.
void subtractReference(BalancingRun& run,
                       const BalancingRun& reference,
                       const std::vector<BalancingChannel>& channels);

/// Mass [kg] and centre of mass [m from the shaft's left end] of the rotor: shaft sections as
/// conical frusta of their material's density (centre of each at its middle), disks as given.
struct RotorMass
{
  double massKg = 0.0;
  double centreOfMassM = 0.0;
};
RotorMass rotorMassOf(const model::Rotor& rotor);

} // namespace rotortwin::sim::balancing
