/// sim::LiveResponseModel (live tuning) against the full-model solutions on the shipped RK 4
/// models, before and after parameter edits: bearing stiffness x10 and x0.1, bearing damping x3,
/// a disk mass change. References (none of them uses the live model's basis):
///   - unbalance sweep: sim::UnbalanceResponse with reduced = false (the full 280 / 132 DOF
///     dynamic stiffness solved at every speed) on a model assembled from the edited rotor;
///   - Campbell: sim::ModalAnalysis with ModalSolver::Full (dense eigenproblem of all DOFs);
///   - critical speeds: the full model's damped frequency at the live critical speed s must lie
///     on the 1x line: |60 f_d,full(s) - s| (the root's error in rpm, since dg/ds is about -1).
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/LiveResponseModel.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"

#include <cmath>
#include <functional>

using namespace rotortwin;

namespace
{

std::vector<double> speedsFromTo(double first, double last, int count)
{
  std::vector<double> s;
  for (int i = 0; i < count; ++i)
    s.push_back(first + (last - first) * i / (count - 1));
  return s;
}

struct Edit
{
  const char* name;
  std::function<void(model::Rotor&)> apply;
};

std::vector<Edit> edits()
{
  auto scaleK = [](double f)
  {
    return [f](model::Rotor& r)
    {
      for (auto& b : r.bearings)
        for (auto& c : b.coefficients)
        {
          c.kxxNPerM *= f;
          c.kyyNPerM *= f;
        }
    };
  };
  return {
    { "as built", [](model::Rotor&) {} },
    { "stiffness x10", scaleK(10.0) },
    { "stiffness x0.1", scaleK(0.1) },
    { "damping x3, one bearing",
      [](model::Rotor& r)
      {
        r.bearings[0].coefficients[0].cxxNsPerM *= 3.0;
        r.bearings[0].coefficients[0].cyyNsPerM *= 3.0;
      } },
    { "disk mass x1.5", [](model::Rotor& r) { r.disks[0].massKg *= 1.5; } },
  };
}

} // namespace

class LiveResponseModelTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// The sweep (0..6000 rpm, 31 speeds) and the operating speed after each edit, against the
  /// full model. Tolerance: 1e-3 of the largest amplitude of each probe's curve, absolute per
  /// point, and 1e-3 relative where the amplitude is above 5 % of that largest (the basis
  /// truncation error; measured at most 1.1e-4 relative over these edits). The live model is
  /// built once per rotor; the edits go through applyEdits.
  void sweepMatchesTheFullModelAfterEdits_data()
  {
    QTest::addColumn<QString>("file");
    QTest::newRow("thesis") << QStringLiteral("rk4-thesis.rotor.json");
    QTest::newRow("two-disk") << QStringLiteral("rk4-two-disk.rotor.json");
  }
  void sweepMatchesTheFullModelAfterEdits()
  {
    QFETCH(QString, file);
    const model::Rotor original = model::readModelFile(test::modelPath(file.toStdString()));
    sim::LiveResponseModel live(original);
    QVERIFY(live.reducedSize() < live.fullSize() / 4);
    sim::LiveResponseRequest request;
    request.speedsRpm = speedsFromTo(0, 6000, 31);
    request.operatingSpeedRpm = 1234.0;
    for (const auto& edit : edits())
    {
      model::Rotor rotor = original;
      edit.apply(rotor);
      QVERIFY(live.applyEdits(rotor));
      sim::LiveResponse out;
      live.computeSweep(request, out);

      sim::RotorAssembler assembler(rotor);
      sim::UnbalanceResponseOptions fullOptions;
      fullOptions.refine = false;
      fullOptions.reduced = false;
      sim::UnbalanceResponse full(assembler, sim::unbalanceLoads(rotor), 6000.0, fullOptions);
      // Solved point by point (sweep() would also polish the peaks on the full model).
      Eigen::MatrixXcd reference(static_cast<Eigen::Index>(request.speedsRpm.size()),
                                 static_cast<Eigen::Index>(rotor.probes.size()));
      for (std::size_t s = 0; s < request.speedsRpm.size(); ++s)
        reference.row(static_cast<Eigen::Index>(s)) =
          full.solver().outputsAt(request.speedsRpm[s] * M_PI / 30.0, 1).transpose();
      QCOMPARE(out.probePhasors.rows(), reference.rows());
      QCOMPARE(out.probePhasors.cols(), reference.cols());
      double worst = 0.0;
      for (Eigen::Index p = 0; p < reference.cols(); ++p)
      {
        const double largest = reference.col(p).cwiseAbs().maxCoeff();
        for (Eigen::Index s = 0; s < reference.rows(); ++s)
        {
          const std::complex<double> ref = reference(s, p);
          const double err = std::abs(out.probePhasors(s, p) - ref);
          QVERIFY2(err <= 1e-3 * largest,
                   qPrintable(QStringLiteral("%1, %2: probe %3 at %4 rpm off by %5 of the peak")
                                .arg(file, QString::fromLatin1(edit.name))
                                .arg(p)
                                .arg(request.speedsRpm[static_cast<std::size_t>(s)])
                                .arg(err / largest)));
          if (std::abs(ref) > 0.05 * largest)
            worst = std::max(worst, err / std::abs(ref));
        }
      }
      QVERIFY2(worst <= 1e-3,
               qPrintable(QStringLiteral("%1, %2: relative error %3")
                            .arg(file, QString::fromLatin1(edit.name))
                            .arg(worst)));
      const Eigen::VectorXcd op =
        full.solver().outputsAt(request.operatingSpeedRpm * M_PI / 30.0, 1);
      for (Eigen::Index p = 0; p < op.size(); ++p)
        QVERIFY(std::abs(out.operatingProbePhasors(p) - op(p)) <= 1e-3 * std::abs(op(p)));
      // Operating deflection: the node of the first probe reads like the probe.
      const auto& probe = rotor.probes.front();
      const double a = probe.angleDeg * M_PI / 180.0;
      Eigen::Index node = 0;
      for (std::size_t k = 0; k < live.nodePositionsM().size(); ++k)
        if (std::abs(live.nodePositionsM()[k] - probe.positionM) < 1e-9)
          node = static_cast<Eigen::Index>(k);
      QVERIFY(std::abs(out.operatingNodeX(node) * std::cos(a) +
                       out.operatingNodeY(node) * std::sin(a) - out.operatingProbePhasors(0)) <=
              1e-12 * std::abs(out.operatingProbePhasors(0)));
    }
  }

  /// Campbell (6 modes) at 0 and 6000 rpm and the 1x critical speeds after the edits, against
  /// the full model's dense eigen solution: every full-model mode among the lowest six has a
  /// live line within the tolerance. Tolerances: whole reduced basis 1e-4 relative (measured at
  /// most 2.5e-5: 182.047 vs 182.043 Hz on the thesis model); the compact Campbell basis (what
  /// live tuning draws) 5e-3 relative, the accuracy it costs: measured up to 3.3e-3 on the
  /// sixth line at 6000 rpm (two-disk model: 0.96 Hz off 286.63 Hz) and 4.8e-4 on the lower ones
  /// (thesis model: 0.04 Hz at 87.7 Hz), from the gyroscopic coupling to the modes it leaves
  /// out. Critical speeds:
  /// |60 f_d,full(s) - s| <= 0.5 rpm at each live critical speed s (measured <= 0.06 rpm), with
  /// the whirl of the full-model mode found there.
  void campbellAndCriticalSpeedsMatchTheFullModel_data()
  {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("edit");
    const int count = static_cast<int>(edits().size());
    for (const char* f : { "rk4-thesis.rotor.json", "rk4-two-disk.rotor.json" })
      for (int e = 0; e < count; ++e)
        QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(f).arg(edits()[e].name)))
          << QString::fromLatin1(f) << e;
  }
  void campbellAndCriticalSpeedsMatchTheFullModel()
  {
    QFETCH(QString, file);
    QFETCH(int, edit);
    const model::Rotor original = model::readModelFile(test::modelPath(file.toStdString()));
    sim::LiveResponseModel live(original);
    model::Rotor rotor = original;
    edits()[static_cast<std::size_t>(edit)].apply(rotor);
    QVERIFY(live.applyEdits(rotor));
    sim::LiveResponseRequest request;
    request.speedsRpm = speedsFromTo(0, 6000, 5);
    request.campbellSpeedsRpm = speedsFromTo(0, 6000, 25);
    sim::LiveResponse compact;
    live.computeCampbell(request, compact);
    live.computeCriticalSpeeds(request, compact);
    request.compactCampbell = false;
    sim::LiveResponse whole;
    live.computeCampbell(request, whole);
    QCOMPARE(compact.campbell.tracks.size(), std::size_t(6));
    QCOMPARE(whole.campbell.tracks.size(), std::size_t(6));

    sim::RotorAssembler assembler(rotor);
    const sim::ModalAnalysis full(assembler, sim::ModalSolver::Full);
    for (std::size_t s : { std::size_t(0), std::size_t(24) })
    {
      std::vector<double> reference;
      for (const auto& m :
           full.modesAt(sim::campbellAnalysisSpeed(request.campbellSpeedsRpm[s]), 6, false))
        if (!m.overdamped && m.dampedFrequencyHz > 1.0)
          reference.push_back(m.dampedFrequencyHz);
      QVERIFY(reference.size() >= 5);
      for (const auto* result : { &compact, &whole })
        for (double f : reference)
        {
          double best = 1e300;
          for (const auto& t : result->campbell.tracks)
            best = std::min(best, std::abs(t.points[s].dampedFrequencyHz - f));
          const double tol = result == &compact ? 5e-3 : 1e-4;
          QVERIFY2(best <= tol * f,
                   qPrintable(QStringLiteral("%1 rpm: full-model mode %2 Hz, nearest live line "
                                             "off by %3 Hz (%4)")
                                .arg(request.campbellSpeedsRpm[s])
                                .arg(f)
                                .arg(best)
                                .arg(result == &compact ? "compact" : "whole basis")));
        }
    }

    // The RK 4 models have a backward and a forward 1x critical speed near the first bending
    // mode (1850-1880 rpm thesis, 1660-1760 rpm two-disk) and a pair near 5000 rpm.
    QVERIFY(compact.criticalSpeeds.size() >= 2);
    for (const auto& c : compact.criticalSpeeds)
    {
      if (c.speedRpm > 2500)
        continue; // one full eigen solve each: the first pair checks the method
      double best = 1e300;
      sim::Whirl whirl = sim::Whirl::Planar;
      for (const auto& m : full.modesAt(c.speedRpm, 4, true))
        if (!m.overdamped && std::abs(60.0 * m.dampedFrequencyHz - c.speedRpm) < best)
        {
          best = std::abs(60.0 * m.dampedFrequencyHz - c.speedRpm);
          whirl = m.whirl;
        }
      QVERIFY2(best <= 0.5,
               qPrintable(QStringLiteral("critical speed %1 rpm: full model off the 1x line by "
                                         "%2 rpm")
                            .arg(c.speedRpm)
                            .arg(best)));
      QCOMPARE(sim::toString(c.whirl), sim::toString(whirl));
    }
  }

  /// Undo: returning to the original parameters gives the original numbers bit for bit (the
  /// reduced matrices are rebuilt from the stored parts, never updated incrementally).
  void editAndUndoRestoreExactly()
  {
    const model::Rotor original = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    sim::LiveResponseModel live(original);
    sim::LiveResponseRequest request;
    request.speedsRpm = speedsFromTo(0, 6000, 61);
    request.campbellSpeedsRpm = speedsFromTo(0, 6000, 25);
    const sim::LiveResponse before = live.evaluate(request);
    model::Rotor edited = original;
    edited.bearings[0].coefficients[0].kxxNPerM *= 0.03;
    edited.disks[1].massKg = 1.1;
    QVERIFY(live.applyEdits(edited));
    const sim::LiveResponse changed = live.evaluate(request);
    QVERIFY(changed.probePhasors != before.probePhasors);
    QVERIFY(live.applyEdits(original));
    const sim::LiveResponse after = live.evaluate(request);
    QVERIFY(after.probePhasors == before.probePhasors);
    QCOMPARE(after.criticalSpeeds.size(), before.criticalSpeeds.size());
    for (std::size_t i = 0; i < after.criticalSpeeds.size(); ++i)
      QCOMPARE(after.criticalSpeeds[i].speedRpm, before.criticalSpeeds[i].speedRpm);
  }

  /// Structure changes are refused (a new model is needed); bad values are named.
  void structureChangesAndBadValuesAreRefused()
  {
    const model::Rotor original = model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
    sim::LiveResponseModel live(original);
    model::Rotor moved = original;
    moved.disks[0].positionM += 0.01;
    QVERIFY(!sim::LiveResponseModel::sameStructure(original, moved));
    QVERIFY(!live.applyEdits(moved));
    model::Rotor added = original;
    added.disks.push_back(added.disks.front());
    QVERIFY(!live.applyEdits(added));
    QCOMPARE(live.rotor().disks.size(), original.disks.size());

    model::Rotor bad = original;
    bad.bearings[1].coefficients[0].kyyNPerM = std::nan("");
    try
    {
      live.applyEdits(bad);
      QFAIL("a NaN stiffness was accepted");
    }
    catch (const std::invalid_argument& e)
    {
      QVERIFY2(QString::fromStdString(e.what()).contains(QStringLiteral("B outboard")), e.what());
      QVERIFY2(QString::fromStdString(e.what()).contains(QStringLiteral("kyy")), e.what());
    }
    QCOMPARE(live.rotor().bearings[1].coefficients[0].kyyNPerM,
             original.bearings[1].coefficients[0].kyyNPerM);
    model::Disk negative = original.disks[0];
    negative.massKg = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, live.setDisk(0, negative));
    sim::LiveResponseRequest tooFast;
    tooFast.speedsRpm = { 0.0, 9000.0 };
    sim::LiveResponse out;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, live.computeSweep(tooFast, out));
  }
};

QTEST_GUILESS_MAIN(LiveResponseModelTest)
#include "LiveResponseModelTest.moc"
