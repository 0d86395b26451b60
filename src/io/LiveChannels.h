#pragma once
/// Which channels of a live stream are the keyphasor and the displacement probes, from the
/// channel names and units a stream carries (SampleStream.h): the keyphasor by name, or the
/// one channel named like one (KP, keyphasor, kph, tach, tacho, once-per-rev); the probes by
/// name, or every channel whose unit is a displacement (m, mm, um, mil), with the factor from
/// that unit to metres.

#include "io/SampleStream.h"

#include <string>
#include <vector>

namespace rotortwin::io
{

struct LiveChannelRoles
{
  std::size_t keyphasor = 0;
  std::vector<std::size_t> probes;
  std::vector<std::string> probeNames;
  std::vector<double> metresPerUnit;
  /// Channels that are neither (another unit): said once by the caller.
  std::vector<std::string> others;
};

/// keyphasor / probes empty: found as said above. Throws std::runtime_error naming the channel
/// and listing those the stream has (no keyphasor, a named probe missing or not in a
/// displacement unit, no probe at all).
LiveChannelRoles assignLiveChannels(const std::vector<StreamChannel>& channels,
                                    const std::string& keyphasor = {},
                                    const std::vector<std::string>& probes = {});

} // namespace rotortwin::io
