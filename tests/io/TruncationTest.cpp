// Every reader on files cut at many byte offsets: each cut must give either a RigLogError that
// names the cut file, or a log whose every channel and spectrum is an exact prefix of the whole
// file's (no zero-filled or invented tail, equal length across channels, never more samples
// than the whole file has). Files: the real measured files in tests/data/real (CWRU .mat v5,
// Plexiglas .mat v5 compressed, LabVIEW .lvm spectrum), an excerpt of the RK 4 campaign's
// run-up CSV (tests/data/real/rk4-unbalance-campaign), every file of the shared data folder when
// ROTORTWIN_SHARED_DATA names one, and for the formats no real file here has (WAV, UFF 58 and
// 58b, MAT v7.3) files written with libsndfile, our UFF writer and matio.
//
// Offsets per file: 200 spread evenly over the file, plus every offset in the first 1 KiB and in
// the last 512 bytes (64 in files over 1 MiB; every offset when the file is under 12 KiB). The cut
// is made in place with resize_file from the largest offset down, so a cut costs one read. The
// counts per reader are printed (qInfo) for the note.

#include "TestSupport.h"
#include "io/ChannelMap.h"
#include "io/MeasuredVectorsFile.h"
#include "io/RigLogReader.h"
#include "io/UffFile.h"
#include "io/VectorTable.h"
#include "io/WavReader.h"
#include "model/ModelFile.h"

#include <matio.h>
#include <sndfile.h>

#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

using namespace rotortwin;
namespace fs = std::filesystem;

namespace
{

struct Tally
{
  std::size_t offsets = 0;
  std::size_t errors = 0;
  std::size_t errorsWithPlace = 0;
  std::size_t partialReads = 0;
  std::size_t wholeReads = 0;
};

std::map<std::string, Tally>& tallies()
{
  static std::map<std::string, Tally> t;
  return t;
}

/// The offsets a file of `size` bytes is cut at, largest first.
std::vector<std::uint64_t> cutOffsets(std::uint64_t size)
{
  std::set<std::uint64_t> s;
  if (size < 12 * 1024)
    for (std::uint64_t k = 0; k < size; ++k)
      s.insert(k);
  else
  {
    for (int k = 0; k < 200; ++k)
      s.insert(size * static_cast<std::uint64_t>(k) / 200);
    for (std::uint64_t k = 0; k < 1024; ++k)
      s.insert(k);
    // The last bytes: 512 of them, 64 in files over 1 MiB (a cut there costs a whole read;
    // 64 bytes are still the last three rows of the LVM file, the last values of a .mat).
    const std::uint64_t tail = size > (1u << 20) ? 64 : 512;
    for (std::uint64_t k = size - tail; k < size; ++k)
      s.insert(k);
  }
  return { s.rbegin(), s.rend() };
}

/// Checks `part` (read from a cut copy) against `whole`: names, units and rates as in the
/// whole file, every channel an exact prefix of the whole one and all of one length; the same
/// for spectra. A last sample may differ only when the reader warned about the last line.
QString prefixProblem(const io::RigLog& part, const io::RigLog& whole)
{
  if (part.channels.size() > whole.channels.size() || part.spectra.size() > whole.spectra.size())
    return QStringLiteral("more channels or spectra than the whole file");
  const bool lastLineWarned =
    std::any_of(part.warnings.begin(),
                part.warnings.end(),
                [](const std::string& w) { return w.find("line break") != std::string::npos; });
  std::optional<std::size_t> length;
  for (const auto& c : part.channels)
  {
    const io::Channel* w = whole.find(c.name);
    if (!w)
      return QStringLiteral("channel %1 is not in the whole file").arg(c.name.c_str());
    if (c.sampleRateHz != w->sampleRateHz || c.unit != w->unit)
      return QStringLiteral("channel %1: rate or unit differs").arg(c.name.c_str());
    if (c.samples.size() > w->samples.size())
      return QStringLiteral("channel %1 has %2 samples, the whole file %3")
        .arg(c.name.c_str())
        .arg(c.samples.size())
        .arg(w->samples.size());
    if (length && *length != c.samples.size())
      return QStringLiteral("channels of unequal length (%1 and %2)")
        .arg(*length)
        .arg(c.samples.size());
    length = c.samples.size();
    for (std::size_t i = 0; i < c.samples.size(); ++i)
      if (c.samples[i] != w->samples[i] && !(lastLineWarned && i + 1 == c.samples.size()))
        return QStringLiteral("channel %1 sample %2 is %3, the whole file has %4")
          .arg(c.name.c_str())
          .arg(i)
          .arg(c.samples[i])
          .arg(w->samples[i]);
  }
  for (const auto& s : part.spectra)
  {
    const io::SpectrumChannel* w = whole.findSpectrum(s.name);
    if (!w)
      return QStringLiteral("spectrum %1 is not in the whole file").arg(s.name.c_str());
    if (s.values.size() > w->values.size() || s.frequencyHz.size() != s.values.size())
      return QStringLiteral("spectrum %1 has more lines than the whole file").arg(s.name.c_str());
    for (std::size_t i = 0; i < s.values.size(); ++i)
      if ((s.values[i] != w->values[i] || s.frequencyHz[i] != w->frequencyHz[i]) &&
          !(lastLineWarned && i + 1 == s.values.size()))
        return QStringLiteral("spectrum %1 line %2 differs from the whole file")
          .arg(s.name.c_str())
          .arg(i);
  }
  return {};
}

/// Cuts a copy of `source` at every offset of cutOffsets and checks each read.
/// `mustRead`: the whole file must read (else a file no reader takes is skipped, with a note).
void cutAndCheck(const std::string& source,
                 const std::string& reader,
                 const io::ReadOptions& options = {},
                 bool mustRead = true)
{
  io::RigLog whole;
  try
  {
    whole = io::readRigLog(source, options);
  }
  catch (const io::RigLogError& e)
  {
    if (mustRead)
      throw;
    qInfo("not a log the readers take, not cut: %s", e.what());
    return;
  }
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  // Same file name: the CWRU known-dataset rate rule goes by the name.
  const std::string cut =
    dir.filePath(QString::fromStdString(fs::path(source).filename())).toStdString();
  fs::copy_file(source, cut);
  const auto size = fs::file_size(source);
  Tally& tally = tallies()[reader];
  for (const std::uint64_t offset : cutOffsets(size))
  {
    fs::resize_file(cut, offset);
    ++tally.offsets;
    try
    {
      const io::RigLog part = io::readRigLog(cut, options);
      const QString problem = prefixProblem(part, whole);
      QVERIFY2(problem.isEmpty(),
               qPrintable(QStringLiteral("%1 cut at byte %2 of %3: %4")
                            .arg(source.c_str())
                            .arg(offset)
                            .arg(size)
                            .arg(problem)));
      std::size_t n = 0, nWhole = 0;
      for (const auto& c : part.channels)
        n += c.samples.size();
      for (const auto& c : whole.channels)
        nWhole += c.samples.size();
      for (const auto& s : part.spectra)
        n += s.values.size();
      for (const auto& s : whole.spectra)
        nWhole += s.values.size();
      (n == nWhole ? tally.wholeReads : tally.partialReads)++;
    }
    catch (const io::RigLogError& e)
    {
      QVERIFY2(e.file() == cut, e.what());
      QVERIFY2(!e.reason().empty(), e.what());
      ++tally.errors;
      if (e.line() > 0 || e.byteOffset() >= 0)
        ++tally.errorsWithPlace;
    }
    catch (const std::exception& e)
    {
      QFAIL(qPrintable(QStringLiteral("%1 cut at byte %2: not a RigLogError: %3")
                         .arg(source.c_str())
                         .arg(offset)
                         .arg(e.what())));
    }
  }
}

/// Cuts a copy of a side file (vector table, channel map, vectors file, model) at every offset
/// of cutOffsets. `read` returns a comparable text of what was read, or throws; `errorFile`
/// gives the file an error names. A cut file must be refused naming the cut file, or read to
/// what the whole file reads to, or (`prefixOk`) to a prefix of it where `prefixOk` says so.
template<typename Read, typename ErrorFile, typename PrefixOk>
void cutSideFile(const std::string& source,
                 const std::string& reader,
                 Read read,
                 ErrorFile errorFile,
                 PrefixOk prefixOk)
{
  const std::string whole = read(source);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const std::string cut =
    dir.filePath(QString::fromStdString(fs::path(source).filename())).toStdString();
  fs::copy_file(source, cut);
  const auto size = fs::file_size(source);
  Tally& tally = tallies()[reader];
  for (const std::uint64_t offset : cutOffsets(size))
  {
    fs::resize_file(cut, offset);
    ++tally.offsets;
    std::string part;
    bool threw = false;
    try
    {
      part = read(cut);
    }
    catch (const std::exception& e)
    {
      threw = true;
      const std::string named = errorFile(e);
      QVERIFY2(
        named == cut,
        qPrintable(QStringLiteral("%1 cut at byte %2: the error names '%3', not the file: %4")
                     .arg(source.c_str())
                     .arg(offset)
                     .arg(named.c_str())
                     .arg(e.what())));
      ++tally.errors;
    }
    if (threw)
      continue;
    if (part == whole)
      ++tally.wholeReads;
    else
    {
      QVERIFY2(prefixOk(part, whole),
               qPrintable(QStringLiteral("%1 cut at byte %2 of %3 read to something the whole "
                                         "file does not say:\n%4")
                            .arg(source.c_str())
                            .arg(offset)
                            .arg(size)
                            .arg(QString::fromStdString(part).left(600))));
      ++tally.partialReads;
    }
  }
}

/// The vectors of a table as text, one per line (speed, probe, order, phasor to 17 digits),
/// then "NOTE" when the reader said the last line had no line break.
std::string vectorTableText(const std::string& path)
{
  const io::VectorTable t = io::readVectorTable(path);
  std::string out;
  char buf[160];
  for (const auto& v : t.vectors)
  {
    std::snprintf(buf,
                  sizeof buf,
                  "%zu %.17g %s %d %.17g %.17g\n",
                  v.row,
                  v.speedRpm,
                  v.probe.c_str(),
                  v.order,
                  v.phasorM.real(),
                  v.phasorM.imag());
    out += buf;
  }
  for (const auto& n : t.notes)
    if (n.find("no line break") != std::string::npos)
      out += "NOTE\n";
  return out;
}

/// A cut table's vectors: every line a line of the whole table's, in order, except that the
/// vectors of the last row may differ when the reader noted the missing line break.
bool vectorTablePrefix(const std::string& part, const std::string& whole)
{
  std::vector<std::string> p, w;
  for (auto [text, lines] : { std::pair{ &part, &p }, std::pair{ &whole, &w } })
  {
    std::size_t a = 0;
    while (a < text->size())
    {
      const std::size_t b = text->find('\n', a);
      lines->push_back(text->substr(a, b - a));
      a = b + 1;
    }
  }
  const bool noted = !p.empty() && p.back() == "NOTE";
  if (noted)
    p.pop_back();
  if (!w.empty() && w.back() == "NOTE")
    w.pop_back();
  if (p.size() > w.size())
    return false;
  const std::string lastRow = p.empty() ? "" : p.back().substr(0, p.back().find(' '));
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] != w[i] && !(noted && p[i].substr(0, p[i].find(' ')) == lastRow))
      return false;
  return true;
}

void writeMatVector(const std::string& path,
                    int version,
                    matio_compression compression,
                    const std::vector<std::vector<double>>& channels,
                    double rateHz)
{
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, static_cast<mat_ft>(version));
  QVERIFY(mat);
  for (std::size_t k = 0; k < channels.size(); ++k)
  {
    std::vector<double> v = channels[k];
    size_t dims[2] = { v.size(), 1 };
    const std::string name = "acc" + std::to_string(k + 1);
    matvar_t* var = Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, v.data(), 0);
    QVERIFY(var);
    QCOMPARE(Mat_VarWrite(mat, var, compression), 0);
    Mat_VarFree(var);
  }
  double fs = rateHz;
  size_t one[2] = { 1, 1 };
  matvar_t* var = Mat_VarCreate("fs", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &fs, 0);
  QCOMPARE(Mat_VarWrite(mat, var, compression), 0);
  Mat_VarFree(var);
  Mat_Close(mat);
}

/// Two channels of a decaying 37 Hz sine (no sample repeats, so a filled-in tail shows).
std::vector<std::vector<double>> testChannels(std::size_t n)
{
  std::vector<std::vector<double>> c(2, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
  {
    const double t = static_cast<double>(i) / 1000.0;
    c[0][i] = std::exp(-t) * std::sin(2.0 * M_PI * 37.0 * t) + 1e-3 * static_cast<double>(i);
    c[1][i] = std::cos(2.0 * M_PI * 11.0 * t) - 2e-3 * static_cast<double>(i);
  }
  return c;
}

} // namespace

class TruncationTest : public QObject
{
  Q_OBJECT

private slots:
  void cwruMat()
  {
    cutAndCheck(test::dataPath("real/cwru-bearing/12k_Drive_End_IR007_0_105.mat"), "MAT v5");
    cutAndCheck(test::dataPath("real/cwru-bearing/normal_0_97.mat"), "MAT v5");
  }

  void plexiMatCompressed()
  {
    cutAndCheck(test::dataPath("real/abravibe-plexi-frf/PlexiFRF.mat"), "MAT v5 compressed");
  }

  void cantileverLvm()
  {
    cutAndCheck(test::dataPath("real/cantilever-impulse-fft/FFT_data.lvm"), "LVM");
  }

  // The run-up CSV has one row per revolution and no time column: read at a nominal 1 Hz.
  void rk4Csv()
  {
    io::ReadOptions o;
    o.sampleRateHz = 1.0;
    cutAndCheck(test::dataPath("real/rk4-unbalance-campaign/runup_bode_excerpt.csv"), "CSV", o);
  }

  // Every file of the shared data folder (outside the repository; given by
  // ROTORTWIN_SHARED_DATA, e.g. /work/shared/data) that a reader takes.
  void sharedDataFolder()
  {
    const char* root = std::getenv("ROTORTWIN_SHARED_DATA");
    if (!root || !fs::is_directory(root))
      QSKIP("ROTORTWIN_SHARED_DATA does not name the shared data folder");
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root))
    {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".mat" && ext != ".lvm" && ext != ".csv"))
        continue;
      io::ReadOptions o;
      if (ext == ".csv")
        o.sampleRateHz = 1.0;
      cutAndCheck(entry.path().string(), "shared " + ext.substr(1), o, false);
      ++files;
    }
    QVERIFY(files > 0);
  }

  void wavPcmAndFloat()
  {
    QTemporaryDir dir;
    const auto ch = testChannels(3000);
    // 16-bit PCM, 2 channels, through libsndfile.
    const std::string pcm = dir.filePath("pcm16.wav").toStdString();
    SF_INFO info{};
    info.channels = 2;
    info.samplerate = 8000;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open(pcm.c_str(), SFM_WRITE, &info);
    QVERIFY(f);
    std::vector<double> frames;
    for (std::size_t i = 0; i < ch[0].size(); ++i)
    {
      frames.push_back(0.25 * ch[0][i]);
      frames.push_back(0.1 * ch[1][i]);
    }
    sf_writef_double(f, frames.data(), static_cast<sf_count_t>(ch[0].size()));
    sf_close(f);
    cutAndCheck(pcm, "WAV");
    // 32-bit float through our writer.
    const std::string flt = dir.filePath("float.wav").toStdString();
    io::RigLog log;
    log.channels.push_back({ "a", "V", 4096.0, 0.0, ch[0], std::nullopt });
    log.channels.push_back({ "b", "V", 4096.0, 0.0, ch[1], std::nullopt });
    io::writeWav(flt, log);
    cutAndCheck(flt, "WAV");
  }

  void uffAsciiAndBinary()
  {
    QTemporaryDir dir;
    const auto ch = testChannels(1500);
    io::RigLog log;
    log.channels.push_back({ "a", "m", 1000.0, 0.0, ch[0], std::nullopt });
    log.channels.push_back({ "b", "m", 1000.0, 0.0, ch[1], std::nullopt });
    io::SpectrumChannel frf;
    frf.name = "H";
    frf.unit = "m/N";
    for (int i = 0; i < 200; ++i)
    {
      frf.frequencyHz.push_back(0.5 * i);
      frf.values.emplace_back(1.0 / (1.0 + i), -0.01 * i);
    }
    log.spectra.push_back(frf);
    for (bool binary : { false, true })
    {
      const std::string path = dir.filePath(binary ? "b.uff" : "a.uff").toStdString();
      io::writeUff(path, log, binary);
      cutAndCheck(path, binary ? "UFF 58b" : "UFF 58");
    }
  }

  void matV5SmallAndV73()
  {
    QTemporaryDir dir;
    const auto ch = testChannels(700);
    const std::string v5 = dir.filePath("v5.mat").toStdString();
    writeMatVector(v5, MAT_FT_MAT5, MAT_COMPRESSION_NONE, ch, 1000.0);
    cutAndCheck(v5, "MAT v5");
    const std::string z = dir.filePath("v5z.mat").toStdString();
    writeMatVector(z, MAT_FT_MAT5, MAT_COMPRESSION_ZLIB, ch, 1000.0);
    cutAndCheck(z, "MAT v5 compressed");
    const std::string v73 = dir.filePath("v73.mat").toStdString();
    writeMatVector(v73, MAT_FT_MAT73, MAT_COMPRESSION_NONE, ch, 1000.0);
    cutAndCheck(v73, "MAT v7.3");
  }

  // The RK 4 campaign's run-up excerpt as a vector table (its shipped mapping, by its header).
  void rk4VectorTable()
  {
    cutSideFile(
      test::dataPath("real/rk4-unbalance-campaign/runup_bode_excerpt.csv"),
      "vector table",
      vectorTableText,
      [](const std::exception& e)
      {
        const auto* r = dynamic_cast<const io::RigLogError*>(&e);
        return r ? r->file() : std::string("(not a RigLogError) ") + e.what();
      },
      vectorTablePrefix);
  }

  // The shipped models: a cut model is refused (JSON), naming the file.
  void shippedModels()
  {
    for (const char* name : { "rk4-thesis.rotor.json", "rk4-two-disk.rotor.json" })
      cutSideFile(
        std::string(ROTORTWIN_MODELS_DIR) + "/" + name,
        "model file",
        [](const std::string& path) { return model::writeModelJson(model::readModelFile(path)); },
        [](const std::exception& e)
        {
          const auto* m = dynamic_cast<const model::ModelError*>(&e);
          return m ? m->fileName() : std::string("(not a ModelError) ") + e.what();
        },
        [](const std::string&, const std::string&) { return false; });
  }

  // A channel map and a measured-vectors file written here (no real one is shared).
  void channelMapAndVectorsFile()
  {
    QTemporaryDir dir;
    const std::string map = dir.filePath("rig.channels.json").toStdString();
    std::ofstream(map) << R"({"rig": "RK 4", "channels": [
  {"channel": "ai0", "probe": "X1", "unit": "mm", "scale": 0.127},
  {"channel": "ai1", "probe": "Y1", "unit": "mm", "scale": 0.127},
  {"channel": "kp", "keyphasor": true}
]}
)";
    auto ruleFile = [](const std::exception& e)
    {
      const auto* r = dynamic_cast<const io::RigLogError*>(&e);
      return r ? r->file() : std::string("(not a RigLogError) ") + e.what();
    };
    cutSideFile(
      map,
      "channel map",
      [](const std::string& path) { return io::ChannelMap::load(path).toJson(); },
      ruleFile,
      [](const std::string&, const std::string&) { return false; });
    const std::string vectors = dir.filePath("measured.json").toStdString();
    std::ofstream(vectors) << R"({"vectors": [
  {"speed_rpm": 1200, "order": 1, "probe": "X1", "amplitude_m": 2.9e-5, "phase_deg": 40.25},
  {"speed_rpm": 1200, "order": 1, "probe": "Y1", "amplitude_m": 3.1e-5, "phase_deg": 130.5},
  {"speed_rpm": 1500, "order": 2, "probe": "X1", "amplitude_m": 4.0e-6, "phase_deg": 12}
]}
)";
    cutSideFile(
      vectors,
      "vectors file",
      [](const std::string& path)
      {
        std::string out;
        for (const auto& e : io::readMeasuredVectors(path))
          out += e.pointer + " " + std::to_string(e.speedRpm) + " " + e.probe + " " +
                 std::to_string(e.order) + " " + std::to_string(e.amplitudeM) + " " +
                 std::to_string(e.phaseLagDeg) + "\n";
        return out;
      },
      ruleFile,
      [](const std::string&, const std::string&) { return false; });
  }

  void cleanupTestCase()
  {
    for (const auto& [reader, t] : tallies())
      qInfo("%-18s %6zu offsets: %6zu errors (%zu with line or byte), %zu partial reads, "
            "%zu whole reads",
            reader.c_str(),
            t.offsets,
            t.errors,
            t.errorsWithPlace,
            t.partialReads,
            t.wholeReads);
  }
};

QTEST_GUILESS_MAIN(TruncationTest)
#include "TruncationTest.moc"
