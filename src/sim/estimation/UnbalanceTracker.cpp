#include "sim/estimation/UnbalanceTracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim::estimation
{

namespace
{
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireSetting(bool ok, const std::string& what)
{
  if (!ok)
    throw std::invalid_argument("tracking twin: " + what);
}

double angleDeg(std::complex<double> z)
{
  double a = std::arg(z) * kDegPerRad;
  if (a < 0)
    a += 360.0;
  return a;
}

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0)
{
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

bool finite(std::complex<double> z)
{
  return std::isfinite(z.real()) && std::isfinite(z.imag());
}
} // namespace

UnbalanceTracker::UnbalanceTracker(const model::Rotor& rotor, UnbalanceTrackerSettings settings)
  : m_settings(settings)
  , m_cusum(settings.cusum)
{
  const auto& s = m_settings;
  requireSetting(std::isfinite(s.maxSpeedRpm) && s.maxSpeedRpm > 0,
                 "the maximum speed must be positive");
  requireSetting(std::isfinite(s.initialStdKgM) && s.initialStdKgM > 0,
                 "the initial unbalance uncertainty must be positive");
  requireSetting(std::isfinite(s.randomWalkStdKgMPerSqrtS) && s.randomWalkStdKgMPerSqrtS >= 0,
                 "the unbalance drift must be finite and >= 0");
  requireSetting(std::isfinite(s.probeNoiseStdM) && s.probeNoiseStdM > 0,
                 "the probe noise must be positive");
  requireSetting(std::isfinite(s.learningS) && s.learningS > 0,
                 "the learning time must be positive");
  requireSetting(s.residualFalseAlarmProbability > 0 && s.residualFalseAlarmProbability < 1,
                 "the residual false-alarm probability must lie between 0 and 1");
  requireSetting(std::isfinite(s.residualFloorM) && s.residualFloorM >= 0,
                 "the residual floor must be finite and >= 0");
  requireSetting(std::isfinite(s.resetStdKgM) && s.resetStdKgM >= 0,
                 "the reset uncertainty must be finite and >= 0");
  requireSetting(s.holdOffRevolutions >= 0, "the hold-off must be >= 0 revolutions");
  requireSetting(std::isfinite(s.settleS) && s.settleS >= 0,
                 "the settling time must be finite and >= 0");
  requireSetting(std::isfinite(s.settleFraction) && s.settleFraction >= 0,
                 "the settling fraction must be finite and >= 0");
  requireSetting(s.locationShare > 0 && s.locationShare <= 1,
                 "the location share must lie in (0, 1]");
  requireSetting(std::isfinite(s.minimumSpeedRpm) && s.minimumSpeedRpm >= 0,
                 "the minimum speed must be finite and >= 0");
  requireSetting(s.persistRevolutions >= 1, "the 2x persistence must be at least 1 revolution");
  if (rotor.disks.empty())
    throw std::invalid_argument("tracking twin: the model has no disk (the unbalance is estimated "
                                "per disk plane)");
  if (rotor.probes.empty())
    throw std::invalid_argument("tracking twin: the model has no probe");

  // The twin needs an unbalance to build its basis; the filter does not use it (a zero one on
  // the first disk changes nothing).
  model::Rotor twinRotor = rotor;
  if (twinRotor.unbalances.empty())
    twinRotor.unbalances.push_back({ "none", rotor.disks.front().positionM, 0.0, 0.0 });
  LiveResponseSettings ls;
  ls.maxSpeedRpm = s.maxSpeedRpm;
  m_twin = std::make_unique<LiveResponseModel>(twinRotor, ls);
  m_table = std::make_unique<PlaneInfluenceTable>(*m_twin, s.influence);

  for (const auto& d : rotor.disks)
  {
    m_planeNames.push_back(d.name);
    m_planePositions.push_back(d.positionM);
    m_stationPositions.push_back(d.positionM);
  }
  for (const auto& b : rotor.bearings)
    m_stationPositions.push_back(b.positionM);
  m_stationNames = m_twin->stationNames();

  Eigen::VectorXcd u0 = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(rotor.disks.size()));
  if (s.priorFromModel)
    for (const auto& ub : rotor.unbalances)
    {
      bool placed = false;
      for (std::size_t d = 0; d < rotor.disks.size(); ++d)
        if (std::abs(rotor.disks[d].positionM - ub.positionM) <= 1e-6)
        {
          u0(static_cast<Eigen::Index>(d)) += std::polar(ub.magnitudeKgM, ub.phaseDeg / kDegPerRad);
          placed = true;
          break;
        }
      if (!placed)
        m_notes.push_back("unbalance '" + ub.name +
                          "' is not at a disk and is left out of the "
                          "starting estimate");
    }
  m_filter = std::make_unique<UnbalanceKalmanFilter>(u0, s.initialStdKgM);
  const auto p = static_cast<Eigen::Index>(m_twin->probeNames().size());
  m_R = Eigen::VectorXd::Constant(p, s.probeNoiseStdM * s.probeNoiseStdM);
  m_threshold1 = Eigen::VectorXd::Constant(p, kNaN);
  m_threshold2 = Eigen::VectorXd::Constant(p, kNaN);
  m_uRef = u0;
  m_mean2x = Eigen::VectorXcd::Zero(p);
  m_run2x.assign(static_cast<std::size_t>(p), 0);
  m_quiet2x.assign(static_cast<std::size_t>(p), 0);
  m_active2x.assign(static_cast<std::size_t>(p), false);
  m_run2xStart.assign(static_cast<std::size_t>(p), 0.0);
  m_uAtOnset = u0;
  m_varAtOnset = Eigen::VectorXd::Constant(u0.size(), s.initialStdKgM * s.initialStdKgM);
  m_glrA = Eigen::VectorXcd::Zero(u0.size());
  m_glrB = Eigen::MatrixXcd::Zero(u0.size(), u0.size());
}

UnbalanceTracker::~UnbalanceTracker() = default;

const std::vector<std::string>& UnbalanceTracker::probeNames() const
{
  return m_twin->probeNames();
}
std::vector<std::string> UnbalanceTracker::planeNames() const
{
  return m_planeNames;
}
std::vector<std::string> UnbalanceTracker::stationNames() const
{
  return m_stationNames;
}

TrackingStep UnbalanceTracker::add(double timeS,
                                   double speedRpm,
                                   const Eigen::VectorXcd& oneX,
                                   const Eigen::VectorXcd& twoX)
{
  const auto p = static_cast<Eigen::Index>(probeNames().size());
  if (!std::isfinite(timeS) || !std::isfinite(speedRpm))
    throw std::invalid_argument("tracking twin: a revolution's time and speed must be finite");
  if (oneX.size() != p || (twoX.size() != 0 && twoX.size() != p))
    throw std::invalid_argument("tracking twin: one 1x (and 2x) phasor per model probe needed (" +
                                std::to_string(p) + " probes)");
  if (m_started && timeS < m_lastTime)
    throw std::invalid_argument("tracking twin: revolution times must not go back");
  if (!m_started)
  {
    m_started = true;
    m_t0 = timeS;
    m_lastTime = timeS;
  }
  TrackingStep step;
  step.index = m_index++;
  step.timeS = timeS;
  step.speedRpm = speedRpm;
  const double q = m_settings.randomWalkStdKgMPerSqrtS * m_settings.randomWalkStdKgMPerSqrtS;
  m_filter->predict(q, timeS - m_lastTime);
  m_lastTime = timeS;
  if (timeS < m_settleUntilS)
  {
    // Settling after a change: keep the located planes open (see the header).
    const Eigen::VectorXd now = m_filter->covarianceKgM2().diagonal().real();
    m_filter->inflate((m_settleVariance - now).cwiseMax(0.0));
  }

  const bool inRange = speedRpm >= m_settings.minimumSpeedRpm && speedRpm <= m_table->maxSpeedRpm();
  if (!inRange)
  {
    step.note = speedRpm < m_settings.minimumSpeedRpm
                  ? format("below the tracking speed of %.0f rpm", m_settings.minimumSpeedRpm)
                  : format("above the twin's maximum speed of %.0f rpm", m_table->maxSpeedRpm());
    step.learning = !m_learned;
    step.twin1x = Eigen::VectorXcd::Constant(p, std::complex<double>(kNaN, kNaN));
    step.tracked1x = step.twin1x;
    step.innovation = step.twin1x;
    step.cusum = m_cusum.statistic();
    describe(step);
    return step;
  }
  m_table->probesAt(speedRpm, m_H);
  m_uBeforeUpdate = m_filter->estimateKgM();
  const Eigen::VectorXd varBefore = m_filter->covarianceKgM2().diagonal().real();
  const UnbalanceFilterUpdate update = m_filter->update(m_H, oneX, m_R);
  if (m_cusum.statistic() == 0.0 && m_holdOff == 0 && timeS >= m_settleUntilS && !m_settling)
  {
    // Where an excursion would start: the estimate before this revolution.
    m_uAtOnset = m_uBeforeUpdate;
    m_varAtOnset = varBefore;
  }
  step.updated = update.measured > 0;
  if (!step.updated)
    step.note = "no probe measured";
  step.innovation = update.innovation;
  step.nis = update.nis;
  step.measured = update.measured;
  step.tracked1x = m_H * m_filter->estimateKgM();

  // Learning window: keep the second half, finish at its end.
  const double age = timeS - m_t0;
  if (!m_learned)
  {
    if (age >= m_settings.learningS)
      finishLearning();
    else if (age >= 0.5 * m_settings.learningS && step.updated)
    {
      m_learnY.push_back(oneX);
      m_learnH.push_back(m_H);
      m_learnY2.push_back(twoX.size() ? twoX : Eigen::VectorXcd());
    }
  }
  step.learning = !m_learned;
  step.twin1x = m_learned ? Eigen::VectorXcd(m_H * m_uRef) : update.prediction;
  if (m_learned && step.updated)
    detect(step, update);
  if (m_settling && timeS >= m_settleUntilS)
    reportSettled(step);
  step.cusum = m_cusum.statistic();
  residuals(step, oneX, twoX);
  describe(step);
  return step;
}

void UnbalanceTracker::finishLearning()
{
  m_learned = true;
  m_uRef = m_filter->estimateKgM();
  const auto p = static_cast<Eigen::Index>(probeNames().size());
  const double floor2 = m_settings.residualFloorM * m_settings.residualFloorM;
  const double factor = std::sqrt(std::log(1.0 / m_settings.residualFalseAlarmProbability));
  Eigen::VectorXd sum1 = Eigen::VectorXd::Zero(p), sum2 = Eigen::VectorXd::Zero(p);
  Eigen::VectorXi n1 = Eigen::VectorXi::Zero(p), n2 = Eigen::VectorXi::Zero(p);
  Eigen::VectorXcd mean2 = Eigen::VectorXcd::Zero(p);
  for (std::size_t k = 0; k < m_learnY.size(); ++k)
  {
    const Eigen::VectorXcd e = m_learnY[k] - m_learnH[k] * m_uRef;
    for (Eigen::Index i = 0; i < p; ++i)
    {
      if (finite(e(i)))
      {
        sum1(i) += std::norm(e(i));
        ++n1(i);
      }
      if (m_learnY2[k].size() && finite(m_learnY2[k](i)))
      {
        mean2(i) += m_learnY2[k](i);
        ++n2(i);
      }
    }
  }
  for (Eigen::Index i = 0; i < p; ++i)
    if (n2(i) > 0)
      mean2(i) /= static_cast<double>(n2(i));
  for (const auto& y2 : m_learnY2)
    for (Eigen::Index i = 0; i < p; ++i)
      if (y2.size() && finite(y2(i)))
        sum2(i) += std::norm(y2(i) - mean2(i));
  m_mean2x = mean2;
  for (Eigen::Index i = 0; i < p; ++i)
  {
    // Variance per probe from at least two revolutions; otherwise the setting stays.
    double var1 = m_R(i);
    if (n1(i) >= 2)
      var1 = std::max(sum1(i) / n1(i), floor2);
    if (m_settings.learnNoise)
      m_R(i) = var1;
    m_threshold1(i) = std::max(m_settings.residualFloorM, std::sqrt(var1) * factor);
    if (n2(i) >= 2)
    {
      const double var2 = std::max(sum2(i) / (n2(i) - 1), floor2);
      m_threshold2(i) = std::max(m_settings.residualFloorM, std::sqrt(var2) * factor);
    }
  }
  m_learnY.clear();
  m_learnH.clear();
  m_learnY2.clear();
  m_cusum.reset();
}

void UnbalanceTracker::detect(TrackingStep& step, const UnbalanceFilterUpdate& update)
{
  if (m_holdOff > 0 || step.timeS < m_settleUntilS)
  {
    m_holdOff = std::max(0, m_holdOff - 1);
    return;
  }
  if (m_cusum.statistic() == 0.0)
  {
    m_onsetTime = step.timeS;
    m_glrA.setZero();
    m_glrB.setZero();
  }
  m_glrA += update.informationInnovation;
  m_glrB += update.information;
  if (!m_cusum.add(step.index, update.nis, update.measured))
    return;

  // Locate the step (generalised likelihood ratio per plane, see the header).
  const Eigen::Index d = m_glrA.size();
  const Eigen::VectorXcd full = m_glrB.ldlt().solve(m_glrA);
  const double total = std::max(m_glrA.dot(full).real(), 1e-300);
  std::vector<std::pair<double, Eigen::Index>> share;
  for (Eigen::Index j = 0; j < d; ++j)
  {
    const double b = m_glrB(j, j).real();
    share.emplace_back(b > 0 ? std::norm(m_glrA(j)) / b / total : 0.0, j);
  }
  std::sort(share.begin(), share.end(), std::greater<>());
  const Eigen::Index best = share.front().second;
  const bool located = share.front().first >= m_settings.locationShare;
  TrackingFinding f;
  f.kind = "unbalance_change";
  f.timeS = step.timeS;
  f.onsetTimeS = m_onsetTime;
  const double bjj = m_glrB(best, best).real();
  Eigen::VectorXd added = Eigen::VectorXd::Zero(d);
  const double reset = m_settings.resetStdKgM * m_settings.resetStdKgM;
  if (located)
  {
    f.location = m_planeNames[static_cast<std::size_t>(best)];
    f.positionM = m_planePositions[static_cast<std::size_t>(best)];
    f.change = m_glrA(best) / bjj;
    f.changeStd = 1.0 / std::sqrt(bjj);
    added(best) = reset;
  }
  else
  {
    for (std::size_t k = 0; k < share.size(); ++k)
      f.location += (k ? " or " : "") + m_planeNames[static_cast<std::size_t>(share[k].second)];
    f.positionM = m_planePositions[static_cast<std::size_t>(best)];
    f.change = full(best);
    f.changeStd = std::sqrt(std::max(0.0, m_glrB.inverse()(best, best).real()));
    added.setConstant(reset);
  }
  f.confidence = share.front().first;
  const double expected = update.measured;
  f.evidence = format("innovation chi-square %.1f over %.0f probes (expected %.0f); CUSUM %.1f",
                      update.nis,
                      expected,
                      expected,
                      m_cusum.statistic()) +
               format(" above %.1f since %.3f s; ", m_cusum.settings().threshold, m_onsetTime) +
               format("a step of %.1f +- %.1f g mm at %.0f deg",
                      std::abs(f.change) * 1e6,
                      f.changeStd * 1e6,
                      angleDeg(f.change)) +
               " in plane '" + m_planeNames[static_cast<std::size_t>(best)] + "'" +
               format(" explains %.0f %% of it", 100.0 * share.front().first) +
               (located ? "" : " (not enough to say which plane)");
  step.findings.push_back(f);
  m_settling = f;
  m_settlingPlane = best;
  m_filter->inflate(added);
  m_cusum.reset();
  m_holdOff = m_settings.holdOffRevolutions;
  m_settleUntilS = step.timeS + m_settings.settleS;
  const double settle =
    std::pow(m_settings.settleFraction * std::abs(step.findings.back().change), 2);
  m_settleVariance = (added.array() > 0).cast<double>().matrix() * settle;
}

void UnbalanceTracker::reportSettled(TrackingStep& step)
{
  TrackingFinding f = *m_settling;
  m_settling.reset();
  const Eigen::Index j = m_settlingPlane;
  const std::complex<double> now = m_filter->estimateKgM()(j);
  const double varNow = m_filter->covarianceKgM2()(j, j).real();
  f.settled = true;
  f.change = now - m_uAtOnset(j);
  f.changeStd = std::sqrt(std::max(0.0, varNow + m_varAtOnset(j)));
  f.evidence =
    format("settled %.2f s after the alarm: the unbalance in plane '", step.timeS - f.timeS) +
    m_planeNames[static_cast<std::size_t>(j)] + "' changed by " +
    format("%.1f +- %.1f g mm at %.0f deg; it is now ",
           std::abs(f.change) * 1e6,
           f.changeStd * 1e6,
           angleDeg(f.change)) +
    format("%.1f +- %.1f g mm at %.0f deg",
           std::abs(now) * 1e6,
           std::sqrt(std::max(0.0, varNow)) * 1e6,
           angleDeg(now));
  step.findings.push_back(std::move(f));
}

void UnbalanceTracker::residuals(TrackingStep& step,
                                 const Eigen::VectorXcd& oneX,
                                 const Eigen::VectorXcd& twoX)
{
  const auto& names = probeNames();
  const auto p = static_cast<Eigen::Index>(names.size());
  for (Eigen::Index i = 0; i < p; ++i)
  {
    TrackingResidual r;
    r.probe = names[static_cast<std::size_t>(i)];
    r.order = 1;
    r.measuredM = oneX(i);
    r.twinM = step.twin1x(i);
    r.residualM = finite(oneX(i)) ? std::abs(oneX(i) - r.twinM) : kNaN;
    r.thresholdM = m_threshold1(i);
    r.exceeded = m_learned && std::isfinite(r.residualM) && r.residualM > r.thresholdM;
    step.residuals.push_back(r);
  }
  if (twoX.size() == 0)
    return;
  for (Eigen::Index i = 0; i < p; ++i)
  {
    TrackingResidual r;
    r.probe = names[static_cast<std::size_t>(i)];
    r.order = 2;
    r.measuredM = twoX(i);
    r.twinM = m_mean2x(i);
    r.residualM = finite(twoX(i)) ? std::abs(twoX(i) - r.twinM) : kNaN;
    r.thresholdM = m_threshold2(i);
    r.exceeded = m_learned && std::isfinite(r.thresholdM) && std::isfinite(r.residualM) &&
                 r.residualM > r.thresholdM;
    step.residuals.push_back(r);
    // Persistence rule for the 2x finding.
    const auto k = static_cast<std::size_t>(i);
    if (!std::isfinite(r.residualM))
      continue;
    if (r.exceeded)
    {
      m_quiet2x[k] = 0;
      if (m_run2x[k] == 0)
        m_run2xStart[k] = step.timeS;
      if (++m_run2x[k] >= m_settings.persistRevolutions && !m_active2x[k])
      {
        m_active2x[k] = true;
        TrackingFinding f;
        f.kind = "2x_change";
        f.timeS = step.timeS;
        f.onsetTimeS = m_run2xStart[k];
        f.location = r.probe;
        f.change = twoX(i) - r.twinM;
        f.changeStd = std::sqrt(m_R(i));
        f.confidence = 1.0 - r.thresholdM / r.residualM;
        char buf[256];
        std::snprintf(buf,
                      sizeof buf,
                      "2x at probe %s: residual %.2f um above the healthy threshold %.2f um for "
                      "%d revolutions; points to misalignment or a breathing crack",
                      r.probe.c_str(),
                      r.residualM * 1e6,
                      r.thresholdM * 1e6,
                      m_run2x[k]);
        f.evidence = buf;
        step.findings.push_back(std::move(f));
      }
    }
    else
    {
      m_run2x[k] = 0;
      if (++m_quiet2x[k] >= m_settings.persistRevolutions)
        m_active2x[k] = false;
    }
  }
}

void UnbalanceTracker::describe(TrackingStep& step) const
{
  const Eigen::VectorXcd& u = m_filter->estimateKgM();
  const Eigen::MatrixXcd& P = m_filter->covarianceKgM2();
  for (Eigen::Index d = 0; d < u.size(); ++d)
  {
    PlaneEstimate e;
    e.plane = m_planeNames[static_cast<std::size_t>(d)];
    e.positionM = m_planePositions[static_cast<std::size_t>(d)];
    e.unbalanceKgM = u(d);
    e.magnitudeKgM = std::abs(u(d));
    e.angleDeg = angleDeg(u(d));
    e.stdKgM = std::sqrt(std::max(0.0, P(d, d).real()));
    e.angleStdDeg =
      e.magnitudeKgM > 0 ? e.stdKgM / (std::sqrt(2.0) * e.magnitudeKgM) * kDegPerRad : 180.0;
    step.planes.push_back(e);
  }
  if (!step.updated &&
      !(step.speedRpm >= m_settings.minimumSpeedRpm && step.speedRpm <= m_table->maxSpeedRpm()))
    return;
  const PlaneInfluence h = m_table->at(step.speedRpm);
  const Eigen::VectorXcd x = h.stationX * u, y = h.stationY * u;
  for (Eigen::Index s = 0; s < x.size(); ++s)
  {
    StationDeflection d;
    d.station = m_stationNames[static_cast<std::size_t>(s)];
    d.positionM = m_stationPositions[static_cast<std::size_t>(s)];
    d.x = x(s);
    d.y = y(s);
    d.xStdM =
      std::sqrt(std::max(0.0, (h.stationX.row(s) * P * h.stationX.row(s).adjoint())(0, 0).real()));
    d.yStdM =
      std::sqrt(std::max(0.0, (h.stationY.row(s) * P * h.stationY.row(s).adjoint())(0, 0).real()));
    step.stations.push_back(d);
  }
}

} // namespace rotortwin::sim::estimation
