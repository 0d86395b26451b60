/// Fault models: the signatures of the thesis digest ("Fault modelling") and closed forms.
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/HarmonicResponse.h"
#include "sim/ProbeReceptance.h"
#include "sim/ResponseSystem.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"
#include "sim/faults/FaultModel.h"

using namespace rotortwin;
using namespace rotortwin::sim;
using namespace rotortwin::sim::faults;

namespace
{
// kPi: rotortwin::kPi (core/Conventions.h, through sim/ProbeReceptance.h).

model::Rotor thesisRotor()
{
  return model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
}

/// Jeffcott rotor: a 0.5 m, 10 mm steel shaft of negligible mass (density 1 kg/m3) on two
/// near-rigid bearings at its ends, a 1 kg disk at mid-span with negligible inertia, one probe
/// pair at the disk. k = 48 E I / L^3 (simply supported beam, centre load).
model::Rotor jeffcott()
{
  model::Rotor r;
  r.name = "Jeffcott";
  r.materials.push_back({ "light steel", 200e9, 200e9 / (2.0 * 1.3), 1.0 });
  r.sections.push_back({ 0.5, 0.01, 0.01, 0.0, 0.0, "light steel" });
  r.disks.push_back({ "disk", 0.25, 1.0, 1e-7, 1e-7, std::nullopt });
  model::BearingCoefficients c;
  c.kxxNPerM = c.kyyNPerM = 1e12;
  r.bearings.push_back({ "A", 0.0, {}, { c } });
  r.bearings.push_back({ "B", 0.5, {}, { c } });
  r.probes.push_back({ "X", 0.25, 0.0 });
  r.probes.push_back({ "Y", 0.25, 90.0 });
  r.maxElementLengthM = 0.025;
  return r;
}
} // namespace

class FaultModelTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void unbalanceIsForwardCircularOnIsotropicBearings()
  {
    // Digest: unbalance gives 1x; on isotropic bearings the orbit is a forward circle, i.e.
    // Y = -i X (y lags x by 90 deg, whirl with the spin). Tolerance: |Y/X| within 1 % of 1,
    // phase within 1 degree (only gyroscopic coupling, which keeps isotropy, remains).
    model::Rotor rotor = thesisRotor();
    for (auto& b : rotor.bearings)
      for (auto& c : b.coefficients)
      {
        c.kyyNPerM = c.kxxNPerM;
        c.cyyNsPerM = c.cxxNsPerM;
      }
    auto fault = std::make_shared<UnbalanceFault>(
      std::vector<model::Unbalance>{ { "a", rotor.disks[0].positionM, 10e-6, 0.0 },
                                     { "b", rotor.disks[2].positionM, 10e-6, 90.0 } });
    const FaultResponse r = faultResponse(rotor, { fault }, 1500.0);
    QCOMPARE(r.orders, std::vector<int>{ 1 });
    for (std::size_t s = 0; s < 3; ++s)
    {
      const std::complex<double> ratio = r.phasors[0](2 * s + 1) / r.phasors[0](2 * s);
      RT_COMPARE_REL(std::abs(ratio), 1.0, 0.01);
      QVERIFY(std::abs(std::arg(ratio) * 180.0 / kPi + 90.0) < 1.0);
    }
  }

  void parallelMisalignmentGives2xAndStaticOffset()
  {
    // Digest: parallel misalignment shows 2x radial, usually with 1x; the orbit is offset from
    // the origin by the static preload. Required: a static offset and a 2x component at every
    // probe, and 2x above 1x (ratios 0.5 and 0.1 of the coupling reaction).
    MisalignmentParameters p;
    p.couplingPositionM = 0.0;
    p.parallelOffsetM = 0.2e-3;
    auto fault = std::make_shared<MisalignmentFault>(p);
    const FaultResponse r = faultResponse(thesisRotor(), { fault }, 1200.0);
    QCOMPARE(r.orders, (std::vector<int>{ 1, 2 }));
    for (std::size_t probe : { 1u, 3u, 5u }) // the y probes (offset along +y, 90 deg)
    {
      QVERIFY(std::abs(r.staticM(static_cast<Eigen::Index>(probe))) > 0.0);
      QVERIFY(r.amplitudeM(probe, 2) > r.amplitudeM(probe, 1));
    }
  }

  void bowOnJeffcottRotorMatchesClosedForm()
  {
    // Nicholas, Gunter and Allaire (1976), undamped Jeffcott rotor with residual bow delta at
    // the disk: r = delta k / (k - m W^2). The bow shape is the shaft's static deflection
    // under a centre load (so that K_s u_b is a force at the disk only). Tolerance 0.5 %
    // (Timoshenko shear and the finite bearing stiffness versus 48 E I / L^3).
    const model::Rotor rotor = jeffcott();
    RotorAssembler a(rotor);
    const Eigen::MatrixXd K = a.at(0.0).K;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(K.rows());
    const auto ix = static_cast<Eigen::Index>(a.dofAt(0.25, Dof::X));
    e(ix) = 1.0;
    Eigen::VectorXd shape = K.fullPivLu().solve(e);
    const double delta = 50e-6;
    shape *= delta / shape(ix);
    auto bow = std::make_shared<BowFault>(shape, 0.0);
    const double I = kPi * std::pow(0.01, 4) / 64.0;
    const double k = 48.0 * 200e9 * I / std::pow(0.5, 3);
    for (double rpm : { 10.0, 600.0, 1200.0, 2400.0 })
    {
      const double w = rpm * kPi / 30.0;
      const FaultResponse r = faultResponse(rotor, { bow }, rpm);
      const std::complex<double> rx = r.phasors[0](0);
      RT_COMPARE_REL(rx.real(), delta * k / (k - 1.0 * w * w), 0.005);
      QVERIFY(std::abs(rx.imag()) < 1e-6 * std::abs(rx.real()));
    }
    // Slow roll: the probe reads the bow itself (within 0.5 %).
    RT_COMPARE_REL(faultResponse(rotor, { bow }, 10.0).amplitudeM(0, 1), delta, 0.005);
  }

  void halfSineBowIsPresentAtSlowRoll()
  {
    // The default half-sine bow of 30 um on the thesis rig: at 60 rpm the station-2 probes read
    // it (30 um sin(pi (z - zA) / (zB - zA)) at the probe), within 5 % (the soft thesis
    // bearings let the shaft move a little).
    // The bearings' rotational stiffness (1000 N m/rad) is removed: it resists the bow's slope
    // at the bearings with moments larger than the bow's own bending moment (EI b (pi/L)^2 =
    // 0.09 N m for 30 um), which would hold the shaft straighter than the bow.
    model::Rotor rotor = thesisRotor();
    for (auto& b : rotor.bearings)
      for (auto& c : b.coefficients)
        c.kRotXNmPerRad = c.kRotYNmPerRad = 0.0;
    const double zA = rotor.bearings[1].positionM, zB = rotor.bearings[0].positionM;
    auto bow = std::make_shared<BowFault>(30e-6, 0.0);
    const FaultResponse r = faultResponse(rotor, { bow }, 60.0);
    RT_COMPARE_REL(r.amplitudeM(2, 1),
                   30e-6 * std::sin(kPi * (rotor.probes[2].positionM - zA) / (zB - zA)),
                   0.05);
  }

  void forceInputMatchesHarmonicSolver()
  {
    // A sin(wt + a) + B sin(2wt + b) at bearing 1 along y equals cosine loads of phase a - 90
    // deg in the response engineer's HarmonicResponseSolver (independent code); 1e-9 relative.
    const model::Rotor rotor = thesisRotor();
    ForceInputParameters p;
    p.positionM = rotor.bearings[0].positionM;
    p.angleDeg = 90.0;
    p.amplitudeN[0] = 31.04;
    p.phaseRad[0] = kPi / 2.0;
    p.amplitudeN[1] = 8.33;
    p.phaseRad[1] = kPi / 2.0;
    model::Rotor noUnb = rotor;
    noUnb.unbalances.clear();
    const FaultResponse r = faultResponse(noUnb, { std::make_shared<ForceInputFault>(p) }, 1200.0);
    RotorAssembler a(noUnb);
    std::vector<HarmonicLoad> loads{
      { "A", p.positionM, LoadQuantity::Force, LoadPattern::FixedY, 1, 31.04, 0.0, 0 },
      { "B", p.positionM, LoadQuantity::Force, LoadPattern::FixedY, 2, 8.33, 0.0, 0 }
    };
    const auto forcing = assembleForcing(loads,
                                         static_cast<Eigen::Index>(a.layout().size()),
                                         [&](double z, Dof d) { return a.dofAt(z, d); });
    HarmonicResponseSolver solver(ResponseSystem::fromAssembler(a), forcing, probeRows(a, nullptr));
    for (int order : { 1, 2 })
    {
      const Eigen::VectorXcd ref = solver.outputsAt(1200.0 * kPi / 30.0, order);
      QVERIFY((r.phasors[static_cast<std::size_t>(order - 1)] - ref).norm() <= 1e-9 * ref.norm());
    }
  }

  void bearingChangeSoftensTheResponse()
  {
    // -50 % stiffness at bearing 1 in x (Nejad et al. 2014 fault case): the x response near
    // that bearing changes, y stays within 1 % (x and y couple only gyroscopically). The thesis
    // bearings are ~30 times stiffer than the shaft, so the change is small but x moves at least
    // ten times more than y.
    auto unb = std::make_shared<UnbalanceFault>(
      std::vector<model::Unbalance>{ { "u", thesisRotor().disks[1].positionM, 30e-6, 0.0 } });
    auto soft = std::make_shared<BearingChangeFault>(0, "x", 0.5);
    const FaultResponse healthy = faultResponse(thesisRotor(), { unb }, 1200.0);
    const FaultResponse faulty = faultResponse(thesisRotor(), { unb, soft }, 1200.0);
    const double dx = test::relativeError(faulty.amplitudeM(0, 1), healthy.amplitudeM(0, 1));
    const double dy = test::relativeError(faulty.amplitudeM(1, 1), healthy.amplitudeM(1, 1));
    QVERIFY2(dx > 1e-3 && dx > 10.0 * dy, qPrintable(QString("dx %1 dy %2").arg(dx).arg(dy)));
    QVERIFY(dy < 0.01);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, BearingChangeFault(0, "z", 0.5));
  }
};

QTEST_GUILESS_MAIN(FaultModelTest)
#include "FaultModelTest.moc"
