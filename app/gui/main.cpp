// rotortwin: the desktop workbench. Usage: rotortwin [MODEL.rotor.json | PROJECT.rotortwin.json]
// [LOG ...]. With a model and no log, the model's simulated sample log is loaded beside it (when
// one ships next to the model) so model and measurement show side by side from the start.
// The file manager starts it with one file (rotortwin.desktop: Exec=rotortwin %f), a model or a
// project; file:// URLs are taken as well.
#include "TestControl.h"
#include "workbench/MainWindow.h"
#include "workbench/StartupTrace.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QUrl>

#include <memory>

namespace
{
/// A model or project opens in the window; everything else is imported as a rig log.
bool isModelOrProject(const QString& path)
{
  return path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) ||
         path.endsWith(QLatin1String(".rtproj"), Qt::CaseInsensitive);
}

QString localPath(const QString& arg)
{
  if (arg.startsWith(QLatin1String("file:")))
    return QUrl(arg).toLocalFile();
  return arg;
}
} // namespace

int main(int argc, char** argv)
{
  using rotortwin::workbench::traceStartup;
  traceStartup("main");
  rotortwin::workbench::prepareApplication();
  QApplication app(argc, argv);
  rotortwin::workbench::initialiseApplication(app);
  traceStartup("application");

  QCommandLineParser parser;
  parser.setApplicationDescription(
    QStringLiteral("RotorTwin, the digital-twin workbench for rotor test rigs."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
    QStringLiteral("files"),
    QStringLiteral("A rotor model (*.rotor.json) or a project (*.rotortwin.json) to open, and rig "
                   "logs (.csv .tsv .mat .lvm .uff .unv .wav) to import."),
    QStringLiteral("[MODEL|PROJECT] [LOG...]"));
  // For tests that start the real program and kill it (TestControl.h); not in --help.
  QCommandLineOption testControl(QStringLiteral("test-control"),
                                 QStringLiteral("Read test commands on standard input."));
  testControl.setFlags(QCommandLineOption::HiddenFromHelp);
  parser.addOption(testControl);
  parser.process(app);

  rotortwin::workbench::MainWindow window;
  traceStartup("window made");
  window.show();
  traceStartup("window shown");
  std::unique_ptr<TestControl> control;
  if (parser.isSet(testControl))
    control = std::make_unique<TestControl>(&window);
  // Recovery, the model and the logs open once the window has painted: the user sees a window
  // within a second, and the views fill in as the files are read.
  QStringList args;
  for (const QString& arg : parser.positionalArguments())
    args << localPath(arg);
  window.afterFirstPaint(
    [&window, &control, args]
    {
      traceStartup("first paint");
      // A crashed session's work comes first; when it is recovered, what the command line
      // names is not opened over it (the user opens it from the File menu when wanted).
      if (window.offerRecovery())
      {
        if (!args.isEmpty())
          window.noteNotOpenedOverRecovery(args);
        if (control)
          control->setStarted();
        return;
      }
      bool haveLog = false;
      for (const QString& arg : args)
      {
        if (isModelOrProject(arg))
          window.openFile(arg);
        else
          haveLog = window.importLogDirect(arg) || haveLog;
      }
      if (!haveLog && !args.isEmpty() && args.first().endsWith(QLatin1String(".rotor.json")))
      {
        // models/NAME.rotor.json -> models/NAME-simulated-sample.csv
        const QFileInfo model(args.first());
        const QString base = model.fileName().chopped(int(QStringLiteral(".rotor.json").size()));
        const QString sample = model.dir().filePath(base + QStringLiteral("-simulated-sample.csv"));
        // Shown beside the model without being an edit of the user's: the session stays
        // unmodified.
        const bool wasModified = window.document()->isModified();
        if (QFileInfo::exists(sample) && window.importLogDirect(sample) && !wasModified)
          window.document()->markSaved();
      }
      if (control)
        control->setStarted();
      traceStartup("files opened");
    });
  return app.exec();
}
