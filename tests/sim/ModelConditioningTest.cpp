/// Degenerate but valid models (issue 13, "Aborts and wrong answers on valid models"): each
/// analysis answers without an abort, leaves out what is not a critical speed, and the model
/// feature at fault gets a warning (sim/ModelConditioning.h). All on the shipped two-disk RK 4
/// model with one feature changed. References:
///  - No bearing, or bearings with every coefficient zero: a free-free rotor; its rigid-body
///    modes have 0 Hz and must not be reported as critical speeds at 0 rpm.
///  - Soft undamped bearings (100 N/m, no damping): the rotor bounces as a rigid body on two
///    springs, omega^2 = (k_A + k_B) / m_total (shaft 0.62 m x 10 mm steel 0.3823 kg plus two
///    0.8 kg disks: 1.9823 kg), 1x critical 95.9 rpm; the shaft (48 E I / L^3 = 2.7e4 N/m) is
///    270 x stiffer, so its flexibility moves this by under 0.5 %: tolerance 1 %. The full
///    model's inverse iteration used to fail there ("did not converge").
///  - Bearings of 1e15 N/m: numerically stiff (3.7e10 x the shaft), warned; the critical speeds
///    must still be those of a pinned support (the same model with 1e10 N/m, 3.7e5 x the shaft)
///    within 1e-3.
///  - A 10 um section of the same diameter inside the shaft changes nothing physically: the
///    critical speeds must equal those of the unsplit shaft within 1e-4, with a warning naming
///    section 2. The full model's iteration used to fail ("did not converge").
///  - The shipped models get no warning at all.
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"
#include "sim/ModelConditioning.h"
#include "sim/RotorAssembler.h"

#include <cmath>
#include <numbers>

using namespace rotortwin;

namespace
{
model::Rotor twoDisk()
{
  return model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
}

std::vector<sim::CriticalSpeed> criticals(const model::Rotor& rotor, double maxRpm = 6000)
{
  const sim::RotorAssembler asmb(rotor);
  const sim::ModalAnalysis analysis(asmb);
  sim::CriticalSpeedOptions o;
  o.maxRpm = maxRpm;
  o.gridSpeeds = 61;
  return sim::findCriticalSpeeds(analysis, o);
}

bool hasWarning(const model::Rotor& rotor, const std::string& feature, const std::string& text)
{
  const sim::RotorAssembler asmb(rotor);
  for (const auto& w : sim::conditioningWarnings(asmb))
    if (w.feature == feature && w.message.find(text) != std::string::npos)
      return true;
  return false;
}

QString listWarnings(const model::Rotor& rotor)
{
  const sim::RotorAssembler asmb(rotor);
  QString s;
  for (const auto& w : sim::conditioningWarnings(asmb))
    s += QString::fromStdString(w.feature + ": " + w.message + "\n");
  return s;
}

void setAllBearings(model::Rotor& r, double k, double c)
{
  for (auto& b : r.bearings)
    for (auto& co : b.coefficients)
    {
      co = {};
      co.kxxNPerM = co.kyyNPerM = k;
      co.cxxNsPerM = co.cyyNsPerM = c;
    }
}
} // namespace

class ModelConditioningTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void shippedModelsHaveNoWarning()
  {
    for (const char* name :
         { "rk4-thesis.rotor.json", "rk4-two-disk.rotor.json", "rk4-two-disk-fitted.rotor.json" })
    {
      const sim::RotorAssembler asmb(model::readModelFile(test::modelPath(name)));
      const QString warnings = listWarnings(model::readModelFile(test::modelPath(name)));
      QVERIFY2(warnings.isEmpty(), qPrintable(QString(name) + ": " + warnings));
      QVERIFY(!sim::laterallyFree(asmb));
    }
  }

  void rotorWithoutBearings()
  {
    auto r = twoDisk();
    r.bearings.clear();
    QVERIFY2(hasWarning(r, "bearings", "no bearing: it is free-free"), qPrintable(listWarnings(r)));
    QVERIFY(sim::laterallyFree(sim::RotorAssembler(r)));
    for (const auto& c : criticals(r))
      QVERIFY2(c.speedRpm >= 1.0, qPrintable(QString("critical at %1 rpm").arg(c.speedRpm)));
  }

  void bearingsWithZeroCoefficients()
  {
    auto r = twoDisk();
    setAllBearings(r, 0.0, 0.0);
    QVERIFY2(hasWarning(r, "bearings", "no bearing has stiffness in x or y"),
             qPrintable(listWarnings(r)));
    std::vector<sim::CriticalSpeed> c;
    try
    {
      c = criticals(r);
    }
    catch (const std::exception& e)
    {
      QFAIL(e.what());
    }
    for (const auto& s : c)
      QVERIFY2(s.speedRpm >= 1.0, qPrintable(QString("critical at %1 rpm").arg(s.speedRpm)));
  }

  void softUndampedBearings()
  {
    auto r = twoDisk();
    setAllBearings(r, 100.0, 0.0);
    QVERIFY2(hasWarning(r, "bearings", "no damping"), qPrintable(listWarnings(r)));
    std::vector<sim::CriticalSpeed> c;
    try
    {
      c = criticals(r, 400);
    }
    catch (const std::exception& e)
    {
      QFAIL(e.what());
    }
    QVERIFY(!c.empty());
    const double shaftKg = 7850 * std::numbers::pi / 4 * 0.01 * 0.01 * 0.62;
    const double omega = std::sqrt(200.0 / (shaftKg + 1.6));
    RT_COMPARE_REL(c.front().speedRpm, omega * 30 / std::numbers::pi, 1e-2);
  }

  void bearingsFarStifferThanTheShaft()
  {
    auto stiff = twoDisk(), pinned = twoDisk();
    setAllBearings(stiff, 1e15, 900);
    setAllBearings(pinned, 1e10, 900);
    QVERIFY2(hasWarning(stiff, "bearing 'A motor side'", "numerically stiff"),
             qPrintable(listWarnings(stiff)));
    QVERIFY2(listWarnings(pinned).isEmpty(), qPrintable(listWarnings(pinned)));
    const auto a = criticals(stiff), b = criticals(pinned);
    QVERIFY(!b.empty());
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < b.size(); ++i)
      RT_COMPARE_REL(a[i].speedRpm, b[i].speedRpm, 1e-3);
  }

  void aTenMicronSection()
  {
    auto plain = twoDisk();
    auto split = plain;
    auto first = split.sections.front();
    auto second = first, third = first;
    first.lengthM = 0.30;
    second.lengthM = 1e-5;
    third.lengthM = 0.32 - 1e-5;
    split.sections = { first, second, third };
    QVERIFY2(hasWarning(split, "section 2", "ill-conditioned"), qPrintable(listWarnings(split)));
    std::vector<sim::CriticalSpeed> a;
    try
    {
      a = criticals(split);
    }
    catch (const std::exception& e)
    {
      QFAIL(e.what());
    }
    const auto b = criticals(plain);
    QVERIFY(!b.empty());
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < b.size(); ++i)
      RT_COMPARE_REL(a[i].speedRpm, b[i].speedRpm, 1e-4);
  }
};

QTEST_GUILESS_MAIN(ModelConditioningTest)
#include "ModelConditioningTest.moc"
