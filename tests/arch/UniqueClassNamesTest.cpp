/// Guard against one-definition-rule violations of the kind that once corrupted memory here:
/// `rotortwin::signal::SpectralPeak` was defined twice, in signal/Spectrum.h (24 bytes) and in
/// signal/modal/PeakPicking.h (32 bytes). The linker kept one `std::vector<SpectralPeak>`
/// instantiation for both, so under ASan `identify` overflowed the heap in pickPeaks. Neither
/// compiler nor linker says anything without LTO.
///
/// This test reads every header and source file of src/ and app/ (all of it can end up in one
/// program), finds each class, struct, union and enum *definition* at namespace or class scope
/// (not inside an anonymous namespace or a function, which have internal linkage or no
/// linkage) and fails when one fully qualified name is defined in two places.
#include <QDirIterator>
#include <QFile>
#include <QMap>
#include <QStringList>
#include <QtTest>

#include <optional>

namespace
{

/// True when only blanks follow the last line break of `text` (or there is none).
bool atLineStart(const QString& text)
{
  for (qsizetype i = text.size() - 1; i >= 0 && text[i] != u'\n'; --i)
    if (!text[i].isSpace())
      return false;
  return true;
}

/// Replaces comments, string and character literals by spaces (keeps line breaks), so that
/// braces and keywords inside them are not read as code.
QString stripCommentsAndLiterals(const QString& text)
{
  QString out;
  out.reserve(text.size());
  const qsizetype n = text.size();
  for (qsizetype i = 0; i < n; ++i)
  {
    const QChar c = text[i];
    const QChar next = i + 1 < n ? text[i + 1] : QChar();
    if (c == u'/' && next == u'/')
    {
      while (i < n && text[i] != u'\n')
        ++i;
      out += u'\n';
    }
    else if (c == u'/' && next == u'*')
    {
      i += 2;
      while (i + 1 < n && !(text[i] == u'*' && text[i + 1] == u'/'))
      {
        out += text[i] == u'\n' ? u'\n' : u' ';
        ++i;
      }
      ++i;
    }
    else if (c == u'R' && next == u'"')
    {
      // Raw string R"delim( ... )delim".
      const qsizetype open = text.indexOf(u'(', i + 2);
      if (open < 0)
        break;
      const QString delimiter = QStringLiteral(")") + text.mid(i + 2, open - i - 2) + u'"';
      const qsizetype close = text.indexOf(delimiter, open);
      i = close < 0 ? n : close + delimiter.size() - 1;
      out += u' ';
    }
    else if (c == u'"' || (c == u'\'' && !(i > 0 && text[i - 1].isDigit())))
    {
      // A string or character literal (a ' between digits is a digit separator).
      const QChar quote = c;
      ++i;
      while (i < n && text[i] != quote && text[i] != u'\n')
      {
        if (text[i] == u'\\')
          ++i;
        ++i;
      }
      out += u' ';
    }
    else if (c == u'#' && atLineStart(out))
    {
      // Preprocessor line (with continuations): not code for our purposes.
      while (i < n && !(text[i] == u'\n' && text[i - 1] != u'\\'))
        ++i;
      out += u'\n';
    }
    else
      out += c;
  }
  return out;
}

QStringList tokenize(const QString& code)
{
  QStringList tokens;
  const qsizetype n = code.size();
  for (qsizetype i = 0; i < n;)
  {
    const QChar c = code[i];
    if (c.isSpace())
    {
      ++i;
      continue;
    }
    if (c.isLetter() || c == u'_')
    {
      qsizetype j = i;
      while (j < n && (code[j].isLetterOrNumber() || code[j] == u'_'))
        ++j;
      tokens << code.mid(i, j - i);
      i = j;
    }
    else if (c == u':' && i + 1 < n && code[i + 1] == u':')
    {
      tokens << QStringLiteral("::");
      i += 2;
    }
    else
    {
      tokens << QString(c);
      ++i;
    }
  }
  return tokens;
}

/// Fully qualified names of the classes, structs, unions and enums defined with external
/// linkage in one translation unit's text.
QStringList definedTypeNames(const QString& text)
{
  struct Scope
  {
    enum Kind
    {
      Named,     ///< a named namespace or a class: adds its name
      Anonymous, ///< anonymous namespace: what is inside has internal linkage
      Other      ///< function body, initializer, extern "C": no type defined here counts
    } kind;
    QString name;
  };
  QStringList names;
  const QStringList tokens = tokenize(stripCommentsAndLiterals(text));
  QList<Scope> stack;
  const auto qualifies = [&stack]()
  {
    for (const Scope& s : stack)
      if (s.kind != Scope::Named)
        return false;
    return true;
  };
  const auto prefix = [&stack]()
  {
    QString p;
    for (const Scope& s : stack)
      p += s.name + QStringLiteral("::");
    return p;
  };
  /// What the next "{" opens (set by a namespace or type head just read).
  std::optional<Scope> pending;
  const qsizetype n = tokens.size();
  for (qsizetype i = 0; i < n; ++i)
  {
    const QString& t = tokens[i];
    if (t == u'{')
    {
      stack.push_back(pending.value_or(Scope{ Scope::Other, {} }));
      pending.reset();
    }
    else if (t == u'}')
    {
      if (!stack.isEmpty())
        stack.pop_back();
      pending.reset();
    }
    else if (t == u';')
      pending.reset();
    else if (t == QStringLiteral("namespace"))
    {
      // namespace a::b {   |   namespace {   |   namespace x = y;
      QString name;
      qsizetype j = i + 1;
      while (j < n && (tokens[j] == QStringLiteral("::") || tokens[j] == QStringLiteral("inline") ||
                       tokens[j][0].isLetter() || tokens[j][0] == u'_'))
      {
        if (tokens[j] != QStringLiteral("inline"))
          name += tokens[j];
        ++j;
      }
      if (j < n && tokens[j] == u'{')
      {
        pending = name.isEmpty() ? Scope{ Scope::Anonymous, {} } : Scope{ Scope::Named, name };
        i = j - 1;
      }
    }
    else if (t == QStringLiteral("class") || t == QStringLiteral("struct") ||
             t == QStringLiteral("union") || t == QStringLiteral("enum"))
    {
      qsizetype j = i + 1;
      if (t == QStringLiteral("enum") && j < n &&
          (tokens[j] == QStringLiteral("class") || tokens[j] == QStringLiteral("struct")))
        ++j;
      // Skip attributes and export macros such as alignas(...) or ROTORTWIN_EXPORT.
      while (j < n && tokens[j] == u'[')
        ++j;
      if (j >= n || !(tokens[j][0].isLetter() || tokens[j][0] == u'_'))
        continue; // anonymous type
      QString name = tokens[j];
      ++j;
      while (j + 1 < n && tokens[j] == QStringLiteral("::"))
      {
        name += QStringLiteral("::") + tokens[j + 1];
        j += 2;
      }
      if (j < n && tokens[j] == QStringLiteral("final"))
        ++j;
      if (j >= n)
        continue;
      const QString& after = tokens[j];
      bool definition = after == u'{';
      if (after == u':' && j + 1 < n && tokens[j + 1] != QStringLiteral(":"))
      {
        // Base list or enum base: a definition if a "{" comes before ";", ")" or "=".
        for (qsizetype k = j + 1; k < n; ++k)
        {
          if (tokens[k] == u'{')
          {
            definition = true;
            j = k;
            break;
          }
          if (tokens[k] == u';' || tokens[k] == u')' || tokens[k] == u'=')
            break;
        }
      }
      if (!definition)
        continue; // declaration, elaborated type, template parameter or specialization
      if (qualifies())
        names << prefix() + name;
      pending = Scope{ qualifies() ? Scope::Named : Scope::Other, name };
      i = j - 1;
    }
  }
  return names;
}

} // namespace

class UniqueClassNamesTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void scannerFindsTheDuplicateThatCorruptedMemory()
  {
    // The two definitions as they were (abridged), in one header each.
    const QString spectrum = QStringLiteral(
      "#pragma once\nnamespace rotortwin::signal\n{\nstruct SpectralPeak\n{\n  double "
      "frequencyHz = 0.0;\n  std::size_t bin = 0;\n};\nstd::vector<SpectralPeak> "
      "findPeaks(const Spectrum& s, const PeakOptions& o = {});\n}\n");
    const QString picking = QStringLiteral(
      "namespace rotortwin::signal {\n/// struct Fake { }\nstruct PeakPickingOptions {\n double "
      "maxFrequencyHz = std::numeric_limits<double>::infinity();\n};\nstruct SpectralPeak\n{\n  "
      "std::size_t index = 0;\n};\n}\n");
    QCOMPARE(definedTypeNames(spectrum),
             QStringList{ QStringLiteral("rotortwin::signal::SpectralPeak") });
    QCOMPARE(definedTypeNames(picking),
             (QStringList{ QStringLiteral("rotortwin::signal::PeakPickingOptions"),
                           QStringLiteral("rotortwin::signal::SpectralPeak") }));
  }

  void scannerIgnoresWhatHasNoExternalLinkage()
  {
    const QString text = QStringLiteral(
      "namespace a {\nnamespace {\nstruct Hidden { int x; };\n}\nstruct Fwd;\n"
      "template <class T, typename U = int> struct Tpl : Base<T, U> { enum class E : int { A }; "
      "};\nvoid f() { struct Local { }; auto l = [] { return 1; }; }\nclass C final : public "
      "B\n{\n  struct Inner { };\n  friend struct Friend;\n};\nconst char* s = \"struct S { "
      "};\";\n}\n");
    QCOMPARE(definedTypeNames(text),
             (QStringList{ QStringLiteral("a::Tpl"),
                           QStringLiteral("a::Tpl::E"),
                           QStringLiteral("a::C"),
                           QStringLiteral("a::C::Inner") }));
  }

  void noTypeIsDefinedTwice()
  {
    QMap<QString, QStringList> where;
    int files = 0;
    for (const char* root : { "/src", "/app" })
    {
      QDirIterator it(QStringLiteral(ROTORTWIN_SOURCE_DIR) + QLatin1String(root),
                      { QStringLiteral("*.h"), QStringLiteral("*.cpp") },
                      QDir::Files,
                      QDirIterator::Subdirectories);
      while (it.hasNext())
      {
        const QString path = it.next();
        QFile f(path);
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path));
        const QString relative = path.mid(QStringLiteral(ROTORTWIN_SOURCE_DIR).size() + 1);
        for (const QString& name : definedTypeNames(QString::fromUtf8(f.readAll())))
          where[name] << relative;
        ++files;
      }
    }
    QVERIFY2(files > 100, qPrintable(QStringLiteral("only %1 source files found").arg(files)));
    QVERIFY2(where.size() > 100,
             qPrintable(QStringLiteral("only %1 types found").arg(where.size())));
    QStringList duplicates;
    for (auto it = where.cbegin(); it != where.cend(); ++it)
      if (it.value().size() > 1)
        duplicates << it.key() + QStringLiteral(" in ") + it.value().join(QStringLiteral(", "));
    QVERIFY2(duplicates.isEmpty(),
             qPrintable(QStringLiteral("defined more than once (one-definition rule): ") +
                        duplicates.join(QStringLiteral("; "))));
  }
};

QTEST_APPLESS_MAIN(UniqueClassNamesTest)
#include "UniqueClassNamesTest.moc"
