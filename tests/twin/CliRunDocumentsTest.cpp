/// `rotortwin-cli unbalance --json` and `simulate [--speed-control] --json` print run documents
/// (twin/RunDocument.h, docs/run-format.md) made by the twin use cases (twin/ModelRuns.h):
/// - schema: every field docs/run-format.md lists for the analysis is there with its JSON kind
///   (numbers, arrays of one entry per speed or sample, objects), beside format "rotortwin-run"
///   and schema_version 1;
/// - round trip: the CLI's output read by twin::readRunDocument equals, to the last bit, the run
///   the twin use case makes in this process from the same options (only the wall time
///   differs), and written again and read back it is the same run;
/// - independent references: the unbalance response of the RK 4 thesis model peaks at its 1x
///   forward critical speed with a 90 deg phase lag at the X probes (Jeffcott rotor: the
///   unbalance response of a lightly damped mode peaks at w_n / sqrt(1 - 2 zeta^2), here within
///   0.014 % of w_n for zeta = 0.0116, with the displacement lagging the unbalance by 90 deg;
///   Childs, Turbomachinery Rotordynamics, 1993, ch. 3; Genta, Dynamics of Rotating Systems,
///   2005, sec. 4.2); the speed-controlled run at a held 1200 rpm has keyphasor pulses every
///   60 / 1200 = 0.05 s (a PI loop has no steady speed error) and its 1x amplitude equals the
///   steady harmonic solution of the same model within 1 %; the constant-speed time response
///   has its pulses exactly 60 / 1200 s apart and the same 1x within 1 %, and with a breathing
///   crack under the rotor's weight (a weight-dominated hinge crack is open about half of each
///   turn: Gasch, J. Sound Vib. 160 (1993) 313-332) its mean open fraction is 0.5 +- 0.1.
#include "CliRun.h"
#include "TestSupport.h"

#include "core/Conventions.h"
#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/RotorAssembler.h"
#include "sim/SpeedControlledRun.h"
#include "sim/UnbalanceResponse.h"
#include "twin/ModelRuns.h"
#include "twin/RunDocument.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <complex>
#include <map>
#include <string>

using namespace rotortwin;

namespace
{
const QString kCli = QStringLiteral(ROTORTWIN_CLI);
const std::string kModel = ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json";

twin::RunJson cliDocument(const QStringList& args)
{
  const test::CliRun r = test::runCli(kCli, args);
  if (r.exitCode != 0)
    qWarning("%s", r.err.constData());
  [&] { QCOMPARE(r.exitCode, 0); }();
  return twin::RunJson::parse(r.out.toStdString());
}

/// The JSON kinds of docs/run-format.md's table.
enum class Kind
{
  Number,
  Integer,
  Boolean,
  String,
  Numbers, ///< an array of numbers (null allowed: a non-finite value)
  Objects,
  Object,
  Rows, ///< an array of arrays of numbers
};

bool hasKind(const twin::RunJson& v, Kind kind)
{
  switch (kind)
  {
    case Kind::Number:
      return v.is_number() || v.is_null();
    case Kind::Integer:
      return v.is_number_integer();
    case Kind::Boolean:
      return v.is_boolean();
    case Kind::String:
      return v.is_string();
    case Kind::Numbers:
      if (!v.is_array())
        return false;
      for (const auto& e : v)
        if (!(e.is_number() || e.is_null()))
          return false;
      return true;
    case Kind::Objects:
      if (!v.is_array())
        return false;
      for (const auto& e : v)
        if (!e.is_object())
          return false;
      return true;
    case Kind::Object:
      return v.is_object();
    case Kind::Rows:
      if (!v.is_array())
        return false;
      for (const auto& row : v)
        if (!hasKind(row, Kind::Numbers))
          return false;
      return true;
  }
  return false;
}

using Fields = std::map<std::string, Kind>;

/// Empty when `object` has every field with its kind; else the first problem, with its path.
std::string schemaProblem(const twin::RunJson& object, const Fields& fields, const std::string& at)
{
  for (const auto& [name, kind] : fields)
  {
    if (!object.contains(name))
      return at + "/" + name + ": missing";
    if (!hasKind(object.at(name), kind))
      return at + "/" + name + ": of the wrong kind (" + object.at(name).type_name() + ")";
  }
  return {};
}

#define RT_SCHEMA(object, fields, at)                                                              \
  do                                                                                               \
  {                                                                                                \
    const std::string problem_ = schemaProblem(object, fields, at);                                \
    QVERIFY2(problem_.empty(), problem_.c_str());                                                  \
  } while (false)

/// The header every run document has.
void checkHeader(const twin::RunJson& doc, const char* analysis)
{
  QCOMPARE(doc.at("format").get<std::string>(), std::string("rotortwin-run"));
  QCOMPARE(doc.at("schema_version").get<int>(), 1);
  QCOMPARE(doc.at("analysis").get<std::string>(), std::string(analysis));
}
/// The 1x amplitude of each probe trace of a run at 1200 rpm sampled at 2048 Hz, over its last
/// 20 revolutions (0.05 s x 20 = 1 s, 2048 samples: R = (2/N) sum r_k e^{-i Omega t_k}), against
/// the steady harmonic solution of the full model within 1 %.
void checkOneTimesOfTheLastSecond(const model::Rotor& rotor,
                                  const std::vector<twin::RunTrace>& probes)
{
  const sim::RotorAssembler assembler(rotor);
  sim::UnbalanceResponseOptions ho;
  ho.reduced = false;
  ho.refine = false;
  const auto steady = sim::UnbalanceResponse(assembler, sim::unbalanceLoads(rotor), 1200.0, ho)
                        .sweep({ 1200.0 })
                        .front();
  const double omega = radPerSFromRpm(1200.0);
  QCOMPARE(probes.size(), std::size_t(6));
  for (std::size_t j = 0; j < probes.size(); ++j)
  {
    const auto& x = probes[j].values;
    const std::size_t n = 2048;
    QVERIFY(x.size() >= n);
    std::complex<double> sum = 0.0;
    for (std::size_t k = x.size() - n; k < x.size(); ++k)
      sum += x[k] * std::polar(1.0, -omega * static_cast<double>(k) / 2048.0);
    const double amplitude = std::abs(2.0 * sum / static_cast<double>(n));
    RT_COMPARE_REL(amplitude, steady.amplitudeM(0, static_cast<Eigen::Index>(j)), 0.01);
  }
}
} // namespace

class CliRunDocumentsTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void unbalanceIsARunDocument()
  {
    const twin::RunJson doc = cliDocument({ QStringLiteral("unbalance"),
                                            QString::fromStdString(kModel),
                                            QStringLiteral("--speeds-rpm"),
                                            QStringLiteral("0:6000:61"),
                                            QStringLiteral("--operating-rpm"),
                                            QStringLiteral("1200"),
                                            QStringLiteral("--json") });
    checkHeader(doc, "unbalance");
    // docs/run-format.md, analysis "unbalance".
    RT_SCHEMA(doc,
              (Fields{ { "speeds_rpm", Kind::Numbers },
                       { "probes", Kind::Objects },
                       { "peak_speeds_rpm", Kind::Numbers },
                       { "operating_speed_rpm", Kind::Number },
                       { "compute_ms", Kind::Number } }),
              "");
    const std::size_t speeds = doc.at("speeds_rpm").size();
    QVERIFY(speeds > 61); // refined near the resonances
    QCOMPARE(doc.at("probes").size(), std::size_t(6));
    for (std::size_t k = 0; k < doc.at("probes").size(); ++k)
    {
      const auto& p = doc.at("probes")[k];
      const std::string at = "/probes/" + std::to_string(k);
      RT_SCHEMA(p,
                (Fields{ { "name", Kind::String },
                         { "amplitude_m", Kind::Numbers },
                         { "phase_lag_deg", Kind::Numbers },
                         { "operating_re_m", Kind::Number },
                         { "operating_im_m", Kind::Number } }),
                at);
      QCOMPARE(p.at("amplitude_m").size(), speeds);
      QCOMPARE(p.at("phase_lag_deg").size(), speeds);
    }

    // Round trip: the document is the twin use case's run, to the last bit.
    twin::RunResult read = twin::readRunDocument(doc);
    QVERIFY(std::holds_alternative<twin::UnbalanceRun>(read));
    auto run = std::get<twin::UnbalanceRun>(read);
    QVERIFY(std::get<twin::UnbalanceRun>(twin::readRunDocument(twin::writeRunDocument(run))) ==
            run);
    const model::Rotor rotor = model::readModelFile(kModel);
    twin::UnbalanceSweepOptions options;
    options.speedsRpm.clear();
    for (int i = 0; i < 61; ++i)
      options.speedsRpm.push_back(6000.0 * static_cast<double>(i) / 60.0);
    options.operatingSpeedRpm = 1200.0;
    twin::UnbalanceRun here = twin::sweepUnbalance(rotor, options).run;
    here.computeMs = run.computeMs = 0.0;
    QVERIFY2(run == here, "the CLI's unbalance run differs from the twin use case's");

    // The operating phasor is the sweep's point at 1200 rpm (the operating speed is on it,
    // solved the same way).
    std::size_t at1200 = speeds;
    for (std::size_t s = 0; s < speeds; ++s)
      if (run.speedsRpm[s] == 1200.0)
        at1200 = s;
    QVERIFY(at1200 < speeds);
    for (const auto& p : run.probes)
      RT_COMPARE_REL(std::abs(p.operatingPhasorM), p.amplitudeM[at1200], 1e-12);

    // Jeffcott: the X probes (at 0 deg, the unbalance at 0 deg) peak at the forward 1x
    // critical speed (sim::findCriticalSpeeds through `critical-speeds --json`, an eigenvalue
    // search, not the harmonic solve) within 0.5 %; X2 at mid-span, where the first forward
    // mode dominates as in the Jeffcott rotor, lags 90 +- 3 deg there. (The outboard X3 lags
    // 96 deg: the backward mode of the split critical, 27 rpm below, adds to it.)
    const twin::RunJson crit = cliDocument({ QStringLiteral("critical-speeds"),
                                             QString::fromStdString(kModel),
                                             QStringLiteral("--max-rpm"),
                                             QStringLiteral("3000"),
                                             QStringLiteral("--json") });
    double forwardRpm = 0.0;
    for (const auto& c : crit.at("critical_speeds"))
      if (c.at("whirl") == "forward" && forwardRpm == 0.0)
        forwardRpm = c.at("speed_rpm").get<double>();
    QVERIFY(forwardRpm > 1000.0);
    for (const auto& p : run.probes)
    {
      if (p.name.front() != 'X')
        continue;
      std::size_t peak = 0;
      for (std::size_t s = 0; s < speeds; ++s)
        if (run.speedsRpm[s] < 3000.0 && p.amplitudeM[s] > p.amplitudeM[peak])
          peak = s;
      RT_COMPARE_REL(run.speedsRpm[peak], forwardRpm, 0.005);
      if (p.name != "X2")
        continue;
      QVERIFY2(std::abs(p.phaseLagDeg[peak] - 90.0) < 3.0,
               qPrintable(QStringLiteral("%1 lags %2 deg at its peak")
                            .arg(QString::fromStdString(p.name))
                            .arg(p.phaseLagDeg[peak])));
    }
  }

  void speedControlIsARunDocument()
  {
    QTemporaryDir dir;
    const twin::RunJson doc = cliDocument({ QStringLiteral("simulate"),
                                            QString::fromStdString(kModel),
                                            QStringLiteral("--speed-rpm"),
                                            QStringLiteral("1200"),
                                            QStringLiteral("--duration"),
                                            QStringLiteral("2"),
                                            QStringLiteral("--rate"),
                                            QStringLiteral("2048"),
                                            QStringLiteral("--speed-control"),
                                            QStringLiteral("--out"),
                                            dir.filePath(QStringLiteral("run.csv")),
                                            QStringLiteral("--json") });
    checkHeader(doc, "speed-control");
    // docs/run-format.md, analysis "speed-control".
    RT_SCHEMA(doc,
              (Fields{ { "sample_rate_hz", Kind::Number },
                       { "duration_s", Kind::Number },
                       { "probes", Kind::Objects },
                       { "shaft_speed_rpm", Kind::Numbers },
                       { "reference_rpm", Kind::Numbers },
                       { "motor_torque_nm", Kind::Numbers },
                       { "controller", Kind::Object },
                       { "final_speed_rpm", Kind::Number },
                       { "lateral_basis_size", Kind::Integer },
                       { "keyphasor_times_s", Kind::Numbers },
                       { "orbits", Kind::Objects },
                       { "waterfalls", Kind::Objects },
                       { "spectra", Kind::Objects },
                       { "compute_ms", Kind::Number } }),
              "");
    RT_SCHEMA(doc.at("controller"),
              (Fields{ { "kp_nms_per_rad", Kind::Number },
                       { "ki_nm_per_rad", Kind::Number },
                       { "torque_limit_nm", Kind::Number },
                       { "drive_inertia_kg_m2", Kind::Number } }),
              "/controller");
    const std::size_t samples = 2 * 2048 + 1;
    QCOMPARE(doc.at("shaft_speed_rpm").size(), samples);
    for (const auto& p : doc.at("probes"))
    {
      RT_SCHEMA(p, (Fields{ { "name", Kind::String }, { "samples_m", Kind::Numbers } }), "/probes");
      QCOMPARE(p.at("samples_m").size(), samples);
    }
    for (const auto& o : doc.at("orbits"))
      RT_SCHEMA(o,
                (Fields{ { "name", Kind::String },
                         { "group", Kind::String },
                         { "filtered", Kind::Boolean },
                         { "x", Kind::Numbers },
                         { "y", Kind::Numbers },
                         { "keyphasor_indices", Kind::Numbers } }),
                "/orbits");
    for (const auto& w : doc.at("waterfalls"))
      RT_SCHEMA(w,
                (Fields{ { "name", Kind::String },
                         { "row_title", Kind::String },
                         { "frequency_hz", Kind::Numbers },
                         { "rows", Kind::Numbers },
                         { "amplitude", Kind::Rows } }),
                "/waterfalls");
    for (const auto& s : doc.at("spectra"))
      RT_SCHEMA(s,
                (Fields{ { "name", Kind::String },
                         { "frequency_hz", Kind::Numbers },
                         { "amplitude_m", Kind::Numbers } }),
                "/spectra");
    QCOMPARE(doc.at("orbits").size(), std::size_t(6)); // 3 stations: direct and 1x-filtered
    QCOMPARE(doc.at("spectra").size(), std::size_t(6));

    // Round trip, and the run equals the twin use case's on the same options (the CLI's
    // defaults: start at the set point, gains designed for 2 Hz, torque limit of 100 rad/s^2).
    twin::RunResult read = twin::readRunDocument(doc);
    QVERIFY(std::holds_alternative<twin::SpeedControlRun>(read));
    auto run = std::get<twin::SpeedControlRun>(read);
    QVERIFY(std::get<twin::SpeedControlRun>(twin::readRunDocument(twin::writeRunDocument(run))) ==
            run);
    const model::Rotor rotor = model::readModelFile(kModel);
    const auto system = sim::SpeedControlledSystem::fromRotor(rotor);
    sim::SpeedControlledRunOptions o;
    const double omega = radPerSFromRpm(1200.0);
    o.referenceRadPerS = [omega](double) { return omega; };
    o.initialSpeedRadPerS = omega;
    o.durationS = 2.0;
    o.sampleRateHz = 2048.0;
    twin::SpeedControlRun here =
      twin::speedControlRunOf(rotor, system, sim::runSpeedControlled(system, o), 2048.0, 2.0);
    here.computeMs = run.computeMs = 0.0;
    QVERIFY2(run == here, "the CLI's speed-controlled run differs from the twin use case's");

    // Held at 1200 rpm: pulses 0.05 s apart in the second second, to 1e-4 s.
    QVERIFY(run.keyphasorTimesS.size() > 30);
    for (std::size_t k = 1; k < run.keyphasorTimesS.size(); ++k)
      if (run.keyphasorTimesS[k - 1] > 1.0)
        QVERIFY(std::abs(run.keyphasorTimesS[k] - run.keyphasorTimesS[k - 1] - 0.05) < 1e-4);
    QVERIFY(std::abs(run.finalSpeedRpm - 1200.0) < 0.5);

    // The 1x amplitude of each probe over the last 20 revolutions (0.05 s x 20 = 1 s, 2048
    // samples: R = (2/N) sum r_k e^{-i Omega t_k}) against the steady harmonic solution.
    checkOneTimesOfTheLastSecond(rotor, run.probes);
  }

  void timeResponseIsARunDocument()
  {
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("run.csv"));
    const QStringList args{ QStringLiteral("simulate"),    QString::fromStdString(kModel),
                            QStringLiteral("--speed-rpm"), QStringLiteral("1200"),
                            QStringLiteral("--duration"),  QStringLiteral("2"),
                            QStringLiteral("--rate"),      QStringLiteral("2048"),
                            QStringLiteral("--modes"),     QStringLiteral("8"),
                            QStringLiteral("--out"),       csv,
                            QStringLiteral("--json") };
    const twin::RunJson doc = cliDocument(args);
    checkHeader(doc, "time-response");
    // docs/run-format.md, analysis "time-response".
    RT_SCHEMA(doc,
              (Fields{ { "speed_rpm", Kind::Number },
                       { "sample_rate_hz", Kind::Number },
                       { "duration_s", Kind::Number },
                       { "method", Kind::String },
                       { "unbalance", Kind::Boolean },
                       { "gravity", Kind::Boolean },
                       { "system_dofs", Kind::Integer },
                       { "basis_size", Kind::Integer },
                       { "truncation_error_estimate", Kind::Number },
                       { "probes", Kind::Objects },
                       { "keyphasor_times_s", Kind::Numbers },
                       { "orbits", Kind::Objects },
                       { "waterfalls", Kind::Objects },
                       { "spectra", Kind::Objects },
                       { "crack_open_fraction", Kind::Numbers },
                       { "compute_ms", Kind::Number } }),
              "");
    QVERIFY(doc.at("force").is_null());
    QVERIFY(doc.at("crack").is_null());
    QVERIFY(doc.at("crack_open_fraction").empty());
    QCOMPARE(doc.at("orbits").size(), std::size_t(6)); // 3 stations: direct and 1x-filtered
    QCOMPARE(doc.at("spectra").size(), std::size_t(6));
    QCOMPARE(doc.at("waterfalls").size(), std::size_t(3));
    // The summary's figures stay beside the run's fields.
    QVERIFY(doc.at("probes").at(0).contains("rms_m"));
    QCOMPARE(doc.at("samples").get<std::size_t>(), std::size_t(2 * 2048 + 1));

    twin::RunResult read = twin::readRunDocument(doc);
    QVERIFY(std::holds_alternative<twin::TimeResponseRun>(read));
    auto run = std::get<twin::TimeResponseRun>(read);
    QVERIFY(std::get<twin::TimeResponseRun>(twin::readRunDocument(twin::writeRunDocument(run))) ==
            run);
    QCOMPARE(run.basisSize > 0, true);
    QVERIFY(run.truncationErrorEstimate && std::isfinite(*run.truncationErrorEstimate));
    const model::Rotor rotor = model::readModelFile(kModel);
    twin::TimeResponseOptions o;
    o.speedRpm = 1200.0;
    o.durationS = 2.0;
    o.sampleRateHz = 2048.0;
    o.modeCount = 8;
    twin::TimeResponseRun here = twin::runTimeResponse(rotor, o).run;
    here.computeMs = run.computeMs = 0.0;
    QVERIFY2(run == here, "the CLI's time response differs from the twin use case's");

    // Constant speed: a pulse every 60 / 1200 = 0.05 s from t = 0 (shaft angle zero at the
    // start), to 1e-9 s (the 41st falls on the last sample, where round-off decides whether the
    // turn is passed).
    QVERIFY(run.keyphasorTimesS.size() == 40 || run.keyphasorTimesS.size() == 41);
    for (std::size_t k = 0; k < run.keyphasorTimesS.size(); ++k)
      QVERIFY(std::abs(run.keyphasorTimesS[k] - 0.05 * static_cast<double>(k)) < 1e-9);

    // The 1x over the last 20 revolutions against the steady harmonic solution (full model).
    for (const auto& p : run.probes)
      QCOMPARE(p.values.size(), std::size_t(2 * 2048 + 1));
    checkOneTimesOfTheLastSecond(rotor, run.probes);
  }

  void crackedTimeResponseIsARunDocument()
  {
    QTemporaryDir dir;
    const twin::RunJson doc = cliDocument({ QStringLiteral("simulate"),
                                            QString::fromStdString(kModel),
                                            QStringLiteral("--speed-rpm"),
                                            QStringLiteral("900"),
                                            QStringLiteral("--duration"),
                                            QStringLiteral("0.5"),
                                            QStringLiteral("--rate"),
                                            QStringLiteral("2000"),
                                            QStringLiteral("--gravity"),
                                            QStringLiteral("--crack-position"),
                                            QStringLiteral("0.28"),
                                            QStringLiteral("--crack-depth"),
                                            QStringLiteral("0.3"),
                                            QStringLiteral("--out"),
                                            dir.filePath(QStringLiteral("crack.csv")),
                                            QStringLiteral("--json") });
    checkHeader(doc, "time-response");
    RT_SCHEMA(doc.at("crack"),
              (Fields{ { "position_m", Kind::Number },
                       { "depth_ratio", Kind::Number },
                       { "angle_deg", Kind::Number },
                       { "model", Kind::String },
                       { "stiffness_loss_xi", Kind::Number },
                       { "stiffness_loss_eta", Kind::Number },
                       { "element_start_m", Kind::Number },
                       { "element_length_m", Kind::Number },
                       { "mean_open_fraction", Kind::Number }, // the summary's, merged
                       { "healthy_static_m", Kind::Numbers } }),
              "/crack");
    const auto run = std::get<twin::TimeResponseRun>(twin::readRunDocument(doc));
    QVERIFY(run.crack.has_value());
    QCOMPARE(run.method, std::string("newmark"));
    QVERIFY(run.gravity && run.unbalance);
    QCOMPARE(run.crack->model, std::string("hinge"));
    QCOMPARE(run.crackOpenFraction.size(), run.probes.front().values.size());
    double sum = 0.0;
    for (double f : run.crackOpenFraction)
    {
      QVERIFY(f >= 0.0 && f <= 1.0);
      sum += f;
    }
    const double mean = sum / static_cast<double>(run.crackOpenFraction.size());
    QVERIFY2(std::abs(mean - 0.5) < 0.1, qPrintable(QStringLiteral("mean open %1").arg(mean)));
    RT_COMPARE_REL(doc.at("crack").at("mean_open_fraction").get<double>(), mean, 1e-12);
  }
};

QTEST_GUILESS_MAIN(CliRunDocumentsTest)
#include "CliRunDocumentsTest.moc"
