#include "sim/balancing/CampaignScores.h"

#include "sim/balancing/UnbalanceEstimator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace rotortwin::sim::balancing
{

namespace
{
using Complex = std::complex<double>;

std::vector<BalancingRun> trialRuns(const std::vector<LabelledCondition>& conditions,
                                    const std::string& leaveOut)
{
  std::vector<BalancingRun> runs;
  for (const auto& c : conditions)
    if (c.isTrial && c.name != leaveOut)
      runs.push_back(c.run);
  return runs;
}
} // namespace

MethodSummary summarise(const std::string& method,
                        const std::vector<Eigen::VectorXcd>& truth,
                        const std::vector<Eigen::VectorXcd>& estimate,
                        double phaseThresholdGmm)
{
  MethodSummary s;
  s.method = method;
  std::vector<std::pair<Complex, Complex>> points; // (truth, estimate) in g mm
  for (std::size_t k = 0; k < truth.size(); ++k)
    for (Eigen::Index d = 0; d < truth[k].size(); ++d)
      if (std::abs(truth[k](d)) > 0.0)
        points.emplace_back(truth[k](d) * 1e6, estimate[k](d) * 1e6);
  s.points = points.size();
  if (points.empty())
    return s;
  Complex mean = 0.0;
  for (auto& [u, e] : points)
    mean += u;
  mean /= static_cast<double>(points.size());
  double se = 0.0, ae = 0.0, sm = 0.0, st = 0.0, ph = 0.0;
  for (auto& [u, e] : points)
  {
    se += std::norm(e - u);
    ae += std::abs(e - u);
    sm += std::pow(std::abs(e) - std::abs(u), 2);
    st += std::norm(u - mean);
    if (std::abs(u) >= phaseThresholdGmm - 1e-9)
    {
      ph += std::abs(angleDegOf(e / u));
      ++s.phasePoints;
    }
  }
  const double n = static_cast<double>(points.size());
  s.rmseGmm = std::sqrt(se / n);
  s.maeGmm = ae / n;
  s.magnitudeRmseGmm = std::sqrt(sm / n);
  s.r2 = st > 0.0 ? 1.0 - se / st : 0.0;
  s.phaseErrorDeg = s.phasePoints ? ph / static_cast<double>(s.phasePoints) : 0.0;
  return s;
}

CampaignScores scoreCampaign(const std::vector<LabelledCondition>& conditions,
                             const Eigen::MatrixXcd& h,
                             const std::vector<BalancingChannel>& channels,
                             const std::vector<std::string>& planes,
                             const CampaignScoreOptions& options)
{
  CampaignScores out;
  out.channels = channels;
  out.planes = planes;
  const auto all = trialRuns(conditions, "");
  out.trialConditions = all.size();
  if (all.size() < planes.size() + 2)
    throw std::invalid_argument("the campaign has too few trial conditions to calibrate with");
  out.frame = fitFrame(h, all, channels, planes);
  out.icmConditionNumber =
    fitInfluenceMatrix(all, channels, planes, out.frame.frame).conditionNumber();
  std::vector<Eigen::VectorXcd> truth;
  std::vector<std::vector<Eigen::VectorXcd>> est(out.methods.size());
  for (const auto& c : conditions)
  {
    if (c.run.addedKgM.size() != static_cast<Eigen::Index>(planes.size()) ||
        c.run.addedKgM.cwiseAbs().maxCoeff() == 0.0)
      continue; // the reference condition has nothing to find
    const auto runs = trialRuns(conditions, c.name);
    const FrameFit frame = fitFrame(h, runs, channels, planes);
    const InfluenceMatrix icm = fitInfluenceMatrix(runs, channels, planes, frame.frame);
    const InfluenceMatrix twin = twinInfluenceMatrix(h, channels, planes, frame.frame);
    HybridOptions ho;
    ho.priorRelativeStd = options.hybridPriorRelativeStd;
    const InfluenceMatrix hybrid = hybridInfluenceMatrix(twin, runs, ho);
    ConditionScore cs;
    cs.name = c.name;
    cs.config = c.config;
    cs.truthKgM = c.run.addedKgM;
    BalancingRun target = c.run;
    target.addedKgM.resize(0);
    for (const InfluenceMatrix* m : { &icm, &twin, &hybrid })
    {
      const UnbalanceEstimate e = estimateUnbalance(*m, target);
      Eigen::VectorXcd w(static_cast<Eigen::Index>(planes.size()));
      Eigen::VectorXd sd(static_cast<Eigen::Index>(planes.size()));
      for (std::size_t d = 0; d < planes.size(); ++d)
      {
        w(static_cast<Eigen::Index>(d)) = e.planes[d].unbalanceKgM;
        sd(static_cast<Eigen::Index>(d)) = e.planes[d].stdMagnitudeKgM;
      }
      cs.estimatesKgM.push_back(w);
      cs.stdMagnitudeKgM.push_back(sd);
    }
    truth.push_back(cs.truthKgM);
    for (std::size_t k = 0; k < out.methods.size(); ++k)
      est[k].push_back(cs.estimatesKgM[k]);
    out.conditions.push_back(std::move(cs));
  }
  for (std::size_t k = 0; k < out.methods.size(); ++k)
    out.summaries.push_back(summarise(out.methods[k], truth, est[k], options.phaseThresholdGmm));
  return out;
}

std::vector<MethodSummary> summaryRepeatability(const std::vector<LabelledCondition>& conditions,
                                                const Eigen::MatrixXcd& h,
                                                const std::vector<BalancingChannel>& channels,
                                                const std::vector<std::string>& planes,
                                                const CampaignScoreOptions& options,
                                                int resamples,
                                                unsigned seed)
{
  std::mt19937 rng(seed);
  std::vector<std::vector<MethodSummary>> draws;
  for (int b = 0; b < resamples; ++b)
  {
    std::vector<LabelledCondition> resampled = conditions;
    for (auto& c : resampled)
      for (auto& reps : c.run.repeatsM)
      {
        if (reps.size() < 2)
          continue;
        std::uniform_int_distribution<std::size_t> pick(0, reps.size() - 1);
        std::vector<std::complex<double>> drawn;
        for (std::size_t k = 0; k < reps.size(); ++k)
          drawn.push_back(reps[pick(rng)]);
        reps = std::move(drawn);
      }
    draws.push_back(scoreCampaign(resampled, h, channels, planes, options).summaries);
  }
  std::vector<MethodSummary> sd;
  if (draws.empty())
    return sd;
  for (std::size_t k = 0; k < draws.front().size(); ++k)
  {
    MethodSummary s;
    s.method = draws.front()[k].method;
    const auto stdOf = [&](auto field)
    {
      double sum = 0.0, sq = 0.0;
      for (const auto& d : draws)
      {
        sum += field(d[k]);
        sq += field(d[k]) * field(d[k]);
      }
      const double n = static_cast<double>(draws.size());
      return std::sqrt(std::max(0.0, (sq - sum * sum / n) / std::max(1.0, n - 1.0)));
    };
    s.rmseGmm = stdOf([](const MethodSummary& m) { return m.rmseGmm; });
    s.maeGmm = stdOf([](const MethodSummary& m) { return m.maeGmm; });
    s.magnitudeRmseGmm = stdOf([](const MethodSummary& m) { return m.magnitudeRmseGmm; });
    s.phaseErrorDeg = stdOf([](const MethodSummary& m) { return m.phaseErrorDeg; });
    s.r2 = stdOf([](const MethodSummary& m) { return m.r2; });
    s.points = draws.front()[k].points;
    s.phasePoints = draws.front()[k].phasePoints;
    sd.push_back(s);
  }
  return sd;
}

} // namespace rotortwin::sim::balancing
