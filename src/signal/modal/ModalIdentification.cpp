#include "signal/modal/ModalIdentification.h"

#include "signal/OverallValues.h"

#include "signal/modal/DampedSineFit.h"
#include "signal/modal/FrfEstimator.h"
#include "signal/modal/HalfPowerBandwidth.h"
#include "signal/modal/LogDecrement.h"
#include "signal/modal/Lscf.h"
#include "signal/modal/PeakPicking.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::signal
{

ModalMethod parseModalMethod(const std::string& text)
{
  std::string t;
  for (char c : text)
    t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "peak" || t == "peakpicking")
    return ModalMethod::Peak;
  if (t == "halfpower" || t == "half-power")
    return ModalMethod::HalfPower;
  if (t == "logdec" || t == "logdecrement")
    return ModalMethod::LogDecrement;
  if (t == "fit" || t == "dampedsine")
    return ModalMethod::DampedSineFit;
  if (t == "lscf" || t == "polymax")
    return ModalMethod::Lscf;
  throw std::invalid_argument("unknown identification method '" + text +
                              "' (choose peak, halfpower, logdec, fit or lscf)");
}

std::string toString(ModalMethod method)
{
  switch (method)
  {
    case ModalMethod::Peak:
      return "peak";
    case ModalMethod::HalfPower:
      return "halfpower";
    case ModalMethod::LogDecrement:
      return "logdec";
    case ModalMethod::DampedSineFit:
      return "fit";
    case ModalMethod::Lscf:
      return "lscf";
  }
  return "unknown";
}

bool isFrequencyDomain(ModalMethod method)
{
  return method == ModalMethod::Peak || method == ModalMethod::HalfPower ||
         method == ModalMethod::Lscf;
}

namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Keeps the `maxModes` modes of largest displacement-equivalent amplitude
/// |A| / (2 pi f)^derivativeOrder, sorted by frequency.
void keepStrongest(std::vector<ModeEstimate>& modes, std::size_t maxModes, int derivativeOrder)
{
  if (modes.size() > maxModes)
  {
    const auto rank = [derivativeOrder](const ModeEstimate& m)
    {
      const double w = 2.0 * std::numbers::pi * std::max(m.frequencyHz, 1e-12);
      return std::abs(m.amplitude) / std::pow(w, derivativeOrder);
    };
    std::sort(modes.begin(),
              modes.end(),
              [&rank](const ModeEstimate& a, const ModeEstimate& b) { return rank(a) > rank(b); });
    modes.resize(maxModes);
  }
  std::sort(modes.begin(),
            modes.end(),
            [](const ModeEstimate& a, const ModeEstimate& b)
            { return a.frequencyHz < b.frequencyHz; });
}

/// Band around peak i for time-domain isolation: +-30 % of its frequency, but not past the
/// midpoints to its neighbours.
std::pair<double, double> bandAround(const std::vector<ProminentPeak>& peaks, std::size_t i)
{
  const double f = peaks[i].frequencyHz;
  double lo = 0.7 * f, hi = 1.3 * f;
  if (i > 0)
    lo = std::max(lo, 0.5 * (f + peaks[i - 1].frequencyHz));
  if (i + 1 < peaks.size())
    hi = std::min(hi, 0.5 * (f + peaks[i + 1].frequencyHz));
  return { lo, hi };
}

/// Peaks this far below the tallest are ripple to dropSkirtPeaks (-30 dB).
constexpr double kFloorBelowTallest = 0.0316;

/// Drops peaks that lie under the skirt of a taller neighbour: far from its resonance a mode of
/// damping zeta at f_q falls as |H_q| zeta f_q / |f - f_q| (single-degree-of-freedom
/// receptance, |f - f_q| >> zeta f_q), and window side lobes and ripple sit below that skirt
/// while a second mode stands above it. A factor of 2 (6 dB) keeps the rule on the safe side of
/// leakage. zeta from the half-power points, or 1.5 line spacings when they are not resolved.
/// Peaks more than 30 dB below the tallest are dropped as well. Needed when velocity or
/// acceleration data are ranked towards displacement (selectPeaks): the 1/f^2 weighting would
/// otherwise promote the ripple below the first mode.
std::vector<ProminentPeak> dropSkirtPeaks(const std::vector<double>& frequencyHz,
                                          const std::vector<double>& magnitude,
                                          const std::vector<ProminentPeak>& peaks)
{
  std::vector<double> halfWidthHz(peaks.size());
  for (std::size_t i = 0; i < peaks.size(); ++i)
  {
    const std::size_t k = peaks[i].index;
    const double spacing = k + 1 < frequencyHz.size() ? frequencyHz[k + 1] - frequencyHz[k]
                                                      : frequencyHz[k] - frequencyHz[k - 1];
    const auto hp = halfPowerBandwidth(frequencyHz, magnitude, k, peaks[i].magnitude);
    halfWidthHz[i] =
      hp ? std::max(hp->dampingRatio * peaks[i].frequencyHz, 0.5 * spacing) : 1.5 * spacing;
  }
  double tallest = 0.0;
  for (const auto& p : peaks)
    tallest = std::max(tallest, p.magnitude);
  std::vector<ProminentPeak> kept;
  for (std::size_t i = 0; i < peaks.size(); ++i)
  {
    bool masked = peaks[i].magnitude < kFloorBelowTallest * tallest;
    for (std::size_t j = 0; j < peaks.size() && !masked; ++j)
    {
      if (j == i || peaks[j].magnitude <= peaks[i].magnitude)
        continue;
      const double distanceHz = std::abs(peaks[i].frequencyHz - peaks[j].frequencyHz);
      masked = peaks[i].magnitude < 2.0 * peaks[j].magnitude * halfWidthHz[j] / distanceHz;
    }
    if (!masked)
      kept.push_back(peaks[i]);
  }
  return kept;
}

/// The peaks to analyse. Displacement data (rankingDerivativeOrder 0): the `maxPeaks` most
/// prominent (pickPeaks). Velocity or acceleration data: every peak that is not under a taller
/// neighbour's skirt (dropSkirtPeaks), scored by its prominence minus the decibels the
/// displacement weighting 1 / (2 pi f)^order costs at its frequency, the best `maxModes` kept: a
/// clear peak wins over ripple, and of two clear peaks the one contributing more displacement
/// wins (the first modes of an accelerometer hammer test, not its loudest high ones).
/// Frequency order.
std::vector<ProminentPeak> selectPeaks(const std::vector<double>& frequencyHz,
                                       const std::vector<double>& magnitude,
                                       PeakPickingOptions ppo,
                                       const IdentificationOptions& options)
{
  if (options.rankingDerivativeOrder == 0)
    return pickPeaks(frequencyHz, magnitude, ppo);
  ppo.maxPeaks = std::numeric_limits<std::size_t>::max();
  auto peaks = dropSkirtPeaks(frequencyHz, magnitude, pickPeaks(frequencyHz, magnitude, ppo));
  if (peaks.size() > options.maxModes)
  {
    const auto score = [&options](const ProminentPeak& p)
    {
      const double w = 2.0 * std::numbers::pi * std::max(p.frequencyHz, 1e-12);
      return p.prominenceDb - 20.0 * options.rankingDerivativeOrder * std::log10(w);
    };
    std::sort(peaks.begin(),
              peaks.end(),
              [&score](const ProminentPeak& a, const ProminentPeak& b)
              { return score(a) > score(b); });
    peaks.resize(options.maxModes);
    std::sort(peaks.begin(),
              peaks.end(),
              [](const ProminentPeak& a, const ProminentPeak& b)
              { return a.frequencyHz < b.frequencyHz; });
  }
  return peaks;
}

} // namespace

int rankingDerivativeOrderOfUnit(std::string unit)
{
  for (const char* perForce : { "/N", "/lbf", " per N" })
  {
    const std::string suffix(perForce);
    if (unit.size() > suffix.size() && unit.ends_with(suffix))
      unit.resize(unit.size() - suffix.size());
  }
  if (unit.size() > 2 && unit.front() == '(' && unit.back() == ')')
    unit = unit.substr(1, unit.size() - 2);
  const auto q = quantityOfUnit(unit);
  if (!q)
    return 0;
  switch (q->quantity)
  {
    case Quantity::Displacement:
      return 0;
    case Quantity::Velocity:
      return 1;
    case Quantity::Acceleration:
      return 2;
  }
  return 0;
}

IdentifiedModes identifyFromSpectrum(const std::vector<double>& frequencyHz,
                                     const std::vector<std::complex<double>>& values,
                                     bool magnitudeOnly,
                                     const IdentificationOptions& options,
                                     double tauS)
{
  if (frequencyHz.size() != values.size())
    throw std::invalid_argument("identification: " + std::to_string(frequencyHz.size()) +
                                " frequencies but " + std::to_string(values.size()) + " values");
  if (frequencyHz.size() < 8)
    throw std::invalid_argument("identification: fewer than 8 spectral lines");
  if (!isFrequencyDomain(options.method))
    throw std::invalid_argument("identification: method '" + toString(options.method) +
                                "' needs a time record (a decay), not a spectrum");
  if (magnitudeOnly && options.method == ModalMethod::Lscf)
    throw std::invalid_argument(
      "identification: a magnitude-only spectrum has no phase; use peak or halfpower");
  std::vector<double> mag(values.size());
  for (std::size_t k = 0; k < values.size(); ++k)
  {
    if (!std::isfinite(values[k].real()) || !std::isfinite(values[k].imag()))
      throw std::invalid_argument("identification: line " + std::to_string(k) + " is not finite");
    mag[k] = std::abs(values[k]);
  }
  IdentifiedModes out;
  out.lowHz = std::max(options.minFrequencyHz, frequencyHz.front());
  out.highHz = options.maxFrequencyHz > 0.0 ? std::min(options.maxFrequencyHz, frequencyHz.back())
                                            : frequencyHz.back();
  if (!(out.highHz > out.lowHz))
    throw std::invalid_argument("identification: empty band " + std::to_string(out.lowHz) + " .. " +
                                std::to_string(out.highHz) + " Hz");
  PeakPickingOptions ppo;
  ppo.minFrequencyHz = std::max(out.lowHz, frequencyHz[1]); // never the DC line
  ppo.maxFrequencyHz = out.highHz;
  ppo.minProminenceDb = options.minProminenceDb;
  ppo.maxPeaks = options.maxModes;

  if (options.method == ModalMethod::Peak || options.method == ModalMethod::HalfPower)
  {
    const auto peaks = selectPeaks(frequencyHz, mag, ppo, options);
    for (const auto& p : peaks)
    {
      ModeEstimate m;
      m.frequencyHz = p.frequencyHz;
      m.amplitude = p.magnitude;
      m.dampingRatio = kNaN;
      if (options.method == ModalMethod::HalfPower)
      {
        const auto hp = halfPowerBandwidth(frequencyHz, mag, p.index, p.magnitude);
        if (!hp)
          continue; // not resolved or overlapped: no damping from this peak
        m.dampingRatio = hp->dampingRatio;
        m = correctExponentialWindow(m, tauS);
      }
      out.modes.push_back(m);
    }
    return out;
  }

  // LSCF: the diagram runs up to a generous order (measured FRFs need many computational
  // poles for noise and out-of-band modes besides two per physical mode): 80, or fewer when the
  // band holds few lines (at least 4 lines per order), but 8 poles per visible peak up to 80.
  std::size_t lines = 0;
  for (double f : frequencyHz)
    if (f >= out.lowHz && f <= out.highHz)
      ++lines;
  std::size_t maxOrder = options.maxOrder;
  if (maxOrder == 0)
  {
    PeakPickingOptions all = ppo;
    all.maxPeaks = 1000;
    all.minProminenceDb = 6.0;
    const std::size_t visible = pickPeaks(frequencyHz, mag, all).size();
    maxOrder = std::min<std::size_t>(
      80, std::max<std::size_t>(std::min<std::size_t>(80, lines / 4), 8 * visible + 8));
  }
  maxOrder = std::min(maxOrder, lines / 2);
  if (maxOrder < 4)
    throw std::invalid_argument("identification: too few lines in the band for LSCF");
  const LscfEstimator lscf(frequencyHz, { values }, out.lowHz, out.highHz, maxOrder);
  StabilisationDiagram diagram = buildStabilisationDiagram(lscf, 4, 2, options.criteria);
  std::vector<ModalPole> poles = selectStablePoles(diagram);
  out.diagram = std::move(diagram);
  if (poles.empty())
    return out;
  ModalModel model = fitResidues(frequencyHz, { values }, poles, out.lowHz, out.highHz);
  // Modal contribution: a physical mode makes up a fair part of the response at its own
  // frequency; poles whose modal peak |R| / (zeta wn) is below minContribution x |H| there only
  // fit noise (over-specified orders give such stable noise poles). Drop them and refit.
  {
    std::vector<ModalPole> kept;
    double strongest = 0.0;
    for (std::size_t r = 0; r < poles.size(); ++r)
      strongest = std::max(strongest, model.modalPeak(0, r));
    for (std::size_t r = 0; r < poles.size(); ++r)
    {
      if (model.modalPeak(0, r) < options.minRelativePeak * strongest)
        continue;
      const auto it =
        std::lower_bound(frequencyHz.begin(), frequencyHz.end(), poles[r].frequencyHz());
      const std::size_t k = std::min<std::size_t>(
        static_cast<std::size_t>(it - frequencyHz.begin()), frequencyHz.size() - 1);
      if (model.modalPeak(0, r) >= options.minContribution * mag[k])
        kept.push_back(poles[r]);
    }
    if (kept.empty())
      return out;
    if (kept.size() < poles.size())
    {
      poles = kept;
      model = fitResidues(frequencyHz, { values }, poles, out.lowHz, out.highHz);
    }
  }
  out.fitError = relativeFitError(model, 0, frequencyHz, values, out.lowHz, out.highHz);
  for (std::size_t r = 0; r < poles.size(); ++r)
  {
    ModeEstimate m;
    m.frequencyHz = poles[r].frequencyHz();
    m.dampingRatio = poles[r].dampingRatio();
    m.amplitude = model.modalPeak(0, r);
    m.phaseDeg = std::arg(model.residues[0][r]) * 180.0 / std::numbers::pi;
    out.modes.push_back(correctExponentialWindow(m, tauS));
  }
  out.model = std::move(model);
  keepStrongest(out.modes, options.maxModes, options.rankingDerivativeOrder);
  return out;
}

IdentifiedModes identifyFromDecay(const std::vector<double>& decay,
                                  double sampleRateHz,
                                  const IdentificationOptions& options,
                                  double tauS)
{
  const FrfEstimate spectrum =
    decaySpectrum(decay, sampleRateHz, tauS, fastFftLength(decay.size()));
  if (isFrequencyDomain(options.method))
    return identifyFromSpectrum(spectrum.frequencyHz, spectrum.h1, false, options, tauS);

  // Time-domain methods: one band-passed analysis per peak of the spectrum. The decay itself is
  // used without the exponential window (no correction needed).
  const FrfEstimate raw =
    tauS > 0.0 ? decaySpectrum(decay, sampleRateHz, 0.0, fastFftLength(decay.size())) : spectrum;
  std::vector<double> mag(raw.h1.size());
  for (std::size_t k = 0; k < mag.size(); ++k)
    mag[k] = std::abs(raw.h1[k]);
  IdentifiedModes out;
  out.lowHz = options.minFrequencyHz;
  out.highHz = options.maxFrequencyHz > 0.0 ? options.maxFrequencyHz : 0.5 * sampleRateHz;
  PeakPickingOptions ppo;
  ppo.minFrequencyHz = std::max(options.minFrequencyHz, raw.frequencyHz[1]);
  ppo.maxFrequencyHz = out.highHz;
  ppo.minProminenceDb = options.minProminenceDb;
  ppo.maxPeaks = options.maxModes;
  const auto peaks = selectPeaks(raw.frequencyHz, mag, ppo, options);
  for (std::size_t i = 0; i < peaks.size(); ++i)
  {
    const auto [lo, hi] = bandAround(peaks, i);
    ModeEstimate m;
    if (options.method == ModalMethod::LogDecrement)
    {
      LogDecrementOptions ldo;
      ldo.bandLowHz = lo;
      ldo.bandHighHz = hi;
      const auto ld = logDecrement(decay, sampleRateHz, ldo);
      if (!ld)
        continue;
      m.frequencyHz = ld->frequencyHz;
      m.dampingRatio = ld->dampingRatio;
      m.amplitude = ld->amplitude;
    }
    else
    {
      DampedSineFitOptions fo;
      fo.bandLowHz = lo;
      fo.bandHighHz = hi;
      fo.seedFrequencyHz = peaks[i].frequencyHz;
      // Skip the first cycle: the band-pass filter's own transient sits around the impact.
      fo.skipSamples = static_cast<std::size_t>(sampleRateHz / peaks[i].frequencyHz);
      const auto fit = fitDampedSine(decay, sampleRateHz, fo);
      if (!fit.converged || !(fit.dampingRatio > 0.0))
        continue;
      m.frequencyHz = fit.frequencyHz;
      m.dampingRatio = fit.dampingRatio;
      m.amplitude = fit.amplitude;
      m.phaseDeg = fit.phaseDeg;
    }
    out.modes.push_back(m);
  }
  keepStrongest(out.modes, options.maxModes, options.rankingDerivativeOrder);
  return out;
}

} // namespace rotortwin::signal
