/// Validation of the complex-mode analyses against closed forms and published rotor examples.
#include "TestRotors.h"
#include "TestSupport.h"

#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeedMap.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "sim/TimoshenkoBeamElement.h"

#include "model/ModelFile.h"

#include <cmath>
#include <numbers>

using namespace rotortwin;

namespace
{
constexpr double kPi = std::numbers::pi;

/// Disk from its geometry (annulus; model/Rotor.h formulas), steel 7810 kg/m^3.
model::Disk annulusDisk(const std::string& name, double z, double width, double bore, double od)
{
  model::Disk d;
  d.name = name;
  d.positionM = z;
  d.massKg = 7810 * kPi * width * (od * od - bore * bore) / 4;
  d.polarInertiaKgM2 = d.massKg * (od * od + bore * bore) / 8;
  d.diametralInertiaKgM2 = d.polarInertiaKgM2 / 2 + d.massKg * width * width / 12;
  return d;
}

/// Friswell, Penny, Garvey and Lees, Dynamics of Rotating Machines (2010), Example 5.9.1 and its
/// variants: 1.5 m steel shaft (E 211 GPa, G 81.2 GPa, 7810 kg/m^3), 50 mm diameter; disks
/// 70 mm wide, 280 mm and 350 mm diameter at 0.5 m and 1.0 m; bearings at the ends.
model::Rotor friswellRotor(double kx, double ky, double c = 0.0, double kxy = 0.0)
{
  model::Material steel;
  steel.name = "steel";
  steel.youngsModulusPa = 211e9;
  steel.shearModulusPa = 81.2e9;
  steel.densityKgPerM3 = 7810;
  auto r = test::uniformShaft(1.5, 0.05, steel);
  r.disks.push_back(annulusDisk("disk 1", 0.5, 0.07, 0.05, 0.28));
  r.disks.push_back(annulusDisk("disk 2", 1.0, 0.07, 0.05, 0.35));
  for (double z : { 0.0, 1.5 })
  {
    auto b = test::isotropicBearing("bearing", z, kx, c);
    b.coefficients[0].kyyNPerM = ky;
    b.coefficients[0].kxyNPerM = kxy;
    r.bearings.push_back(b);
  }
  return r;
}

std::vector<double> naturalRadPerS(const std::vector<sim::ComplexMode>& modes)
{
  std::vector<double> w;
  for (const auto& m : modes)
    if (!m.overdamped)
      w.push_back(2 * kPi * m.naturalFrequencyHz);
  return w;
}

void compareRadPerS(const std::vector<sim::ComplexMode>& modes,
                    const std::vector<double>& expected,
                    double tol)
{
  const auto w = naturalRadPerS(modes);
  QVERIFY(w.size() >= expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    RT_COMPARE_REL(w[i], expected[i], tol);
}
} // namespace

class ModalAnalysisTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// Jeffcott rotor: a 30 kg disk (no inertia) at mid-span of a 0.5 m, 10 mm shaft whose mass
  /// is small (density 780 kg/m^3: 0.03 kg, taken into account by Rayleigh's 17/35 of the
  /// shaft mass at mid-span, Rayleigh quotient with the static deflection shape), on two stiff
  /// bearings kb. The exact static
  /// stiffness at mid-span of a Timoshenko beam on springs: 1/k = L^3/(48 EI) + L/(4 kappa G A)
  /// + 1/(2 kb); critical speed = natural frequency = sqrt(k/m) (no gyroscopics). Expected from
  /// that closed form; tolerance 1e-4 (Rayleigh's estimate is exact to O((m_s/m)^2)). Checked three
  /// ways: the mode at rest, the critical speed found by root finding, and the exact synchronous
  /// (undamped) solver.
  void jeffcottCriticalSpeed()
  {
    const double L = 0.5, d = 0.01, m = 30.0, kb = 1e9;
    auto steel = test::steel(211e9, 0.3, 780.0);
    auto rotor = test::uniformShaft(L, d, steel);
    model::Disk disk;
    disk.name = "disk";
    disk.positionM = L / 2;
    disk.massKg = m;
    rotor.disks.push_back(disk);
    rotor.bearings.push_back(test::isotropicBearing("left", 0.0, kb));
    rotor.bearings.push_back(test::isotropicBearing("right", L, kb));
    const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, 10));
    const double I = kPi * std::pow(d, 4) / 64, A = kPi * d * d / 4;
    const double kappa = sim::TimoshenkoBeamElement::cowperShearCoefficient(0.3, 0.0);
    const double k = 1.0 / (L * L * L / (48 * steel.youngsModulusPa * I) +
                            L / (4 * kappa * steel.shearModulusPa * A) + 1 / (2 * kb));
    const double shaftMass = 780.0 * kPi * d * d / 4 * L;
    const double wn = std::sqrt(k / (m + 17.0 / 35.0 * shaftMass)); // Rayleigh's shaft mass
    const double criticalRpm = wn * 60 / (2 * kPi);

    const sim::ModalAnalysis full(asmb, sim::ModalSolver::Full);
    const auto modes = full.modesAt(0.0, 2);
    RT_COMPARE_REL(2 * kPi * modes.at(0).naturalFrequencyHz, wn, 1e-4);

    const sim::ModalAnalysis reduced(asmb);
    sim::CriticalSpeedOptions o;
    o.maxRpm = 2 * criticalRpm;
    o.gridSpeeds = 11; // coarse on purpose: the root comes from root finding, not the grid
    o.modeCount = 2;
    const auto crit = sim::findCriticalSpeeds(reduced, o);
    QVERIFY(!crit.empty());
    RT_COMPARE_REL(crit.front().speedRpm, criticalRpm, 1e-4);
    const auto sync = sim::undampedCriticalSpeeds(asmb, asmb.bearingStamps(0.0));
    RT_COMPARE_REL(sync.at(0).speedRpm, criticalRpm, 1e-4);
  }

  /// Rigid rotor on two isotropic springs (e.g. Friswell et al. 2010, section 3.5; Genta,
  /// Dynamics of Rotating Systems, 2005): a disk (m, Id, Ip) at the centre of a stiff massless
  /// shaft, springs k at +-a. Translation: w^2 = 2k/m. Conical: Id w^2 -+ Ip Omega w - 2 k a^2 = 0,
  /// forward w_f = (Ip Omega + sqrt(Ip^2 Omega^2 + 8 k a^2 Id)) / (2 Id), backward with -Ip Omega.
  /// The shaft (10x steel's E, 1/100 of its density) is 5e4 times stiffer than the springs, its
  /// rigid-body inertia is added to the disk's: tolerance 2e-4.
  void rigidRotorGyroscopicSplit()
  {
    const double a = 0.2, k = 1e4, rpm = 3000, d = 0.05, rho = 78.0;
    double m = 20, Id = 0.2, Ip = 0.4;
    auto rotor = test::uniformShaft(2 * a, d, test::steel(211e10, 0.3, rho));
    model::Disk disk;
    disk.name = "disk";
    disk.positionM = a;
    disk.massKg = m;
    disk.diametralInertiaKgM2 = Id;
    disk.polarInertiaKgM2 = Ip;
    rotor.disks.push_back(disk);
    rotor.bearings.push_back(test::isotropicBearing("left", 0.0, k));
    rotor.bearings.push_back(test::isotropicBearing("right", 2 * a, k));
    const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, 4));
    // The rigid shaft's own inertia about the centre (solid cylinder) joins the disk's.
    const double ms = rho * kPi * d * d / 4 * 2 * a;
    m += ms;
    Id += ms * (4 * a * a / 12 + d * d / 16);
    Ip += ms * d * d / 8;
    const double omega = rpm * 2 * kPi / 60;
    const double wt = std::sqrt(2 * k / m);
    const double root = std::sqrt(Ip * Ip * omega * omega + 8 * k * a * a * Id);
    const double wf = (Ip * omega + root) / (2 * Id), wb = (-Ip * omega + root) / (2 * Id);
    for (const auto solver : { sim::ModalSolver::Full, sim::ModalSolver::Reduced })
    {
      const sim::ModalAnalysis analysis(asmb, solver);
      const auto modes = analysis.modesAt(rpm, 4);
      QCOMPARE(modes.size(), std::size_t(4));
      // Expected order: backward conical (wb = 6.3 rad/s), translation pair (31.6), forward
      // conical (634).
      RT_COMPARE_REL(2 * kPi * modes[0].dampedFrequencyHz, wb, 2e-4);
      QVERIFY2(modes[0].whirl == sim::Whirl::Backward,
               qPrintable(QString::fromStdString("whirl is " + sim::toString(modes[0].whirl))));
      RT_COMPARE_REL(2 * kPi * modes[1].dampedFrequencyHz, wt, 2e-4);
      RT_COMPARE_REL(2 * kPi * modes[2].dampedFrequencyHz, wt, 2e-4);
      RT_COMPARE_REL(2 * kPi * modes[3].dampedFrequencyHz, wf, 2e-4);
      QVERIFY2(modes[3].whirl == sim::Whirl::Forward,
               qPrintable(QString::fromStdString("whirl is " + sim::toString(modes[3].whirl))));
      QVERIFY(modes[3].whirlIndex > 0.99); // circular forward orbit
    }
  }

  /// Friswell et al. (2010) Example 5.9.1, 6 elements, isotropic bearings 1 MN/m, undamped.
  /// Expected natural frequencies [rad/s]: ROSS's published test values for this example
  /// (ross/tests, test_example1_w_equals_0rpm / _4000rpm: 86.66, 274.31, 716.78 at rest;
  /// 85.39, 87.80, 251.78, 294.71, 600.18, 827.08 at 4000 rpm; Friswell's table gives the same
  /// to the digits printed, 13.59 ... 131.6 Hz). Tolerance 1e-3 (ROSS's own).
  void friswellExample591()
  {
    const auto rotor = friswellRotor(1e6, 1e6);
    const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, 6));
    const sim::ModalAnalysis full(asmb, sim::ModalSolver::Full);
    compareRadPerS(full.modesAt(0.0, 6), { 86.66, 86.66, 274.31, 274.31, 716.78, 716.78 }, 1e-3);
    const auto modes = full.modesAt(4000.0, 6);
    compareRadPerS(modes, { 85.39, 87.80, 251.78, 294.71, 600.18, 827.08 }, 1e-3);
    // Backward modes fall with speed, forward ones rise (gyroscopic stiffening).
    QVERIFY2(modes[0].whirl == sim::Whirl::Backward,
             qPrintable(QString::fromStdString("whirl is " + sim::toString(modes[0].whirl))));
    QVERIFY2(modes[1].whirl == sim::Whirl::Forward,
             qPrintable(QString::fromStdString("whirl is " + sim::toString(modes[1].whirl))));
    QVERIFY2(modes[4].whirl == sim::Whirl::Backward,
             qPrintable(QString::fromStdString("whirl is " + sim::toString(modes[4].whirl))));
    QVERIFY2(modes[5].whirl == sim::Whirl::Forward,
             qPrintable(QString::fromStdString("whirl is " + sim::toString(modes[5].whirl))));
  }

  /// Example 5.9.2 (anisotropic bearings kx 1 MN/m, ky 0.8 MN/m), 48 elements; ROSS test values
  /// (test_example3_*): at rest 82.65, 86.66, 254.52, 274.31, 679.49, 716.79; at 4000 rpm
  /// 82.33, 86.86, 239.64, 287.25, 583.49, 806.89 rad/s. Tolerance 1e-3. The reduced solver must
  /// agree with the full one within 5e-4 on these six (16 modes + attachments).
  void friswellExample592Anisotropic()
  {
    const auto rotor = friswellRotor(1e6, 8e5);
    const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, 48));
    const sim::ModalAnalysis full(asmb, sim::ModalSolver::Full);
    compareRadPerS(full.modesAt(0.0, 6), { 82.65, 86.66, 254.52, 274.31, 679.49, 716.79 }, 1e-3);
    const auto modes = full.modesAt(4000.0, 6);
    compareRadPerS(modes, { 82.33, 86.86, 239.64, 287.25, 583.49, 806.89 }, 1e-3);
    const sim::ModalAnalysis reduced(asmb);
    const auto r = reduced.modesAt(4000.0, 6);
    for (std::size_t i = 0; i < 6; ++i)
      RT_COMPARE_REL(r.at(i).naturalFrequencyHz, modes[i].naturalFrequencyHz, 5e-4);
  }

  /// Example 5.9.5 (isotropic bearings 1 MN/m with damping 3 kNs/m), 6 elements; ROSS test
  /// values (test_example4_*): at rest wn 13.91, 48.18, 137.06 Hz and wd 13.89, 46.54,
  /// 103.22 Hz (tolerance 1e-2 as in ROSS); damping ratio and log decrement follow from the
  /// eigenvalue (zeta = sqrt(1 - (wd/wn)^2), delta = 2 pi zeta / sqrt(1 - zeta^2)).
  void friswellExample595Damped()
  {
    const auto rotor = friswellRotor(1e6, 1e6, 3e3);
    const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, 6));
    const sim::ModalAnalysis full(asmb, sim::ModalSolver::Full);
    const auto modes = full.modesAt(0.0, 6);
    const double wn[3] = { 13.91, 48.18, 137.06 }, wd[3] = { 13.89, 46.54, 103.22 };
    for (int i = 0; i < 3; ++i)
    {
      const auto& m = modes.at(static_cast<std::size_t>(2 * i));
      RT_COMPARE_REL(m.naturalFrequencyHz, wn[i], 1e-2);
      RT_COMPARE_REL(m.dampedFrequencyHz, wd[i], 1e-2);
      RT_COMPARE_REL(m.dampingRatio,
                     std::sqrt(1 - std::pow(m.dampedFrequencyHz / m.naturalFrequencyHz, 2)),
                     1e-9);
      RT_COMPARE_REL(m.logDecrement,
                     2 * kPi * m.dampingRatio / std::sqrt(1 - m.dampingRatio * m.dampingRatio),
                     1e-12);
    }
    const auto fast = full.modesAt(4000.0, 6);
    const double wd4000[6] = { 13.68, 14.07, 41.98, 50.65, 104.25, 105.66 };
    for (std::size_t i = 0; i < 6; ++i)
      RT_COMPARE_REL(fast.at(i).dampedFrequencyHz, wd4000[i], 1e-2);
  }

  /// Example 5.9.9, overhung rotor: 350 mm disk at the free end (1.5 m), bearings 10 MN/m at 0
  /// and 1.0 m, 6 elements; ROSS test values (test_example2_*): at rest 90.14, 630.73, 830.43;
  /// at 4000 rpm 76.19, 103.91, 565.99, 634.23, 647.75, 1174.2 rad/s. Tolerance 1e-3.
  void friswellExample599Overhung()
  {
    auto rotor = friswellRotor(1e7, 1e7);
    rotor.disks.clear();
    rotor.disks.push_back(annulusDisk("disk", 1.5, 0.07, 0.05, 0.35));
    rotor.bearings[1].positionM = 1.0;
    const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, 6));
    const sim::ModalAnalysis full(asmb, sim::ModalSolver::Full);
    compareRadPerS(full.modesAt(0.0, 6), { 90.14, 90.14, 630.73, 630.73, 830.43, 830.43 }, 1e-3);
    compareRadPerS(
      full.modesAt(4000.0, 6), { 76.19, 103.91, 565.99, 634.23, 647.75, 1174.2 }, 1e-3);
  }

  /// Mesh refinement on Example 5.9.1 at rest (undamped, non-rotating: the consistent-mass FE
  /// model is a Rayleigh-Ritz approximation, so frequencies fall monotonically towards the
  /// limit). Reference: 96 elements. The error of the 3rd mode must fall by at least 3.5x per
  /// halving of h (h^2 or better; cubic Hermite elements give ~h^4).
  void meshConvergence()
  {
    const auto rotor = friswellRotor(1e6, 1e6);
    auto third = [&](int elements)
    {
      const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, elements));
      return sim::ModalAnalysis(asmb, sim::ModalSolver::Full)
        .modesAt(0.0, 6)
        .at(4)
        .naturalFrequencyHz;
    };
    const double ref = third(96);
    double previousError = 0.0, previous = 1e300;
    for (const int n : { 3, 6, 12, 24 })
    {
      const double f = third(n);
      QVERIFY2(f < previous, "frequencies must decrease monotonically under refinement");
      QVERIFY(f > ref);
      const double error = f - ref;
      if (previousError > 0)
        QVERIFY2(
          previousError / error > 3.5,
          qPrintable(QString("error ratio %1 at %2 elements").arg(previousError / error).arg(n)));
      previousError = error;
      previous = f;
    }
  }

  /// MAC tracking through a crossing: on the overhung rotor (Example 5.9.9) the forward mode
  /// from 630.7 rad/s rises and the backward one from 830.4 rad/s falls; they cross between
  /// 10,000 and 20,000 rpm. Tracked by MAC, each line keeps its
  /// whirl at every speed and its frequency moves monotonically, so after the crossing the
  /// forward line lies above the backward one (sorting by frequency would swap them).
  void macTrackingThroughCrossing()
  {
    auto rotor = friswellRotor(1e7, 1e7);
    rotor.disks.clear();
    rotor.disks.push_back(annulusDisk("disk", 1.5, 0.07, 0.05, 0.35));
    rotor.bearings[1].positionM = 1.0;
    const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, 12));
    const sim::ModalAnalysis analysis(asmb);
    std::vector<double> speeds;
    for (int i = 0; i <= 80; ++i)
      speeds.push_back(20000.0 * i / 80);
    const auto d = sim::computeCampbell(analysis, speeds, { 6, 4 });
    int forward = -1, backward = -1;
    for (std::size_t t = 0; t < d.tracks.size(); ++t)
    {
      const double f0 = d.tracks[t].points.front().naturalFrequencyHz * 2 * kPi;
      if (std::abs(f0 - 630.7) < 3 && d.tracks[t].whirl == sim::Whirl::Forward)
        forward = static_cast<int>(t);
      if (std::abs(f0 - 830.4) < 3 && d.tracks[t].whirl == sim::Whirl::Backward)
        backward = static_cast<int>(t);
    }
    QVERIFY(forward >= 0 && backward >= 0);
    const auto& F = d.tracks[static_cast<std::size_t>(forward)].points;
    const auto& B = d.tracks[static_cast<std::size_t>(backward)].points;
    for (std::size_t i = 1; i < speeds.size(); ++i)
    {
      QVERIFY2(F[i].whirl == sim::Whirl::Forward,
               qPrintable(QString::fromStdString("whirl is " + sim::toString(F[i].whirl))));
      QVERIFY2(B[i].whirl == sim::Whirl::Backward,
               qPrintable(QString::fromStdString("whirl is " + sim::toString(B[i].whirl))));
      QVERIFY(F[i].dampedFrequencyHz > F[i - 1].dampedFrequencyHz);
      QVERIFY(B[i].dampedFrequencyHz < B[i - 1].dampedFrequencyHz);
    }
    QVERIFY(F.front().dampedFrequencyHz < B.front().dampedFrequencyHz);
    QVERIFY(F.back().dampedFrequencyHz > B.back().dampedFrequencyHz); // they crossed
  }

  /// Critical speeds by Campbell + root finding agree with the exact synchronous solver on an
  /// undamped isotropic rotor (Example 5.9.1): forward critical speeds within 0.1 rpm. The
  /// critical speed map at k = 1e6 N/m reproduces them, and the first critical rises with k.
  void criticalSpeedsAgreeWithSynchronousSolver()
  {
    const auto rotor = friswellRotor(1e6, 1e6);
    const sim::RotorAssembler asmb(rotor, test::uniformMesh(rotor, 12));
    const sim::ModalAnalysis analysis(asmb);
    sim::CriticalSpeedOptions o;
    o.maxRpm = 6000;
    o.gridSpeeds = 31;
    const auto crit = sim::findCriticalSpeeds(analysis, o);
    const auto sync = sim::undampedCriticalSpeeds(asmb, asmb.bearingStamps(0.0), 6000);
    QVERIFY(!sync.empty());
    for (const auto& s : sync)
    {
      bool found = false;
      for (const auto& c : crit)
        found = found || (std::abs(c.speedRpm - s.speedRpm) < 0.1 && c.whirl == s.whirl);
      QVERIFY2(found, qPrintable(QString("synchronous critical %1 rpm not found").arg(s.speedRpm)));
    }
    sim::CriticalSpeedMapOptions mo;
    mo.minStiffnessNPerM = 1e5;
    mo.maxStiffnessNPerM = 1e7;
    mo.points = 3;
    const auto map = sim::computeCriticalSpeedMap(asmb, mo);
    double firstForward = 0;
    for (const auto& s : sync)
      if (s.whirl == sim::Whirl::Forward)
      {
        firstForward = s.speedRpm;
        break;
      }
    RT_COMPARE_REL(map.criticalSpeedsRpm[1][0], firstForward, 1e-9);
    QVERIFY(map.criticalSpeedsRpm[0][0] < map.criticalSpeedsRpm[1][0]);
    QVERIFY(map.criticalSpeedsRpm[1][0] < map.criticalSpeedsRpm[2][0]);
  }

  /// The shipped two-disk RK 4 model with stiff, damped bearings (5e6 N/m, 1250 N s/m): the
  /// full-model refinement's Newton steps stall at the LU's rounding level (about 1e-11 of the
  /// eigenvalue) instead of 1e-12, which used to abort `critical-speeds`. Now every 1x critical
  /// speed up to 6000 rpm is found (two forward, two backward, as on the lightly damped model),
  /// each a root of 60 f_d = speed within the 0.01 rpm tolerance. (The undamped synchronous
  /// speeds are no reference here: the bearing dampers, c Omega = 2e5 to 6e5 N/m against
  /// k = 5e6 N/m, move this model's damped frequencies by 3 to 13 %.)
  void criticalSpeedsWithStiffDampedBearings()
  {
    auto rotor = model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
    for (auto& b : rotor.bearings)
      for (auto& c : b.coefficients)
        c.cxxNsPerM = c.cyyNsPerM = 1250.0;
    const sim::RotorAssembler asmb(rotor);
    const sim::ModalAnalysis analysis(asmb);
    sim::CriticalSpeedOptions o;
    o.maxRpm = 6000;
    const auto crit = sim::findCriticalSpeeds(analysis, o);
    QCOMPARE(crit.size(), std::size_t(4));
    int forward = 0;
    for (const auto& c : crit)
    {
      QVERIFY(std::abs(60.0 * c.frequencyHz - c.speedRpm) < 0.01);
      forward += c.whirl == sim::Whirl::Forward ? 1 : 0;
    }
    QCOMPARE(forward, 2);
  }
};

QTEST_APPLESS_MAIN(ModalAnalysisTest)
#include "ModalAnalysisTest.moc"
