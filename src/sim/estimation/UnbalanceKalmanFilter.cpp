#include "sim/estimation/UnbalanceKalmanFilter.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rotortwin::sim::estimation
{

UnbalanceKalmanFilter::UnbalanceKalmanFilter(const Eigen::VectorXcd& initialKgM,
                                             double initialStdKgM)
{
  if (initialKgM.size() == 0)
    throw std::invalid_argument("unbalance filter: the twin has no disk plane");
  if (!initialKgM.allFinite())
    throw std::invalid_argument("unbalance filter: the initial unbalance is not finite");
  if (!std::isfinite(initialStdKgM) || !(initialStdKgM > 0))
    throw std::invalid_argument("unbalance filter: the initial standard deviation must be "
                                "positive");
  m_u = initialKgM;
  m_P = Eigen::MatrixXcd::Identity(m_u.size(), m_u.size()) * (initialStdKgM * initialStdKgM);
}

void UnbalanceKalmanFilter::predict(double q, double dtS)
{
  if (!std::isfinite(q) || q < 0 || !std::isfinite(dtS) || dtS < 0)
    throw std::invalid_argument("unbalance filter: random-walk variance and time step must be "
                                "finite and >= 0");
  m_P.diagonal().array() += q * dtS;
}

void UnbalanceKalmanFilter::inflate(const Eigen::VectorXd& added)
{
  if (added.size() != m_u.size() || !added.allFinite() || (added.array() < 0).any())
    throw std::invalid_argument("unbalance filter: one finite, non-negative variance per plane "
                                "needed");
  m_P.diagonal() += added.cast<std::complex<double>>();
}

UnbalanceFilterUpdate UnbalanceKalmanFilter::update(const Eigen::MatrixXcd& H,
                                                    const Eigen::VectorXcd& y,
                                                    const Eigen::VectorXd& R)
{
  const Eigen::Index probes = H.rows(), planes = m_u.size();
  if (H.cols() != planes || y.size() != probes || R.size() != probes)
    throw std::invalid_argument("unbalance filter: influence, measurement and noise sizes do not "
                                "match");
  UnbalanceFilterUpdate out;
  out.prediction = H * m_u;
  out.innovation = Eigen::VectorXcd::Constant(
    probes, std::complex<double>(std::numeric_limits<double>::quiet_NaN(), 0));
  // The probes that measured this revolution.
  Eigen::Index m = 0;
  for (Eigen::Index i = 0; i < probes; ++i)
    m += std::isfinite(y(i).real()) && std::isfinite(y(i).imag()) && R(i) > 0;
  out.measured = static_cast<int>(m);
  out.informationInnovation = Eigen::VectorXcd::Zero(planes);
  out.information = Eigen::MatrixXcd::Zero(planes, planes);
  if (m == 0)
    return out;
  m_H.resize(m, planes);
  m_nu.resize(m);
  Eigen::VectorXd r(m);
  for (Eigen::Index i = 0, k = 0; i < probes; ++i)
  {
    if (!(std::isfinite(y(i).real()) && std::isfinite(y(i).imag()) && R(i) > 0))
      continue;
    m_H.row(k) = H.row(i);
    m_nu(k) = y(i) - out.prediction(i);
    out.innovation(i) = m_nu(k);
    r(k) = R(i);
    ++k;
  }
  m_PHt.noalias() = m_P * m_H.adjoint();
  m_S.noalias() = m_H * m_PHt;
  m_S.diagonal() += r.cast<std::complex<double>>();
  const Eigen::LLT<Eigen::MatrixXcd> llt(m_S);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("unbalance filter: the innovation covariance is not positive "
                             "definite");
  // K = P H^H S^-1 = (S^-1 H P)^H since S and P are Hermitian.
  m_K = llt.solve(m_PHt.adjoint()).adjoint();
  const Eigen::VectorXcd whitened = llt.solve(m_nu);
  out.nis = m_nu.dot(whitened).real();
  out.informationInnovation.noalias() = m_H.adjoint() * whitened;
  out.information.noalias() = m_H.adjoint() * llt.solve(m_H);
  m_u.noalias() += m_K * m_nu;
  m_IKH = -m_K * m_H;
  m_IKH.diagonal().array() += 1.0;
  const Eigen::MatrixXcd P = m_IKH * m_P * m_IKH.adjoint() +
                             m_K * r.cast<std::complex<double>>().asDiagonal() * m_K.adjoint();
  // Hermitian to the last bit.
  m_P = 0.5 * (P + P.adjoint());
  return out;
}

} // namespace rotortwin::sim::estimation
