/// io::writeFileAtomically (model/AtomicFile.h), the one writer every output goes through. Each
/// case is a way a write went wrong before (issue 13): a fixed temporary name followed through a
/// planted symlink (it overwrote an unrelated file), two runs to one --out failing spuriously
/// ("cannot replace the file: Success": errno was overwritten before it was printed), and temporary
/// files left behind after a failure.
#include "io/AtomicFile.h"
#include "io/RigLogError.h"
#include "io/VectorTable.h"
#include "model/ModelFile.h"
#include "model/Rotor.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace rotortwin;
namespace fs = std::filesystem;

namespace
{
std::string contentOf(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& p, const std::string& text)
{
  std::ofstream(p, std::ios::binary) << text;
}

/// Names in `dir` other than `keep`.
QStringList strays(const fs::path& dir, const std::vector<std::string>& keep)
{
  QStringList out;
  for (const auto& e : fs::directory_iterator(dir))
    if (std::find(keep.begin(), keep.end(), e.path().filename().string()) == keep.end())
      out << QString::fromStdString(e.path().filename().string());
  return out;
}

std::string errorOf(const std::string& path, const std::string& data)
{
  try
  {
    io::writeFileAtomically(path, data);
  }
  catch (const io::FileWriteError& e)
  {
    return e.what();
  }
  return {};
}
} // namespace

class AtomicFileTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void writesAndReplaces()
  {
    QTemporaryDir dir;
    const fs::path out = fs::path(dir.path().toStdString()) / "out.csv";
    io::writeFileAtomically(out.string(), "first\n");
    QCOMPARE(contentOf(out), std::string("first\n"));
    io::writeFileAtomically(out.string(), "second\n");
    QCOMPARE(contentOf(out), std::string("second\n"));
    // Mode 0666 less the umask (022 here unless the runner sets another).
    const mode_t mask = ::umask(022);
    ::umask(mask);
    QCOMPARE(static_cast<int>(fs::status(out).permissions()) & 0777,
             0666 & ~static_cast<int>(mask));
    QVERIFY2(strays(out.parent_path(), { "out.csv" }).isEmpty(),
             qPrintable(strays(out.parent_path(), { "out.csv" }).join(", ")));
  }

  /// Symlinks planted at the temporary names the old writers used, and a symlink as the target
  /// itself: none is followed, the file they point to keeps its content.
  void neverFollowsASymlink()
  {
    QTemporaryDir dir;
    const fs::path root(dir.path().toStdString());
    const fs::path victim = root / "victim.txt";
    put(victim, "precious\n");
    const fs::path out = root / "out.csv";
    for (const char* suffix : { ".tmp-rotortwin", ".tmp", ".tmp-XXXXXX" })
      fs::create_symlink(victim, fs::path(out.string() + suffix));
    io::writeFileAtomically(out.string(), "result\n");
    QCOMPARE(contentOf(victim), std::string("precious\n"));
    QCOMPARE(contentOf(out), std::string("result\n"));
    QVERIFY(!fs::is_symlink(out));

    const fs::path link = root / "link.csv";
    fs::create_symlink(victim, link);
    io::writeFileAtomically(link.string(), "replaced the link\n");
    QCOMPARE(contentOf(victim), std::string("precious\n"));
    QVERIFY(!fs::is_symlink(link));
    QCOMPARE(contentOf(link), std::string("replaced the link\n"));
  }

  /// Two writers to one file at once: every write succeeds and the file is always one whole
  /// version, never a mixture (before, one of two runs failed with "...: Success").
  void concurrentWritersToOneFile()
  {
    QTemporaryDir dir;
    const fs::path out = fs::path(dir.path().toStdString()) / "shared.json";
    const std::string a(100000, 'a'), b(100000, 'b');
    std::atomic<int> failures{ 0 };
    std::string firstError;
    std::mutex errorMutex;
    auto writer = [&](const std::string& text)
    {
      for (int i = 0; i < 40; ++i)
        try
        {
          io::writeFileAtomically(out.string(), text);
        }
        catch (const std::exception& e)
        {
          ++failures;
          std::lock_guard<std::mutex> lock(errorMutex);
          firstError = e.what();
        }
    };
    std::thread ta(writer, a), tb(writer, b);
    ta.join();
    tb.join();
    QVERIFY2(failures == 0, firstError.c_str());
    const std::string final = contentOf(out);
    QVERIFY(final == a || final == b);
    QVERIFY2(strays(out.parent_path(), { "shared.json" }).isEmpty(),
             qPrintable(strays(out.parent_path(), { "shared.json" }).join(", ")));
  }

  /// Failures name the file and the system's reason, and leave nothing behind.
  /// Issue 13: a write killed before its rename left "<file>.tmp-XXXXXX" behind for good. The
  /// next write of the same file removes such a leftover: here a child process makes its
  /// temporary as the writer does (mkstemp, flock) and is killed with SIGKILL, and the file is
  /// dated two minutes back. Left alone: a temporary whose writer is alive (this process holds
  /// its lock, dated back too), one younger than kStaleTemporaryAgeS (its writer may be between
  /// mkstemp and flock), and a file of another name pattern.
  void killedWritersTemporaryIsRemovedByTheNextWrite()
  {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const fs::path target = fs::path(dir.path().toStdString()) / "model.rotor.json";
    put(target, "old");
    const auto makeTemporary = [&]
    {
      std::string name = io::temporaryPatternFor(target.string());
      const int fd = ::mkstemp(name.data());
      return std::make_pair(fd, fs::path(name));
    };
    const auto ageBy = [](const fs::path& p, int seconds)
    { fs::last_write_time(p, fs::last_write_time(p) - std::chrono::seconds(seconds)); };

    int pipeFds[2];
    QCOMPARE(::pipe(pipeFds), 0);
    const pid_t child = ::fork();
    QVERIFY(child >= 0);
    if (child == 0)
    {
      auto [fd, name] = makeTemporary();
      ::flock(fd, LOCK_EX);
      if (::write(fd, "half", 4) != 4)
        ::_exit(2);
      const std::string text = name.string();
      if (::write(pipeFds[1], text.data(), text.size()) != static_cast<ssize_t>(text.size()))
        ::_exit(2);
      ::close(pipeFds[1]);
      ::pause(); // killed here, holding the lock
      ::_exit(0);
    }
    ::close(pipeFds[1]);
    char buffer[4096];
    const ssize_t n = ::read(pipeFds[0], buffer, sizeof buffer);
    ::close(pipeFds[0]);
    QVERIFY(n > 0);
    const fs::path killed(std::string(buffer, static_cast<std::size_t>(n)));
    QCOMPARE(::kill(child, SIGKILL), 0);
    int status = 0;
    QCOMPARE(::waitpid(child, &status, 0), child);
    QVERIFY(WIFSIGNALED(status));
    QVERIFY(fs::exists(killed));
    ageBy(killed, 2 * model::kStaleTemporaryAgeS);

    auto [liveFd, live] = makeTemporary();
    QCOMPARE(::flock(liveFd, LOCK_EX | LOCK_NB), 0);
    ageBy(live, 2 * model::kStaleTemporaryAgeS);
    auto [youngFd, young] = makeTemporary();
    ::close(youngFd);
    const fs::path other = target.string() + ".tmp-old-notes.txt";
    put(other, "mine");
    ageBy(other, 2 * model::kStaleTemporaryAgeS);

    io::writeFileAtomically(target.string(), "new");
    QCOMPARE(contentOf(target), std::string("new"));
    QVERIFY2(!fs::exists(killed), killed.c_str());
    QVERIFY2(fs::exists(live), live.c_str());
    QVERIFY2(fs::exists(young), young.c_str());
    QCOMPARE(contentOf(other), std::string("mine"));
    ::close(liveFd);
    // Its writer gone (the lock released with the descriptor), the next write removes it too.
    io::writeFileAtomically(target.string(), "newer");
    QVERIFY2(!fs::exists(live), live.c_str());
    QVERIFY(fs::exists(young));
  }

  void failuresGiveTheReasonAndCleanUp()
  {
    QTemporaryDir dir;
    const fs::path root(dir.path().toStdString());
    // The folder does not exist: ENOENT.
    const std::string missing = (root / "no" / "out.csv").string();
    std::string message = errorOf(missing, "x");
    QVERIFY2(message.find(missing) != std::string::npos, message.c_str());
    QVERIFY2(message.find("No such file or directory") != std::string::npos, message.c_str());

    // The target is a non-empty folder: the rename fails (EISDIR or ENOTEMPTY); the old folder
    // and its file stay, the temporary goes.
    const fs::path folder = root / "folder.csv";
    fs::create_directory(folder);
    put(folder / "inside.txt", "keep\n");
    message = errorOf(folder.string(), "x");
    QVERIFY2(message.find("cannot replace the file: ") != std::string::npos, message.c_str());
    QVERIFY2(message.find("Success") == std::string::npos, message.c_str());
    QVERIFY2(message.find("Is a directory") != std::string::npos ||
               message.find("Directory not empty") != std::string::npos,
             message.c_str());
    QCOMPARE(contentOf(folder / "inside.txt"), std::string("keep\n"));

    // A write that fails half-way (file size limit: EFBIG): the old file is intact.
    const fs::path out = root / "old.csv";
    put(out, "old content\n");
    struct rlimit saved;
    QVERIFY(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = 4096;
    QVERIFY(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    message = errorOf(out.string(), std::string(100000, 'z'));
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, oldHandler);
    QVERIFY2(message.find("cannot write: File too large") != std::string::npos, message.c_str());
    QCOMPARE(contentOf(out), std::string("old content\n"));

    const QStringList left = strays(root, { "folder.csv", "old.csv" });
    QVERIFY2(left.isEmpty(), qPrintable(left.join(", ")));
  }

  /// The older writers (the model file, the vector table) are the same atomic writer now: a
  /// symlink planted at the fixed temporary name the vector table used (".tmp-rotortwin") is not
  /// followed, and a failure names the file and the system's reason (the vector table said only
  /// "cannot write the file" before), with nothing left behind.
  void modelAndVectorTableWritersAreTheAtomicOne()
  {
    QTemporaryDir dir;
    const fs::path root(dir.path().toStdString());
    const fs::path victim = root / "victim.txt";
    put(victim, "precious\n");

    const fs::path table = root / "vectors.csv";
    fs::create_symlink(victim, fs::path(table.string() + ".tmp-rotortwin"));
    io::VectorTable t;
    io::writeVectorTable(t, table.string());
    QCOMPARE(contentOf(victim), std::string("precious\n"));
    QCOMPARE(contentOf(table), io::formatVectorTable(t));
    fs::remove(fs::path(table.string() + ".tmp-rotortwin"));

    const fs::path model = root / "m.rotor.json";
    fs::create_symlink(victim, model);
    model::Rotor rotor;
    rotor.name = "atomic";
    model::writeModelFile(rotor, model.string());
    QCOMPARE(contentOf(victim), std::string("precious\n"));
    QVERIFY(!fs::is_symlink(model));
    QCOMPARE(contentOf(model), model::writeModelJson(rotor));
    const mode_t mask = ::umask(022);
    ::umask(mask);
    QCOMPARE(static_cast<int>(fs::status(model).permissions()) & 0777,
             0666 & ~static_cast<int>(mask));

    const std::string missingTable = (root / "no" / "vectors.csv").string();
    try
    {
      io::writeVectorTable(t, missingTable);
      QFAIL("expected an error for a missing folder");
    }
    catch (const io::RigLogError& e)
    {
      const std::string message = e.what();
      QVERIFY2(message.find(missingTable) != std::string::npos, message.c_str());
      QVERIFY2(message.find("No such file or directory") != std::string::npos, message.c_str());
    }
    const std::string missingModel = (root / "no" / "m.rotor.json").string();
    try
    {
      model::writeModelFile(rotor, missingModel);
      QFAIL("expected an error for a missing folder");
    }
    catch (const io::FileWriteError& e)
    {
      const std::string message = e.what();
      QVERIFY2(message.find(missingModel) != std::string::npos, message.c_str());
      QVERIFY2(message.find("No such file or directory") != std::string::npos, message.c_str());
    }
    const QStringList left = strays(root, { "victim.txt", "vectors.csv", "m.rotor.json" });
    QVERIFY2(left.isEmpty(), qPrintable(left.join(", ")));
  }
};

QTEST_APPLESS_MAIN(AtomicFileTest)
#include "AtomicFileTest.moc"
