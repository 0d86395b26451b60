/// `rotortwin-cli live` as a user runs it: the shipped simulated run replayed at full speed
/// gives, over all its revolutions, the same mean 1X per probe as `rotortwin-cli vectors` on
/// the file (the offline path) to 1e-9 relative and 1e-6 deg, and the twin's 1X at the measured
/// speed within 1 % of it (the sample is the twin's own response at 1200 rpm, from rest, so
/// only the start-up transient separates them); the recording reads back with `info`; an MQTT
/// stream from a real broker is followed for --duration seconds; bad sources are named.
#include "CliRun.h"
#include "LoopbackBroker.h"
#include "TestSupport.h"

#include "io/MqttStream.h"
#include "io/ReplaySource.h"
#include "io/RigLogReader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>
#include <thread>

using namespace rotortwin;

namespace
{
const QString kCli = QStringLiteral(ROTORTWIN_CLI_PATH);
const QString kModel = QString::fromStdString(test::modelPath("rk4-thesis.rotor.json"));
const QString kSample = QString::fromStdString(test::modelPath("rk4-thesis-simulated-sample.csv"));

std::vector<QJsonObject> jsonLines(const QByteArray& out)
{
  std::vector<QJsonObject> lines;
  for (const auto& line : out.split('\n'))
  {
    if (line.trimmed().isEmpty())
      continue;
    QJsonParseError e;
    const auto doc = QJsonDocument::fromJson(line, &e);
    if (e.error != QJsonParseError::NoError || !doc.isObject())
      return {};
    lines.push_back(doc.object());
  }
  return lines;
}
} // namespace

class LiveCliTest : public QObject
{
  Q_OBJECT

private slots:
  void replayMatchesOfflineVectors()
  {
    QTemporaryDir dir;
    const QString rec = dir.filePath("live.csv");
    const auto live = test::runCli(kCli,
                                   { "live",
                                     kModel,
                                     "--source",
                                     "replay:" + kSample + ",speed=max",
                                     "--batch",
                                     "1000",
                                     "--record",
                                     rec,
                                     "--json" });
    QVERIFY2(live.exitCode == 0, live.err.constData());
    const auto lines = jsonLines(live.out);
    QVERIFY2(!lines.empty(), live.out.constData());
    std::vector<QJsonObject> batches, events;
    for (const auto& l : lines)
      (l["type"].toString() == "revolutions" ? batches : events).push_back(l);
    QCOMPARE(batches.size(), std::size_t(1));
    QCOMPARE(lines.back()["type"].toString(), QString("summary"));
    QCOMPARE(lines.back()["blocks_dropped"].toInt(), 0);
    bool started = false, ended = false;
    for (const auto& e : events)
    {
      started = started || e["kind"].toString() == "started";
      ended = ended || e["kind"].toString() == "ended";
    }
    QVERIFY(started && ended);

    const auto offline =
      test::runCli(kCli, { "vectors", kSample, "--keyphasor", "KP", "--orders", "1", "--json" });
    QVERIFY2(offline.exitCode == 0, offline.err.constData());
    const auto off = QJsonDocument::fromJson(offline.out).object();
    const auto& batch = batches.front();
    // Same revolutions: every one between the first and the last pulse.
    QCOMPARE(batch["revolutions"].toInt(),
             off["channels"].toArray()[0].toObject()["revolutions"].toInt());
    const auto probes = batch["probes"].toArray();
    QCOMPARE(probes.size(), 6);
    for (const auto& c : off["channels"].toArray())
    {
      const auto channel = c.toObject();
      const auto v = channel["vectors"].toArray()[0].toObject();
      QJsonObject p;
      for (const auto& q : probes)
        if (q.toObject()["name"] == channel["channel"])
          p = q.toObject();
      QVERIFY(!p.isEmpty());
      RT_COMPARE_REL(p["amplitude_m"].toDouble(), v["amplitude"].toDouble(), 1e-9);
      QVERIFY(std::abs(p["phase_deg"].toDouble() - v["phase_deg"].toDouble()) < 1e-6);
      // The twin's own response at the measured speed: within 1 % and 1 deg.
      RT_COMPARE_REL(p["predicted_amplitude_m"].toDouble(), v["amplitude"].toDouble(), 0.01);
      QVERIFY(std::abs(p["predicted_phase_deg"].toDouble() - v["phase_deg"].toDouble()) < 1.0);
      QVERIFY(p["residual_amplitude_m"].toDouble() < 0.02 * v["amplitude"].toDouble());
    }
    const auto info = test::runCli(kCli, { "info", rec });
    QVERIFY2(info.exitCode == 0, info.err.constData());
    QVERIFY2(info.out.contains("X1") && info.out.contains("KP"), info.out.constData());
  }

  /// A stream from the broker, published at real time for 4 s from a second thread; the CLI
  /// stops after --duration 1.5 s of stream and prints revolutions near 1200 rpm.
  void followsMqttForDuration()
  {
    test::LoopbackBroker broker;
    RT_START_BROKER(broker);
    const QString url = QString("mqtt://127.0.0.1:%1/rig/cli").arg(broker.port());
    std::atomic<bool> stop{ false };
    std::thread publisher(
      [&]
      {
        io::MqttPublisher pub(io::parseMqttAddress(url.toStdString()));
        // The sample run, looped with continuing times and sequence numbers, 0.1 s blocks.
        const io::RigLog log = io::readRigLog(kSample.toStdString());
        io::ReplaySource replay(log, { 1.0, 0.1, {} });
        io::SampleBlock b;
        while (!stop)
        {
          const auto s = replay.next(b, std::chrono::milliseconds(50));
          if (s == io::SourceStatus::Ended)
            break;
          if (s == io::SourceStatus::Block)
            pub.publish(b);
        }
        pub.waitForDelivery(2000);
      });
    const auto live = test::runCli(
      kCli,
      { "live", kModel, "--source", url, "--duration", "1.5", "--batch", "5", "--json" },
      30000);
    stop = true;
    publisher.join();
    QVERIFY2(live.exitCode == 0, live.err.constData());
    const auto lines = jsonLines(live.out);
    std::size_t batches = 0;
    for (const auto& l : lines)
      if (l["type"].toString() == "revolutions")
      {
        ++batches;
        RT_COMPARE_REL(l["speed_rpm"].toDouble(), 1200.0, 0.01);
      }
    QVERIFY2(batches >= 2, live.out.constData());
    // 1.5 s of a stream of 0.1 s blocks: 15 blocks when the twin keeps up with real time. Under
    // the sanitizers it does not (the sanitizer pass of session 9 counted fewer on this 2-core
    // machine), so there only the revolutions above are checked.
    const int blocks = lines.back()["blocks"].toInt();
    qInfo("blocks followed in 1.5 s of stream: %d", blocks);
#ifndef ROTORTWIN_SANITIZED_BUILD
    QVERIFY2(blocks >= 15, live.out.constData());
#else
    QVERIFY2(blocks >= 1, live.out.constData());
#endif
  }

  /// A broker nobody listens at (port 1 on loopback is refused at once): the run does not
  /// wait forever for a stream that never starts; --duration also bounds the time without
  /// samples, and the user is told why it stopped.
  void unreachableBrokerEndsAfterDuration()
  {
    const auto r =
      test::runCli(kCli,
                   { "live", kModel, "--source", "mqtt://127.0.0.1:1/rig/none", "--duration", "1" },
                   20000);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("no samples from mqtt://127.0.0.1:1/rig/none for 1 s"),
             r.err.constData());
    QVERIFY2(r.out.contains("0 revolutions from 0 blocks"), r.out.constData());
  }

  void badSourcesAreNamed()
  {
    auto r = test::runCli(kCli, { "live", kModel, "--source", "ftp://x" });
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("neither replay:FILE"), r.err.constData());
    r = test::runCli(kCli, { "live", kModel, "--source", "replay:/nonexistent/run.csv" });
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("/nonexistent/run.csv"), r.err.constData());
    r = test::runCli(kCli, { "live", kModel, "--source", "replay:" + kSample + ",speed=fast" });
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("speed=fast"), r.err.constData());
    r = test::runCli(
      kCli,
      { "live", kModel, "--source", "replay:" + kSample + ",speed=max", "--keyphasor", "TACH" });
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("no channel 'TACH'"), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(LiveCliTest)
#include "LiveCliTest.moc"
