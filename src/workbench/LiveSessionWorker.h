#pragma once
/// The Live panel's worker: runs one live session (io::StreamSession: source, stream monitor,
/// recorder) on its own thread, processes every block through twin::LiveTwinStream, the same
/// pipeline rotortwin-cli live runs (channel roles; signal::RevolutionTracker for speed, 1X/2X
/// and orbits; the tracking twin twin::LiveTwin for the twin's 1X at the measured speed,
/// residuals against learned thresholds, the estimated unbalance per disk plane, the
/// deflection at disks and bearings, and findings), adds signal::RollingSpectrum for spectra
/// and the waterfall, and keeps what the views show ready as view data, decimated: at most
/// kTracePoints points per trace, one Bode point per 5 rpm speed bin (the vector mean of its
/// revolutions), kWaterfallRows rows. The GUI
/// takes a snapshot when it wants to draw (takeSnapshot), so a flood of blocks never reaches
/// the GUI thread; building a snapshot is the worker's job, drawing it the panel's.

#include "io/SampleStream.h"
#include "io/StreamMonitor.h"
#include "model/Rotor.h"
#include "views/ShaftScene.h"
#include "views/StripChartView.h"
#include "views/ViewData.h"

#include <QString>
#include <QStringList>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace rotortwin::twin
{
struct LiveStreamRevolution;
}

namespace rotortwin::workbench
{

struct LiveSessionSettings
{
  /// Empty: not recorded.
  std::string recordPath;
  /// Seconds of healthy run the tracking twin learns its thresholds from.
  double learningS = 60.0;
  /// Displayed time window of the traces and the residual strip chart [s].
  double traceWindowS = 2.0;
  double residualWindowS = 30.0;
  double stallAfterS = 1.0;
  /// Called on the worker thread with every revolution the pipeline gives (its vectors and the
  /// tracking twin's result), before the views take it; for tests and tools. May be empty.
  std::function<void(const twin::LiveStreamRevolution&)> onRevolution;
};

/// Everything the views show, as of the newest block processed.
struct LiveSnapshot
{
  std::uint64_t version = 0;
  bool running = false;
  bool ended = false;
  QString status;
  /// Events and findings since the previous snapshot taken, oldest first.
  QStringList newMessages;
  /// Findings only (also in newMessages), since the previous snapshot.
  QStringList newFindings;
  QStringList unbalance;
  views::TimeTraceData traces;
  views::OrbitData orbits;
  views::SpectrumData spectrum;
  std::vector<views::WaterfallData> waterfalls;
  views::VectorResponseData bode;
  views::StripChartData residuals;
  bool hasShaft = false;
  views::ShaftGeometry shaftGeometry;
  views::ShaftMotion shaftMotion;
  double speedRpm = 0.0;
  std::uint64_t revolutions = 0;
  std::uint64_t blocks = 0;
  std::uint64_t blocksDropped = 0;
  /// When the newest block in this snapshot was taken from its source (for the
  /// sample-to-screen latency: the panel measures the time from this to the end of drawing).
  std::chrono::steady_clock::time_point newestBlockTaken{};
};

class LiveSessionWorker
{
public:
  static constexpr std::size_t kTracePoints = 2000;
  static constexpr std::size_t kWaterfallRows = 60;

  /// Makes the source on the worker (a replay reads its file there); the sound card's source
  /// is made on the GUI thread beforehand and handed over by the factory. What the factory or
  /// the recorder throws (an unreadable file, a recording that exists) ends the session with
  /// its message.
  using SourceFactory = std::function<std::unique_ptr<io::SampleSource>()>;
  /// The replay of a log the panel offers: the file read on the worker as the Import panel's
  /// reader does (unsupported channels skipped), replayed at speedFactor x real time (0: as
  /// fast as it is processed).
  static SourceFactory replayFactory(const QString& path, double speedFactor);
  LiveSessionWorker(model::Rotor rotor, SourceFactory source, LiveSessionSettings settings);
  ~LiveSessionWorker();

  void start();
  /// Stop the source; the thread finishes the blocks it has and ends.
  void stop();
  bool isFinished() const { return m_finished; }
  /// The latest snapshot when it is newer than `version`; false otherwise. Moves the messages
  /// out (each is delivered once).
  bool takeSnapshot(LiveSnapshot& out, std::uint64_t version);

private:
  struct State;
  void run();

  std::unique_ptr<State> m_state;
  std::thread m_thread;
  std::atomic<bool> m_finished{ false };
  std::mutex m_mutex;
  LiveSnapshot m_snapshot;
};

} // namespace rotortwin::workbench
