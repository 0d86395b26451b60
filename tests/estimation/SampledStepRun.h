#pragma once
/// The step run of TrackingFilterTest as raw samples, for the end-to-end tests (MQTT, the CLI's
/// replay): RK 4 two-disk kit at 1206 rpm, 30 g mm at 90 deg added on disk 2 at 5 s over 12 g mm
/// at 45 deg (disk 1) and 20 g mm at 200 deg (disk 2). Probe p reads
/// Re(P1_k e^{i theta}) + Re(P2 e^{2 i theta}) + white noise, P1_k the full finite-element
/// model's 1x phasor for revolution k's unbalance (SimulatedRun.h), P2 a fixed 2x of 1 um; the
/// keyphasor is a -10 V notch (5 % of a turn) on -2 V whose leading edge is theta = 0. The noise
/// per sample is chosen for about the campaign's 0.46 um per revolution on the 1x phasor:
/// sigma_rev^2 = 4 sigma^2 / N for N samples per revolution (the filter learns the actual level).

#include "SimulatedRun.h"

#include "io/SampleStream.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

namespace rotortwin::test
{

class SampledStepRun
{
public:
  static constexpr double kSpeedRpm = 1206.0;
  static constexpr double kEdgeOffsetS = 0.013;

  SampledStepRun(const FullModelResponse& model, double sampleRateHz, std::size_t framesPerBlock)
    : m_model(model)
    , m_rateHz(sampleRateHz)
    , m_frames(framesPerBlock)
    , m_rng(1414)
    , m_noise(0.0, kCampaignNoiseStdM * std::sqrt(sampleRateHz * 60.0 / kSpeedRpm / 4.0))
  {
  }

  static Eigen::VectorXcd unbalanceAt(double t)
  {
    Eigen::VectorXcd u(2);
    u << unbalanceGmm(12.0, 45.0), unbalanceGmm(20.0, 200.0);
    if (t >= 5.0)
      u(1) += unbalanceGmm(30.0, 90.0);
    return u;
  }

  io::SampleBlock block(std::uint64_t b)
  {
    const std::vector<std::string> names{ "X1", "Y1", "X2", "Y2" };
    io::SampleBlock out;
    out.sequence = b;
    out.sampleRateHz = m_rateHz;
    out.firstSampleTimeS = static_cast<double>(b * m_frames) / m_rateHz;
    for (const auto& n : names)
      out.channels.push_back({ n, "m" });
    out.channels.push_back({ "KP", "V" });
    out.samples.assign(names.size() + 1, std::vector<double>(m_frames));
    const double period = 60.0 / kSpeedRpm;
    for (std::size_t k = 0; k < m_frames; ++k)
    {
      const double t = out.firstSampleTimeS + static_cast<double>(k) / m_rateHz;
      const double turns = (t - kEdgeOffsetS) / period;
      const double rev = std::floor(turns);
      const double frac = turns - rev;
      const Eigen::VectorXcd& p1 = phasorsOfRevolution(rev * period + kEdgeOffsetS);
      const std::complex<double> e1 = std::polar(1.0, 2 * std::numbers::pi * frac);
      for (std::size_t c = 0; c < names.size(); ++c)
        out.samples[c][k] = (p1(static_cast<Eigen::Index>(c)) * e1).real() +
                            (std::complex<double>(1e-6, 0) * e1 * e1).real() + m_noise(m_rng);
      out.samples[names.size()][k] = frac < 0.05 ? -10.0 : -2.0;
    }
    return out;
  }

  /// The run as a CSV log the project reads ("t [s],X1 [m],...,KP [V]").
  void writeCsv(const std::string& path, std::uint64_t blocks)
  {
    std::ofstream f(path);
    f << "t [s],X1 [m],Y1 [m],X2 [m],Y2 [m],KP [V]\n";
    char line[256];
    for (std::uint64_t b = 0; b < blocks; ++b)
    {
      const io::SampleBlock blk = block(b);
      for (std::size_t k = 0; k < blk.frames(); ++k)
      {
        std::snprintf(line,
                      sizeof line,
                      "%.9g,%.9g,%.9g,%.9g,%.9g,%.3g\n",
                      blk.firstSampleTimeS + static_cast<double>(k) / m_rateHz,
                      blk.samples[0][k],
                      blk.samples[1][k],
                      blk.samples[2][k],
                      blk.samples[3][k],
                      blk.samples[4][k]);
        f << line;
      }
    }
  }

private:
  const Eigen::VectorXcd& phasorsOfRevolution(double startS)
  {
    const bool stepped = startS >= 5.0;
    Eigen::VectorXcd& cached = stepped ? m_after : m_before;
    if (cached.size() == 0)
    {
      Eigen::VectorXcd sx, sy;
      m_model.at(kSpeedRpm, unbalanceAt(stepped ? 6.0 : 0.0), cached, sx, sy);
    }
    return cached;
  }

  const FullModelResponse& m_model;
  double m_rateHz;
  std::size_t m_frames;
  std::mt19937 m_rng;
  std::normal_distribution<double> m_noise;
  Eigen::VectorXcd m_before, m_after;
};

} // namespace rotortwin::test
