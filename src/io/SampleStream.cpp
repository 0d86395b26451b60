#include "io/SampleStream.h"

#include <cmath>

namespace rotortwin::io
{

std::optional<std::size_t> SampleBlock::channelIndex(const std::string& name) const
{
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (channels[c].name == name)
      return c;
  return std::nullopt;
}

std::string SampleBlock::problem() const
{
  if (channels.empty())
    return "the block has no channels";
  if (samples.size() != channels.size())
    return "the block names " + std::to_string(channels.size()) + " channels but carries " +
           std::to_string(samples.size());
  if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
    return "the block states no valid sample rate";
  if (!std::isfinite(firstSampleTimeS))
    return "the block's first-sample time is not a number";
  for (std::size_t c = 0; c < samples.size(); ++c)
  {
    if (samples[c].size() != samples.front().size())
      return "channel '" + channels[c].name + "' has " + std::to_string(samples[c].size()) +
             " samples, channel '" + channels.front().name + "' " +
             std::to_string(samples.front().size());
    for (std::size_t k = 0; k < samples[c].size(); ++k)
      if (!std::isfinite(samples[c][k]))
        return "channel '" + channels[c].name + "' sample " + std::to_string(k + 1) +
               " is not a number";
  }
  if (samples.front().empty())
    return "the block has no samples";
  return {};
}

} // namespace rotortwin::io
