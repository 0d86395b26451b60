#include "sim/CriticalSpeeds.h"

#include "sim/IllinoisRoot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotortwin::sim
{

namespace
{
/// The mode at speedRpm that best matches `reference` by MAC (oscillatory modes only).
ComplexMode trackedModeAt(const ModalAnalysis& analysis,
                          double speedRpm,
                          const Eigen::VectorXcd& reference,
                          std::size_t candidates,
                          bool shapes)
{
  auto modes = analysis.modesAt(campbellAnalysisSpeed(speedRpm), candidates, shapes);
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
  if (bestIndex == modes.size())
    throw std::runtime_error("critical speeds: no mode to track at " + std::to_string(speedRpm) +
                             " rpm");
  return modes[bestIndex];
}
} // namespace

std::vector<CriticalSpeed> findCriticalSpeeds(const ModalAnalysis& analysis,
                                              const CriticalSpeedOptions& o)
{
  if (!std::isfinite(o.minRpm) || !std::isfinite(o.maxRpm) || o.minRpm < 0 ||
      !(o.maxRpm > o.minRpm))
    throw std::invalid_argument("critical speeds: need 0 <= min speed < max speed");
  if (o.gridSpeeds < 2)
    throw std::invalid_argument("critical speeds: need at least 2 grid speeds");
  if (!(o.toleranceRpm > 0))
    throw std::invalid_argument("critical speeds: tolerance must be positive");
  for (const int n : o.orders)
    if (n < 1)
      throw std::invalid_argument("critical speeds: orders must be positive integers");

  std::vector<double> grid(o.gridSpeeds);
  for (std::size_t i = 0; i < grid.size(); ++i)
    grid[i] = o.minRpm +
              (o.maxRpm - o.minRpm) * static_cast<double>(i) / static_cast<double>(grid.size() - 1);
  return findCriticalSpeeds(analysis, computeCampbell(analysis, grid, { o.modeCount, 4 }), o);
}

std::vector<CriticalSpeed> findCriticalSpeeds(const ModalAnalysis& analysis,
                                              const CampbellDiagram& d,
                                              const CriticalSpeedOptions& options)
{
  const std::vector<double>& grid = d.speedsRpm;
  if (grid.size() < 2 || !std::is_sorted(grid.begin(), grid.end()) ||
      !(grid.back() > grid.front()) || grid.front() < 0)
    throw std::invalid_argument("critical speeds: need a Campbell diagram on ascending speeds");
  CriticalSpeedOptions o = options;
  o.minRpm = grid.front();
  o.maxRpm = grid.back();
  o.gridSpeeds = grid.size();
  if (!(o.toleranceRpm > 0))
    throw std::invalid_argument("critical speeds: tolerance must be positive");
  for (const int n : o.orders)
    if (n < 1)
      throw std::invalid_argument("critical speeds: orders must be positive integers");
  const std::size_t candidates = options.modeCount + 4;
  const bool polish = o.polishWithFullModel && analysis.solver() == ModalSolver::Reduced;

  std::vector<CriticalSpeed> result;
  for (std::size_t t = 0; t < d.tracks.size(); ++t)
    for (const int n : o.orders)
    {
      const auto& track = d.tracks[t];
      auto gridG = [&](std::size_t i)
      { return 60.0 * track.points[i].dampedFrequencyHz - n * grid[i]; };
      for (std::size_t i = 0; i + 1 < grid.size(); ++i)
      {
        double a = grid[i], b = grid[i + 1], ga = gridG(i), gb = gridG(i + 1);
        if (ga == 0.0 && i > 0)
          continue; // counted as the right end of the previous interval
        if (ga * gb > 0 || (ga == 0.0 && gb == 0.0))
          continue;
        Eigen::VectorXcd reference = track.coordinates[i + 1];
        double root = gb == 0.0 ? b : a;
        if (ga != 0.0 && gb != 0.0)
        {
          // g(s) = 60 f_d(s) - n s [rpm], the mode tracked from each point to the next.
          root = illinoisRoot(a,
                              b,
                              ga,
                              gb,
                              o.toleranceRpm,
                              [&](double c)
                              {
                                const ComplexMode m =
                                  trackedModeAt(analysis, c, reference, candidates, false);
                                reference = m.coordinates;
                                return 60.0 * m.dampedFrequencyHz - n * c;
                              });
        }
        ComplexMode mode = trackedModeAt(analysis, root, reference, candidates, true);
        CriticalSpeed cs;
        cs.order = n;
        cs.track = t;
        cs.reducedSpeedRpm = root;
        cs.refinedOnFullModel = analysis.solver() == ModalSolver::Full;
        if (polish)
        {
          // Secant on the full model's g(s), the full mode by inverse iteration.
          try
          {
            const auto& asmb = analysis.assembler();
            double s0 = root, s1 = root + std::max(1.0, 10 * o.toleranceRpm);
            ComplexMode m0 = refineWithFullModel(asmb, s0, asmb.bearingStamps(s0), mode);
            ComplexMode m1 = refineWithFullModel(asmb, s1, asmb.bearingStamps(s1), m0);
            double g0 = 60.0 * m0.dampedFrequencyHz - n * s0;
            double g1 = 60.0 * m1.dampedFrequencyHz - n * s1;
            for (int k = 0; k < 30 && std::abs(s1 - s0) > 0.1 * o.toleranceRpm && g1 != g0; ++k)
            {
              const double s2 = s1 - g1 * (s1 - s0) / (g1 - g0);
              ComplexMode m2 = refineWithFullModel(asmb, s2, asmb.bearingStamps(s2), m1);
              s0 = s1;
              g0 = g1;
              s1 = s2;
              g1 = 60.0 * m2.dampedFrequencyHz - n * s2;
              m1 = std::move(m2);
            }
            if (std::isfinite(s1))
            {
              root = s1;
              mode = std::move(m1);
              cs.refinedOnFullModel = true;
            }
          }
          catch (const std::runtime_error&)
          {
            // Kept: the reduced model's root and mode (refinedOnFullModel stays false).
          }
        }
        // A rigid-body mode (0 Hz) of a free-free rotor meets the line at 0 rpm: not a critical.
        if (root < 1.0 && mode.naturalFrequencyHz < 1.0 / 60.0)
          continue;
        cs.speedRpm = root;
        cs.whirl = mode.whirl;
        cs.frequencyHz = mode.dampedFrequencyHz;
        cs.dampingRatio = mode.dampingRatio;
        cs.logDecrement = mode.logDecrement;
        if (root >= o.minRpm - o.toleranceRpm && root <= o.maxRpm + o.toleranceRpm)
          result.push_back(cs);
      }
    }
  std::sort(result.begin(),
            result.end(),
            [](const CriticalSpeed& x, const CriticalSpeed& y) { return x.speedRpm < y.speedRpm; });
  // Two tracks that converge on the same full-model mode (an ill-conditioned model where the
  // reduced tracks are not distinct) give the same crossing twice: keep one.
  std::vector<CriticalSpeed> distinct;
  for (const auto& c : result)
  {
    const bool repeated =
      std::any_of(distinct.begin(),
                  distinct.end(),
                  [&](const CriticalSpeed& d)
                  {
                    return d.order == c.order && d.whirl == c.whirl &&
                           std::abs(d.speedRpm - c.speedRpm) <= 2 * o.toleranceRpm;
                  });
    if (!repeated)
      distinct.push_back(c);
  }
  return distinct;
}

} // namespace rotortwin::sim
