/// Reading and writing *.rotor.json: round trips with exact equality of every field, the
/// shipped models, disk mass properties from geometry, bearing tables, the shaft mass, atomic
/// writing. Expected values are hand computations stated beside each check.
#include "model/ModelFile.h"
#include "model/MeasurementReference.h"
#include "model/MemoryBudget.h"

#include "TestSupport.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace rotortwin::model;

namespace
{
/// A rotor that uses every feature of the format: two materials (one given by G with a
/// non-round Poisson ratio), a tapered hollow section, a disk from geometry and one from mass,
/// a constant and a tabulated bearing with cross-coupling and rotational terms, probes,
/// unbalances, the drive, notes and non-default mesh settings.
Rotor everyFeature()
{
  Rotor r;
  r.name = "every feature";
  r.notes = { "first note", "second note with \"quotes\" and unicode: \xC2\xB5m" };
  r.shearCoefficient = 0.886;
  r.maxElementLengthM = 0.015;
  r.materials.push_back({ "steel", 200e9, 200e9 / (2.0 * 1.32), 7850.0 });
  r.materials.push_back({ "aluminium", 70e9, 26.1e9, 2700.0 });
  r.sections.push_back({ 0.1, 0.012, 0.012, 0.0, 0.0, "steel" });
  r.sections.push_back({ 0.3, 0.02, 0.01, 0.006, 0.003, "aluminium" });
  r.sections.push_back({ 0.1 / 3.0, 0.01, 0.01, 0.002, 0.002, "steel" });
  const DiskGeometry g{ 0.025, 0.076, 0.010, "steel" };
  const DiskMassProperties p = diskMassProperties(g, 7850.0);
  r.disks.push_back({ "geometric", 0.15, p.massKg, p.polarInertiaKgM2, p.diametralInertiaKgM2, g });
  r.disks.push_back({ "lumped", 0.3, 0.8, 5.876e-4, 3.355e-4, std::nullopt });
  Bearing constant;
  constant.name = "constant";
  constant.positionM = 0.01;
  constant.coefficients.push_back(
    { 1.1e6, 1e3, -1e3, 9e5, 11.0, 0.5, -0.5, 12.0, 1000.0, 1100.0, 0.1, 0.2 });
  r.bearings.push_back(constant);
  Bearing table;
  table.name = "table";
  table.positionM = 0.4;
  table.speedsRpm = { 0.0, 1000.0, 3000.0 };
  for (int i = 0; i < 3; ++i)
    table.coefficients.push_back(
      { 1e6 * (i + 1), 1e4 * i, -1e4 * i, 2e6, 10.0 + i, 0.0, 0.0, 20.0, 0.0, 0.0, 0.0, 0.0 });
  r.bearings.push_back(table);
  r.probes = { { "X1", 0.05, 45.0 },
               { "Y1", 0.05, 135.0 },
               { "keyphasor-adjacent", 0.4333, -12.5 } };
  r.unbalances = { { "u1", 0.15, 3e-5, 0.0 }, { "", 0.3, 1.5e-5, 247.5 } };
  r.drive = Drive{ 1.5e-4, 5e-6, 100.0, 0.01, 0.0 };
  return r;
}
} // namespace

class ModelFileTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  /// Write then read gives the same rotor, field by field (Rotor::operator== compares every
  /// member with exact double equality), and writing the result again gives identical text.
  void roundTripEveryFeature()
  {
    const Rotor r = everyFeature();
    QVERIFY2(validate(r).empty(), validate(r).empty() ? "" : validate(r).front().message.c_str());
    const std::string text = writeModelJson(r);
    const Rotor back = readModelJson(text, "roundtrip.rotor.json");
    QVERIFY(back.materials == r.materials);
    QVERIFY(back.sections == r.sections);
    QVERIFY(back.disks == r.disks);
    QVERIFY(back.bearings == r.bearings);
    QVERIFY(back.probes == r.probes);
    QVERIFY(back.unbalances == r.unbalances);
    QVERIFY(back.drive == r.drive);
    QVERIFY(back.notes == r.notes);
    QCOMPARE(back.shearCoefficient, r.shearCoefficient);
    QCOMPARE(back.maxElementLengthM, r.maxElementLengthM);
    QVERIFY(back == r);
    QCOMPARE(writeModelJson(back), text);
    // A Poisson ratio that reproduces G exactly is written as such (0.32 stays 0.32).
    QVERIFY(text.find("\"poisson_ratio\": 0.32,") != std::string::npos);
  }

  /// Both shipped models read, validate, and survive write-read unchanged.
  void shippedModelsRoundTrip_data()
  {
    QTest::addColumn<QString>("file");
    QTest::newRow("thesis") << QStringLiteral("rk4-thesis.rotor.json");
    QTest::newRow("two-disk") << QStringLiteral("rk4-two-disk.rotor.json");
    QTest::newRow("two-disk fitted") << QStringLiteral("rk4-two-disk-fitted.rotor.json");
  }
  void shippedModelsRoundTrip()
  {
    QFETCH(QString, file);
    const Rotor r = readModelFile(rotortwin::test::modelPath(file.toStdString()));
    QVERIFY(validate(r).empty());
    QVERIFY(!r.notes.empty());
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string out = dir.filePath(file).toStdString();
    writeModelFile(r, out);
    const Rotor back = readModelFile(out);
    QVERIFY(back == r);
  }

  /// The shipped models hold the numbers their sources state (thesis Table 4.1, 5.7, 5.8; the
  /// two-disk campaign's 560 mm bearing span and 0.800 kg disks). Exact: copied values.
  void shippedModelsStateTheirSources()
  {
    const Rotor thesis = readModelFile(rotortwin::test::modelPath("rk4-thesis.rotor.json"));
    QCOMPARE(thesis.materials.size(), std::size_t(1));
    QCOMPARE(thesis.materials[0].youngsModulusPa, 200e9);
    RT_COMPARE_REL(thesis.materials[0].poissonRatio(), 0.32, 1e-12);
    QCOMPARE(thesis.materials[0].densityKgPerM3, 7850.0);
    QCOMPARE(thesis.sections[0].outerDiameterStartM, 0.010);
    QCOMPARE(thesis.bearings.size(), std::size_t(2));
    for (const auto& b : thesis.bearings)
    {
      const BearingCoefficients c = b.at(1200.0);
      QCOMPARE(c.kxxNPerM, 820520.0);
      QCOMPARE(c.kyyNPerM, 568490.0);
      QCOMPARE(c.cxxNsPerM, 11490.0);
      QCOMPARE(c.cyyNsPerM, 7960.0);
      QCOMPARE(c.kRotXNmPerRad, 1000.0);
      QCOMPARE(c.kRotYNmPerRad, 1000.0);
    }
    QCOMPARE(thesis.probes.size(), std::size_t(6));
    const char* names[] = { "X1", "Y1", "X2", "Y2", "X3", "Y3" };
    for (std::size_t i = 0; i < 6; ++i)
      QCOMPARE(thesis.probes[i].name, std::string(names[i]));
    // Station 2 is mid-span between the bearing centres.
    const double mid = 0.5 * (thesis.bearings[0].positionM + thesis.bearings[1].positionM);
    QVERIFY(std::abs(thesis.probes[2].positionM - mid) < 1e-12);
    QVERIFY(thesis.drive.has_value());

    const Rotor twoDisk = readModelFile(rotortwin::test::modelPath("rk4-two-disk.rotor.json"));
    QCOMPARE(twoDisk.disks.size(), std::size_t(2));
    for (const auto& d : twoDisk.disks)
      QCOMPARE(d.massKg, 0.800);
    QVERIFY(std::abs(std::abs(twoDisk.bearings[1].positionM - twoDisk.bearings[0].positionM) -
                     0.560) < 1e-12);
    QCOMPARE(twoDisk.probes.size(), std::size_t(4));
  }

  /// The measurements a model file names survive write-read exactly, beside the rotor; a file
  /// without them reads none, and the rotor written with them reads as without.
  void measurementReferencesRoundTrip()
  {
    const Rotor r = everyFeature();
    const std::vector<MeasurementReference> m = {
      { "run-up", "data/run up.csv", "rk4-campaign-runup", "", { { "X1", 1.21185e-6, 79.1738 } } },
      { "", "/abs/dwell.csv", "", "BASE/", {} }
    };
    const std::string text = writeModelJson(r, m);
    QVERIFY(readMeasurementReferencesJson(text, "m.rotor.json") == m);
    QVERIFY(readModelJson(text, "m.rotor.json") == r);
    QVERIFY(readMeasurementReferencesJson(writeModelJson(r), "m.rotor.json").empty());
    QCOMPARE(writeModelJson(r, {}), writeModelJson(r));
  }

  /// A measurement reference names its table; a runout belongs to one of the model's probes
  /// and has an amplitude >= 0; unknown keys are refused like everywhere in the format.
  void measurementReferencesAreChecked_data()
  {
    QTest::addColumn<QString>("entry");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("says");
    QTest::newRow("no table") << QStringLiteral(R"({ "name": "x" })")
                              << QStringLiteral("/measurements/0/vectors")
                              << QStringLiteral("missing");
    QTest::newRow("empty table") << QStringLiteral(R"({ "vectors": "" })")
                                 << QStringLiteral("/measurements/0/vectors")
                                 << QStringLiteral("must name a vector table file");
    QTest::newRow("unknown probe")
      << QStringLiteral(
           R"({ "vectors": "a.csv", "runout_1x": [ { "probe": "Z9", "amplitude_m": 1e-6, "phase_lag_deg": 0 } ] })")
      << QStringLiteral("/measurements/0/runout_1x/0/probe")
      << QStringLiteral("'Z9' is no probe of this model");
    QTest::newRow("negative runout")
      << QStringLiteral(
           R"({ "vectors": "a.csv", "runout_1x": [ { "probe": "X1", "amplitude_m": -1e-6, "phase_lag_deg": 0 } ] })")
      << QStringLiteral("/measurements/0/runout_1x/0/amplitude_m")
      << QStringLiteral("must not be negative");
    QTest::newRow("misspelt key") << QStringLiteral(R"({ "vectors": "a.csv", "run_prefx": "B" })")
                                  << QStringLiteral("/measurements/0/run_prefx")
                                  << QStringLiteral("unknown key");
  }
  void measurementReferencesAreChecked()
  {
    QFETCH(QString, entry);
    QFETCH(QString, path);
    QFETCH(QString, says);
    const std::string text = R"({ "format": "rotortwin-model", "version": 1, "name": "m",
      "materials": [ { "name": "steel", "youngs_modulus_pa": 2e11, "poisson_ratio": 0.3,
                       "density_kg_per_m3": 7850 } ],
      "sections": [ { "length_m": 0.5, "outer_diameter_m": 0.01, "material": "steel" } ],
      "probes": [ { "name": "X1", "position_m": 0.1, "angle_deg": 45 } ],
      "measurements": [ )" + entry.toStdString() +
                             " ] }";
    try
    {
      readModelJson(text, "m.rotor.json");
      QFAIL("accepted");
    }
    catch (const ModelError& e)
    {
      const QString what = QString::fromStdString(e.what());
      QVERIFY2(what.contains(path) && what.contains(says), qPrintable(what));
    }
  }

  /// Disk from geometry, steel 7850 kg/m3, width 25 mm, outer 76 mm, bore 10 mm. By hand:
  /// m  = 7850 pi 0.025 (0.076^2 - 0.010^2) / 4 = 7850 pi 0.025 0.005676 / 4 = 0.874867 kg;
  /// Ip = m (0.076^2 + 0.010^2) / 8 = 0.874867 0.005876 / 8 = 6.42590e-4 kg m2;
  /// Id = Ip / 2 + m 0.025^2 / 12 = 3.21295e-4 + 4.55660e-5 = 3.66861e-4 kg m2.
  /// Tolerance 1e-5 relative (the hand values carry 6 digits).
  void diskFromGeometry()
  {
    const DiskMassProperties p = diskMassProperties({ 0.025, 0.076, 0.010, "steel" }, 7850.0);
    RT_COMPARE_REL(p.massKg, 0.874867, 1e-5);
    RT_COMPARE_REL(p.polarInertiaKgM2, 6.42590e-4, 1e-5);
    RT_COMPARE_REL(p.diametralInertiaKgM2, 3.66861e-4, 1e-5);

    const std::string json = R"({"format": "rotortwin-model", "version": 1, "name": "g",
      "materials": [{"name": "steel", "youngs_modulus_pa": 2e11, "poisson_ratio": 0.3,
                     "density_kg_per_m3": 7850}],
      "sections": [{"length_m": 0.5, "outer_diameter_m": 0.01, "material": "steel"}],
      "disks": [{"name": "d", "position_m": 0.25, "geometry": {"width_m": 0.025,
                 "outer_diameter_m": 0.076, "bore_diameter_m": 0.010, "material": "steel"}}]})";
    const Rotor r = readModelJson(json);
    RT_COMPARE_REL(r.disks[0].massKg, 0.874867, 1e-5);
    RT_COMPARE_REL(r.disks[0].polarInertiaKgM2, 6.42590e-4, 1e-5);
    RT_COMPARE_REL(r.disks[0].diametralInertiaKgM2, 3.66861e-4, 1e-5);
    QVERIFY(r.disks[0].geometry.has_value());
  }

  /// Tabulated bearing: kxx 1e6, 2e6, 4e6 N/m at 0, 1000, 3000 rpm, kyy one number for all
  /// speeds. Linear interpolation by hand: 500 rpm -> 1.5e6; 2000 rpm -> 3e6; held at the end
  /// values outside the table. Exact up to rounding (1e-12 relative).
  void bearingTableInterpolation()
  {
    const std::string json = R"({"format": "rotortwin-model", "version": 1, "name": "t",
      "materials": [{"name": "steel", "youngs_modulus_pa": 2e11, "poisson_ratio": 0.3,
                     "density_kg_per_m3": 7850}],
      "sections": [{"length_m": 0.5, "outer_diameter_m": 0.01, "material": "steel"}],
      "bearings": [{"name": "b", "position_m": 0.0, "speeds_rpm": [0, 1000, 3000],
                    "kxx_n_per_m": [1e6, 2e6, 4e6], "kyy_n_per_m": 7e5,
                    "cxy_n_s_per_m": [0, -10, -30]}]})";
    const Rotor r = readModelJson(json);
    const Bearing& b = r.bearings[0];
    QCOMPARE(b.coefficients.size(), std::size_t(3));
    RT_COMPARE_REL(b.at(500.0).kxxNPerM, 1.5e6, 1e-12);
    RT_COMPARE_REL(b.at(2000.0).kxxNPerM, 3e6, 1e-12);
    RT_COMPARE_REL(b.at(2000.0).cxyNsPerM, -20.0, 1e-12);
    QCOMPARE(b.at(-100.0).kxxNPerM, 1e6);
    QCOMPARE(b.at(9000.0).kxxNPerM, 4e6);
    for (double s : { 0.0, 700.0, 3000.0, 5000.0 })
      QCOMPARE(b.at(s).kyyNPerM, 7e5);
    // The constant column is written back as one number, the others as arrays.
    const std::string text = writeModelJson(r);
    QVERIFY(text.find("\"kyy_n_per_m\": 700000.0") != std::string::npos);
    QVERIFY(readModelJson(text) == r);
  }

  /// Shaft mass, exact frustum volumes. Section 1: 0.3 m of 10 mm solid steel:
  /// 7850 pi/4 0.01^2 0.3 = 0.184961 kg. Section 2: 0.2 m, outer 20 -> 10 mm, bore 4 -> 2 mm:
  /// 7850 (pi/4) 0.2 [(0.02^2 + 0.02 0.01 + 0.01^2)/3 - (0.004^2 + 0.004 0.002 + 0.002^2)/3]
  /// = 0.276209 kg. Tolerance 1e-5 relative (6-digit hand values).
  void shaftMass()
  {
    Rotor r;
    r.materials.push_back({ "steel", 200e9, 76e9, 7850.0 });
    r.sections.push_back({ 0.3, 0.01, 0.01, 0.0, 0.0, "steel" });
    r.sections.push_back({ 0.2, 0.02, 0.01, 0.004, 0.002, "steel" });
    RT_COMPARE_REL(shaftMassKg(r), 0.184961 + 0.276209, 1e-5);
  }

  /// Writing replaces the file atomically; a failed write throws naming the file and leaves no
  /// temporary file; the previous contents survive an unwritable model (NaN).
  void atomicWrite()
  {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath("m.rotor.json").toStdString();
    Rotor r = everyFeature();
    writeModelFile(r, path);
    r.name = "renamed";
    writeModelFile(r, path);
    QCOMPARE(readModelFile(path).name, std::string("renamed"));

    Rotor broken = r;
    broken.disks[1].massKg = std::nan("");
    try
    {
      writeModelFile(broken, path);
      QFAIL("expected an error for NaN");
    }
    catch (const std::runtime_error& e)
    {
      QVERIFY2(std::string(e.what()).find("/disks/1/mass_kg") != std::string::npos, e.what());
    }
    QCOMPARE(readModelFile(path).name, std::string("renamed"));

    const std::string missingDir = dir.filePath("no/such/dir/m.rotor.json").toStdString();
    try
    {
      writeModelFile(r, missingDir);
      QFAIL("expected an error for a missing directory");
    }
    catch (const std::runtime_error& e)
    {
      QVERIFY2(std::string(e.what()).find(missingDir) != std::string::npos, e.what());
    }
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path().toStdString()))
    {
      ++files;
      QVERIFY2(entry.path().filename() == "m.rotor.json", entry.path().c_str());
    }
    QCOMPARE(files, std::size_t(1));
  }

  /// Found by hand-made bad inputs: a folder given as a model read as "malformed JSON".
  void folderIsNotAModel()
  {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    try
    {
      readModelFile(dir.path().toStdString());
      QFAIL("expected ModelError");
    }
    catch (const ModelError& e)
    {
      const std::string what = e.what();
      QVERIFY2(what.find("is a folder, not a model file") != std::string::npos, e.what());
      QVERIFY2(what.find("malformed") == std::string::npos, e.what());
      QCOMPARE(e.fileName(), dir.path().toStdString());
    }
  }

  /// Issue 13: a model file was read whole whatever its size. One whose text and tree would
  /// take more than half of the machine's memory (kModelReadBytesPerFileByte per byte) is now
  /// refused from its size, before a byte is read, naming the file and its size. The file is
  /// sparse (resize_file): the size of the machine's memory costs no disk. The same file cut to
  /// 64 KB is read (and fails as the malformed JSON it is, not for its size).
  void modelTooLargeForTheMachineIsRefusedBeforeReading()
  {
    const double memory = physicalMemoryBytes();
    QVERIFY(memory > 0.0);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath(QStringLiteral("huge.rotor.json")).toStdString();
    {
      std::ofstream out(path);
      out << "{";
    }
    const auto tooLarge =
      static_cast<std::uintmax_t>(0.5 * memory / kModelReadBytesPerFileByte) + 4096;
    std::filesystem::resize_file(path, tooLarge);
    try
    {
      readModelFile(path);
      QFAIL("expected ModelError");
    }
    catch (const ModelError& e)
    {
      const std::string what = e.what();
      QCOMPARE(e.fileName(), path);
      QVERIFY2(what.find("the file is " + memoryText(double(tooLarge))) != std::string::npos,
               e.what());
      QVERIFY2(what.find("of memory") != std::string::npos, e.what());
    }
    std::filesystem::resize_file(path, 64 * 1024); // small: read, then refused as malformed
    try
    {
      readModelFile(path);
      QFAIL("expected ModelError");
    }
    catch (const ModelError& e)
    {
      QVERIFY2(std::string(e.what()).find("the file is") == std::string::npos, e.what());
    }
  }

  /// A missing file is a ModelError naming the file.
  void missingFile()
  {
    try
    {
      readModelFile("/nonexistent/x.rotor.json");
      QFAIL("expected ModelError");
    }
    catch (const ModelError& e)
    {
      QVERIFY2(std::string(e.what()).find("/nonexistent/x.rotor.json") != std::string::npos,
               e.what());
      QCOMPARE(e.fileName(), std::string("/nonexistent/x.rotor.json"));
    }
  }
};

QTEST_APPLESS_MAIN(ModelFileTest)
#include "ModelFileTest.moc"
