// Replays the libFuzzer corpus (tests/fuzz/corpus/<parser>/, seeds and whatever fuzzing
// found) through the same entry points the fuzz targets use, with the normal compiler, so
// that CI exercises every input that once broke a parser. Each must end in a result or a
// RigLogError: any other exception fails the row (a crash fails the test).

#include "TestSupport.h"
#include "fuzz/FuzzEntryPoints.h"
#include "fuzz/FuzzProjectEntryPoint.h"

#include <QFileInfo>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

using namespace rotortwin;

namespace
{
using EntryPoint = bool (*)(const std::uint8_t*, std::size_t);

/// Corpus folder name -> the entry point its inputs go through.
const std::map<QString, EntryPoint>& entryPoints()
{
  static const std::map<QString, EntryPoint> table = {
    { "csv", fuzz::fuzzCsv },
    { "lvm", fuzz::fuzzLvm },
    { "uff", fuzz::fuzzUff },
    { "channelmap", fuzz::fuzzChannelMap },
    { "mat", fuzz::fuzzMat },
    { "wav", fuzz::fuzzWav },
    { "model", fuzz::fuzzModel },
    { "vectortable", fuzz::fuzzVectorTable },
    { "vectormapping", fuzz::fuzzVectorMapping },
    { "vectorsfile", fuzz::fuzzVectorsFile },
    { "project", fuzz::fuzzProject },
  };
  return table;
}
} // namespace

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
    // Every folder of the corpus, so that a target's corpus without an entry point here fails.
    std::vector<std::filesystem::path> folders;
    for (const auto& e : std::filesystem::directory_iterator(root))
      if (e.is_directory())
        folders.push_back(e.path());
    std::sort(folders.begin(), folders.end());
    for (const auto& folder : folders)
    {
      std::vector<std::filesystem::path> files;
      const QString parser = QString::fromStdString(folder.filename().string());
      QVERIFY2(entryPoints().count(parser), qPrintable("no entry point for the corpus " + parser));
      QVERIFY2(!std::filesystem::is_empty(folder), qPrintable("empty corpus " + parser));
      for (const auto& e : std::filesystem::directory_iterator(folder))
        if (e.is_regular_file())
          files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files)
      {
        QTest::newRow(qPrintable(
          QString("%1/%2").arg(parser).arg(QString::fromStdString(f.filename().string()))))
          << parser << QString::fromStdString(f.string());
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
      const auto entry = entryPoints().find(parser);
      QVERIFY2(entry != entryPoints().end(), qPrintable("no entry point for " + parser));
      const bool read = entry->second(data, bytes.size());
      // A seed is a valid file of its format: one that no longer reads seeds nothing.
      if (QFileInfo(file).fileName().startsWith(QLatin1String("seed-")))
        QVERIFY2(read, qPrintable(file + " is a seed but does not read"));
    }
    catch (const std::exception& e)
    {
      QFAIL(qPrintable(QString("escaped exception: ") + e.what()));
    }
  }
};

QTEST_GUILESS_MAIN(FuzzCorpusReplayTest)
#include "FuzzCorpusReplayTest.moc"
