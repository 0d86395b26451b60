#pragma once
/// What the 3D shaft view draws, with no VTK type in sight: the rotor's geometry and a motion
/// (a mode shape, an operating deflection shape, or time samples of a response).
///
/// Axes as everywhere in RotorTwin: z along the shaft from its left end, x horizontal, y vertical.

#include <QString>

#include <algorithm>
#include <complex>
#include <vector>

namespace rotortwin::model
{
struct Rotor;
struct Mesh;
} // namespace rotortwin::model

namespace rotortwin::views
{

struct ShaftTubeSection
{
  double zStartM = 0.0;
  double zEndM = 0.0;
  double outerDiameterStartM = 0.0;
  double outerDiameterEndM = 0.0;

  bool operator==(const ShaftTubeSection&) const = default;
};

struct ShaftDiskShape
{
  QString name;
  double positionM = 0.0;
  double outerDiameterM = 0.0;
  double widthM = 0.0;

  bool operator==(const ShaftDiskShape&) const = default;
};

struct ShaftBearingShape
{
  QString name;
  double positionM = 0.0;

  bool operator==(const ShaftBearingShape&) const = default;
};

struct ShaftProbeShape
{
  QString name;
  double positionM = 0.0;
  /// Measuring direction, degrees from +x towards +y.
  double angleDeg = 0.0;

  bool operator==(const ShaftProbeShape&) const = default;
};

struct ShaftGeometry
{
  std::vector<ShaftTubeSection> sections;
  std::vector<ShaftDiskShape> disks;
  std::vector<ShaftBearingShape> bearings;
  std::vector<ShaftProbeShape> probes;
  /// FE node positions [m]; the motion gives one displacement per node.
  std::vector<double> nodePositionsM;

  double lengthM() const { return sections.empty() ? 0.0 : sections.back().zEndM; }
  double maxDiameterM() const
  {
    double d = 0.0;
    for (const auto& s : sections)
      d = std::max({ d, s.outerDiameterStartM, s.outerDiameterEndM });
    return d;
  }

  /// The geometry of a rotor and its mesh. A disk given by mass only (no geometry) is drawn as a
  /// steel disk (7850 kg/m^3) 25 mm wide of the diameter that mass needs.
  static ShaftGeometry fromRotor(const model::Rotor& rotor, const model::Mesh& mesh);

  bool operator==(const ShaftGeometry&) const = default;
};

/// The motion to animate, per node of ShaftGeometry::nodePositionsM.
///
/// Harmonic: complex amplitudes X, Y per node; the displacement at phase angle wt is
/// x = Re(X e^{i wt}), y = Re(Y e^{i wt}). For an nx vector A cos(n Omega t - phi) (phase lag phi)
/// that is X = A e^{-i phi}. One animation cycle is one period; frequencyHz is for the label.
///
/// TimeSamples: x[k][node], y[k][node] at sample k, t = k / sampleRateHz; the animation plays
/// the samples in a loop.
struct ShaftMotion
{
  enum class Kind
  {
    None,
    Harmonic,
    TimeSamples
  };
  Kind kind = Kind::None;
  QString label;
  double frequencyHz = 0.0;
  std::vector<std::complex<double>> x;
  std::vector<std::complex<double>> y;
  double sampleRateHz = 0.0;
  std::vector<std::vector<double>> xSamples;
  std::vector<std::vector<double>> ySamples;

  /// Number of animation frames in one loop of a time-sample motion (0 for harmonic motion).
  std::size_t sampleCount() const { return xSamples.size(); }
};

} // namespace rotortwin::views
