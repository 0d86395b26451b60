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
    for (const char* layer : { "core", "model", "signal", "sim", "io", "twin" })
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

  /// The allowed-include table of docs/architecture.md: which project layer's headers each
  /// layer may include (its own always). A layer including another one that it does not link
  /// is a layering error the compiler does not catch (every layer's include root is src/).
  void includesFollowTheAllowedTable()
  {
    const QMap<QString, QStringList> allowed{
      { "model", {} },
      { "signal", {} },
      { "sim", { "model" } },
      { "io", { "model" } },
      { "twin", { "model", "io", "signal", "sim" } },
      { "views", { "model" } },
    };
    // Known violations: none. sim/faults/ResidualMonitor.h included a signal header while
    // rotortwin_sim does not link rotortwin_signal (issue 10 item 7); its findings are now made
    // in the twin layer (twin/ResidualFindings.h). A new violation fails the comparison below.
    const QStringList known;
    const QRegularExpression include(
      QStringLiteral("^\\s*#\\s*include\\s*\"(model|signal|sim|io|twin|views|workbench)/"),
      QRegularExpression::MultilineOption);
    QStringList violations;
    int checked = 0;
    for (auto layer = allowed.begin(); layer != allowed.end(); ++layer)
    {
      const QString root = QStringLiteral(ROTORTWIN_SOURCE_DIR "/src/");
      QDirIterator it(root + layer.key(),
                      { QStringLiteral("*.h"), QStringLiteral("*.cpp") },
                      QDir::Files,
                      QDirIterator::Subdirectories);
      while (it.hasNext())
      {
        const QString path = it.next();
        QFile f(path);
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path));
        auto matches = include.globalMatch(QString::fromUtf8(f.readAll()));
        QSet<QString> seen;
        while (matches.hasNext())
        {
          const QString target = matches.next().captured(1);
          ++checked;
          if (target != layer.key() && !layer.value().contains(target) && !seen.contains(target))
            violations << path.mid(root.size()) + QStringLiteral(" -> ") + target;
          seen.insert(target);
        }
      }
    }
    QVERIFY2(checked > 100, qPrintable(QString::number(checked)));
    QCOMPARE(violations, known);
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
