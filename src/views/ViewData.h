#pragma once
/// Plain data the views draw. The views compute nothing the signal, sim or io libraries compute
/// (no FFT, no FE, no order tracking): the workbench fills these structs from those libraries'
/// results and hands them to a view's setData(). All values are SI unless a field's name or a
/// `unit` string says otherwise; a `unit` string is shown verbatim in axis titles and CSV headers.

#include <QString>

#include <complex>
#include <cstddef>
#include <vector>

namespace rotortwin::views
{

/// Where a curve comes from. Measured and model curves of the same quantity share one chart:
/// measured curves are drawn solid, model curves dashed, in the same colour family.
enum class CurveOrigin
{
  Measured,
  Model
};

/// One uniformly sampled channel of a time trace: sample k is at startOffsetS + k / sampleRateHz.
struct TraceChannel
{
  QString name;
  QString unit;
  double sampleRateHz = 0.0;
  double startOffsetS = 0.0;
  std::vector<double> samples;
  CurveOrigin origin = CurveOrigin::Measured;
  /// Drawn against the secondary (right) value axis, e.g. shaft speed in rpm beside probe
  /// displacements; that axis keeps its home range while the left one zooms.
  bool rightAxis = false;
};

struct TimeTraceData
{
  /// The quantity on the value axis, e.g. "Displacement"; the unit comes from the channels.
  QString quantity = QStringLiteral("Signal");
  std::vector<TraceChannel> channels;
  /// Said in the middle of the chart when there are no channels (e.g. "This log holds no time
  /// series ..." for a log of spectra), so that an empty chart is never left unexplained.
  QString emptyNote;
};

/// One orbit: the shaft centre's path x(t), y(t) at one probe station (x horizontal, y vertical,
/// the same axes as the model; the view draws +x to the right and +y up).
struct OrbitCurve
{
  QString name;
  std::vector<double> x;
  std::vector<double> y;
  /// Indices into x/y at the keyphasor pulses (t = 0 of each revolution, shaft angle zero).
  std::vector<std::size_t> keyphasorIndices;
  /// nx-filtered (true, drawn thick) or unfiltered/direct (false, drawn thin).
  bool filtered = false;
  CurveOrigin origin = CurveOrigin::Measured;
  /// The probe station (e.g. "z = 0.330 m"): the view shows one station at a time or all.
  QString group;
};

struct OrbitData
{
  QString unit = QStringLiteral("µm");
  std::vector<OrbitCurve> curves;
};

/// An amplitude spectrum. For a half spectrum frequencyHz >= 0; a full spectrum (from the
/// complex signal x + i y) carries negative frequencies for backward whirl and positive ones for
/// forward whirl. Amplitudes are zero-to-peak in `SpectrumData::unit`.
struct SpectrumCurve
{
  QString name;
  std::vector<double> frequencyHz;
  std::vector<double> amplitude;
  CurveOrigin origin = CurveOrigin::Measured;
};

struct SpectrumData
{
  QString unit = QStringLiteral("µm");
  std::vector<SpectrumCurve> curves;
  /// Running speed for the harmonic cursors 1x .. harmonicCount x [Hz]; <= 0 hides them.
  double runningSpeedHz = 0.0;
  int harmonicCount = 0;
  /// How many of the highest local maxima of each curve get a label with frequency and value.
  int peakLabelCount = 3;
  /// Amplitudes are levels in dB (re 1 `unit`), as analysers export them: drawn as they are on
  /// a linear axis (negative values included), never on the log axis.
  bool decibel = false;
  /// Title of the amplitude axis; empty: "Amplitude [unit 0-pk]" (or "Level [dB re 1 unit]").
  QString amplitudeTitle;
};

/// A 1x (or nx) vector against speed: amplitude zero-to-peak and phase lag in degrees (Bently
/// convention, 0..360, see the project conventions). Used by BodeView and PolarView.
struct VectorCurve
{
  QString name;
  std::vector<double> speedRpm;
  std::vector<double> amplitude;
  std::vector<double> phaseLagDeg;
  CurveOrigin origin = CurveOrigin::Measured;
  /// Draw the phase lag wrapped into 0..360 deg instead of as one continuous branch: for a
  /// measured run-up, whose phase is random wherever the amplitude is at the noise (a
  /// continuous branch then drifts by turns and takes the axis with it).
  bool wrapPhase = false;
};

struct VectorResponseData
{
  QString unit = QStringLiteral("µm");
  std::vector<VectorCurve> curves;
};

enum class WhirlDirection
{
  Forward,
  Backward,
  Unknown
};

/// One tracked natural frequency against spin speed.
struct CampbellCurve
{
  QString name;
  std::vector<double> speedRpm;
  std::vector<double> frequencyHz;
  WhirlDirection whirl = WhirlDirection::Unknown;
  CurveOrigin origin = CurveOrigin::Model;
};

/// A critical speed: where an excitation line n x crosses a natural frequency.
struct CriticalSpeedMarker
{
  QString label;
  double speedRpm = 0.0;
  double frequencyHz = 0.0;
};

struct CampbellData
{
  std::vector<CampbellCurve> curves;
  /// Excitation orders drawn as lines f = n * speedRpm / 60.
  std::vector<double> orders = { 1.0 };
  std::vector<CriticalSpeedMarker> criticalSpeeds;
  /// Speed range shown [rpm]; maxSpeedRpm <= 0 takes the curves' range.
  double minSpeedRpm = 0.0;
  double maxSpeedRpm = 0.0;
};

/// Spectra against speed or time: amplitude[row][k] at frequencyHz[k] for row value rows[row]
/// (speed in rpm or time in s, as rowTitle says).
struct WaterfallData
{
  /// What the map is of (channel and source), listed in the view's source chooser.
  QString name;
  QString unit = QStringLiteral("µm");
  QString rowTitle = QStringLiteral("Speed [rpm]");
  std::vector<double> frequencyHz;
  std::vector<double> rows;
  std::vector<std::vector<double>> amplitude;
};

/// A deflected shape along the shaft: complex x and y amplitudes per node (the shape at phase
/// angle wt is Re(x e^{i wt}), Re(y e^{i wt})). Mode shapes and operating deflection shapes alike.
struct ModeShapeCurve
{
  QString name;
  std::vector<std::complex<double>> x;
  std::vector<std::complex<double>> y;
  CurveOrigin origin = CurveOrigin::Model;
};

/// A labelled axial position shown on the mode-shape axis (bearing, disk, probe).
struct AxialMarker
{
  QString label;
  double positionM = 0.0;
};

struct ModeShapeData
{
  QString title;
  QString unit = QStringLiteral("normalised");
  std::vector<double> nodePositionsM;
  std::vector<ModeShapeCurve> curves;
  std::vector<AxialMarker> markers;
};

} // namespace rotortwin::views
