#include "sim/ResponseSystem.h"
#include "core/Conventions.h"

#include "sim/RotorAssembler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim
{

ResponseSystem::ResponseSystem(const SystemMatrices& matrices)
  : ResponseSystem(matrices.M, matrices.G, { 0.0 }, { matrices.K }, { matrices.C })
{
}

ResponseSystem::ResponseSystem(Eigen::MatrixXd M,
                               Eigen::MatrixXd G,
                               std::vector<double> breakpointsRadPerS,
                               std::vector<Eigen::MatrixXd> K,
                               std::vector<Eigen::MatrixXd> C)
  : m_M(std::move(M))
  , m_G(std::move(G))
  , m_breaks(std::move(breakpointsRadPerS))
  , m_K(std::move(K))
  , m_C(std::move(C))
{
  const Eigen::Index n = m_M.rows();
  if (m_M.cols() != n || n == 0)
    throw std::invalid_argument("ResponseSystem: M must be square and non-empty");
  if (m_G.size() == 0)
    m_G = Eigen::MatrixXd::Zero(n, n);
  if (m_G.rows() != n || m_G.cols() != n)
    throw std::invalid_argument("ResponseSystem: G has the wrong size");
  if (m_breaks.empty() || m_K.size() != m_breaks.size() || m_C.size() != m_breaks.size())
    throw std::invalid_argument("ResponseSystem: one K and one C per breakpoint speed needed");
  for (std::size_t i = 0; i < m_K.size(); ++i)
  {
    if (m_C[i].size() == 0)
      m_C[i] = Eigen::MatrixXd::Zero(n, n);
    if (m_K[i].rows() != n || m_K[i].cols() != n || m_C[i].rows() != n || m_C[i].cols() != n)
      throw std::invalid_argument("ResponseSystem: K or C has the wrong size");
    if (i > 0 && !(m_breaks[i] > m_breaks[i - 1]))
      throw std::invalid_argument("ResponseSystem: breakpoint speeds must ascend");
  }
  if (!m_M.allFinite() || !m_G.allFinite())
    throw std::invalid_argument("ResponseSystem: M or G is not finite");
  for (std::size_t i = 0; i < m_K.size(); ++i)
    if (!m_K[i].allFinite() || !m_C[i].allFinite())
      throw std::invalid_argument("ResponseSystem: K or C is not finite");
}

ResponseSystem ResponseSystem::fromAssembler(const RotorAssembler& assembler)
{
  std::vector<double> rpm;
  for (const auto& b : assembler.rotor().bearings)
    if (b.speedsRpm.size() == b.coefficients.size() && b.coefficients.size() > 1)
      rpm.insert(rpm.end(), b.speedsRpm.begin(), b.speedsRpm.end());
  std::sort(rpm.begin(), rpm.end());
  rpm.erase(std::unique(rpm.begin(),
                        rpm.end(),
                        [](double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + a); }),
            rpm.end());
  if (rpm.empty())
    rpm.push_back(0.0);
  const SystemMatrices first = assembler.at(rpm.front());
  std::vector<double> breaks;
  std::vector<Eigen::MatrixXd> K, C;
  for (double s : rpm)
  {
    SystemMatrices m = s == rpm.front() ? first : assembler.at(s);
    breaks.push_back(radPerSFromRpm(s));
    K.push_back(std::move(m.K));
    C.push_back(std::move(m.C));
  }
  // assembler.at() includes Omega K_c at each breakpoint; the family adds it itself instead.
  const bool circulatory = assembler.hasRotatingDamping();
  if (circulatory)
    for (std::size_t i = 0; i < K.size(); ++i)
      K[i] -= breaks[i] * assembler.circulatoryPerRadPerS();
  ResponseSystem system(first.M, first.G, std::move(breaks), std::move(K), std::move(C));
  if (circulatory)
    system.setCirculatory(assembler.circulatoryPerRadPerS());
  return system;
}

void ResponseSystem::setCirculatory(Eigen::MatrixXd circulatoryPerRadPerS)
{
  if (circulatoryPerRadPerS.size() != 0 &&
      (circulatoryPerRadPerS.rows() != size() || circulatoryPerRadPerS.cols() != size() ||
       !circulatoryPerRadPerS.allFinite()))
    throw std::invalid_argument("ResponseSystem: circulatory matrix has the wrong size");
  m_Kc = std::move(circulatoryPerRadPerS);
}

void ResponseSystem::stiffnessDampingAt(double omega, Eigen::MatrixXd& K, Eigen::MatrixXd& C) const
{
  interpolatedAt(omega, K, C);
  if (m_Kc.size() != 0)
    K += omega * m_Kc;
}

void ResponseSystem::interpolatedAt(double omega, Eigen::MatrixXd& K, Eigen::MatrixXd& C) const
{
  if (m_K.size() == 1 || omega <= m_breaks.front())
  {
    K = m_K.front();
    C = m_C.front();
    return;
  }
  if (omega >= m_breaks.back())
  {
    K = m_K.back();
    C = m_C.back();
    return;
  }
  const auto upper = std::upper_bound(m_breaks.begin(), m_breaks.end(), omega);
  const auto i = static_cast<std::size_t>(upper - m_breaks.begin());
  const double t = (omega - m_breaks[i - 1]) / (m_breaks[i] - m_breaks[i - 1]);
  K = (1.0 - t) * m_K[i - 1] + t * m_K[i];
  C = (1.0 - t) * m_C[i - 1] + t * m_C[i];
}

SystemMatrices ResponseSystem::at(double omega) const
{
  SystemMatrices s;
  s.M = m_M;
  s.G = m_G;
  stiffnessDampingAt(omega, s.K, s.C);
  return s;
}

ResponseSystem ResponseSystem::projected(const Eigen::MatrixXd& basis) const
{
  if (basis.rows() != size())
    throw std::invalid_argument("ResponseSystem::projected: basis rows != system size");
  auto project = [&](const Eigen::MatrixXd& X) -> Eigen::MatrixXd
  { return basis.transpose() * X * basis; };
  std::vector<Eigen::MatrixXd> K, C;
  for (std::size_t i = 0; i < m_K.size(); ++i)
  {
    K.push_back(project(m_K[i]));
    C.push_back(project(m_C[i]));
  }
  ResponseSystem r(project(m_M), project(m_G), m_breaks, std::move(K), std::move(C));
  if (m_Kc.size() != 0)
    r.setCirculatory(project(m_Kc));
  return r;
}

ResponseSystem ResponseSystem::restricted(const std::vector<Eigen::Index>& dofs) const
{
  for (Eigen::Index d : dofs)
    if (d < 0 || d >= size())
      throw std::invalid_argument("ResponseSystem::restricted: DOF index outside the system");
  auto pick = [&](const Eigen::MatrixXd& X) -> Eigen::MatrixXd { return X(dofs, dofs); };
  std::vector<Eigen::MatrixXd> K, C;
  for (std::size_t i = 0; i < m_K.size(); ++i)
  {
    K.push_back(pick(m_K[i]));
    C.push_back(pick(m_C[i]));
  }
  ResponseSystem r(pick(m_M), pick(m_G), m_breaks, std::move(K), std::move(C));
  if (m_Kc.size() != 0)
    r.setCirculatory(pick(m_Kc));
  return r;
}

} // namespace rotortwin::sim
