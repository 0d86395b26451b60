/// The damping a real rig has (model/Rotor.h, docs/model-format.md "Damping"), each kind on a
/// Jeffcott rotor against its closed form.
///
/// The Jeffcott rotor: a 0.5 m, 10 mm steel shaft of negligible mass (density 1 kg/m3), a 1 kg
/// disk of negligible inertia at mid-span, rigid supports (1e10 N/m, 3e5 times the shaft's
/// 48 EI / L^3 = 2.4e4 N/m), probe X at the disk. Its one lateral mode per direction has
/// omega_n^2 = k / m; omega_n is taken from the model's own undamped modal analysis (the closed
/// forms below are statements about damping, not about the stiffness). Unbalance m e at the
/// disk, x'' forced by m e Omega^2 e^{i Omega t}.
///
/// Closed forms (one mass, k, and damping in the complex whirl coordinate z = x + i y):
///  Rayleigh (fixed frame, C = alpha M + beta K on the shaft): the shaft's damping condensed
///    to the disk is c = beta k (the shaft is massless, so its inner DOFs follow statically and
///    beta K condenses like K), hence zeta = beta omega_n / 2; at Omega = omega_n the unbalance
///    response m e Omega^2 / (k - m Omega^2 + i Omega c) has |X| = m e omega_n / c. The
///    mass-proportional part alone on a uniform shaft without disk: every mode of the
///    proportionally damped system has zeta_r = alpha / (2 omega_r).
///  Rotating (internal) damping c_i with fixed-frame damping c_n at the disk:
///    m z'' + (c_n + c_i) z' + (k - i Omega c_i) z = 0 (Friswell et al., Dynamics of Rotating
///    Machines, 2010, sec. 3.? rotating damping; Genta, Dynamics of Rotating Systems, 2005).
///    With z = e^{i w t} at the onset: real part w = omega_n, imaginary part
///    (c_n + c_i) omega_n = Omega c_i, so the forward mode is unstable above
///    Omega_s = omega_n (1 + c_n / c_i). For synchronous forward whirl (w = Omega) the rotating
///    damper sees no motion: |X| at Omega = omega_n is m e omega_n / c_n, whatever c_i.
///    The loss factor eta at f_eta = omega_n / 2 pi gives c_i = eta k / omega_n = eta m omega_n.
///  Modal damping ratio zeta_m: each undamped mode gets 2 zeta_m omega_r; the modal analysis
///    finds zeta = zeta_m and the response at omega_n is magnified 1 / (2 zeta_m) above the
///    static m e / m: |X| = (m e / m) / (2 zeta_m).
/// Tolerances: 1e-3 relative (the shaft's 1 kg/m3 density, the finite support stiffness and
/// the 1e-7 kg m2 disk inertia perturb the one-mass closed forms by less than 1e-4).
#include "TestSupport.h"

#include "sim/HarmonicLoad.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"

#include "model/ModelFile.h"

#include <cmath>
#include <numbers>

using namespace rotortwin;

namespace
{
constexpr double kPi = std::numbers::pi;
constexpr double kDiskKg = 1.0;
constexpr double kUnbalanceKgM = 1e-4;

model::Rotor jeffcott()
{
  model::Rotor r;
  r.name = "Jeffcott";
  r.materials.push_back({ "light steel", 200e9, 200e9 / 2.6, 1.0 });
  r.sections.push_back({ 0.5, 0.01, 0.01, 0.0, 0.0, "light steel" });
  r.disks.push_back({ "disk", 0.25, kDiskKg, 1e-7, 1e-7, std::nullopt });
  model::BearingCoefficients c;
  c.kxxNPerM = c.kyyNPerM = 1e10;
  r.bearings.push_back({ "A", 0.0, {}, { c } });
  r.bearings.push_back({ "B", 0.5, {}, { c } });
  r.probes.push_back({ "X", 0.25, 0.0 });
  r.unbalances.push_back({ "u", 0.25, kUnbalanceKgM, 0.0 });
  r.maxElementLengthM = 0.025;
  return r;
}

/// The lowest forward mode at a speed (full solver); at standstill, where the modes are
/// planar, the lowest mode.
sim::ComplexMode firstForward(const model::Rotor& rotor, double speedRpm)
{
  const sim::RotorAssembler a(rotor);
  const sim::ModalAnalysis modal(a, sim::ModalSolver::Full);
  // Stiffness-proportional damping makes the high shaft modes (zeta = beta w / 2 >> 1)
  // overdamped; their nearly real eigenvalue pairs come out with damped frequencies near zero
  // and zeta near 1. The disk's mode is the lightly damped one (zeta < 0.5 in every case here).
  for (const auto& m : modal.modesAt(speedRpm, 0, true))
    if (!m.overdamped && std::abs(m.dampingRatio) < 0.5 &&
        (speedRpm == 0.0 || m.whirl == sim::Whirl::Forward))
      return m;
  throw std::runtime_error("no forward mode");
}

/// The undamped natural frequency of the Jeffcott rotor [rad/s].
double omegaN()
{
  return 2 * kPi * firstForward(jeffcott(), 0.0).naturalFrequencyHz;
}

/// |X| at the disk probe at one speed, from the unbalance response (full or reduced).
double amplitudeAt(const model::Rotor& rotor, double omegaRadPerS, bool reduced)
{
  const sim::RotorAssembler a(rotor);
  sim::UnbalanceResponseOptions o;
  o.refine = false;
  o.reduced = reduced;
  o.resonanceHints = false;
  const double rpm = omegaRadPerS * 30 / kPi;
  const sim::UnbalanceResponse response(a, sim::unbalanceLoads(rotor), 1.2 * rpm, o);
  const auto sweeps = response.sweep({ rpm });
  return sweeps.front().amplitudeM(0, 0);
}
} // namespace

class DampingModelsTest : public QObject
{
  Q_OBJECT

private slots:
  void rayleighStiffnessProportional()
  {
    const double wn = omegaN();
    model::Rotor r = jeffcott();
    const double beta = 2e-4; // s: zeta = beta wn / 2, about 0.0068 for wn ~ 68 rad/s
    r.materials[0].rayleighBetaS = beta;
    const sim::ComplexMode m = firstForward(r, 0.0);
    RT_COMPARE_REL(m.dampingRatio, beta * wn / 2, 1e-3);
    const double c = beta * kDiskKg * wn * wn; // c = beta k, k = m wn^2
    for (bool reduced : { false, true })
      RT_COMPARE_REL(amplitudeAt(r, wn, reduced), kUnbalanceKgM * wn / c, 1e-3);
  }

  void rayleighMassProportional()
  {
    // Uniform steel shaft (7850 kg/m3) on rigid supports, no disk: zeta_r = alpha / (2 w_r).
    model::Rotor r = jeffcott();
    r.disks.clear();
    r.unbalances.clear();
    r.materials[0].densityKgPerM3 = 7850;
    const double alpha = 3.0; // 1/s
    r.materials[0].rayleighAlphaPerS = alpha;
    const sim::RotorAssembler a(r);
    const sim::ModalAnalysis modal(a, sim::ModalSolver::Full);
    int checked = 0;
    for (const auto& m : modal.modesAt(0.0, 6, false))
    {
      RT_COMPARE_REL(m.dampingRatio, alpha / (2 * 2 * kPi * m.naturalFrequencyHz), 1e-3);
      ++checked;
    }
    QVERIFY(checked >= 4);
  }

  void rotatingDampingOnsetOfInstability()
  {
    const double wn = omegaN();
    const double eta = 0.02;
    const double ci = eta * kDiskKg * wn; // eta k / wn with f_eta = wn / 2 pi
    const double cn = 0.5 * ci;           // Omega_s = 1.5 wn
    model::Rotor r = jeffcott();
    r.materials[0].lossFactor = eta;
    r.materials[0].lossFactorFrequencyHz = wn / (2 * kPi);
    model::BearingCoefficients damper;
    damper.cxxNsPerM = damper.cyyNsPerM = cn;
    r.bearings.push_back({ "fixed damper at the disk", 0.25, {}, { damper } });
    QVERIFY(model::validate(r).empty());

    const double expected = wn * (1 + cn / ci);
    // The forward mode's damping ratio at standstill is (c_n + c_i) / (2 m wn), falls with
    // speed and crosses zero at Omega_s; find the crossing by bisection on the model.
    RT_COMPARE_REL(firstForward(r, 0.0).dampingRatio, (cn + ci) / (2 * kDiskKg * wn), 1e-3);
    QVERIFY(firstForward(r, 0.95 * expected * 30 / kPi).dampingRatio > 0);
    QVERIFY(firstForward(r, 1.05 * expected * 30 / kPi).dampingRatio < 0);
    double lo = 0.9 * expected, hi = 1.1 * expected;
    for (int i = 0; i < 40; ++i)
    {
      const double mid = 0.5 * (lo + hi);
      (firstForward(r, mid * 30 / kPi).dampingRatio > 0 ? lo : hi) = mid;
    }
    RT_COMPARE_REL(0.5 * (lo + hi), expected, 1e-3);

    // Synchronous forward whirl: the rotating damper does not act, |X| = m e wn / c_n.
    for (bool reduced : { false, true })
      RT_COMPARE_REL(amplitudeAt(r, wn, reduced), kUnbalanceKgM * wn / cn, 1e-3);

    // The model file keeps the loss factor and its frequency.
    const model::Rotor back = model::readModelJson(model::writeModelJson(r), "r.json");
    QCOMPARE(back.materials[0].lossFactor, eta);
    QCOMPARE(back.materials[0].lossFactorFrequencyHz, wn / (2 * kPi));
  }

  void modalDampingRatio()
  {
    const double wn = omegaN();
    model::Rotor r = jeffcott();
    const double zeta = 0.04;
    r.modalDampingRatio = zeta;
    RT_COMPARE_REL(firstForward(r, 0.0).dampingRatio, zeta, 1e-3);
    // 1 / (2 zeta) magnification of the static m e / m at resonance
    for (bool reduced : { false, true })
      RT_COMPARE_REL(amplitudeAt(r, wn, reduced), kUnbalanceKgM / kDiskKg / (2 * zeta), 1e-3);
    const model::Rotor back = model::readModelJson(model::writeModelJson(r), "r.json");
    QCOMPARE(back.modalDampingRatio, zeta);
  }

  void badDampingValuesNameTheField()
  {
    model::Rotor r = jeffcott();
    r.modalDampingRatio = 1.5;
    r.materials[0].lossFactor = 0.01; // without its frequency
    r.materials[0].rayleighBetaS = -1;
    std::string all;
    for (const auto& issue : model::validate(r))
      all += issue.jsonPath + ": " + issue.message + "\n";
    QVERIFY2(all.find("/modal_damping_ratio: 1.5 is not a damping ratio") != std::string::npos,
             all.c_str());
    QVERIFY2(all.find("/materials/0/loss_factor_frequency_hz") != std::string::npos, all.c_str());
    QVERIFY2(all.find("/materials/0/rayleigh_beta_s: -1 s must not be negative") !=
               std::string::npos,
             all.c_str());
  }
};

QTEST_APPLESS_MAIN(DampingModelsTest)
#include "DampingModelsTest.moc"
