/// The unbalance step test end to end over MQTT: the simulated run of TrackingFilterTest (RK 4
/// two-disk kit, full finite-element model, 30 g mm at 90 deg added on disk 2 at 5 s, 1206 rpm)
/// turned into 12.8 kHz probe and keyphasor samples, published in 0.1 s float32 blocks through a
/// real mosquitto broker on the loopback address (live/LoopbackBroker.h), with 5 % of the
/// blocks never published (one of them right at the step), received by io::MqttSource through
/// io::StreamSession (recorded to disk), cut into revolutions by signal::RevolutionTracker and
/// followed by the live twin (twin::LiveTwin). Expected, as in TrackingFilterTest (the issue's
/// figures): no finding before the step, one unbalance_change finding at disk 2 within 2 s of it,
/// the change estimated within 10 % and 10 deg 2 s after the step.
/// The samples: SampledStepRun.h.
#include "SampledStepRun.h"
#include "TestSupport.h"
#include "core/Conventions.h"
#include "live/LoopbackBroker.h"

#include "io/MqttStream.h"
#include "io/StreamSession.h"
#include "signal/RevolutionTracker.h"
#include "twin/LiveTwin.h"

#include <QTemporaryDir>

#include <cmath>
#include <numbers>
#include <set>
#include <span>
#include <thread>

using namespace rotortwin;

namespace
{
// pi is rotortwin::kPi of core/Conventions.h.
std::unique_ptr<io::MqttSource> subscribedSource(int port, const std::string& topic)
{
  auto source = std::make_unique<io::MqttSource>(
    io::parseMqttAddress("mqtt://127.0.0.1:" + std::to_string(port) + "/" + topic));
  for (int i = 0; i < 200 && !source->subscribed(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  return source;
}

double angleDiffDeg(std::complex<double> a, std::complex<double> b)
{
  return std::abs(std::arg(a / b)) * 180.0 / kPi;
}
} // namespace

class TrackingMqttTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void unbalanceStepOverMqtt()
  {
    test::LoopbackBroker broker;
    RT_START_BROKER(broker);
    const model::Rotor rotor = model::readModelFile(test::modelPath("rk4-two-disk.rotor.json"));
    const test::FullModelResponse full(rotor);
    QTemporaryDir dir;
    auto source = subscribedSource(broker.port(), "rig/rk4-two-disk");
    QVERIFY(source->subscribed());
    io::StreamSession session(std::move(source), dir.filePath("run.csv").toStdString());

    // 12 s in 120 blocks; 6 of them (5 %) never published, block 50 (5.0-5.1 s) among them.
    const std::uint64_t blocks = 120;
    const std::set<std::uint64_t> dropped{ 7, 27, 50, 67, 87, 107 };
    std::thread publisherThread(
      [&]
      {
        test::SampledStepRun run(full, 12800.0, 1280);
        io::MqttPublisher publisher(io::parseMqttAddress(
          "mqtt://127.0.0.1:" + std::to_string(broker.port()) + "/rig/rk4-two-disk"));
        for (std::uint64_t b = 0; b < blocks; ++b)
        {
          const io::SampleBlock block = run.block(b);
          if (!dropped.count(b))
            publisher.publish(block);
        }
        publisher.waitForDelivery(20000);
      });

    twin::LiveTwinOptions options;
    options.maxSpeedRpm = 2500.0;
    options.learningS = 3.0;
    twin::LiveTwin twin(rotor, options);
    const auto& probes = twin.probeNames();
    signal::RevolutionTracker revolutions(probes, std::vector<double>(probes.size(), 1.0));
    std::vector<sim::estimation::TrackingFinding> findings;
    std::complex<double> beforeStep, twoSecondsAfter;
    std::size_t received = 0, tracked = 0;
    for (int i = 0; i < 2000 && received < blocks - dropped.size(); ++i)
    {
      const auto poll = session.poll(std::chrono::milliseconds(50));
      if (poll.status != io::SourceStatus::Block)
        continue;
      ++received;
      const auto& block = poll.block;
      std::vector<std::span<const double>> probeSamples;
      for (const auto& name : probes)
        probeSamples.emplace_back(block.samples[*block.channelIndex(name)]);
      for (const auto& rev : revolutions.push(block.firstSampleTimeS,
                                              block.sampleRateHz,
                                              block.samples[*block.channelIndex("KP")],
                                              probeSamples,
                                              poll.continuesPrevious))
      {
        const auto& v = rev.vectors;
        for (std::size_t p = 0; p < 4; ++p)
          QCOMPARE(v.probes[p], probes[p]);
        const auto step = twin.add(v);
        ++tracked;
        for (const auto& f : step.findings)
          findings.push_back(f);
        if (v.timeS < 5.0)
          beforeStep = step.planes[1].unbalanceKgM;
        if (v.timeS <= 7.0)
          twoSecondsAfter = step.planes[1].unbalanceKgM;
      }
    }
    publisherThread.join();
    session.stop();
    while (session.poll(std::chrono::milliseconds(10)).status != io::SourceStatus::Ended)
    {
    }
    QCOMPARE(received, std::size_t(blocks - dropped.size()));
    QCOMPARE(session.monitor().statistics().blocksDropped, std::uint64_t(dropped.size()));
    QVERIFY2(tracked > 200, qPrintable(QStringLiteral("%1 revolutions tracked").arg(tracked)));
    QVERIFY(twin.learned());
    const double learnedNoiseUm = std::sqrt(twin.tracker().noiseVarianceM2()(0)) * 1e6;
    QVERIFY2(learnedNoiseUm > 0.2 && learnedNoiseUm < 1.0,
             qPrintable(QStringLiteral("learned 1x noise %1 um").arg(learnedNoiseUm)));

    QCOMPARE(findings.size(), std::size_t(2)); // the alarm and the settled report
    QVERIFY(!findings[0].settled && findings[1].settled);
    const auto& f = findings.front();
    QCOMPARE(f.kind, std::string("unbalance_change"));
    QCOMPARE(f.location, std::string("disk 2"));
    QVERIFY2(f.timeS >= 5.0 && f.timeS <= 7.0,
             qPrintable(QStringLiteral("detected at %1 s").arg(f.timeS)));
    const std::complex<double> stepTruth = test::unbalanceGmm(30.0, 90.0);
    const std::complex<double> change = twoSecondsAfter - beforeStep;
    qInfo("over MQTT: %zu revolutions, learned noise %.3f um; step found at %.3f s in %s; change "
          "at 7 s %.2f g mm at %.1f deg",
          tracked,
          learnedNoiseUm,
          f.timeS,
          f.location.c_str(),
          std::abs(change) * 1e6,
          std::arg(change) * 180 / kPi);
    RT_COMPARE_REL(std::abs(change), std::abs(stepTruth), 0.10);
    QVERIFY2(angleDiffDeg(change, stepTruth) <= 10.0,
             qPrintable(QStringLiteral("change at %1 deg").arg(std::arg(change) * 180 / kPi)));
  }
};

QTEST_GUILESS_MAIN(TrackingMqttTest)
#include "TrackingMqttTest.moc"
