// Work autosaved by the build before project version 2 is not lost: a recovery set that build
// left (its project file of version 1, each run's data in the layout of that version in a CBOR
// file of its own) is offered at the next start, read as project files of version 1 are (runs
// converted, ProjectVersion1.h) and shown with its runs' numbers; its files stay until the user
// has answered and until the first autosave has written the runs anew; a set that cannot be
// read says which file and why, and is kept. The sets are written here exactly as
// RecoveryFiles::write and the analysis jobs wrote them before commit 62da2fb (`git show
// 62da2fb^:src/workbench/RecoveryFiles.cpp`, `.../AnalysisJobs.cpp`, `.../Project.cpp`), from
// runs of today's analyses on the shipped RK 4 model. The question and the error are answered
// with the mouse on the real message boxes. Needs a display (xvfb-run).
#include "GuiTestSupport.h"
#include "model/ModelFile.h"
#include "twin/RunDocument.h"
#include "workbench/AnalysisJobs.h"
#include "workbench/LiveTuner.h"
#include "workbench/MainWindow.h"
#include "workbench/RecoveryFiles.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QCborMap>
#include <QCborValue>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>

#include <functional>
#include <map>
#include <memory>

using namespace rotortwin::workbench;
namespace twin = rotortwin::twin;
namespace model = rotortwin::model;

namespace
{
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");

QString whirlText(rotortwin::sim::Whirl whirl)
{
  return QString::fromStdString(twin::whirlName(whirl));
}

/// A critical speed as version 1's criticalSpeedArray wrote it.
QJsonObject version1CriticalSpeed(const twin::RunCriticalSpeed& c)
{
  return QJsonObject{ { QStringLiteral("label"),
                        QStringLiteral("%1x %2 %3 rpm")
                          .arg(c.order)
                          .arg(whirlText(c.whirl))
                          .arg(c.speedRpm, 0, 'f', 0) },
                      { QStringLiteral("speed_rpm"), c.speedRpm },
                      { QStringLiteral("frequency_hz"), c.dampedFrequencyHz },
                      { QStringLiteral("order"), c.order },
                      { QStringLiteral("mode"), static_cast<int>(c.track) + 1 },
                      { QStringLiteral("whirl"), whirlText(c.whirl) },
                      { QStringLiteral("damping_ratio"), c.dampingRatio } };
}

QJsonArray version1CriticalSpeeds(const std::vector<twin::RunCriticalSpeed>& list)
{
  QJsonArray out;
  for (const auto& c : list)
    out.append(version1CriticalSpeed(c));
  return out;
}

QJsonArray numbers(const std::vector<double>& values)
{
  QJsonArray out;
  for (double v : values)
    out.append(v);
  return out;
}

QJsonArray shape(const std::vector<std::complex<double>>& values)
{
  QJsonArray out;
  for (const auto& v : values)
    out.append(QJsonArray{ v.real(), v.imag() });
  return out;
}

/// The run's "data" in the layout of version 1 (runModes, runCampbell, runCriticalSpeeds).
QJsonObject version1DataOf(const twin::RunResult& result)
{
  QJsonObject data;
  if (const auto* modes = std::get_if<twin::ModesRun>(&result))
  {
    data[QStringLiteral("node_positions_m")] = numbers(modes->nodePositionsM);
    QJsonArray list;
    for (const auto& m : modes->modes)
      list.append(QJsonObject{ { QStringLiteral("natural_frequency_hz"), m.naturalFrequencyHz },
                               { QStringLiteral("damped_frequency_hz"), m.dampedFrequencyHz },
                               { QStringLiteral("damping_ratio"), m.dampingRatio },
                               { QStringLiteral("whirl"), whirlText(m.whirl) },
                               { QStringLiteral("overdamped"), m.overdamped },
                               { QStringLiteral("shape_x"), shape(m.shapeX) },
                               { QStringLiteral("shape_y"), shape(m.shapeY) } });
    data[QStringLiteral("modes")] = list;
    data[QStringLiteral("speed_rpm")] = modes->speedRpm;
    data[QStringLiteral("compute_ms")] = modes->computeMs;
  }
  else if (const auto* campbell = std::get_if<twin::CampbellRun>(&result))
  {
    data[QStringLiteral("speeds_rpm")] = numbers(campbell->speedsRpm);
    QJsonArray curves;
    for (std::size_t t = 0; t < campbell->tracks.size(); ++t)
    {
      const auto& track = campbell->tracks[t];
      curves.append(
        QJsonObject{ { QStringLiteral("name"),
                       QStringLiteral("mode %1 (%2)").arg(t + 1).arg(whirlText(track.whirl)) },
                     { QStringLiteral("whirl"), whirlText(track.whirl) },
                     { QStringLiteral("frequency_hz"), numbers(track.dampedFrequencyHz) } });
    }
    data[QStringLiteral("curves")] = curves;
    data[QStringLiteral("critical_speeds")] = version1CriticalSpeeds(campbell->criticalSpeeds);
    data[QStringLiteral("compute_ms")] = campbell->computeMs;
  }
  else if (const auto* critical = std::get_if<twin::CriticalSpeedsRun>(&result))
  {
    data[QStringLiteral("critical_speeds")] = version1CriticalSpeeds(critical->criticalSpeeds);
    data[QStringLiteral("compute_ms")] = critical->computeMs;
  }
  return data;
}

/// A run of today's analysis `id` on `rotor`, as the simulation panel records it.
RunRecord runOf(const QString& id,
                const QString& name,
                const model::Rotor& rotor,
                const AnalysisParameters& p)
{
  const AnalysisKind* kind = findAnalysis(id);
  if (!kind)
    qFatal("no analysis %s", qPrintable(id));
  RunRecord run = runRecordOf(kind->run(rotor, p, AnalysisContext{}));
  run.name = name;
  run.createdUtc = QStringLiteral("2026-12-17T20:00:00Z");
  run.parameters = parametersToJson(p);
  return run;
}

/// A recovery set as the build of project version 1 wrote it, in `folder`: one
/// run-KEY.cbor per run holding QCborValue(QCborMap::fromJsonObject(data)).toCbor(), then
/// the project file of version 1 whose runs' "data" is {"recovery_data_file": "run-KEY.cbor"},
/// the file the session belonged to under view_settings/recovered_from. Returns the run
/// files' names by run name.
std::map<QString, QString> writeVersion1Set(const QString& folder,
                                            const model::Rotor& rotor,
                                            const QVector<RunRecord>& runs,
                                            const std::function<void(QJsonObject&)>& alter = {})
{
  QDir().mkpath(folder);
  std::map<QString, QString> files;
  QJsonArray runArray;
  for (int i = 0; i < runs.size(); ++i)
  {
    QJsonObject data = version1DataOf(*runs[i].result);
    if (alter && runs[i].analysis == QLatin1String("critical-speeds"))
      alter(data);
    const QString name = QStringLiteral("run-%1.cbor").arg(1000 + i);
    QFile file(QDir(folder).filePath(name));
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(QCborValue(QCborMap::fromJsonObject(data)).toCbor()) < 0)
      qFatal("cannot write %s", qPrintable(file.fileName()));
    files[runs[i].name] = file.fileName();
    runArray.append(QJsonObject{
      { QStringLiteral("name"), runs[i].name },
      { QStringLiteral("analysis"), runs[i].analysis },
      { QStringLiteral("created_utc"), runs[i].createdUtc },
      { QStringLiteral("parameters"), runs[i].parameters },
      { QStringLiteral("data"), QJsonObject{ { QStringLiteral("recovery_data_file"), name } } } });
  }
  QJsonObject root{
    { QStringLiteral("format"), QStringLiteral("rotortwin-project") },
    { QStringLiteral("version"), 1 },
    { QStringLiteral("model_source"), kModel },
    { QStringLiteral("model"),
      QJsonDocument::fromJson(QByteArray::fromStdString(model::writeModelJson(rotor))).object() },
    { QStringLiteral("logs"), QJsonArray{} },
    { QStringLiteral("identified_modes"), QJsonArray{} },
    { QStringLiteral("runs"), runArray },
    { QStringLiteral("view_settings"),
      QJsonObject{ { QStringLiteral("recovered_from"), QStringLiteral("/tmp/rig.rotortwin.json") },
                   { QStringLiteral("view_tab"), 0 } } }
  };
  QFile project(QDir(folder).filePath(QStringLiteral("recovery.rotortwin.json")));
  if (!project.open(QIODevice::WriteOnly) ||
      project.write(QJsonDocument(root).toJson(QJsonDocument::Indented)) < 0)
    qFatal("cannot write %s", qPrintable(project.fileName()));
  return files;
}

/// Every file of the folder with its bytes.
std::map<QString, QByteArray> contentsOf(const QString& folder)
{
  std::map<QString, QByteArray> out;
  for (const QFileInfo& f : QDir(folder).entryInfoList(QDir::Files | QDir::Hidden))
  {
    QFile file(f.absoluteFilePath());
    if (file.open(QIODevice::ReadOnly))
      out[f.fileName()] = file.readAll();
  }
  return out;
}

/// Answers the next message box shown: `look` sees it, then the mouse clicks its `button`.
class AnswerNextMessageBox : public QObject
{
public:
  AnswerNextMessageBox(QMessageBox::StandardButton button, std::function<void(QMessageBox*)> look)
    : m_look(std::move(look))
  {
    connect(&m_poll,
            &QTimer::timeout,
            this,
            [this, button]
            {
              auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
              if (!box || !box->isVisible() || !box->button(button))
                return;
              m_poll.stop();
              m_text = box->text();
              if (m_look)
                m_look(box);
              QTest::mouseClick(box->button(button), Qt::LeftButton);
            });
    m_poll.start(50);
  }
  /// The box's text ("" while none was shown).
  const QString& text() const { return m_text; }

private:
  QTimer m_poll;
  std::function<void(QMessageBox*)> m_look;
  QString m_text;
};

/// The run document of a run as text: compares results whose unknown values are NaN.
std::string documentText(const RunRecord& run)
{
  return twin::writeRunDocument(*run.result).dump();
}
} // namespace

class RecoveryVersion1GuiTest : public QObject
{
  Q_OBJECT

  model::Rotor m_rotor;
  QVector<RunRecord> m_runs;

  static QString setFolder(int n)
  {
    // The name of a set of an instance that is gone (its lock is not held).
    return QDir(RecoveryFiles::root()).filePath(QStringLiteral("set-20261217-200000-%1").arg(n));
  }

  static std::unique_ptr<MainWindow> shownWindow()
  {
    auto window = std::make_unique<MainWindow>();
    window->resize(1280, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get(), rotortwin::test::kWindowWaitMs))
      qFatal("window not exposed");
    return window;
  }

  const RunRecord& run(const QString& analysis) const
  {
    for (const auto& r : m_runs)
      if (r.analysis == analysis)
        return r;
    qFatal("no run %s", qPrintable(analysis));
  }

private Q_SLOTS:
  void initTestCase()
  {
    QStandardPaths::setTestModeEnabled(true);
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    QDir(RecoveryFiles::root()).removeRecursively();
    m_rotor = model::readModelFile(kModel.toStdString());
    AnalysisParameters p;
    p.operatingSpeedRpm = 1200.0;
    p.speedFromRpm = 0.0;
    p.speedToRpm = 6000.0;
    p.speedCount = 25;
    m_runs = {
      runOf(QStringLiteral("modes"), QStringLiteral("modes at 1200 rpm"), m_rotor, p),
      runOf(QStringLiteral("campbell"), QStringLiteral("Campbell 0-6000"), m_rotor, p),
      runOf(QStringLiteral("critical-speeds"), QStringLiteral("critical speeds 0-6000"), m_rotor, p)
    };
    // The RK 4 rotor has critical speeds below 6000 rpm (the thesis rig's first near 1850 rpm):
    // a run without any would compare nothing below.
    QVERIFY(!std::get<twin::CriticalSpeedsRun>(*run(QStringLiteral("critical-speeds")).result)
               .criticalSpeeds.empty());
  }

  void aVersion1SetIsOfferedAndRecoveredWithItsNumbers()
  {
    const QString folder = setFolder(1);
    writeVersion1Set(folder, m_rotor, m_runs);
    const auto written = contentsOf(folder);
    QCOMPARE(written.size(), std::size_t(4)); // project file and three run files

    auto window = shownWindow();
    bool keptWhileAsked = false;
    AnswerNextMessageBox answer(
      QMessageBox::Yes, [&](QMessageBox*) { keptWhileAsked = contentsOf(folder) == written; });
    AnswerNextMessageBox error(QMessageBox::Ok, {}); // a "Recovery failed" box, if any
    const bool recovered = window->offerRecovery();
    QVERIFY2(recovered && error.text().isEmpty(), qPrintable(error.text()));
    QVERIFY2(answer.text().contains(QStringLiteral("Recover")), qPrintable(answer.text()));
    QVERIFY(keptWhileAsked);

    // The runs are back with their numbers. Expected: the values the version-1 data held,
    // which are today's analyses' values (CBOR keeps doubles to the bit): compared with ==.
    const Project& project = window->document()->project();
    QCOMPARE(project.runs.size(), m_runs.size());
    QCOMPARE(window->document()->filePath(), QStringLiteral("/tmp/rig.rotortwin.json"));
    QVERIFY(window->document()->isModified());
    for (int i = 0; i < m_runs.size(); ++i)
    {
      QCOMPARE(project.runs[i].name, m_runs[i].name);
      QCOMPARE(project.runs[i].analysis, m_runs[i].analysis);
      QCOMPARE(project.runs[i].parameters, m_runs[i].parameters);
      QVERIFY(project.runs[i].result);
    }
    const auto& modesBefore = std::get<twin::ModesRun>(*m_runs[0].result);
    const auto* modes = runResultAs<twin::ModesRun>(project.runs[0]);
    QVERIFY(modes);
    QCOMPARE(modes->speedRpm, 1200.0);
    QCOMPARE(modes->nodePositionsM, modesBefore.nodePositionsM);
    QCOMPARE(modes->modes.size(), modesBefore.modes.size());
    for (std::size_t m = 0; m < modes->modes.size(); ++m)
    {
      QCOMPARE(modes->modes[m].naturalFrequencyHz, modesBefore.modes[m].naturalFrequencyHz);
      QCOMPARE(modes->modes[m].dampedFrequencyHz, modesBefore.modes[m].dampedFrequencyHz);
      QCOMPARE(modes->modes[m].dampingRatio, modesBefore.modes[m].dampingRatio);
      QVERIFY(modes->modes[m].whirl == modesBefore.modes[m].whirl);
      QVERIFY(modes->modes[m].shapeX == modesBefore.modes[m].shapeX);
      QVERIFY(modes->modes[m].shapeY == modesBefore.modes[m].shapeY);
      // Version 1 did not keep the whirl index: unknown (NaN), never 0.
      QVERIFY(std::isnan(modes->modes[m].whirlIndex));
    }
    const auto& campbellBefore = std::get<twin::CampbellRun>(*m_runs[1].result);
    const auto* campbell = runResultAs<twin::CampbellRun>(project.runs[1]);
    QVERIFY(campbell);
    QCOMPARE(campbell->speedsRpm, campbellBefore.speedsRpm);
    QCOMPARE(campbell->tracks.size(), campbellBefore.tracks.size());
    for (std::size_t t = 0; t < campbell->tracks.size(); ++t)
      QCOMPARE(campbell->tracks[t].dampedFrequencyHz, campbellBefore.tracks[t].dampedFrequencyHz);
    const auto& criticalBefore = std::get<twin::CriticalSpeedsRun>(*m_runs[2].result);
    const auto* critical = runResultAs<twin::CriticalSpeedsRun>(project.runs[2]);
    QVERIFY(critical);
    QCOMPARE(critical->minRpm, 0.0);
    QCOMPARE(critical->maxRpm, 6000.0);
    QCOMPARE(critical->criticalSpeeds.size(), criticalBefore.criticalSpeeds.size());
    for (std::size_t c = 0; c < critical->criticalSpeeds.size(); ++c)
    {
      QCOMPARE(critical->criticalSpeeds[c].speedRpm, criticalBefore.criticalSpeeds[c].speedRpm);
      QCOMPARE(critical->criticalSpeeds[c].order, criticalBefore.criticalSpeeds[c].order);
      QCOMPARE(critical->criticalSpeeds[c].dampingRatio,
               criticalBefore.criticalSpeeds[c].dampingRatio);
    }
    QCOMPARE(campbell->criticalSpeeds.size(), campbellBefore.criticalSpeeds.size());

    // Recovered, the set is this window's own; its files stay as they were until the first
    // autosave, which writes the runs anew as run documents and removes the old files.
    QCOMPARE(contentsOf(folder), written);
    window->document()->writeRecovery();
    window->document()->waitForRecovery();
    const auto rewritten = contentsOf(folder);
    QCOMPARE(rewritten.size(), std::size_t(4));
    for (const auto& [name, bytes] : written)
      if (name != QLatin1String("recovery.rotortwin.json"))
        QVERIFY2(!rewritten.count(name), qPrintable(name));
    // A crash now: the set reads back as the same runs (now of version 2).
    const RecoveryFiles::Recovered again = RecoveryFiles::read(folder);
    QCOMPARE(again.project.runs.size(), project.runs.size());
    for (int i = 0; i < project.runs.size(); ++i)
      QCOMPARE(documentText(again.project.runs[i]), documentText(project.runs[i]));
    window->liveTuner()->waitIdle();
    window->document()->markSaved();
    RecoveryFiles::discard();
  }

  void aDamagedVersion1SetSaysWhichFileAndWhyAndIsKept()
  {
    struct Damage
    {
      const char* what;
      std::function<void(QJsonObject&)> alterData; ///< of the critical-speeds run
      bool cutFile;                                ///< its CBOR file cut in half
      QString reason;                              ///< expected in the error
    };
    const Damage damages[] = {
      { "cut file", {}, true, QStringLiteral("is damaged") },
      { "field missing",
        [](QJsonObject& data)
        {
          QJsonArray list = data.value(QStringLiteral("critical_speeds")).toArray();
          QJsonObject first = list.at(0).toObject();
          first.remove(QStringLiteral("damping_ratio"));
          list[0] = first;
          data[QStringLiteral("critical_speeds")] = list;
        },
        false,
        QStringLiteral("/critical_speeds/0/damping_ratio: missing") },
    };
    int n = 10;
    for (const Damage& damage : damages)
    {
      const QString folder = setFolder(++n);
      const auto files = writeVersion1Set(folder, m_rotor, m_runs, damage.alterData);
      const QString damaged = files.at(m_runs[2].name);
      if (damage.cutFile)
      {
        QFile file(damaged);
        QVERIFY(file.open(QIODevice::ReadWrite));
        QVERIFY(file.resize(file.size() / 2));
      }
      const auto written = contentsOf(folder);

      auto window = shownWindow();
      const Project before = window->document()->project();
      // The question (Yes, No), then the error in a box of its own (OK).
      AnswerNextMessageBox question(QMessageBox::Yes, {});
      AnswerNextMessageBox warning(QMessageBox::Ok, {});
      QVERIFY(!window->offerRecovery());
      QVERIFY(!question.text().isEmpty());
      const QString error = warning.text();
      qInfo("%s: %s", damage.what, qPrintable(error));
      QVERIFY2(error.contains(damaged), qPrintable(error));
      QVERIFY2(error.contains(damage.reason), qPrintable(error));
      QVERIFY2(error.contains(m_runs[2].name), qPrintable(error));
      // Nothing of it was taken into the window, and nothing of the set was removed or changed:
      // it is offered again at the next start.
      QCOMPARE(window->document()->project().runs.size(), before.runs.size());
      QCOMPARE(contentsOf(folder), written);
      const auto offer = RecoveryFiles::takeRecoverable();
      QVERIFY(offer);
      QCOMPARE(offer->folder, folder);
      RecoveryFiles::release(folder);
      window->liveTuner()->waitIdle();
      window.reset();
      QDir(folder).removeRecursively();
    }
  }

  void cleanupTestCase() { QDir(RecoveryFiles::root()).removeRecursively(); }
};

QTEST_MAIN(RecoveryVersion1GuiTest)
#include "RecoveryVersion1GuiTest.moc"
