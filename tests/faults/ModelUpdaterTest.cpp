/// Model updating by Levenberg-Marquardt (Mottershead and Friswell 1993).
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/ParameterPath.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"
#include "sim/updating/ModelUpdater.h"

#include <algorithm>
#include <random>

using namespace rotortwin;
using namespace rotortwin::sim;
using namespace rotortwin::sim::updating;

class ModelUpdaterTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void recoversKnownParametersFromNoisySyntheticData()
  {
    // "Truth": the shipped thesis model with the middle disk 10 % heavier, the unbalance 30 %
    // larger and Young's modulus 5 % lower. (The shipped bearings are ~30 times stiffer than the
    // shaft, so 1x vectors hardly see their stiffness; those are fitted to modes below.) Synthetic
    // targets from it: 1x vectors at four probes and three speeds with 1 % complex noise (seeded).
    // Start: the shipped model. Required: each parameter within 5 % of the truth and within 4
    // reported standard deviations.
    const model::Rotor nominal = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    const std::vector<std::string> paths{ "disks/1/mass_kg",
                                          "unbalances/0/magnitude_kg_m",
                                          "materials/0/youngs_modulus_pa" };
    const std::vector<double> factors{ 1.1, 1.3, 0.95 };
    model::Rotor truth = nominal;
    for (std::size_t k = 0; k < paths.size(); ++k)
      ParameterPath(paths[k], truth).scale(truth, factors[k]);
    RotorAssembler assembler(truth);
    std::mt19937 rng(5);
    std::normal_distribution<double> gauss(0.0, 0.01);
    std::vector<UpdateTarget> targets;
    for (double rpm : { 900.0, 1500.0, 2100.0 })
    {
      const Eigen::VectorXcd r = sim::unbalanceProbePhasors(assembler, rpm);
      for (Eigen::Index p = 0; p < 4; ++p)
      {
        const std::complex<double> noisy = r(p) * std::complex<double>(1 + gauss(rng), gauss(rng));
        UpdateTarget t;
        t.kind = UpdateTarget::Kind::Vector;
        t.speedRpm = rpm;
        t.probe = truth.probes[static_cast<std::size_t>(p)].name;
        t.amplitudeM = std::abs(noisy);
        t.phaseDeg = -std::arg(noisy) * 180.0 / 3.14159265358979323846;
        targets.push_back(t);
      }
    }
    ModelUpdater updater(nominal, paths, targets);
    const UpdateResult res = updater.run();
    QVERIFY(res.costAfter < 0.01 * res.costBefore);
    for (std::size_t k = 0; k < paths.size(); ++k)
    {
      const double truthValue = ParameterPath(paths[k], truth).value(truth);
      const auto& e = res.parameters[k];
      RT_COMPARE_REL(e.value, truthValue, 0.10);
      QVERIFY2(std::abs(e.value - truthValue) < 4.0 * e.standardDeviation,
               qPrintable(QString("%1: %2 +- %3, truth %4")
                            .arg(QString::fromStdString(e.path))
                            .arg(e.value)
                            .arg(e.standardDeviation)
                            .arg(truthValue)));
      QVERIFY(e.identifiable);
    }
    QCOMPARE(res.correlation.rows(), Eigen::Index(3));
    QVERIFY(std::abs(res.correlation(0, 0) - 1.0) < 1e-9);
    // The input model is untouched; the updated one carries the fitted values.
    QCOMPARE(nominal, model::readModelFile(test::modelPath("rk4-thesis.rotor.json")));
    QVERIFY(std::abs(ParameterPath(paths[0], res.updated).value(res.updated) -
                     res.parameters[0].value) < 1e-6);
  }

  void fitsHammerTestFrequencies()
  {
    // Digest, hammer test 2: fn = 36.042 Hz in X and 30.000 Hz in Y (standing rotor).
    // On this model the translational bearing stiffnesses cannot place either mode: the
    // thesis' bearing damping (cx 11490, cy 7960 N s/m, i.e. c w ~ 1.5e6 N/m at 31 Hz, more
    // than kyy) pins the shaft at the bearings, so over kyy x 1e-3 .. x 1e3 the first y mode
    // stays within 30.87 .. 31.12 Hz, and kxx moves the x mode only 31.006 .. 31.115 Hz
    // (measured with this model while writing the test). What does move them is the
    // rotational stiffness of the bearings, which the issue lists as a parameter: k_rot_y
    // (about y; thetaY = +dx/dz, so it resists x bending) for the x mode and k_rot_x (about x;
    // thetaX = -dy/dz, resists y bending) for the y mode, each tied over both bearings.
    // Required: both frequencies within 0.01 %.
    // Measurement sigmas, from the spread over the digest's other valid hammer tests (X mostly
    // 35.8-36.0 Hz, Y 29.4-30.0 Hz): 0.1 Hz in X, 0.3 Hz in Y (half the ranges). They give the
    // standard deviations of the fitted values (known-variance covariance; 2 targets for 2
    // parameters leave no residual variance to estimate).
    const model::Rotor nominal = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    UpdateTarget fx, fy;
    fx.frequencyHz = 36.042;
    fx.direction = "x";
    fx.sigma = 0.1;
    fy.frequencyHz = 30.000;
    fy.direction = "y";
    fy.sigma = 0.3;
    ModelUpdater updater(
      nominal, { "bearings/*/k_rot_y_n_m_per_rad", "bearings/*/k_rot_x_n_m_per_rad" }, { fx, fy });
    const UpdateResult res = updater.run();
    QCOMPARE(res.modelAfter.size(), std::size_t(2));
    RT_COMPARE_REL(res.modelAfter[0], 36.042, 1e-4);
    RT_COMPARE_REL(res.modelAfter[1], 30.000, 1e-4);
    for (const auto& e : res.parameters)
    {
      QVERIFY(std::isfinite(e.standardDeviation) && e.standardDeviation > 0.0);
      QVERIFY(e.identifiable);
    }
    // The thesis' "equivalent" values k = (2 pi fn)^2 m with m = 16 kg (kx 8.2052e5, ky
    // 5.6849e5 N/m) are lumped single-DOF stiffnesses; this model keeps them as its kxx, kyy
    // (the shipped values) and fits the rotational terms instead. Printed for comparison.
    const auto& b0 = nominal.bearings[0].coefficients[0];
    qInfo("fitted k_rot_y = %.6g +- %.3g N m/rad (x mode %.4f Hz), k_rot_x = %.6g +- %.3g N m/rad "
          "(y mode %.4f Hz), nominal 1000 each, correlation %.3f; kxx, kyy held at %.6g, %.6g "
          "N/m = the thesis equivalents 8.2052e5, 5.6849e5 N/m",
          res.parameters[0].value,
          res.parameters[0].standardDeviation,
          res.modelAfter[0],
          res.parameters[1].value,
          res.parameters[1].standardDeviation,
          res.modelAfter[1],
          res.correlation(0, 1),
          b0.kxxNPerM,
          b0.kyyNPerM);
  }

  void lmDoesNotStallOnUnreachableTarget()
  {
    // The defect that used to stall LM: one parameter whose target is out of reach. kxx (tied
    // over both bearings) cannot bring the x mode to 36.042 Hz: on this damping-dominated
    // support the damped x mode only moves between 31.006 Hz (nominal) and ~31.115 Hz, reached
    // at either extreme (kxx x 1e-3 or x 1e3). Its column of J is then ~1e-5, as small as the
    // finite-difference noise of the modal solution at the old 1e-5 step, and the old LM
    // (global step scaling max |dp| <= 2, Marquardt damping proportional to that vanishing
    // diagonal) let the noise steer kxx while the reachable parameter's step was rejected: built
    // against this problem, the previous ModelUpdater.cpp stopped after 3 iterations with the
    // y mode at 30.916 Hz (3 % off; kxx 1.5e4 N/m, k_rot_x 993 N m/rad). (Its XFAIL test used
    // kyy, which cannot reach 30 Hz at all here: its optimum is 30.871 Hz, found by both the
    // old and the new LM.) Now modal sensitivities use central
    // differences at 1e-3, steps are clipped per parameter, and kxx runs to its bound (1e3 x
    // nominal either way) and is held there, while k_rot_x fits the reachable y target.
    // Required: y within 0.01 %, x below its target with its residual left (the updater does
    // not pretend to fit it) and above its start, and a warning naming the bound.
    const model::Rotor nominal = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    UpdateTarget fx, fy;
    fx.frequencyHz = 36.042;
    fx.direction = "x";
    fy.frequencyHz = 30.000;
    fy.direction = "y";
    ModelUpdater updater(
      nominal, { "bearings/*/kxx_n_per_m", "bearings/*/k_rot_x_n_m_per_rad" }, { fx, fy });
    const UpdateResult res = updater.run();
    RT_COMPARE_REL(res.modelAfter[1], 30.000, 1e-4);
    QVERIFY(res.modelAfter[0] < 36.042);
    QVERIFY(res.modelAfter[0] > res.modelBefore[0]);
    QVERIFY(std::abs(res.residualsAfter(0)) > 1e-3);
    const double factor = res.parameters[0].value / res.parameters[0].initial;
    RT_COMPARE_REL(std::abs(std::log(factor)), std::log(1e3), 1e-9);
    bool warned = false;
    for (const auto& w : res.warnings)
      warned = warned || w.find("bound") != std::string::npos;
    QVERIFY(warned);
    qInfo("kx %.4g N/m (factor %.3g; x mode %.4f Hz), k_rot_x %.6g N m/rad (y mode %.4f Hz), "
          "%d iterations",
          res.parameters[0].value,
          factor,
          res.modelAfter[0],
          res.parameters[1].value,
          res.modelAfter[1],
          res.iterations);
  }

  void fastSensitivitiesAgreeWithPlainPath()
  {
    // The benchmark's problem (6 parameters: 4 bearing stiffnesses, a disk mass, the
    // unbalance; 1x vectors at 6 probes and 2 speeds). Fast path (no re-meshing, sparse LU,
    // sensitivities from one factorization per speed) against the plain path (re-mesh, dense
    // LU, finite differences of whole solutions):
    //   residuals at an off-nominal point: 1e-9 absolute (they are relative residuals, O(1));
    //   Jacobian: 1e-5 of each column's norm against central differences of whole plain
    //   solutions, step 1e-4 (their round-off, eps cond(Z) / h, is ~1e-6; the fast one
    //   differences only the matrices, then one solve);
    //   the fitted parameters of a whole run: 1e-6 relative.
    const model::Rotor nominal = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    const std::vector<std::string> paths{ "bearings/0/kxx_n_per_m", "bearings/1/kxx_n_per_m",
                                          "bearings/0/kyy_n_per_m", "bearings/1/kyy_n_per_m",
                                          "disks/1/mass_kg",        "unbalances/0/magnitude_kg_m" };
    const std::vector<double> factors{ 1.2, 0.9, 0.85, 1.1, 1.05, 1.3 };
    model::Rotor truth = nominal;
    for (std::size_t k = 0; k < paths.size(); ++k)
      ParameterPath(paths[k], truth).scale(truth, factors[k]);
    RotorAssembler assembler(truth);
    std::vector<UpdateTarget> targets;
    for (double rpm : { 900.0, 1800.0 })
    {
      const Eigen::VectorXcd r = sim::unbalanceProbePhasors(assembler, rpm);
      for (Eigen::Index p = 0; p < r.size(); ++p)
      {
        UpdateTarget t;
        t.kind = UpdateTarget::Kind::Vector;
        t.speedRpm = rpm;
        t.probe = truth.probes[static_cast<std::size_t>(p)].name;
        t.amplitudeM = std::abs(r(p));
        t.phaseDeg = -std::arg(r(p)) * 180.0 / 3.14159265358979323846;
        targets.push_back(t);
      }
    }
    ModelUpdater fast(nominal, paths, targets);
    ModelUpdater plain(nominal, paths, targets);
    QVERIFY(fast.fastAssembly());
    plain.setFastAssembly(false);
    QVERIFY(!plain.fastAssembly());
    Eigen::VectorXd p(6);
    p << 0.1, -0.05, 0.2, -0.1, 0.03, 0.15;
    const Eigen::VectorXd rf = fast.residuals(p, nullptr);
    const Eigen::VectorXd rp = plain.residuals(p, nullptr);
    QVERIFY((rf - rp).cwiseAbs().maxCoeff() < 1e-9);
    UpdateOptions fd;
    fd.analyticSensitivities = false;
    const Eigen::MatrixXd jf = fast.jacobian(p, rf);
    // Reference: central differences of whole plain solutions, step 1e-4 (truncation ~1e-8).
    Eigen::MatrixXd jp(jf.rows(), jf.cols());
    for (Eigen::Index k = 0; k < jf.cols(); ++k)
    {
      Eigen::VectorXd a = p, b = p;
      a(k) += 1e-4;
      b(k) -= 1e-4;
      jp.col(k) = (plain.residuals(a, nullptr) - plain.residuals(b, nullptr)) / 2e-4;
    }
    for (Eigen::Index k = 0; k < jf.cols(); ++k)
      QVERIFY2((jf.col(k) - jp.col(k)).norm() < 1e-5 * jp.col(k).norm(),
               qPrintable(QString("column %1: %2 vs norm %3")
                            .arg(k)
                            .arg((jf.col(k) - jp.col(k)).norm())
                            .arg(jp.col(k).norm())));
    const UpdateResult a = fast.run();
    const UpdateResult b = plain.run(fd);
    for (std::size_t k = 0; k < paths.size(); ++k)
    {
      RT_COMPARE_REL(a.parameters[k].value, b.parameters[k].value, 1e-6);
      RT_COMPARE_REL(a.parameters[k].value, ParameterPath(paths[k], truth).value(truth), 1e-6);
    }
  }

  void warnsAboutUnidentifiableParameter()
  {
    // The same stiffness twice: the two columns of J are identical, so one singular value is
    // zero and the pair cannot be separated; the updater must say so.
    const model::Rotor nominal = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    UpdateTarget fx;
    fx.frequencyHz = 36.0;
    fx.direction = "x";
    UpdateTarget fy = fx;
    fy.frequencyHz = 31.0;
    fy.direction = "y";
    ModelUpdater updater(
      nominal, { "bearings/0/kxx_n_per_m", "bearings/0/kxx_n_per_m" }, { fx, fy });
    const UpdateResult res = updater.run();
    bool warned = false;
    for (const auto& w : res.warnings)
      warned = warned || w.find("not identifiable") != std::string::npos;
    QVERIFY(warned);
  }

  void reportsProgressAndCancels()
  {
    // The first test's problem (3 parameters, 1x vectors at 4 probes and 3 speeds, exact data
    // this time). A full run must take more than 2 iterations for "cancel after the 2nd" to
    // mean anything (asserted). Required of the reports: iterations never decrease and start
    // at 0, fractions never decrease and stay in [0, 1], the cost never increases (LM accepts
    // only descents) and the last report is the run's iteration count. Cancelling when the
    // report of iteration 2 arrives must throw UpdateCancelled at the start of iteration 3,
    // i.e. with exactly 2 iterations done and no report beyond iteration 2; the updater and its
    // nominal rotor are untouched, so a later run gives bit-identical estimates.
    const model::Rotor nominal = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    const std::vector<std::string> paths{ "disks/1/mass_kg",
                                          "unbalances/0/magnitude_kg_m",
                                          "materials/0/youngs_modulus_pa" };
    model::Rotor truth = nominal;
    ParameterPath(paths[0], truth).scale(truth, 1.3);
    ParameterPath(paths[1], truth).scale(truth, 2.0);
    ParameterPath(paths[2], truth).scale(truth, 0.8);
    RotorAssembler assembler(truth);
    std::vector<UpdateTarget> targets;
    for (double rpm : { 900.0, 1500.0, 2100.0 })
    {
      const Eigen::VectorXcd r = sim::unbalanceProbePhasors(assembler, rpm);
      for (Eigen::Index p = 0; p < 4; ++p)
      {
        UpdateTarget t;
        t.kind = UpdateTarget::Kind::Vector;
        t.speedRpm = rpm;
        t.probe = truth.probes[static_cast<std::size_t>(p)].name;
        t.amplitudeM = std::abs(r(p));
        t.phaseDeg = -std::arg(r(p)) * 180.0 / 3.14159265358979323846;
        targets.push_back(t);
      }
    }
    const ModelUpdater updater(nominal, paths, targets);

    std::vector<UpdateProgress> reports;
    UpdateOptions watched;
    watched.progress = [&reports](const UpdateProgress& u) { reports.push_back(u); };
    const UpdateResult full = updater.run(watched);
    qInfo("full run: %d iterations, %zu reports, cost %.3g -> %.3g",
          full.iterations,
          reports.size(),
          full.costBefore,
          full.costAfter);
    QVERIFY(full.converged);
    QVERIFY2(full.iterations > 2, "the problem converges too fast to test a cancel");
    QVERIFY(!reports.empty());
    QCOMPARE(reports.front().iteration, 0);
    QCOMPARE(reports.back().iteration, full.iterations);
    QCOMPARE(reports.back().maxIterations, UpdateOptions{}.maxIterations);
    RT_COMPARE_REL(reports.front().costBefore, full.costBefore, 1e-12);
    for (std::size_t k = 1; k < reports.size(); ++k)
    {
      QVERIFY(reports[k].iteration >= reports[k - 1].iteration);
      QVERIFY(reports[k].fraction >= reports[k - 1].fraction);
      QVERIFY(reports[k].cost <= reports[k - 1].cost);
    }
    for (const auto& u : reports)
      QVERIFY(u.fraction >= 0.0 && u.fraction <= 1.0);
    // Every iteration 1..n is reported.
    for (int i = 1; i <= full.iterations; ++i)
      QVERIFY(std::any_of(
        reports.begin(), reports.end(), [i](const UpdateProgress& u) { return u.iteration == i; }));

    bool cancel = false;
    int lastReported = -1;
    UpdateOptions cancelling;
    cancelling.progress = [&](const UpdateProgress& u)
    {
      lastReported = u.iteration;
      if (u.iteration >= 2)
        cancel = true;
    };
    cancelling.cancelRequested = [&cancel] { return cancel; };
    int iterationsDone = -1;
    try
    {
      updater.run(cancelling);
      QFAIL("the cancelled run returned a result");
    }
    catch (const UpdateCancelled& e)
    {
      iterationsDone = e.iterationsDone();
    }
    QCOMPARE(iterationsDone, 2);
    QCOMPARE(lastReported, 2);
    QVERIFY(iterationsDone < full.iterations);

    QCOMPARE(nominal, model::readModelFile(test::modelPath("rk4-thesis.rotor.json")));
    QCOMPARE(updater.rotorAt(Eigen::VectorXd::Zero(3)), nominal);
    const UpdateResult again = updater.run();
    QCOMPARE(again.iterations, full.iterations);
    for (std::size_t k = 0; k < paths.size(); ++k)
      QCOMPARE(again.parameters[k].value, full.parameters[k].value);
  }

  void cancelsInsideTheJacobian()
  {
    // The hammer-test problem (2 rotational stiffnesses, 2 modal targets): each Jacobian
    // parameter costs two eigen solutions. A cancel requested at the first per-parameter report
    // of the start point's Jacobian must stop before the second parameter (UpdateCancelled, 0
    // iterations done, exactly one report), and the public jacobian() honours it too.
    const model::Rotor nominal = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    UpdateTarget fx, fy;
    fx.frequencyHz = 36.042;
    fx.direction = "x";
    fy.frequencyHz = 30.000;
    fy.direction = "y";
    const ModelUpdater updater(
      nominal, { "bearings/*/k_rot_y_n_m_per_rad", "bearings/*/k_rot_x_n_m_per_rad" }, { fx, fy });
    bool cancel = false;
    int reportCount = 0;
    UpdateOptions o;
    o.progress = [&](const UpdateProgress& u)
    {
      ++reportCount;
      QCOMPARE(u.iteration, 0);
      // Half of the start point's share: 1 of 2 parameters, of maxIterations + 1 parts.
      RT_COMPARE_REL(u.fraction, 0.5 / (o.maxIterations + 1), 1e-12);
      cancel = true;
    };
    o.cancelRequested = [&cancel] { return cancel; };
    QVERIFY_THROWS_EXCEPTION(UpdateCancelled, updater.run(o));
    QCOMPARE(reportCount, 1);

    UpdateOptions always;
    always.cancelRequested = [] { return true; };
    const Eigen::VectorXd p0 = Eigen::VectorXd::Zero(2);
    const Eigen::VectorXd r0 = updater.residuals(p0, nullptr);
    QVERIFY_THROWS_EXCEPTION(UpdateCancelled, updater.jacobian(p0, r0, always));
  }

  void rejectsBadTargets()
  {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             parseUpdateTargets("{\"targets\": [{\"kind\": \"mode\"}]}", "t.json"));
    const model::Rotor nominal = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    UpdateTarget t;
    t.kind = UpdateTarget::Kind::Vector;
    t.probe = "Z9";
    t.speedRpm = 1200;
    t.amplitudeM = 1e-5;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             ModelUpdater(nominal, { "bearings/0/kxx_n_per_m" }, { t }));
  }
};

QTEST_GUILESS_MAIN(ModelUpdaterTest)
#include "ModelUpdaterTest.moc"
