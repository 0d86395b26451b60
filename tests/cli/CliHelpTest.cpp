/// rotortwin-cli's help against its parser, through QProcess: for every command that
/// `--list-commands` names,
///  - `COMMAND --help` (and -h, and --help after other arguments) exits 0 and prints the usage
///    line "usage: rotortwin-cli COMMAND ..." (issue 10: `simulate --help` answered "unknown
///    option --help");
///  - every option the help lists is one the parser takes: given alone, it is never answered
///    with "unknown option" (it may be refused for a missing value or argument, in words);
///  - an option the help does not list is refused with exit 2, "unknown option --NAME" and the
///    usage line;
///  - the man page (--man COMMAND) and the bash completion offer the same options as the help.
/// The expected option lists are not written here: they are read from the program's help, and
/// the test checks that the parser, the man page and the completion agree with it.
#include "CliRun.h"
#include "twin/ModeIdentification.h"

#include <QRegularExpression>
#include <QSet>
#include <QtTest>

class CliHelpTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void initTestCase();
  void everyCommandHasHelp();
  void helpListsExactlyWhatTheParserTakes();
  void manPageAndCompletionAgreeWithHelp();
  void mistakesAreNamedInTheUsersWords();
  void identifyHelpIsTheTwinOptionTable();

private:
  static rotortwin::test::CliRun cli(const QStringList& args)
  {
    return rotortwin::test::runCli(QStringLiteral(ROTORTWIN_CLI_PATH), args, 60000);
  }
  /// The option names ("--speed-rpm") in the "options:" block of a command's help.
  static QStringList helpOptions(const QByteArray& help);
  QStringList m_commands;
};

QStringList CliHelpTest::helpOptions(const QByteArray& help)
{
  QStringList names;
  const QString text = QString::fromUtf8(help);
  const qsizetype start = text.indexOf(QStringLiteral("\noptions:\n"));
  if (start < 0)
    return names;
  static const QRegularExpression optionLine(QStringLiteral("^  (--[a-z0-9-]+)"),
                                             QRegularExpression::MultilineOption);
  auto it = optionLine.globalMatch(text.mid(start));
  while (it.hasNext())
    names << it.next().captured(1);
  names.removeAll(QStringLiteral("--help"));
  return names;
}

void CliHelpTest::initTestCase()
{
  const auto r = cli({ QStringLiteral("--list-commands") });
  QCOMPARE(r.exitCode, 0);
  m_commands = QString::fromUtf8(r.out).split('\n', Qt::SkipEmptyParts);
  // The commands the project documents (README); more may come, none may go.
  for (const char* name : { "modal",
                            "campbell",
                            "critical-speeds",
                            "simulate",
                            "unbalance",
                            "spectrum",
                            "vectors",
                            "diagnose",
                            "identify",
                            "merge",
                            "validate" })
    QVERIFY2(m_commands.contains(QString::fromLatin1(name)), name);
}

void CliHelpTest::everyCommandHasHelp()
{
  for (const QString& command : m_commands)
  {
    for (const QStringList& args : { QStringList{ command, QStringLiteral("--help") },
                                     QStringList{ command, QStringLiteral("-h") },
                                     QStringList{ command,
                                                  QStringLiteral("x.rotor.json"),
                                                  QStringLiteral("--json"),
                                                  QStringLiteral("--help") } })
    {
      const auto r = cli(args);
      QVERIFY2(r.exitCode == 0, qPrintable(args.join(' ') + ": " + r.err));
      QVERIFY2(r.out.startsWith(("usage: rotortwin-cli " + command + " ").toUtf8()),
               qPrintable(args.join(' ') + ": " + r.out.left(200)));
      QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    }
  }
}

void CliHelpTest::helpListsExactlyWhatTheParserTakes()
{
  int checked = 0;
  for (const QString& command : m_commands)
  {
    const auto help = cli({ command, QStringLiteral("--help") });
    const QStringList options = helpOptions(help.out);
    QVERIFY2(!options.isEmpty() || command == QStringLiteral("merge"), qPrintable(command));
    for (const QString& option : options)
    {
      // No file exists under this name, so nothing runs: the parser either takes the option
      // and the command then fails on its input, or names what is missing.
      const auto r = cli({ command, QStringLiteral("/nonexistent/input"), option });
      QVERIFY2(!r.err.contains("unknown option"),
               qPrintable(command + " " + option + ": " + r.err));
      QVERIFY2(r.exitCode != 0, qPrintable(command + " " + option));
      ++checked;
    }
    const auto unknown =
      cli({ command, QStringLiteral("/nonexistent/input"), QStringLiteral("--no-such-option") });
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(unknown.err.contains("unknown option --no-such-option"), unknown.err.constData());
    QVERIFY2(unknown.err.contains(("usage: rotortwin-cli " + command).toUtf8()),
             unknown.err.constData());
  }
  // 20 commands with about 150 options between them today.
  QVERIFY2(checked > 100, qPrintable(QString::number(checked)));
}

void CliHelpTest::manPageAndCompletionAgreeWithHelp()
{
  const auto completion = cli({ QStringLiteral("--bash-completion") });
  QCOMPARE(completion.exitCode, 0);
  const QString script = QString::fromUtf8(completion.out);
  for (const QString& command : m_commands)
  {
    const QStringList options = helpOptions(cli({ command, QStringLiteral("--help") }).out);
    const auto man = cli({ QStringLiteral("--man"), command });
    QCOMPARE(man.exitCode, 0);
    const QString page = QString::fromUtf8(man.out);
    // The completion's line for this command: options="--help --a --b ...".
    const qsizetype at = script.indexOf("\n        " + command + ")\n");
    QVERIFY2(at >= 0, qPrintable(command));
    const qsizetype quote = script.indexOf(QStringLiteral("options=\""), at);
    const QString offered = script.mid(quote + 9, script.indexOf('"', quote + 9) - quote - 9);
    const QStringList offeredList = offered.split(' ', Qt::SkipEmptyParts);
    const QSet<QString> offeredSet(offeredList.begin(), offeredList.end());
    for (const QString& option : options)
    {
      // roff writes the dashes as \-.
      QString roff = option;
      roff.replace(QStringLiteral("-"), QStringLiteral("\\-"));
      QVERIFY2(page.contains("\\fB" + roff + "\\fR"), qPrintable(command + " man: " + option));
      QVERIFY2(offeredSet.contains(option), qPrintable(command + " completion: " + option));
    }
    QCOMPARE(offeredSet.size(), options.size() + 1); // and --help
  }
}

void CliHelpTest::mistakesAreNamedInTheUsersWords()
{
  struct Case
  {
    QStringList args;
    const char* expected;
  };
  const QList<Case> cases{
    { { "campbell" }, "missing argument MODEL" },
    { { "campbell", "m.rotor.json" }, "missing required option --speeds-rpm" },
    { { "campbell", "m.rotor.json", "--speeds-rpm" }, "option --speeds-rpm needs a value" },
    { { "modal", "m.rotor.json", "--json=yes" }, "option --json takes no value" },
    { { "validate", "a.rotor.json", "b.rotor.json" }, "unexpected argument 'b.rotor.json'" },
    { { "merge", "--out", "x.json" }, "missing argument FILES" },
  };
  for (const Case& c : cases)
  {
    const auto r = cli(c.args);
    QVERIFY2(r.exitCode == 2, qPrintable(c.args.join(' ')));
    QVERIFY2(r.err.contains(c.expected), qPrintable(c.args.join(' ') + ": " + r.err));
    QVERIFY2(!r.err.contains("CLI") && !r.err.contains("The following"), r.err.constData());
  }
}

/// `identify` binds the twin's option table (twin::modeIdentificationOptionTable, the one
/// definition of the options of identifyModes): every row is an option whose help is the row's
/// help with its unit and its default read from a default-constructed options struct, and a
/// value out of the row's range is refused with the option and the field named. The expected
/// text is read from the table here, so a default changed in the twin changes the help.
void CliHelpTest::identifyHelpIsTheTwinOptionTable()
{
  const auto r = cli({ QStringLiteral("identify"), QStringLiteral("--help") });
  QCOMPARE(r.exitCode, 0);
  const QString help = QString::fromUtf8(r.out).simplified();
  const QStringList options = helpOptions(r.out);
  const auto& table = rotortwin::twin::modeIdentificationOptionTable();
  QVERIFY(table.size() >= 8);
  for (const auto& row : table)
  {
    const QString name = QStringLiteral("--") + QString::fromUtf8(row.name.data(), row.name.size());
    QVERIFY2(options.contains(name), qPrintable(name));
    const QString fallback = QString::fromStdString(rotortwin::twin::defaultText(row));
    if (!fallback.isEmpty())
    {
      // The default follows the row's help on the option's own line.
      const QString firstWords =
        QString::fromUtf8(row.help.data(), row.help.size()).section(';', 0, 0).simplified();
      const qsizetype at =
        help.indexOf(name + QLatin1Char(' '), help.indexOf(QStringLiteral("options:")));
      QVERIFY2(at >= 0, qPrintable(name));
      const QString rest = help.mid(at, 200);
      QVERIFY2(rest.contains(firstWords), qPrintable(name + ": " + rest));
      QVERIFY2(rest.contains(QStringLiteral("; default ") + fallback),
               qPrintable(name + ": " + rest));
    }
  }
  QVERIFY(help.contains(QStringLiteral("modes at most, the strongest; default 8")));

  const auto bad = cli({ QStringLiteral("identify"),
                         QStringLiteral("hit.csv"),
                         QStringLiteral("--modes"),
                         QStringLiteral("0") });
  QCOMPARE(bad.exitCode, 2);
  QVERIFY2(bad.err.contains("--modes: Modes: 0 is below 1"), bad.err.constData());
}

QTEST_GUILESS_MAIN(CliHelpTest)
#include "CliHelpTest.moc"
