/// Per-revolution processing of a stream (signal::RevolutionTracker) on synthetic shaft signals
/// with known answers, fed in chunks of random length: speed and 1X/2X vectors (Bently lag,
/// zero-to-peak metres) against the closed form, revolution by revolution against the offline
/// path (detectKeyphasor + resampleSynchronous + trackVectors) on the same samples, and
/// resynchronisation after a gap (no revolution spans it, none is invented).
#include "TestSupport.h"

#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"
#include "signal/RevolutionTracker.h"

#include <cmath>
#include <numbers>
#include <random>

using namespace rotortwin::signal;

namespace
{
constexpr double kPi = std::numbers::pi;

/// Keyphasor voltage at a fraction d of a turn: -2 V baseline, -10 V in a notch 5 % wide, the
/// leading edge ramping over 1 % of a turn so that the -6 V crossing is exactly at d = 0.
double notch(double d)
{
  if (d >= 0.995)
    return -2.0 - 4.0 * (d - 0.995) / 0.005;
  if (d < 0.005)
    return -6.0 - 4.0 * d / 0.005;
  if (d < 0.05)
    return -10.0;
  if (d < 0.06)
    return -10.0 + 8.0 * (d - 0.05) / 0.01;
  return -2.0;
}

/// Constant-speed shaft: probe p reads A1 cos(theta - phi1) + A2 cos(2 theta - phi2) in um.
struct Shaft
{
  double fs = 12800.0;
  double hz = 25.0;
  double firstPulseS = 0.0173;
  std::vector<double> keyphasor;
  std::vector<std::vector<double>> probes;
  std::vector<double> a1Um{ 40.0, 25.0 }, phi1Deg{ 30.0, 300.0 }, a2Um{ 5.0, 3.0 },
    phi2Deg{ 200.0, 90.0 };

  explicit Shaft(double seconds, double rateHz = 12800.0)
    : fs(rateHz)
  {
    const auto n = static_cast<std::size_t>(seconds * fs);
    keyphasor.resize(n);
    probes.assign(2, std::vector<double>(n));
    for (std::size_t i = 0; i < n; ++i)
    {
      const double t = static_cast<double>(i) / fs;
      const double turns = (t - firstPulseS) * hz;
      keyphasor[i] = notch(turns - std::floor(turns));
      const double theta = 2 * kPi * turns;
      for (std::size_t p = 0; p < 2; ++p)
        probes[p][i] = a1Um[p] * std::cos(theta - phi1Deg[p] * kPi / 180.0) +
                       a2Um[p] * std::cos(2 * theta - phi2Deg[p] * kPi / 180.0);
    }
  }
};

/// Feed [from, to) of the shaft to the tracker in chunks of random length.
std::vector<TrackedRevolution> feed(RevolutionTracker& tracker,
                                    const Shaft& s,
                                    std::size_t from,
                                    std::size_t to,
                                    bool continues,
                                    std::mt19937& rng)
{
  std::vector<TrackedRevolution> out;
  std::uniform_int_distribution<std::size_t> len(1, 3000);
  std::size_t i = from;
  bool first = true;
  while (i < to)
  {
    const std::size_t n = std::min(len(rng), to - i);
    std::vector<std::span<const double>> probes;
    for (const auto& p : s.probes)
      probes.emplace_back(p.data() + i, n);
    auto revs = tracker.push(static_cast<double>(i) / s.fs,
                             s.fs,
                             std::span<const double>(s.keyphasor.data() + i, n),
                             probes,
                             continues || !first);
    first = false;
    for (auto& r : revs)
      out.push_back(std::move(r));
    i += n;
  }
  return out;
}
} // namespace

class RevolutionTrackerTest : public QObject
{
  Q_OBJECT

private slots:
  /// Closed form: 25 Hz = 1500 rpm; 1X and 2X amplitude (0-pk, m) and Bently phase lag as
  /// synthesised. Tolerances: speed 1e-6 relative (the edge crossing is interpolated exactly on
  /// the ramp), amplitude 1e-4 relative (linear interpolation at 512 raw samples per turn:
  /// (pi n / 512)^2 / 6 = 6e-6 for n = 2, OrderTracking.h), phase 0.01 deg.
  void vectorsMatchClosedForm()
  {
    Shaft s(3.0);
    RevolutionTracker tracker({ "X1", "Y1" }, { 1e-6, 1e-6 });
    std::mt19937 rng(7);
    const auto revs = feed(tracker, s, 0, s.keyphasor.size(), true, rng);
    // 3 s at 25 Hz minus the learning (0.5 s), the partial first turn and the last: >= 60.
    QVERIFY2(revs.size() >= 60, qPrintable(QString::number(revs.size())));
    QCOMPARE(tracker.polarity(), PulsePolarity::NegativeGoing);
    QVERIFY(std::abs(*tracker.threshold() - (-6.0)) < 1e-12);
    for (std::size_t r = 0; r < revs.size(); ++r)
    {
      const RevolutionVectors& v = revs[r].vectors;
      RT_COMPARE_REL(v.speedRpm, 1500.0, 1e-6);
      QCOMPARE(v.probes.size(), std::size_t(2));
      if (r > 0)
      {
        QCOMPARE(v.index, revs[r - 1].vectors.index + 1);
        QVERIFY(v.contiguous);
      }
      for (std::size_t p = 0; p < 2; ++p)
      {
        RT_COMPARE_REL(std::abs(v.oneX[p]), s.a1Um[p] * 1e-6, 1e-4);
        RT_COMPARE_REL(std::abs(v.twoX[p]), s.a2Um[p] * 1e-6, 1e-4);
        QVERIFY2(std::abs(phaseLagDegOf(v.oneX[p]) - s.phi1Deg[p]) < 0.01,
                 qPrintable(QString::number(phaseLagDegOf(v.oneX[p]))));
        QVERIFY2(std::abs(phaseLagDegOf(v.twoX[p]) - s.phi2Deg[p]) < 0.01,
                 qPrintable(QString::number(phaseLagDegOf(v.twoX[p]))));
        QCOMPARE(revs[r].waveformsM[p].size(), std::size_t(256));
      }
      // Time of the revolution's pulse: firstPulseS + k / 25 Hz (within 1e-7 s).
      const double k = std::round((v.timeS - s.firstPulseS) * s.hz);
      QVERIFY(std::abs(v.timeS - (s.firstPulseS + k / s.hz)) < 1e-7);
    }
  }

  /// The same samples through the offline path: every revolution's 1X and 2X agree to 1e-9
  /// of the amplitude (same arithmetic; only rounding differs).
  void sameAsOfflinePath()
  {
    Shaft s(2.0);
    RevolutionTracker tracker({ "X1", "Y1" }, { 1.0, 1.0 });
    std::mt19937 rng(11);
    const auto revs = feed(tracker, s, 0, s.keyphasor.size(), true, rng);
    const auto pulses = detectKeyphasor(s.keyphasor, s.fs);
    const int orders[] = { 1, 2 };
    for (std::size_t p = 0; p < 2; ++p)
    {
      const auto track = trackVectors(resampleSynchronous(s.probes[p], s.fs, pulses, 256), orders);
      std::size_t matched = 0;
      for (const auto& rev : revs)
        for (std::size_t r = 0; r < track.revolutions(); ++r)
          if (std::abs(track.timeS[r] - rev.vectors.timeS) < 1e-9)
          {
            ++matched;
            QVERIFY(std::abs(track.phasors[0][r] - rev.vectors.oneX[p]) < 1e-9 * s.a1Um[p]);
            QVERIFY(std::abs(track.phasors[1][r] - rev.vectors.twoX[p]) < 1e-9 * s.a1Um[p]);
            RT_COMPARE_REL(track.speedRpm[r], rev.vectors.speedRpm, 1e-12);
          }
      QCOMPARE(matched, revs.size());
    }
  }

  /// A gap (0.3 s of samples never delivered): no revolution spans it, the index jumps by the
  /// revolutions lost (0.3 s x 25 Hz = 7.5, so 8 or 9 counting the partial turns), the first
  /// revolution after it is not contiguous, and its vectors are still right.
  void resynchronisesAfterGap()
  {
    Shaft s(3.0);
    RevolutionTracker tracker({ "X1", "Y1" }, { 1e-6, 1e-6 });
    std::mt19937 rng(3);
    const std::size_t gapFrom = static_cast<std::size_t>(1.5 * s.fs);
    const std::size_t gapTo = static_cast<std::size_t>(1.8 * s.fs);
    auto before = feed(tracker, s, 0, gapFrom, true, rng);
    auto after = feed(tracker, s, gapTo, s.keyphasor.size(), false, rng);
    QVERIFY(!before.empty());
    QVERIFY(!after.empty());
    const auto& last = before.back().vectors;
    const auto& first = after.front().vectors;
    QVERIFY(last.timeS + last.durationS <= 1.5 + 1e-9);
    QVERIFY(first.timeS >= 1.8 - 1e-9);
    QVERIFY(!first.contiguous);
    const auto jump = first.index - last.index;
    QVERIFY2(jump >= 8 && jump <= 10, qPrintable(QString::number(jump)));
    RT_COMPARE_REL(std::abs(first.oneX[0]), 40e-6, 1e-4);
  }

  /// The rate lowered mid-run (12800 -> 6000 Hz, resynchronised as the stream monitor says): every
  /// turn after it is still one revolution at 1500 rpm (a pulse is not taken for a glitch because
  /// the last period was counted in samples of the old rate: 240 new samples a turn against half
  /// of 512 old ones). Tolerances: speed 1 % and amplitude 1e-3 (the keyphasor's 1 % edge spans
  /// 2.4 samples at 6000 Hz, so its crossing is interpolated to within a fraction of a sample;
  /// a skipped pulse would halve the speed).
  void rateLoweredKeepsEveryRevolution()
  {
    Shaft fast(3.0), slow(3.0, 6000.0);
    RevolutionTracker tracker({ "X1", "Y1" }, { 1e-6, 1e-6 });
    std::mt19937 rng(7);
    const auto before = feed(tracker, fast, 0, static_cast<std::size_t>(1.5 * fast.fs), true, rng);
    const auto after = feed(
      tracker, slow, static_cast<std::size_t>(1.5 * slow.fs), slow.keyphasor.size(), false, rng);
    QVERIFY(!before.empty());
    // 1.5 s at 25 Hz: 37 turns, less the one the resynchronisation opens.
    QVERIFY2(after.size() >= 36, qPrintable(QString::number(after.size())));
    QCOMPARE(tracker.rejectedGlitches(), std::uint64_t(0));
    for (const auto& r : after)
    {
      RT_COMPARE_REL(r.vectors.speedRpm, 1500.0, 1e-2);
      RT_COMPARE_REL(std::abs(r.vectors.oneX[0]), 40e-6, 1e-3);
    }
  }

  /// A glitch (a one-sample dip 0.3 of a turn after a pulse) is rejected, not taken as a pulse.
  void rejectsGlitch()
  {
    Shaft s(2.0);
    const auto i = static_cast<std::size_t>((s.firstPulseS + 30.3 / s.hz) * s.fs);
    s.keyphasor[i] = -10.0;
    RevolutionTracker tracker({ "X1", "Y1" }, { 1e-6, 1e-6 });
    std::mt19937 rng(5);
    const auto revs = feed(tracker, s, 0, s.keyphasor.size(), true, rng);
    QCOMPARE(tracker.rejectedGlitches(), std::uint64_t(1));
    for (const auto& r : revs)
      RT_COMPARE_REL(r.vectors.speedRpm, 1500.0, 1e-6);
  }
};

QTEST_APPLESS_MAIN(RevolutionTrackerTest)
#include "RevolutionTrackerTest.moc"
