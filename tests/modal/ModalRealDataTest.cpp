/// Modal identification on real measured data (tests/data/real, see its README):
///  - cantilever-impulse-fft/FFT_data.lvm: a LabVIEW magnitude spectrum (dB, 0.085333 Hz lines)
///    of a hammer test on a steel cantilever; the source states natural frequencies 6.62, 41.4
///    and 117.5 Hz. Peak picking and half-power only (no phase).
///  - abravibe-plexi-frf/PlexiFRF.mat: measured accelerance of a Plexiglas plate (A. Brandt,
///    Noise and Vibration Analysis, 2011), strong peaks near 144, 333 and 517 Hz; identified by
///    LSCF with a stabilisation diagram.
#include "TestSupport.h"

#include "io/RigLogReader.h"
#include "signal/modal/HalfPowerBandwidth.h"
#include "signal/modal/ModalIdentification.h"
#include "signal/modal/PeakPicking.h"

#include <QtTest>

#include <cmath>

using namespace rotortwin;
using namespace rotortwin::signal;

class ModalRealDataTest : public QObject
{
  Q_OBJECT

private Q_SLOTS:
  void cantileverPeaks();
  void plexiLscf();
};

void ModalRealDataTest::cantileverPeaks()
{
  const io::RigLog log = io::readRigLog(test::dataPath("real/cantilever-impulse-fft/FFT_data.lvm"));
  QVERIFY(!log.spectra.empty());
  const auto& s = log.spectra.front();
  QVERIFY(s.magnitudeOnly);
  std::vector<double> mag(s.values.size());
  for (std::size_t k = 0; k < mag.size(); ++k)
    mag[k] = s.decibel ? std::pow(10.0, s.values[k].real() / 20.0) : std::abs(s.values[k]);
  std::vector<std::complex<double>> values(mag.begin(), mag.end());

  IdentificationOptions o;
  o.method = ModalMethod::HalfPower;
  o.minFrequencyHz = 2.0;
  o.maxFrequencyHz = 150.0;
  o.maxModes = 3;
  const auto id = identifyFromSpectrum(s.frequencyHz, values, true, o);
  // Source: the data set's README (natural frequencies 6.62, 41.4, 117.5 Hz). Tolerance 1 %
  // (the acceptance figure; the line spacing is 0.085 Hz, 1.3 % of 6.62 Hz).
  const double expected[] = { 6.62, 41.4, 117.5 };
  QCOMPARE(id.modes.size(), std::size_t(3));
  for (std::size_t i = 0; i < 3; ++i)
  {
    qInfo("cantilever mode %zu: %.4f Hz, zeta %.5f, %.4g g",
          i + 1,
          id.modes[i].frequencyHz,
          id.modes[i].dampingRatio,
          id.modes[i].amplitude);
    RT_COMPARE_REL(id.modes[i].frequencyHz, expected[i], 0.01);
    // A steel cantilever is lightly damped: 0 < zeta < 5 % (no published value to compare).
    QVERIFY(id.modes[i].dampingRatio > 0.0 && id.modes[i].dampingRatio < 0.05);
  }
}

void ModalRealDataTest::plexiLscf()
{
  const io::RigLog log = io::readRigLog(test::dataPath("real/abravibe-plexi-frf/PlexiFRF.mat"));
  QVERIFY(!log.spectra.empty());
  const auto& s = log.spectra.front();
  QCOMPARE(s.values.size(), std::size_t(2049));

  IdentificationOptions o;
  o.method = ModalMethod::Lscf;
  o.minFrequencyHz = 50.0;
  o.maxFrequencyHz = 700.0;
  o.maxModes = 20;
  const auto id = identifyFromSpectrum(s.frequencyHz, s.values, false, o);
  std::vector<double> mag(s.values.size());
  for (std::size_t k = 0; k < mag.size(); ++k)
    mag[k] = std::abs(s.values[k]);
  PeakPickingOptions po;
  po.minFrequencyHz = 50.0;
  po.maxFrequencyHz = 700.0;
  po.minProminenceDb = 10.0;
  const auto peaks = pickPeaks(s.frequencyHz, mag, po);
  for (const auto& p : peaks)
    qInfo(
      "plexi peak %.2f Hz |H| %.4g prominence %.1f dB", p.frequencyHz, p.magnitude, p.prominenceDb);
  for (const auto& m : id.modes)
    qInfo(
      "plexi LSCF mode %.3f Hz zeta %.5f peak %.4g", m.frequencyHz, m.dampingRatio, m.amplitude);
  qInfo("plexi LSCF fit error %.4f in %.0f .. %.0f Hz", id.fitError, id.lowHz, id.highHz);
  // Source: the data set's README (strong peaks near 144, 333, 517 Hz). Each must have an LSCF
  // mode within 1 % of the peak-picked frequency (line spacing 0.62 Hz, 0.4 % at 144 Hz), with
  // 0 < zeta < 5 % (Plexiglas is lightly damped, a few tenths to a few percent).
  for (double nominal : { 144.0, 333.0, 517.0 })
  {
    const ProminentPeak* peak = nullptr;
    for (const auto& p : peaks)
      if (std::abs(p.frequencyHz - nominal) < 0.03 * nominal)
        peak = &p;
    QVERIFY2(peak, qPrintable(QStringLiteral("no peak near %1 Hz").arg(nominal)));
    const ModeEstimate* mode = nullptr;
    for (const auto& m : id.modes)
      if (std::abs(m.frequencyHz - peak->frequencyHz) < 0.01 * peak->frequencyHz)
        mode = &m;
    QVERIFY2(mode, qPrintable(QStringLiteral("no LSCF mode near %1 Hz").arg(peak->frequencyHz)));
    QVERIFY(mode->dampingRatio > 0.0 && mode->dampingRatio < 0.05);
  }
  // The FRF synthesised from the identified poles and residues fits the measured one in the
  // band: relative RMS error below 10 % (a model with the right poles fits to the noise level).
  QVERIFY2(id.fitError < 0.10, qPrintable(QStringLiteral("fit error %1").arg(id.fitError)));
}

QTEST_GUILESS_MAIN(ModalRealDataTest)
#include "ModalRealDataTest.moc"
