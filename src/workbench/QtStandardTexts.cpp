/// The texts of Qt's standard buttons (message boxes, dialog button boxes), listed here so that
/// lupdate puts them into RotorTwin's own translations: Debian ships no Norwegian bokmål
/// translation of Qt itself (qt6-translations-l10n has nynorsk only), and a recovery question
/// answered with "Yes" / "No" in a Norwegian window reads as unfinished. Qt looks these up in
/// the context "QPlatformTheme" (QPlatformTheme::defaultStandardButtonText) through every
/// installed translator, so the workbench's translator answers for them.
#include <QtGlobal>

namespace rotortwin::workbench
{
namespace
{
[[maybe_unused]] const char* const kQtStandardButtonTexts[] = {
  QT_TRANSLATE_NOOP("QPlatformTheme", "OK"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Save"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Save All"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Open"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "&Yes"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Yes to &All"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "&No"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "N&o to All"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Abort"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Retry"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Ignore"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Close"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Cancel"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Discard"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Help"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Apply"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Reset"),
  QT_TRANSLATE_NOOP("QPlatformTheme", "Restore Defaults"),
};
} // namespace
} // namespace rotortwin::workbench
