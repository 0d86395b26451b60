#include "workbench/FileSizeLimit.h"

#include "model/MemoryBudget.h"
#include "twin/RunDocument.h"
#include "workbench/Project.h"

#include <algorithm>

namespace rotortwin::workbench
{

double projectReadBytesPerFileByte()
{
  return 16.0 + twin::kRunDocumentReadBytesPerFileByte;
}

QString fileSizeProblemOf(const QFile& file, double bytesPerFileByte)
{
  return QString::fromStdString(model::fileSizeProblem(
    static_cast<std::uintmax_t>(std::max<qint64>(file.size(), 0)), bytesPerFileByte));
}

void refuseWhatCannotBeHeld(const QFile& file, double bytesPerFileByte)
{
  const QString problem = fileSizeProblemOf(file, bytesPerFileByte);
  if (!problem.isEmpty())
    throw ProjectError((file.fileName() + QStringLiteral(": ") + problem).toStdString());
}

} // namespace rotortwin::workbench
