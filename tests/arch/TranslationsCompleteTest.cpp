/// Every text the workbench shows has its Norwegian (bokmal) translation (issue 9: the import and
/// recovery strings had none). Qt's own lupdate, as the build's rotortwin_workbench_lupdate
/// target runs it, extracts the strings of src/workbench, src/views and ui/ into a copy of the
/// shipped translations/rotortwin_nb.ts; any message it then marks unfinished (new in the code,
/// or changed since it was translated) is listed and fails the test.
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

class TranslationsCompleteTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void everyShownTextHasItsNorwegianTranslation()
  {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString ts = dir.filePath(QStringLiteral("rotortwin_nb.ts"));
    QVERIFY(QFile::copy(QStringLiteral(ROTORTWIN_SOURCE_DIR "/translations/rotortwin_nb.ts"), ts));
    QFile::setPermissions(ts, QFile::ReadOwner | QFile::WriteOwner);
    QStringList sources;
    for (const QString& folder :
         { QStringLiteral("src/workbench"), QStringLiteral("src/views"), QStringLiteral("ui") })
    {
      QDirIterator it(QStringLiteral(ROTORTWIN_SOURCE_DIR "/") + folder,
                      { QStringLiteral("*.cpp"), QStringLiteral("*.h"), QStringLiteral("*.ui") },
                      QDir::Files,
                      QDirIterator::Subdirectories);
      while (it.hasNext())
        sources << it.next();
    }
    QVERIFY(sources.size() > 40);
    QProcess lupdate;
    lupdate.setProcessChannelMode(QProcess::MergedChannels);
    // The include paths let lupdate resolve the namespaces of the classes (the contexts), as
    // the build's lupdate project does.
    QStringList arguments{ QStringLiteral("-silent"),
                           QStringLiteral("-locations"),
                           QStringLiteral("none"),
                           QStringLiteral("-I"),
                           QStringLiteral(ROTORTWIN_SOURCE_DIR "/src") };
    for (const QString& include :
         QStringLiteral(ROTORTWIN_QT_INCLUDES).split(QLatin1Char('|'), Qt::SkipEmptyParts))
      arguments << QStringLiteral("-I") << include;
    arguments << sources << QStringLiteral("-ts") << ts;
    lupdate.start(QStringLiteral(ROTORTWIN_LUPDATE), arguments);
    QVERIFY(lupdate.waitForFinished(240000));
    QVERIFY2(lupdate.exitCode() == 0, lupdate.readAll().constData());

    QFile file(ts);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    QString context, source;
    QStringList unfinished;
    int messages = 0;
    while (!xml.atEnd())
    {
      xml.readNext();
      if (!xml.isStartElement())
        continue;
      if (xml.name() == QLatin1String("name"))
        context = xml.readElementText();
      else if (xml.name() == QLatin1String("source"))
        source = xml.readElementText();
      else if (xml.name() == QLatin1String("translation"))
      {
        const QString type = xml.attributes().value(QStringLiteral("type")).toString();
        if (type == QLatin1String("vanished") || type == QLatin1String("obsolete"))
          continue;
        ++messages;
        const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
        if (type == QLatin1String("unfinished") || text.trimmed().isEmpty())
          unfinished << context + QStringLiteral(": ") + source;
      }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    qInfo("%d messages in use", messages);
    QVERIFY(messages > 300);
    QVERIFY2(unfinished.isEmpty(),
             qPrintable(QStringLiteral("%1 texts without Norwegian:\n").arg(unfinished.size()) +
                        unfinished.join(QLatin1Char('\n'))));
  }
};

QTEST_GUILESS_MAIN(TranslationsCompleteTest)
#include "TranslationsCompleteTest.moc"
