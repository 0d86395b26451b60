/// Spectra: amplitude and energy corrections of every window, Parseval, Welch PSD of white
/// noise, peak hold, zero padding and peak interpolation, against closed-form answers.
#include "TestSupport.h"

#include "signal/Fft.h"
#include "signal/FftPlanCache.h"
#include "signal/Spectrum.h"

#include <atomic>
#include <thread>

#include <cmath>
#include <numbers>
#include <random>

using namespace rotortwin::signal;

namespace
{
std::vector<double> sine(std::size_t n, double fs, double f, double amp, double phase = 0.3)
{
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = amp * std::cos(2 * std::numbers::pi * f * static_cast<double>(i) / fs + phase);
  return x;
}
} // namespace

class SpectrumTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void sinusoidAmplitudeUnderEachWindowAndScaling_data()
  {
    QTest::addColumn<int>("window");
    QTest::addColumn<int>("scaling");
    for (int w : { 0, 1, 2 })
      for (int s : { 0, 1, 2 })
        QTest::newRow(qPrintable(QString("w%1-s%2").arg(w).arg(s))) << w << s;
  }
  void sinusoidAmplitudeUnderEachWindowAndScaling()
  {
    // A 2.5 (unit) zero-to-peak cosine exactly on bin 100 of a 4096-point record: the
    // amplitude correction sum(w)/N makes the line read 2.5 pk, 5.0 pp, 2.5/sqrt(2) rms under
    // uniform, Hann and flat-top alike (exact up to rounding: tolerance 1e-9).
    QFETCH(int, window);
    QFETCH(int, scaling);
    const double fs = 4096.0, f = 100.0, amp = 2.5;
    const auto x = sine(4096, fs, f, amp);
    SpectrumOptions o;
    o.window.type = static_cast<WindowType>(window);
    o.scaling = static_cast<AmplitudeScaling>(scaling);
    const Spectrum s = amplitudeSpectrum(x, fs, o, "mm");
    const double expected = scaleAmplitude(amp, o.scaling);
    RT_COMPARE_REL(s.values[100], expected, 1e-9);
    QCOMPARE(QString::fromStdString(s.unit),
             QString("mm ") + QString::fromStdString(toString(o.scaling)));
  }

  void offBinPeakInterpolation()
  {
    // Off-bin line at 100.37 bins: flat-top reads the amplitude within 0.1 % without
    // interpolation (its scallop loss is < 0.01 dB); Hann and uniform with the closed-form
    // two-bin interpolation within 0.1 % in amplitude and 0.01 bin in frequency (what is left
    // is the leakage of the negative-frequency image).
    const double fs = 4096.0, f = 100.37, amp = 1.0;
    const auto x = sine(4096, fs, f, amp);
    SpectrumOptions o;
    o.window.type = WindowType::FlatTop;
    const auto flat = findPeaks(amplitudeSpectrum(x, fs, o), { 1 });
    QCOMPARE(flat.size(), std::size_t(1));
    RT_COMPARE_REL(flat[0].value, amp, 1e-3);
    o.window.type = WindowType::Hann;
    for (auto type : { WindowType::Hann, WindowType::Uniform })
    {
      o.window.type = type;
      const auto peak = findPeaks(amplitudeSpectrum(x, fs, o), { 1 });
      RT_COMPARE_REL(peak[0].value, amp, 1e-3);
      QVERIFY(std::abs(peak[0].frequencyHz - f) < 0.01);
    }
  }

  void parsevalForTheUniformPeriodogram()
  {
    // Parseval: sum(PSD) * df equals the mean square of the (mean-free) record exactly for a
    // uniform window and one segment; tolerance 1e-10 relative.
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, 1.3);
    std::vector<double> x(5000);
    double mean = 0.0;
    for (auto& v : x)
      mean += (v = g(rng));
    mean /= static_cast<double>(x.size());
    double ms = 0.0;
    for (double v : x)
      ms += (v - mean) * (v - mean);
    ms /= static_cast<double>(x.size());
    SpectrumOptions o;
    o.window.type = WindowType::Uniform;
    const Spectrum p = powerSpectralDensity(x, 1000.0, o, "m");
    double integral = 0.0;
    for (double v : p.values)
      integral += v * p.binSpacingHz;
    RT_COMPARE_REL(integral, ms, 1e-10);
    QCOMPARE(QString::fromStdString(p.unit), QString("m^2/Hz"));
  }

  void welchPsdOfWhiteNoise()
  {
    // White noise of variance s^2 sampled at fs has the one-sided PSD 2 s^2 / fs. Welch with
    // Hann, 50 % overlap, 1024-point segments over 2^20 samples (about 2000 segments): the
    // mean over bins 10..500 is within 1 % of it (estimator scatter ~ 1/sqrt(2000 x 490)),
    // and the energy correction makes it independent of the window (checked with flat-top).
    std::mt19937 rng(11);
    const double sigma = 0.7, fs = 2000.0;
    std::normal_distribution<double> g(0.0, sigma);
    std::vector<double> x(1 << 20);
    for (auto& v : x)
      v = g(rng);
    for (auto type : { WindowType::Hann, WindowType::FlatTop })
    {
      SpectrumOptions o;
      o.window.type = type;
      o.segmentLength = 1024;
      o.overlap = 0.5;
      const Spectrum p = powerSpectralDensity(x, fs, o);
      QVERIFY(p.segments > 2000);
      double mean = 0.0;
      for (std::size_t k = 10; k <= 500; ++k)
        mean += p.values[k];
      mean /= 491.0;
      RT_COMPARE_REL(mean, 2.0 * sigma * sigma / fs, 0.01);
    }
  }

  void averagesSegmentTheRecord()
  {
    // --averages 8 with 50 % overlap: L = floor(n / (1 + 7 x 0.5)) = floor(45000 / 4.5) = 10000,
    // step 5000, 8 segments.
    const auto x = sine(45000, 1000.0, 50.0, 1.0);
    SpectrumOptions o;
    o.averages = 8;
    const Spectrum s = amplitudeSpectrum(x, 1000.0, o);
    QCOMPARE(s.segmentLength, std::size_t(10000));
    QCOMPARE(s.segments, std::size_t(8));
    RT_COMPARE_REL(s.values[s.binOf(50.0)], 1.0, 1e-9);
  }

  void peakHoldKeepsTheLargestSegment()
  {
    // First half amplitude 1, second half amplitude 3 (same bin-centred frequency): peak hold
    // reads 3, the power average sqrt((1 + 9) / 2) = sqrt(5) (segments fall wholly in one
    // half); tolerance 1e-9.
    const double fs = 1024.0;
    auto x = sine(4096, fs, 64.0, 1.0);
    const auto loud = sine(4096, fs, 64.0, 3.0);
    for (std::size_t i = 2048; i < 4096; ++i)
      x[i] = loud[i];
    SpectrumOptions o;
    o.segmentLength = 1024;
    o.overlap = 0.0;
    o.averaging = Averaging::PeakHold;
    RT_COMPARE_REL(amplitudeSpectrum(x, fs, o).values[64], 3.0, 1e-9);
    o.averaging = Averaging::Power;
    RT_COMPARE_REL(amplitudeSpectrum(x, fs, o).values[64], std::sqrt(5.0), 1e-9);
  }

  void longRecordsAverageAcrossThreads()
  {
    // The same closed form as peakHoldKeepsTheLargestSegment on a record long enough (16 x 2^16
    // samples) for the segments to be accumulated in four chunks on threads: peak hold 3, power
    // average sqrt(5), tolerance 1e-9; and the result is the same on every call (the chunks are
    // combined in a fixed order, whatever the number of cores).
    const double fs = 65536.0;
    const std::size_t n = std::size_t(1) << 20;
    auto x = sine(n, fs, 1024.0, 1.0);
    const auto loud = sine(n, fs, 1024.0, 3.0);
    for (std::size_t i = n / 2; i < n; ++i)
      x[i] = loud[i];
    SpectrumOptions o;
    o.segmentLength = std::size_t(1) << 16;
    o.overlap = 0.0;
    o.averaging = Averaging::PeakHold;
    const Spectrum held = amplitudeSpectrum(x, fs, o);
    QCOMPARE(held.segments, std::size_t(16));
    RT_COMPARE_REL(held.values[held.binOf(1024.0)], 3.0, 1e-9);
    o.averaging = Averaging::Power;
    const Spectrum power = amplitudeSpectrum(x, fs, o);
    RT_COMPARE_REL(power.values[power.binOf(1024.0)], std::sqrt(5.0), 1e-9);
    QVERIFY(amplitudeSpectrum(x, fs, o).values == power.values);
  }

  void zeroPaddingInterpolatesWithoutChangingTheLine()
  {
    // Padding 4x: bin spacing fs/(4L), and the line (on a padded bin) still reads its
    // amplitude (the correction uses sum(w) of the unpadded segment); tolerance 1e-6: the
    // negative-frequency image leaks about 2e-8 through the Hann side lobes.
    const double fs = 1000.0;
    const auto x = sine(1000, fs, 100.25, 0.8);
    SpectrumOptions o;
    o.window.type = WindowType::Hann;
    o.zeroPadFactor = 4;
    const Spectrum s = amplitudeSpectrum(x, fs, o);
    QCOMPARE(s.fftLength, std::size_t(4000));
    RT_COMPARE_REL(s.binSpacingHz, 0.25, 1e-12);
    RT_COMPARE_REL(s.values[s.binOf(100.25)], 0.8, 1e-6);
  }

  void fftPlanCacheIsBoundedAndStaysExact()
  {
    // 4 threads transform cos(2 pi n / N) for 150 lengths each (600 plans requested, far
    // over the bound), so plans are evicted while other threads execute theirs. Closed form:
    // X[1] = N / 2, every other bin 0 (N >= 3). Tolerance 1e-9 N (double rounding).
    std::atomic<int> wrong{ 0 };
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back(
        [t, &wrong]
        {
          for (std::size_t n = 3 + 150 * t; n < 153 + 150 * t; ++n)
          {
            std::vector<double> x(n);
            for (std::size_t i = 0; i < n; ++i)
              x[i] =
                std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
            const auto spectrum = realFft(x);
            for (std::size_t k = 0; k < spectrum.size(); ++k)
            {
              const double expected = k == 1 ? static_cast<double>(n) / 2.0 : 0.0;
              if (std::abs(spectrum[k] - expected) > 1e-9 * static_cast<double>(n))
                ++wrong;
            }
          }
        });
    for (auto& thread : threads)
      thread.join();
    QCOMPARE(wrong.load(), 0);
    QVERIFY(cachedFftPlanCount() > 0);
    QVERIFY2(cachedFftPlanCount() <= kMaxCachedFftPlans,
             qPrintable(QString::number(cachedFftPlanCount())));
  }

  void badInputIsAnError()
  {
    std::vector<double> x(100, 1.0);
    x[5] = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, amplitudeSpectrum(x, 100.0));
    std::vector<double> ok(100, 1.0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, amplitudeSpectrum(ok, 0.0));
    SpectrumOptions o;
    o.segmentLength = 200;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, amplitudeSpectrum(ok, 100.0, o));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseAmplitudeScaling("loud"));
  }
};

QTEST_APPLESS_MAIN(SpectrumTest)
#include "SpectrumTest.moc"
