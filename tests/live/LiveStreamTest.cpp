/// Live streams (src/io): replay of a log as blocks, the stream monitor's reports (drops, late
/// blocks, a stall, a rate change, a channel that disappears), the recorder's segments read
/// back with io::readRigLog, a writer killed mid-run (at most the last second lost, every line
/// read back intact), and the shipped sample log replayed through the revolution tracker giving
/// the offline path's 1X vectors.
#include "TestSupport.h"

#include "io/ReplaySource.h"
#include "io/RigLogReader.h"
#include "io/StreamMonitor.h"
#include "io/StreamRecorder.h"
#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"
#include "signal/RevolutionTracker.h"

#include <QTemporaryDir>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace rotortwin;

namespace
{
const std::string kSample = rotortwin::test::modelPath("rk4-thesis-simulated-sample.csv");

/// A synthetic block: channel c sample k of block b is sin(0.001 (b N + k) + c) (exact in
/// float32 after the recorder's round trip to 1e-7).
io::SampleBlock syntheticBlock(std::uint64_t b, std::size_t frames = 1000, double rate = 10000.0)
{
  io::SampleBlock block;
  block.sequence = b;
  block.sampleRateHz = rate;
  block.firstSampleTimeS = static_cast<double>(b * frames) / rate;
  block.channels = { { "X1", "m" }, { "Y1", "m" }, { "KP", "V" } };
  block.samples.assign(3, std::vector<double>(frames));
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < frames; ++k)
      block.samples[c][k] =
        std::sin(0.001 * static_cast<double>(b * frames + k) + static_cast<double>(c));
  return block;
}

bool hasKind(const std::vector<io::StreamEvent>& events, io::StreamEventKind kind)
{
  for (const auto& e : events)
    if (e.kind == kind)
      return true;
  return false;
}
} // namespace

class LiveStreamTest : public QObject
{
  Q_OBJECT

private slots:
  /// Replay at full speed delivers exactly the file's samples, in blocks of 0.1 s whose times
  /// follow each other; at 20x real time 3 s of log take 150 ms (+- what a loaded machine adds,
  /// checked only as a lower bound: pacing never runs ahead of the clock).
  void replayDeliversTheLog()
  {
    const io::RigLog log = io::readRigLog(kSample);
    io::ReplaySource replay(log, { 0.0, 0.1, {} });
    io::StreamMonitor monitor;
    std::vector<std::vector<double>> got(log.channels.size());
    io::SampleBlock block;
    std::size_t blocks = 0;
    while (replay.next(block, std::chrono::milliseconds(100)) == io::SourceStatus::Block)
    {
      const auto verdict = monitor.check(block, 0.0);
      QVERIFY(verdict.take);
      QVERIFY(blocks == 0 || verdict.continuesPrevious);
      QCOMPARE(block.sequence, std::uint64_t(blocks));
      for (std::size_t c = 0; c < block.channels.size(); ++c)
        got[c].insert(got[c].end(), block.samples[c].begin(), block.samples[c].end());
      ++blocks;
    }
    QCOMPARE(blocks, std::size_t(31)); // 7681 samples at 2560 Hz in blocks of 256
    for (std::size_t c = 0; c < log.channels.size(); ++c)
      QVERIFY(got[c] == log.channels[c].samples);
    QCOMPARE(monitor.statistics().blocksDropped, std::uint64_t(0));

    io::ReplaySource paced(log, { 20.0, 0.1, {} });
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t n = 0;
    for (;;)
    {
      const auto s = paced.next(block, std::chrono::milliseconds(20));
      if (s == io::SourceStatus::Ended)
        break;
      n += s == io::SourceStatus::Block;
    }
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    QCOMPARE(n, std::size_t(31));
    QVERIFY2(ms >= 149.0, qPrintable(QString::number(ms)));
  }

  void replaySpecParsing()
  {
    auto s = io::parseReplaySpec("replay:/tmp/a,b.csv,speed=10");
    QCOMPARE(s.path, std::string("/tmp/a,b.csv"));
    QCOMPARE(s.settings.speedFactor, 10.0);
    QCOMPARE(io::parseReplaySpec("replay:x.csv,speed=max").settings.speedFactor, 0.0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, io::parseReplaySpec("replay:x.csv,speed=-1"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, io::parseReplaySpec("replay:x.csv,sped=2"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, io::parseReplaySpec("replay:"));
  }

  /// Each irregularity is reported once with its kind, and the verdict says whether to take the
  /// block and whether it continues the stream.
  void monitorReportsIrregularities()
  {
    io::StreamMonitor monitor({ 1.0, 0.5 });
    auto v = monitor.check(syntheticBlock(0), 0.0);
    QVERIFY(v.take && hasKind(v.events, io::StreamEventKind::Started));
    v = monitor.check(syntheticBlock(1), 0.1);
    QVERIFY(v.take && v.continuesPrevious && v.events.empty());
    // Blocks 2 and 3 lost.
    v = monitor.check(syntheticBlock(4), 0.2);
    QVERIFY(v.take && !v.continuesPrevious);
    QVERIFY(hasKind(v.events, io::StreamEventKind::BlocksDropped));
    QCOMPARE(v.events.front().blocks, std::uint64_t(2));
    // Block 3 arrives late: discarded.
    v = monitor.check(syntheticBlock(3), 0.3);
    QVERIFY(!v.take && hasKind(v.events, io::StreamEventKind::LateBlock));
    // A stall: nothing for 1.5 s, reported once; then blocks resume.
    QVERIFY(monitor.idle(1.0).empty());
    QCOMPARE(monitor.idle(1.7).size(), std::size_t(1));
    QVERIFY(monitor.idle(2.5).empty());
    v = monitor.check(syntheticBlock(5), 2.6);
    QVERIFY(v.take && v.continuesPrevious && hasKind(v.events, io::StreamEventKind::Resumed));
    // Rate change.
    auto b = syntheticBlock(6);
    b.sampleRateHz = 20000.0;
    v = monitor.check(b, 2.7);
    QVERIFY(v.take && !v.continuesPrevious && hasKind(v.events, io::StreamEventKind::RateChanged));
    // A channel disappears: named in the message.
    b = syntheticBlock(7, 1000, 20000.0);
    b.firstSampleTimeS = monitor.statistics().framesTaken == 0 ? 0.0 : b.firstSampleTimeS;
    b.channels.erase(b.channels.begin() + 1);
    b.samples.erase(b.samples.begin() + 1);
    v = monitor.check(b, 2.8);
    QVERIFY(v.take && !v.continuesPrevious);
    QVERIFY(hasKind(v.events, io::StreamEventKind::ChannelsChanged));
    bool named = false;
    for (const auto& e : v.events)
      named = named || e.message.find("Y1 disappeared") != std::string::npos;
    QVERIFY(named);
    // A block with a NaN is refused, naming the channel and sample.
    b = syntheticBlock(8);
    b.samples[0][5] = std::nan("");
    v = monitor.check(b, 2.9);
    QVERIFY(!v.take && hasKind(v.events, io::StreamEventKind::BadBlock));
    QVERIFY(v.events.front().message.find("'X1' sample 6") != std::string::npos);
    QCOMPARE(monitor.statistics().blocksDropped, std::uint64_t(2));
    QCOMPARE(monitor.statistics().blocksLate, std::uint64_t(1));
    QCOMPARE(monitor.statistics().stalls, std::uint64_t(1));
  }

  /// Recording with a drop in the middle: two segments, each a log io::readRigLog reads back
  /// with every taken sample at float32 precision (relative 1e-7), the first-sample times
  /// kept (start offset of segment 2 = its first block's time), the events file naming the drop.
  void recorderWritesReadableSegments()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("run.csv").toStdString();
    io::StreamMonitor monitor;
    {
      io::StreamRecorder recorder(path, { 1.0, false, "test" });
      for (std::uint64_t b : { 0, 1, 2, 5, 6 })
      {
        const auto block = syntheticBlock(b);
        const auto v = monitor.check(block, 0.0);
        for (const auto& e : v.events)
          recorder.note(e);
        recorder.write(block, v.continuesPrevious);
      }
      QCOMPARE(recorder.segments().size(), std::size_t(2));
    }
    const io::RigLog one = io::readRigLog(path);
    const io::RigLog two = io::readRigLog(io::recordingSegmentPath(path, 2));
    QCOMPARE(one.channels.size(), std::size_t(3));
    QCOMPARE(one.channels[0].name, std::string("X1"));
    QCOMPARE(one.channels[0].unit, std::string("m"));
    RT_COMPARE_REL(one.channels[0].sampleRateHz, 10000.0, 1e-9);
    QCOMPARE(one.channels[0].samples.size(), std::size_t(3000));
    QCOMPARE(two.channels[2].samples.size(), std::size_t(2000));
    QVERIFY(std::abs(two.channels[0].startOffsetS - 0.5) < 1e-9);
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < 2000; ++k)
      {
        const double expected = std::sin(0.001 * static_cast<double>(5000 + k) + c);
        QVERIFY(std::abs(two.channels[c].samples[k] - expected) <= 1e-7);
      }
    std::ifstream events(path + ".events.txt");
    const std::string text((std::istreambuf_iterator<char>(events)), {});
    QVERIFY2(text.find("blocks_dropped\t2 block(s) lost") != std::string::npos, text.c_str());
    // A second recording never overwrites the first.
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, io::StreamRecorder{ path });
  }

  /// A writer process killed (SIGKILL) while it records 12.8 kHz x 3 channels in 50 ms blocks:
  /// the file reads back, every sample in it is the one written, and at most the last second
  /// (plus the block being formatted) is missing. The child reports each block it handed to
  /// the recorder through a pipe; the kill comes after 2.5 s of data.
  void killedWriterLosesAtMostOneSecond()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("killed.csv").toStdString();
    const double rate = 12800.0;
    const std::size_t frames = 640; // 50 ms
    int fds[2];
    QVERIFY(::pipe(fds) == 0);
    const pid_t child = ::fork();
    if (child == 0)
    {
      ::close(fds[0]);
      io::StreamRecorder recorder(path, { 1.0, false, "kill test" });
      for (std::uint64_t b = 0;; ++b)
      {
        recorder.write(syntheticBlock(b, frames, rate), b > 0);
        const std::uint64_t done = (b + 1) * frames;
        if (::write(fds[1], &done, sizeof done) != sizeof done)
          ::_exit(3);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    ::close(fds[1]);
    std::uint64_t written = 0, v = 0;
    while (written < static_cast<std::uint64_t>(2.5 * rate) &&
           ::read(fds[0], &v, sizeof v) == sizeof v)
      written = v;
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    while (::read(fds[0], &v, sizeof v) == sizeof v)
      written = v;
    ::close(fds[0]);
    QVERIFY(WIFSIGNALED(status));
    const io::RigLog log = io::readRigLog(path);
    const std::size_t got = log.channels[0].samples.size();
    QVERIFY2(got <= written, qPrintable(QString("%1 > %2").arg(got).arg(written)));
    // At most 1 s (flush interval) plus one block behind what was handed to the recorder.
    QVERIFY2(static_cast<double>(written - got) <= rate * 1.0 + frames,
             qPrintable(QString("lost %1 of %2 samples").arg(written - got).arg(written)));
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < got; ++k)
        QVERIFY(std::abs(log.channels[c].samples[k] - std::sin(0.001 * static_cast<double>(k) +
                                                               static_cast<double>(c))) <= 1e-7);
  }

  /// The shipped sample log (1200 rpm, 2560 Hz, channels X1..Y3 in m, KP in V) replayed in
  /// 0.1 s blocks through the revolution tracker, and recorded: every revolution's 1X equals
  /// the offline path's (detectKeyphasor + resampleSynchronous + trackVectors, as
  /// `rotortwin-cli vectors` runs it) within 1e-12 m (same samples, same arithmetic), and the
  /// recording read back gives the same vectors within float32 rounding (1e-6 of the amplitude).
  void replayGivesOfflineVectors()
  {
    const io::RigLog log = io::readRigLog(kSample);
    const io::Channel* kp = log.find("KP");
    QVERIFY(kp);
    std::vector<std::string> probes{ "X1", "Y1", "X2", "Y2", "X3", "Y3" };
    QTemporaryDir dir;
    const std::string rec = dir.filePath("replay.csv").toStdString();
    signal::RevolutionTracker tracker(probes, std::vector<double>(6, 1.0));
    std::vector<signal::TrackedRevolution> revs;
    {
      io::ReplaySource replay(log, { 0.0, 0.1, {} });
      io::StreamMonitor monitor;
      io::StreamRecorder recorder(rec, { 1.0, false, replay.description() });
      io::SampleBlock block;
      while (replay.next(block, std::chrono::milliseconds(100)) == io::SourceStatus::Block)
      {
        const auto v = monitor.check(block, 0.0);
        recorder.write(block, v.continuesPrevious);
        std::vector<std::span<const double>> spans;
        for (const auto& p : probes)
          spans.emplace_back(block.samples[*block.channelIndex(p)]);
        for (auto& r : tracker.push(block.firstSampleTimeS,
                                    block.sampleRateHz,
                                    block.samples[*block.channelIndex("KP")],
                                    spans,
                                    v.continuesPrevious))
          revs.push_back(std::move(r));
      }
    }
    // 3 s at 20 Hz: 60 turns, minus the learning half second and the edges.
    QVERIFY2(revs.size() >= 45, qPrintable(QString::number(revs.size())));
    const int orders[] = { 1 };
    for (const auto& recordedToo : { false, true })
    {
      const io::RigLog source = recordedToo ? io::readRigLog(rec) : log;
      const io::Channel* k = source.find("KP");
      QVERIFY(k);
      const auto pulses = signal::detectKeyphasor(k->samples, k->sampleRateHz);
      for (std::size_t p = 0; p < probes.size(); ++p)
      {
        const io::Channel* c = source.find(probes[p]);
        QVERIFY(c);
        const auto track = signal::trackVectors(
          signal::resampleSynchronous(c->samples, c->sampleRateHz, pulses, 256), orders);
        std::size_t matched = 0;
        for (const auto& rev : revs)
          for (std::size_t r = 0; r < track.revolutions(); ++r)
            if (std::abs(track.timeS[r] + k->startOffsetS - rev.vectors.timeS) < 1e-6)
            {
              ++matched;
              const double diff = std::abs(track.phasors[0][r] - rev.vectors.oneX[p]);
              const double tol = recordedToo ? 1e-6 * std::abs(track.phasors[0][r]) + 1e-15 : 1e-12;
              QVERIFY2(
                diff <= tol,
                qPrintable(QString("%1 rev %2: %3").arg(probes[p].c_str()).arg(r).arg(diff)));
              // The sample's notch edges fall on whole samples (128 or 129 a turn), so the speed is
              // compared with the offline one, and the mean with the nominal 1200 rpm below.
              RT_COMPARE_REL(rev.vectors.speedRpm, track.speedRpm[r], 1e-6);
            }
        QCOMPARE(matched, revs.size());
      }
    }
    double meanRpm = 0.0;
    for (const auto& rev : revs)
      meanRpm += rev.vectors.speedRpm / static_cast<double>(revs.size());
    RT_COMPARE_REL(meanRpm, 1200.0, 2e-3);
  }
};

QTEST_APPLESS_MAIN(LiveStreamTest)
#include "LiveStreamTest.moc"
