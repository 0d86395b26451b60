#include "signal/BearingDiagnosis.h"

#include "signal/Fft.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rotortwin::signal
{

namespace
{
std::string fmt(const char* f, double a)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

DefectLines testDefect(const Spectrum& env,
                       const std::string& kind,
                       double fundamentalHz,
                       double sidebandHz,
                       const BearingDiagnosisOptions& o)
{
  DefectLines d;
  d.kind = kind;
  d.fundamentalHz = fundamentalHz;
  const double minTol = 2.0 * env.binSpacingHz;
  for (int h = 1; h <= o.harmonics; ++h)
  {
    // Slip moves the fundamental by a few percent; its harmonics are then exact multiples of
    // the line actually found, searched in a narrow window.
    const bool anchored = h > 1 && d.harmonics[0].significant;
    const double f = anchored ? h * d.harmonics[0].foundHz : h * fundamentalHz;
    LineTestOptions lo;
    lo.toleranceHz = std::max(minTol, (anchored ? 0.25 * o.slipFraction : o.slipFraction) * f);
    lo.falseAlarmProbability = o.falseAlarmProbability;
    const LineTest t = testLine(env, f, lo);
    d.harmonics.push_back(t);
    if (t.significant)
      ++d.significantHarmonics;
    // Sidebands only around a harmonic that is there: modulation of nothing is no evidence.
    if (sidebandHz > 0.0 && t.significant)
    {
      const double centre = t.foundHz;
      for (double side : { -sidebandHz, sidebandHz })
      {
        LineTestOptions so = lo;
        so.toleranceHz = std::max(minTol, o.slipFraction * std::abs(sidebandHz));
        so.floorHalfWidthHz = std::max(10.0 * so.toleranceHz, 0.5 * std::abs(sidebandHz));
        const LineTest s = testLine(env, centre + side, so);
        d.sidebands.push_back(s);
        if (s.significant)
          ++d.significantSidebands;
      }
    }
  }
  return d;
}

/// The ball's odd multiples of BSF (once per spin: the spall strikes the two races unequally
/// hard). Searched at half-integer multiples of the 2 x BSF line when that was found, else
/// within the slip window of the kinematic value.
void addSpinLines(const Spectrum& env,
                  DefectLines& ball,
                  double bsfHz,
                  const BearingDiagnosisOptions& o)
{
  const double minTol = 2.0 * env.binSpacingHz;
  const bool anchored = !ball.harmonics.empty() && ball.harmonics[0].significant;
  for (int h = 1; h <= o.harmonics; ++h)
  {
    const double multiple = 2.0 * h - 1.0;
    const double f = anchored ? multiple * 0.5 * ball.harmonics[0].foundHz : multiple * bsfHz;
    LineTestOptions lo;
    lo.toleranceHz = std::max(minTol, (anchored ? 0.25 * o.slipFraction : o.slipFraction) * f);
    lo.falseAlarmProbability = o.falseAlarmProbability;
    ball.spinLines.push_back(testLine(env, f, lo));
  }
}

/// Counts, detection and confidence of a tested defect from its line tests.
void assess(DefectLines& d)
{
  d.significantHarmonics = 0;
  d.significantSidebands = 0;
  d.significantSpinLines = 0;
  for (const auto& t : d.harmonics)
    d.significantHarmonics += t.significant ? 1 : 0;
  for (const auto& t : d.sidebands)
    d.significantSidebands += t.significant ? 1 : 0;
  for (const auto& t : d.spinLines)
    d.significantSpinLines += t.significant ? 1 : 0;
  const bool fundamental = !d.harmonics.empty() && d.harmonics[0].significant;
  const int companions = d.significantSidebands + d.significantSpinLines;
  d.detected = d.significantHarmonics >= 2 || (fundamental && companions >= 1);
  d.confidence = 0.0;
  if (d.detected)
  {
    double c = 0.5;
    c += 0.15 * std::max(0, d.significantHarmonics - (fundamental ? 1 : 2));
    c += 0.1 * std::max(0, companions - (d.significantHarmonics >= 2 ? 0 : 1));
    if (fundamental && d.harmonics[0].snrDb >= 20.0)
      c += 0.1;
    d.confidence = std::min(0.97, c);
  }
}

/// Lines of `weaker` that coincide (within two bins) with a member m F + k S (m = 1..H+1,
/// |k| <= 3) of the detected `stronger` defect's family are attributed to it.
/// For the ball (`halfOrders`) the family's members are multiples of F / 2 (its BSF lines).
void explainAway(DefectLines& weaker,
                 const DefectLines& stronger,
                 double sidebandHz,
                 double binHz,
                 int harmonics,
                 bool halfOrders)
{
  const double f =
    stronger.harmonics[0].significant ? stronger.harmonics[0].foundHz : stronger.fundamentalHz;
  const double step = halfOrders ? 0.5 * f : f;
  const int members = halfOrders ? 2 * (harmonics + 1) : harmonics + 1;
  const int kMax = sidebandHz > 0.0 ? 3 : 0;
  auto explain = [&](LineTest& t)
  {
    if (!t.significant)
      return;
    for (int m = 1; m <= members; ++m)
      for (int k = -kMax; k <= kMax; ++k)
        if (std::abs(t.foundHz - (m * step + k * sidebandHz)) <= 2.0 * binHz)
        {
          t.significant = false;
          t.explainedBy = stronger.kind;
          return;
        }
  };
  for (auto& t : weaker.harmonics)
    explain(t);
  for (auto& t : weaker.sidebands)
    explain(t);
  for (auto& t : weaker.spinLines)
    explain(t);
}

std::string evidenceOf(const DefectLines& d, const std::string& name, const Band& band)
{
  std::string e = name + " " + fmt("%.2f", d.fundamentalHz) +
                  " Hz: " + std::to_string(d.significantHarmonics) + " of " +
                  std::to_string(d.harmonics.size()) + " harmonics significant";
  if (!d.sidebands.empty())
    e += ", " + std::to_string(d.significantSidebands) + " of " +
         std::to_string(d.sidebands.size()) + " sidebands";
  if (!d.spinLines.empty())
    e += ", " + std::to_string(d.significantSpinLines) + " of " +
         std::to_string(d.spinLines.size()) + " odd BSF lines";
  e += " (";
  for (std::size_t h = 0; h < d.harmonics.size(); ++h)
  {
    const auto& t = d.harmonics[h];
    if (h)
      e += "; ";
    e += std::to_string(h + 1) + "x at " + fmt("%.2f", t.foundHz) + " Hz " + fmt("%.1f", t.snrDb) +
         " dB over floor" + (t.significant ? "" : " n.s.");
  }
  e += ") in the envelope of " + fmt("%.0f", band.lowHz) + "-" + fmt("%.0f", band.highHz) + " Hz";
  return e;
}
} // namespace

std::vector<Finding> bearingFindings(const std::vector<DefectLines>& defects,
                                     const Band& band,
                                     const std::string& channel)
{
  if (defects.size() != 4)
    throw std::invalid_argument("bearing findings: expected the outer, inner, ball, cage tests");
  const char* names[] = { "BPFO", "BPFI", "2xBSF", "FTF" };
  // Calibration (header): name a part only on clear evidence, else say the type is unclear.
  std::vector<std::size_t> detected;
  for (std::size_t i = 0; i < defects.size(); ++i)
    if (defects[i].detected)
      detected.push_back(i);
  std::stable_sort(detected.begin(),
                   detected.end(),
                   [&](std::size_t a, std::size_t b)
                   { return defects[a].confidence > defects[b].confidence; });
  std::vector<Finding> findings;
  if (detected.empty())
    return findings;
  auto findingOf = [&](std::size_t i, const std::string& kind, const std::string& evidence)
  {
    Finding f;
    f.kind = kind;
    f.confidence = defects[i].confidence;
    f.channel = channel;
    f.frequencyHz = defects[i].fundamentalHz;
    f.evidence = evidence;
    return f;
  };
  const double best = defects[detected[0]].confidence;
  const double next = detected.size() > 1 ? defects[detected[1]].confidence : 0.0;
  if (best >= kNamedScore && best - next >= kNamedMargin)
  {
    const std::size_t top = detected[0];
    std::string e = evidenceOf(defects[top], names[top], band);
    // Weaker detected families stay visible in the evidence, not as findings of their own.
    for (std::size_t k = 1; k < detected.size(); ++k)
      e += (k == 1 ? "; also seen, too weak to name: " : ", ") +
           defects[detected[k]].kind.substr(8) + " score " +
           fmt("%.2f", defects[detected[k]].confidence);
    findings.push_back(findingOf(top, defects[top].kind, e));
  }
  else
  {
    std::string e = "bearing defect, type unclear (" +
                    std::string(best < kNamedScore ? "weak evidence" : "conflicting evidence") +
                    "): ";
    for (std::size_t k = 0; k < detected.size(); ++k)
    {
      const std::size_t i = detected[k];
      e += (k ? "; " : "") + defects[i].kind.substr(8) + " score " +
           fmt("%.2f", defects[i].confidence) + ", " + evidenceOf(defects[i], names[i], band);
    }
    Finding f = findingOf(detected[0], "bearing_defect_type_unclear", e);
    f.frequencyHz.reset();
    findings.push_back(std::move(f));
  }
  sortByConfidence(findings);
  return findings;
}

BearingDiagnosis diagnoseBearing(std::span<const double> x,
                                 double fs,
                                 double shaftHz,
                                 const BearingGeometry& geometry,
                                 const BearingDiagnosisOptions& o,
                                 const std::string& unit,
                                 const std::string& channel)
{
  if (!(shaftHz > 0.0))
    throw std::invalid_argument("bearing diagnosis: shaft speed must be positive");
  if (!(fs > 0.0))
    throw std::invalid_argument("bearing diagnosis: sample rate must be positive");
  BearingDiagnosis out;
  out.orders = defectOrders(geometry);
  const double bpfi = out.orders.bpfi * shaftHz;
  if (o.band)
    out.band = *o.band;
  else
  {
    // The band must carry the sidebands of two BPFI harmonics around the resonance and lie
    // above the shaft harmonics that dominate the low end.
    KurtogramOptions ko;
    ko.minBandwidthHz = 4.0 * bpfi;
    ko.minLowHz = std::min(0.25 * fs, 10.0 * shaftHz);
    const BandSelection sel = selectBandBySpectralKurtosis(x, fs, ko);
    out.band = sel.band;
    out.bandKurtosis = sel.kurtosis;
    out.bandFromKurtosis = true;
  }
  const double resolution = o.resolutionHz > 0.0 ? o.resolutionHz : shaftHz / 40.0;
  SpectrumOptions so;
  so.window.type = WindowType::Hann;
  so.segmentLength = std::min(x.size(), nextFastLength(static_cast<std::size_t>(fs / resolution)));
  so.overlap = 0.5;
  out.envelope = envelopeSpectrum(x, fs, out.band, so, unit);

  const double ftf = out.orders.ftf * shaftHz;
  out.defects.push_back(
    testDefect(out.envelope, "bearing_outer_race", out.orders.bpfo * shaftHz, 0.0, o));
  out.defects.push_back(testDefect(out.envelope, "bearing_inner_race", bpfi, shaftHz, o));
  out.defects.push_back(
    testDefect(out.envelope, "bearing_ball", out.orders.ballDefect * shaftHz, ftf, o));
  addSpinLines(out.envelope, out.defects.back(), out.orders.bsf * shaftHz, o);
  out.defects.push_back(testDefect(out.envelope, "bearing_cage", ftf, 0.0, o));
  const double sidebandOf[] = { 0.0, shaftHz, ftf, 0.0 };
  constexpr std::size_t kBall = 2;
  for (auto& d : out.defects)
    assess(d);
  // Strongest first: a dense family (inner race with shaft-rate sidebands) can put lines in
  // another defect's search windows; those lines are attributed to the stronger defect.
  std::vector<std::size_t> rank{ 0, 1, 2, 3 };
  std::stable_sort(rank.begin(),
                   rank.end(),
                   [&](std::size_t a, std::size_t b)
                   {
                     const auto& da = out.defects[a];
                     const auto& db = out.defects[b];
                     if (da.detected != db.detected)
                       return da.detected;
                     if (da.confidence != db.confidence)
                       return da.confidence > db.confidence;
                     return da.harmonics[0].snrDb > db.harmonics[0].snrDb;
                   });
  for (std::size_t i = 0; i < rank.size(); ++i)
  {
    const auto& strong = out.defects[rank[i]];
    if (!strong.detected)
      continue;
    for (std::size_t j = i + 1; j < rank.size(); ++j)
    {
      auto& weak = out.defects[rank[j]];
      explainAway(weak,
                  strong,
                  sidebandOf[rank[i]],
                  out.envelope.binSpacingHz,
                  o.harmonics,
                  rank[i] == kBall);
      assess(weak);
    }
  }
  out.findings = bearingFindings(out.defects, out.band, channel);
  sortByConfidence(out.findings);
  return out;
}

} // namespace rotortwin::signal
