#pragma once
/// Where the read-only files that ship with RotorTwin are found at run time. Installed
/// (bin/rotortwin beside share/rotortwin) they are read from the install tree, found relative to
/// the executable so that a package unpacked anywhere (dpkg -x) works too; run from the build
/// tree they are read from the source tree. Nothing is written below either: the program writes
/// only to the XDG locations of QStandardPaths (settings through QSettings in the
/// AppConfigLocation, ~/.config/RotorTwin; the recovery copy in the AppLocalDataLocation,
/// ~/.local/share/RotorTwin/RotorTwin) and to the files the user chooses.

#include <QString>

namespace rotortwin::workbench
{

class InstallLocations
{
public:
  /// The shipped models (*.rotor.json) and their simulated sample logs.
  static QString modelsDirectory();
  /// The installed translations (rotortwin_*.qm), or an empty string when not installed (the
  /// copies embedded under :/i18n are used then).
  static QString translationsDirectory();

private:
  /// share/rotortwin of the installation this executable belongs to, or empty.
  static QString installedDataDirectory();
};

} // namespace rotortwin::workbench
