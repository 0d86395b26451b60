#pragma once
/// Processed measurements as data of their own: tables of synchronous vectors (1X, 2X, ...)
/// per speed and probe, as acquisition software exports them (an ADRE-style Bode/polar export,
/// or one row of vectors per acquisition). No raw time series is needed.
///
/// Phasor convention (the project's, HarmonicLoad.h and docs/architecture.md): a vector R of
/// order n at a probe means the reading r(t) = Re(R e^{i n Omega t}) with t = 0 at the
/// keyphasor pulse, |R| zero-to-peak in metres, and the Bently phase lag phi = -arg R in
/// degrees. A file states its own convention in a VectorColumnMapping and the reader converts:
///   amplitude A in `unit` (mil, um, mm, m), `scale` pk (zero-to-peak) or pk-pk, so that
///     |R| = A * metresPerUnit / (pk-pk ? 2 : 1);
///   phase p in degrees, `phase` sense "lag" (the Bently lag: arg = -p) or "lead" (the angle
///     of the phasor itself, arg = +p; e.g. the angle of 2 mean(x e^{-i theta}));
///   or `real`/`imag` columns: the phasor re + i im in the same unit and scale;
///   `conjugated`: the file's phasor is the complex conjugate of R (its phase runs the other
///     way), R = conj(file phasor).
/// The keyphasor reference (which edge, which mark) is kept as text with the table: vectors
/// with different keyphasor references do not compare.
///
/// Mapping files (JSON, docs/vector-tables.md):
///   { "name": "...", "keyphasor": "falling edge at -1 V, 1 per rev",
///     "speed_column": "rpm", "unit": "mil", "scale": "pk", "phase": "lag", "conjugated": false,
///     "run_columns": ["condition_id", "speed_id", "acq_idx"],
///     "attribute_columns": ["U1_re", "U1_im"],
///     "vectors": [ { "probe": "X1", "order": 1, "amplitude": "amp_1x", "phase": "phase_1x_deg" },
///                  { "probe": "Y1", "order": 1, "real": "y_re", "imag": "y_im" },
///                  { "probe_column": "probe", "order_column": "order",
///                    "amplitude": "amp", "phase": "phase" } ] }
/// Each entry of "vectors" reads one vector per row (a wide table has several). A vector entry
/// may override "unit", "scale", "phase_sense" and "conjugated".

#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotortwin::io
{

enum class AmplitudeUnit
{
  Mil,
  Micrometre,
  Millimetre,
  Metre
};

enum class AmplitudeScale
{
  Peak,      ///< zero-to-peak
  PeakToPeak ///< twice the zero-to-peak value
};

enum class PhaseSense
{
  Lag, ///< Bently phase lag: arg R = -phase
  Lead ///< the phasor's own angle: arg R = +phase
};

/// Metres per unit: mil 25.4e-6, um 1e-6, mm 1e-3, m 1.
double metresPer(AmplitudeUnit unit);
/// "mil", "um" (also "µm", "micrometre"), "mm", "m"; std::nullopt for anything else.
std::optional<AmplitudeUnit> parseAmplitudeUnit(std::string_view text);
std::string unitName(AmplitudeUnit unit);

/// Where one vector of a row comes from.
struct VectorColumns
{
  std::string probe;       ///< fixed probe name, or empty when probeColumn names it per row
  std::string probeColumn; ///< column holding the probe name
  int order = 1;           ///< fixed order, unless orderColumn is set
  std::string orderColumn;
  std::string amplitudeColumn, phaseColumn; ///< polar form ...
  std::string realColumn, imagColumn;       ///< ... or rectangular form
  std::optional<AmplitudeUnit> unit;        ///< overrides the mapping's
  std::optional<AmplitudeScale> scale;
  std::optional<PhaseSense> phaseSense;
  std::optional<bool> conjugated;
};

struct VectorColumnMapping
{
  std::string name;
  std::string keyphasor; ///< the keyphasor reference, as text
  std::string speedColumn;
  AmplitudeUnit unit = AmplitudeUnit::Metre;
  AmplitudeScale scale = AmplitudeScale::Peak;
  PhaseSense phaseSense = PhaseSense::Lag;
  bool conjugated = false;
  /// Columns whose values, joined by '/', name the run (acquisition) of a row.
  std::vector<std::string> runColumns;
  /// Further columns kept with each row as text (e.g. the known added unbalance).
  std::vector<std::string> attributeColumns;
  std::vector<VectorColumns> vectors;
  /// Notes shown with the table: what the mapping assumes that the file does not say.
  std::vector<std::string> notes;
};

/// Parses a mapping file's text; throws RigLogError naming `fileName` and the field.
VectorColumnMapping parseVectorMapping(std::string_view jsonText, const std::string& fileName);

/// Mappings shipped with RotorTwin, by name:
///   "rotortwin-vectors"   the table `rotortwin-cli vectors --out` writes (writeVectorTable)
///   "rk4-campaign-runup"  runup_bode.csv of the RK 4 unbalance campaign (plane 1 X assumed)
///   "rk4-campaign-features" features-train.csv of the same campaign (4 probes, 1X)
///   "rk4-campaign-response" the same file's response to the added mass (1X minus the mean
///                         of the balanced baseline at the same speed): what balancing reads;
///                         never chosen by the header (the 1X mapping above matches first)
std::vector<std::string> shippedVectorMappingNames();
/// Throws std::invalid_argument for an unknown name (the message lists the known ones).
VectorColumnMapping shippedVectorMapping(const std::string& name);
/// The first shipped mapping whose columns are all present in this header line, if any.
std::optional<VectorColumnMapping> detectVectorMapping(const std::vector<std::string>& header);

/// One synchronous vector read from a row.
struct MeasuredVector
{
  std::size_t row = 0;  ///< index into VectorTable::rowAttributes / rowRuns
  std::size_t line = 0; ///< 1-based line in the file
  double speedRpm = 0.0;
  std::string probe;
  int order = 1;
  std::complex<double> phasorM; ///< project convention (see above), metres zero-to-peak

  double amplitudeM() const { return std::abs(phasorM); }
  /// Bently phase lag in degrees, 0..360.
  double phaseLagDeg() const;
};

struct VectorTable
{
  std::string sourcePath;
  std::string mappingName;
  std::string keyphasor;
  std::vector<std::string> notes;
  std::vector<std::string> attributeNames;
  std::vector<std::string> rowRuns;                    ///< per data row
  std::vector<std::vector<std::string>> rowAttributes; ///< per data row, as attributeNames
  std::vector<MeasuredVector> vectors;

  /// Every vector of this probe and order, in file order.
  std::vector<MeasuredVector> select(const std::string& probe, int order) const;
  /// The probe names in order of first appearance.
  std::vector<std::string> probes() const;
  /// The attribute of a row as a number; std::nullopt when missing or empty.
  std::optional<double> attributeNumber(std::size_t row, const std::string& name) const;
};

/// Reads a CSV (comma, semicolon or tab separated; '#' comment lines before the header; the
/// first other line is the header). Without a mapping the header picks a shipped one
/// (detectVectorMapping). Bad input (a missing column, text in a number column, an empty
/// amplitude, a ragged row, an unknown probe or order, no data) throws RigLogError with the
/// file and line (and column).
VectorTable readVectorTable(const std::string& path,
                            const std::optional<VectorColumnMapping>& mapping = std::nullopt);
/// The same on text in memory; `sourceName` names it in errors.
VectorTable parseVectorTable(std::string_view text,
                             const std::string& sourceName,
                             const std::optional<VectorColumnMapping>& mapping = std::nullopt);

/// Writes the table in the shipped "rotortwin-vectors" layout:
///   # rotortwin vector table; keyphasor: ...
///   run,speed_rpm,probe,order,amplitude_um_pk,phase_lag_deg
/// (micrometres zero-to-peak, Bently lag), numbers with 17 significant digits so that reading
/// gives the same vectors. Written atomically (io/AtomicFile.h); throws RigLogError naming the
/// file and the system's reason when it cannot be written.
void writeVectorTable(const VectorTable& table, const std::string& path);
std::string formatVectorTable(const VectorTable& table);

} // namespace rotortwin::io
