/// Fault-force identification (Bachschmid, Pennacchi and Vania 2002) on synthetic measurements.
/// The "measured" vectors are produced by the response engineer's HarmonicResponseSolver on the
/// full shipped RK 4 model (an independent code path from the identifier's receptances), with
/// 2 % complex Gaussian noise per phasor (seeded). Required by the issue: the fault is found at
/// the node where it was applied and its magnitude is within 5 %.
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/HarmonicResponse.h"
#include "sim/ResponseSystem.h"
#include "sim/RotorAssembler.h"
#include "sim/SparseHarmonicSolver.h"
#include "sim/UnbalanceResponse.h"
#include "sim/faults/FaultForceIdentifier.h"

#include <random>

using namespace rotortwin;
using namespace rotortwin::sim;
using namespace rotortwin::sim::faults;

namespace
{
constexpr double kPi = 3.14159265358979323846;

std::vector<HarmonicMeasurement> simulate(const RotorAssembler& assembler,
                                          const std::vector<HarmonicLoad>& loads,
                                          const std::vector<double>& speedsRpm,
                                          double noise,
                                          unsigned seed)
{
  const Eigen::MatrixXd rows = probeRows(assembler, nullptr);
  const auto forcing = assembleForcing(loads,
                                       static_cast<Eigen::Index>(assembler.layout().size()),
                                       [&](double z, Dof d) { return assembler.dofAt(z, d); });
  HarmonicResponseSolver solver(ResponseSystem::fromAssembler(assembler), forcing, rows);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<HarmonicMeasurement> out;
  for (double rpm : speedsRpm)
    for (int order : solver.orders())
    {
      HarmonicMeasurement m;
      m.speedRpm = rpm;
      m.order = order;
      m.probePhasors = solver.outputsAt(rpm * kPi / 30.0, order);
      for (Eigen::Index p = 0; p < m.probePhasors.size(); ++p)
        m.probePhasors(p) *= std::complex<double>(1.0 + noise * gauss(rng), noise * gauss(rng));
      out.push_back(m);
    }
  return out;
}
} // namespace

class FaultForceIdentifierTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void unbalanceFoundAtDisk()
  {
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RotorAssembler assembler(rotor);
    // 20 g mm at 60 deg on disk D1; the shipped nominal unbalance is left out.
    const double zDisk = rotor.disks.front().positionM;
    model::Unbalance u{ "test", zDisk, 20e-6, 60.0 };
    const auto data = simulate(assembler,
                               { HarmonicLoad::fromUnbalance(u) },
                               { 900, 1500, 1800, 2400, 3600, 4800, 6000 },
                               0.02,
                               7);
    FaultForceIdentifier identifier(assembler, data);
    const OrderIdentification id = identifier.leastSquares(1, EquivalentLoad::Unbalance);
    const CandidateFit& best = id.bestFit();
    QCOMPARE(id.candidates.size(), assembler.layout().nodeCount);
    // Position: exactly the node the unbalance was applied at (10 mm mesh). The speeds span the
    // first modes up to 6000 rpm: with speeds below the second critical only, 2 % noise moved
    // the minimum to the adjacent node (mode shapes too smooth to tell 10 mm apart).
    qInfo("best node z = %.4f m (disk at %.4f m), residual %.4g",
          best.positionM,
          zDisk,
          best.relativeResidual);
    QCOMPARE(best.positionM, zDisk);
    // Magnitude within 5 % (the requirement), phase within 5 degrees.
    RT_COMPARE_REL(std::abs(best.parameters(0)), 20e-6, 0.05);
    double phase = std::arg(best.parameters(0)) * 180.0 / kPi;
    QVERIFY2(std::abs(phase - 60.0) < 5.0, qPrintable(QString::number(phase)));
    // The residual map has its minimum there and is clearly higher far away (at the coupling
    // end) - the map is informative, not flat.
    QVERIFY(id.candidates.front().relativeResidual > 3.0 * best.relativeResidual);
    QVERIFY(id.describeBest().find("g mm") != std::string::npos);
  }

  void coupling2xForceFound()
  {
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RotorAssembler assembler(rotor);
    // A 2x reaction at the coupling end (z = 0): Fx 1.5 N at phase 20 deg, Fy 2.0 N at 110 deg,
    // fixed directions, constant over speed (parallel misalignment, Sekhar and Prabhu 1995).
    HarmonicLoad fx{ "fx", 0.0, LoadQuantity::Force, LoadPattern::FixedX, 2, 1.5, 20.0, 0 };
    HarmonicLoad fy{ "fy", 0.0, LoadQuantity::Force, LoadPattern::FixedY, 2, 2.0, 110.0, 0 };
    const auto data = simulate(assembler, { fx, fy }, { 500, 700, 900, 1100, 1300 }, 0.02, 11);
    FaultForceIdentifier identifier(assembler, data);
    QCOMPARE(identifier.orders(), std::vector<int>{ 2 });
    const OrderIdentification id = identifier.leastSquares(2, EquivalentLoad::Force);
    const CandidateFit& best = id.bestFit();
    QCOMPARE(best.positionM, 0.0);
    RT_COMPARE_REL(std::abs(best.parameters(0)), 1.5, 0.05);
    RT_COMPARE_REL(std::abs(best.parameters(1)), 2.0, 0.05);
  }

  void monteCarloBaselineIsNoBetterThanLeastSquares()
  {
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RotorAssembler assembler(rotor);
    const double zB2 = rotor.bearings[1].positionM;
    HarmonicLoad fy{ "fy", zB2, LoadQuantity::Force, LoadPattern::FixedY, 1, 5.0, 90.0, 0 };
    const auto data = simulate(assembler, { fy }, { 1200 }, 0.0, 1);
    FaultForceIdentifier identifier(assembler, data);
    MonteCarloSearchOptions mc;
    mc.samplesPerNode = 3000;
    mc.seed = 3;
    const std::vector<std::size_t> bearings{ assembler.nodeAt(zB2),
                                             assembler.nodeAt(rotor.bearings[0].positionM) };
    const auto ls = identifier.leastSquares(1, EquivalentLoad::Force, bearings);
    const auto rs = identifier.monteCarlo(1, EquivalentLoad::Force, mc, bearings);
    // Least squares is the optimum of the same residual: exact data gives ~0 at the true node.
    QCOMPARE(ls.bestFit().positionM, zB2);
    QVERIFY(ls.bestFit().relativeResidual < 1e-8);
    QVERIFY(rs.bestFit().relativeResidual >= ls.bestFit().relativeResidual);
    QCOMPARE(rs.evaluations, std::size_t(6000));
    // A second run with the same seed is identical (reproducible baseline).
    const auto rs2 = identifier.monteCarlo(1, EquivalentLoad::Force, mc, bearings);
    QCOMPARE(rs2.bestFit().relativeResidual, rs.bestFit().relativeResidual);
  }

  void sparseReceptancesAgreeWithDense()
  {
    // The default receptances (one sparse LU of Z^T per speed and order) against the dense LU
    // reference, on 1x and 2x data at five speeds: same linear systems, so the receptances
    // agree to round-off times the condition of Z (1e-9 of the largest entry; measured up to
    // 1.9e-10 at 2x near the second mode) and so do the fits (1e-8 relative).
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RotorAssembler assembler(rotor);
    model::Unbalance u{ "test", rotor.disks[1].positionM, 20e-6, 60.0 };
    HarmonicLoad fx{ "fx", 0.0, LoadQuantity::Force, LoadPattern::FixedX, 2, 1.5, 20.0, 0 };
    const auto data = simulate(
      assembler, { HarmonicLoad::fromUnbalance(u), fx }, { 900, 1200, 1500, 1800, 2400 }, 0.02, 3);
    const FaultForceIdentifier sparse(assembler, data, ReceptanceSolver::Sparse);
    const FaultForceIdentifier dense(assembler, data, ReceptanceSolver::Dense);
    for (std::size_t k = 0; k < data.size(); ++k)
    {
      const double scale = dense.receptance(k).cwiseAbs().maxCoeff();
      QVERIFY((sparse.receptance(k) - dense.receptance(k)).cwiseAbs().maxCoeff() < 1e-9 * scale);
    }
    for (int order : { 1, 2 })
    {
      const auto load = FaultForceIdentifier::defaultLoadFor(order);
      const auto a = sparse.leastSquares(order, load);
      const auto b = dense.leastSquares(order, load);
      QCOMPARE(a.bestFit().node, b.bestFit().node);
      for (std::size_t c = 0; c < a.candidates.size(); ++c)
        RT_COMPARE_REL(a.candidates[c].relativeResidual, b.candidates[c].relativeResidual, 1e-8);
      for (Eigen::Index k = 0; k < a.bestFit().parameters.size(); ++k)
        QVERIFY(std::abs(a.bestFit().parameters(k) - b.bestFit().parameters(k)) <
                1e-8 * std::abs(b.bestFit().parameters(k)));
    }
  }

  void fDistributionTail()
  {
    // d1 = 2 has the closed form P(F > f) = (1 + 2 f / d2)^(-d2 / 2); tolerance 1e-12.
    for (double f : { 0.3, 1.0, 4.0, 12.0 })
      for (double d2 : { 4.0, 17.0, 80.0 })
        RT_COMPARE_REL(
          fDistributionUpperTail(f, 2.0, d2), std::pow(1.0 + 2.0 * f / d2, -d2 / 2.0), 1e-12);
    // Published critical values (Abramowitz and Stegun, table 26.9): F(4, 10) upper 5 % point
    // 3.48, F(5, 20) upper 1 % point 4.10 (table values are rounded to 3 digits, hence 2 % on
    // the tail probability).
    RT_COMPARE_REL(fDistributionUpperTail(3.48, 4.0, 10.0), 0.05, 0.02);
    RT_COMPARE_REL(fDistributionUpperTail(4.10, 5.0, 20.0), 0.01, 0.02);
    QCOMPARE(fDistributionUpperTail(0.0, 3.0, 5.0), 1.0);
  }

  void twoUnbalancesFoundTogether()
  {
    // Two unbalances on two disks, 20 g mm at 60 deg on D1 and 15 g mm at 200 deg on D3, 2 %
    // complex noise per phasor, speeds to 6000 rpm (as in unbalanceFoundAtDisk). The pair search
    // (relative weighting, see FaultForceIdentifier.h) must put them at exactly the two disk
    // nodes with magnitudes within 5 % (the tolerance) and phases within 5 deg, and the
    // F-test must call for the second fault. A single unbalance with the same noise must not
    // get a second one. (Checked over seeds 1..10 at 1 % and 2 % noise while writing this: all
    // 20 exact and within 1.5 %; unweighted least squares put 6 of 10 at 2 % one node off.)
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RotorAssembler assembler(rotor);
    const double z1 = rotor.disks[0].positionM, z3 = rotor.disks[2].positionM;
    model::Unbalance u1{ "u1", z1, 20e-6, 60.0 }, u3{ "u3", z3, 15e-6, 200.0 };
    const std::vector<double> speeds{ 900, 1500, 1800, 2400, 3600, 4800, 6000 };
    const auto data = simulate(assembler,
                               { HarmonicLoad::fromUnbalance(u1), HarmonicLoad::fromUnbalance(u3) },
                               speeds,
                               0.02,
                               7);
    const FaultForceIdentifier identifier(assembler, data);
    const TwoFaultIdentification two = identifier.twoFaults(1, EquivalentLoad::Unbalance);
    qInfo("%s", two.describe().c_str());
    const std::size_t nn = assembler.layout().nodeCount;
    QCOMPARE(two.pairsTried, nn * (nn - 1) / 2);
    QVERIFY(two.secondFaultNeeded);
    QCOMPARE(two.bestPair.positionAM, z1);
    QCOMPARE(two.bestPair.positionBM, z3);
    RT_COMPARE_REL(std::abs(two.bestPair.parametersA(0)), 20e-6, 0.05);
    RT_COMPARE_REL(std::abs(two.bestPair.parametersB(0)), 15e-6, 0.05);
    auto phaseDeg = [](std::complex<double> c)
    {
      double d = std::arg(c) * 180.0 / kPi;
      return d < 0 ? d + 360.0 : d;
    };
    QVERIFY(std::abs(phaseDeg(two.bestPair.parametersA(0)) - 60.0) < 5.0);
    QVERIFY(std::abs(phaseDeg(two.bestPair.parametersB(0)) - 200.0) < 5.0);
    // One fault explains the two badly: its residual is well above the pair's.
    QVERIFY(two.single.bestFit().relativeResidual > 3.0 * two.bestPair.relativeResidual);

    const auto single = simulate(assembler, { HarmonicLoad::fromUnbalance(u1) }, speeds, 0.02, 7);
    const TwoFaultIdentification one =
      FaultForceIdentifier(assembler, single).twoFaults(1, EquivalentLoad::Unbalance);
    qInfo("%s", one.describe().c_str());
    QVERIFY(!one.secondFaultNeeded);
    QCOMPARE(one.single.bestFit().positionM, z1);
  }

  void unbalanceAndCouplingForceTogether()
  {
    // An unbalance on D2 (25 g mm at 30 deg) and a 2x coupling force at z = 0 (Fx 1.5 N at
    // 20 deg, Fy 2.0 N at 110 deg) in one data set with 2 % noise: each order is its own
    // problem, each found at its position within 5 %, and the 1x needs no second fault.
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RotorAssembler assembler(rotor);
    const double z2 = rotor.disks[1].positionM;
    model::Unbalance u{ "u", z2, 25e-6, 30.0 };
    HarmonicLoad fx{ "fx", 0.0, LoadQuantity::Force, LoadPattern::FixedX, 2, 1.5, 20.0, 0 };
    HarmonicLoad fy{ "fy", 0.0, LoadQuantity::Force, LoadPattern::FixedY, 2, 2.0, 110.0, 0 };
    const auto data = simulate(assembler,
                               { HarmonicLoad::fromUnbalance(u), fx, fy },
                               { 500, 700, 900, 1100, 1300, 2400, 3600, 4800, 6000 },
                               0.02,
                               13);
    const FaultForceIdentifier identifier(assembler, data);
    const auto one = identifier.twoFaults(1, EquivalentLoad::Unbalance);
    qInfo("%s", one.describe(true).c_str());
    QVERIFY(!one.secondFaultNeeded);
    QCOMPARE(one.single.bestFit().positionM, z2);
    RT_COMPARE_REL(std::abs(one.single.bestFit().parameters(0)), 25e-6, 0.05);
    const auto two = identifier.twoFaults(2, EquivalentLoad::Force);
    qInfo("%s", two.describe(true).c_str());
    QVERIFY(!two.secondFaultNeeded);
    QCOMPARE(two.single.bestFit().positionM, 0.0);
    RT_COMPARE_REL(std::abs(two.single.bestFit().parameters(0)), 1.5, 0.05);
    RT_COMPARE_REL(std::abs(two.single.bestFit().parameters(1)), 2.0, 0.05);
  }

  void sparseSolverRefusesSingularSystem()
  {
    // The thesis shaft without bearings is free-free: K has rigid-body modes, so the static
    // Z = K is singular and Z at 1x at zero speed too; the sparse path must refuse both with a
    // clear error, as the dense path does, instead of returning a meaningless response.
    model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    rotor.bearings.clear();
    RotorAssembler assembler(rotor);
    const SparseSystem system = SparseSystem::fromDense(assembler.at(0.0));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, SparseHarmonicFactorization(system, 0.0, 0));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, SparseHarmonicFactorization(system, 0.0, 1));
    // With the bearings the same call succeeds.
    const model::Rotor full = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RotorAssembler supported(full);
    SparseHarmonicFactorization(SparseSystem::fromDense(supported.at(0.0)), 0.0, 0);
  }

  void badInputIsRejected()
  {
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RotorAssembler assembler(rotor);
    HarmonicMeasurement m;
    m.speedRpm = 1200;
    m.probePhasors = Eigen::VectorXcd::Zero(3); // model has 6 probes
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, FaultForceIdentifier(assembler, { m }));
    m.probePhasors = Eigen::VectorXcd::Constant(6, std::complex<double>(NAN, 0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, FaultForceIdentifier(assembler, { m }));
  }
};

QTEST_GUILESS_MAIN(FaultForceIdentifierTest)
#include "FaultForceIdentifierTest.moc"
