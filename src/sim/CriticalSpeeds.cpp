#include "sim/CriticalSpeeds.h"

#include "sim/ModeTracking.h"
#include "sim/SparseFullModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotortwin::sim
{

AnalysisModes::AnalysisModes(const ModalAnalysis& analysis, bool polishOnFullModel)
  : m_analysis(analysis)
{
  if (polishOnFullModel && analysis.solver() == ModalSolver::Reduced)
    m_full = std::make_unique<SparseFullModel>(analysis.assembler());
}

AnalysisModes::~AnalysisModes() = default;

std::vector<ComplexMode> AnalysisModes::modesAt(double speedRpm, std::size_t count) const
{
  auto modes = m_analysis.modesAt(speedRpm, count, false);
  std::erase_if(modes, [](const ComplexMode& m) { return m.overdamped; });
  return modes;
}

FinishedRoot AnalysisModes::finish(double rootRpm,
                                   int order,
                                   const ComplexMode& found,
                                   double toleranceRpm,
                                   std::size_t candidates) const
{
  // The mode at the root with its shape (refineWithFullModel starts from it), matched by MAC.
  const auto modes = m_analysis.modesAt(campbellAnalysisSpeed(rootRpm), candidates, true);
  const std::size_t bestIndex = bestMacMatch(modes, found.coordinates);
  if (bestIndex == modes.size())
    throw std::runtime_error("critical speeds: no mode to track at " + std::to_string(rootRpm) +
                             " rpm");
  FinishedRoot out{ rootRpm, modes[bestIndex], m_analysis.solver() == ModalSolver::Full };
  if (!m_full)
    return out;
  // Secant on the full model's g(s) = 60 f_d(s) - n s, the full mode by inverse iteration.
  try
  {
    const auto& asmb = m_analysis.assembler();
    const int n = order;
    double s0 = rootRpm, s1 = rootRpm + std::max(1.0, 10 * toleranceRpm);
    ComplexMode m0 = refineWithFullModel(*m_full, s0, asmb.bearingStamps(s0), out.mode);
    ComplexMode m1 = refineWithFullModel(*m_full, s1, asmb.bearingStamps(s1), m0);
    double g0 = 60.0 * m0.dampedFrequencyHz - n * s0;
    double g1 = 60.0 * m1.dampedFrequencyHz - n * s1;
    for (int k = 0; k < 30 && std::abs(s1 - s0) > 0.1 * toleranceRpm && g1 != g0; ++k)
    {
      const double s2 = s1 - g1 * (s1 - s0) / (g1 - g0);
      ComplexMode m2 = refineWithFullModel(*m_full, s2, asmb.bearingStamps(s2), m1);
      s0 = s1;
      g0 = g1;
      s1 = s2;
      g1 = 60.0 * m2.dampedFrequencyHz - n * s2;
      m1 = std::move(m2);
    }
    if (std::isfinite(s1))
    {
      out.speedRpm = s1;
      out.mode = std::move(m1);
      out.refinedOnFullModel = true;
    }
  }
  catch (const std::runtime_error&)
  {
    // Kept: the reduced model's root and mode (refinedOnFullModel stays false).
  }
  return out;
}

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
  CriticalSearch search; // checks the tolerance and the orders
  search.orders = o.orders;
  search.toleranceRpm = o.toleranceRpm;
  search.candidates = options.modeCount + 4;
  return bracketCriticalSpeeds(AnalysisModes(analysis, o.polishWithFullModel), d, search);
}

} // namespace rotortwin::sim
