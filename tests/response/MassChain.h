#pragma once
/// The 40-DOF test chain shared by the reduced-basis tests (harmonic and time response).

#include "sim/RotorSystem.h"

#include <Eigen/Dense>

namespace rotortwin::test
{

struct MassChainOptions
{
  /// Add a skew gyroscope-like coupling G(2i, 2i+1) = -G(2i+1, 2i) = 1e-3 (i mod 3).
  bool gyroscopic = false;
  /// Cross-coupled bearing term K(x0, y0) [N/m] (makes K non-symmetric); zero for none.
  double crossCouplingNPerM = 0.0;
};

/// `masses` point masses in x and y, DOF 2i = x_i, 2i+1 = y_i: masses 0.1 + 0.01 i kg, springs of
/// 1e6 N/m between neighbours, bearings of 2e5 N/m at both ends, damping C = 1e-4 K + 2 M
/// (K including the cross-coupling).
inline sim::SystemMatrices massChain(int masses, MassChainOptions options = {})
{
  const int n = 2 * masses;
  sim::SystemMatrices s;
  s.M = Eigen::MatrixXd::Zero(n, n);
  s.K = Eigen::MatrixXd::Zero(n, n);
  s.G = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < masses; ++i)
    for (int d = 0; d < 2; ++d)
    {
      const int a = 2 * i + d;
      s.M(a, a) = 0.1 + 0.01 * i;
      if (i == 0 || i == masses - 1)
        s.K(a, a) += 2e5;
      if (i + 1 < masses)
      {
        const int b = 2 * (i + 1) + d;
        s.K(a, a) += 1e6;
        s.K(b, b) += 1e6;
        s.K(a, b) -= 1e6;
        s.K(b, a) -= 1e6;
      }
    }
  if (options.gyroscopic)
    for (int i = 0; i < masses; ++i)
    {
      s.G(2 * i, 2 * i + 1) = 1e-3 * (i % 3);
      s.G(2 * i + 1, 2 * i) = -1e-3 * (i % 3);
    }
  s.K(0, 1) += options.crossCouplingNPerM;
  s.C = 1e-4 * s.K + 2.0 * s.M;
  return s;
}

} // namespace rotortwin::test
