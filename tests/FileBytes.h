#pragma once
/// A file's bytes, for the tests that check what a killed or failed write left behind: read
/// whole (empty when the file cannot be opened) and written whole (a failed write fails the
/// test).

#include <QFile>
#include <QtTest>

namespace rotortwin::test
{

inline QByteArray readBytes(const QString& path)
{
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline void writeBytes(const QString& path, const QByteArray& bytes)
{
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  QCOMPARE(f.write(bytes), bytes.size());
}

} // namespace rotortwin::test
