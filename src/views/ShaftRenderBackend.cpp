#include "views/ShaftRenderBackend.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibrary>
#include <QStringList>

#include <atomic>

namespace rotortwin::views
{
namespace
{
using CreateFrameFunction = ShaftFrameBackend* (*)();

/// Where the module is: installed beside the program, else in the build tree.
QStringList moduleCandidates()
{
  QStringList out;
  const QString appDir = QCoreApplication::applicationDirPath();
  if (!appDir.isEmpty())
    out << QDir(appDir).filePath(QStringLiteral(ROTORTWIN_VTK_MODULE_FROM_BINDIR));
  out << QStringLiteral(ROTORTWIN_VTK_MODULE_BUILD_PATH);
  return out;
}

struct LoadedModule
{
  CreateFrameFunction createFrame = nullptr;
  QString error;
};

LoadedModule& module()
{
  // Loaded on first use (on a renderer's thread; the static's initialisation is thread-safe),
  // and kept.
  static LoadedModule loaded = []
  {
    LoadedModule m;
    QStringList problems;
    for (const QString& path : moduleCandidates())
    {
      if (!QFileInfo::exists(path))
        continue;
      auto* library =
        new QLibrary(path); // never unloaded: its backends live until their threads end
      library->setLoadHints(QLibrary::ResolveAllSymbolsHint);
      if (!library->load())
      {
        problems << library->errorString();
        delete library;
        continue;
      }
      m.createFrame =
        reinterpret_cast<CreateFrameFunction>(library->resolve(kShaftFrameBackendEntry));
      if (m.createFrame)
        return m;
      problems << QCoreApplication::translate("rotortwin::views::ShaftView",
                                              "%1 is not the 3D view's module")
                    .arg(path);
    }
    m.error = QCoreApplication::translate("rotortwin::views::ShaftView",
                                          "The 3D view cannot be shown: its module (VTK) was not "
                                          "found or did not load (%1).")
                .arg(problems.isEmpty() ? moduleCandidates().join(QStringLiteral(", "))
                                        : problems.join(QStringLiteral("; ")));
    return m;
  }();
  return loaded;
}

std::atomic<bool> g_loaded{ false };
} // namespace

std::unique_ptr<ShaftFrameBackend> createShaftFrameBackend(QString* error)
{
  LoadedModule& m = module();
  if (!m.createFrame)
  {
    if (error)
      *error = m.error;
    return nullptr;
  }
  g_loaded = true;
  return std::unique_ptr<ShaftFrameBackend>(m.createFrame());
}

bool shaftRenderModuleLoaded()
{
  return g_loaded;
}

} // namespace rotortwin::views
