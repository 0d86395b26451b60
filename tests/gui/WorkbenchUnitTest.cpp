/// Widget-level tests of the workbench parts that need no OpenGL (offscreen platform): the
/// project file round trip, undo merging of slider drags, the log-scale slider mapping, the
/// coalescing of live-tuning requests and the reuse of the live model between edits, and the
/// model-vs-measurement comparison arithmetic.
#include "TestSupport.h"

#include "model/MemoryBudget.h"
#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"
#include "workbench/ComparePanel.h"
#include "workbench/LiveTuner.h"
#include "workbench/LogScaleSlider.h"
#include "workbench/Project.h"
#include "workbench/ProjectDocument.h"
#include "workbench/RecoveryFiles.h"

#include <QApplication>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>

using namespace rotortwin;
using namespace rotortwin::workbench;

namespace
{
/// A live tuner asked for the shipped RK 4 rig over 0..6000 rpm in 61 speeds, keeping every
/// result it delivers (the tuner, last member, goes first: no result arrives after `results`).
struct Rk4LiveTuner
{
  SteadyStateRequest request;
  std::vector<SteadyStateResult> results;
  LiveTuner tuner;

  Rk4LiveTuner()
  {
    request.rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    request.speedsRpm = linearSpeeds(0, 6000, 61);
    QObject::connect(&tuner,
                     &LiveTuner::resultReady,
                     &tuner,
                     [this](const SteadyStateResult& res) { results.push_back(res); });
  }
};
} // namespace

class WorkbenchUnitTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void logSliderMapsDecadesToEqualTravel()
  {
    // 1e3..1e9 over 1000 steps: each decade is 1000/6 steps; 1e6 is the middle exactly.
    LogScaleSlider s(1e3, 1e9, QStringLiteral("N/m"));
    QCOMPARE(s.positionFor(1e6), 500);
    QCOMPARE(s.positionFor(1e3), 0);
    QCOMPARE(s.positionFor(1e9), 1000);
    RT_COMPARE_REL(s.valueAt(500), 1e6, 1e-12);
    // Round trip within one step: a ratio of 10^(6/1000) = 1.38 %.
    RT_COMPARE_REL(s.valueAt(s.positionFor(8.2052e5)), 8.2052e5, 0.0139);
    QCOMPARE(s.positionFor(-5.0), 0);
  }

  void projectRoundTripKeepsEverything()
  {
    Project p;
    p.rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    p.modelSourcePath = QStringLiteral("models/rk4-thesis.rotor.json");
    LogReference log;
    log.name = QStringLiteral("run");
    log.path = QStringLiteral("/data/run.csv");
    log.sampleRateHz = 12000.0;
    log.channels.append({ QStringLiteral("ai0"),
                          ChannelMapping::Role::Probe,
                          QStringLiteral("X1"),
                          QStringLiteral("mm"),
                          1.0 / 7.874 });
    log.channels.append({ QStringLiteral("ai6"),
                          ChannelMapping::Role::Keyphasor,
                          QString(),
                          QStringLiteral("V"),
                          1.0 });
    p.logs.append(log);
    p.modes.append(
      { QStringLiteral("hammer 2"), QStringLiteral("X1"), 36.042, 0.014847, 16.0, 8.2052e5, 0.0 });
    twin::UnbalanceRun sweep;
    sweep.speedsRpm = { 0.0, 1200.0 };
    sweep.probes = { { "X1", { 0.0, 2.5e-5 }, { 0.0, 97.25 }, { -3.0e-6, 2.4e-5 } } };
    sweep.operatingSpeedRpm = 1.5;
    RunRecord run = runRecordOf(sweep);
    run.name = QStringLiteral("sweep");
    p.runs.append(run);
    p.viewSettings[QStringLiteral("view_tab")] = 3;

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.rotortwin.json"));
    writeProjectFile(p, path);
    const Project q = readProjectFile(path);
    QCOMPARE(q.rotor.bearings.size(), p.rotor.bearings.size());
    QCOMPARE(q.rotor.bearings[0].coefficients[0].kxxNPerM,
             p.rotor.bearings[0].coefficients[0].kxxNPerM);
    QCOMPARE(q.logs.size(), 1);
    QCOMPARE(q.logs[0].channels.size(), 2);
    QCOMPARE(q.logs[0].channels[0].role, ChannelMapping::Role::Probe);
    QCOMPARE(q.logs[0].channels[0].probeName, QStringLiteral("X1"));
    QCOMPARE(q.logs[0].channels[0].scale, 1.0 / 7.874);
    QCOMPARE(q.logs[0].channels[1].role, ChannelMapping::Role::Keyphasor);
    QCOMPARE(q.logs[0].sampleRateHz, 12000.0);
    QCOMPARE(q.modes.size(), 1);
    QCOMPARE(q.modes[0].naturalFrequencyHz, 36.042);
    QCOMPARE(q.runs.size(), 1);
    QCOMPARE(runResultAs<twin::UnbalanceRun>(q.runs[0])->operatingSpeedRpm, 1.5);
    QVERIFY(*q.runs[0].result == *run.result);
    QCOMPARE(q.runs[0].analysis, QStringLiteral("unbalance"));
    QCOMPARE(q.viewSettings.value(QStringLiteral("view_tab")).toInt(), 3);
  }

  void badProjectFileNamesFileAndPlace()
  {
    QVERIFY_THROWS_EXCEPTION(ProjectError, readProjectJson("{ \"format\": 1", "bad.json"));
    try
    {
      readProjectJson(
        R"({"format":"rotortwin-project","version":1,"model":{},"logs":[{"path":"a","channels":[{"role":"nope"}]}]})",
        QStringLiteral("p.json"));
      QFAIL("accepted an invalid project");
    }
    catch (const ProjectError& e)
    {
      // Either the embedded model or the role is named, always with the file.
      QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("p.json")), e.what());
    }
  }

  void sliderDragIsOneUndoStepAndInvalidEditIsRejected()
  {
    ProjectDocument doc;
    doc.resetToModel(model::readModelFile(test::modelPath("rk4-thesis.rotor.json")), {});
    const double k0 = doc.rotor().bearings[0].coefficients[0].kxxNPerM;
    for (int i = 1; i <= 5; ++i)
    {
      auto r = doc.rotor();
      r.bearings[0].coefficients[0].kxxNPerM = k0 * (1.0 + 0.1 * i);
      QVERIFY(doc.editRotor(r, QStringLiteral("drag"), QStringLiteral("bearing/0/kxx/1")).empty());
    }
    QCOMPARE(doc.undoStack()->count(), 1);
    RT_COMPARE_REL(doc.rotor().bearings[0].coefficients[0].kxxNPerM, k0 * 1.5, 1e-15);
    doc.undoStack()->undo();
    QCOMPARE(doc.rotor().bearings[0].coefficients[0].kxxNPerM, k0);

    auto bad = doc.rotor();
    bad.sections[0].lengthM = -0.1;
    const auto issues = doc.editRotor(bad, QStringLiteral("bad"));
    QVERIFY(!issues.empty());
    QVERIFY2(QString::fromStdString(issues[0].jsonPath).contains(QStringLiteral("sections")),
             issues[0].jsonPath.c_str());
    QCOMPARE(doc.rotor().sections[0].lengthM,
             model::readModelFile(test::modelPath("rk4-thesis.rotor.json")).sections[0].lengthM);
  }

  void liveTunerCoalescesRequests()
  {
    // Ten requests while the first computes: one runs now, only the latest waits; the other
    // eight are replaced (never computed).
    Rk4LiveTuner rk4;
    LiveTuner& tuner = rk4.tuner;
    SteadyStateRequest& r = rk4.request;
    for (int i = 0; i < 10; ++i)
    {
      r.operatingSpeedRpm = 1000.0 + i;
      tuner.request(r);
    }
    tuner.waitIdle();
    QCOMPARE(tuner.requestCount(), 10);
    QCOMPARE(tuner.computeCount(), 2);
    QCOMPARE(tuner.droppedCount(), 8);
    QCOMPARE(rk4.results.size(), std::size_t(2));
    const SteadyStateResult& last = rk4.results.back();
    QVERIFY2(last.error.empty(), last.error.c_str());
    QCOMPARE(last.operatingSpeedRpm, 1009.0);
  }

  void liveTunerCancelDropsTheRunningAndTheWaitingRequest()
  {
    // A request computing and one waiting; Cancel: neither result is ever delivered, the
    // waiting one is never computed, and the tuner is idle once the running computation's
    // worker has returned. A request after that computes on the same session (no new model
    // build) and delivers its result.
    Rk4LiveTuner rk4;
    LiveTuner& tuner = rk4.tuner;
    SteadyStateRequest& r = rk4.request;
    const std::vector<SteadyStateResult>& results = rk4.results;
    r.operatingSpeedRpm = 1000.0;
    tuner.request(r);
    r.operatingSpeedRpm = 1001.0;
    tuner.request(r);
    QVERIFY(tuner.isBusy());
    tuner.cancel();
    tuner.waitIdle();
    QVERIFY(!tuner.isBusy());
    QCOMPARE(tuner.computeCount(), 1);
    QCOMPARE(tuner.droppedCount(), 1);
    QCOMPARE(results.size(), std::size_t(0));
    r.operatingSpeedRpm = 1002.0;
    tuner.request(r);
    tuner.waitIdle();
    QCOMPARE(results.size(), std::size_t(1));
    QVERIFY2(results[0].error.empty(), results[0].error.c_str());
    QCOMPARE(results[0].operatingSpeedRpm, 1002.0);
    QCOMPARE(tuner.computeCount(), 2);
    QCOMPARE(tuner.modelBuildCount(), 1);
  }

  void liveTunerKeepsItsModelBetweenEdits()
  {
    // Stiffness edits reuse the reduced model (one build); adding a disk rebuilds it. The live
    // result after a 0.1x kxx edit agrees with the full model (sim::UnbalanceResponse without
    // a basis) within 1e-3 of each probe's peak (measured 7e-5 at 5400 rpm, 64.361 vs
    // 64.365 um), and undoing the edit restores the first result exactly.
    Rk4LiveTuner rk4;
    LiveTuner& tuner = rk4.tuner;
    SteadyStateRequest& r = rk4.request;
    const std::vector<SteadyStateResult>& results = rk4.results;
    const double k0 = r.rotor.bearings[0].coefficients[0].kxxNPerM;
    for (double f : { 1.0, 0.1, 10.0, 1.0 })
    {
      r.rotor.bearings[0].coefficients[0].kxxNPerM = k0 * f;
      tuner.request(r);
      tuner.waitIdle();
    }
    QCOMPARE(results.size(), std::size_t(4));
    for (const auto& res : results)
      QVERIFY2(res.error.empty(), res.error.c_str());
    QCOMPARE(tuner.modelBuildCount(), 1);
    QVERIFY(results[1].probePhasors != results[0].probePhasors);
    QVERIFY(results[3].probePhasors == results[0].probePhasors);
    QCOMPARE(results[3].criticalSpeedsRpm, results[0].criticalSpeedsRpm);
    QCOMPARE(results[0].campbellLines.size(), std::size_t(6));
    QVERIFY(!results[0].criticalSpeedsRpm.empty());

    // The full model (every DOF, no basis) at the live speeds.
    model::Rotor edited = r.rotor;
    edited.bearings[0].coefficients[0].kxxNPerM = k0 * 0.1;
    const sim::RotorAssembler assembler(edited);
    sim::UnbalanceResponseOptions fullOptions;
    fullOptions.refine = false;
    fullOptions.reduced = false;
    const sim::UnbalanceResponse full(assembler, sim::unbalanceLoads(edited), 6000.0, fullOptions);
    const auto& live = results[1];
    std::vector<Eigen::VectorXcd> reference;
    for (double speed : live.speedsRpm)
      reference.push_back(full.solver().outputsAt(speed * M_PI / 30.0, 1));
    for (std::size_t p = 0; p < live.probeNames.size(); ++p)
    {
      double peak = 0.0;
      for (const auto& v : reference)
        peak = std::max(peak, std::abs(v(static_cast<Eigen::Index>(p))));
      for (std::size_t s = 0; s < live.speedsRpm.size(); ++s)
      {
        const auto ref = reference[s](static_cast<Eigen::Index>(p));
        QVERIFY2(std::abs(live.probePhasors[s][p] - ref) <= 1e-3 * peak,
                 qPrintable(QStringLiteral("probe %1 at %2 rpm: %3 vs %4 um (peak %5 um)")
                              .arg(p)
                              .arg(live.speedsRpm[s])
                              .arg(std::abs(live.probePhasors[s][p]) * 1e6)
                              .arg(std::abs(ref) * 1e6)
                              .arg(peak * 1e6)));
      }
    }

    r.rotor.disks.push_back(r.rotor.disks.front());
    r.rotor.disks.back().name = "D4";
    r.rotor.disks.back().positionM = 0.25;
    tuner.request(r);
    tuner.waitIdle();
    QCOMPARE(tuner.modelBuildCount(), 2);
    QVERIFY2(results.back().error.empty(), results.back().error.c_str());
  }

  void filesLargerThanTheMachineCanHoldAreRefusedBeforeReading()
  {
    // A run document, a project file and a recovery run file of four times this machine's
    // memory (sparse: no block of them is on disk) cannot be held whatever the reader does:
    // each is refused from its size, naming the file, its size and the machine's memory,
    // before a byte is read (reading one whole needs more memory than the machine has: the
    // test would stop on std::bad_alloc). Issue 13 item 7.
    const double machineBytes = model::physicalMemoryBytes();
    QVERIFY(machineBytes > 0.0);
    const qint64 hugeBytes = static_cast<qint64>(4.0 * machineBytes);
    QTemporaryDir dir;
    auto sparseFile = [&](const QString& name)
    {
      QFile file(dir.filePath(name));
      if (!file.open(QIODevice::WriteOnly) || !file.resize(hugeBytes))
        qFatal("cannot make the sparse file %s", qPrintable(file.fileName()));
      return file.fileName();
    };
    const QString sizeText = QString::fromStdString(model::memoryText(double(hugeBytes)));
    const QString machineText = QString::fromStdString(model::memoryText(machineBytes));
    auto verifyRefusal = [&](const QString& error, const QString& file)
    {
      qInfo("%s", qPrintable(error));
      QVERIFY2(error.startsWith(file + QStringLiteral(": ")), qPrintable(error));
      QVERIFY2(error.contains(QStringLiteral("the file is ") + sizeText), qPrintable(error));
      QVERIFY2(error.contains(QStringLiteral("this machine has ") + machineText),
               qPrintable(error));
    };

    const QString runPath = sparseFile(QStringLiteral("big.run.json"));
    try
    {
      readRunDocumentFile(runPath, QStringLiteral("big"));
      QFAIL("a run document of four times the machine's memory was read");
    }
    catch (const ProjectError& e)
    {
      verifyRefusal(QString::fromUtf8(e.what()), runPath);
    }
    const QString projectPath = sparseFile(QStringLiteral("big.rotortwin.json"));
    try
    {
      readProjectFile(projectPath);
      QFAIL("a project file of four times the machine's memory was read");
    }
    catch (const ProjectError& e)
    {
      verifyRefusal(QString::fromUtf8(e.what()), projectPath);
    }

    // A recovery set whose run file is that large: the project file (small) names it.
    Project p;
    p.rotor = model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
    RunRecord run;
    run.name = QStringLiteral("long run");
    run.analysis = QStringLiteral("speed-control");
    run.resultFile = QStringLiteral("run-big.cbor");
    p.runs.append(run);
    QFile project(dir.filePath(QStringLiteral("recovery.rotortwin.json")));
    QVERIFY(project.open(QIODevice::WriteOnly));
    QVERIFY(project.write(writeProjectJson(p)) > 0);
    project.close();
    const QString runFile = sparseFile(QStringLiteral("run-big.cbor"));
    try
    {
      RecoveryFiles::read(dir.path());
      QFAIL("a recovery run file of four times the machine's memory was read");
    }
    catch (const ProjectError& e)
    {
      const QString error = QString::fromUtf8(e.what());
      verifyRefusal(error, runFile);
      QVERIFY2(error.contains(QStringLiteral("\"long run\" cannot be read")), qPrintable(error));
    }
  }

  void comparisonFollowsTheThesisDefinitions()
  {
    // Error = (X_model - X_meas)/X_meas * 100 %, chi = X_true / X_model (thesis ch. 5).
    MeasurementSummary m;
    m.hasKeyphasor = true;
    m.speedRpm = 1200;
    m.probes.push_back({ "X2", "X2", "mm", std::polar(0.052, -M_PI / 2), {}, 0.0 });
    SteadyStateResult model;
    model.probeNames = { "X2" };
    model.operatingProbePhasors = { std::polar(0.040e-3, -M_PI / 2 - 0.1) };
    const auto rows = compareProbes(m, model);
    QCOMPARE(rows.size(), 1);
    RT_COMPARE_REL(rows[0].measuredM, 52e-6, 1e-12);
    RT_COMPARE_REL(rows[0].errorPercent, (40.0 - 52.0) / 52.0 * 100.0, 1e-9);
    RT_COMPARE_REL(rows[0].chi, 52.0 / 40.0, 1e-9);
    RT_COMPARE_REL(rows[0].measuredPhaseDeg, 90.0, 1e-9);
    // Measured minus model (core/Conventions.h): the model lags 0.1 rad more than measured.
    RT_COMPARE_REL(rows[0].phaseErrorDeg, -0.1 * 180.0 / M_PI, 1e-9);
  }
};

QTEST_MAIN(WorkbenchUnitTest)
#include "WorkbenchUnitTest.moc"
