#pragma once
/// Runs a command-line program (rotortwin-cli) in a QProcess for the command-line tests of every
/// area, and keeps its exit code and output.

#include <QByteArray>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace rotortwin::test
{

struct CliRun
{
  /// The program's exit code; -2 when it crashed (a signal), -1 when it did not finish in time.
  int exitCode = -1;
  QByteArray out, err;
};

inline CliRun runCli(const QString& program, const QStringList& args, int timeoutMs = 300000)
{
  QProcess p;
  p.start(program, args);
  CliRun r;
  if (!p.waitForFinished(timeoutMs))
  {
    p.kill();
    p.waitForFinished();
    return r;
  }
  r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

} // namespace rotortwin::test
