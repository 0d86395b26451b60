// Replays the libFuzzer corpus (tests/fuzz/corpus/<parser>/, seeds and whatever fuzzing
// found) through the same entry points the fuzz targets use, with the normal compiler, so
// that CI exercises every input that once broke a parser. Each must end in a result or a
// RigLogError: any other exception fails the row (a crash fails the test).

#include "TestSupport.h"
#include "fuzz/FuzzEntryPoints.h"

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace rotortwin;

class FuzzCorpusReplayTest : public QObject
{
  Q_OBJECT

private slots:
  void replay_data()
  {
    QTest::addColumn<QString>("parser");
    QTest::addColumn<QString>("file");
    const std::filesystem::path root =
      std::filesystem::path(ROTORTWIN_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
    int rows = 0;
    for (const char* parser : { "csv", "lvm", "uff", "channelmap", "model", "mat", "wav" })
    {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(root / parser))
        if (e.is_regular_file())
          files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files)
      {
        QTest::newRow(qPrintable(
          QString("%1/%2").arg(parser).arg(QString::fromStdString(f.filename().string()))))
          << QString(parser) << QString::fromStdString(f.string());
        ++rows;
      }
    }
    QVERIFY2(rows >= 12, "the seed corpus is missing");
  }

  void replay()
  {
    QFETCH(QString, parser);
    QFETCH(QString, file);
    std::ifstream in(file.toStdString(), std::ios::binary);
    QVERIFY(in);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    try
    {
      if (parser == "csv")
        fuzz::fuzzCsv(data, bytes.size());
      else if (parser == "lvm")
        fuzz::fuzzLvm(data, bytes.size());
      else if (parser == "uff")
        fuzz::fuzzUff(data, bytes.size());
      else if (parser == "channelmap")
        fuzz::fuzzChannelMap(data, bytes.size());
      else if (parser == "mat")
        fuzz::fuzzMat(data, bytes.size());
      else if (parser == "wav")
        fuzz::fuzzWav(data, bytes.size());
      else
        fuzz::fuzzModel(data, bytes.size());
    }
    catch (const std::exception& e)
    {
      QFAIL(qPrintable(QString("escaped exception: ") + e.what()));
    }
  }
};

QTEST_GUILESS_MAIN(FuzzCorpusReplayTest)
#include "FuzzCorpusReplayTest.moc"
