/// The model, signal, sim, io and twin layers must not include any Qt or VTK header: they are plain
/// C++ libraries usable from the CLI, a batch job or another front end. This test reads every
/// source file of those layers and fails on the first such #include.
///
/// The layer table of docs/architecture.md (layer, links, never includes) is read by the test
/// itself, so the rules it enforces are the ones the document states: every project header a
/// layer includes and every library its CMakeLists.txt links must be in its row, and every
/// third-party header it includes must belong to a library of its row.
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

/// The project's layers, as the directories under src/ and the words of the table.
const QStringList kLayers{ "core", "model", "signal", "sim", "io", "twin", "views", "workbench" };

/// A third-party library as the architecture table names it, the CMake target(s) that link it
/// and the start of its headers' include paths.
struct ThirdParty
{
  QString name;
  QString targetPrefix;
  QStringList headerPrefixes;
};

const QList<ThirdParty>& thirdParties()
{
  static const QList<ThirdParty> all{
    { "Eigen", "Eigen3::", { "Eigen/", "unsupported/Eigen/" } },
    { "Spectra", "Spectra::", { "Spectra/" } },
    { "nlohmann-json", "nlohmann_json::", { "nlohmann/" } },
    { "FFTW", "PkgConfig::FFTW", { "fftw3" } },
    { "libmatio", "PkgConfig::MATIO", { "matio" } },
    { "libhdf5", "PkgConfig::HDF5", { "hdf5", "H5" } },
    { "libsndfile", "PkgConfig::SNDFILE", { "sndfile" } },
    { "libmosquitto", "PkgConfig::MOSQUITTO", { "mosquitto" } },
    { "zlib", "ZLIB::", { "zlib.h" } },
    { "Qt", "Qt6::", { "Q", "qt" } },
    { "VTK", "VTK::", { "vtk", "QVTK" } },
  };
  return all;
}

/// One row of the table: the project layers and third-party libraries it may link and include.
struct LayerRule
{
  QStringList layers;        ///< project layers (its own always allowed besides)
  QStringList libraries;     ///< ThirdParty::name
  bool everything = false;   ///< "every library"
  bool standardOnly = false; ///< "never includes anything but the C++ standard library"
};

QString readText(const QString& path)
{
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    return {};
  return QString::fromUtf8(f.readAll());
}

/// The rows `| \`src/LAYER\` | namespace | links | never includes |` of docs/architecture.md.
QMap<QString, LayerRule> architectureTable()
{
  QMap<QString, LayerRule> rules;
  const QString doc = readText(QStringLiteral(ROTORTWIN_SOURCE_DIR "/docs/architecture.md"));
  const QRegularExpression row(
    QStringLiteral("^\\|\\s*`src/([a-z]+)`\\s*\\|([^|]*)\\|([^|]*)\\|([^|]*)\\|"),
    QRegularExpression::MultilineOption);
  auto rows = row.globalMatch(doc);
  while (rows.hasNext())
  {
    const auto m = rows.next();
    LayerRule rule;
    const QString links = m.captured(3);
    const QString never = m.captured(4);
    for (const QString& layer : kLayers)
      if (QRegularExpression(QStringLiteral("\\b") + layer + QStringLiteral("\\b"))
            .match(links)
            .hasMatch())
        rule.layers << layer;
    for (const ThirdParty& t : thirdParties())
      if (links.contains(t.name))
        rule.libraries << t.name;
    rule.everything = links.contains(QStringLiteral("every library"));
    rule.standardOnly = never.contains(QStringLiteral("anything but the C++ standard library"));
    rules.insert(m.captured(1), rule);
  }
  return rules;
}

QStringList sourcesOf(const QString& layer)
{
  QStringList files;
  QDirIterator it(QStringLiteral(ROTORTWIN_SOURCE_DIR "/src/") + layer,
                  { QStringLiteral("*.h"), QStringLiteral("*.cpp") },
                  QDir::Files,
                  QDirIterator::Subdirectories);
  while (it.hasNext())
    files << it.next();
  return files;
}

/// The third-party library a header path belongs to; empty for a system or standard header.
QString libraryOfHeader(const QString& header)
{
  for (const ThirdParty& t : thirdParties())
    for (const QString& prefix : t.headerPrefixes)
      if (header.startsWith(prefix))
        return t.name;
  return {};
}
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
    // Read from the table of docs/architecture.md (architectureTableIsReadWhole checks the
    // parse); "every library" allows every layer.
    QMap<QString, QStringList> allowed;
    const auto table = architectureTable();
    for (auto rule = table.begin(); rule != table.end(); ++rule)
      allowed.insert(rule.key(), rule->everything ? kLayers : rule->layers);
    // Known violations: none. sim/faults/ResidualMonitor.h included a signal header while
    // rotortwin_sim does not link rotortwin_signal (issue 10 item 7); its findings are now made
    // in the twin layer (twin/ResidualFindings.h). A new violation fails the comparison below.
    const QStringList known;
    const QRegularExpression include(
      QStringLiteral("^\\s*#\\s*include\\s*\"(core|model|signal|sim|io|twin|views|workbench)/"),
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

  /// The parse of the table finds every layer and what the document says of it, so the checks
  /// below cannot pass on an empty or misread table.
  void architectureTableIsReadWhole()
  {
    const auto table = architectureTable();
    QCOMPARE(table.keys(),
             (QStringList{ "core", "io", "model", "signal", "sim", "twin", "views", "workbench" }));
    QVERIFY(table["core"].standardOnly);
    QCOMPARE(table["sim"].layers, (QStringList{ "core", "model" }));
    QCOMPARE(table["sim"].libraries, (QStringList{ "Eigen", "Spectra", "nlohmann-json" }));
    QCOMPARE(table["twin"].layers, (QStringList{ "core", "model", "signal", "sim", "io", "twin" }));
    QVERIFY(table["workbench"].everything);
    QVERIFY(!table["model"].layers.contains("sim"));
  }

  /// Every third-party header a layer includes belongs to a library of its row; the core layer
  /// includes nothing but the C++ standard library; no layer probes for a dependency with
  /// __has_include (the build finds each one, e.g. Spectra through find_package, and fails
  /// when it is missing, instead of a layer quietly building without it).
  void thirdPartyIncludesFollowTheTable()
  {
    const auto table = architectureTable();
    const QRegularExpression angle(QStringLiteral("^\\s*#\\s*include\\s*<([^>]+)>"),
                                   QRegularExpression::MultilineOption);
    const QRegularExpression quoted(QStringLiteral("^\\s*#\\s*include\\s*\"([^\"]+)\""),
                                    QRegularExpression::MultilineOption);
    const QRegularExpression standardHeader(QStringLiteral("^[a-z_]+$"));
    QStringList violations;
    int checked = 0;
    for (auto rule = table.begin(); rule != table.end(); ++rule)
    {
      const QString root = QStringLiteral(ROTORTWIN_SOURCE_DIR "/src/");
      for (const QString& path : sourcesOf(rule.key()))
      {
        const QString text = readText(path);
        const QString where = path.mid(root.size());
        if (rule.key() != "views" && rule.key() != "workbench" &&
            text.contains(QStringLiteral("__has_include")))
          violations << where + QStringLiteral(" uses __has_include");
        auto includes = angle.globalMatch(text);
        while (includes.hasNext())
        {
          const QString header = includes.next().captured(1);
          ++checked;
          if (rule->standardOnly && !standardHeader.match(header).hasMatch())
            violations << where + QStringLiteral(" -> <") + header + QStringLiteral(">");
          const QString library = libraryOfHeader(header);
          if (!library.isEmpty() && !rule->everything && !rule->libraries.contains(library))
            violations << where + QStringLiteral(" -> ") + library;
        }
        if (rule->standardOnly)
        {
          auto own = quoted.globalMatch(text);
          while (own.hasNext())
          {
            const QString header = own.next().captured(1);
            if (!header.startsWith(rule.key() + QStringLiteral("/")))
              violations << where + QStringLiteral(" -> \"") + header + QStringLiteral("\"");
          }
        }
      }
    }
    QVERIFY2(checked > 100, qPrintable(QString::number(checked)));
    QVERIFY2(violations.isEmpty(), qPrintable(violations.join(QStringLiteral("; "))));
  }

  /// What each layer's CMakeLists.txt links is what its row says: the same project layers
  /// (a subset for "every library"), and third-party targets only of libraries in the row
  /// (Threads, the C++ standard library's std::thread, is always allowed).
  void linksFollowTheTable()
  {
    const auto table = architectureTable();
    const QRegularExpression layerTarget(QStringLiteral(
      "\\brotortwin_(core|model|signal|sim|io|twin|views|workbench)(?![A-Za-z0-9_])"));
    const QRegularExpression importedTarget(QStringLiteral("\\b([A-Za-z0-9_]+::[A-Za-z0-9_]+)"));
    QStringList violations;
    int targets = 0;
    for (auto rule = table.begin(); rule != table.end(); ++rule)
    {
      const QString file = QStringLiteral(ROTORTWIN_SOURCE_DIR "/src/") + rule.key() +
                           QStringLiteral("/CMakeLists.txt");
      QString text = readText(file);
      QVERIFY2(!text.isEmpty(), qPrintable(file));
      // Comments say what a layer does; only the commands count.
      text.remove(QRegularExpression(QStringLiteral("#[^\n]*")));
      QSet<QString> linked;
      auto layers = layerTarget.globalMatch(text);
      while (layers.hasNext())
        linked.insert(layers.next().captured(1));
      linked.remove(rule.key());
      for (const QString& layer : linked)
        if (!rule->everything && !rule->layers.contains(layer))
          violations << rule.key() + QStringLiteral(" links ") + layer;
      if (!rule->everything)
        for (const QString& layer : rule->layers)
          if (layer != rule.key() && !linked.contains(layer))
            violations << rule.key() + QStringLiteral(" does not link ") + layer +
                            QStringLiteral(" that the table lists");
      auto imported = importedTarget.globalMatch(text);
      while (imported.hasNext())
      {
        const QString target = imported.next().captured(1);
        if (target.startsWith(QStringLiteral("rotortwin::")) ||
            target == QStringLiteral("Threads::Threads"))
          continue;
        ++targets;
        QString library;
        for (const ThirdParty& t : thirdParties())
          if (target.startsWith(t.targetPrefix))
            library = t.name;
        if (library.isEmpty())
          violations << rule.key() + QStringLiteral(" links ") + target +
                          QStringLiteral(", a library the table does not know");
        else if (!rule->everything && !rule->libraries.contains(library))
          violations << rule.key() + QStringLiteral(" links ") + library;
      }
    }
    QVERIFY2(targets > 5, qPrintable(QString::number(targets)));
    QVERIFY2(violations.isEmpty(), qPrintable(violations.join(QStringLiteral("; "))));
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
