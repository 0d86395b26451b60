#include "workbench/AppSettings.h"
#include "workbench/InstallLocations.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace rotortwin::workbench
{

QString AppSettings::language()
{
  return QSettings().value(QStringLiteral("ui/language")).toString();
}

void AppSettings::setLanguage(const QString& code)
{
  QSettings().setValue(QStringLiteral("ui/language"), code);
}

QList<QPair<QString, QString>> AppSettings::availableLanguages()
{
  return { { QString(), QCoreApplication::translate("AppSettings", "System default") },
           { QStringLiteral("en"), QStringLiteral("English") },
           { QStringLiteral("nb"), QStringLiteral("Norsk bokmål") } };
}

QString AppSettings::displacementUnit()
{
  return QSettings().value(QStringLiteral("ui/displacement_unit"), QStringLiteral("µm")).toString();
}

void AppSettings::setDisplacementUnit(const QString& symbol)
{
  QSettings().setValue(QStringLiteral("ui/displacement_unit"), symbol);
}

QStringList AppSettings::displacementUnits()
{
  return { QStringLiteral("µm"), QStringLiteral("mm"), QStringLiteral("mil") };
}

DisplayUnit AppSettings::displacementDisplayUnit()
{
  const QString s = displacementUnit();
  if (s == QLatin1String("mm"))
    return { s, 1e3 };
  if (s == QLatin1String("mil"))
    return { s, 1.0 / 25.4e-6 }; // 1 mil = 25.4 µm
  return { QStringLiteral("µm"), 1e6 };
}

int AppSettings::autosaveSeconds()
{
  return QSettings().value(QStringLiteral("project/autosave_s"), 30).toInt();
}

void AppSettings::setAutosaveSeconds(int seconds)
{
  QSettings().setValue(QStringLiteral("project/autosave_s"), seconds);
}

QStringList AppSettings::recentFiles()
{
  QStringList files = QSettings().value(QStringLiteral("project/recent")).toStringList();
  files.erase(std::remove_if(
                files.begin(), files.end(), [](const QString& f) { return !QFileInfo::exists(f); }),
              files.end());
  return files;
}

void AppSettings::addRecentFile(const QString& path)
{
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = recentFiles();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecent)
    files.removeLast();
  QSettings().setValue(QStringLiteral("project/recent"), files);
}

bool AppSettings::installTranslator(QTranslator* translator, const QString& code)
{
  QCoreApplication::removeTranslator(translator);
  const QString lang =
    code.isEmpty() ? QLocale::system().name().section(QLatin1Char('_'), 0, 0) : code;
  // Norwegian locales report "nb" or the older "no"; both get bokmål.
  const QString file = (lang == QLatin1String("no") || lang == QLatin1String("nb"))
                         ? QStringLiteral("rotortwin_nb")
                         : QStringLiteral("rotortwin_") + lang;
  // The installed .qm files first (share/rotortwin/translations), else the embedded copies.
  const QString installed = InstallLocations::translationsDirectory();
  if (!(!installed.isEmpty() && translator->load(file, installed)) &&
      !translator->load(file, QStringLiteral(":/i18n")))
    return false;
  QCoreApplication::installTranslator(translator);
  return true;
}

} // namespace rotortwin::workbench
