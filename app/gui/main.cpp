// rotortwin: the desktop workbench. Usage: rotortwin [MODEL.rotor.json | PROJECT.rotortwin.json]
// [LOG ...]. With a model and no log, the model's simulated sample log is loaded beside it (when
// one ships next to the model) so model and measurement show side by side from the start.
#include "workbench/MainWindow.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>

int main(int argc, char** argv)
{
  rotortwin::workbench::prepareApplication();
  QApplication app(argc, argv);
  rotortwin::workbench::initialiseApplication(app);

  rotortwin::workbench::MainWindow window;
  window.show();
  // Recovery, the model and the logs open once the window has painted: the user sees a window
  // within a second, and the views fill in as the files are read.
  window.afterFirstPaint(
    [&window, args = app.arguments().mid(1)]
    {
      window.offerRecovery();
      bool haveLog = false;
      for (const QString& arg : args)
      {
        if (arg.endsWith(QLatin1String(".json")))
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
        if (QFileInfo::exists(sample))
          window.importLogDirect(sample);
      }
    });
  return app.exec();
}
