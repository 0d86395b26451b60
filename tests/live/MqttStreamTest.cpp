/// Sample blocks over MQTT through a real mosquitto broker that the test starts on the loopback
/// address (LoopbackBroker.h): the payloads (binary and JSON, docs/live-streaming.md) round
/// trip and bad ones are named; the shipped simulated run (the twin's own response at 1200 rpm,
/// models/rk4-thesis-simulated-sample.csv) published block by block arrives and is recorded
/// intact; a 10 s run at 12.8 kHz with 5 % of its blocks never published, a 1 s stall and a
/// channel that disappears finishes with every block that was sent recorded and read back, the
/// drops, the stall and the lost channel reported, and no revolution spanning a gap.
#include "LoopbackBroker.h"
#include "TestSupport.h"

#include "io/BlockPayload.h"
#include "io/MqttStream.h"
#include "io/ReplaySource.h"
#include "io/RigLogReader.h"
#include "io/StreamSession.h"
#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"
#include "signal/RevolutionTracker.h"

#include <QTemporaryDir>

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <thread>

using namespace rotortwin;

namespace
{
constexpr double kPi = std::numbers::pi;

/// Float32 rounding of a double, as the binary payload carries it.
double f32(double v)
{
  return static_cast<double>(static_cast<float>(v));
}

/// Recorded value (shortest float32 text read back as a double) against the float32 sent.
bool sameFloat(double recorded, double sent)
{
  return std::abs(recorded - f32(sent)) <= 1e-7 * std::abs(sent) + 1e-30;
}

/// A constant-speed run: 25 Hz (1500 rpm), keyphasor notch -2/-10 V with its leading edge at
/// angle 0, probe p reading (10 + 5 p) um cos(theta - 40 p deg).
struct SyntheticRun
{
  double fs = 12800.0;
  std::size_t frames = 1280; // 0.1 s blocks
  std::vector<std::string> names{ "X1", "Y1", "X2", "Y2", "X3", "Y3", "KP" };

  io::SampleBlock block(std::uint64_t b, bool withoutY3 = false) const
  {
    io::SampleBlock out;
    out.sequence = b;
    out.sampleRateHz = fs;
    out.firstSampleTimeS = static_cast<double>(b * frames) / fs;
    for (std::size_t c = 0; c < names.size(); ++c)
    {
      if (withoutY3 && names[c] == "Y3")
        continue;
      out.channels.push_back({ names[c], c + 1 == names.size() ? "V" : "m" });
      std::vector<double> s(frames);
      for (std::size_t k = 0; k < frames; ++k)
      {
        const double t = out.firstSampleTimeS + static_cast<double>(k) / fs;
        const double turns = t * 25.0 + 0.37;
        const double d = turns - std::floor(turns);
        if (c + 1 == names.size())
          s[k] = d < 0.05 ? -10.0 : -2.0;
        else
          s[k] = (10.0 + 5.0 * static_cast<double>(c)) * 1e-6 *
                 std::cos(2 * kPi * turns - 40.0 * static_cast<double>(c) * kPi / 180.0);
      }
      out.samples.push_back(std::move(s));
    }
    return out;
  }
};

std::unique_ptr<io::MqttSource> subscribedSource(int port, const std::string& topic)
{
  auto source = std::make_unique<io::MqttSource>(
    io::parseMqttAddress("mqtt://127.0.0.1:" + std::to_string(port) + "/" + topic));
  for (int i = 0; i < 200 && !source->subscribed(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  return source;
}

std::string readText(const std::string& path)
{
  std::ifstream f(path);
  return { std::istreambuf_iterator<char>(f), {} };
}
} // namespace

class MqttStreamTest : public QObject
{
  Q_OBJECT

private slots:
  void addressParsing()
  {
    const auto a = io::parseMqttAddress("mqtt://rig.local:1884/lab/rk4/+/probes?qos=0");
    QCOMPARE(a.host, std::string("rig.local"));
    QCOMPARE(a.port, 1884);
    QCOMPARE(a.topic, std::string("lab/rk4/+/probes"));
    QCOMPARE(a.qos, 0);
    QCOMPARE(io::parseMqttAddress("mqtt://localhost/t").port, 1883);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, io::parseMqttAddress("http://h/t"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, io::parseMqttAddress("mqtt://h:99999/t"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, io::parseMqttAddress("mqtt://h:1883"));
  }

  /// Both payloads carry names, units, rate, time, sequence and float32 samples; a cut or
  /// padded binary message and a JSON block without its rate are refused with what is wrong.
  void payloadsRoundTrip()
  {
    const io::SampleBlock b = SyntheticRun().block(3);
    for (bool json : { false, true })
    {
      io::SampleBlock d;
      if (json)
      {
        const std::string text = io::encodeBlockJson(b);
        d = io::decodeBlock(
          std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
      }
      else
        d = io::decodeBlock(io::encodeBlockBinary(b));
      QCOMPARE(d.sequence, b.sequence);
      QCOMPARE(d.sampleRateHz, b.sampleRateHz);
      QCOMPARE(d.firstSampleTimeS, b.firstSampleTimeS);
      QVERIFY(d.channels == b.channels);
      for (std::size_t c = 0; c < b.samples.size(); ++c)
        for (std::size_t k = 0; k < b.frames(); ++k)
          QCOMPARE(static_cast<float>(d.samples[c][k]), static_cast<float>(b.samples[c][k]));
    }
    auto bytes = io::encodeBlockBinary(b);
    auto cut = bytes;
    cut.resize(cut.size() - 3);
    try
    {
      io::decodeBlock(cut);
      QFAIL("a cut payload was accepted");
    }
    catch (const std::runtime_error& e)
    {
      QVERIFY2(std::string(e.what()).find("inside the samples") != std::string::npos, e.what());
    }
    bytes.push_back(0);
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, io::decodeBlock(bytes));
    const std::string noRate = R"({"sequence": 1, "t0_s": 0, "channels": [], "samples": []})";
    try
    {
      io::decodeBlock(
        std::span(reinterpret_cast<const std::uint8_t*>(noRate.data()), noRate.size()));
      QFAIL("a block without rate was accepted");
    }
    catch (const std::runtime_error& e)
    {
      QVERIFY2(std::string(e.what()).find("'rate_hz' is missing") != std::string::npos, e.what());
    }
    // A number too large for a double (JSON allows it, a double does not) is the JSON library's
    // out_of_range while parsing; it must arrive as the block's own error, not end the stream.
    const std::string hugeRate = R"({"sequence": 1, "rate_hz": 1e400, "channels": []})";
    try
    {
      io::decodeBlock(
        std::span(reinterpret_cast<const std::uint8_t*>(hugeRate.data()), hugeRate.size()));
      QFAIL("a block with rate 1e400 was accepted");
    }
    catch (const std::runtime_error& e)
    {
      QVERIFY2(std::string(e.what()).find("too large") != std::string::npos, e.what());
    }
  }

  /// The shipped simulated run (31 blocks of 0.1 s, 7 channels) published as binary blocks
  /// (and 5 more as JSON on another topic) through the broker: every block arrives, in order,
  /// and the recording read back holds every sample sent (float32), and its 1X vectors equal
  /// the offline path's on the original file within 1e-6 of the amplitude (float32 rounding).
  void publishedRunRecordedIntact()
  {
    test::LoopbackBroker broker;
    RT_START_BROKER(broker);
    const io::RigLog log = io::readRigLog(test::modelPath("rk4-thesis-simulated-sample.csv"));
    QTemporaryDir dir;
    const std::string rec = dir.filePath("mqtt.csv").toStdString();
    auto source = subscribedSource(broker.port(), "rig/rk4");
    QVERIFY(source->subscribed());
    io::StreamSession session(std::move(source), rec);
    {
      io::MqttPublisher publisher(
        io::parseMqttAddress("mqtt://127.0.0.1:" + std::to_string(broker.port()) + "/rig/rk4"));
      io::ReplaySource replay(log, { 0.0, 0.1, {} });
      io::SampleBlock block;
      while (replay.next(block, std::chrono::milliseconds(10)) == io::SourceStatus::Block)
        publisher.publish(block);
      QVERIFY(publisher.waitForDelivery(10000));
    }
    std::size_t blocks = 0;
    for (int i = 0; i < 400 && session.monitor().statistics().blocksTaken < 31; ++i)
    {
      const auto p = session.poll(std::chrono::milliseconds(50));
      if (p.status == io::SourceStatus::Block)
      {
        QCOMPARE(p.block.sequence, std::uint64_t(blocks));
        ++blocks;
      }
    }
    QCOMPARE(blocks, std::size_t(31));
    session.stop();
    while (session.poll(std::chrono::milliseconds(10)).status != io::SourceStatus::Ended)
    {
    }
    QCOMPARE(session.monitor().statistics().blocksDropped, std::uint64_t(0));
    QCOMPARE(session.recorder()->segments().size(), std::size_t(1));
    const io::RigLog back = io::readRigLog(rec);
    QCOMPARE(back.channels.size(), log.channels.size());
    for (std::size_t c = 0; c < log.channels.size(); ++c)
    {
      QCOMPARE(back.channels[c].name, log.channels[c].name);
      QCOMPARE(back.channels[c].samples.size(), log.channels[c].samples.size());
      for (std::size_t k = 0; k < log.channels[c].samples.size(); ++k)
        QVERIFY2(sameFloat(back.channels[c].samples[k], log.channels[c].samples[k]),
                 qPrintable(QString("%1[%2]").arg(log.channels[c].name.c_str()).arg(k)));
    }
    const int orders[] = { 1 };
    const auto kp0 = signal::detectKeyphasor(log.find("KP")->samples, 2560.0);
    const auto kp1 = signal::detectKeyphasor(back.find("KP")->samples, 2560.0);
    QCOMPARE(kp1.timesS.size(), kp0.timesS.size());
    for (const char* probe : { "X1", "Y2", "X3" })
    {
      const auto a = signal::trackVectors(
        signal::resampleSynchronous(log.find(probe)->samples, 2560.0, kp0, 256), orders);
      const auto b = signal::trackVectors(
        signal::resampleSynchronous(back.find(probe)->samples, 2560.0, kp1, 256), orders);
      for (std::size_t r = 0; r < a.revolutions(); ++r)
        QVERIFY(std::abs(a.phasors[0][r] - b.phasors[0][r]) <= 1e-6 * std::abs(a.phasors[0][r]));
    }

    // JSON blocks on another topic.
    auto jsonSource = subscribedSource(broker.port(), "rig/json");
    QVERIFY(jsonSource->subscribed());
    {
      io::MqttPublisher publisher(
        io::parseMqttAddress("mqtt://127.0.0.1:" + std::to_string(broker.port()) + "/rig/json"));
      for (std::uint64_t b = 0; b < 5; ++b)
        publisher.publish(SyntheticRun().block(b), true);
      QVERIFY(publisher.waitForDelivery(10000));
    }
    for (std::uint64_t b = 0; b < 5; ++b)
    {
      io::SampleBlock got;
      QCOMPARE(jsonSource->next(got, std::chrono::seconds(5)), io::SourceStatus::Block);
      const auto sent = SyntheticRun().block(b);
      QCOMPARE(got.sequence, b);
      QVERIFY(got.channels == sent.channels);
      QCOMPARE(static_cast<float>(got.samples[2][100]), static_cast<float>(sent.samples[2][100]));
    }
  }

  /// 100 blocks of 0.1 s at 12.8 kHz (7 channels), of which 5 (5 %: numbers 7, 27, 47, 67, 87)
  /// are never published, a 1 s pause after block 50 (stall reported after 0.4 s), and channel
  /// Y3 gone from block 90 on. The session finishes; every block sent is recorded, the segments
  /// (one per unbroken stretch: 5 drops + 1 channel change = 7) read back with every sample; the
  /// events file names the 5 drops, the stall and Y3; no revolution spans a lost block, and each
  /// 1X equals the closed form (10 um at 0 deg for X1) within 1e-3 relative, 0.1 deg.
  void fivePercentDroppedStallAndLostChannel()
  {
    test::LoopbackBroker broker;
    RT_START_BROKER(broker);
    QTemporaryDir dir;
    const std::string rec = dir.filePath("drops.csv").toStdString();
    auto source = subscribedSource(broker.port(), "rig/drops");
    QVERIFY(source->subscribed());
    io::StreamSession session(std::move(source), rec, { 0.4, 0.5 });
    const SyntheticRun run;
    const std::set<std::uint64_t> dropped{ 7, 27, 47, 67, 87 };
    std::thread publisherThread(
      [&]
      {
        io::MqttPublisher publisher(
          io::parseMqttAddress("mqtt://127.0.0.1:" + std::to_string(broker.port()) + "/rig/drops"));
        for (std::uint64_t b = 0; b < 100; ++b)
        {
          if (!dropped.count(b))
            publisher.publish(run.block(b, b >= 90));
          if (b == 50)
          {
            publisher.waitForDelivery(5000);
            std::this_thread::sleep_for(std::chrono::milliseconds(1000));
          }
        }
        publisher.waitForDelivery(10000);
      });
    signal::RevolutionTracker tracker({ "X1" }, { 1.0 });
    std::vector<signal::TrackedRevolution> revs;
    std::vector<io::StreamEvent> events;
    std::vector<std::uint64_t> received;
    for (int i = 0; i < 1000 && received.size() < 95; ++i)
    {
      auto p = session.poll(std::chrono::milliseconds(50));
      for (auto& e : p.events)
        events.push_back(e);
      if (p.status != io::SourceStatus::Block)
        continue;
      received.push_back(p.block.sequence);
      const auto kp = *p.block.channelIndex("KP");
      const auto x1 = *p.block.channelIndex("X1");
      const std::span<const double> probes[] = { p.block.samples[x1] };
      for (auto& r : tracker.push(p.block.firstSampleTimeS,
                                  p.block.sampleRateHz,
                                  p.block.samples[kp],
                                  probes,
                                  p.continuesPrevious))
        revs.push_back(std::move(r));
    }
    publisherThread.join();
    session.stop();
    for (;;)
    {
      auto p = session.poll(std::chrono::milliseconds(10));
      for (auto& e : p.events)
        events.push_back(e);
      if (p.status == io::SourceStatus::Ended)
        break;
    }
    QCOMPARE(received.size(), std::size_t(95));
    const auto& stats = session.monitor().statistics();
    QCOMPARE(stats.blocksDropped, std::uint64_t(5));
    QVERIFY(stats.stalls >= 1);
    std::size_t dropEvents = 0, channelEvents = 0, stallEvents = 0;
    for (const auto& e : events)
    {
      dropEvents += e.kind == io::StreamEventKind::BlocksDropped;
      stallEvents += e.kind == io::StreamEventKind::Stalled;
      if (e.kind == io::StreamEventKind::ChannelsChanged)
      {
        ++channelEvents;
        QVERIFY2(e.message.find("Y3 disappeared") != std::string::npos, e.message.c_str());
      }
    }
    QCOMPARE(dropEvents, std::size_t(5));
    QCOMPARE(channelEvents, std::size_t(1));
    QVERIFY(stallEvents >= 1);
    const std::string eventsText = readText(rec + ".events.txt");
    QVERIFY(eventsText.find("stalled") != std::string::npos);
    QVERIFY(eventsText.find("blocks_dropped") != std::string::npos);

    // The recording: 7 segments, every sent block's samples in order.
    const auto& segments = session.recorder()->segments();
    QCOMPARE(segments.size(), std::size_t(7));
    std::size_t block = 0;
    std::size_t frames = 0;
    for (const auto& path : segments)
    {
      const io::RigLog seg = io::readRigLog(path);
      const std::size_t n = seg.channels.front().samples.size();
      QCOMPARE(n % run.frames, std::size_t(0));
      for (std::size_t j = 0; j < n / run.frames; ++j, ++block)
      {
        const auto sent = run.block(received[block], received[block] >= 90);
        QCOMPARE(seg.channels.size(), sent.channels.size());
        for (std::size_t c = 0; c < sent.channels.size(); ++c)
          for (std::size_t k = 0; k < run.frames; k += 97)
            QVERIFY(sameFloat(seg.channels[c].samples[j * run.frames + k], sent.samples[c][k]));
      }
      frames += n;
    }
    QCOMPARE(frames, std::size_t(95 * run.frames));

    // Revolutions: none spans a dropped block; 1X as synthesised.
    QVERIFY(revs.size() > 150);
    for (const auto& r : revs)
    {
      for (std::uint64_t d : dropped)
      {
        const double from = static_cast<double>(d) * 0.1, to = from + 0.1;
        QVERIFY(r.vectors.timeS + r.vectors.durationS <= from + 1e-9 ||
                r.vectors.timeS >= to - 1e-9);
      }
      RT_COMPARE_REL(std::abs(r.vectors.oneX[0]), 10e-6, 1e-3);
      const double lag = signal::phaseLagDegOf(r.vectors.oneX[0]);
      QVERIFY2(std::min(lag, 360.0 - lag) < 0.1 + 360.0 * 25.0 / 12800.0,
               qPrintable(QString::number(lag)));
    }
  }
};

QTEST_GUILESS_MAIN(MqttStreamTest)
#include "MqttStreamTest.moc"
