// MATLAB reader (libmatio) on the real CWRU and Plexiglas files and on small v5 / v7.3 files
// written here with matio itself.

#include "io/MatReader.h"
#include "TestSupport.h"
#include "io/RigLogReader.h"

#include <hdf5.h>
#include <matio.h>

#include <QTemporaryDir>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace rotortwin;

namespace
{

/// Writes a real double vector or scalar.
void writeReal(mat_t* mat, const char* name, std::vector<double> values, bool column = true)
{
  size_t dims[2] = { column ? values.size() : 1, column ? 1 : values.size() };
  matvar_t* v = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, values.data(), 0);
  QVERIFY(v);
  QCOMPARE(Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(v);
}

void writeComplex(mat_t* mat, const char* name, std::vector<double> re, std::vector<double> im)
{
  size_t dims[2] = { re.size(), 1 };
  mat_complex_split_t z{ re.data(), im.data() };
  matvar_t* v = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &z, MAT_F_COMPLEX);
  QVERIFY(v);
  QCOMPARE(Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(v);
}

void writeChar(mat_t* mat, const char* name, const char* text)
{
  size_t dims[2] = { 1, std::strlen(text) };
  matvar_t* v = Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(text), 0);
  QVERIFY(v);
  QCOMPARE(Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(v);
}

} // namespace

class MatReaderTest : public QObject
{
  Q_OBJECT

private slots:
  // CWRU 12 kHz drive-end inner-race file. Expected: the three accelerometer channels named in
  // tests/data/real/README.md and the RPM scalar ("about 1797 rpm", within 1 %); 12 kHz by the
  // known-dataset rule. The sample count is checked against the file size: the README says
  // the file holds uncompressed doubles, so 8 bytes per sample plus less than 4 KiB of
  // headers.
  void cwruInnerRace()
  {
    const auto path = test::dataPath("real/cwru-bearing/12k_Drive_End_IR007_0_105.mat");
    const io::RigLog log = io::readRigLog(path);
    QVERIFY(log.find("X105_DE_time"));
    QVERIFY(log.find("X105_FE_time"));
    QVERIFY(log.find("X105_BA_time"));
    QCOMPARE(log.channels.size(), std::size_t(3));
    std::size_t total = 0;
    const std::size_t n = log.channels.front().samples.size();
    for (const auto& c : log.channels)
    {
      QCOMPARE(c.sampleRateHz, 12000.0);
      QCOMPARE(c.unit, std::string("g"));
      QCOMPARE(c.samples.size(), n);
      total += c.samples.size();
    }
    const auto bytes = std::filesystem::file_size(path);
    QVERIFY2(total * 8 <= bytes && bytes - total * 8 < 4096,
             qPrintable(QString("%1 samples in %2 bytes").arg(total).arg(bytes)));
    // About ten seconds of data at 12 kHz (the data centre's files are 10 s records).
    QVERIFY(log.channels.front().durationS() > 9.5 && log.channels.front().durationS() < 10.5);
    QVERIFY(log.scalars.count("X105RPM"));
    RT_COMPARE_REL(log.scalars.at("X105RPM"), 1797.0, 0.01);
  }

  // CWRU healthy baseline: 48 kHz by the README's rule, two channels (no base accelerometer),
  // sample count checked against the file size as above; RPM within 1 % of 1797.
  void cwruNormal()
  {
    const auto path = test::dataPath("real/cwru-bearing/normal_0_97.mat");
    const io::RigLog log = io::readRigLog(path);
    QVERIFY(log.find("X097_DE_time"));
    QVERIFY(log.find("X097_FE_time"));
    std::size_t total = 0;
    for (const auto& c : log.channels)
    {
      QCOMPARE(c.sampleRateHz, 48000.0);
      total += c.samples.size();
    }
    const auto bytes = std::filesystem::file_size(path);
    QVERIFY2(total * 8 <= bytes && bytes - total * 8 < 4096,
             qPrintable(QString("%1 samples in %2 bytes").arg(total).arg(bytes)));
    QVERIFY(log.scalars.count("X097RPM"));
    RT_COMPARE_REL(log.scalars.at("X097RPM"), 1797.0, 0.01);
    // An explicit rate wins over the rule.
    io::ReadOptions o;
    o.sampleRateHz = 12000.0;
    QCOMPARE(io::readRigLog(path, o).channels.front().sampleRateHz, 12000.0);
  }

  // Plexiglas FRF (README: H complex 2049 x 1, f in Hz, 0.6244 Hz lines, 0-1279 Hz): one
  // spectrum; line spacing within 0.1 % of 0.6244 Hz, last line within 0.1 % of 1279 Hz.
  void plexiFrf()
  {
    const io::RigLog log = io::readRigLog(test::dataPath("real/abravibe-plexi-frf/PlexiFRF.mat"));
    QVERIFY(log.channels.empty());
    const io::SpectrumChannel* h = log.findSpectrum("H");
    QVERIFY(h);
    QCOMPARE(h->values.size(), std::size_t(2049));
    QCOMPARE(h->frequencyHz.size(), std::size_t(2049));
    QVERIFY(!h->magnitudeOnly);
    QCOMPARE(h->frequencyHz.front(), 0.0);
    RT_COMPARE_REL(h->frequencyHz[1] - h->frequencyHz[0], 0.6244, 1e-3);
    RT_COMPARE_REL(h->frequencyHz.back(), 1279.0, 1e-3);
    double imagNorm = 0.0;
    for (const auto& z : h->values)
      imagNorm += std::abs(z.imag());
    QVERIFY(imagNorm > 0.0); // really complex
  }

  // A v7.3 (HDF5) file written with matio: a 2 kHz sine channel with its rate in `fs`, and a
  // complex FRF with its frequency vector. Values must come back exactly (doubles).
  void v73RoundTrip()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("v73.mat").toStdString();
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT73);
    QVERIFY2(mat, "matio built without HDF5: cannot write v7.3");
    std::vector<double> x(1000), re(5), im(5), f(5);
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = std::sin(2.0 * M_PI * 50.0 * static_cast<double>(i) / 2000.0);
    for (std::size_t i = 0; i < 5; ++i)
    {
      f[i] = 10.0 * static_cast<double>(i);
      re[i] = 1.0 + static_cast<double>(i);
      im[i] = -0.5 * static_cast<double>(i);
    }
    writeReal(mat, "x", x, false);
    writeReal(mat, "fs", { 2000.0 });
    writeComplex(mat, "H", re, im);
    writeReal(mat, "f", f);
    QCOMPARE(Mat_GetVersion(mat), MAT_FT_MAT73);
    Mat_Close(mat);

    const io::RigLog log = io::readRigLog(path);
    const io::Channel* c = log.find("x");
    QVERIFY(c);
    QCOMPARE(c->sampleRateHz, 2000.0);
    QCOMPARE(c->samples, x);
    const io::SpectrumChannel* h = log.findSpectrum("H");
    QVERIFY(h);
    QCOMPARE(h->frequencyHz, f);
    QCOMPARE(h->values[3], std::complex<double>(4.0, -1.5));
  }

  // Issue 13: a MAT v7.3 variable stored in HDF5 chunks of which only some were ever written
  // (a recorder stopped mid-file) read as a signal that drops to zero: HDF5 returns the fill
  // value for the missing chunks and matio cannot tell. Made here as such a file is: matio
  // writes a valid v7.3 file (x, fs), then libhdf5 adds "y", 1000 x 1 doubles in chunks of 100,
  // of which only the first three chunks are written. Expected: refused, naming the file and
  // "y", as cut short (RigLogProblem::Truncated). The same variable with all ten chunks written
  // reads back exactly (so chunking itself is not what is refused).
  void v73UnwrittenChunksAreRefused()
  {
    for (const bool whole : { false, true })
    {
      QTemporaryDir dir;
      const std::string path = dir.filePath("chunks.mat").toStdString();
      {
        mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT73);
        QVERIFY(mat);
        writeReal(mat, "x", { 1.0, 2.0, 3.0 });
        writeReal(mat, "fs", { 1000.0 });
        Mat_Close(mat);
      }
      std::vector<double> y(1000);
      for (std::size_t i = 0; i < y.size(); ++i)
        y[i] = 1.0 + static_cast<double>(i);
      {
        const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        QVERIFY(file >= 0);
        const hsize_t dims[2] = { 1, 1000 }; // MATLAB's 1000 x 1, stored transposed
        const hsize_t chunk[2] = { 1, 100 };
        const hid_t space = H5Screate_simple(2, dims, nullptr);
        const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
        QVERIFY(H5Pset_chunk(plist, 2, chunk) >= 0);
        const hid_t set =
          H5Dcreate2(file, "/y", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
        QVERIFY(set >= 0);
        const hsize_t start[2] = { 0, 0 };
        const hsize_t count[2] = { 1, whole ? 1000u : 300u };
        const hid_t fileSpace = H5Dget_space(set);
        QVERIFY(H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start, nullptr, count, nullptr) >=
                0);
        const hid_t memSpace = H5Screate_simple(2, count, nullptr);
        QVERIFY(H5Dwrite(set, H5T_NATIVE_DOUBLE, memSpace, fileSpace, H5P_DEFAULT, y.data()) >= 0);
        const hid_t text = H5Tcopy(H5T_C_S1);
        H5Tset_size(text, 6);
        const hid_t scalar = H5Screate(H5S_SCALAR);
        const hid_t attr = H5Acreate2(set, "MATLAB_class", text, scalar, H5P_DEFAULT, H5P_DEFAULT);
        QVERIFY(H5Awrite(attr, text, "double") >= 0);
        for (hid_t a : { attr })
          H5Aclose(a);
        for (hid_t sp : { scalar, memSpace, fileSpace, space })
          H5Sclose(sp);
        H5Tclose(text);
        H5Pclose(plist);
        H5Dclose(set);
        H5Fclose(file);
      }
      if (whole)
      {
        const io::RigLog log = io::readRigLog(path);
        const io::Channel* c = log.find("y");
        QVERIFY(c);
        QCOMPARE(c->samples, y);
        continue;
      }
      try
      {
        io::readRigLog(path);
        QFAIL("a v7.3 variable with unwritten chunks was read");
      }
      catch (const io::RigLogError& e)
      {
        const std::string what = e.what();
        QVERIFY2(what.find(path) != std::string::npos, e.what());
        QVERIFY2(what.find("variable \"y\" is cut short: only part of its data") !=
                   std::string::npos,
                 e.what());
        QCOMPARE(int(e.problem()), int(io::RigLogProblem::Truncated));
      }
    }
  }

  // MAT v7.3 files are read by a child process (MatIsolatedReader.h), so that libhdf5 failing
  // on a damaged file (fuzz_mat: a use-after-free inside HDF5 1.10.8) cannot take the program
  // with it. Shown with stand-in reader programs named by ROTORTWIN_MAT73_READER: one that dies
  // of SIGSEGV, one that stops after half an answer, one that never answers (cancelled), and a
  // missing one; each must be an error naming the file, never a crash or a partial log. The
  // file itself is valid, so the in-process path would have read it: the errors prove that the
  // child is used. Then the real reader keeps the reader's own errors and warnings across the
  // pipe (a char variable: UnsupportedContent, or skipped with a warning).
  void v73IsReadInAChildProcess()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("v73-child.mat").toStdString();
    {
      mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT73);
      QVERIFY(mat);
      writeReal(mat, "x", { 1.0, 2.0, 3.0, 4.0 });
      writeReal(mat, "fs", { 100.0 });
      writeChar(mat, "operator_name", "puja");
      Mat_Close(mat);
    }
    auto script = [&](const char* name, const char* body)
    {
      const std::string file = dir.filePath(name).toStdString();
      std::ofstream(file) << "#!/bin/sh\n" << body << "\n";
      std::filesystem::permissions(file, std::filesystem::perms::owner_all);
      return file;
    };
    auto errorOf = [&](const io::ReadOptions& options) -> std::string
    {
      try
      {
        io::readRigLog(path, options);
      }
      catch (const io::RigLogError& e)
      {
        if (e.file() != path)
          return "wrong file in: " + std::string(e.what());
        return e.what();
      }
      return "read without error";
    };
    struct EnvGuard
    {
      ~EnvGuard() { ::unsetenv("ROTORTWIN_MAT73_READER"); }
    } guard;
    io::ReadOptions skip;
    skip.skipUnsupported = true;

    ::setenv("ROTORTWIN_MAT73_READER", script("segv.sh", "kill -SEGV $$").c_str(), 1);
    std::string what = errorOf(skip);
    QVERIFY2(what.find("MAT v7.3 (HDF5) file is damaged") != std::string::npos, what.c_str());
    QVERIFY2(what.find("Segmentation fault") != std::string::npos, what.c_str());

    ::setenv("ROTORTWIN_MAT73_READER", script("half.sh", "printf 'RTMAT73\\n'").c_str(), 1);
    what = errorOf(skip);
    QVERIFY2(what.find("file is damaged") != std::string::npos, what.c_str());
    QVERIFY2(what.find("incomplete") != std::string::npos, what.c_str());

    ::setenv("ROTORTWIN_MAT73_READER", script("hang.sh", "exec sleep 600").c_str(), 1);
    std::atomic<bool> cancel{ false };
    io::ReadOptions cancelled = skip;
    cancelled.cancel = &cancel;
    std::thread canceller(
      [&]
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        cancel = true;
      });
    bool wasCancelled = false;
    try
    {
      io::readRigLog(path, cancelled);
    }
    catch (const io::ImportCancelled&)
    {
      wasCancelled = true;
    }
    canceller.join();
    QVERIFY(wasCancelled);

    ::setenv("ROTORTWIN_MAT73_READER", dir.filePath("no-such-program").toStdString().c_str(), 1);
    what = errorOf(skip);
    QVERIFY2(what.find("cannot start the program that reads MAT v7.3 files") != std::string::npos,
             what.c_str());

    ::unsetenv("ROTORTWIN_MAT73_READER");
    try
    {
      io::readRigLog(path);
      QFAIL("a char variable must be reported");
    }
    catch (const io::RigLogError& e)
    {
      QCOMPARE(e.problem(), io::RigLogProblem::UnsupportedContent);
      QVERIFY2(std::string(e.what()).find("operator_name") != std::string::npos, e.what());
      QCOMPARE(e.file(), path);
    }
    const io::RigLog log = io::readRigLog(path, skip);
    QCOMPARE(log.channels.size(), std::size_t(1));
    QCOMPARE(log.channels[0].samples, (std::vector<double>{ 1.0, 2.0, 3.0, 4.0 }));
    QCOMPARE(log.channels[0].sampleRateHz, 100.0);
    QCOMPARE(log.warnings.size(), std::size_t(1));
    QVERIFY2(log.warnings[0].find("operator_name") != std::string::npos, log.warnings[0].c_str());
  }

  // Unsupported variables are named in the error; with skipUnsupported they become warnings.
  void unsupportedVariable()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("char.mat").toStdString();
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
    QVERIFY(mat);
    writeReal(mat, "acc", { 1.0, 2.0, 3.0 });
    writeChar(mat, "operator_name", "puja");
    Mat_Close(mat);
    io::ReadOptions o;
    o.sampleRateHz = 100.0;
    try
    {
      io::readRigLog(path, o);
      QFAIL("a char variable must be reported");
    }
    catch (const io::RigLogError& e)
    {
      QVERIFY2(std::string(e.what()).find("operator_name") != std::string::npos, e.what());
      QVERIFY2(std::string(e.what()).find("char") != std::string::npos, e.what());
      QCOMPARE(e.file(), path);
    }
    o.skipUnsupported = true;
    const io::RigLog log = io::readRigLog(path, o);
    QCOMPARE(log.channels.size(), std::size_t(1));
    QCOMPARE(log.warnings.size(), std::size_t(1));
  }

  // A time vector without any rate: the error says the rate is missing and is marked as such,
  // so that each front end can say how to give it (the CLI --rate, the GUI its Import field;
  // the io message itself names no option of either).
  void missingSampleRate()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("norate.mat").toStdString();
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
    QVERIFY(mat);
    writeReal(mat, "acc", { 1.0, 2.0, 3.0 });
    Mat_Close(mat);
    try
    {
      io::readRigLog(path);
      QFAIL("missing rate must be an error");
    }
    catch (const io::RigLogError& e)
    {
      QVERIFY2(std::string(e.what()).find("sample rate") != std::string::npos, e.what());
      QVERIFY(e.problem() == io::RigLogProblem::SampleRateMissing);
      const std::string what = e.what();
      for (const char* codeName : { "--rate", "ReadOptions", "sampleRateHz", "CLI", "::" })
        QVERIFY2(what.find(codeName) == std::string::npos, e.what());
    }
  }

  // The case of issue 9: the CWRU 12 kHz file cut at 1 000 000 bytes. Its layout (read with
  // od from the file: variables at bytes 128, 970320, 1940512, 2910704, each 121265 doubles
  // behind a 64-byte head) leaves (1000000 - 970392) / 8 = 3701 values of X105_FE_time. matio
  // alone read 121265 per channel. Now: an error naming the variable, 3701 of 121265, the
  // byte offset of the variable, and nothing read. Same for CWRU 97 cut at 3864310 bytes
  // (issue 13): its fan-end variable is cut.
  void truncatedCwruIsRefused()
  {
    QTemporaryDir dir;
    struct Case
    {
      const char* file;
      std::uintmax_t keep;
      const char* variable;
      const char* counts;
      std::int64_t offset;
    };
    const Case cases[] = {
      { "12k_Drive_End_IR007_0_105.mat", 1000000, "X105_FE_time", "3701 of its 121265", 970320 },
      { "normal_0_97.mat", 3864310, "X097_FE_time", "239066 of its 243938", 1951704 },
    };
    for (const Case& c : cases)
    {
      const std::string src = test::dataPath(std::string("real/cwru-bearing/") + c.file);
      const std::string cut = dir.filePath(c.file).toStdString();
      std::filesystem::copy_file(src, cut);
      std::filesystem::resize_file(cut, c.keep);
      io::ReadOptions o;
      o.sampleRateHz = 12000.0;
      try
      {
        io::readRigLog(cut, o);
        QFAIL("a cut .mat file must be refused");
      }
      catch (const io::RigLogError& e)
      {
        QCOMPARE(e.file(), cut);
        QVERIFY(e.problem() == io::RigLogProblem::Truncated);
        QCOMPARE(e.byteOffset(), c.offset);
        QVERIFY2(e.reason().find(c.variable) != std::string::npos, e.what());
        QVERIFY2(e.reason().find(c.counts) != std::string::npos, e.what());
      }
    }
  }

  // A header that promises more than its variable holds: the real-part byte count of an
  // uncompressed variable patched from 8 x 3 to 8 x 2 bytes (dimensions still 3 x 1).
  void inconsistentHeaderIsRefused()
  {
    QTemporaryDir dir;
    const std::string path = dir.filePath("bad.mat").toStdString();
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
    QVERIFY(mat);
    writeReal(mat, "acc", { 1.0, 2.0, 3.0 });
    Mat_Close(mat);
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(f)), {});
    // Layout: 128 header, 8 matrix tag, 16 flags, 16 dims, 8 name (small element), then the
    // real part's tag (miDOUBLE = 9, 24 bytes).
    const std::size_t realTag = 128 + 8 + 16 + 16 + 8;
    QCOMPARE(static_cast<int>(bytes[realTag]), 9);
    QCOMPARE(static_cast<int>(bytes[realTag + 4]), 24);
    f.seekp(static_cast<std::streamoff>(realTag + 4));
    f.put(16);
    f.close();
    try
    {
      io::readRigLog(path, io::ReadOptions{ 100.0 });
      QFAIL("an inconsistent header must be refused");
    }
    catch (const io::RigLogError& e)
    {
      QVERIFY2(e.reason().find("acc") != std::string::npos, e.what());
      QVERIFY2(e.reason().find("3 values") != std::string::npos, e.what());
    }
  }

  // NaN samples, a truncated copy of a real file and an empty file: RigLogError, no crash.
  void badFiles()
  {
    QTemporaryDir dir;
    const std::string nanPath = dir.filePath("nan.mat").toStdString();
    mat_t* mat = Mat_CreateVer(nanPath.c_str(), nullptr, MAT_FT_MAT5);
    QVERIFY(mat);
    writeReal(mat, "acc", { 1.0, std::nan(""), 3.0 });
    Mat_Close(mat);
    io::ReadOptions o;
    o.sampleRateHz = 10.0;
    QVERIFY_THROWS_EXCEPTION(io::RigLogError, io::readRigLog(nanPath, o));

    const std::string src = test::dataPath("real/cwru-bearing/12k_Drive_End_IR007_0_105.mat");
    for (std::size_t keep : { 0, 100, 200, 1000, 500000 })
    {
      const std::string cut = dir.filePath(QString("cut%1.mat").arg(keep)).toStdString();
      {
        std::ifstream in(src, std::ios::binary);
        std::vector<char> buf(keep);
        in.read(buf.data(), static_cast<std::streamsize>(keep));
        std::ofstream out(cut, std::ios::binary);
        out.write(buf.data(), static_cast<std::streamsize>(keep));
      }
      QVERIFY_THROWS_EXCEPTION(io::RigLogError, io::readRigLog(cut));
    }
  }

  // The known-dataset rule itself (README of tests/data/real).
  void knownDatasetRule()
  {
    const std::vector<std::string> cwru{ "X105_DE_time", "X105RPM" };
    QCOMPARE(io::knownDatasetSampleRateHz("/x/12k_Drive_End_IR007_0_105.mat", cwru).value(),
             12000.0);
    QCOMPARE(io::knownDatasetSampleRateHz("/x/normal_0_97.mat", cwru).value(), 48000.0);
    QCOMPARE(io::knownDatasetSampleRateHz("/x/48k_Drive_End_B007_0_122.mat", cwru).value(),
             48000.0);
    QVERIFY(!io::knownDatasetSampleRateHz("/x/run.mat", cwru));
    QVERIFY(!io::knownDatasetSampleRateHz("/x/12k_other.mat", { "acc" }));
  }
};

QTEST_GUILESS_MAIN(MatReaderTest)
#include "MatReaderTest.moc"
