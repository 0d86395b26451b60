// WAV through libsndfile: files written here with libsndfile itself.

#include "io/WavReader.h"
#include "TestSupport.h"
#include "io/RigLogReader.h"

#include <sndfile.h>

#include <QTemporaryDir>

#include <filesystem>
#include <fstream>

using namespace rotortwin;

class WavReaderTest : public QObject
{
  Q_OBJECT

private slots:
  // 16-bit PCM, 2 channels at 8 kHz: full scale is 32768, so 16384 reads as 0.5 FS and -32768
  // as -1 (exact in binary).
  void pcm16()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("a.wav").toStdString();
    SF_INFO info{};
    info.channels = 2;
    info.samplerate = 8000;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    QVERIFY(f);
    std::vector<short> frames;
    for (int i = 0; i < 1000; ++i)
    {
      frames.push_back(16384);
      frames.push_back(i == 999 ? -32768 : static_cast<short>(i));
    }
    QCOMPARE(sf_writef_short(f, frames.data(), 1000), sf_count_t(1000));
    sf_close(f);

    const io::RigLog log = io::readRigLog(path);
    QCOMPARE(log.channels.size(), std::size_t(2));
    QCOMPARE(log.channels[0].name, std::string("ch1"));
    QCOMPARE(log.channels[0].unit, std::string("FS"));
    QCOMPARE(log.channels[0].sampleRateHz, 8000.0);
    QCOMPARE(log.channels[0].samples.size(), std::size_t(1000));
    QCOMPARE(log.channels[0].samples[10], 0.5);
    QCOMPARE(log.channels[1].samples[3], 3.0 / 32768.0);
    QCOMPARE(log.channels[1].samples.back(), -1.0);
  }

  // Float WAV written by writeWav keeps float precision (relative 6e-8).
  void floatRoundTrip()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("f.wav").toStdString();
    io::RigLog log;
    log.channels.push_back({ "a", "V", 51200.0, 0.0, { 0.1, -2.5, 3.25 }, std::nullopt });
    io::writeWav(path, log);
    const io::RigLog back = io::readRigLog(path);
    QCOMPARE(back.channels.front().sampleRateHz, 51200.0);
    RT_COMPARE_REL(back.channels.front().samples[0], 0.1, 6e-8);
    QCOMPARE(back.channels.front().samples[1], -2.5);
  }

  // A truncated and a garbage .wav: RigLogError naming the file.
  void badFiles()
  {
    QTemporaryDir dir;
    const std::string good = dir.filePath("g.wav").toStdString();
    io::RigLog log;
    log.channels.push_back({ "a", "V", 1000.0, 0.0, std::vector<double>(500, 0.25), std::nullopt });
    io::writeWav(good, log);
    const std::string cut = dir.filePath("cut.wav").toStdString();
    std::filesystem::copy_file(good, cut);
    std::filesystem::resize_file(cut, 30);
    const std::string junk = dir.filePath("junk.wav").toStdString();
    std::ofstream(junk) << "this is not audio";
    for (const auto& p : { cut, junk })
    {
      try
      {
        io::readRigLog(p);
        QFAIL("expected RigLogError");
      }
      catch (const io::RigLogError& e)
      {
        QCOMPARE(e.file(), p);
      }
    }
  }

  // The case of issue 13: a 16-bit mono WAV of 8000 frames cut to 44 + 239 x 2 bytes.
  // libsndfile alone read it as a whole file of 239 frames; now the header's 8000 frames
  // against the 239 present is an error with the data chunk's byte offset (36: after the
  // 12-byte RIFF header and the 24-byte fmt chunk).
  void cutWavIsRefused()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("cut.wav").toStdString();
    writePcm16(path, 8000, 1, 8000);
    QCOMPARE(std::filesystem::file_size(path), std::uintmax_t(44 + 8000 * 2));
    std::filesystem::resize_file(path, 44 + 239 * 2);
    try
    {
      io::readRigLog(path);
      QFAIL("a cut WAV must be refused");
    }
    catch (const io::RigLogError& e)
    {
      QCOMPARE(e.file(), path);
      QVERIFY(e.problem() == io::RigLogProblem::Truncated);
      QCOMPARE(e.byteOffset(), std::int64_t(36));
      QVERIFY2(e.reason().find("8000 frames") != std::string::npos, e.what());
      QVERIFY2(e.reason().find("239 whole frames") != std::string::npos, e.what());
    }
  }

  // Header fields that contradict each other: a byte rate that is not rate x frame size (a
  // wrong sample-rate field), a sample rate of 0, a frame size of 3 bytes for 16-bit mono.
  void inconsistentHeaderIsRefused_data()
  {
    QTest::addColumn<int>("offset");
    QTest::addColumn<quint32>("value");
    QTest::addColumn<int>("bytes");
    QTest::addColumn<QString>("needle");
    // fmt chunk data starts at byte 20: tag 20, channels 22, rate 24, byte rate 28, align 32.
    QTest::newRow("sample rate field") << 24 << quint32(44100) << 4 << "bytes per second";
    QTest::newRow("zero rate") << 24 << quint32(0) << 4 << "0 Hz";
    QTest::newRow("frame size") << 32 << quint32(3) << 2 << "frames";
  }
  void inconsistentHeaderIsRefused()
  {
    QFETCH(int, offset);
    QFETCH(quint32, value);
    QFETCH(int, bytes);
    QFETCH(QString, needle);
    QTemporaryDir dir;
    const std::string path = dir.filePath("bad.wav").toStdString();
    writePcm16(path, 8000, 1, 100);
    {
      std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(offset);
      for (int i = 0; i < bytes; ++i)
        f.put(static_cast<char>((value >> (8 * i)) & 0xffu));
    }
    try
    {
      io::readRigLog(path);
      QFAIL("an inconsistent header must be refused");
    }
    catch (const io::RigLogError& e)
    {
      QVERIFY2(QString::fromStdString(e.reason()).contains(needle), e.what());
      QCOMPARE(e.byteOffset(), std::int64_t(12));
    }
  }

  // A recorder stopped before it wrote the data size (0xFFFFFFFF placeholder): the whole
  // frames present are read and a warning says that the length was not stated.
  void unstatedLengthIsAPartialRead()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("stream.wav").toStdString();
    writePcm16(path, 8000, 1, 1000);
    {
      std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(40);
      for (int i = 0; i < 4; ++i)
        f.put(static_cast<char>(0xff));
    }
    std::filesystem::resize_file(path, 44 + 600 * 2 + 1); // 600 frames and half a sample
    const io::RigLog log = io::readRigLog(path);
    QCOMPARE(log.channels.front().samples.size(), std::size_t(600));
    QCOMPARE(log.warnings.size(), std::size_t(1));
    QVERIFY2(log.warnings.front().find("does not state the length") != std::string::npos,
             log.warnings.front().c_str());
  }

private:
  /// 16-bit PCM through libsndfile: `frames` frames of a ramp.
  static void writePcm16(const std::string& path, int rate, int channels, int frames)
  {
    SF_INFO info{};
    info.channels = channels;
    info.samplerate = rate;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    QVERIFY(f);
    std::vector<short> v(static_cast<std::size_t>(frames * channels));
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = static_cast<short>(i % 30000);
    sf_writef_short(f, v.data(), frames);
    sf_close(f);
  }
};

QTEST_GUILESS_MAIN(WavReaderTest)
#include "WavReaderTest.moc"
