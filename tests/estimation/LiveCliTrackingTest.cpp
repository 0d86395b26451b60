/// `rotortwin-cli live` with the tracking twin, as a user runs it: the step run of
/// SampledStepRun.h (RK 4 two-disk kit, 30 g mm at 90 deg added on disk 2 at 5 s) written as a
/// 2560 Hz CSV log and replayed at full speed. Expected (the figures): one finding line
/// (and the same change reported again once settled),
/// an unbalance change at disk 2 within 2 s of the step, its step within 10 % and 10 deg of
/// 30 g mm at 90 deg; batch lines carry the unbalance per plane with its standard deviation and
/// the residuals against the healthy twin with their thresholds; after the step the disk 2
/// estimate is the sum of the residual and the added unbalance within 10 % and 10 deg.
#include "CliRun.h"
#include "SampledStepRun.h"
#include "TestSupport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>

using namespace rotortwin;

namespace
{
const QString kCli = QStringLiteral(ROTORTWIN_CLI_PATH);

std::vector<QJsonObject> jsonLines(const QByteArray& out)
{
  std::vector<QJsonObject> lines;
  for (const auto& line : out.split('\n'))
  {
    if (line.trimmed().isEmpty())
      continue;
    const auto doc = QJsonDocument::fromJson(line);
    if (!doc.isObject())
      return {};
    lines.push_back(doc.object());
  }
  return lines;
}

double angleDiffDeg(double a, double b)
{
  return std::abs(std::remainder(a - b, 360.0));
}
} // namespace

class LiveCliTrackingTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void stepRunReplayed()
  {
    const std::string model = test::modelPath("rk4-two-disk.rotor.json");
    const test::FullModelResponse full(model::readModelFile(model));
    QTemporaryDir dir;
    const std::string log = dir.filePath("step-run.csv").toStdString();
    test::SampledStepRun(full, 2560.0, 256).writeCsv(log, 120); // 12 s
    const auto live = test::runCli(kCli,
                                   { "live",
                                     QString::fromStdString(model),
                                     "--source",
                                     QString::fromStdString("replay:" + log + ",speed=max"),
                                     "--learn-s",
                                     "3",
                                     "--max-rpm",
                                     "2500",
                                     "--batch",
                                     "10",
                                     "--json" });
    QVERIFY2(live.exitCode == 0, live.err.constData());
    const auto lines = jsonLines(live.out);
    QVERIFY2(!lines.empty(), live.out.left(2000).constData());
    std::vector<QJsonObject> findings;
    QJsonObject lastBatch;
    bool sawThreshold = false;
    for (const auto& l : lines)
    {
      if (l["type"].toString() == "finding")
        findings.push_back(l);
      if (l["type"].toString() != "revolutions")
        continue;
      lastBatch = l;
      const auto probe = l["probes"].toArray().at(2).toObject();
      sawThreshold =
        sawThreshold || (probe["threshold_m"].isDouble() && probe["threshold_m"].toDouble() > 0.0);
    }
    QCOMPARE(findings.size(), std::size_t(2)); // the alarm and the settled report
    QVERIFY(!findings[0]["settled"].toBool() && findings[1]["settled"].toBool());
    RT_COMPARE_REL(findings[1]["change_g_mm"].toDouble(), 30.0, 0.10);
    const auto& f = findings.front();
    QCOMPARE(f["kind"].toString(), QString("unbalance_change"));
    QCOMPARE(f["location"].toString(), QString("disk 2"));
    QVERIFY2(f["time_s"].toDouble() >= 5.0 && f["time_s"].toDouble() <= 7.0,
             qPrintable(QString::number(f["time_s"].toDouble())));
    RT_COMPARE_REL(f["change_g_mm"].toDouble(), 30.0, 0.10);
    QVERIFY2(angleDiffDeg(f["change_angle_deg"].toDouble(), 90.0) <= 10.0,
             qPrintable(QString::number(f["change_angle_deg"].toDouble())));
    QVERIFY(!f["evidence"].toString().isEmpty());
    QVERIFY(sawThreshold);

    // The estimate at the end: disk 2 = 20 g mm at 200 deg + 30 g mm at 90 deg.
    const std::complex<double> truth =
      test::unbalanceGmm(20.0, 200.0) + test::unbalanceGmm(30.0, 90.0);
    const auto planes = lastBatch["tracking"].toObject()["planes"].toArray();
    QCOMPARE(planes.size(), 2);
    const auto disk2 = planes.at(1).toObject();
    QCOMPARE(disk2["name"].toString(), QString("disk 2"));
    RT_COMPARE_REL(disk2["unbalance_g_mm"].toDouble(), std::abs(truth) * 1e6, 0.10);
    QVERIFY(angleDiffDeg(disk2["angle_deg"].toDouble(), std::arg(truth) * 180 / std::numbers::pi) <=
            10.0);
    QVERIFY(disk2["std_g_mm"].toDouble() > 0.0 && disk2["std_g_mm"].toDouble() < 3.0);
    QCOMPARE(lastBatch["tracking"].toObject()["stations"].toArray().size(), 4);
    QCOMPARE(lines.back()["findings"].toInt(), 2);
    qInfo("CLI: finding at %.3f s, step %.2f g mm at %.1f deg; final disk 2 %.2f +- %.2f g mm at "
          "%.1f deg",
          f["time_s"].toDouble(),
          f["change_g_mm"].toDouble(),
          f["change_angle_deg"].toDouble(),
          disk2["unbalance_g_mm"].toDouble(),
          disk2["std_g_mm"].toDouble(),
          disk2["angle_deg"].toDouble());
  }
};

QTEST_GUILESS_MAIN(LiveCliTrackingTest)
#include "LiveCliTrackingTest.moc"
