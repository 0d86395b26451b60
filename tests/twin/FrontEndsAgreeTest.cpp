/// Each twin use case run through the CLI (rotortwin-cli in a process, its --json answer) and
/// through the workbench's code path (the log read and mapped as the Import panel does,
/// LogLoader's readRawLog + guessMapping + mapLog, then the input the panel builds,
/// twinDiagnosisInputOf) on the same file finds the same numbers (issue 10). Files: the shipped
/// sample (models/rk4-thesis-simulated-sample.csv, a `rotortwin-cli simulate` run of the RK 4
/// thesis model at 1200 rpm with a keyphasor) and the CWRU drive-end inner-race record
/// (tests/data/real/cwru-bearing, no keyphasor, about 1797 rpm), and for the modal use case the
/// cantilever hammer-test FFT (tests/data/real/cantilever-impulse-fft). Tolerance 1e-9 relative:
/// both front ends make the same library calls on the same samples; only text formatting differs.
#include "CliRun.h"
#include "TestSupport.h"

#include "core/Conventions.h"
#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"
#include "twin/Comparison.h"
#include "twin/ModeIdentification.h"
#include "twin/ModelUpdate.h"
#include "twin/RunDocument.h"
#include "twin/TwinDiagnosis.h"
#include "workbench/AnalysisJobs.h"
#include "workbench/FaultsPageSupport.h"
#include "workbench/LogLoader.h"
#include "workbench/MeasurementSummary.h"
#include "workbench/ModalPanel.h"
#include "workbench/Project.h"

#include <nlohmann/json.hpp>

#include <QTemporaryDir>
#include <QtTest>

using namespace rotortwin;
using namespace rotortwin::workbench;

namespace
{
const QString kCli = QStringLiteral(ROTORTWIN_CLI);
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kSample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");
const QString kCantilever =
  QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cantilever-impulse-fft/FFT_data.lvm");
const QString kInnerRace =
  QStringLiteral(ROTORTWIN_TEST_DATA_DIR "/real/cwru-bearing/12k_Drive_End_IR007_0_105.mat");

/// The log as the Import panel maps it (the guessed mapping a user accepts with Import).
LoadedLog importAsTheWorkbenchDoes(const QString& path, const model::Rotor& rotor)
{
  const io::RigLog raw = readRawLog(path);
  LogReference ref;
  ref.path = path;
  ref.name = QFileInfo(path).fileName();
  ref.channels = guessMapping(raw, rotor);
  return mapLog(raw, ref);
}

nlohmann::json cliJson(const QStringList& args)
{
  const test::CliRun r = test::runCli(kCli, args);
  if (r.exitCode != 0)
    qWarning("%s", r.err.constData());
  [&] { QCOMPARE(r.exitCode, 0); }();
  return nlohmann::json::parse(r.out.toStdString());
}
} // namespace

class FrontEndsAgreeTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// Issue 10: `rotortwin-cli vectors LOG --keyphasor C` measures through the twin's one
  /// measurement (twin::trackChannelVectors with twin::NxVectorOptions) with its defaults, as
  /// the workbench's Faults and Compare pages do (faults::measuredVectors ->
  /// twin::measureNxVectors). The defaults, stated: orders 1x and 2x (the orders the twin's
  /// diagnosis, fault identification and comparison read: unbalance and bow at 1x,
  /// misalignment and a breathing crack at 2x) and 128 samples per revolution (orders up to
  /// 63x; the command had 1x..3x at 256 of its own). With them the command's vectors equal the
  /// workbench's to 1e-9 (with 256 samples per revolution the 2x differs by 1e-3 here, so a
  /// default of its own fails this). Independent reference: the sample is a time simulation of
  /// the model at 1200 rpm from rest, and its 1x vectors (mean over its 60 revolutions) agree
  /// with the model's steady harmonic solution (sim::UnbalanceResponse, full model) within 1 %
  /// and 1 deg (measured: 0.3 % and 0.3 deg; the start transient is in the mean).
  void vectorsOfALogAreTheTwinsMeasurement()
  {
    const twin::NxVectorOptions defaults;
    QCOMPARE(defaults.orders, (std::vector<int>{ 1, 2 }));
    QCOMPARE(defaults.samplesPerRevolution, 128);
    const model::Rotor rotor = model::readModelFile(kModel.toStdString());
    const LoadedLog log = importAsTheWorkbenchDoes(kSample, rotor);
    const faults::MeasuredVectors gui = faults::measuredVectors(log, rotor);
    const nlohmann::json cli = cliJson({ QStringLiteral("vectors"),
                                         kSample,
                                         QStringLiteral("--keyphasor"),
                                         QStringLiteral("KP"),
                                         QStringLiteral("--json") });
    RT_COMPARE_REL(cli.at("speed_rpm").get<double>(), gui.speedRpm, 1e-12);
    const auto& channels = cli.at("channels");
    QCOMPARE(channels.size(), gui.probes.size());

    const sim::RotorAssembler assembler(rotor);
    sim::UnbalanceResponseOptions full;
    full.reduced = false;
    full.refine = false;
    const sim::HarmonicSweep steady =
      sim::UnbalanceResponse(assembler, sim::unbalanceLoads(rotor), gui.speedRpm, full)
        .sweep({ gui.speedRpm })
        .front();
    for (std::size_t p = 0; p < gui.probes.size(); ++p)
    {
      const auto& c = channels[p];
      QCOMPARE(c.at("channel").get<std::string>(), gui.probes[p]);
      QCOMPARE(c.at("unit").get<std::string>(), std::string("m pk"));
      const auto& vectors = c.at("vectors");
      QCOMPARE(vectors.size(), std::size_t(2)); // the default orders
      const std::complex<double> measured[2] = { gui.oneX[p], gui.twoX[p] };
      for (std::size_t k = 0; k < 2; ++k)
      {
        QCOMPARE(vectors[k].at("order").get<int>(), static_cast<int>(k + 1));
        RT_COMPARE_REL(vectors[k].at("amplitude").get<double>(), std::abs(measured[k]), 1e-9);
        QVERIFY2(std::abs(vectors[k].at("phase_deg").get<double>() - phaseLagDeg(measured[k])) <
                   1e-7,
                 gui.probes[p].c_str());
      }
      const auto q = static_cast<Eigen::Index>(p);
      RT_COMPARE_REL(std::abs(gui.oneX[p]), steady.amplitudeM(0, q), 0.01);
      const double dphi =
        std::abs(std::remainder(phaseLagDeg(gui.oneX[p]) - steady.phaseDeg(0, q), 360.0));
      QVERIFY2(dphi < 1.0,
               qPrintable(QStringLiteral("%1: 1x lags %2 deg off the model's")
                            .arg(QString::fromStdString(gui.probes[p]))
                            .arg(dphi)));
    }
  }

  /// Model updating against a log's 1x vectors, in both front ends through twin::updateModel
  /// (`rotortwin-cli update --log LOG --vector-probes ...` and the Model updating page's
  /// input: the log as the Import panel maps it, probeChannelsOf). Independent reference: the
  /// sample is a time simulation of the model itself, so a copy whose unbalance is doubled
  /// (6e-5 kg m) fitted on that unbalance's magnitude alone must come back to the model's
  /// 3.0e-5 kg m. Tolerance 2 %: the sample's 1x vectors agree with the steady solution within
  /// 1 % and 1 deg (vectorsOfALogAreTheTwinsMeasurement); the response is linear in the
  /// magnitude. The two front ends agree to 1e-9 relative (the same calls on the same samples).
  void modelUpdateAgainstTheSampleIsTheSameInBoth()
  {
    const model::Rotor rotor = model::readModelFile(kModel.toStdString());
    QCOMPARE(rotor.unbalances.size(), std::size_t(1));
    const double trueMagnitude = rotor.unbalances.front().magnitudeKgM;
    model::Rotor start = rotor;
    start.unbalances.front().magnitudeKgM = 2.0 * trueMagnitude;
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString startPath = dir.filePath(QStringLiteral("doubled.rotor.json"));
    model::writeModelFile(start, startPath.toStdString());
    const std::string path = "unbalances/0/magnitude_kg_m";
    const std::vector<std::string> probes{ "X1", "Y1", "X2", "Y2", "X3", "Y3" };

    const LoadedLog log = importAsTheWorkbenchDoes(kSample, rotor);
    twin::ModelUpdateInput input;
    input.parameterPaths = { path };
    input.log = log.log.get();
    input.logSource = "log '" + log.reference.name.toStdString() + "'";
    input.mapping = probeChannelsOf(log);
    // Weights as the page's weight column and the CLI's PROBE:WEIGHT give them (a weight that
    // the CLI dropped would change the cost compared below).
    const std::vector<double> weights{ 2.0, 1.0, 0.5, 1.0, 1.0, 1.0 };
    for (std::size_t k = 0; k < probes.size(); ++k)
      input.logVectors.push_back({ probes[k], weights[k] });
    const twin::ModelUpdateRun gui = twin::updateModel(start, input, twin::ModelUpdateOptions{});
    QCOMPARE(gui.targets.size(), probes.size());
    QVERIFY(gui.result.converged);
    QCOMPARE(gui.result.parameters.size(), std::size_t(1));
    RT_COMPARE_REL(gui.result.parameters.front().value, trueMagnitude, 0.02);

    const nlohmann::json cli = cliJson({ QStringLiteral("update"),
                                         startPath,
                                         QStringLiteral("--params"),
                                         QString::fromStdString(path),
                                         QStringLiteral("--log"),
                                         kSample,
                                         QStringLiteral("--vector-probes"),
                                         QStringLiteral("X1:2,Y1,X2:0.5,Y2,X3,Y3"),
                                         QStringLiteral("--keyphasor"),
                                         QStringLiteral("KP"),
                                         QStringLiteral("--json") });
    const auto& parameter = cli.at("parameters").at(0);
    QCOMPARE(parameter.at("path").get<std::string>(), path);
    RT_COMPARE_REL(parameter.at("initial").get<double>(), 2.0 * trueMagnitude, 1e-12);
    RT_COMPARE_REL(parameter.at("value").get<double>(), gui.result.parameters.front().value, 1e-9);
    RT_COMPARE_REL(cli.at("cost_after").get<double>(), gui.result.costAfter, 1e-9);
    QCOMPARE(cli.at("iterations").get<int>(), gui.result.iterations);

    // A weight that is not a positive number is refused, naming the item.
    for (const QString& bad :
         { QStringLiteral("X1:0,Y1"), QStringLiteral(":2"), QStringLiteral("X1:w") })
    {
      const test::CliRun r = test::runCli(kCli,
                                          { QStringLiteral("update"),
                                            startPath,
                                            QStringLiteral("--params"),
                                            QString::fromStdString(path),
                                            QStringLiteral("--log"),
                                            kSample,
                                            QStringLiteral("--vector-probes"),
                                            bad });
      QCOMPARE(r.exitCode, 2);
      QVERIFY2(r.err.contains("--vector-probes"), r.err.constData());
    }
  }

  void diagnosisOfTheSampleIsTheSameInBoth()
  {
    const model::Rotor rotor = model::readModelFile(kModel.toStdString());
    const LoadedLog log = importAsTheWorkbenchDoes(kSample, rotor);
    const twin::TwinDiagnosisResult gui =
      twin::diagnoseAgainstTwin(twinDiagnosisInputOf(log, rotor), twin::TwinDiagnosisOptions{});
    const nlohmann::json cli = cliJson({ QStringLiteral("diagnose-twin"),
                                         kSample,
                                         QStringLiteral("--model"),
                                         kModel,
                                         QStringLiteral("--keyphasor"),
                                         QStringLiteral("KP"),
                                         QStringLiteral("--json") });

    // The sample was simulated at 1200 rpm; the keyphasor's mean speed finds it within 0.5 rpm.
    QVERIFY(std::abs(gui.speedRpm - 1200.0) < 0.5);
    RT_COMPARE_REL(gui.speedRpm, cli.at("speed_rpm").get<double>(), 1e-12);
    QVERIFY(gui.monitorRan && gui.withPhase);
    QCOMPARE(cli.at("residual_kind").get<std::string>(), std::string("complex"));
    // One choice of orders for both: 1x and 2x of the 6 probes.
    QCOMPARE(gui.orders, (std::vector<int>{ 1, 2 }));
    QCOMPARE(cli.at("orders").get<std::vector<int>>(), gui.orders);
    const auto& residuals = cli.at("residuals");
    QCOMPARE(residuals.size(), std::size_t(12));
    QCOMPARE(gui.residuals.size(), std::size_t(12));
    for (std::size_t i = 0; i < gui.residuals.size(); ++i)
    {
      const auto& g = gui.residuals[i];
      const auto& c = residuals[i];
      QCOMPARE(c.at("probe").get<std::string>(), g.probe);
      QCOMPARE(c.at("order").get<int>(), g.order);
      RT_COMPARE_REL(g.measuredM, c.at("measured_m").get<double>(), 1e-9);
      RT_COMPARE_REL(g.twinM, c.at("twin_m").get<double>(), 1e-9);
      RT_COMPARE_REL(g.residualM, c.at("residual_m").get<double>(), 1e-9);
      RT_COMPARE_REL(g.thresholdM, c.at("threshold_m").get<double>(), 1e-9);
      QCOMPARE(c.at("exceeded").get<bool>(), g.exceeded);
      if (g.phaseValid)
        QVERIFY(std::abs(g.phaseDifferenceDeg - c.at("phase_difference_deg").get<double>()) < 1e-9);
      // The sample is the twin itself: 1x within 1 % of the twin's amplitude.
      if (g.order == 1)
        QVERIFY2(std::abs(g.measuredM - g.twinM) < 0.01 * g.twinM, g.probe.c_str());
    }
    const auto& findings = cli.at("findings");
    QCOMPARE(findings.size(), gui.findings.size());
    QVERIFY(!gui.findings.empty());
    for (std::size_t i = 0; i < gui.findings.size(); ++i)
    {
      const auto& g = gui.findings[i];
      QCOMPARE(findings[i].at("kind").get<std::string>(), g.finding.kind);
      QCOMPARE(findings[i].at("channel").get<std::string>(), g.finding.channel);
      QCOMPARE(findings[i].at("source").get<std::string>(), std::string(twin::toString(g.source)));
      RT_COMPARE_REL(g.finding.confidence, findings[i].at("confidence").get<double>(), 1e-9);
    }
    // The one probe-pairing rule: the three X/Y stations of the thesis model give pair findings.
    int pairs = 0;
    for (const auto& f : gui.findings)
      pairs += f.source == twin::FindingSource::ProbePair;
    QVERIFY(pairs >= 1);
  }

  void bearingDiagnosisOfTheCwruRecordIsTheSameInBoth()
  {
    // No keyphasor and no model probe: the twin's monitor is skipped, the spectral and bearing
    // rules run; the same as the signal layer's own `diagnose` command on the same file.
    // README: SKF 6205-2RS, 9 balls of 0.3126 in on a 1.537 in pitch, about 1797 rpm.
    const model::Rotor rotor = model::readModelFile(kModel.toStdString());
    const LoadedLog log = importAsTheWorkbenchDoes(kInnerRace, rotor);
    twin::TwinDiagnosisOptions options;
    options.vectors.speedRpm = 1797.0;
    options.bearingElements = 9;
    options.bearingElementDiameter = 0.3126;
    options.bearingPitchDiameter = 1.537;
    const twin::TwinDiagnosisResult gui =
      twin::diagnoseAgainstTwin(twinDiagnosisInputOf(log, rotor), options);
    QVERIFY(!gui.monitorRan);
    QVERIFY(gui.residuals.empty());
    const nlohmann::json cli = cliJson({ QStringLiteral("diagnose"),
                                         kInnerRace,
                                         QStringLiteral("--rpm"),
                                         QStringLiteral("1797"),
                                         QStringLiteral("--bearing-geometry"),
                                         QStringLiteral("9,0.3126,1.537,0"),
                                         QStringLiteral("--json") });
    const auto& findings = cli.at("findings");
    QCOMPARE(findings.size(), gui.findings.size());
    bool inner = false;
    for (std::size_t i = 0; i < gui.findings.size(); ++i)
    {
      const auto& g = gui.findings[i].finding;
      QCOMPARE(findings[i].at("kind").get<std::string>(), g.kind);
      RT_COMPARE_REL(g.confidence, findings[i].at("confidence").get<double>(), 1e-9);
      inner = inner || g.kind == "bearing_inner_race";
    }
    QVERIFY(inner);

    // Without a bearing geometry both refuse the record with the same reason.
    const test::CliRun refused = test::runCli(kCli,
                                              { QStringLiteral("diagnose-twin"),
                                                kInnerRace,
                                                QStringLiteral("--model"),
                                                kModel,
                                                QStringLiteral("--rpm"),
                                                QStringLiteral("1797") });
    QVERIFY(refused.exitCode != 0);
    twin::TwinDiagnosisOptions none;
    none.vectors.speedRpm = 1797.0;
    try
    {
      twin::checkDiagnosisInput(twinDiagnosisInputOf(log, rotor), none);
      QFAIL("the CWRU record without a bearing geometry was accepted");
    }
    catch (const std::runtime_error& e)
    {
      const QString why = QString::fromUtf8(e.what());
      QVERIFY2(why.contains(QStringLiteral("no keyphasor")), qPrintable(why));
      QVERIFY2(QString::fromUtf8(refused.err).contains(QStringLiteral("no keyphasor")),
               refused.err.constData());
    }
  }

  void comparisonOfTheSampleIsTheSameInBoth()
  {
    // The shipped sample is the RK 4 thesis model's own simulated run at 1200 rpm (rotortwin-cli
    // simulate), so the model must match it: amplitude ratio chi within 2 % of 1 and the phase
    // difference (measured minus model) within 2 degrees at every probe whose 1x is above
    // 1 um. The CLI (compare --json) and the workbench path (the log as imported, the twin's
    // compareWithModel) agree to 1e-9.
    const model::Rotor rotor = model::readModelFile(kModel.toStdString());
    const LoadedLog log = importAsTheWorkbenchDoes(kSample, rotor);
    twin::ComparisonOptions options;
    options.vectors.keyphasorChannel = "KP";
    const twin::ComparisonResult gui =
      twin::compareWithModel(*log.log, rotor, options, {}, log.reference.name.toStdString());
    const nlohmann::json cli = cliJson({ QStringLiteral("compare"),
                                         kSample,
                                         QStringLiteral("--model"),
                                         kModel,
                                         QStringLiteral("--keyphasor"),
                                         QStringLiteral("KP"),
                                         QStringLiteral("--json") });
    QVERIFY(gui.withPhase);
    QVERIFY(std::abs(gui.speedRpm - 1200.0) < 0.5);
    RT_COMPARE_REL(gui.speedRpm, cli.at("speed_rpm").get<double>(), 1e-12);
    const auto& rows = cli.at("probes");
    QCOMPARE(rows.size(), gui.rows.size());
    QVERIFY(!gui.rows.empty());
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      const auto& g = gui.rows[i];
      QCOMPARE(rows[i].at("probe").get<std::string>(), g.probe);
      RT_COMPARE_REL(g.measuredM, rows[i].at("measured_m").get<double>(), 1e-9);
      RT_COMPARE_REL(g.modelM, rows[i].at("model_m").get<double>(), 1e-9);
      QVERIFY(std::abs(g.phaseDifferenceDeg - rows[i].at("phase_difference_deg").get<double>()) <
              1e-7);
      if (g.modelM > 1e-6)
      {
        QVERIFY2(std::abs(g.chi - 1.0) < 0.02, qPrintable(QString::number(g.chi)));
        QVERIFY2(std::abs(g.phaseDifferenceDeg) < 2.0,
                 qPrintable(QString::number(g.phaseDifferenceDeg)));
      }
    }
  }

  void modesOfTheCantileverAreTheSameInBoth()
  {
    // The real hammer-test FFT of a steel cantilever (tests/data/real/cantilever-impulse-fft,
    // LabVIEW .lvm, magnitude in dB; its source states natural frequencies 6.62, 41.4 and
    // 117.5 Hz). The workbench path: the log as the Import panel maps it, the request the Modal
    // panel builds from its widgets (spectrum channel, band 3-150 Hz, automatic method), the use
    // case. The CLI: identify with the same band. Same numbers to 1e-9 relative (the same library
    // calls on the same values); the three source frequencies within 1 % (about a line at 6.6 Hz).
    const model::Rotor rotor = model::readModelFile(kModel.toStdString());
    const LoadedLog log = importAsTheWorkbenchDoes(kCantilever, rotor);
    QVERIFY(!log.log->spectra.empty());
    const QString channel =
      QStringLiteral("[spectrum] ") + QString::fromStdString(log.log->spectra.front().name);
    const ModalRequest request = modalRequestOf(log, channel, 3.0, 150.0);
    const twin::ModeIdentificationResult gui =
      twin::identifyModes(std::vector<const io::RigLog*>{ request.log.get() }, request.options);
    const nlohmann::json cli = cliJson({ QStringLiteral("identify"),
                                         kCantilever,
                                         QStringLiteral("--band"),
                                         QStringLiteral("3:150"),
                                         QStringLiteral("--json") });
    QCOMPARE(cli.at("method").get<std::string>(), signal::toString(gui.method));
    QCOMPARE(cli.at("input").get<std::string>(), twin::toString(gui.input));
    QCOMPARE(gui.rows.size(), std::size_t(1));
    const auto& modes = cli.at("channels").at(0).at("modes");
    QCOMPARE(modes.size(), gui.rows.front().size());
    for (std::size_t i = 0; i < modes.size(); ++i)
    {
      const auto& row = gui.rows.front()[i];
      RT_COMPARE_REL(row.frequencyHz, modes[i].at("frequency_hz").get<double>(), 1e-9);
      RT_COMPARE_REL(row.dampingRatio, modes[i].at("damping_ratio").get<double>(), 1e-9);
      RT_COMPARE_REL(row.amplitude, modes[i].at("amplitude").get<double>(), 1e-9);
    }
    for (const double expected : { 6.62, 41.4, 117.5 })
    {
      double best = 1e9;
      for (const auto& row : gui.rows.front())
        best = std::min(best, std::abs(row.frequencyHz - expected));
      QVERIFY2(best <= 0.01 * expected, qPrintable(QString::number(expected)));
    }
  }

  /// Issue 10 item 2: `rotortwin-cli modal|campbell|critical-speeds|unbalance --json` and
  /// `simulate [--speed-control] --json` print a run document; read by the workbench's project code
  /// as a run (readRunDocumentFile, what opening a CLI result does) it equals the run the
  /// simulation panel's job makes of the same analysis on the shipped model (AnalysisJobs: the same
  /// library calls on the same speeds), and the workbench's run written out reads back in the CLI's
  /// format. Modes, the Campbell diagram, the unbalance sweep, the time response at constant speed
  /// (with the weight and a breathing crack too) and the speed-controlled run (one twin use case
  /// each, twin/ModelRuns.h) to the last bit but for the wall time; critical speeds
  /// within 0.02 rpm (both searches stop within sim::CriticalSpeedOptions::toleranceRpm = 0.01 rpm
  /// of the root).
  void cliResultsOpenAsTheWorkbenchsRuns_data()
  {
    QTest::addColumn<QString>("analysis");
    QTest::addColumn<QStringList>("cli");
    QTest::addColumn<bool>("crack"); // the panel's Breathing crack at 0.28 m, a/D 0.3, weight on
    QTest::newRow("modes") << QStringLiteral("modes")
                           << QStringList{ QStringLiteral("modal"),       kModel,
                                           QStringLiteral("--speed-rpm"), QStringLiteral("1200"),
                                           QStringLiteral("--modes"),     QStringLiteral("8"),
                                           QStringLiteral("--json") }
                           << false;
    QTest::newRow("campbell")
      << QStringLiteral("campbell")
      << QStringList{ QStringLiteral("campbell"),     kModel,
                      QStringLiteral("--speeds-rpm"), QStringLiteral("0:6000:101"),
                      QStringLiteral("--orders"),     QStringLiteral("1,2"),
                      QStringLiteral("--modes"),      QStringLiteral("8"),
                      QStringLiteral("--json") }
      << false;
    QTest::newRow("critical-speeds")
      << QStringLiteral("critical-speeds")
      << QStringList{ QStringLiteral("critical-speeds"), kModel,
                      QStringLiteral("--max-rpm"),       QStringLiteral("6000"),
                      QStringLiteral("--orders"),        QStringLiteral("1,2"),
                      QStringLiteral("--modes"),         QStringLiteral("8"),
                      QStringLiteral("--json") }
      << false;
    // The sweep of the panel (0 to 6000 rpm, 101 speeds, refined) with its operating speed.
    QTest::newRow("unbalance") << QStringLiteral("unbalance")
                               << QStringList{ QStringLiteral("unbalance"),
                                               kModel,
                                               QStringLiteral("--speeds-rpm"),
                                               QStringLiteral("0:6000:101"),
                                               QStringLiteral("--operating-rpm"),
                                               QStringLiteral("1200"),
                                               QStringLiteral("--json") }
                               << false;
    // A constant reference of 1200 rpm from 1200 rpm, 1 s at 2048 Hz, gains designed for a
    // 2 Hz loop (the panel's Kp = Ki = 0), torque limit of 100 rad/s^2 (both defaults).
    QTest::newRow("speed-control")
      << QStringLiteral("speed-control")
      << QStringList{ QStringLiteral("simulate"),        kModel,
                      QStringLiteral("--speed-rpm"),     QStringLiteral("1200"),
                      QStringLiteral("--duration"),      QStringLiteral("1"),
                      QStringLiteral("--rate"),          QStringLiteral("2048"),
                      QStringLiteral("--speed-control"), QStringLiteral("--out"),
                      QStringLiteral("OUT.csv"),         QStringLiteral("--json") }
      << false;
    // At 1200 rpm, 1 s at 2048 Hz, 8 modes: the panel's operating speed, duration, rate and
    // modes.
    QTest::newRow("time-response")
      << QStringLiteral("time-response")
      << QStringList{ QStringLiteral("simulate"),    kModel,
                      QStringLiteral("--speed-rpm"), QStringLiteral("1200"),
                      QStringLiteral("--duration"),  QStringLiteral("1"),
                      QStringLiteral("--rate"),      QStringLiteral("2048"),
                      QStringLiteral("--modes"),     QStringLiteral("8"),
                      QStringLiteral("--out"),       QStringLiteral("OUT.csv"),
                      QStringLiteral("--json") }
      << false;
    QTest::newRow("time-response with a crack")
      << QStringLiteral("time-response")
      << QStringList{ QStringLiteral("simulate"),    kModel,
                      QStringLiteral("--speed-rpm"), QStringLiteral("1200"),
                      QStringLiteral("--duration"),  QStringLiteral("1"),
                      QStringLiteral("--rate"),      QStringLiteral("2048"),
                      QStringLiteral("--gravity"),   QStringLiteral("--crack-position"),
                      QStringLiteral("0.28"),        QStringLiteral("--crack-depth"),
                      QStringLiteral("0.3"),         QStringLiteral("--out"),
                      QStringLiteral("OUT.csv"),     QStringLiteral("--json") }
      << true;
  }

  void cliResultsOpenAsTheWorkbenchsRuns()
  {
    QFETCH(QString, analysis);
    QFETCH(QStringList, cli);
    QFETCH(bool, crack);
    QTemporaryDir dir;
    cli.replaceInStrings(QStringLiteral("OUT.csv"), dir.filePath(QStringLiteral("run.csv")));
    const test::CliRun r = test::runCli(kCli, cli);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QString path = dir.filePath(QStringLiteral("cli-run.json"));
    {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write(r.out);
    }
    const RunRecord opened = readRunDocumentFile(path, QStringLiteral("from the CLI"));
    QCOMPARE(opened.analysis, analysis);
    QCOMPARE(opened.name, QStringLiteral("from the CLI"));

    // The workbench's job with the panel's settings for the same analysis: 0 to 6000 rpm, 101
    // speeds, 8 modes, the operating speed 1200 rpm; its critical speeds are of orders 1 and 2.
    const model::Rotor rotor = model::readModelFile(kModel.toStdString());
    AnalysisParameters p;
    p.speedFromRpm = 0.0;
    p.speedToRpm = 6000.0;
    p.speedCount = 101;
    p.operatingSpeedRpm = 1200.0;
    p.modeCount = 8;
    p.profile = ReferenceProfile::Constant;
    p.constantSpeedRpm = 1200.0;
    p.kpNmsPerRad = 0.0;
    p.kiNmPerRad = 0.0;
    p.durationS = 1.0;
    p.sampleRateHz = 2048.0;
    p.gravity = crack;
    p.crack = crack;
    p.crackPositionM = 0.28;
    p.crackDepthRatio = 0.3;
    const AnalysisKind* kind = findAnalysis(analysis);
    QVERIFY(kind);
    twin::RunResult gui = kind->run(rotor, p, AnalysisContext{});
    twin::RunResult cliRun = *opened.result;
    // The wall times differ; everything else is the library's numbers.
    std::visit([](auto& g) { g.computeMs = 0.0; }, gui);
    std::visit([](auto& c) { c.computeMs = 0.0; }, cliRun);
    auto criticalOf = [](twin::RunResult& run) -> std::vector<twin::RunCriticalSpeed>*
    {
      if (auto* c = std::get_if<twin::CampbellRun>(&run))
        return &c->criticalSpeeds;
      if (auto* c = std::get_if<twin::CriticalSpeedsRun>(&run))
        return &c->criticalSpeeds;
      return nullptr;
    };
    if (auto* guiSpeeds = criticalOf(gui))
    {
      auto* cliSpeeds = criticalOf(cliRun);
      QVERIFY(cliSpeeds);
      QVERIFY(guiSpeeds->size() >= 4); // 1x and 2x, forward and backward, below 6000 rpm
      QCOMPARE(cliSpeeds->size(), guiSpeeds->size());
      for (std::size_t i = 0; i < guiSpeeds->size(); ++i)
      {
        const twin::RunCriticalSpeed& g = (*guiSpeeds)[i];
        twin::RunCriticalSpeed& c = (*cliSpeeds)[i];
        QVERIFY2(std::abs(c.speedRpm - g.speedRpm) <= 0.02,
                 qPrintable(QStringLiteral("critical %1: CLI %2 rpm, workbench %3 rpm")
                              .arg(i)
                              .arg(c.speedRpm, 0, 'f', 4)
                              .arg(g.speedRpm, 0, 'f', 4)));
        QCOMPARE(c.order, g.order);
        QCOMPARE(c.track, g.track);
        QCOMPARE(twin::whirlName(c.whirl), twin::whirlName(g.whirl));
        RT_COMPARE_REL(c.dampedFrequencyHz, g.dampedFrequencyHz, 1e-5);
        c = g; // compared; the rest of the run must be equal to the bit
      }
    }
    QVERIFY2(
      cliRun == gui,
      qPrintable(QStringLiteral("the CLI's %1 run differs from the workbench's").arg(analysis)));

    // And the other way round: the workbench's run as a document reads back as the same run.
    RunRecord workbenchRun = runRecordOf(gui);
    const twin::RunResult back =
      twin::readRunDocumentText(runDocumentJson(workbenchRun).toStdString(), "exported.json");
    QVERIFY(back == gui);
  }
};

QTEST_GUILESS_MAIN(FrontEndsAgreeTest)
#include "FrontEndsAgreeTest.moc"
