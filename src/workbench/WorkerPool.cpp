#include "workbench/WorkerPool.h"

#include <QCoreApplication>
#include <QPointer>
#include <QThread>
#include <QThreadPool>

#include <algorithm>

namespace rotortwin::workbench
{

QThreadPool* workerPool()
{
  static QPointer<QThreadPool> pool;
  if (!pool)
  {
    pool = new QThreadPool(QCoreApplication::instance());
    pool->setObjectName(QStringLiteral("rotortwinWorkers"));
    pool->setMaxThreadCount(std::max(2, QThread::idealThreadCount()));
  }
  return pool;
}

} // namespace rotortwin::workbench
