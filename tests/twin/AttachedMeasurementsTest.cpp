/// The measurements a model names (twin/AttachedMeasurements.h) on the shipped fitted model
/// models/rk4-two-disk-fitted.rotor.json, which names copies of the RK 4 campaign's run-up and
/// feature tables (M. Nouioua, KFUPM, MIT; models/rk4-unbalance-campaign/).
///
/// Expected numbers from the campaign, none written here: runup_bode.csv has 6921 rows
/// (README) with a raw per-revolution peak of 20.56 um at 1665 rpm (README; tolerance 0.01 um,
/// its last digit); the base state's dwell speeds ~1005 and ~1206 rpm (README; 1 %); the
/// author's orbit descriptors of the base state (features-train.csv plane*_smajor, _sminor:
/// |F| +- |B| of the 1X pair per acquisition, mil), which the ellipse from the vector mean over
/// the three acquisitions must match within 0.5 % of the semi-major axis (the acquisitions
/// differ by less than 1 %, so the semi-axes of their mean and the mean of their semi-axes
/// differ by less than that). Errors name the model file, the field and the table.
#include "TestSupport.h"

#include "model/MeasurementReference.h"
#include "model/ModelFile.h"
#include "twin/AttachedMeasurements.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace rotortwin;

namespace
{
constexpr double kMilM = 25.4e-6;

const std::string kFitted = rotortwin::test::modelPath("rk4-two-disk-fitted.rotor.json");

/// The author's mean semi-axes [m] of the base state by (plane, speed id).
std::map<std::pair<int, std::string>, std::pair<double, double>> authorsEllipses()
{
  std::ifstream in(rotortwin::test::dataPath("real/rk4-unbalance-campaign/features-train.csv"));
  std::string line;
  std::getline(in, line);
  auto split = [](const std::string& s)
  {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string f;
    while (std::getline(ss, f, ','))
      out.push_back(f);
    return out;
  };
  const auto header = split(line);
  auto col = [&](const std::string& n)
  { return static_cast<std::size_t>(std::find(header.begin(), header.end(), n) - header.begin()); };
  std::map<std::pair<int, std::string>, std::pair<double, double>> mean;
  std::map<std::pair<int, std::string>, int> n;
  while (std::getline(in, line))
  {
    const auto f = split(line);
    if (f.size() < header.size() || f[col("condition_id")] != "BASE")
      continue;
    for (int plane : { 1, 2 })
    {
      const std::string p = "plane" + std::to_string(plane);
      const auto key = std::pair{ plane, f[col("speed_id")] };
      mean[key].first += std::stod(f[col(p + "_smajor")]) * kMilM;
      mean[key].second += std::stod(f[col(p + "_sminor")]) * kMilM;
      ++n[key];
    }
  }
  for (auto& [k, v] : mean)
  {
    v.first /= n[k];
    v.second /= n[k];
  }
  return mean;
}

std::string errorOf(const model::MeasurementReference& m,
                    std::size_t i,
                    const std::string& modelFile)
{
  try
  {
    twin::readAttachedMeasurement(m, i, modelFile);
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  return {};
}
} // namespace

class AttachedMeasurementsTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void pathsAreRelativeToTheModelFile()
  {
    QCOMPARE(twin::resolveBesideModel("/a/b/m.rotor.json", "d/t.csv"), std::string("/a/b/d/t.csv"));
    QCOMPARE(twin::resolveBesideModel("/a/b/m.rotor.json", "../t.csv"), std::string("/a/t.csv"));
    QCOMPARE(twin::resolveBesideModel("/a/b/m.rotor.json", "/x/t.csv"), std::string("/x/t.csv"));
  }

  void theRunUpIsTheCampaigns()
  {
    const model::Rotor r = model::readModelFile(kFitted);
    const auto refs = model::readMeasurementReferences(kFitted);
    QCOMPARE(refs.size(), std::size_t(2));
    const twin::AttachedTable t = twin::readAttachedMeasurement(refs[0], 0, kFitted);
    QCOMPARE(t.table.vectors.size(), std::size_t(6921));
    const auto curves = twin::runUpCurves(t.table);
    QCOMPARE(curves.size(), std::size_t(1));
    const twin::RunUpCurve& c = curves[0];
    QCOMPARE(c.probe, std::string("X1"));
    QCOMPARE(c.vectorsRead, std::size_t(6921));
    // The top-speed dwell (6085 rows above 4900 rpm, README) folds into 2 rpm bins.
    QVERIFY2(c.speedRpm.size() < 1000, qPrintable(QString::number(c.speedRpm.size())));
    QVERIFY(std::is_sorted(c.speedRpm.begin(), c.speedRpm.end()));
    std::size_t top = 0;
    for (std::size_t k = 0; k < c.speedRpm.size(); ++k)
      if (c.speedRpm[k] < 2600 && std::abs(c.phasorM[k]) > std::abs(c.phasorM[top]))
        top = k;
    qInfo("peak %.3f um at %.1f rpm", std::abs(c.phasorM[top]) * 1e6, c.speedRpm[top]);
    QVERIFY(std::abs(std::abs(c.phasorM[top]) * 1e6 - 20.56) < 0.01);
    QVERIFY(std::abs(c.speedRpm[top] - 1665) < 1.0);
    // The fitted runout of plane 1 X comes with the table (RunUpFit: 1.21 um).
    QCOMPARE(t.reference.runout1x.size(), std::size_t(1));
    RT_COMPARE_REL(std::abs(twin::runoutPhasorM(t.reference.runout1x[0])), 1.21185e-6, 1e-12);
    // A run-up gives no dwell orbit (one probe only, and far more than 8 speeds).
    QVERIFY(twin::dwellOrbits(t.table, r).empty());
  }

  void baseStateOrbitsAreTheAuthorsEllipses()
  {
    const model::Rotor r = model::readModelFile(kFitted);
    const auto refs = model::readMeasurementReferences(kFitted);
    const twin::AttachedTable t = twin::readAttachedMeasurement(refs[1], 1, kFitted);
    QCOMPARE(t.table.vectors.size(), std::size_t(6 * 4)); // 3 acquisitions x 2 speeds x 4 probes
    QVERIFY(twin::runUpCurves(t.table).empty());
    const auto orbits = twin::dwellOrbits(t.table, r);
    QCOMPARE(orbits.size(), std::size_t(4));
    const auto authors = authorsEllipses();
    for (const auto& o : orbits)
    {
      QCOMPARE(o.acquisitions, std::size_t(3));
      const bool n2 = o.speedRpm > 1100;
      QVERIFY(std::abs(o.speedRpm - (n2 ? 1206.0 : 1005.0)) < 0.01 * o.speedRpm);
      const int plane = o.first == "X1" ? 1 : 2;
      // Semi-axes of x = Re(X e^{it}), y = Re(Y e^{it}): |F| +- |B|, F = (X - iY)/2,
      // B = (X + iY)/2 (forward and backward circles; the sizes do not depend on the sign).
      const std::complex<double> i(0, 1);
      const double f = std::abs(0.5 * (o.xM - i * o.yM)), b = std::abs(0.5 * (o.xM + i * o.yM));
      const auto [major, minor] = authors.at({ plane, n2 ? "N2" : "N1" });
      qInfo("%s/%s at %.1f rpm: %.3f / %.3f um, author %.3f / %.3f um",
            o.first.c_str(),
            o.second.c_str(),
            o.speedRpm,
            (f + b) * 1e6,
            std::abs(f - b) * 1e6,
            major * 1e6,
            minor * 1e6);
      QVERIFY(std::abs(f + b - major) < 0.005 * major);
      QVERIFY(std::abs(std::abs(f - b) - minor) < 0.005 * major);
    }
  }

  void problemsNameTheModelTheFieldAndTheFile()
  {
    auto refs = model::readMeasurementReferences(kFitted);
    QTemporaryDir dir;
    const std::string moved = dir.filePath("moved.rotor.json").toStdString();
    const std::string e = errorOf(refs[0], 0, moved);
    QVERIFY2(e.find(moved) != std::string::npos, e.c_str());
    QVERIFY2(e.find("measurements/0: vectors") != std::string::npos, e.c_str());
    QVERIFY2(e.find(dir.filePath("rk4-unbalance-campaign/runup_bode.csv").toStdString()) !=
               std::string::npos,
             e.c_str());
    refs[1].runPrefix = "NOSUCH/";
    const std::string p = errorOf(refs[1], 1, kFitted);
    QVERIFY2(p.find("run_prefix") != std::string::npos && p.find("NOSUCH/") != std::string::npos,
             p.c_str());
    refs[1].mapping = "no-such-mapping";
    const std::string m = errorOf(refs[1], 1, kFitted);
    QVERIFY2(m.find("mapping") != std::string::npos &&
               m.find("no-such-mapping") != std::string::npos,
             m.c_str());
  }
};

QTEST_APPLESS_MAIN(AttachedMeasurementsTest)
#include "AttachedMeasurementsTest.moc"
