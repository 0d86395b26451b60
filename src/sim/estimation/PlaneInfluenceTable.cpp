#include "sim/estimation/PlaneInfluenceTable.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotortwin::sim::estimation
{

PlaneInfluenceTable::PlaneInfluenceTable(const LiveResponseModel& twin,
                                         PlaneInfluenceTableOptions options)
{
  if (!std::isfinite(options.speedStepRpm) || !(options.speedStepRpm > 0))
    throw std::invalid_argument("influence table: the speed step must be positive");
  m_step = options.speedStepRpm;
  m_maxSpeedRpm = twin.settings().maxSpeedRpm;
  if (!(m_maxSpeedRpm >= 3.0 * m_step))
    throw std::invalid_argument("influence table: the maximum speed must be at least three speed "
                                "steps");
  // Grid 0, h, 2h, ... up to the first point at or beyond the maximum, plus one more, so that
  // every speed in 0 .. max has a four-point stencil.
  const auto count = static_cast<Eigen::Index>(std::ceil(m_maxSpeedRpm / m_step)) + 2;
  m_twin = &twin;
  const PlaneInfluence h = twin.planeInfluenceAt(0.0);
  m_probes = h.probes.rows();
  m_planes = h.probes.cols();
  m_stations = h.stationX.rows();
  m_probeTable.resize(m_probes * m_planes, count);
  m_stationXTable.resize(m_stations * m_planes, count);
  m_stationYTable.resize(m_stations * m_planes, count);
  m_ready.assign(static_cast<std::size_t>(count), false);
  if (options.precompute)
    for (Eigen::Index k = 0; k < count; ++k)
      ensure(k);
}

void PlaneInfluenceTable::ensure(Eigen::Index i) const
{
  if (m_ready[static_cast<std::size_t>(i)])
    return;
  const double gridSpeed = static_cast<double>(i) * m_step;
  if (gridSpeed > m_maxSpeedRpm)
  {
    // Beyond what the model covers: linear extrapolation from the last two points (only ever
    // weighted by the cubic stencil next to the maximum speed).
    ensure(i - 1);
    ensure(i - 2);
    m_probeTable.col(i) = 2.0 * m_probeTable.col(i - 1) - m_probeTable.col(i - 2);
    m_stationXTable.col(i) = 2.0 * m_stationXTable.col(i - 1) - m_stationXTable.col(i - 2);
    m_stationYTable.col(i) = 2.0 * m_stationYTable.col(i - 1) - m_stationYTable.col(i - 2);
  }
  else
  {
    const PlaneInfluence h = m_twin->planeInfluenceAt(gridSpeed);
    m_probeTable.col(i) = h.probes.reshaped();
    m_stationXTable.col(i) = h.stationX.reshaped();
    m_stationYTable.col(i) = h.stationY.reshaped();
  }
  m_ready[static_cast<std::size_t>(i)] = true;
  ++m_computed;
}

void PlaneInfluenceTable::stencil(double speedRpm, Eigen::Index& first, double (&w)[4]) const
{
  if (!std::isfinite(speedRpm) || speedRpm < 0 || speedRpm > m_maxSpeedRpm * (1 + 1e-12))
    throw std::invalid_argument("influence table: speed " + std::to_string(speedRpm) +
                                " rpm is outside 0 .. " + std::to_string(m_maxSpeedRpm) + " rpm");
  const double x = speedRpm / m_step;
  const auto last = m_probeTable.cols() - 1;
  // Four points i0 .. i0+3 around x with x in [i0+1, i0+2]; at the low end i0 = 0 (x in [0, 1]
  // is then between the first and second point: the stencil is one-sided).
  Eigen::Index i0 = static_cast<Eigen::Index>(std::floor(x)) - 1;
  i0 = std::clamp<Eigen::Index>(i0, 0, last - 3);
  first = i0;
  const double t = x - static_cast<double>(i0); // position within the stencil, nodes 0..3
  w[0] = -(t - 1) * (t - 2) * (t - 3) / 6.0;
  w[1] = t * (t - 2) * (t - 3) / 2.0;
  w[2] = -t * (t - 1) * (t - 3) / 2.0;
  w[3] = t * (t - 1) * (t - 2) / 6.0;
}

void PlaneInfluenceTable::probesAt(double speedRpm, Eigen::MatrixXcd& out) const
{
  Eigen::Index i0 = 0;
  double w[4];
  stencil(speedRpm, i0, w);
  for (Eigen::Index k = 0; k < 4; ++k)
    ensure(i0 + k);
  out.resize(m_probes, m_planes);
  out.reshaped() = w[0] * m_probeTable.col(i0) + w[1] * m_probeTable.col(i0 + 1) +
                   w[2] * m_probeTable.col(i0 + 2) + w[3] * m_probeTable.col(i0 + 3);
}

PlaneInfluence PlaneInfluenceTable::at(double speedRpm) const
{
  Eigen::Index i0 = 0;
  double w[4];
  stencil(speedRpm, i0, w);
  for (Eigen::Index k = 0; k < 4; ++k)
    ensure(i0 + k);
  auto blend = [&](const Eigen::MatrixXcd& table, Eigen::Index rows)
  {
    Eigen::MatrixXcd m(rows, m_planes);
    m.reshaped() = w[0] * table.col(i0) + w[1] * table.col(i0 + 1) + w[2] * table.col(i0 + 2) +
                   w[3] * table.col(i0 + 3);
    return m;
  };
  PlaneInfluence out;
  out.speedRpm = speedRpm;
  out.probes = blend(m_probeTable, m_probes);
  out.stationX = blend(m_stationXTable, m_stations);
  out.stationY = blend(m_stationYTable, m_stations);
  return out;
}

} // namespace rotortwin::sim::estimation
