/// Harmonic and time response of finite-element rotors (RotorAssembler) against closed forms,
/// and the reduced basis against the full model on the shipped RK 4 model.
#include "ResponseTestSystems.h"
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/ResponseBasis.h"
#include "sim/RotorAssembler.h"
#include "sim/SpeedControlledRun.h"
#include "sim/TestRotors.h"
#include "sim/TimeResponse.h"
#include "sim/UnbalanceResponse.h"

#include <cmath>
#include <numbers>

using namespace rotortwin;

namespace
{
constexpr double kRpm = std::numbers::pi / 30.0;

double angleDiffDeg(double a, double b)
{
  return std::abs(std::fmod(a - b + 540.0, 360.0) - 180.0);
}

/// A steel annulus disk (density 7810 kg/m^3): m = rho pi w (D^2 - d^2) / 4,
/// Ip = m (D^2 + d^2) / 8, Id = Ip / 2 + m w^2 / 12.
model::Disk annulusDisk(const std::string& name, double z, double width, double bore, double od)
{
  model::Disk d;
  d.name = name;
  d.positionM = z;
  d.massKg = 7810 * std::numbers::pi * width * (od * od - bore * bore) / 4;
  d.polarInertiaKgM2 = d.massKg * (od * od + bore * bore) / 8;
  d.diametralInertiaKgM2 = d.polarInertiaKgM2 / 2 + d.massKg * width * width / 12;
  return d;
}

/// Friswell, Penny, Garvey and Lees, Dynamics of Rotating Machines (2010), Example 5.9.2:
/// 1.5 m steel shaft (E 211 GPa, G 81.2 GPa, 7810 kg/m^3) of 50 mm diameter, disks 70 mm wide
/// of 280 and 350 mm diameter at 0.5 and 1.0 m, bearings at the ends with kx 1 MN/m and
/// ky 0.8 MN/m, undamped; an unbalance of 1e-3 kg m on the first disk, x/y probes at both disks.
model::Rotor friswellExample592()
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
    auto b = test::isotropicBearing(z == 0.0 ? "A" : "B", z, 1e6);
    b.coefficients[0].kyyNPerM = 8e5;
    r.bearings.push_back(b);
  }
  for (double z : { 0.5, 1.0 })
    for (double angle : { 0.0, 90.0 })
    {
      model::Probe p;
      p.name = (angle == 0.0 ? "X" : "Y") + std::to_string(z);
      p.positionM = z;
      p.angleDeg = angle;
      r.probes.push_back(p);
    }
  model::Unbalance u;
  u.name = "1e-3 kg m on disk 1";
  u.positionM = 0.5;
  u.magnitudeKgM = 1e-3;
  r.unbalances.push_back(u);
  return r;
}

/// Largest relative difference |a - b| / |b| over the probes (vector norms) at each speed.
double worstRelative(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b)
{
  double worst = 0;
  for (Eigen::Index i = 0; i < b.rows(); ++i)
    if (b.row(i).norm() > 0)
      worst = std::max(worst, (a.row(i) - b.row(i)).norm() / b.row(i).norm());
  return worst;
}
} // namespace

class RotorResponseTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// Jeffcott rotor unbalance response on the FE model (ResponseTestSystems.h), undamped:
  /// X = (m e / m) r^2 / |1 - r^2| with the disk in phase with the unbalance below the critical
  /// speed (lag 0) and opposite above (lag 180); Y lags X by 90 (forward circular whirl).
  /// Tolerance 1e-4 relative: the neglected shaft mass (4e-5 of the disk's) and bearing
  /// compliance (2e-8) are the only differences. Full and reduced solves alike.
  void jeffcottUnbalanceResponse()
  {
    const auto j = test::jeffcottRotor();
    const sim::RotorAssembler assembler(j.rotor);
    const double wn = std::sqrt(j.stiffnessNPerM / j.massKg);
    for (bool reduced : { false, true })
    {
      sim::UnbalanceResponseOptions o;
      o.refine = false;
      o.reduced = reduced;
      const sim::UnbalanceResponse response(
        assembler, sim::unbalanceLoads(j.rotor), 2.5 * wn / kRpm, o);
      std::vector<double> speeds;
      for (double r : { 0.3, 0.7, 1.4, 2.5 })
        speeds.push_back(r * wn / kRpm);
      const auto sweeps = response.sweep(speeds);
      QCOMPARE(sweeps.size(), std::size_t(1));
      const auto& s = sweeps.front();
      for (Eigen::Index i = 0; i < 4; ++i)
      {
        const double r = s.speedsRpm[static_cast<std::size_t>(i)] * kRpm / wn;
        const double expected = j.unbalanceKgM / j.massKg * r * r / std::abs(1 - r * r);
        RT_COMPARE_REL(s.amplitudeM(i, 0), expected, 1e-4);
        RT_COMPARE_REL(s.amplitudeM(i, 1), expected, 1e-4);
        const double lag = r < 1 ? 0.0 : 180.0;
        QVERIFY2(angleDiffDeg(s.phaseDeg(i, 0), lag) < 1e-3,
                 qPrintable(QString("r %1: phase %2").arg(r).arg(s.phaseDeg(i, 0))));
        QVERIFY(angleDiffDeg(s.phaseDeg(i, 1), lag + 90.0) < 1e-3);
      }
    }
  }

  /// The refined sweep of the (undamped) Jeffcott rotor over a 13-point grid puts its peak at
  /// the critical speed sqrt(k/m) of the closed form within 1e-4 (the tolerance above).
  void jeffcottCriticalSpeedFromPeak()
  {
    const auto j = test::jeffcottRotor();
    const sim::RotorAssembler assembler(j.rotor);
    const double wn = std::sqrt(j.stiffnessNPerM / j.massKg);
    const sim::UnbalanceResponse response(assembler, sim::unbalanceLoads(j.rotor), 3000.0);
    const auto s = response.sweep(sim_speeds(0.0, 3000.0, 13)).front();
    QVERIFY(!s.peaks.empty());
    RT_COMPARE_REL(s.peaks.front().speedRpm * kRpm, wn, 1e-4);
  }

  /// A 2x force fixed along x at mid-span, F cos(2 Omega t): X = F / k / |1 - (2 r)^2|, in
  /// phase below 2 r = 1. Tolerance 1e-4 relative. y responds only through the gyroscopic
  /// coupling of the (nearly massless) shaft's rotations: below 1e-4 of x.
  void jeffcottTwoTimesForce()
  {
    const auto j = test::jeffcottRotor();
    const sim::RotorAssembler assembler(j.rotor);
    const double wn = std::sqrt(j.stiffnessNPerM / j.massKg);
    sim::HarmonicLoad load;
    load.name = "2x";
    load.positionM = 0.25;
    load.pattern = sim::LoadPattern::FixedX;
    load.order = 2;
    load.amplitude = 0.5;
    sim::UnbalanceResponseOptions o;
    o.refine = false;
    const sim::UnbalanceResponse response(assembler, { load }, 0.45 * wn / kRpm, o);
    const auto sweeps = response.sweep({ 0.2 * wn / kRpm, 0.4 * wn / kRpm });
    QCOMPARE(sweeps.size(), std::size_t(1));
    QCOMPARE(sweeps.front().order, 2);
    for (Eigen::Index i = 0; i < 2; ++i)
    {
      const double r = sweeps.front().speedsRpm[static_cast<std::size_t>(i)] * kRpm / wn;
      RT_COMPARE_REL(
        sweeps.front().amplitudeM(i, 0), 0.5 / j.stiffnessNPerM / std::abs(1 - 4 * r * r), 1e-4);
      QVERIFY(angleDiffDeg(sweeps.front().phaseDeg(i, 0), 0.0) < 1e-3);
      QVERIFY2(sweeps.front().amplitudeM(i, 1) < 1e-4 * sweeps.front().amplitudeM(i, 0),
               qPrintable(QString("y/x %1").arg(sweeps.front().amplitudeM(i, 1) /
                                                sweeps.front().amplitudeM(i, 0))));
    }
  }

  /// Shipped RK 4 two-disk model, 0..10,000 rpm at 200 speeds: the reduced basis (automatic
  /// size: 8 modes below 3 x 10,000 rpm plus static corrections at the unbalance and the
  /// bearings) against the full model: amplitude within 2 % wherever the full amplitude
  /// exceeds 1 % of the probe's peak (regression bound; measured 1.05 %, largest near
  /// 10,000 rpm where the response approaches the truncated modes).
  void reducedAgainstFullOnShippedModel()
  {
    const auto rotor = model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
    const sim::RotorAssembler assembler(rotor);
    sim::UnbalanceResponseOptions reducedOptions, fullOptions;
    reducedOptions.refine = fullOptions.refine = false;
    fullOptions.reduced = false;
    const auto loads = sim::unbalanceLoads(rotor);
    const auto speeds = sim_speeds(0.0, 10000.0, 200);
    const auto a = sim::UnbalanceResponse(assembler, loads, 10000.0, reducedOptions).sweep(speeds);
    const auto b = sim::UnbalanceResponse(assembler, loads, 10000.0, fullOptions).sweep(speeds);
    const auto& pa = a.front().probePhasors;
    const auto& pb = b.front().probePhasors;
    double worst = 0;
    for (Eigen::Index j = 0; j < pb.cols(); ++j)
    {
      const double peak = pb.col(j).cwiseAbs().maxCoeff();
      for (Eigen::Index i = 0; i < pb.rows(); ++i)
        if (std::abs(pb(i, j)) > 0.01 * peak)
          worst = std::max(worst, std::abs(pa(i, j) - pb(i, j)) / std::abs(pb(i, j)));
    }
    QVERIFY2(worst < 0.02, qPrintable(QString("reduced vs full: %1").arg(worst)));
  }

  /// Friswell et al. (2010) Example 5.9.2 meshed with 6 elements (28 DOF), the default reduced
  /// unbalance response (8 modes below 3 x the top speed plus static corrections) against the
  /// full model at 300 and 450 rad/s. Before the coupling corrections of ResponseBasis.h and the
  /// residual correction step the default was 0.96 % and 0.33 % off (issue 13: the gyroscopic
  /// forces of the kept modes load the truncated disk-tilt modes); now it must agree within
  /// 1e-4 (measured 2e-11 and 3e-10), and the sweep's estimated truncation error must be below 1e-4
  /// and at least a tenth of the true difference (not an underestimate by more than 10x) unless
  /// both are at the rounding level (1e-12).
  void friswell592ReducedAgreesWithFull()
  {
    const auto rotor = friswellExample592();
    const sim::RotorAssembler assembler(rotor, test::uniformMesh(rotor, 6));
    QCOMPARE(assembler.layout().size(), std::size_t(28));
    for (double omega : { 300.0, 450.0 })
    {
      sim::UnbalanceResponseOptions reducedOptions, fullOptions;
      reducedOptions.refine = fullOptions.refine = false;
      fullOptions.reduced = false;
      const auto loads = sim::unbalanceLoads(rotor);
      const std::vector<double> speeds{ omega / kRpm };
      const sim::UnbalanceResponse reduced(assembler, loads, omega / kRpm, reducedOptions);
      QVERIFY(reduced.basisSize() > 0 && reduced.basisSize() < 28);
      const auto a = reduced.sweep(speeds);
      const auto b =
        sim::UnbalanceResponse(assembler, loads, omega / kRpm, fullOptions).sweep(speeds);
      const double error = worstRelative(a.front().probePhasors, b.front().probePhasors);
      const double estimate = a.front().truncationError;
      qInfo("Friswell 5.9.2 at %g rad/s: basis %d, reduced vs full %.3g, estimate %.3g",
            omega,
            static_cast<int>(reduced.basisSize()),
            error,
            estimate);
      QVERIFY2(error < 1e-4, qPrintable(QString("reduced vs full %1").arg(error)));
      QVERIFY2(estimate < 1e-4 && (estimate >= 0.1 * error || error < 1e-12),
               qPrintable(QString("estimate %1 for error %2").arg(estimate).arg(error)));
      QCOMPARE(b.front().truncationError, 0.0);
    }
  }

  /// The truncation estimate on a basis without coupling corrections (the pre-fix default:
  /// 8 modes plus the load and bearing corrections) on Friswell 5.9.2 at 300 rad/s: the true
  /// error is about 0.94 % there; the estimate must read it within a factor of 2 (measured
  /// agreement to 1 %), so a user is told when a reduced answer is off.
  void truncationEstimateReadsAnUncorrectedBasis()
  {
    const auto rotor = friswellExample592();
    const sim::RotorAssembler assembler(rotor, test::uniformMesh(rotor, 6));
    const double omega = 300.0;
    const sim::ResponseSystem system = sim::ResponseSystem::fromAssembler(assembler);
    const auto forcing =
      sim::assembleForcing(sim::unbalanceLoads(rotor),
                           system.size(),
                           [&](double z, sim::Dof d) { return assembler.dofAt(z, d); });
    const Eigen::MatrixXd rows = sim::probeRows(assembler, nullptr);
    sim::ResponseBasisOptions bo;
    bo.cutoffRadPerS = 3 * omega;
    bo.minModeCount = 8;
    bo.referenceOmegaRadPerS = 0.5 * omega;
    for (const auto& f : forcing)
      for (const Eigen::VectorXcd* v : { &f.constant, &f.perOmegaSquared })
        if (v->norm() > 0)
        {
          bo.correctionLoads.push_back(v->real());
          bo.correctionLoads.push_back(v->imag());
        }
    for (auto& v : sim::bearingCorrectionLoads(assembler))
      bo.correctionLoads.push_back(std::move(v));
    const sim::HarmonicResponseSolver full(system, forcing, rows);
    const sim::HarmonicResponseSolver plain(
      system, forcing, rows, sim::ResponseBasis::compute(system, bo).vectors());
    bo.couplingCorrections = true;
    const sim::HarmonicResponseSolver corrected(
      system, forcing, rows, sim::ResponseBasis::compute(system, bo).vectors());
    const Eigen::VectorXcd exact = full.outputsAt(omega, 1);
    const double plainError = (plain.outputsAt(omega, 1) - exact).norm() / exact.norm();
    const double correctedError = (corrected.outputsAt(omega, 1) - exact).norm() / exact.norm();
    const double plainEstimate = plain.truncationErrorAt(omega, 1);
    qInfo("uncorrected basis: error %.3g, estimate %.3g; corrected: error %.3g, estimate %.3g",
          plainError,
          plainEstimate,
          correctedError,
          corrected.truncationErrorAt(omega, 1));
    QVERIFY2(plainError > 5e-3, qPrintable(QString("uncorrected error %1").arg(plainError)));
    QVERIFY2(plainEstimate > 0.5 * plainError && plainEstimate < 2 * plainError,
             qPrintable(QString("estimate %1 for %2").arg(plainEstimate).arg(plainError)));
    QVERIFY2(correctedError < 1e-4, qPrintable(QString("corrected %1").arg(correctedError)));
    QCOMPARE(full.truncationErrorAt(omega, 1), 0.0);
  }

  /// Both shipped models, the default reduced sweep (0..6000 rpm, 121 points, no refinement)
  /// against the full model: within 1e-4 relative at every speed (probe vector norm; the full
  /// answer is the reference; before: 1.5e-4 on the thesis model at 5150 rpm with the coupling
  /// corrections alone, about 1 % with neither; measured 3.1e-7 and 1.0e-8), and the reported
  /// estimate below 1e-4 and at least a tenth of the worst true difference unless both are at the
  /// rounding level.
  void shippedModelsReducedAgreeWithFull()
  {
    for (const char* name : { "rk4-thesis.rotor.json", "rk4-two-disk.rotor.json" })
    {
      const auto rotor = model::readModelFile(test::modelPath(name));
      const sim::RotorAssembler assembler(rotor);
      sim::UnbalanceResponseOptions reducedOptions, fullOptions;
      reducedOptions.refine = fullOptions.refine = false;
      fullOptions.reduced = false;
      const auto loads = sim::unbalanceLoads(rotor);
      const auto speeds = sim_speeds(0.0, 6000.0, 121);
      const auto a = sim::UnbalanceResponse(assembler, loads, 6000.0, reducedOptions).sweep(speeds);
      const auto b = sim::UnbalanceResponse(assembler, loads, 6000.0, fullOptions).sweep(speeds);
      const double error = worstRelative(a.front().probePhasors, b.front().probePhasors);
      const double estimate = a.front().truncationError;
      qInfo("%s: reduced vs full %.3g, estimate %.3g at %.0f rpm",
            name,
            error,
            estimate,
            a.front().truncationErrorSpeedRpm);
      QVERIFY2(error < 1e-4, qPrintable(QString("%1: reduced vs full %2").arg(name).arg(error)));
      QVERIFY2(estimate < 1e-4 && (estimate >= 0.1 * error || error < 1e-12),
               qPrintable(QString("%1: estimate %2 for %3").arg(name).arg(estimate).arg(error)));
    }
  }

  /// Time response of the shipped two-disk model at 1200 rpm, 0.5 s at 5 kHz from rest: a
  /// 4-mode basis plus static corrections against the full model (exact state space on both):
  /// RMS difference under 1e-2 of the signal RMS (regression bound; measured 1.8e-3).
  void timeResponseReducedAgainstFull()
  {
    const auto rotor = model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
    const sim::RotorAssembler assembler(rotor);
    sim::RotorSimulationOptions o;
    o.speedRpm = 1200;
    o.durationS = 0.5;
    o.sampleRateHz = 5000;
    o.modeCount = 4;
    const auto reduced = sim::simulateUnbalance(assembler, o);
    o.modeCount = 0;
    const auto full = sim::simulateUnbalance(assembler, o);
    QVERIFY(reduced.basisSize >= 4 && reduced.basisSize < full.systemSize);
    QVERIFY(full.traces.values.allFinite() && reduced.traces.values.allFinite());
    const Eigen::MatrixXd d = reduced.traces.values - full.traces.values;
    const double rms = std::sqrt(full.traces.values.squaredNorm() / d.size());
    const double diff = std::sqrt(d.squaredNorm() / d.size());
    qInfo("reduced vs full RMS difference %g of %g", diff, rms);
    QVERIFY2(diff < 1e-2 * rms, qPrintable(QString("rms diff %1 of %2").arg(diff).arg(rms)));
  }

  /// Speed control on the shipped model: the drive train (motor, coupling, shaft torsion from
  /// the assembler) follows a 1200 -> 1300 rpm step with the designed 2 Hz loop; after 3 s the
  /// shaft speed is within 0.5 rpm of the reference (the closed-form response has decayed to
  /// 1e-4 of the step by then) and the probes stay finite.
  void speedControlOnShippedModel()
  {
    const auto rotor = model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
    const auto system = sim::SpeedControlledSystem::fromRotor(rotor);
    QVERIFY(system.driveInertiaKgM2() > rotor.drive->motorInertiaKgM2);
    sim::SpeedControlledRunOptions o;
    o.initialSpeedRadPerS = 1200 * kRpm;
    o.referenceRadPerS = [](double) { return 1300 * kRpm; };
    o.durationS = 3.0;
    o.sampleRateHz = 5000;
    const auto r = sim::runSpeedControlled(system, o);
    QVERIFY(r.probes.values.allFinite());
    const Eigen::Index last = r.probes.timeS.size() - 1;
    QVERIFY2(std::abs(r.shaftSpeedRadPerS[last] / kRpm - 1300) < 0.5,
             qPrintable(QString("final %1 rpm").arg(r.shaftSpeedRadPerS[last] / kRpm)));
  }

private:
  static std::vector<double> sim_speeds(double a, double b, int n)
  {
    std::vector<double> v;
    for (int i = 0; i < n; ++i)
      v.push_back(a + (b - a) * i / (n - 1));
    return v;
  }
};

QTEST_GUILESS_MAIN(RotorResponseTest)
#include "RotorResponseTest.moc"
