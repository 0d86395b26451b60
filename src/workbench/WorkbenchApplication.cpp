#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QGuiApplication>
#include <QIcon>

static void initRotortwinResources()
{
  Q_INIT_RESOURCE(rotortwin);
}

namespace rotortwin::workbench
{

void prepareApplication()
{
  // Fractional scale factors (150 %) as they are, not rounded: charts and text stay sharp.
  QGuiApplication::setHighDpiScaleFactorRoundingPolicy(
    Qt::HighDpiScaleFactorRoundingPolicy::PassThrough);
}

void initialiseApplication(QApplication& app)
{
  initRotortwinResources();
  QApplication::setOrganizationName(QStringLiteral("RotorTwin"));
  QApplication::setApplicationName(QStringLiteral("RotorTwin"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
  // The installed menu entry is rotortwin.desktop (packaging/): window managers match the
  // window to it for its icon and name.
  QGuiApplication::setDesktopFileName(QStringLiteral("rotortwin"));
  app.setWindowIcon(QIcon(QStringLiteral(":/icons/rotortwin.svg")));
}

} // namespace rotortwin::workbench
