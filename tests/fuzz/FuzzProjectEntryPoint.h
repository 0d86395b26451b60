#pragma once
/// The project file's entry point (src/workbench/Project.h: Qt Core's JSON, the embedded model
/// through the model reader), apart from FuzzEntryPoints.h because it needs Qt Core. Shared by
/// fuzz_project and the corpus replay test. Bad input must end in ProjectError.

#include "workbench/Project.h"

#include <QByteArray>
#include <QString>

#include <cstddef>
#include <cstdint>

namespace rotortwin::fuzz
{

/// A project that reads must write and read back with as many logs, modes and runs.
inline bool fuzzProject(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const workbench::Project p = workbench::readProjectJson(bytes, QStringLiteral("fuzz.rtproj"));
    const workbench::Project again = workbench::readProjectJson(
      workbench::writeProjectJson(p), QStringLiteral("fuzz-rewritten.rtproj"));
    if (again.logs.size() != p.logs.size() || again.modes.size() != p.modes.size() ||
        again.runs.size() != p.runs.size())
      __builtin_trap();
  }
  catch (const workbench::ProjectError&)
  {
    return false;
  }
  return true;
}

} // namespace rotortwin::fuzz
