#include "signal/Spectrum.h"

#include "signal/Fft.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstdint>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <vector>

namespace rotortwin::signal
{

namespace
{

using Segmentation = SegmentPlan;

/// Segment chunks of one spectrum (and at most as many threads).
constexpr std::size_t kChunks = 4;
/// Segments x FFT length from which the chunks run on threads.
constexpr std::size_t kParallelSamples = std::size_t(1) << 18;

Segmentation segmentationFor(std::size_t n, const SpectrumOptions& o)
{
  if (!(o.overlap >= 0.0 && o.overlap < 1.0))
    throw std::invalid_argument("spectrum: overlap must be in [0, 1), got " +
                                std::to_string(o.overlap));
  Segmentation s;
  s.length = o.segmentLength;
  if (s.length == 0)
  {
    const double wanted = static_cast<double>(std::max<std::size_t>(1, o.averages));
    s.length = static_cast<std::size_t>(
      std::floor(static_cast<double>(n) / (1.0 + (wanted - 1.0) * (1.0 - o.overlap))));
    // A length with only factors 2, 3, 5 (at most a few percent shorter): an awkward length
    // such as a large prime makes FFTW many times slower.
    if (wanted > 1.0 && s.length > 16)
    {
      // A power of two is fastest of all; take it when it keeps 90 % of the length.
      std::size_t pow2 = 1;
      while (2 * pow2 <= s.length)
        pow2 *= 2;
      s.length = 10 * pow2 >= 9 * s.length ? pow2 : previousFastLength(s.length);
    }
  }
  if (s.length < 2)
    throw std::invalid_argument("spectrum: a record of " + std::to_string(n) +
                                " samples is too short for " + std::to_string(o.averages) +
                                " averages");
  if (s.length > n)
    throw std::invalid_argument("spectrum: segment length " + std::to_string(s.length) +
                                " exceeds the record length " + std::to_string(n));
  s.step = std::max<std::size_t>(
    1, static_cast<std::size_t>(std::floor(static_cast<double>(s.length) * (1.0 - o.overlap))));
  s.count = 1 + (n - s.length) / s.step;
  return s;
}

void checkInput(std::span<const double> x, double fs, const char* what)
{
  if (x.empty())
    throw std::invalid_argument(std::string(what) + ": empty signal");
  if (!(fs > 0.0) || !std::isfinite(fs))
    throw std::invalid_argument(std::string(what) + ": sample rate must be positive");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw std::invalid_argument(std::string(what) + ": sample " + std::to_string(i) +
                                  " is not finite");
}

/// The window of a spectrum, computed once per (window, length) and shared: a Hann window of
/// 75000 samples costs as much as two of its FFTs, and a multi-channel log asks for the same
/// window for every channel. A few recent windows are kept (least recently used first out).
std::shared_ptr<const std::vector<double>> cachedWindow(const WindowSpec& spec, std::size_t n)
{
  struct Entry
  {
    WindowSpec spec;
    std::size_t length = 0;
    std::shared_ptr<const std::vector<double>> window;
    std::uint64_t lastUse = 0;
  };
  static std::mutex mutex;
  static std::vector<Entry> entries;
  static std::uint64_t clock = 0;
  constexpr std::size_t kKept = 8;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto& e : entries)
      if (e.length == n && e.spec.type == spec.type &&
          e.spec.forceWidthFraction == spec.forceWidthFraction &&
          e.spec.exponentialTauFraction == spec.exponentialTauFraction)
      {
        e.lastUse = ++clock;
        return e.window;
      }
  }
  auto window = std::make_shared<const std::vector<double>>(makeWindow(spec, n));
  std::lock_guard<std::mutex> lock(mutex);
  if (entries.size() >= kKept)
    entries.erase(std::min_element(entries.begin(),
                                   entries.end(),
                                   [](const Entry& a, const Entry& b)
                                   { return a.lastUse < b.lastUse; }));
  entries.push_back({ spec, n, window, ++clock });
  return window;
}

/// Accumulates |X|^2 (power mode) or max |X| (peak hold) over segments.
struct SegmentAccumulator
{
  Segmentation seg;
  std::size_t fftLength = 0;
  std::shared_ptr<const std::vector<double>> windowSamples;
  double sumW = 0.0;
  double sumW2 = 0.0;
  std::vector<double> acc;

  SegmentAccumulator(std::span<const double> x, const SpectrumOptions& o)
  {
    seg = segmentationFor(x.size(), o);
    fftLength = seg.length * std::max<std::size_t>(1, o.zeroPadFactor);
    windowSamples = cachedWindow(o.window, seg.length);
    const std::vector<double>& window = *windowSamples;
    for (double v : window)
    {
      sumW += v;
      sumW2 += v * v;
    }
    if (!(sumW > 0.0))
      throw std::invalid_argument("spectrum: the window sums to zero");
    // Segments are split into a fixed number of consecutive chunks, each accumulated on its own
    // thread and combined in chunk order: the result does not depend on how many cores run it.
    const std::size_t chunks = std::min<std::size_t>(seg.count, kChunks);
    std::vector<std::vector<double>> partial(chunks);
    const auto runChunk = [&](std::size_t c)
    {
      std::vector<double> a(fftLength / 2 + 1, 0.0);
      std::vector<double> buffer(fftLength, 0.0);
      std::vector<std::complex<double>> spectrum;
      for (std::size_t s = c * seg.count / chunks; s < (c + 1) * seg.count / chunks; ++s)
      {
        const double* p = x.data() + s * seg.step;
        double mean = 0.0;
        if (o.removeMean)
        {
          for (std::size_t i = 0; i < seg.length; ++i)
            mean += p[i];
          mean /= static_cast<double>(seg.length);
        }
        for (std::size_t i = 0; i < seg.length; ++i)
          buffer[i] = (p[i] - mean) * window[i];
        realFft(buffer.data(), fftLength, spectrum);
        if (o.averaging == Averaging::PeakHold)
          for (std::size_t k = 0; k < a.size(); ++k)
            a[k] = std::max(a[k], std::abs(spectrum[k]));
        else
          for (std::size_t k = 0; k < a.size(); ++k)
            a[k] += std::norm(spectrum[k]);
      }
      partial[c] = std::move(a);
    };
    // Threads only when the work is worth their start-up (about 50 us each).
    const bool parallel = chunks > 1 && seg.count * fftLength >= kParallelSamples;
    if (parallel)
    {
      std::vector<std::thread> threads;
      for (std::size_t c = 1; c < chunks; ++c)
        threads.emplace_back(runChunk, c);
      runChunk(0);
      for (auto& t : threads)
        t.join();
    }
    else
      for (std::size_t c = 0; c < chunks; ++c)
        runChunk(c);
    acc = std::move(partial[0]);
    for (std::size_t c = 1; c < chunks; ++c)
      for (std::size_t k = 0; k < acc.size(); ++k)
        acc[k] = o.averaging == Averaging::PeakHold ? std::max(acc[k], partial[c][k])
                                                    : acc[k] + partial[c][k];
  }

  /// |X[k]| averaged as asked.
  double magnitude(std::size_t k, Averaging mode) const
  {
    return mode == Averaging::PeakHold ? acc[k]
                                       : std::sqrt(acc[k] / static_cast<double>(seg.count));
  }

  void fillCommon(Spectrum& out, double fs, std::size_t n) const
  {
    out.binSpacingHz = fs / static_cast<double>(fftLength);
    out.noiseBandwidthHz = fs * sumW2 / (sumW * sumW);
    out.segmentLength = seg.length;
    out.fftLength = fftLength;
    out.segments = seg.count;
    out.independentSegments = std::max<std::size_t>(1, n / seg.length);
    out.frequencyHz.resize(acc.size());
    for (std::size_t k = 0; k < acc.size(); ++k)
      out.frequencyHz[k] = static_cast<double>(k) * out.binSpacingHz;
  }
};

double logOf(double v)
{
  return std::log(std::max(v, 1e-300));
}

} // namespace

SegmentPlan planSegments(std::size_t n, const SpectrumOptions& options)
{
  return segmentationFor(n, options);
}

std::size_t Spectrum::binOf(double frequency) const
{
  if (frequencyHz.empty() || !(binSpacingHz > 0.0))
    return 0;
  const double k = std::round((frequency - frequencyHz.front()) / binSpacingHz);
  if (k <= 0.0)
    return 0;
  return std::min(frequencyHz.size() - 1, static_cast<std::size_t>(k));
}

double scaleAmplitude(double zeroToPeak, AmplitudeScaling scaling)
{
  switch (scaling)
  {
    case AmplitudeScaling::Peak:
      return zeroToPeak;
    case AmplitudeScaling::PeakToPeak:
      return 2.0 * zeroToPeak;
    case AmplitudeScaling::Rms:
      return zeroToPeak / std::sqrt(2.0);
  }
  return zeroToPeak;
}

std::string toString(AmplitudeScaling scaling)
{
  switch (scaling)
  {
    case AmplitudeScaling::Peak:
      return "pk";
    case AmplitudeScaling::PeakToPeak:
      return "pp";
    case AmplitudeScaling::Rms:
      return "rms";
  }
  return "pk";
}

AmplitudeScaling parseAmplitudeScaling(const std::string& text)
{
  std::string t;
  for (char c : text)
    t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "peak" || t == "pk" || t == "0-pk" || t == "zero-to-peak")
    return AmplitudeScaling::Peak;
  if (t == "pp" || t == "pk-pk" || t == "peak-to-peak" || t == "p-p")
    return AmplitudeScaling::PeakToPeak;
  if (t == "rms")
    return AmplitudeScaling::Rms;
  throw std::invalid_argument("unknown amplitude scaling '" + text + "' (peak, pp, rms)");
}

Spectrum amplitudeSpectrum(std::span<const double> x,
                           double sampleRateHz,
                           const SpectrumOptions& options,
                           const std::string& unit)
{
  checkInput(x, sampleRateHz, "amplitudeSpectrum");
  const SegmentAccumulator a(x, options);
  Spectrum out;
  a.fillCommon(out, sampleRateHz, x.size());
  out.scaling = options.scaling;
  out.window = options.window.type;
  out.unit = unit.empty() ? toString(options.scaling) : unit + " " + toString(options.scaling);
  out.values.resize(a.acc.size());
  const bool evenLength = a.fftLength % 2 == 0;
  for (std::size_t k = 0; k < a.acc.size(); ++k)
  {
    const bool unpaired = k == 0 || (evenLength && k == a.acc.size() - 1);
    const double pk = (unpaired ? 1.0 : 2.0) * a.magnitude(k, options.averaging) / a.sumW;
    out.values[k] = k == 0 ? pk : scaleAmplitude(pk, options.scaling);
  }
  return out;
}

Spectrum powerSpectralDensity(std::span<const double> x,
                              double sampleRateHz,
                              const SpectrumOptions& options,
                              const std::string& unit)
{
  checkInput(x, sampleRateHz, "powerSpectralDensity");
  SpectrumOptions o = options;
  o.averaging = Averaging::Power;
  const SegmentAccumulator a(x, o);
  Spectrum out;
  a.fillCommon(out, sampleRateHz, x.size());
  out.density = true;
  out.window = options.window.type;
  out.unit = unit.empty() ? "1/Hz" : unit + "^2/Hz";
  out.values.resize(a.acc.size());
  const bool evenLength = a.fftLength % 2 == 0;
  const double scale = 1.0 / (sampleRateHz * a.sumW2 * static_cast<double>(a.seg.count));
  for (std::size_t k = 0; k < a.acc.size(); ++k)
  {
    const bool unpaired = k == 0 || (evenLength && k == a.acc.size() - 1);
    out.values[k] = (unpaired ? 1.0 : 2.0) * a.acc[k] * scale;
  }
  return out;
}

SpectralPeak interpolatePeak(const Spectrum& spectrum, std::size_t k)
{
  const auto& v = spectrum.values;
  SpectralPeak p;
  p.bin = k;
  p.frequencyHz = spectrum.frequencyHz[k];
  p.value = v[k];
  if (k == 0 || k + 1 >= v.size() || !(v[k] > 0.0))
    return p;
  if (!spectrum.density &&
      (spectrum.window == WindowType::Hann || spectrum.window == WindowType::Uniform))
  {
    // Closed-form single-tone interpolation from the two largest bins (Grandke 1983): with
    // alpha the ratio of the larger neighbour to the peak bin, the true offset delta (bins)
    // and the main-lobe response H(delta) of the window give A = v[k] / H(delta):
    //   uniform  delta = alpha / (1 + alpha),        H = sinc(delta)
    //   Hann     delta = (2 alpha - 1) / (alpha + 1), H = sinc(delta) / (1 - delta^2).
    const bool right = v[k + 1] >= v[k - 1];
    const double alpha = (right ? v[k + 1] : v[k - 1]) / v[k];
    const bool hann = spectrum.window == WindowType::Hann;
    double delta = hann ? (2.0 * alpha - 1.0) / (alpha + 1.0) : alpha / (1.0 + alpha);
    delta = std::clamp(delta, 0.0, 0.5);
    const double x = std::numbers::pi * delta;
    const double sinc = delta > 1e-12 ? std::sin(x) / x : 1.0;
    const double h = hann ? sinc / (1.0 - delta * delta) : sinc;
    p.frequencyHz = spectrum.frequencyHz[k] + (right ? delta : -delta) * spectrum.binSpacingHz;
    p.value = v[k] / h;
    return p;
  }
  // Other windows and densities: a parabola through the logs (exact for a Gaussian lobe).
  const double a = logOf(v[k - 1]), b = logOf(v[k]), c = logOf(v[k + 1]);
  const double denom = a - 2.0 * b + c;
  if (!(denom < 0.0))
    return p;
  const double delta = std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
  p.frequencyHz = spectrum.frequencyHz[k] + delta * spectrum.binSpacingHz;
  if (spectrum.window != WindowType::FlatTop)
    p.value = std::exp(b - 0.25 * (a - c) * delta);
  return p;
}

std::vector<SpectralPeak> findPeaks(const Spectrum& spectrum, const PeakOptions& options)
{
  const auto& v = spectrum.values;
  std::vector<SpectralPeak> peaks;
  if (v.size() < 3)
    return peaks;
  const std::size_t first = std::max<std::size_t>(1, spectrum.binOf(options.lowHz));
  const std::size_t last =
    options.highHz > 0.0 ? std::min(v.size() - 2, spectrum.binOf(options.highHz)) : v.size() - 2;
  double largest = 0.0;
  for (std::size_t k = first; k <= last; ++k)
    largest = std::max(largest, v[k]);
  const double floorValue = std::max(options.minValue, options.minRelative * largest);
  for (std::size_t k = first; k <= last; ++k)
    if (v[k] > v[k - 1] && v[k] >= v[k + 1] && v[k] >= floorValue && v[k] > 0.0)
      peaks.push_back(interpolatePeak(spectrum, k));
  std::sort(
    peaks.begin(), peaks.end(), [](const auto& l, const auto& r) { return l.value > r.value; });
  std::vector<SpectralPeak> kept;
  for (const auto& p : peaks)
  {
    if (kept.size() >= options.maxPeaks)
      break;
    const bool tooClose =
      std::any_of(kept.begin(),
                  kept.end(),
                  [&](const auto& q)
                  { return std::abs(q.frequencyHz - p.frequencyHz) < options.minSeparationHz; });
    if (!tooClose)
      kept.push_back(p);
  }
  return kept;
}

SpectralPeak peakNear(const Spectrum& spectrum, double frequencyHz, double toleranceHz)
{
  SpectralPeak best;
  best.bin = spectrum.binOf(frequencyHz);
  best.frequencyHz = frequencyHz;
  const auto& f = spectrum.frequencyHz;
  if (f.empty())
    return best;
  const std::size_t lo = spectrum.binOf(frequencyHz - toleranceHz);
  const std::size_t hi = spectrum.binOf(frequencyHz + toleranceHz);
  std::size_t kBest = lo;
  for (std::size_t k = lo; k <= hi; ++k)
    if (spectrum.values[k] > spectrum.values[kBest])
      kBest = k;
  if (spectrum.values[kBest] <= 0.0)
    return best;
  return interpolatePeak(spectrum, kBest);
}

} // namespace rotortwin::signal
