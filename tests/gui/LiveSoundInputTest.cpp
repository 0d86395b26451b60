/// The Live panel's sound-card input (issue 14) without a sound card: synthetic PCM in each
/// format Qt Multimedia delivers (int16, int32, uint8, float; 2 to 4 channels; 8 kHz to 48 kHz)
/// written through a QBuffer, or through a sequential device in pieces that cut frames and
/// samples, becomes the project's sample blocks with the values of the closed-form conversion
/// (int16 code / 32768, int32 code / 2^31, (uint8 - 128) / 128, float as is; probes times the
/// sensitivity), 0.1 s per block, times from the first frame. A synthetic rig signal (a
/// keyphasor pulse every 1/20 s and a 1X sine) through the Live panel's worker gives 1200 rpm
/// and the sine's amplitude and phase. And the real Live panel, on a machine without a sound
/// input (like the build machine), lists none and says so in plain words; Start stays off.
#include "GuiTestSupport.h"
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "signal/OrderTracking.h"
#include "twin/LiveTwinStream.h"
#include "workbench/LivePanel.h"
#include "workbench/LiveSessionWorker.h"
#include "workbench/PcmBlockAssembler.h"
#include "workbench/ProjectDocument.h"
#include "workbench/SoundCardSource.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QBuffer>
#include <QComboBox>
#include <QLabel>
#include <QMediaDevices>
#include <QPushButton>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <mutex>
#include <numbers>

using namespace rotortwin;
using namespace rotortwin::workbench;

namespace
{
QAudioFormat formatOf(QAudioFormat::SampleFormat f, int channels, int rateHz)
{
  QAudioFormat format;
  format.setSampleFormat(f);
  format.setChannelCount(channels);
  format.setSampleRate(rateHz);
  return format;
}

/// The integer code of the value v (in full scale) for each format, and its bytes.
void putSample(QByteArray& out, QAudioFormat::SampleFormat f, double v)
{
  switch (f)
  {
    case QAudioFormat::Int16:
    {
      const auto c =
        static_cast<std::int16_t>(std::clamp(std::lround(v * 32768.0), -32768L, 32767L));
      out.append(reinterpret_cast<const char*>(&c), sizeof c);
      break;
    }
    case QAudioFormat::Int32:
    {
      const auto c = static_cast<std::int32_t>(
        std::clamp<long long>(std::llround(v * 2147483648.0), -2147483648LL, 2147483647LL));
      out.append(reinterpret_cast<const char*>(&c), sizeof c);
      break;
    }
    case QAudioFormat::UInt8:
    {
      const auto c =
        static_cast<unsigned char>(std::clamp(std::lround(v * 128.0 + 128.0), 0L, 255L));
      out.append(reinterpret_cast<const char*>(&c), sizeof c);
      break;
    }
    default:
    {
      const auto c = static_cast<float>(v);
      out.append(reinterpret_cast<const char*>(&c), sizeof c);
      break;
    }
  }
}

/// A sequential device that delivers what is written to it, piece by piece (readyRead each).
class PcmPipe : public QIODevice
{
public:
  PcmPipe() { open(QIODevice::ReadOnly); }
  void deliver(const QByteArray& bytes)
  {
    m_data.append(bytes);
    Q_EMIT readyRead();
  }
  bool isSequential() const override { return true; }
  qint64 bytesAvailable() const override { return m_data.size() + QIODevice::bytesAvailable(); }

protected:
  qint64 readData(char* data, qint64 max) override
  {
    const qint64 n = std::min<qint64>(max, m_data.size());
    std::memcpy(data, m_data.constData(), static_cast<std::size_t>(n));
    m_data.remove(0, n);
    return n;
  }
  qint64 writeData(const char*, qint64) override { return -1; }

private:
  QByteArray m_data;
};

/// Channel c at frame k of the synthetic pattern: distinct values across channels and frames,
/// within +-0.9 full scale.
double patternValue(int c, std::size_t k)
{
  return 0.9 * std::sin(0.37 * static_cast<double>(k) + 1.3 * c);
}

std::vector<io::SampleBlock> drain(io::SampleSource& s)
{
  std::vector<io::SampleBlock> out;
  io::SampleBlock b;
  while (s.next(b, std::chrono::milliseconds(0)) == io::SourceStatus::Block)
    out.push_back(std::move(b));
  return out;
}
} // namespace

class LiveSoundInputTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void fullScaleOfEachFormat()
  {
    // The codes at the ends of each format and one in between, against their closed forms.
    struct Case
    {
      QAudioFormat::SampleFormat f;
      QByteArray bytes;
      double expected;
    };
    auto bytesOf = [](auto v) { return QByteArray(reinterpret_cast<const char*>(&v), sizeof v); };
    const std::vector<Case> cases = {
      { QAudioFormat::Int16, bytesOf(std::int16_t(-32768)), -1.0 },
      { QAudioFormat::Int16, bytesOf(std::int16_t(16384)), 0.5 },
      { QAudioFormat::Int16, bytesOf(std::int16_t(32767)), 32767.0 / 32768.0 },
      { QAudioFormat::Int32, bytesOf(std::int32_t(-2147483647 - 1)), -1.0 },
      { QAudioFormat::Int32, bytesOf(std::int32_t(1 << 29)), 0.25 },
      { QAudioFormat::UInt8, bytesOf(std::uint8_t(0)), -1.0 },
      { QAudioFormat::UInt8, bytesOf(std::uint8_t(128)), 0.0 },
      { QAudioFormat::UInt8, bytesOf(std::uint8_t(192)), 0.5 },
      { QAudioFormat::Float, bytesOf(-0.75f), -0.75 },
    };
    for (const auto& c : cases)
      QCOMPARE(PcmBlockAssembler::fullScaleValue(c.f, c.bytes.constData()), c.expected);
  }

  void blocksFromABuffer_data()
  {
    QTest::addColumn<int>("format");
    QTest::addColumn<int>("channels");
    QTest::addColumn<int>("rate");
    QTest::addColumn<double>("tolerance");
    // The tolerance is half a code of the format (the rounding of the synthetic values).
    QTest::newRow("int16 stereo 48 kHz") << int(QAudioFormat::Int16) << 2 << 48000 << 0.5 / 32768;
    QTest::newRow("int32 3 ch 44.1 kHz")
      << int(QAudioFormat::Int32) << 3 << 44100 << 0.5 / 2147483648.0;
    QTest::newRow("uint8 4 ch 8 kHz") << int(QAudioFormat::UInt8) << 4 << 8000 << 0.5 / 128;
    QTest::newRow("float stereo 96 kHz") << int(QAudioFormat::Float) << 2 << 96000 << 1e-7;
  }
  void blocksFromABuffer()
  {
    QFETCH(int, format);
    QFETCH(int, channels);
    QFETCH(int, rate);
    QFETCH(double, tolerance);
    const auto f = static_cast<QAudioFormat::SampleFormat>(format);
    const double sensitivityM = 2e-3; // 2 mm per full scale
    // 0.35 s: three whole blocks of 0.1 s and a part that waits for more.
    const auto frames = static_cast<std::size_t>(0.35 * rate);
    QByteArray pcm;
    for (std::size_t k = 0; k < frames; ++k)
      for (int c = 0; c < channels; ++c)
        putSample(pcm, f, patternValue(c, k));
    QBuffer buffer(&pcm);
    QVERIFY(buffer.open(QIODevice::ReadOnly));
    SoundCardSource source(&buffer, formatOf(f, channels, rate), sensitivityM, "synthetic");
    const auto notices = source.takeNotices();
    QCOMPARE(notices.size(), std::size_t(1));
    QVERIFY2(QString::fromStdString(notices[0]).contains(QString::number(rate) + " Hz"),
             notices[0].c_str());
    const auto blocks = drain(source);
    QCOMPARE(blocks.size(), std::size_t(3));
    const auto perBlock = static_cast<std::size_t>(std::lround(0.1 * rate));
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
      const auto& block = blocks[b];
      QVERIFY2(block.problem().empty(), block.problem().c_str());
      QCOMPARE(block.sequence, std::uint64_t(b));
      QCOMPARE(block.sampleRateHz, double(rate));
      QCOMPARE(block.firstSampleTimeS, double(b * perBlock) / rate);
      QCOMPARE(block.frames(), perBlock);
      QCOMPARE(block.channels.size(), std::size_t(channels));
      QCOMPARE(block.channels[0].name, std::string("KP"));
      QCOMPARE(block.channels[1].name, std::string("ch2"));
      QCOMPARE(block.channels[1].unit, std::string("m"));
      for (int c = 0; c < channels; ++c)
        for (std::size_t k = 0; k < perBlock; k += 7)
        {
          const double expected = patternValue(c, b * perBlock + k) * (c == 0 ? 1.0 : sensitivityM);
          const double tol = tolerance * (c == 0 ? 1.0 : sensitivityM);
          QVERIFY2(std::abs(block.samples[static_cast<std::size_t>(c)][k] - expected) <= tol,
                   qPrintable(QStringLiteral("channel %1 frame %2: %3 vs %4")
                                .arg(c + 1)
                                .arg(k)
                                .arg(block.samples[static_cast<std::size_t>(c)][k], 0, 'g', 12)
                                .arg(expected, 0, 'g', 12)));
        }
    }
  }

  void piecesThatCutFrames()
  {
    // int32, 3 channels (12-byte frames), 44.1 kHz, delivered in pieces of 7 bytes: every
    // piece cuts a sample; the blocks are the same as from one buffer.
    const auto f = QAudioFormat::Int32;
    const int channels = 3, rate = 44100;
    const auto frames = static_cast<std::size_t>(0.2 * rate);
    QByteArray pcm;
    for (std::size_t k = 0; k < frames; ++k)
      for (int c = 0; c < channels; ++c)
        putSample(pcm, f, patternValue(c, k));
    PcmPipe pipe;
    SoundCardSource source(&pipe, formatOf(f, channels, rate), 1e-3, "pieces");
    for (qsizetype at = 0; at < pcm.size(); at += 7)
      pipe.deliver(pcm.mid(at, 7));
    QBuffer whole(&pcm);
    QVERIFY(whole.open(QIODevice::ReadOnly));
    SoundCardSource reference(&whole, formatOf(f, channels, rate), 1e-3, "whole");
    const auto a = drain(source), b = drain(reference);
    QCOMPARE(a.size(), std::size_t(2));
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
    {
      QCOMPARE(a[i].firstSampleTimeS, b[i].firstSampleTimeS);
      QVERIFY(a[i].samples == b[i].samples);
    }
  }

  void formatsItCannotReadAreSaid()
  {
    QByteArray none;
    QBuffer buffer(&none);
    QVERIFY(buffer.open(QIODevice::ReadOnly));
    try
    {
      SoundCardSource s(&buffer, formatOf(QAudioFormat::Int16, 1, 48000), 1e-3, "mono");
      QFAIL("a mono input was taken");
    }
    catch (const std::invalid_argument& e)
    {
      QVERIFY2(QString(e.what()).contains("1 channel") && QString(e.what()).contains("two"),
               e.what());
    }
    try
    {
      SoundCardSource s(&buffer, formatOf(QAudioFormat::Unknown, 2, 48000), 1e-3, "odd");
      QFAIL("an unknown sample format was taken");
    }
    catch (const std::invalid_argument& e)
    {
      QVERIFY2(QString(e.what()).contains("format"), e.what());
    }
  }

  void aSyntheticRigThroughTheLiveWorker()
  {
    // int16 stereo at 48 kHz, 1 s: a keyphasor pulse (0.8 FS for 1 ms) every 2400 frames
    // (20 rev/s = 1200 rpm) and on ch2 a 1X sine of 0.5 FS, i.e. 0.5 mm at 1 mm per full scale,
    // lagging the pulse by 60 deg: x(t) = A cos(Omega t - 60 deg) from the pulse, so the
    // Bently phase lag is 60 deg and |1X| = A (0-peak). Tolerance: 0.02 rpm (the trigger
    // interpolates between samples), 1e-3 relative (int16 rounding, linear resampling), 0.2 deg.
    const int rate = 48000;
    const double amplitudeFs = 0.5, lagDeg = 60.0, sensitivityM = 1e-3;
    QByteArray pcm;
    for (int k = 0; k < rate; ++k)
    {
      const int inRev = k % 2400;
      putSample(pcm, QAudioFormat::Int16, inRev < 48 ? 0.8 : 0.0);
      const double angle = 2.0 * std::numbers::pi * inRev / 2400.0;
      putSample(pcm,
                QAudioFormat::Int16,
                amplitudeFs * std::cos(angle - lagDeg * std::numbers::pi / 180.0));
    }
    auto buffer = std::make_shared<QBuffer>();
    buffer->setData(pcm);
    QVERIFY(buffer->open(QIODevice::ReadOnly));
    auto source = std::make_shared<SoundCardSource>(
      buffer.get(), formatOf(QAudioFormat::Int16, 2, rate), sensitivityM, "synthetic rig");
    source->stop(); // everything is in: the stream ends after the blocks
    std::mutex mutex;
    std::vector<signal::RevolutionVectors> revolutions;
    LiveSessionSettings settings;
    settings.learningS = 0.5;
    settings.onRevolution = [&](const twin::LiveStreamRevolution& r)
    {
      std::lock_guard lock(mutex);
      revolutions.push_back(r.revolution.vectors);
    };
    struct Forward : io::SampleSource
    {
      std::shared_ptr<SoundCardSource> s;
      io::SourceStatus next(io::SampleBlock& b, std::chrono::milliseconds t) override
      {
        return s->next(b, t);
      }
      void stop() override { s->stop(); }
      std::string description() const override { return s->description(); }
    };
    LiveSessionWorker worker(
      model::readModelFile(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json"),
      [source]() -> std::unique_ptr<io::SampleSource>
      {
        auto f = std::make_unique<Forward>();
        f->s = source;
        return f;
      },
      settings);
    worker.start();
    QTRY_VERIFY_WITH_TIMEOUT(worker.isFinished(), 120000);
    std::lock_guard lock(mutex);
    // The source says it stopped before its blocks were taken? No: stop() ends the stream only
    // after the queued blocks (next() returns them first). 1 s = 20 revolutions, the first
    // pulse opens the first one.
    QVERIFY2(revolutions.size() >= 15, qPrintable(QString::number(revolutions.size())));
    for (const auto& r : revolutions)
    {
      QCOMPARE(r.probes.front(), std::string("ch2"));
      QVERIFY2(std::abs(r.speedRpm - 1200.0) < 0.02, qPrintable(QString::number(r.speedRpm)));
      RT_COMPARE_REL(std::abs(r.oneX.front()), amplitudeFs * sensitivityM, 1e-3);
      QVERIFY2(std::abs(signal::phaseLagDegOf(r.oneX.front()) - lagDeg) < 0.2,
               qPrintable(QString::number(signal::phaseLagDegOf(r.oneX.front()))));
    }
  }

  void thePanelSaysWhenThereIsNoSoundInput()
  {
    ProjectDocument document;
    document.resetToModel(model::readModelFile(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json"),
                          QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json"));
    LivePanel panel(&document);
    panel.resize(1000, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel, rotortwin::test::kWindowWaitMs));
    auto* kind = panel.findChild<QComboBox*>(QStringLiteral("liveSourceKind"));
    auto* devices = panel.findChild<QComboBox*>(QStringLiteral("liveSoundDevice"));
    auto* note = panel.findChild<QLabel*>(QStringLiteral("liveSoundNote"));
    auto* start = panel.findChild<QPushButton*>(QStringLiteral("liveStart"));
    QVERIFY(kind && devices && note && start);
    // Choose the sound card with the keyboard, as a person does.
    kind->setFocus();
    QTest::keyClick(kind, Qt::Key_Down);
    QTest::keyClick(kind, Qt::Key_Down);
    QCOMPARE(kind->currentIndex(), int(LivePanel::SoundCard));
    QTRY_VERIFY(note->isVisible());
    const auto found = QMediaDevices::audioInputs();
    QCOMPARE(devices->count(), int(found.size()));
    if (found.isEmpty())
    {
      QCOMPARE(note->text(), QStringLiteral("No sound input device was found on this computer."));
      QVERIFY(!devices->isEnabled());
      QVERIFY(!start->isEnabled());
      QTest::mouseClick(start, Qt::LeftButton);
      QVERIFY(!panel.isRunning());
    }
    else
    {
      for (int i = 0; i < found.size(); ++i)
        QCOMPARE(devices->itemText(i), found[i].description());
      QVERIFY2(note->text().contains(QString::number(found.size())), qPrintable(note->text()));
      QVERIFY(start->isEnabled());
    }
    QString dir = qEnvironmentVariable("ROTORTWIN_SCREENSHOT_DIR");
    if (!dir.isEmpty())
      panel.grab().save(dir + QStringLiteral("/live-no-sound-input.png"));
    document.markSaved();
  }
};

int main(int argc, char** argv)
{
  rotortwin::workbench::prepareApplication();
  QApplication app(argc, argv);
  LiveSoundInputTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "LiveSoundInputTest.moc"
