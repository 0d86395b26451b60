#include "io/LiveChannels.h"

#include "io/VectorTable.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace rotortwin::io
{

namespace
{
std::string lower(std::string s)
{
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string listOf(const std::vector<StreamChannel>& channels)
{
  std::string s;
  for (const auto& c : channels)
    s += (s.empty() ? "" : ", ") + c.name + (c.unit.empty() ? "" : " [" + c.unit + "]");
  return s.empty() ? "none" : s;
}

bool looksLikeKeyphasor(const std::string& name)
{
  const std::string n = lower(name);
  for (const char* k : { "kp", "keyphasor", "kph", "tach", "tacho", "once-per-rev", "1/rev" })
    if (n == k)
      return true;
  return false;
}
} // namespace

LiveChannelRoles assignLiveChannels(const std::vector<StreamChannel>& channels,
                                    const std::string& keyphasor,
                                    const std::vector<std::string>& probes)
{
  LiveChannelRoles roles;
  std::vector<std::size_t> kpCandidates;
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (keyphasor.empty() ? looksLikeKeyphasor(channels[c].name) : channels[c].name == keyphasor)
      kpCandidates.push_back(c);
  if (kpCandidates.empty())
    throw std::runtime_error(
      keyphasor.empty()
        ? "the stream has no keyphasor channel (none named KP, keyphasor or tach; channels: " +
            listOf(channels) + "); name it with the keyphasor setting"
        : "the stream has no channel '" + keyphasor +
            "' for the keyphasor (channels: " + listOf(channels) + ")");
  if (kpCandidates.size() > 1)
    throw std::runtime_error("the stream has more than one channel that looks like a keyphasor (" +
                             channels[kpCandidates[0]].name + ", " +
                             channels[kpCandidates[1]].name + "); name one");
  roles.keyphasor = kpCandidates.front();
  auto add = [&](std::size_t c)
  {
    const auto unit = parseAmplitudeUnit(channels[c].unit);
    if (!unit)
      throw std::runtime_error("probe channel '" + channels[c].name + "' is in '" +
                               channels[c].unit + "', not a displacement unit (m, mm, um or mil)");
    roles.probes.push_back(c);
    roles.probeNames.push_back(channels[c].name);
    roles.metresPerUnit.push_back(metresPer(*unit));
  };
  if (!probes.empty())
  {
    for (const auto& name : probes)
    {
      const auto it = std::find_if(
        channels.begin(), channels.end(), [&](const StreamChannel& c) { return c.name == name; });
      if (it == channels.end())
        throw std::runtime_error("the stream has no probe channel '" + name +
                                 "' (channels: " + listOf(channels) + ")");
      add(static_cast<std::size_t>(it - channels.begin()));
    }
  }
  else
  {
    for (std::size_t c = 0; c < channels.size(); ++c)
      if (c != roles.keyphasor && parseAmplitudeUnit(channels[c].unit))
        add(c);
    if (roles.probes.empty())
      throw std::runtime_error("the stream has no displacement channel (unit m, mm, um or mil; "
                               "channels: " +
                               listOf(channels) + ")");
  }
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (c != roles.keyphasor &&
        std::find(roles.probes.begin(), roles.probes.end(), c) == roles.probes.end())
      roles.others.push_back(channels[c].name);
  return roles;
}

} // namespace rotortwin::io
