/// Every validation rule of the model format: each row of validationRules_data() applies a JSON
/// Patch (RFC 6902) that breaks one field of a valid model and names the JSON path and a
/// fragment of the message the error must contain, as "FILE: /json/path: message".
#include "model/JsonErrorText.h"
#include "model/Mesh.h"
#include "model/MeshLimits.h"
#include "model/ModelFile.h"

#include <nlohmann/json.hpp>

#include <QtTest>

#include <chrono>
#include <cmath>
#include <string>

using namespace rotortwin::model;

namespace
{
/// A valid model, shaft 0.72 m long in two sections.
const char* kBase = R"({
  "format": "rotortwin-model", "version": 1, "name": "base",
  "notes": ["valid base model of ValidationTest"],
  "materials": [{"name": "steel", "youngs_modulus_pa": 2e11, "poisson_ratio": 0.3,
                 "density_kg_per_m3": 7850}],
  "sections": [{"length_m": 0.4, "outer_diameter_m": 0.01, "material": "steel"},
               {"length_m": 0.32, "outer_diameter_m": 0.01, "material": "steel"}],
  "disks": [{"name": "d", "position_m": 0.36, "mass_kg": 0.8, "polar_inertia_kg_m2": 5.9e-4,
             "diametral_inertia_kg_m2": 3.4e-4}],
  "bearings": [{"name": "a", "position_m": 0.02, "kxx_n_per_m": 1e6, "kyy_n_per_m": 1e6},
               {"name": "b", "position_m": 0.7, "kxx_n_per_m": 1e6, "kyy_n_per_m": 1e6}],
  "probes": [{"name": "X1", "position_m": 0.3, "angle_deg": 45},
             {"name": "Y1", "position_m": 0.3, "angle_deg": 135}],
  "unbalances": [{"name": "u", "position_m": 0.36, "magnitude_kg_m": 3e-5, "phase_deg": 0}],
  "drive": {"motor_inertia_kg_m2": 1.5e-4, "coupling_inertia_kg_m2": 5e-6,
            "coupling_stiffness_n_m_per_rad": 100, "coupling_damping_n_m_s_per_rad": 0.01,
            "coupling_position_m": 0}
})";

const char* kFile = "bad.rotor.json";

/// The message of the ModelError thrown by reading `text`, or "" if it reads.
std::string errorOf(const std::string& text)
{
  try
  {
    readModelJson(text, kFile);
  }
  catch (const ModelError& e)
  {
    return e.what();
  }
  return {};
}
} // namespace

class ValidationTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void baseModelIsValid()
  {
    const Rotor r = readModelJson(kBase, kFile);
    QCOMPARE(r.shaftLengthM(), 0.72);
    QVERIFY(validate(r).empty());
  }

  void validationRules_data()
  {
    QTest::addColumn<QString>("patch");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("message");
    auto row = [](const char* name, const char* patch, const char* path, const char* message)
    {
      QTest::newRow(name) << QString::fromUtf8(patch) << QString::fromUtf8(path)
                          << QString::fromUtf8(message);
    };
    // Format and version.
    row("wrong format",
        R"([{"op":"replace","path":"/format","value":"other"}])",
        "/format",
        "expected \"rotortwin-model\"");
    row("missing format", R"([{"op":"remove","path":"/format"}])", "/format", "missing");
    row("wrong version",
        R"([{"op":"replace","path":"/version","value":2}])",
        "/version",
        "not supported");
    // Missing fields and wrong types.
    row("missing materials", R"([{"op":"remove","path":"/materials"}])", "/materials", "missing");
    row("missing length",
        R"([{"op":"remove","path":"/sections/0/length_m"}])",
        "/sections/0/length_m",
        "missing");
    row("missing probe name",
        R"([{"op":"remove","path":"/probes/1/name"}])",
        "/probes/1/name",
        "missing");
    row("string for number",
        R"([{"op":"replace","path":"/disks/0/mass_kg","value":"heavy"}])",
        "/disks/0/mass_kg",
        "must be a number, not string");
    row("number for string",
        R"([{"op":"replace","path":"/sections/1/material","value":3}])",
        "/sections/1/material",
        "must be a string");
    row("object expected",
        R"([{"op":"replace","path":"/disks/0","value":[1]}])",
        "/disks/0",
        "must be an object");
    row("array expected",
        R"([{"op":"replace","path":"/probes","value":{}}])",
        "/probes",
        "must be an array");
    row("note not a string",
        R"([{"op":"add","path":"/notes/-","value":1}])",
        "/notes/1",
        "must be a string");
    row("null number",
        R"([{"op":"replace","path":"/drive/coupling_position_m","value":null}])",
        "/drive/coupling_position_m",
        "must be a number, not null");
    // Unknown keys are rejected.
    row("unknown top-level key",
        R"([{"op":"add","path":"/rpm","value":1}])",
        "/rpm",
        "unknown key 'rpm'");
    row("misspelt key",
        R"([{"op":"add","path":"/bearings/0/kxx_n_per_mm","value":1}])",
        "/bearings/0/kxx_n_per_mm",
        "unknown key");
    row("unknown disk key",
        R"([{"op":"add","path":"/disks/0/colour","value":"red"}])",
        "/disks/0/colour",
        "unknown key 'colour'");
    // Lengths, diameters, masses, densities, moduli.
    row("zero length",
        R"([{"op":"replace","path":"/sections/0/length_m","value":0}])",
        "/sections/0/length_m",
        "greater than zero");
    row("negative length",
        R"([{"op":"replace","path":"/sections/1/length_m","value":-0.1}])",
        "/sections/1/length_m",
        "greater than zero");
    row("no sections",
        R"([{"op":"replace","path":"/sections","value":[]}])",
        "/sections",
        "at least one section");
    row("zero diameter",
        R"([{"op":"replace","path":"/sections/0/outer_diameter_m","value":0}])",
        "/sections/0/outer_diameter_m",
        "greater than zero");
    row("negative inner",
        R"([{"op":"add","path":"/sections/0/inner_diameter_m","value":-0.001}])",
        "/sections/0/inner_diameter_m",
        "must not be negative");
    row("inner equals outer",
        R"([{"op":"add","path":"/sections/0/inner_diameter_m","value":0.01}])",
        "/sections/0/inner_diameter_m",
        "smaller than the outer diameter");
    row("taper inner above outer at end",
        R"([{"op":"remove","path":"/sections/1/outer_diameter_m"},
            {"op":"add","path":"/sections/1/outer_diameter_start_m","value":0.02},
            {"op":"add","path":"/sections/1/outer_diameter_end_m","value":0.01},
            {"op":"add","path":"/sections/1/inner_diameter_start_m","value":0.012},
            {"op":"add","path":"/sections/1/inner_diameter_end_m","value":0.012}])",
        "/sections/1/inner_diameter_end_m",
        "smaller than the outer diameter");
    row("taper half given",
        R"([{"op":"add","path":"/sections/1/outer_diameter_start_m",
                                 "value":0.02}])",
        "/sections/1/outer_diameter_start_m",
        "give either outer_diameter_m or");
    row("zero mass",
        R"([{"op":"replace","path":"/disks/0/mass_kg","value":0}])",
        "/disks/0/mass_kg",
        "0 kg must be greater than zero");
    row("negative inertia",
        R"([{"op":"replace","path":"/disks/0/diametral_inertia_kg_m2","value":-1e-4}])",
        "/disks/0/diametral_inertia_kg_m2",
        "must not be negative");
    row("Ip above 2 Id",
        R"([{"op":"replace","path":"/disks/0/polar_inertia_kg_m2","value":1e-3}])",
        "/disks/0/polar_inertia_kg_m2",
        "exceeds twice the diametral inertia");
    row("negative density",
        R"([{"op":"replace","path":"/materials/0/density_kg_per_m3","value":-7850}])",
        "/materials/0/density_kg_per_m3",
        "greater than zero");
    row("zero modulus",
        R"([{"op":"replace","path":"/materials/0/youngs_modulus_pa","value":0}])",
        "/materials/0/youngs_modulus_pa",
        "greater than zero");
    row("poisson out of range",
        R"([{"op":"replace","path":"/materials/0/poisson_ratio","value":0.6}])",
        "/materials/0/poisson_ratio",
        "outside -1 < nu < 0.5");
    row("G and poisson",
        R"([{"op":"add","path":"/materials/0/shear_modulus_pa","value":8e10}])",
        "/materials/0/poisson_ratio",
        "not both");
    row("neither G nor poisson",
        R"([{"op":"remove","path":"/materials/0/poisson_ratio"}])",
        "/materials/0/poisson_ratio",
        "missing");
    row("negative shear modulus",
        R"([{"op":"remove","path":"/materials/0/poisson_ratio"},
            {"op":"add","path":"/materials/0/shear_modulus_pa","value":-8e10}])",
        "/materials/0/shear_modulus_pa",
        "greater than zero");
    row("duplicate material",
        R"([{"op":"add","path":"/materials/-","value":{"name":"steel","youngs_modulus_pa":1e11,
             "poisson_ratio":0.3,"density_kg_per_m3":7000}}])",
        "/materials/1/name",
        "duplicate material name 'steel'");
    row("unknown material",
        R"([{"op":"replace","path":"/sections/1/material","value":"brass"}])",
        "/sections/1/material",
        "unknown material 'brass' (defined: steel)");
    // Disk geometry.
    row("geometry and mass",
        R"([{"op":"add","path":"/disks/0/geometry","value":{"width_m":0.025,
             "outer_diameter_m":0.076,"material":"steel"}}])",
        "/disks/0/mass_kg",
        "not both");
    row("geometry bore too large",
        R"([{"op":"replace","path":"/disks/0","value":{"name":"g","position_m":0.2,
             "geometry":{"width_m":0.025,"outer_diameter_m":0.076,"bore_diameter_m":0.08,
             "material":"steel"}}}])",
        "/disks/0/geometry/bore_diameter_m",
        "smaller than the outer diameter");
    row("geometry unknown material",
        R"([{"op":"replace","path":"/disks/0","value":{"name":"g","position_m":0.2,
             "geometry":{"width_m":0.025,"outer_diameter_m":0.076,"material":"lead"}}}])",
        "/disks/0/geometry/material",
        "unknown material 'lead'");
    row("geometry zero width",
        R"([{"op":"replace","path":"/disks/0","value":{"name":"g","position_m":0.2,
             "geometry":{"width_m":0,"outer_diameter_m":0.076,"material":"steel"}}}])",
        "/disks/0/geometry/width_m",
        "greater than zero");
    // Positions outside the shaft.
    row("bearing outside",
        R"([{"op":"replace","path":"/bearings/1/position_m","value":0.9}])",
        "/bearings/1/position_m",
        "0.9 m is outside the shaft (0 .. 0.72 m)");
    row("disk before start",
        R"([{"op":"replace","path":"/disks/0/position_m","value":-0.01}])",
        "/disks/0/position_m",
        "outside the shaft");
    row("probe outside",
        R"([{"op":"replace","path":"/probes/0/position_m","value":0.73}])",
        "/probes/0/position_m",
        "outside the shaft");
    row("unbalance outside",
        R"([{"op":"replace","path":"/unbalances/0/position_m","value":1.0}])",
        "/unbalances/0/position_m",
        "outside the shaft");
    row("coupling outside",
        R"([{"op":"replace","path":"/drive/coupling_position_m","value":-1}])",
        "/drive/coupling_position_m",
        "outside the shaft");
    // Bearings.
    row("table not ascending",
        R"([{"op":"add","path":"/bearings/0/speeds_rpm","value":[0,2000,1000]}])",
        "/bearings/0/speeds_rpm/2",
        "strictly ascending");
    row("table repeated speed",
        R"([{"op":"add","path":"/bearings/0/speeds_rpm","value":[0,1000,1000]}])",
        "/bearings/0/speeds_rpm/2",
        "strictly ascending");
    row("table negative speed",
        R"([{"op":"add","path":"/bearings/0/speeds_rpm","value":[-10,1000]}])",
        "/bearings/0/speeds_rpm/0",
        "must not be negative");
    row("table length mismatch",
        R"([{"op":"add","path":"/bearings/0/speeds_rpm","value":[0,1000,2000]},
            {"op":"replace","path":"/bearings/0/kxx_n_per_m","value":[1e6,2e6]}])",
        "/bearings/0/kxx_n_per_m",
        "2 values for 3 speeds");
    row("empty table",
        R"([{"op":"add","path":"/bearings/0/speeds_rpm","value":[]}])",
        "/bearings/0/speeds_rpm",
        "at least one speed");
    row("array without speeds",
        R"([{"op":"replace","path":"/bearings/0/kxx_n_per_m","value":[1e6,2e6]}])",
        "/bearings/0/kxx_n_per_m",
        "needs speeds_rpm");
    row("table entry not a number",
        R"([{"op":"add","path":"/bearings/0/speeds_rpm","value":[0,1000]},
            {"op":"replace","path":"/bearings/0/kxx_n_per_m","value":[1e6,"x"]}])",
        "/bearings/0/kxx_n_per_m/1",
        "must be a number");
    row("negative direct stiffness",
        R"([{"op":"replace","path":"/bearings/1/kyy_n_per_m","value":-5}])",
        "/bearings/1/kyy_n_per_m",
        "must not be negative");
    row("negative tabulated damping",
        R"([{"op":"add","path":"/bearings/0/speeds_rpm","value":[0,1000]},
            {"op":"add","path":"/bearings/0/cxx_n_s_per_m","value":[10,-1]}])",
        "/bearings/0/cxx_n_s_per_m/1",
        "must not be negative");
    row("no coefficients",
        R"([{"op":"replace","path":"/bearings/0","value":{"name":"a","position_m":0.02}}])",
        "/bearings/0/kxx_n_per_m",
        "at least one coefficient");
    row("duplicate bearing name",
        R"([{"op":"replace","path":"/bearings/1/name","value":"a"}])",
        "/bearings/1/name",
        "duplicate bearing name 'a'");
    // Probes, unbalances, drive, global settings.
    row("duplicate probe",
        R"([{"op":"replace","path":"/probes/1/name","value":"X1"}])",
        "/probes/1/name",
        "duplicate probe name 'X1'");
    row("empty probe name",
        R"([{"op":"replace","path":"/probes/0/name","value":""}])",
        "/probes/0/name",
        "needs a name");
    row("negative unbalance",
        R"([{"op":"replace","path":"/unbalances/0/magnitude_kg_m","value":-1e-5}])",
        "/unbalances/0/magnitude_kg_m",
        "must not be negative");
    row("zero motor inertia",
        R"([{"op":"replace","path":"/drive/motor_inertia_kg_m2","value":0}])",
        "/drive/motor_inertia_kg_m2",
        "greater than zero");
    row("zero coupling stiffness",
        R"([{"op":"replace","path":"/drive/coupling_stiffness_n_m_per_rad","value":0}])",
        "/drive/coupling_stiffness_n_m_per_rad",
        "greater than zero");
    row("form factor for kappa",
        R"([{"op":"add","path":"/shear_coefficient","value":1.111}])",
        "/shear_coefficient",
        "is not a shear coefficient");
    row("zero element length",
        R"([{"op":"add","path":"/max_element_length_m","value":0}])",
        "/max_element_length_m",
        "greater than zero");
  }

  void validationRules()
  {
    QFETCH(QString, patch);
    QFETCH(QString, path);
    QFETCH(QString, message);
    const nlohmann::json base = nlohmann::json::parse(kBase);
    const nlohmann::json broken = base.patch(nlohmann::json::parse(patch.toStdString()));
    const std::string what = errorOf(broken.dump(2));
    QVERIFY2(!what.empty(), "the broken model was accepted");
    const std::string expected = std::string(kFile) + ": " + path.toStdString() + ": ";
    // The issue at that path carries the expected message fragment.
    bool found = false;
    std::size_t at = 0;
    while ((at = what.find(expected, at)) != std::string::npos)
    {
      const auto end = what.find('\n', at);
      const std::string line = what.substr(at, end == std::string::npos ? end : end - at);
      if (line.find(message.toStdString()) != std::string::npos)
        found = true;
      at += expected.size();
    }
    QVERIFY2(
      found,
      qPrintable(QStringLiteral("expected '%1' with '%2' in:\n%3")
                   .arg(QString::fromStdString(expected), message, QString::fromStdString(what))));
  }

  /// Malformed JSON is reported with line and column. The text below breaks on line 3,
  /// column 11 (the 'x' of `"name": x`).
  void malformedJsonGivesLineAndColumn()
  {
    const std::string what =
      errorOf("{\"format\": \"rotortwin-model\",\n \"version\": 1,\n \"name\": x}");
    QVERIFY2(what.find("bad.rotor.json: line 3, column 10") != std::string::npos ||
               what.find("bad.rotor.json: line 3, column 11") != std::string::npos,
             what.c_str());
    QVERIFY(errorOf("").find("line 1, column 1") != std::string::npos);
    QVERIFY(errorOf("[1, 2]").find("must be a JSON object") != std::string::npos);
  }

  /// JSON has no NaN, but a number can be too large for a double: rejected with its place.
  /// The replaced "mass_kg" value sits on line 8 of kBase.
  void infinityIsRejected()
  {
    std::string text = kBase;
    text.replace(text.find("\"mass_kg\": 0.8"), 14, "\"mass_kg\": 1e400");
    const std::string what = errorOf(text);
    QVERIFY2(what.find("bad.rotor.json: line 8, column ") != std::string::npos, what.c_str());
    QVERIFY2(what.find("1e400") != std::string::npos, what.c_str());
    QVERIFY2(what.find("finite") != std::string::npos, what.c_str());
  }

  /// A repeated key would otherwise be resolved silently by keeping the last one.
  void duplicateKeyIsRejected()
  {
    std::string text = kBase;
    text.replace(text.find("\"angle_deg\": 45"), 15, "\"angle_deg\": 45, \"angle_deg\": 0");
    const std::string what = errorOf(text);
    QVERIFY2(what.find("/probes/0/angle_deg: duplicate key 'angle_deg'") != std::string::npos,
             what.c_str());
  }

  /// All issues are collected, not only the first, each on its own line.
  void allIssuesAreCollected()
  {
    const nlohmann::json base = nlohmann::json::parse(kBase);
    const nlohmann::json broken = base.patch(nlohmann::json::parse(R"([
      {"op":"replace","path":"/sections/0/length_m","value":-1},
      {"op":"replace","path":"/disks/0/mass_kg","value":0},
      {"op":"replace","path":"/probes/1/name","value":"X1"},
      {"op":"add","path":"/bearings/0/damping","value":1}])"));
    try
    {
      readModelJson(broken.dump(), kFile);
      QFAIL("expected ModelError");
    }
    catch (const ModelError& e)
    {
      QCOMPARE(e.fileName(), std::string(kFile));
      QCOMPARE(e.issues().size(), std::size_t(4));
      QCOMPARE(QString::fromStdString(e.what()).count(QLatin1Char('\n')), 3);
    }
  }

  /// validate() on a rotor built in memory (as the GUI edits it) names the same paths.
  /// Found by hand-made bad inputs (issue 13): 1e-300 validated as "1 nodes, 0 elements" (the
  /// element count overflowed a size_t cast), 1e-6 asked for 49 TB and ended in a bare
  /// std::bad_alloc, 1e-12 grew until the machine ran out. Each is now refused by the reader
  /// and by the mesher, before anything is allocated, naming the field, the element count and
  /// the smallest length that fits. Expected counts: ceil(0.72 m / length).
  void tooFineAMeshIsRefusedBeforeAllocating_data()
  {
    QTest::addColumn<double>("lengthM");
    QTest::addColumn<QString>("count");
    QTest::newRow("1e-300") << 1e-300 << QStringLiteral("7.2e+299 elements");
    QTest::newRow("1e-12") << 1e-12 << QStringLiteral("7.2e+11 elements");
    QTest::newRow("1e-6") << 1e-6 << QStringLiteral("720000 elements");
    QTest::newRow("0.0003") << 3e-4 << QStringLiteral("2400 elements");
  }

  void tooFineAMeshIsRefusedBeforeAllocating()
  {
    QFETCH(double, lengthM);
    QFETCH(QString, count);
    nlohmann::json j = nlohmann::json::parse(kBase);
    j["max_element_length_m"] = lengthM;
    const std::string message = errorOf(j.dump());
    QVERIFY2(message.find("/max_element_length_m") != std::string::npos, message.c_str());
    QVERIFY2(message.find(count.toStdString()) != std::string::npos, message.c_str());
    // 0.72 m / 2000 elements.
    QVERIFY2(message.find("use at least 0.00036 m") != std::string::npos, message.c_str());

    // The mesher refuses the same length given as an override, without reading a file.
    const Rotor r = readModelJson(kBase, kFile);
    try
    {
      buildMesh(r, lengthM);
      QFAIL("expected a ModelError");
    }
    catch (const ModelError& e)
    {
      QVERIFY2(std::string(e.what()).find(count.toStdString()) != std::string::npos, e.what());
    }
  }

  void theFinestMeshThatFitsIsBuilt()
  {
    // 0.72 m / 0.00036 m = 2000 elements, the limit; key points add a few nodes.
    const Rotor r = readModelJson(kBase, kFile);
    const Mesh mesh = buildMesh(r, 0.72 / static_cast<double>(kMaxMeshElements));
    QVERIFY(mesh.elements.size() >= kMaxMeshElements);
    QVERIFY(mesh.elements.size() < kMaxMeshElements + 10);
  }

  /// Found by hand-made bad inputs: a 200 KB file nesting 100000 arrays cost 10 GB (every
  /// parse frame stored its full path). Now refused at depth 64 with the place.
  void deepNestingIsRefused()
  {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    const std::string message = errorOf(deep);
    QVERIFY2(message.find("nested more than 64 levels") != std::string::npos, message.c_str());
    QVERIFY2(message.find("/0/0/0") != std::string::npos, message.c_str());
    // Inside a real model too: the pointer names the field.
    nlohmann::json j = nlohmann::json::parse(kBase);
    nlohmann::json nest = nlohmann::json::array();
    for (int i = 0; i < 70; ++i)
      nest = nlohmann::json::array({ nest });
    j["notes"] = nest;
    const std::string inModel = errorOf(j.dump());
    QVERIFY2(inModel.find("/notes/0/0") != std::string::npos, inModel.c_str());
  }

  /// Found by hand-made bad inputs: 160000 probes took 6.5 s to validate (the JSON library's
  /// callback parser scans the parent array at the end of every object). The reader must be
  /// linear: 8x the probes may take at most 20x the time (n log n: about 9x; quadratic: 64x;
  /// before the fix 4x the probes took 9x). A ratio, not a timed assertion; each run is
  /// repeated and the fastest kept against scheduling noise.
  void manyProbesReadInLinearTime()
  {
    auto modelWith = [](int probes)
    {
      nlohmann::json j = nlohmann::json::parse(kBase);
      j["probes"] = nlohmann::json::array();
      for (int i = 0; i < probes; ++i)
        j["probes"].push_back(
          { { "name", "P" + std::to_string(i) }, { "position_m", 0.3 }, { "angle_deg", 45 } });
      return j.dump();
    };
    auto fastest = [](const std::string& text)
    {
      double best = 1e300;
      for (int k = 0; k < 3; ++k)
      {
        const auto t0 = std::chrono::steady_clock::now();
        const Rotor r = readModelJson(text, kFile);
        buildMesh(r);
        best = std::min(
          best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      return best;
    };
    const double small = fastest(modelWith(5000));
    const double large = fastest(modelWith(40000));
    qInfo("5000 probes %.4f s, 40000 probes %.4f s, ratio %.2f", small, large, large / small);
    QVERIFY2(large < 20.0 * small, qPrintable(QString::number(large / small)));
  }

  /// The JSON library's own messages in plain words, with the JSON pointer (the library is
  /// built with JSON_DIAGNOSTICS). Inputs are the library's what() texts of version 3.11.2.
  void jsonLibraryErrorsInPlainWords_data()
  {
    QTest::addColumn<QString>("what");
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("plain");
    QTest::newRow("overflow") << "[json.exception.out_of_range.406] number overflow parsing '1e400'"
                              << "{\n \"channels\": 1e400}"
                              << "line 2, column 14: the number 1e400 is too large for a double "
                                 "(numbers must be finite)";
    QTest::newRow("type") << "[json.exception.type_error.302] (/parameters/0/sigma) type must be "
                             "number, but is string"
                          << ""
                          << "/parameters/0/sigma: must be a number, not a string";
    QTest::newRow("missing key") << "[json.exception.out_of_range.403] (/cases/1) key 'paths' not "
                                    "found"
                                 << ""
                                 << "/cases/1: missing key \"paths\"";
    QTest::newRow("missing top key") << "[json.exception.out_of_range.403] key 'speeds_rpm' not "
                                        "found"
                                     << ""
                                     << "missing key \"speeds_rpm\" at the top level";
    QTest::newRow("syntax") << "[json.exception.parse_error.101] parse error at line 1, column 11: "
                               "syntax error while parsing value - unexpected '}'"
                            << ""
                            << "line 1, column 11: malformed JSON: syntax error while parsing "
                               "value - unexpected '}'";
    QTest::newRow("index") << "[json.exception.out_of_range.401] (/a/b) array index 5 is out of "
                              "range"
                           << ""
                           << "/a/b: has no element 5";
    QTest::newRow("container") << "[json.exception.type_error.306] (/vectors) cannot use value() "
                                  "with array"
                               << ""
                               << "/vectors: is an array, which does not fit here";
  }

  void jsonLibraryErrorsInPlainWords()
  {
    QFETCH(QString, what);
    QFETCH(QString, text);
    QFETCH(QString, plain);
    QCOMPARE(QString::fromStdString(plainJsonError(what.toStdString(), text.toStdString())), plain);
    QVERIFY(!plain.contains(QStringLiteral("json.exception")));
  }

  void validateInMemory()
  {
    Rotor r = readModelJson(kBase, kFile);
    r.disks[0].massKg = std::nan("");
    r.bearings[1].positionM = 0.9;
    r.probes.push_back({ "X1", 0.1, 0.0 });
    const auto issues = validate(r);
    QCOMPARE(issues.size(), std::size_t(3));
    QCOMPARE(issues[0].jsonPath, std::string("/disks/0/mass_kg"));
    QCOMPARE(issues[1].jsonPath, std::string("/bearings/1/position_m"));
    QCOMPARE(issues[2].jsonPath, std::string("/probes/2/name"));
  }
};

QTEST_APPLESS_MAIN(ValidationTest)
#include "ValidationTest.moc"
