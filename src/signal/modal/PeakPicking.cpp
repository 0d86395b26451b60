#include "signal/modal/PeakPicking.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotortwin::signal
{

std::vector<double> fromDecibel(const std::vector<double>& dB)
{
  std::vector<double> out(dB.size());
  for (std::size_t i = 0; i < dB.size(); ++i)
    out[i] = std::pow(10.0, dB[i] / 20.0);
  return out;
}

std::vector<ProminentPeak> pickPeaks(const std::vector<double>& frequencyHz,
                                     const std::vector<double>& magnitude,
                                     const PeakPickingOptions& options)
{
  if (frequencyHz.size() != magnitude.size())
    throw std::invalid_argument("peak picking: " + std::to_string(frequencyHz.size()) +
                                " frequencies but " + std::to_string(magnitude.size()) +
                                " magnitudes");
  for (std::size_t i = 0; i < magnitude.size(); ++i)
    if (!std::isfinite(magnitude[i]) || !std::isfinite(frequencyHz[i]) || magnitude[i] < 0.0)
      throw std::invalid_argument("peak picking: line " + std::to_string(i) +
                                  " has a non-finite or negative value");
  // Band [lo, hi) of line indices.
  std::size_t lo = 0, hi = magnitude.size();
  while (lo < hi && frequencyHz[lo] < options.minFrequencyHz)
    ++lo;
  while (hi > lo && frequencyHz[hi - 1] > options.maxFrequencyHz)
    --hi;
  if (hi - lo < 3)
    return {};
  std::vector<double> db(hi - lo);
  for (std::size_t i = lo; i < hi; ++i)
    db[i - lo] = 20.0 * std::log10(std::max(magnitude[i], 1e-300));

  std::vector<ProminentPeak> peaks;
  const std::size_t m = db.size();
  for (std::size_t i = 1; i + 1 < m; ++i)
  {
    if (!(db[i] > db[i - 1] && db[i] >= db[i + 1]))
      continue;
    // Walk to each side until a higher line, tracking the lowest point on the way.
    double leftMin = db[i];
    std::size_t j = i;
    while (j > 0 && db[j - 1] <= db[i])
      leftMin = std::min(leftMin, db[--j]);
    double rightMin = db[i];
    j = i;
    while (j + 1 < m && db[j + 1] <= db[i])
      rightMin = std::min(rightMin, db[++j]);
    const double prominence = db[i] - std::max(leftMin, rightMin);
    if (prominence < options.minProminenceDb)
      continue;
    ProminentPeak p;
    p.index = i + lo;
    p.prominenceDb = prominence;
    // Parabola through (-1, a), (0, b), (1, c) in dB: vertex at d = (a - c) / (2 (a - 2b + c)).
    const double a = db[i - 1], b = db[i], c = db[i + 1];
    const double den = a - 2.0 * b + c;
    double d = den < 0.0 ? 0.5 * (a - c) / den : 0.0;
    d = std::clamp(d, -0.5, 0.5);
    const std::size_t k = i + lo;
    const double df =
      d >= 0.0 ? frequencyHz[k + 1] - frequencyHz[k] : frequencyHz[k] - frequencyHz[k - 1];
    p.frequencyHz = frequencyHz[k] + d * df;
    p.magnitude = std::pow(10.0, (b - 0.25 * (a - c) * d) / 20.0);
    peaks.push_back(p);
  }
  std::sort(peaks.begin(),
            peaks.end(),
            [](const ProminentPeak& x, const ProminentPeak& y)
            { return x.prominenceDb > y.prominenceDb; });
  std::vector<ProminentPeak> kept;
  for (const auto& p : peaks)
  {
    if (kept.size() >= options.maxPeaks)
      break;
    bool close = false;
    for (const auto& q : kept)
      if (options.minSeparationHz > 0.0 &&
          std::abs(q.frequencyHz - p.frequencyHz) < options.minSeparationHz)
        close = true;
    if (!close)
      kept.push_back(p);
  }
  std::sort(kept.begin(),
            kept.end(),
            [](const ProminentPeak& x, const ProminentPeak& y)
            { return x.frequencyHz < y.frequencyHz; });
  return kept;
}

} // namespace rotortwin::signal
