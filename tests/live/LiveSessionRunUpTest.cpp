/// The Live panel's worker (the workbench's live code path: io::StreamSession, the live twin's
/// pipeline twin::LiveTwinStream, the views' data) through a scripted run-up that goes wrong in
/// every way issue 14 lists, and survives each: 600 -> 3000 rpm in 8 s (a keyphasor pulse per
/// revolution on a linear edge, six probes X1..Y3 with a 1X of known amplitude and phase), blocks
/// 20 and 21 lost, block 25 repeated late, a 1.3 s stall before block 30, the rate halved from
/// block 40 (5120 -> 2560 Hz), probe Y3 gone from block 55. Checked: every irregularity is said in
/// the events; revolutions keep coming after each one; Bode points appear while the run goes on
/// (more in later snapshots) and, when it ends, span the run-up with the closed-form 1X (amplitude
/// 20 um x rpm / 3000 within 2 %: the amplitude changes within one revolution by up to 5 %;
/// the probe's phase lag within the shift the acceleration gives, stated below); the Bode points
/// gathered before Y3 disappeared are still there for the other probes; the tracking twin goes on
/// without Y3 and says so; the 3D shaft's deflection is the measured 1X at the probe stations and
/// the twin's estimate at the disks; the recording holds every sample taken, segment by segment
/// (float32, relative 1e-6).
#include "TestSupport.h"

#include "io/RigLogReader.h"
#include "io/StreamRecorder.h"
#include "model/ModelFile.h"
#include "twin/LiveTwinStream.h"
#include "workbench/LiveSessionWorker.h"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <mutex>
#include <numbers>
#include <thread>

using namespace rotortwin;

namespace
{
const char* const kProbes[] = { "X1", "Y1", "X2", "Y2", "X3", "Y3" };
constexpr double kBlockS = 0.1;
constexpr int kBlocks = 80;
constexpr double kPaceFactor = 4.0; ///< stream seconds per wall second

double rpmAt(double t)
{
  return 600.0 + 300.0 * t;
}
/// Shaft angle [rad]: 2 pi times the integral of rpm / 60.
double angleAt(double t)
{
  return 2.0 * std::numbers::pi * (10.0 * t + 2.5 * t * t);
}
double amplitudeAtRpmM(double rpm)
{
  return 20e-6 * rpm / 3000.0;
}
double lagDegOf(std::size_t probe)
{
  return 30.0 + 10.0 * static_cast<double>(probe);
}

io::SampleBlock scriptedBlock(int b)
{
  io::SampleBlock block;
  block.sequence = static_cast<std::uint64_t>(b);
  block.sampleRateHz = b < 40 ? 5120.0 : 2560.0;
  block.firstSampleTimeS = b * kBlockS;
  const auto frames = static_cast<std::size_t>(std::lround(kBlockS * block.sampleRateHz));
  const std::size_t probes = b < 55 ? 6 : 5;
  block.channels.push_back({ "KP", "V" });
  for (std::size_t p = 0; p < probes; ++p)
    block.channels.push_back({ kProbes[p], "m" });
  block.samples.assign(block.channels.size(), std::vector<double>(frames));
  for (std::size_t k = 0; k < frames; ++k)
  {
    const double t = block.firstSampleTimeS + static_cast<double>(k) / block.sampleRateHz;
    const double theta = angleAt(t);
    const double turns = theta / (2.0 * std::numbers::pi);
    // The keyphasor rises linearly from 0 to 5 V over 0.1 revolution centred on each whole
    // turn (so the interpolated 2.5 V crossing is the turn itself), then drops to 0.
    const double s = turns - std::round(turns);
    block.samples[0][k] = std::abs(s) < 0.05 ? 5.0 * (0.5 + s / 0.1) : 0.0;
    // x = A cos(theta - lag): the Bently phase lag from the pulse is `lag`.
    for (std::size_t p = 0; p < probes; ++p)
      block.samples[p + 1][k] =
        amplitudeAtRpmM(rpmAt(t)) * std::cos(theta - lagDegOf(p) * std::numbers::pi / 180.0);
  }
  return block;
}

/// The script: which blocks in which order, the stall, paced at kPaceFactor x real time.
class ScriptedRunUp : public io::SampleSource
{
public:
  ScriptedRunUp()
  {
    for (int b = 0; b < kBlocks; ++b)
    {
      if (b == 20 || b == 21)
        continue;
      if (b == 30)
        m_order.push_back(-1); // the stall
      m_order.push_back(b);
      if (b == 26)
        m_order.push_back(25);
    }
    m_start = std::chrono::steady_clock::now();
  }
  io::SourceStatus next(io::SampleBlock& block, std::chrono::milliseconds timeout) override
  {
    if (m_stopped || m_at >= m_order.size())
      return io::SourceStatus::Ended;
    const int b = m_order[m_at];
    const auto now = std::chrono::steady_clock::now();
    if (b < 0)
    {
      if (m_stallEnd == std::chrono::steady_clock::time_point{})
        m_stallEnd = now + std::chrono::milliseconds(1300);
      if (now < m_stallEnd)
      {
        std::this_thread::sleep_for(
          std::min<std::chrono::steady_clock::duration>(timeout, m_stallEnd - now));
        return io::SourceStatus::Waiting;
      }
      m_pauseS += 1.3;
      ++m_at;
      return io::SourceStatus::Waiting;
    }
    const auto due =
      m_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(m_pauseS + b * kBlockS / kPaceFactor));
    if (now < due)
    {
      std::this_thread::sleep_for(
        std::min<std::chrono::steady_clock::duration>(timeout, due - now));
      if (std::chrono::steady_clock::now() < due)
        return io::SourceStatus::Waiting;
    }
    block = scriptedBlock(b);
    ++m_at;
    return io::SourceStatus::Block;
  }
  void stop() override { m_stopped = true; }
  std::string description() const override { return "scripted run-up"; }

private:
  std::vector<int> m_order;
  std::size_t m_at = 0;
  std::chrono::steady_clock::time_point m_start, m_stallEnd{};
  double m_pauseS = 0.0;
  std::atomic<bool> m_stopped{ false };
};

const views::VectorCurve* curveNamed(const views::VectorResponseData& bode,
                                     const QString& name,
                                     views::CurveOrigin origin)
{
  for (const auto& c : bode.curves)
    if (c.name == name && c.origin == origin)
      return &c;
  return nullptr;
}
} // namespace

class LiveSessionRunUpTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void runUpThatGoesWrongIsSurvived()
  {
    QTemporaryDir dir;
    const std::string recording = dir.filePath("runup.csv").toStdString();
    std::mutex mutex;
    std::vector<twin::LiveStreamRevolution> revolutions;
    workbench::LiveSessionSettings settings;
    settings.learningS = 1.0;
    settings.stallAfterS = 0.5;
    settings.recordPath = recording;
    settings.onRevolution = [&](const twin::LiveStreamRevolution& r)
    {
      std::lock_guard lock(mutex);
      revolutions.push_back(r);
    };
    workbench::LiveSessionWorker worker(
      model::readModelFile(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json"),
      [] { return std::make_unique<ScriptedRunUp>(); },
      settings);
    worker.start();

    workbench::LiveSnapshot snap, last;
    QStringList messages;
    std::vector<std::size_t> bodeCounts; // X1's measured points in each snapshot while running
    QElapsedTimer clock;
    clock.start();
    while (!worker.isFinished() && clock.elapsed() < 120000)
    {
      if (worker.takeSnapshot(snap, last.version))
      {
        messages += snap.newMessages;
        if (const auto* c = curveNamed(snap.bode, "X1", views::CurveOrigin::Measured);
            c && snap.running)
          bodeCounts.push_back(c->speedRpm.size());
        last = snap;
      }
      QTest::qWait(50);
    }
    QVERIFY(worker.isFinished());
    while (worker.takeSnapshot(snap, last.version))
    {
      messages += snap.newMessages;
      last = snap;
    }
    QVERIFY(last.ended);
    const QString all = messages.join('\n');
    qInfo("%s", qPrintable(all));

    // Every irregularity said.
    QVERIFY2(all.contains("2 block(s) lost before block 22"), qPrintable(all));
    QVERIFY2(all.contains("block 25") && all.contains("discarded (late or repeated)"),
             qPrintable(all));
    QVERIFY2(all.contains("source stalled"), qPrintable(all));
    QVERIFY2(all.contains("sample rate changed from"), qPrintable(all));
    QVERIFY2(all.contains("Y3 disappeared"), qPrintable(all));
    QVERIFY2(all.contains("probe Y3 is not in the stream"), qPrintable(all));

    std::lock_guard lock(mutex);
    // Revolutions after each irregularity (stream times: drop at 2.0-2.2 s, late block at
    // 2.6 s, stall before 3.0 s, rate change at 4.0 s, Y3 gone at 5.5 s).
    auto revolutionsBetween = [&](double from, double to)
    {
      int n = 0;
      for (const auto& r : revolutions)
        n += r.revolution.vectors.timeS > from && r.revolution.vectors.timeS < to ? 1 : 0;
      return n;
    };
    qInfo("revolutions: %d, %d, %d, %d, %d",
          revolutionsBetween(2.2, 2.6),
          revolutionsBetween(2.7, 3.0),
          revolutionsBetween(3.0, 4.0),
          revolutionsBetween(4.0, 5.5),
          revolutionsBetween(5.5, 8.0));
    QVERIFY(revolutionsBetween(2.2, 2.6) > 5);
    QVERIFY(revolutionsBetween(2.7, 3.0) > 3);
    QVERIFY(revolutionsBetween(3.0, 4.0) > 15);
    QVERIFY(revolutionsBetween(4.0, 5.5) > 30);
    QVERIFY(revolutionsBetween(5.5, 8.0) > 60);
    // The twin follows without Y3.
    const auto& final = revolutions.back();
    QVERIFY(final.tracked.has_value());
    QVERIFY(final.tracked->updated);
    QCOMPARE(final.revolution.vectors.probes.size(), std::size_t(5));

    // Bode points appeared during the run, more in later snapshots.
    QVERIFY2(bodeCounts.size() >= 5, qPrintable(QString::number(bodeCounts.size())));
    QVERIFY(bodeCounts.back() > bodeCounts.front() + 50);
    // At the end: each probe's points span the run-up with the closed-form 1X; X1's include the
    // speeds before Y3 disappeared (kept across the channel change).
    for (std::size_t p = 0; p < 6; ++p)
    {
      const auto* c = curveNamed(last.bode, kProbes[p], views::CurveOrigin::Measured);
      QVERIFY2(c, kProbes[p]);
      QVERIFY2(c->speedRpm.size() > 100 || p == 5, qPrintable(QString::number(c->speedRpm.size())));
      QVERIFY(c->speedRpm.front() < 700.0);
      QVERIFY(c->speedRpm.back() > (p == 5 ? 2100.0 : 2900.0));
      for (std::size_t k = 0; k < c->speedRpm.size(); ++k)
      {
        const double expectedUm = amplitudeAtRpmM(c->speedRpm[k]) * 1e6;
        QVERIFY2(std::abs(c->amplitude[k] - expectedUm) < 0.02 * expectedUm,
                 qPrintable(QStringLiteral("%1 at %2 rpm: %3 um, expected %4")
                              .arg(kProbes[p])
                              .arg(c->speedRpm[k])
                              .arg(c->amplitude[k])
                              .arg(expectedUm)));
        double d = std::fmod(std::abs(c->phaseLagDeg[k] - lagDegOf(p)), 360.0);
        d = std::min(d, 360.0 - d);
        // The tracker spaces each revolution's points evenly in time (constant speed within a
        // turn); under the acceleration a = 5 rev/s^2 the true angle runs ahead by up to
        // 2 pi a / (8 f^2) mid-turn, which shifts the 1X phase by about 2/3 of it:
        // pi a / (6 f^2) rad (1.3 deg at 640 rpm, 0.06 deg at 3000 rpm); allowed 1.5 times
        // that plus 0.3 deg for the keyphasor edge.
        const double f = c->speedRpm[k] / 60.0;
        const double lagTolDeg =
          0.3 + 1.5 * (180.0 / std::numbers::pi) * (std::numbers::pi * 5.0 / (6.0 * f * f));
        QVERIFY2(d < lagTolDeg,
                 qPrintable(QStringLiteral("%1 at %2 rpm: %3 deg")
                              .arg(kProbes[p])
                              .arg(c->speedRpm[k])
                              .arg(c->phaseLagDeg[k])));
      }
      QVERIFY(curveNamed(
        last.bode, QStringLiteral("%1 twin").arg(kProbes[p]), views::CurveOrigin::Model));
    }

    // The 3D shaft: the measured 1X at the probe stations (X at 0 deg, Y at 90 deg: x and y),
    // the twin's estimate at the disks, from the last revolution.
    QVERIFY(last.hasShaft);
    const auto& z = last.shaftGeometry.nodePositionsM;
    QCOMPARE(last.shaftMotion.x.size(), z.size());
    auto nodeAt = [&](double position) -> int
    {
      for (std::size_t i = 0; i < z.size(); ++i)
        if (z[i] == position)
          return static_cast<int>(i);
      return -1;
    };
    const auto& v = final.revolution.vectors;
    int probeNodes = 0, diskNodes = 0;
    for (const auto& [xName, yName, position] :
         { std::tuple{ "X1", "Y1", 0.505 }, std::tuple{ "X2", "Y2", 0.33 } })
    {
      const int i = nodeAt(position);
      if (i < 0)
        continue;
      const auto xi = std::find(v.probes.begin(), v.probes.end(), xName) - v.probes.begin();
      const auto yi = std::find(v.probes.begin(), v.probes.end(), yName) - v.probes.begin();
      QVERIFY(std::abs(last.shaftMotion.x[i] - v.oneX[xi]) < 1e-9 * std::abs(v.oneX[xi]) + 1e-15);
      QVERIFY(std::abs(last.shaftMotion.y[i] - v.oneX[yi]) < 1e-9 * std::abs(v.oneX[yi]) + 1e-15);
      ++probeNodes;
    }
    for (const auto& st : final.tracked->stations)
    {
      const int i = nodeAt(st.positionM);
      if (i < 0 || st.positionM == 0.095) // station 3 (Y3 gone) is not a measured pair now
        continue;
      QVERIFY(std::abs(last.shaftMotion.x[i] - st.x) < 1e-9 * std::abs(st.x) + 1e-15);
      QVERIFY(std::abs(last.shaftMotion.y[i] - st.y) < 1e-9 * std::abs(st.y) + 1e-15);
      ++diskNodes;
    }
    QVERIFY2(probeNodes == 2, qPrintable(QString::number(probeNodes)));
    QVERIFY2(diskNodes >= 3, qPrintable(QString::number(diskNodes)));

    // The recording: every block taken, segment by segment, float32.
    std::vector<std::string> segments;
    for (int n = 1; n < 20; ++n)
    {
      const std::string path = io::recordingSegmentPath(recording, static_cast<std::size_t>(n));
      if (!QFileInfo::exists(QString::fromStdString(path)))
        break;
      segments.push_back(path);
    }
    // A new segment at the drop, the rate change and the channel change (the late block and
    // the stall keep the stream contiguous).
    QCOMPARE(segments.size(), std::size_t(4));
    std::size_t frames = 0;
    for (const auto& path : segments)
    {
      const io::RigLog log = io::readRigLog(path);
      QVERIFY(!log.channels.empty());
      frames += log.channels.front().samples.size();
    }
    // Taken: blocks 0-19 and 22-39 at 512 frames, 40-79 at 256 (late 25 discarded).
    QCOMPARE(frames, std::size_t(38 * 512 + 40 * 256));
    const io::RigLog lastSegment = io::readRigLog(segments.back());
    QCOMPARE(lastSegment.channels.size(), std::size_t(6)); // KP and five probes
    const io::SampleBlock b79 = scriptedBlock(79);
    const auto& x1 = lastSegment.channels[1].samples;
    for (std::size_t k = 0; k < 256; k += 17)
      QVERIFY(std::abs(x1[x1.size() - 256 + k] - b79.samples[1][k]) <=
              1e-6 * std::abs(b79.samples[1][k]) + 1e-12);
  }
};

QTEST_GUILESS_MAIN(LiveSessionRunUpTest)
#include "LiveSessionRunUpTest.moc"
