/// The identification of known unbalances on the real RK 4 campaign
/// (tests/data/real/rk4-unbalance-campaign/features-train.csv, M. Nouioua, KFUPM, MIT), regenerated
/// from the shared file by `rotortwin-cli balance-campaign` as docs/balancing.md shows it, and
/// `rotortwin-cli balance` on it.
///
/// Expected figures: the summary table of docs/balancing.md (made by the same command). Their
/// tolerance is their repeatability: three standard deviations of each figure over 20 bootstrap
/// resamplings of the repeated acquisitions (the command's own repeatability table, seed 12), at
/// least the rounding of the printed figure. The author's published ICM scores (campaign README:
/// RMSE 8.81 g mm, MAE 6.46 g mm, phase error 22.9 deg, R2 0.623) are the bar the trained
/// methods are asserted to clear.
#include "CliRun.h"
#include "TestSupport.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>

using namespace rotortwin;

namespace
{
const QString kCli = QStringLiteral(ROTORTWIN_CLI);

QString features()
{
  return QString::fromStdString(test::dataPath("real/rk4-unbalance-campaign/features-train.csv"));
}
QString fittedModel()
{
  return QString::fromStdString(test::modelPath("rk4-two-disk-fitted.rotor.json"));
}

struct Expected
{
  const char* method;
  double rmse, mae, magnitudeRmse, phase, r2;
};
// docs/balancing.md, summary table.
const Expected kExpected[] = {
  { "icm", 6.19, 4.43, 4.46, 7.5, 0.947 },
  { "model", 64.29, 46.16, 44.22, 70.1, -4.660 },
  { "hybrid", 6.18, 4.42, 4.46, 7.5, 0.948 },
};
} // namespace

class BalancingCampaignTest : public QObject
{
  Q_OBJECT

private slots:
  void summaryTableRegenerated()
  {
    const auto r = test::runCli(
      kCli, { "balance-campaign", features(), fittedModel(), "--json", "--repeatability", "20" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto j = nlohmann::json::parse(r.out.toStdString());
    QCOMPARE(j["frame"]["angle_sense"].get<std::string>(), std::string("against rotation"));
    for (const auto& e : kExpected)
    {
      nlohmann::json s, sd;
      for (const auto& x : j["summary"])
        if (x["method"] == e.method)
          s = x;
      for (const auto& x : j["repeatability_std"])
        if (x["method"] == e.method)
          sd = x;
      QVERIFY(!s.is_null() && !sd.is_null());
      const auto check = [&](const char* key, double expected, double printedStep)
      {
        const double got = s[key].get<double>();
        const double tol = std::max(3.0 * sd[key].get<double>(), printedStep / 2 + 1e-12);
        QVERIFY2(std::abs(got - expected) <= tol,
                 qPrintable(QString("%1 %2 = %3, expected %4 within %5 (3 sigma of repeatability)")
                              .arg(e.method)
                              .arg(key)
                              .arg(got)
                              .arg(expected)
                              .arg(tol)));
      };
      check("rmse_g_mm", e.rmse, 0.01);
      check("mae_g_mm", e.mae, 0.01);
      check("magnitude_rmse_g_mm", e.magnitudeRmse, 0.01);
      check("phase_error_deg", e.phase, 0.1);
      check("r2", e.r2, 0.001);
      QCOMPARE(s["points"].get<int>(), 99);
    }
    // The trained methods beat the author's published ICM on every figure (README).
    for (const char* m : { "icm", "hybrid" })
      for (const auto& x : j["summary"])
        if (x["method"] == m)
        {
          QVERIFY(x["rmse_g_mm"].get<double>() < 8.81);
          QVERIFY(x["mae_g_mm"].get<double>() < 6.46);
          QVERIFY(x["phase_error_deg"].get<double>() < 22.9);
          QVERIFY(x["r2"].get<double>() > 0.623);
        }
  }

  void balanceOneCondition()
  {
    // B031: 24 g mm at 90 deg on both disks (campaign truth). The shipped calibration's default
    // method; the JSON names what the issue asks for.
    const auto r =
      test::runCli(kCli, { "balance", fittedModel(), features(), "--run", "B031/", "--json" });
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const auto j = nlohmann::json::parse(r.out.toStdString());
    QCOMPARE(j["planes"].size(), std::size_t(2));
    for (const auto& p : j["planes"])
    {
      for (const char* k : { "name",
                             "unbalance_g_mm",
                             "unbalance_angle_deg",
                             "unbalance_g_mm_std",
                             "unbalance_angle_deg_std",
                             "correction" })
        QVERIFY2(p.contains(k), k);
      QVERIFY(p["correction"]["holes"].size() >= 1);
      for (const auto& h : p["correction"]["holes"])
        QVERIFY(h.contains("angle_deg") && h.contains("mass_g"));
      // Within the ICM's campaign RMSE (about 6 g mm, table above) times 2.5 of the truth.
      const double err = std::abs(std::polar(p["unbalance_g_mm"].get<double>(),
                                             p["unbalance_angle_deg"].get<double>() * M_PI / 180) -
                                  std::polar(24.0, M_PI / 2));
      QVERIFY2(err < 15.0, qPrintable(QString::number(err)));
    }
    QVERIFY(j["iso_21940_11"]["grade_after_mm_s"].get<double>() <
            j["iso_21940_11"]["grade_before_mm_s"].get<double>());
    QCOMPARE(j["predicted"].size(), std::size_t(8));
  }

  void badInputIsNamed()
  {
    auto r = test::runCli(kCli, { "balance", fittedModel(), features(), "--planes", "disk 9" });
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("disk 9") && r.err.contains("disk 1"), r.err.constData());
    r = test::runCli(kCli, { "balance", fittedModel(), features(), "--method", "magic" });
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("magic"));
    r = test::runCli(kCli, { "balance", fittedModel(), features(), "--run", "NOPE" });
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("NOPE"));
  }
};

QTEST_GUILESS_MAIN(BalancingCampaignTest)
#include "BalancingCampaignTest.moc"
