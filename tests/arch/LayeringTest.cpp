/// The model, signal, sim, io and twin layers must not include any Qt or VTK header: they are plain
/// C++ libraries usable from the CLI, a batch job or another front end. This test reads every
/// source file of those layers and fails on the first such #include.
#include <QDirIterator>
#include <QFile>
#include <QRegularExpression>
#include <QtTest>

namespace
{
/// An #include of a Qt header (QWidget, QtCore/...) or a VTK header (vtkActor.h, QVTK...).
/// (A plain string: moc's tokenizer does not read raw string literals.)
const QString kForbiddenInclude =
  QStringLiteral("^\\s*#\\s*include\\s*[<\"](Q[A-Za-z]+|qt[A-Za-z]*/|vtk|QVTK)[^>\"]*[>\"]");
} // namespace

class LayeringTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void nonGuiLayersIncludeNoQtOrVtk_data()
  {
    QTest::addColumn<QString>("layer");
    for (const char* layer : { "model", "signal", "sim", "io", "twin" })
      QTest::newRow(layer) << QString::fromLatin1(layer);
  }

  void nonGuiLayersIncludeNoQtOrVtk()
  {
    QFETCH(QString, layer);
    const QString dir = QStringLiteral(ROTORTWIN_SOURCE_DIR "/src/") + layer;
    const QRegularExpression forbidden(kForbiddenInclude, QRegularExpression::MultilineOption);
    QDirIterator it(dir,
                    { QStringLiteral("*.h"), QStringLiteral("*.cpp") },
                    QDir::Files,
                    QDirIterator::Subdirectories);
    int files = 0;
    while (it.hasNext())
    {
      const QString path = it.next();
      QFile f(path);
      QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path));
      const QString text = QString::fromUtf8(f.readAll());
      const auto match = forbidden.match(text);
      QVERIFY2(!match.hasMatch(),
               qPrintable(path + QStringLiteral(" includes ") + match.captured(0).trimmed()));
      ++files;
    }
    QVERIFY2(files > 0, qPrintable(QStringLiteral("no sources found in ") + dir));
  }

  void forbiddenPatternCatchesQtAndVtk()
  {
    // Guard against a regex that can never match.
    const QRegularExpression forbidden(kForbiddenInclude, QRegularExpression::MultilineOption);
    QVERIFY(forbidden.match(QStringLiteral("#include <QWidget>")).hasMatch());
    QVERIFY(forbidden.match(QStringLiteral("#include <vtkActor.h>")).hasMatch());
    QVERIFY(forbidden.match(QStringLiteral("  #include \"QtCore/qglobal.h\"")).hasMatch());
    QVERIFY(!forbidden.match(QStringLiteral("#include <Eigen/Dense>")).hasMatch());
  }
};

QTEST_APPLESS_MAIN(LayeringTest)
#include "LayeringTest.moc"
