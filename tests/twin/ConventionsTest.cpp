/// core/Conventions.h against closed forms and unit definitions, and the option-table
/// convention (twin/OptionTable.h) on a use case's real table.
#include "core/Conventions.h"
#include "twin/NxVectors.h"
#include "twin/OptionTable.h"
#include "twin/TwinDiagnosis.h"

#include <QtTest>

using namespace rotortwin;

class ConventionsTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void speeds()
  {
    // 60 rpm is one turn per second: 2 pi rad/s, 1 Hz (definitions of rpm and rad).
    QCOMPARE(radPerSFromRpm(60.0), 2.0 * std::numbers::pi);
    QCOMPARE(hzFromRpm(60.0), 1.0);
    QVERIFY(std::abs(rpmFromRadPerS(radPerSFromRpm(1234.5)) - 1234.5) < 1e-12);
  }

  void phaseLagIsTheBentlyLag()
  {
    // r(t) = A cos(w t - phi) = Re(A e^{-i phi} e^{i w t}): a component peaking a quarter turn
    // after the pulse (phi = 90) has the phasor -i A.
    QVERIFY(std::abs(phaseLagDeg({ 0.0, -2.0 }) - 90.0) < 1e-12);
    QVERIFY(std::abs(phaseLagDeg({ 0.0, 2.0 }) - 270.0) < 1e-12);
    QCOMPARE(phaseLagDeg({ 1.0, 0.0 }), 0.0);
    QCOMPARE(phaseLagDeg({ -1.0, 0.0 }), 180.0);
    // A tiny negative angle wraps to just below 360 or to 0, never to 360.
    const double tiny = phaseLagDeg({ 1.0, 1e-300 });
    QVERIFY(tiny >= 0.0 && tiny < 360.0);
    for (double lag : { 0.0, 17.0, 90.0, 181.0, 359.5 })
    {
      const auto p = phasorFromLag(3.0, lag);
      QVERIFY(std::abs(std::abs(p) - 3.0) < 1e-12);
      QVERIFY(std::abs(phaseLagDeg(p) - lag) < 1e-9);
      // The phasor's real part is the component's value at the pulse: A cos(-phi).
      QVERIFY(std::abs(p.real() - 3.0 * std::cos(radFromDeg(lag))) < 1e-12);
    }
  }

  void wrapsAndDifferences()
  {
    QCOMPARE(wrapDeg360(-90.0), 270.0);
    QCOMPARE(wrapDeg360(720.0), 0.0);
    QCOMPARE(wrapDeg180(270.0), -90.0);
    QCOMPARE(wrapDeg180(180.0), 180.0);
    QCOMPARE(wrapDeg180(-180.0), 180.0);
    // Measured minus model: the rig at 1 deg against a model at 359 deg lags 2 deg more.
    QVERIFY(std::abs(phaseDifferenceDeg(1.0, 359.0) - 2.0) < 1e-12);
    QVERIFY(std::abs(phaseDifferenceDeg(359.0, 1.0) + 2.0) < 1e-12);
    QVERIFY(std::abs(phaseDifferenceDeg(phasorFromLag(1.0, 1.0), phasorFromLag(5.0, 359.0)) - 2.0) <
            1e-9);
    QVERIFY(std::abs(phaseDifferenceDeg(phasorFromLag(1.0, 0.0), phasorFromLag(1.0, 180.0)) -
                     180.0) < 1e-9);
  }

  void oneUnitTable()
  {
    // Definitions: 1 in = 25.4 mm exactly (international yard and pound, 1959), 1 mil =
    // 0.001 in; standard gravity 9.80665 m/s^2 (3rd CGPM, 1901); 1 lbf = 4.4482216152605 N.
    QCOMPARE(*metresPerUnit("mil"), 25.4e-6);
    QCOMPARE(*metresPerUnit("mils"), 25.4e-6);
    QCOMPARE(*metresPerUnit("um"), 1e-6);
    QCOMPARE(*metresPerUnit("\xc2\xb5m"), 1e-6);
    QCOMPARE(*metresPerUnit("\xce\xbcm"), 1e-6);
    QCOMPARE(*metresPerUnit("mm"), 1e-3);
    QCOMPARE(*metresPerUnit("m"), 1.0);
    QCOMPARE(unitScale("g")->toSi, 9.80665);
    QVERIFY(unitScale("g")->quantity == PhysicalQuantity::Acceleration);
    QCOMPARE(unitScale("lbf")->toSi, 4.4482216152605);
    QCOMPARE(unitScale("(m/s^2)")->toSi, 1.0);
    QCOMPARE(unitScale("in/s")->toSi, 0.0254);
    // A volt is never a length, whatever front end asks.
    QVERIFY(!metresPerUnit("V"));
    QVERIFY(unitScale("mV")->quantity == PhysicalQuantity::Voltage);
    QCOMPARE(unitScale("mV")->toSi, 1e-3);
    QVERIFY(QString::fromStdString(notALengthText("X1", "V")).contains("sensitivity"));
    QVERIFY(!unitScale("furlong"));
    QVERIFY(!unitScale("Mm")); // case matters
    // Amplitude scaling suffixes: stated, not applied.
    QVERIFY(unitScale("um pp")->scaling == AmplitudeScaling::PeakToPeak);
    QVERIFY(unitScale("um pk-pk")->scaling == AmplitudeScaling::PeakToPeak);
    QVERIFY(unitScale("mm/s rms")->scaling == AmplitudeScaling::Rms);
    QVERIFY(unitScale("mm pk")->scaling == AmplitudeScaling::ZeroToPeak);
    QCOMPARE(unitScale("um pp")->toSi, 1e-6);
    QCOMPARE(zeroToPeakFactor(AmplitudeScaling::PeakToPeak), 0.5);
    QCOMPARE(zeroToPeakFactor(AmplitudeScaling::Rms), std::sqrt(2.0));
  }

  void optionTablesDescribeTheStruct()
  {
    using namespace rotortwin::twin;
    const auto& table = nxVectorOptionTable();
    const auto* spr = findField(table, "samples-per-rev");
    QVERIFY(spr);
    // The default is the struct's own initialiser, read, not restated.
    QCOMPARE(defaultText(*spr), std::to_string(NxVectorOptions{}.samplesPerRevolution));
    QCOMPARE(defaultText(*findField(table, "orders")), std::string("1,2"));
    NxVectorOptions o;
    setFromText(o, *spr, "256");
    QCOMPARE(o.samplesPerRevolution, 256);
    setFromText(o, *findField(table, "orders"), "1,2,3");
    QCOMPARE(o.orders, (std::vector<int>{ 1, 2, 3 }));
    // Out of range or not a value: an error naming the field by its label, nothing set.
    try
    {
      setFromText(o, *spr, "3");
      QFAIL("3 samples per revolution accepted");
    }
    catch (const OptionError& e)
    {
      QCOMPARE(std::string(e.what()), std::string("Samples per revolution: 3 is below 8"));
    }
    QVERIFY_THROWS_EXCEPTION(OptionError, setFromText(o, *spr, "12x"));
    QVERIFY_THROWS_EXCEPTION(OptionError, setFromText(o, *findField(table, "orders"), "1,0"));
    QVERIFY_THROWS_EXCEPTION(OptionError, setFromText(o, *findField(table, "orders"), "1.5"));
    // Every row of every table has a name, a label and help, and its default is in range.
    for (const auto& f : table)
      QVERIFY(!f.name.empty() && !f.label.empty() && !f.help.empty());
    checkOptions(NxVectorOptions{}, table);
    for (const auto& f : twinDiagnosisOptionTable())
      QVERIFY(!f.name.empty() && !f.label.empty() && !f.help.empty());
    checkOptions(TwinDiagnosisOptions{}, twinDiagnosisOptionTable());
    QVERIFY(findField(table, "no-such-option") == nullptr);
  }
};

QTEST_APPLESS_MAIN(ConventionsTest)
#include "ConventionsTest.moc"
