#include "workbench/InstallLocations.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace rotortwin::workbench
{

QString InstallLocations::installedDataDirectory()
{
  // ROTORTWIN_BIN_TO_DATA is share/rotortwin relative to the installed bin/ ("../share/rotortwin"
  // for the GNU layout); a build tree has no such folder beside its executables.
  const QDir dir(
    QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral(ROTORTWIN_BIN_TO_DATA)));
  if (QFileInfo(dir.filePath(QStringLiteral("models"))).isDir())
    return dir.canonicalPath();
  return QString();
}

QString InstallLocations::modelsDirectory()
{
  const QString installed = installedDataDirectory();
  if (!installed.isEmpty())
    return QDir(installed).filePath(QStringLiteral("models"));
  return QStringLiteral(ROTORTWIN_MODELS_DIR_DEFAULT);
}

QString InstallLocations::translationsDirectory()
{
  const QString installed = installedDataDirectory();
  if (installed.isEmpty())
    return QString();
  const QString dir = QDir(installed).filePath(QStringLiteral("translations"));
  return QFileInfo(dir).isDir() ? dir : QString();
}

} // namespace rotortwin::workbench
