#include "sim/ModeTracking.h"

#include "sim/IllinoisRoot.h"
#include "sim/MacTracking.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rotortwin::sim
{

namespace
{
bool stopRequested(const std::atomic<bool>* cancel)
{
  return cancel && cancel->load(std::memory_order_relaxed);
}

CampbellPoint pointOf(const ComplexMode& m, double mac)
{
  return {
    m.naturalFrequencyHz, m.dampedFrequencyHz, m.dampingRatio, m.logDecrement, m.whirl, mac
  };
}
} // namespace

std::size_t bestMacMatch(const std::vector<ComplexMode>& modes, const Eigen::VectorXcd& reference)
{
  double best = -1.0;
  std::size_t bestIndex = modes.size();
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    if (modes[i].overdamped)
      continue;
    const double mac = modalAssuranceCriterion(reference, modes[i].coordinates);
    if (mac > best)
    {
      best = mac;
      bestIndex = i;
    }
  }
  return bestIndex;
}

ComplexMode ModeSource::follow(double speedRpm,
                               const ComplexMode& from,
                               std::size_t candidates) const
{
  const auto modes = modesAt(speedRpm, candidates);
  const std::size_t bestIndex = bestMacMatch(modes, from.coordinates);
  if (bestIndex == modes.size())
    throw std::runtime_error("critical speeds: no mode to track at " + std::to_string(speedRpm) +
                             " rpm");
  return modes[bestIndex];
}

FinishedRoot ModeSource::finish(double rootRpm,
                                int /*order*/,
                                const ComplexMode& mode,
                                double /*toleranceRpm*/,
                                std::size_t /*candidates*/) const
{
  return { rootRpm, mode, false };
}

CampbellDiagram trackCampbell(const ModeSource& source,
                              const std::vector<double>& speedsRpm,
                              const CampbellOptions& options,
                              const char* who,
                              const std::atomic<bool>* cancel,
                              bool* cancelled)
{
  const std::string name = who;
  if (speedsRpm.empty())
    throw std::invalid_argument(name + ": no speeds");
  if (options.modeCount == 0)
    throw std::invalid_argument(name + ": mode count must be positive");
  for (const double s : speedsRpm)
    if (!std::isfinite(s))
      throw std::invalid_argument(name + ": a speed is not finite");

  CampbellDiagram d;
  d.speedsRpm = speedsRpm;
  std::vector<Eigen::VectorXcd> tracked;
  for (std::size_t s = 0; s < speedsRpm.size(); ++s)
  {
    if (stopRequested(cancel))
    {
      if (cancelled)
        *cancelled = true;
      return d;
    }
    const double speed = campbellAnalysisSpeed(speedsRpm[s]);
    if (s == 0)
    {
      for (const auto& m : source.modesAt(speed, options.modeCount))
      {
        CampbellTrack t;
        t.points.push_back(pointOf(m, 1.0));
        t.coordinates.push_back(m.coordinates);
        t.whirl = m.whirl;
        d.tracks.push_back(std::move(t));
        tracked.push_back(m.coordinates);
      }
      continue;
    }
    const auto modes = source.modesAt(speed, options.modeCount + options.extraCandidates);
    std::vector<Eigen::VectorXcd> current;
    current.reserve(modes.size());
    for (const auto& m : modes)
      current.push_back(m.coordinates);
    const auto matches = matchByMac(tracked, current);
    for (std::size_t t = 0; t < d.tracks.size(); ++t)
    {
      if (matches[t].current < 0)
        throw std::runtime_error(name + ": fewer modes than tracks at " +
                                 std::to_string(speedsRpm[s]) + " rpm");
      const auto& m = modes[static_cast<std::size_t>(matches[t].current)];
      auto& track = d.tracks[t];
      track.points.push_back(pointOf(m, matches[t].mac));
      track.coordinates.push_back(m.coordinates);
      track.whirl = m.whirl;
      tracked[t] = m.coordinates;
    }
  }
  return d;
}

namespace
{
/// The track's mode at grid point i as a ComplexMode (eigenvalue from the point's frequencies).
ComplexMode gridMode(const CampbellTrack& track, std::size_t i)
{
  const CampbellPoint& pt = track.points[i];
  ComplexMode m;
  const double wn = 2.0 * std::numbers::pi * pt.naturalFrequencyHz;
  m.eigenvalue = { -pt.dampingRatio * wn, 2.0 * std::numbers::pi * pt.dampedFrequencyHz };
  m.naturalFrequencyHz = pt.naturalFrequencyHz;
  m.dampedFrequencyHz = pt.dampedFrequencyHz;
  m.dampingRatio = pt.dampingRatio;
  m.logDecrement = pt.logDecrement;
  m.whirl = pt.whirl;
  m.coordinates = track.coordinates[i];
  return m;
}
} // namespace

std::vector<CriticalSpeed> bracketCriticalSpeeds(const ModeSource& source,
                                                 const CampbellDiagram& d,
                                                 const CriticalSearch& search,
                                                 bool* cancelled)
{
  if (!(search.toleranceRpm > 0))
    throw std::invalid_argument("critical speeds: tolerance must be positive");
  for (const int n : search.orders)
    if (n < 1)
      throw std::invalid_argument("critical speeds: orders must be positive integers");
  const std::vector<double>& grid = d.speedsRpm;
  std::vector<CriticalSpeed> result;
  if (grid.size() < 2)
    return result;
  const auto [lo, hi] = std::minmax_element(grid.begin(), grid.end());
  const double tol = search.toleranceRpm;

  for (std::size_t t = 0; t < d.tracks.size(); ++t)
    for (const int n : search.orders)
    {
      const auto& track = d.tracks[t];
      auto gridG = [&](std::size_t i)
      { return 60.0 * track.points[i].dampedFrequencyHz - n * grid[i]; };
      for (std::size_t i = 0; i + 1 < grid.size(); ++i)
      {
        if (stopRequested(search.cancel))
        {
          if (cancelled)
            *cancelled = true;
          return {};
        }
        const double a = grid[i], b = grid[i + 1], ga = gridG(i), gb = gridG(i + 1);
        if (ga == 0.0 && i > 0)
          continue; // counted as the right end of the previous interval
        if (ga * gb > 0 || (ga == 0.0 && gb == 0.0))
          continue;
        // The mode at the bracket end the root search starts from (the root itself when g is 0
        // at an end).
        ComplexMode mode = gridMode(track, ga == 0.0 ? i : i + 1);
        double root = ga == 0.0 ? a : b;
        if (ga != 0.0 && gb != 0.0)
          root = illinoisRoot(a,
                              b,
                              ga,
                              gb,
                              tol,
                              [&](double c)
                              {
                                mode =
                                  source.follow(campbellAnalysisSpeed(c), mode, search.candidates);
                                return 60.0 * mode.dampedFrequencyHz - n * c;
                              });
        const FinishedRoot done = source.finish(root, n, mode, tol, search.candidates);
        // A rigid-body mode (0 Hz) of a free-free rotor meets the line at 0 rpm: not a critical.
        if (done.speedRpm < 1.0 && done.mode.naturalFrequencyHz < 1.0 / 60.0)
          continue;
        if (done.speedRpm < *lo - tol || done.speedRpm > *hi + tol)
          continue;
        CriticalSpeed cs;
        cs.order = n;
        cs.track = t;
        cs.speedRpm = done.speedRpm;
        cs.reducedSpeedRpm = root;
        cs.refinedOnFullModel = done.refinedOnFullModel;
        cs.whirl = done.mode.whirl;
        cs.frequencyHz = done.mode.dampedFrequencyHz;
        cs.dampingRatio = done.mode.dampingRatio;
        cs.logDecrement = done.mode.logDecrement;
        result.push_back(cs);
      }
    }
  std::sort(result.begin(),
            result.end(),
            [](const CriticalSpeed& x, const CriticalSpeed& y) { return x.speedRpm < y.speedRpm; });
  // Two tracks that converge on the same mode (an ill-conditioned model where the reduced tracks
  // are not distinct) give the same crossing twice: keep one.
  std::vector<CriticalSpeed> distinct;
  for (const auto& c : result)
  {
    const bool repeated = std::any_of(distinct.begin(),
                                      distinct.end(),
                                      [&](const CriticalSpeed& x)
                                      {
                                        return x.order == c.order && x.whirl == c.whirl &&
                                               std::abs(x.speedRpm - c.speedRpm) <= 2 * tol;
                                      });
    if (!repeated)
      distinct.push_back(c);
  }
  return distinct;
}

} // namespace rotortwin::sim
