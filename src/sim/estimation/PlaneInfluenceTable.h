#pragma once
/// The twin's unbalance influence per disk plane, tabulated over speed for the tracking filter.
///
/// At a spin speed Omega, column d of H(Omega) (probes x disks, [m per kg m]) is the 1x reading
/// phasor of every probe for a forward unbalance of 1 kg m at phase 0 in disk plane d, from the
/// twin's reduced model (LiveResponseModel::planeInfluenceAt: the undamped modes below the
/// cut-off plus static corrections for unit loads at every disk and bearing node, gyroscopic
/// and bearing terms at that speed). Likewise the x and y phasors at the stations (the disks,
/// then the bearings). Phasors as in HarmonicLoad.h: r(t) = Re(R e^{i Omega t}), t = 0 at the
/// keyphasor, so R = A e^{-i phi} with A zero-to-peak and phi the Bently phase lag.
///
/// The table holds H at speeds 0, h, 2h, ... up to the model's maximum speed and returns H at a
/// measured speed by cubic Lagrange interpolation through the four nearest grid speeds (error
/// O(h^4 H^(4))): with h = 0.5 rpm it is 1.6e-4 of the largest |H| at the lightly damped
/// horizontal critical of the RK 4 two-disk model (1738 rpm; 1.2e-3 with h = 1 rpm, 6.2e-3
/// with h = 2 rpm) and below 1e-8 away from it (tests/estimation). One revolution then costs
/// 4 p d complex multiply-adds instead of an r x r complex factorisation. A grid speed is
/// computed the first time a stencil needs it (one factorisation, 60-90 us on the RK 4
/// models), so a run costs only the speeds it passes through and the table is ready at once;
/// `precompute` fills it all at construction (12000 factorisations for 6000 rpm, about 1 s).
/// Lazy filling makes at() and probesAt() modify the table: use one table from one thread.
/// The twin must outlive the table.

#include "sim/LiveResponseModel.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace rotortwin::sim::estimation
{

struct PlaneInfluenceTableOptions
{
  /// Grid step [rpm]; > 0.
  double speedStepRpm = 0.5;
  /// Compute every grid speed at construction instead of when first needed.
  bool precompute = false;
};

class PlaneInfluenceTable
{
public:
  /// Covers 0 to the model's maximum speed (lazily, see above). Throws std::invalid_argument for a
  /// step that is not positive and finite.
  PlaneInfluenceTable(const LiveResponseModel& twin, PlaneInfluenceTableOptions options = {});

  /// H and the station rows at a speed (interpolated). Throws std::invalid_argument outside
  /// 0 .. maxSpeedRpm() or for a speed that is not finite.
  PlaneInfluence at(double speedRpm) const;
  /// Probe rows only, written into `out` (probes x disks), without allocating after the first
  /// call; the filter's per-revolution path.
  void probesAt(double speedRpm, Eigen::MatrixXcd& out) const;

  double maxSpeedRpm() const { return m_maxSpeedRpm; }
  double speedStepRpm() const { return m_step; }
  Eigen::Index probeCount() const { return m_probes; }
  Eigen::Index planeCount() const { return m_planes; }
  Eigen::Index stationCount() const { return m_stations; }
  /// Grid speeds computed so far.
  std::size_t computedSpeeds() const { return m_computed; }

private:
  /// Index of the first of the four grid points and the four Lagrange weights.
  void stencil(double speedRpm, Eigen::Index& first, double (&weights)[4]) const;

  /// Computes grid column i (and, beyond the maximum speed, the two below it) if not done yet.
  void ensure(Eigen::Index i) const;

  const LiveResponseModel* m_twin = nullptr;
  double m_step = 0.5, m_maxSpeedRpm = 0.0;
  Eigen::Index m_probes = 0, m_planes = 0, m_stations = 0;
  /// One column per grid speed: probes (column-major p x d), stationX, stationY.
  mutable Eigen::MatrixXcd m_probeTable, m_stationXTable, m_stationYTable;
  mutable std::vector<bool> m_ready;
  mutable std::size_t m_computed = 0;
};

} // namespace rotortwin::sim::estimation
