/// Calibration of the bearing findings (signal/BearingDiagnosis.h): which part the envelope
/// rules name, and when they say "bearing defect, type unclear" instead.
///
/// Calibration data (synthetic, exact defect frequencies): an SKF 6205-2RS (CWRU drive end; 9
/// balls, d 0.3126 in, D 1.537 in, contact angle 0) at fr = 29.95 Hz (1797 rpm), sampled at
/// 12 kHz for 10 s. Defect rates as multiples of fr from the CWRU bearing table: BPFO 3.5848,
/// BPFI 5.4152, FTF 0.39828, and "BSF" 4.7135, which in that table is the ball defect rate
/// 2 x BSF (twice the once-per-spin rate (D / 2d)(1 - (d/D)^2) = 2.3567). Each impact rings a 3 kHz
/// resonance (decay time 2 ms) in white Gaussian noise of standard deviation 1; impact spacing
/// varies randomly by +-0.5 % (slip). The impacts, after the usual fault models (Randall & Antoni,
/// "Rolling element bearing diagnostics - a tutorial", MSSP 25 (2011), section 2):
///   outer race  every 1/BPFO, constant strength A (fixed in the load zone)
///   inner race  every 1/BPFI, strength A (1 + 0.8 cos(2 pi fr t)) (turns through the load)
///   ball        every 1/(2 BSF) = 1/(4.7135 fr), strength A (1 + 0.8 cos(2 pi FTF t)) (carried
///   through the
///               load zone by the cage), every other impact at half strength (the two races are
///               struck unequally)
///   mixed       outer race and ball at once, each at A
/// A in {3, 1, 0.6, 0.3} (strong to weak), two noise seeds each; healthy: noise only, three
/// seeds: 35 signals.
///
/// What the calibration must give (the rule stated in BearingDiagnosis.h, constants kNamedScore
/// 0.65, kNamedMargin 0.2):
///   - never a wrong part: every finding names a part that is there, or says the type is
///     unclear;
///   - A = 3: the true part named first with confidence >= 0.8;
///   - A = 1: some finding (the part, or the type unclear);
///   - A <= 0.6: the part, unclear, or nothing;
///   - healthy: nothing.
/// Observed when the constants were set (scores outer/inner/ball): outer 0.90 (A 3), 0.80 (A 1),
/// nothing below; inner 0.97, 0.97, 0.85, nothing; ball 0.97, 0.97, 0.75, nothing; outer+ball
/// ball named 0.97 with outer 0.50 beside it (A 3, 1), outer named 0.80 / 0.65 (A 0.6), nothing
/// at 0.3; healthy nothing. The decision itself (weak, conflicting, clear) is checked on stated
/// scores in decisionTable.
/// And on the real CWRU records (tests/signal/CwruBearingTest.cpp): IR007 names the inner race,
/// the normal baseline names nothing.
#include "TestSupport.h"

#include "signal/BearingDiagnosis.h"
#include "signal/BearingGeometry.h"

#include <cmath>
#include <numbers>
#include <random>

using namespace rotortwin::signal;

namespace
{
constexpr double kPi = std::numbers::pi;
const BearingGeometry kSkf6205{ 9, 0.3126, 1.537, 0.0 };
constexpr double kShaftHz = 29.95;
constexpr double kRateHz = 12000.0;

enum class Part
{
  None,
  Outer,
  Inner,
  Ball,
  OuterAndBall
};

const char* kindOf(Part p)
{
  switch (p)
  {
    case Part::Outer:
      return "bearing_outer_race";
    case Part::Inner:
      return "bearing_inner_race";
    case Part::Ball:
      return "bearing_ball";
    default:
      return "";
  }
}

/// Adds a train of rung impacts every `periodS` (+-0.5 % random), strength from `strength(t, k)`.
template<typename Strength>
void addImpacts(std::vector<double>& x, double periodS, std::mt19937& rng, Strength strength)
{
  std::uniform_real_distribution<double> slip(-0.005, 0.005);
  const double seconds = static_cast<double>(x.size()) / kRateHz;
  int k = 0;
  for (double t0 = 0.001; t0 < seconds; t0 += periodS * (1.0 + slip(rng)), ++k)
  {
    const double a = strength(t0, k);
    const auto i0 = static_cast<std::size_t>(t0 * kRateHz);
    for (std::size_t i = i0; i < std::min(x.size(), i0 + 240); ++i)
    {
      const double t = static_cast<double>(i - i0) / kRateHz;
      x[i] += a * std::exp(-t / 0.002) * std::sin(2 * kPi * 3000.0 * t);
    }
  }
}

std::vector<double> defectSignal(Part part, double amplitude, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(10.0 * kRateHz));
  for (auto& v : x)
    v = noise(rng);
  const double bpfo = 3.5848 * kShaftHz, bpfi = 5.4152 * kShaftHz;
  // The table's 4.7135 is 2 x BSF (see above): once per spin is half of it.
  const double ftf = 0.39828 * kShaftHz, bsf = 0.5 * 4.7135 * kShaftHz;
  if (part == Part::Outer || part == Part::OuterAndBall)
    addImpacts(x, 1.0 / bpfo, rng, [&](double, int) { return amplitude; });
  if (part == Part::Inner)
    addImpacts(x,
               1.0 / bpfi,
               rng,
               [&](double t, int)
               { return amplitude * (1.0 + 0.8 * std::cos(2 * kPi * kShaftHz * t)); });
  if (part == Part::Ball || part == Part::OuterAndBall)
    addImpacts(x,
               1.0 / (2.0 * bsf),
               rng,
               [&](double t, int k) {
                 return amplitude * (k % 2 ? 0.5 : 1.0) * (1.0 + 0.8 * std::cos(2 * kPi * ftf * t));
               });
  return x;
}

QString describe(const BearingDiagnosis& d)
{
  QString s;
  for (const auto& f : d.findings)
    s += QString("%1 %2; ").arg(f.kind.c_str()).arg(f.confidence, 0, 'f', 2);
  for (const auto& def : d.defects)
    s += QString("[%1 %2]").arg(def.kind.substr(8).c_str()).arg(def.confidence, 0, 'f', 2);
  return s;
}
} // namespace

class BearingCalibrationTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void defectRatesAreTheTableOnes()
  {
    // The generator's rates (CWRU table) and the rules' own (BearingGeometry) agree to 1e-3.
    const DefectOrders o = defectOrders(kSkf6205);
    RT_COMPARE_REL(o.bpfo, 3.5848, 1e-3);
    RT_COMPARE_REL(o.bpfi, 5.4152, 1e-3);
    RT_COMPARE_REL(o.ftf, 0.39828, 1e-3);
    RT_COMPARE_REL(o.ballDefect, 4.7135, 1e-3);
    RT_COMPARE_REL(o.bsf, 0.5 * 4.7135, 1e-3);
  }

  void calibrationSet_data()
  {
    QTest::addColumn<int>("part");
    QTest::addColumn<double>("amplitude");
    QTest::addColumn<unsigned>("seed");
    const std::pair<Part, const char*> parts[] = { { Part::Outer, "outer" },
                                                   { Part::Inner, "inner" },
                                                   { Part::Ball, "ball" },
                                                   { Part::OuterAndBall, "outer+ball" } };
    for (const auto& [part, name] : parts)
      for (double a : { 3.0, 1.0, 0.6, 0.3 })
        for (unsigned seed : { 21u, 22u })
          QTest::newRow(qPrintable(QString("%1 A=%2 seed %3").arg(name).arg(a).arg(seed)))
            << static_cast<int>(part) << a << seed;
    for (unsigned seed : { 31u, 32u, 33u })
      QTest::newRow(qPrintable(QString("healthy seed %1").arg(seed)))
        << static_cast<int>(Part::None) << 0.0 << seed;
  }

  void calibrationSet()
  {
    QFETCH(int, part);
    QFETCH(double, amplitude);
    QFETCH(unsigned, seed);
    const Part truth = static_cast<Part>(part);
    const BearingDiagnosis d =
      diagnoseBearing(defectSignal(truth, amplitude, seed), kRateHz, kShaftHz, kSkf6205);
    qInfo("%s", qPrintable(describe(d)));
    const std::string unclear = "bearing_defect_type_unclear";
    if (truth == Part::None)
    {
      QVERIFY2(d.findings.empty(), qPrintable(describe(d)));
      return;
    }
    // Never a wrong part.
    for (const auto& f : d.findings)
    {
      const bool right = f.kind == unclear || f.kind == kindOf(truth) ||
                         (truth == Part::OuterAndBall &&
                          (f.kind == "bearing_outer_race" || f.kind == "bearing_ball"));
      QVERIFY2(right, qPrintable("wrong part: " + describe(d)));
    }
    if (truth == Part::OuterAndBall)
    {
      if (amplitude >= 1.0)
        QVERIFY2(!d.findings.empty(), qPrintable(describe(d)));
      return;
    }
    if (amplitude >= 3.0)
    {
      QVERIFY2(!d.findings.empty(), qPrintable(describe(d)));
      QCOMPARE(QString::fromStdString(d.findings[0].kind), QString(kindOf(truth)));
      QVERIFY2(d.findings[0].confidence >= 0.8, qPrintable(describe(d)));
    }
    else if (amplitude >= 1.0)
      QVERIFY2(!d.findings.empty(), qPrintable(describe(d)));
  }

  void ballRuleUsesBsfAndCageSidebands()
  {
    // A strong ball defect: the 2 x BSF family, its FTF sidebands and the BSF line itself.
    const BearingDiagnosis d =
      diagnoseBearing(defectSignal(Part::Ball, 3.0, 41u), kRateHz, kShaftHz, kSkf6205);
    const DefectLines& ball = d.defects[2];
    QCOMPARE(QString::fromStdString(ball.kind), QString("bearing_ball"));
    QVERIFY(ball.harmonics[0].significant);
    RT_COMPARE_REL(ball.harmonics[0].foundHz, 4.7135 * kShaftHz, 0.01);
    QVERIFY2(ball.significantSidebands >= 1, qPrintable(describe(d)));
    QVERIFY2(!ball.spinLines.empty() && ball.spinLines[0].significant, qPrintable(describe(d)));
    RT_COMPARE_REL(ball.spinLines[0].foundHz, 0.5 * 4.7135 * kShaftHz, 0.01);
    QVERIFY(!d.defects[0].detected);
    QVERIFY(!d.defects[1].detected);
  }

  void decisionTable_data()
  {
    // Scores of the outer race and the ball (inner race and cage not detected), what the
    // findings must say: the part named, or "unclear" with its reason.
    QTest::addColumn<double>("outer");
    QTest::addColumn<double>("ball");
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("reason");
    QTest::newRow("clear outer") << 0.80 << 0.0 << "bearing_outer_race"
                                 << "";
    QTest::newRow("clear ball over weak outer") << 0.50 << 0.97 << "bearing_ball"
                                                << "";
    QTest::newRow("minimum evidence only") << 0.50 << 0.0 << "bearing_defect_type_unclear"
                                           << "weak evidence";
    QTest::newRow("just below naming") << 0.60 << 0.0 << "bearing_defect_type_unclear"
                                       << "weak evidence";
    QTest::newRow("close scores") << 0.80 << 0.65 << "bearing_defect_type_unclear"
                                  << "conflicting evidence";
    QTest::newRow("two strong families") << 0.90 << 0.85 << "bearing_defect_type_unclear"
                                         << "conflicting evidence";
    QTest::newRow("nothing detected") << 0.0 << 0.0 << ""
                                      << "";
  }

  void decisionTable()
  {
    QFETCH(double, outer);
    QFETCH(double, ball);
    QFETCH(QString, kind);
    QFETCH(QString, reason);
    std::vector<DefectLines> defects(4);
    const char* kinds[] = {
      "bearing_outer_race", "bearing_inner_race", "bearing_ball", "bearing_cage"
    };
    const double scores[] = { outer, 0.0, ball, 0.0 };
    for (std::size_t i = 0; i < 4; ++i)
    {
      defects[i].kind = kinds[i];
      defects[i].fundamentalHz = 100.0 + static_cast<double>(i);
      defects[i].harmonics.resize(3);
      defects[i].detected = scores[i] > 0.0;
      defects[i].confidence = scores[i];
    }
    const auto findings = bearingFindings(defects, { 2000.0, 4000.0 }, "ch");
    if (kind.isEmpty())
    {
      QVERIFY(findings.empty());
      return;
    }
    QCOMPARE(findings.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(findings[0].kind), kind);
    QCOMPARE(findings[0].confidence, std::max(outer, ball));
    const QString evidence = QString::fromStdString(findings[0].evidence);
    if (!reason.isEmpty())
    {
      QVERIFY2(evidence.startsWith("bearing defect, type unclear (" + reason + ")"),
               qPrintable(evidence));
      QVERIFY(!findings[0].frequencyHz);
      // Every candidate is listed with its score.
      if (outer > 0.0)
        QVERIFY2(evidence.contains(QString("outer_race score %1").arg(outer, 0, 'f', 2)),
                 qPrintable(evidence));
      if (ball > 0.0)
        QVERIFY2(evidence.contains(QString("ball score %1").arg(ball, 0, 'f', 2)),
                 qPrintable(evidence));
    }
    else if (outer > 0.0 && ball > 0.0)
      QVERIFY2(evidence.contains("also seen, too weak to name: outer_race score 0.50"),
               qPrintable(evidence));
  }
};

QTEST_APPLESS_MAIN(BearingCalibrationTest)
#include "BearingCalibrationTest.moc"
