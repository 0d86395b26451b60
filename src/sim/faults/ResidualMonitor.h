#pragma once
/// Residual monitor: compares measured nx vectors with the twin's at the same speed, per probe
/// and harmonic order, against thresholds learned from a healthy reference. The twin layer
/// turns the exceedances into findings (twin/ResidualFindings.h, by the rules below).
///
/// Phasors follow the Bently convention shared by model and measurement (HarmonicLoad.h,
/// signal/OrderTracking.h): P = A e^{-i phi}, A zero-to-peak [m], phi the phase lag in degrees.
/// Per probe p and order n the monitor reports
///   e   = |P_meas - P_twin|                      complex residual (needs a keyphasor), or
///         | |P_meas| - |P_twin| |                in magnitude-only mode (no phase reference);
///   e_A = | |P_meas| - |P_twin| |                amplitude residual (both modes);
///   dphi = phi_meas - phi_twin = -arg(P_meas conj(P_twin)), wrapped to (-180, 180] degrees
///         (so 359 deg against 1 deg is -2 deg, not 358), only where both amplitudes are above
///         the probe floor (a phase of noise means nothing), never in magnitude-only mode.
/// Thresholds, each learned per probe and order: from k >= 2 healthy reference records
/// mean(x) + sigmaFactor * std(x), from one record 2 x, for x = e, e_A and |dphi|; never below
/// floorM (probe noise and runout level) or phaseFloorDeg. Unlearned: e and e_A against
/// `fraction` of the twin amplitude (floor floorM), |dphi| against 30 degrees.
/// An order exceeds when e or |dphi| exceeds its threshold. Rules (thesis digest, "Fault
/// modelling"): a 1x exceedance points to unbalance (or a bow, when it is also there at slow
/// roll), 2x to misalignment (parallel) or a breathing crack, 3x to misalignment or looseness;
/// a 1x phase change at an unchanged amplitude is a moved unbalance (a changed angle of the
/// same mass), and the finding names the phase as its evidence. Confidence rises with the
/// exceedance ratio x = max(e / threshold, |dphi| / phase threshold): c = 1 - 1 / x (0 at the
/// threshold, 0.5 at twice it), weighted by the share of probes that exceed.

#include <complex>
#include <map>
#include <string>
#include <vector>

namespace rotortwin::sim::faults
{

/// nx values of one record: value[probe][order index] (orders as given to the monitor).
struct NxRecord
{
  double speedRpm = 0.0;
  std::vector<std::vector<std::complex<double>>> value;
};

struct ProbeOrderResidual
{
  std::string probe;
  int order = 1;
  double residualM = 0.0; ///< e (complex, or magnitude-only)
  double thresholdM = 0.0;
  double measuredM = 0.0, twinM = 0.0;
  /// Amplitude residual e_A and its threshold.
  double amplitudeResidualM = 0.0, amplitudeThresholdM = 0.0;
  /// Phase lags [deg, 0..360] and their wrapped difference dphi [deg, (-180, 180]].
  double measuredPhaseDeg = 0.0, twinPhaseDeg = 0.0, phaseDifferenceDeg = 0.0;
  double phaseThresholdDeg = 0.0;
  /// False in magnitude-only mode or when an amplitude is below the floor.
  bool phaseValid = false;
  bool phaseExceeded = false;
  bool amplitudeExceeded = false;
  /// e or |dphi| above its threshold.
  bool exceeded = false;
};

class ResidualMonitor
{
public:
  ResidualMonitor(std::vector<std::string> probes,
                  std::vector<int> orders,
                  bool magnitudeOnly = false,
                  double sigmaFactor = 3.0,
                  double floorM = 2e-6,
                  double phaseFloorDeg = 5.0);

  /// Learn thresholds from healthy records, each with the twin's record at the same speed.
  /// Throws std::invalid_argument for mismatched sizes or no records.
  void learn(const std::vector<NxRecord>& healthy, const std::vector<NxRecord>& twin);
  /// Without learning: a threshold of `fraction` of the twin amplitude (floor floorM).
  void setRelativeThreshold(double fraction) { m_relative = fraction; }
  bool learned() const { return !m_threshold.empty(); }
  bool magnitudeOnly() const { return m_magnitudeOnly; }

  std::vector<ProbeOrderResidual> evaluate(const NxRecord& measured, const NxRecord& twin) const;

  const std::vector<std::string>& probes() const { return m_probes; }
  const std::vector<int>& orders() const { return m_orders; }

private:
  double residual(std::complex<double> m, std::complex<double> t) const;
  /// dphi in degrees, or NaN when the phase is not comparable (see above).
  double phaseDifference(std::complex<double> m, std::complex<double> t) const;
  void check(const NxRecord& r, const std::string& what) const;

  std::vector<std::string> m_probes;
  std::vector<int> m_orders;
  bool m_magnitudeOnly;
  double m_sigma, m_floor, m_phaseFloor;
  double m_relative = 0.25;
  std::vector<std::vector<double>> m_threshold;      ///< e, [probe][order]
  std::vector<std::vector<double>> m_ampThreshold;   ///< e_A
  std::vector<std::vector<double>> m_phaseThreshold; ///< |dphi| [deg]
};

/// The twin's record from a fault response (FaultModel.h): its phasors at the given orders in
/// the response's probe order (0 for an order it does not have).
struct FaultResponse;
NxRecord twinRecord(const FaultResponse& response, const std::vector<int>& orders);

} // namespace rotortwin::sim::faults
