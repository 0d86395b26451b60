#include "twin/ProbeStations.h"

#include "core/Conventions.h"

#include <cmath>

namespace rotortwin::twin
{

std::vector<ProbeStation> probeStations(const model::Rotor& rotor)
{
  std::vector<ProbeStation> out;
  std::vector<bool> used(rotor.probes.size(), false);
  for (std::size_t i = 0; i < rotor.probes.size(); ++i)
  {
    if (used[i])
      continue;
    for (std::size_t j = i + 1; j < rotor.probes.size(); ++j)
    {
      const auto& a = rotor.probes[i];
      const auto& b = rotor.probes[j];
      const double s = std::sin(radFromDeg(b.angleDeg - a.angleDeg));
      if (used[j] || std::abs(a.positionM - b.positionM) > kStationToleranceM || std::abs(s) < 0.05)
        continue;
      ProbeStation st;
      st.firstIndex = i;
      st.secondIndex = j;
      st.first = a.name;
      st.second = b.name;
      st.angles = { a.angleDeg, b.angleDeg };
      st.positionM = a.positionM;
      out.push_back(st);
      used[i] = used[j] = true;
      break;
    }
  }
  return out;
}

} // namespace rotortwin::twin
