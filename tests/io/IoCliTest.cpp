/// The rig-log readers through rotortwin-cli (QProcess), as issues 9 and 13 found them: a cut
/// .mat or .wav file is refused (exit 1) with the file and what is missing, never read with
/// filled-in samples; a missing sample rate is asked for with the CLI's own option.
#include "CliRun.h"
#include "TestSupport.h"

#include <sndfile.h>

#include <QTemporaryDir>

#include <filesystem>

using namespace rotortwin;

namespace
{
test::CliRun cli(const QStringList& args)
{
  return test::runCli(QStringLiteral(ROTORTWIN_CLI), args);
}

QString copyCut(const QTemporaryDir& dir,
                const std::string& source,
                const QString& name,
                std::uintmax_t keep)
{
  const QString path = dir.filePath(name);
  std::filesystem::copy_file(source, path.toStdString());
  if (keep > 0)
    std::filesystem::resize_file(path.toStdString(), keep);
  return path;
}
} // namespace

class IoCliTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  // Issue 9: CWRU 105 cut at 1 000 000 bytes, rate given. Before: exit 0, the fan-end channel
  // 121265 samples of which 117564 zeros. Now: exit 1 naming the variable and the 3701 values
  // present (layout in MatReaderTest::truncatedCwruIsRefused).
  void cutMatIsRefused()
  {
    QTemporaryDir dir;
    const QString cut = copyCut(dir,
                                test::dataPath("real/cwru-bearing/12k_Drive_End_IR007_0_105.mat"),
                                QStringLiteral("IR007_copy.mat"),
                                1000000);
    const auto r =
      cli({ QStringLiteral("info"), cut, QStringLiteral("--rate"), QStringLiteral("12000") });
    QCOMPARE(r.exitCode, 1);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(cut), r.err.constData());
    QVERIFY2(err.contains(QStringLiteral("X105_FE_time")), r.err.constData());
    QVERIFY2(err.contains(QStringLiteral("3701 of its 121265")), r.err.constData());
    QVERIFY2(r.out.isEmpty(), r.out.constData());
  }

  // Issue 13: CWRU 97 cut to 3864310 bytes. Before: `diagnose --rate 48000` exit 0 with the
  // last samples zero. Now: exit 1, nothing diagnosed.
  void cutMatIsNotDiagnosed()
  {
    QTemporaryDir dir;
    const QString cut = copyCut(dir,
                                test::dataPath("real/cwru-bearing/normal_0_97.mat"),
                                QStringLiteral("normal_0_97.mat"),
                                3864310);
    const auto r =
      cli({ QStringLiteral("diagnose"), cut, QStringLiteral("--rate"), QStringLiteral("48000") });
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("X097_FE_time")), r.err.constData());
  }

  // Issue 13: a 16-bit WAV of 8000 frames cut to 239. Before: accepted silently as 239 frames.
  void cutWavIsRefused()
  {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cut.wav"));
    SF_INFO info{};
    info.channels = 1;
    info.samplerate = 8000;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open(path.toLocal8Bit().constData(), SFM_WRITE, &info);
    QVERIFY(f);
    std::vector<short> v(8000, 1000);
    sf_writef_short(f, v.data(), 8000);
    sf_close(f);
    std::filesystem::resize_file(path.toStdString(), 44 + 239 * 2);
    const auto r = cli({ QStringLiteral("info"), path });
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("8000 frames")), r.err.constData());
  }

  // A whole CWRU file under a name no known-dataset rule covers: the message says the rate is
  // not stored and names the CLI's option; with the option the file reads (121265 samples).
  void missingRateNamesTheOption()
  {
    QTemporaryDir dir;
    const QString copy = copyCut(dir,
                                 test::dataPath("real/cwru-bearing/12k_Drive_End_IR007_0_105.mat"),
                                 QStringLiteral("run3.mat"),
                                 0);
    const auto r = cli({ QStringLiteral("info"), copy });
    QCOMPARE(r.exitCode, 1);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(QStringLiteral("the sample rate is not stored in this file; give it "
                                         "with --rate HZ")),
             r.err.constData());
    QVERIFY2(!err.contains(QStringLiteral("ReadOptions")), r.err.constData());
    const auto ok =
      cli({ QStringLiteral("info"), copy, QStringLiteral("--rate"), QStringLiteral("12000") });
    QCOMPARE(ok.exitCode, 0);
    QVERIFY2(ok.out.contains("121265"), ok.out.constData());
  }
};

QTEST_GUILESS_MAIN(IoCliTest)
#include "IoCliTest.moc"
