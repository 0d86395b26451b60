/// live_gui_latency (only when the workbench is built): the sample-to-screen latency of the
/// Live panel in the GUI path. The panel replays the shipped simulated run
/// (models/rk4-thesis-simulated-sample.csv, 3 s, 7 channels) at real time on the rk4-thesis
/// model (offscreen platform unless QT_QPA_PLATFORM says otherwise), with the time traces on
/// screen; each drawn snapshot's latency is the time from the worker taking the newest block
/// from the replay (when it became available) to the end of the synchronous repaint of the view
/// showing it (LivePanel::latenciesMs). Goal: under 100 ms.
#ifdef ROTORTWIN_BENCH_GUI
#include "BenchRegistry.h"

#include "model/ModelFile.h"
#include "workbench/LivePanel.h"
#include "workbench/ProjectDocument.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLineEdit>

#include <algorithm>

namespace rotortwin::bench
{

namespace
{
nlohmann::json benchLatency()
{
  static int argc = 1;
  static char name[] = "rotortwin-bench";
  static char* argv[] = { name, nullptr };
  if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  static QApplication* app = QApplication::instance() ? nullptr : new QApplication(argc, argv);
  (void)app;
  const std::string modelPath = sourcePath("models/rk4-thesis.rotor.json");
  workbench::ProjectDocument document;
  document.resetToModel(model::readModelFile(modelPath), QString::fromStdString(modelPath));
  workbench::LivePanel panel(&document);
  panel.resize(1400, 860);
  panel.show();
  panel.findChild<QLineEdit*>(QStringLiteral("liveReplayPath"))
    ->setText(QString::fromStdString(sourcePath("models/rk4-thesis-simulated-sample.csv")));
  panel.findChild<QDoubleSpinBox*>(QStringLiteral("liveReplaySpeed"))->setValue(1.0);
  panel.findChild<QDoubleSpinBox*>(QStringLiteral("liveLearning"))->setValue(1.0);
  QElapsedTimer clock;
  clock.start();
  panel.start();
  while ((panel.isRunning() || clock.elapsed() < 200) && clock.elapsed() < 180000)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  auto lat = panel.latenciesMs();
  if (lat.empty())
    throw std::runtime_error("the Live panel drew nothing: " + panel.statusText().toStdString());
  std::sort(lat.begin(), lat.end());
  nlohmann::json j;
  j["milliseconds"] = static_cast<double>(clock.elapsed());
  j["draws"] = lat.size();
  j["latency_median_ms"] = lat[lat.size() / 2];
  j["latency_p95_ms"] = lat[lat.size() * 95 / 100];
  j["latency_max_ms"] = lat.back();
  j["longest_draw_ms"] = panel.longestDrawMs();
  j["goal_latency_ms"] = 100.0;
  j["platform"] = QGuiApplication::platformName().toStdString();
  return j;
}

const BenchRegistrar kLatency{ { "live_gui_latency", &benchLatency } };
} // namespace

} // namespace rotortwin::bench
#endif
