#include "sim/updating/RunUpFit.h"
#include "core/Conventions.h"

#include "sim/DynamicStiffness.h"
#include "sim/HarmonicLoad.h"
#include "sim/ParameterPath.h"
#include "sim/ResponseBasis.h"
#include "sim/ResponseSystem.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim::updating
{

namespace
{
constexpr double kRpmToRadPerS = radPerSFromRpm(1.0);
using Complex = std::complex<double>;
} // namespace

struct RunUpFit::Parameter
{
  enum class Kind
  {
    LogPath,      ///< value = start * exp(p)
    ModalDamping, ///< modal damping ratio = start * exp(p)
    DiskPosition, ///< z = start + p [m]
    ChannelAngle  ///< a = start + p [deg]
  };
  Kind kind = Kind::LogPath;
  std::string name, unit;
  std::string path; ///< LogPath
  std::size_t disk = 0;
  double start = 0.0;
  double bound = 0.0; ///< |p| <= bound
  double step = 1e-4; ///< finite-difference step in p

  double valueAt(double p) const
  {
    return kind == Kind::LogPath || kind == Kind::ModalDamping ? start * std::exp(p) : start + p;
  }
};

struct RunUpFit::Evaluation
{
  Eigen::VectorXd residual; ///< 2N: real parts, then imaginary parts
  Eigen::VectorXcd linear;  ///< U_d per disk, then r
  Eigen::MatrixXcd columns; ///< N x (D + runout): weighted model columns
  std::vector<Complex> model;
};

RunUpFit::RunUpFit(model::Rotor nominal, std::vector<RunUpSample> samples, RunUpFitSettings s)
  : m_nominal(std::move(nominal))
  , m_samples(std::move(samples))
  , m_settings(std::move(s))
{
  if (m_samples.empty())
    throw std::invalid_argument("run-up fit: no measured vectors in the speed range");
  if (m_nominal.disks.empty())
    throw std::invalid_argument("run-up fit: the model has no disk to carry the unbalance");
  const auto probe =
    std::find_if(m_nominal.probes.begin(),
                 m_nominal.probes.end(),
                 [&](const model::Probe& p) { return p.name == m_settings.probe; });
  if (probe == m_nominal.probes.end())
    throw std::invalid_argument("run-up fit: the model has no probe '" + m_settings.probe + "'");
  m_probePositionM = probe->positionM;
  m_angleStartDeg =
    std::isnan(m_settings.channelAngleDeg) ? probe->angleDeg : m_settings.channelAngleDeg;
  for (const auto& s : m_samples)
    if (!(s.speedRpm > 0.0) || !std::isfinite(std::abs(s.phasorM)))
      throw std::invalid_argument("run-up fit: a measured vector has no valid speed or value");
  // The model's own unbalances are replaced by the fitted ones.
  m_nominal.unbalances.clear();

  for (const std::string& path : m_settings.paths)
  {
    const ParameterPath pp(path, m_nominal);
    Parameter p;
    p.kind = Parameter::Kind::LogPath;
    p.name = path;
    p.unit = path.find("_n_per_m") != std::string::npos     ? "N/m"
             : path.find("_n_s_per_m") != std::string::npos ? "N s/m"
                                                            : "";
    p.path = path;
    p.start = pp.value(m_nominal);
    if (!(p.start > 0.0))
      throw std::invalid_argument("run-up fit: '" + path +
                                  "' is zero in the model; a log-scaled parameter needs a start");
    p.bound = m_settings.logBound;
    m_parameters.push_back(p);
  }
  if (m_settings.fitModalDamping)
  {
    Parameter p;
    p.kind = Parameter::Kind::ModalDamping;
    p.name = "modal_damping_ratio";
    p.start = m_nominal.modalDampingRatio > 0.0 ? m_nominal.modalDampingRatio
                                                : m_settings.modalDampingStart;
    p.bound = m_settings.logBound;
    m_parameters.push_back(p);
  }
  if (m_settings.diskPositionToleranceM > 0.0)
    for (std::size_t d = 0; d < m_nominal.disks.size(); ++d)
    {
      Parameter p;
      p.kind = Parameter::Kind::DiskPosition;
      p.name = "disks/" + std::to_string(d) + "/position_m";
      p.unit = "m";
      p.disk = d;
      p.start = m_nominal.disks[d].positionM;
      p.bound = m_settings.diskPositionToleranceM;
      p.step = 1e-5;
      m_parameters.push_back(p);
    }
  if (m_settings.fitChannelAngle)
  {
    Parameter p;
    p.kind = Parameter::Kind::ChannelAngle;
    p.name = "channel direction (probe " + m_settings.probe + ")";
    p.unit = "deg";
    p.start = m_angleStartDeg;
    p.bound = m_settings.channelAngleBoundDeg;
    p.step = 1e-3;
    m_parameters.push_back(p);
  }
}

RunUpFit::~RunUpFit() = default;

model::Rotor RunUpFit::rotorAt(const Eigen::VectorXd& p) const
{
  model::Rotor r = m_nominal;
  for (std::size_t i = 0; i < m_parameters.size(); ++i)
  {
    const Parameter& q = m_parameters[i];
    const double v = q.valueAt(p(static_cast<Eigen::Index>(i)));
    switch (q.kind)
    {
      case Parameter::Kind::LogPath:
        ParameterPath(q.path, r).set(r, v);
        break;
      case Parameter::Kind::ModalDamping:
        r.modalDampingRatio = v;
        break;
      case Parameter::Kind::DiskPosition:
        r.disks[q.disk].positionM = v;
        break;
      case Parameter::Kind::ChannelAngle:
        break;
    }
  }
  return r;
}

double RunUpFit::angleAt(const Eigen::VectorXd& p) const
{
  for (std::size_t i = 0; i < m_parameters.size(); ++i)
    if (m_parameters[i].kind == Parameter::Kind::ChannelAngle)
      return m_parameters[i].valueAt(p(static_cast<Eigen::Index>(i)));
  return m_angleStartDeg;
}

RunUpFit::DiskResponses RunUpFit::diskResponses(const model::Rotor& rotor,
                                                double positionM,
                                                const std::vector<double>& speedsRpm)
{
  return diskResponses(rotor, positionM, speedsRpm, nullptr, false);
}

/// The reduced model the fit solves: the rotor's response system projected on its basis (modal
/// damping on the kept modes), the unit forward unbalance of each disk in reduced coordinates
/// (per Omega^2) and the x and y rows of a position.
struct RunUpFit::ReducedModel
{
  ResponseSystem system;
  Eigen::MatrixXcd forcing; ///< r x disks
  Eigen::RowVectorXd rowX, rowY;
};

RunUpFit::ReducedModel RunUpFit::reducedModel(const model::Rotor& rotorIn,
                                              double positionM,
                                              double maxRpm,
                                              BasisCache* cache,
                                              bool reuse)
{
  model::Rotor rotor = rotorIn;
  rotor.unbalances.clear();
  // The modal damping is applied in the basis (its modes are the undamped modes of the
  // standing rotor that the assembler would use): one eigen-solution per evaluation instead of
  // two. The correction vectors get none, i.e. the truncated modes stay undamped.
  const double zetaModal = rotor.modalDampingRatio;
  rotor.modalDampingRatio = 0.0;
  const RotorAssembler assembler(rotor);
  const ResponseSystem system = ResponseSystem::fromAssembler(assembler);
  const Eigen::Index n = system.size();
  const auto locate = [&](double z, Dof d) { return assembler.dofAt(z, d); };
  const auto D = static_cast<Eigen::Index>(rotor.disks.size());
  Eigen::MatrixXcd F(n, D);
  ResponseBasisOptions bo;
  maxRpm = std::max(maxRpm, 1.0);
  for (Eigen::Index d = 0; d < D; ++d)
  {
    model::Unbalance unit{ "", rotor.disks[static_cast<std::size_t>(d)].positionM, 1.0, 0.0 };
    const auto forcing = assembleForcing({ HarmonicLoad::fromUnbalance(unit) }, n, locate);
    F.col(d) = forcing.front().perOmegaSquared;
    bo.correctionLoads.push_back(F.col(d).real());
    bo.correctionLoads.push_back(F.col(d).imag());
  }
  for (auto& v : bearingCorrectionLoads(assembler))
    bo.correctionLoads.push_back(std::move(v));
  bo.cutoffRadPerS = 3.0 * maxRpm * kRpmToRadPerS;
  bo.minModeCount = 8;
  bo.referenceOmegaRadPerS = 0.5 * maxRpm * kRpmToRadPerS;
  const bool reused = reuse && cache && cache->size == n;
  Eigen::MatrixXd freshVectors;
  Eigen::VectorXd modalRadPerS;
  int modeCount = 0;
  if (reused)
    modeCount = cache->modeCount;
  else
  {
    const ResponseBasis basis = ResponseBasis::compute(system, bo);
    freshVectors = basis.vectors();
    modalRadPerS = basis.modalFrequenciesRadPerS();
    modeCount = basis.modeCount();
  }
  const Eigen::MatrixXd& V = reused ? cache->vectors : freshVectors;
  ResponseSystem reduced = system.projected(V);
  if (reused)
  {
    // The kept columns are the modes of a nearby model: their frequencies are taken as the
    // Rayleigh quotients on this one (V is M-orthonormal), equal to the modes' where computed.
    Eigen::MatrixXd K0, C0;
    reduced.stiffnessDampingAt(bo.referenceOmegaRadPerS, K0, C0);
    modalRadPerS.resize(modeCount);
    for (int m = 0; m < modeCount; ++m)
      modalRadPerS(m) = std::sqrt(std::max(K0(m, m), 0.0));
  }
  if (zetaModal > 0.0)
  {
    std::vector<Eigen::MatrixXd> Kb, Cb;
    for (std::size_t b = 0; b < reduced.breakpointsRadPerS().size(); ++b)
    {
      Eigen::MatrixXd Kk, Ck;
      reduced.stiffnessDampingAt(reduced.breakpointsRadPerS()[b], Kk, Ck);
      if (reduced.circulatory().size() != 0)
        Kk -= reduced.breakpointsRadPerS()[b] * reduced.circulatory();
      for (int m = 0; m < modeCount; ++m)
        Ck(m, m) += 2.0 * zetaModal * modalRadPerS(m);
      Kb.push_back(std::move(Kk));
      Cb.push_back(std::move(Ck));
    }
    const Eigen::MatrixXd Kc = reduced.circulatory();
    reduced = ResponseSystem(reduced.mass(),
                             reduced.gyroscopic(),
                             reduced.breakpointsRadPerS(),
                             std::move(Kb),
                             std::move(Cb));
    if (Kc.size() != 0)
      reduced.setCirculatory(Kc);
  }
  if (cache && !reused)
  {
    cache->size = n;
    cache->vectors = V;
    cache->modeCount = modeCount;
  }
  const Eigen::MatrixXcd Fr = V.transpose().cast<Complex>() * F;
  ReducedModel out;
  out.forcing = Fr;
  out.rowX = V.row(static_cast<Eigen::Index>(locate(positionM, Dof::X)));
  out.rowY = V.row(static_cast<Eigen::Index>(locate(positionM, Dof::Y)));
  out.system = std::move(reduced);
  return out;
}

RunUpFit::DiskResponses RunUpFit::diskResponses(const model::Rotor& rotor,
                                                double positionM,
                                                const std::vector<double>& speedsRpm,
                                                BasisCache* cache,
                                                bool reuse)
{
  double maxRpm = 1.0;
  for (double s : speedsRpm)
    maxRpm = std::max(maxRpm, s);
  const ReducedModel m = reducedModel(rotor, positionM, maxRpm, cache, reuse);
  const ResponseSystem& reduced = m.system;
  const Eigen::MatrixXcd& Fr = m.forcing;
  const Eigen::RowVectorXd& cx = m.rowX;
  const Eigen::RowVectorXd& cy = m.rowY;
  const auto D = Fr.cols();
  DiskResponses out;
  out.x.resize(static_cast<Eigen::Index>(speedsRpm.size()), D);
  out.y.resize(static_cast<Eigen::Index>(speedsRpm.size()), D);
  for (std::size_t k = 0; k < speedsRpm.size(); ++k)
  {
    const double w = speedsRpm[k] * kRpmToRadPerS;
    const Eigen::MatrixXcd Q = dynamicStiffness(reduced, w, 1).partialPivLu().solve((w * w) * Fr);
    out.x.row(static_cast<Eigen::Index>(k)) = cx.cast<Complex>() * Q;
    out.y.row(static_cast<Eigen::Index>(k)) = cy.cast<Complex>() * Q;
  }
  return out;
}

RunUpFit::TransientResponses RunUpFit::transientResponses(const model::Rotor& rotor,
                                                          double positionM,
                                                          double channelAngleDeg,
                                                          const std::vector<double>& revolutionRpm,
                                                          int samplesPerRevolution)
{
  return transientResponses(
    rotor, positionM, channelAngleDeg, revolutionRpm, samplesPerRevolution, nullptr, false);
}

RunUpFit::TransientResponses RunUpFit::transientResponses(const model::Rotor& rotor,
                                                          double positionM,
                                                          double channelAngleDeg,
                                                          const std::vector<double>& revolutionRpm,
                                                          int samplesPerRevolution,
                                                          BasisCache* cache,
                                                          bool reuse)
{
  if (revolutionRpm.empty() || samplesPerRevolution < 8)
    throw std::invalid_argument("run-up transient: no revolutions, or fewer than 8 samples each");
  double maxRpm = 1.0;
  for (double s : revolutionRpm)
  {
    if (!(s > 0.0))
      throw std::invalid_argument("run-up transient: a revolution without a positive speed");
    maxRpm = std::max(maxRpm, s);
  }
  const ReducedModel m = reducedModel(rotor, positionM, maxRpm, cache, reuse);
  const ResponseSystem& S = m.system;
  const Eigen::Index r = S.size();
  const Eigen::Index D = m.forcing.cols();
  const double a = channelAngleDeg * kPi / 180.0;
  const Eigen::RowVectorXcd reading = (std::cos(a) * m.rowX + std::sin(a) * m.rowY).cast<Complex>();
  const Complex I(0.0, 1.0);
  const Eigen::MatrixXd& M = S.mass();
  const Eigen::MatrixXcd Mc = M.cast<Complex>();
  Eigen::MatrixXd K, C;

  // Start in the steady state at the first speed (far below the first critical, the transient
  // of the speeds before has died out): z = Q e^{i theta}, theta = 0 at t = 0.
  const double w0 = revolutionRpm.front() * kRpmToRadPerS;
  Eigen::MatrixXcd q = dynamicStiffness(S, w0, 1).partialPivLu().solve((w0 * w0) * m.forcing);
  Eigen::MatrixXcd v = I * w0 * q;
  Eigen::MatrixXcd acc = -(w0 * w0) * q;

  // Newmark, average acceleration (beta 1/4, gamma 1/2): unconditionally stable, no numerical
  // damping, period error (w dt)^2 / 12 (0.02 % at the speed with 128 steps per revolution).
  constexpr double beta = 0.25, gamma = 0.5;
  const int N = samplesPerRevolution;
  TransientResponses out;
  out.a = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(revolutionRpm.size()), D);
  out.b = out.a;
  double theta = 0.0;
  for (std::size_t k = 0; k < revolutionRpm.size(); ++k)
  {
    const double w = revolutionRpm[k] * kRpmToRadPerS;
    const double dt = 2.0 * kPi / (w * N);
    S.stiffnessDampingAt(w, K, C);
    const Eigen::MatrixXd Dm = C + w * S.gyroscopic();
    const Eigen::MatrixXd Keff = K + (gamma / (beta * dt)) * Dm + (1.0 / (beta * dt * dt)) * M;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Keff);
    const Eigen::MatrixXcd Dc = Dm.cast<Complex>();
    const auto row = static_cast<Eigen::Index>(k);
    for (int j = 0; j < N; ++j)
    {
      // Sample j of revolution k at theta = 2 pi (k + j / N).
      const Complex e = std::exp(-I * theta);
      const Eigen::RowVectorXcd x = reading * q;
      for (Eigen::Index d = 0; d < D; ++d)
      {
        out.a(row, d) += x(d) * e / static_cast<double>(N);
        out.b(row, d) += std::conj(x(d)) * e / static_cast<double>(N);
      }
      theta += 2.0 * kPi / N;
      const Eigen::MatrixXcd f = (w * w) * std::exp(I * theta) * m.forcing;
      const Eigen::MatrixXcd rhs =
        f + Mc * (q / (beta * dt * dt) + v / (beta * dt) + (0.5 / beta - 1.0) * acc) +
        Dc * ((gamma / (beta * dt)) * q + (gamma / beta - 1.0) * v +
              dt * (0.5 * gamma / beta - 1.0) * acc);
      Eigen::MatrixXcd q1(r, D);
      q1.real() = lu.solve(Eigen::MatrixXd(rhs.real()));
      q1.imag() = lu.solve(Eigen::MatrixXd(rhs.imag()));
      const Eigen::MatrixXcd a1 =
        (q1 - q) / (beta * dt * dt) - v / (beta * dt) - (0.5 / beta - 1.0) * acc;
      v += dt * ((1.0 - gamma) * acc + gamma * a1);
      acc = a1;
      q = q1;
    }
    theta = std::fmod(theta, 2.0 * kPi);
  }
  return out;
}

std::vector<std::complex<double>> RunUpFit::predictTransient(
  const RunUpFitResult& result,
  const std::string& probe,
  const std::vector<double>& revolutionRpm)
{
  const auto it = std::find_if(result.fitted.probes.begin(),
                               result.fitted.probes.end(),
                               [&](const model::Probe& p) { return p.name == probe; });
  if (it == result.fitted.probes.end())
    throw std::invalid_argument("run-up fit: the model has no probe '" + probe + "'");
  const TransientResponses h =
    transientResponses(result.fitted, it->positionM, it->angleDeg, revolutionRpm);
  std::vector<std::complex<double>> out;
  for (Eigen::Index k = 0; k < h.a.rows(); ++k)
  {
    Complex v = result.runoutM;
    for (Eigen::Index d = 0; d < h.a.cols(); ++d)
    {
      const Complex u = result.unbalancesKgM[static_cast<std::size_t>(d)];
      v += u * h.a(k, d) + std::conj(u) * h.b(k, d);
    }
    out.push_back(v);
  }
  return out;
}

RunUpFit::Evaluation RunUpFit::evaluate(const Eigen::VectorXd& p,
                                        const Eigen::VectorXcd* fixedLinear,
                                        BasisCache* basis,
                                        bool reuseBasis) const
{
  const model::Rotor rotor = rotorAt(p);
  std::vector<double> speeds;
  for (const auto& s : m_samples)
    speeds.push_back(s.speedRpm);
  const double a = angleAt(p) * kPi / 180.0;
  // The reading's response to a unit forward unbalance at each disk, per sample.
  Eigen::MatrixXcd H;
  if (m_settings.transient)
    H = transientResponses(rotor,
                           m_probePositionM,
                           angleAt(p),
                           speeds,
                           m_settings.transientSamplesPerRevolution,
                           basis,
                           reuseBasis)
          .a;
  else
  {
    const DiskResponses h = diskResponses(rotor, m_probePositionM, speeds, basis, reuseBasis);
    H = std::cos(a) * h.x + std::sin(a) * h.y;
  }
  const auto N = static_cast<Eigen::Index>(m_samples.size());
  const Eigen::Index D = H.cols();
  const Eigen::Index L = D + (m_settings.fitRunout ? 1 : 0);
  Eigen::MatrixXcd A(N, L);
  Eigen::VectorXcd b(N);
  for (Eigen::Index k = 0; k < N; ++k)
  {
    const Complex P = m_samples[static_cast<std::size_t>(k)].phasorM;
    const double wk = 1.0 / std::sqrt(std::norm(P) + std::pow(m_settings.amplitudeFloorM, 2));
    for (Eigen::Index d = 0; d < D; ++d)
      A(k, d) = wk * H(k, d);
    if (m_settings.fitRunout)
      A(k, D) = wk;
    b(k) = wk * P;
  }
  Evaluation e;
  e.linear = fixedLinear ? *fixedLinear : Eigen::VectorXcd(A.colPivHouseholderQr().solve(b));
  const Eigen::VectorXcd res = b - A * e.linear;
  e.residual.resize(2 * N);
  e.residual.head(N) = res.real();
  e.residual.tail(N) = res.imag();
  e.columns = A;
  const Eigen::VectorXcd unweighted = A * e.linear;
  for (Eigen::Index k = 0; k < N; ++k)
  {
    const Complex P = m_samples[static_cast<std::size_t>(k)].phasorM;
    const double wk = 1.0 / std::sqrt(std::norm(P) + std::pow(m_settings.amplitudeFloorM, 2));
    e.model.push_back(unweighted(k) / wk);
  }
  return e;
}

RunUpFitResult RunUpFit::run() const
{
  const auto n = static_cast<Eigen::Index>(m_parameters.size());
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
  RunUpFitResult result;
  // The basis of the current point: the Jacobian's columns reuse it (one eigen-solution per
  // accepted point instead of one per parameter); every point the fit moves to is evaluated on
  // its own basis, so the costs compared and the result are those of the exact reduced model.
  BasisCache basis;
  Evaluation current = evaluate(p, nullptr, &basis, false);
  ++result.evaluations;
  double cost = current.residual.squaredNorm();
  result.costBefore = cost;
  double lambda = 1e-3;
  auto project = [&](Eigen::VectorXd q)
  {
    for (Eigen::Index i = 0; i < n; ++i)
      q(i) = std::clamp(q(i),
                        -m_parameters[static_cast<std::size_t>(i)].bound,
                        m_parameters[static_cast<std::size_t>(i)].bound);
    return q;
  };
  auto jacobian = [&](const Eigen::VectorXd& at,
                      const Evaluation& e0,
                      const Eigen::VectorXcd* fixed,
                      bool reuseBasis = true)
  {
    Eigen::MatrixXd J(e0.residual.size(), n);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      const double h = m_parameters[static_cast<std::size_t>(i)].step;
      Eigen::VectorXd q = at;
      // step inwards at a bound, so the model stays inside the box
      const double sign = at(i) + h > m_parameters[static_cast<std::size_t>(i)].bound ? -1.0 : 1.0;
      q(i) += sign * h;
      BasisCache own;
      J.col(i) =
        (evaluate(q, fixed, reuseBasis ? &basis : &own, reuseBasis).residual - e0.residual) /
        (sign * h);
      ++result.evaluations;
    }
    return J;
  };

  for (int it = 0; it < m_settings.maxIterations && n > 0; ++it)
  {
    const Eigen::MatrixXd J = jacobian(p, current, nullptr);
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * current.residual;
    // Active set: a parameter on its bound that the gradient pushes further out is held there
    // for this step (a projected step would spend the step on it and crawl along the bound).
    std::vector<bool> held(static_cast<std::size_t>(n), false);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      const double b = m_parameters[static_cast<std::size_t>(i)].bound;
      held[static_cast<std::size_t>(i)] =
        (p(i) >= b * (1.0 - 1e-9) && g(i) < 0.0) || (p(i) <= -b * (1.0 - 1e-9) && g(i) > 0.0);
    }
    bool accepted = false;
    BasisCache trialBasis;
    for (int trial = 0; trial < 12 && !accepted; ++trial)
    {
      Eigen::MatrixXd A = JtJ;
      Eigen::VectorXd rhs = -g;
      for (Eigen::Index i = 0; i < n; ++i)
      {
        A(i, i) += lambda * std::max(JtJ(i, i), 1e-12);
        if (held[static_cast<std::size_t>(i)])
        {
          A.row(i).setZero();
          A.col(i).setZero();
          A(i, i) = 1.0;
          rhs(i) = 0.0;
        }
      }
      const Eigen::VectorXd step = A.ldlt().solve(rhs);
      const Eigen::VectorXd q = project(p + step);
      if ((q - p).norm() < 1e-12)
        break;
      Evaluation e = evaluate(q, nullptr, &trialBasis, false);
      ++result.evaluations;
      const double c = e.residual.squaredNorm();
      if (c < cost)
      {
        const double decrease = (cost - c) / cost;
        p = q;
        current = std::move(e);
        basis = std::move(trialBasis);
        cost = c;
        lambda = std::max(lambda / 3.0, 1e-9);
        accepted = true;
        result.iterations = it + 1;
        if (m_settings.progress)
          m_settings.progress(it + 1, cost);
        if (decrease < 1e-9)
          result.converged = true;
      }
      else
        lambda *= 4.0;
    }
    if (!accepted)
    {
      result.converged = true;
      break;
    }
    if (result.converged)
      break;
  }
  result.costAfter = cost;

  // Covariance over theta and the real and imaginary parts of the linear parameters.
  const Eigen::Index L = current.linear.size();
  const Eigen::Index total = n + 2 * L;
  const auto N = static_cast<Eigen::Index>(m_samples.size());
  Eigen::MatrixXd J(2 * N, total);
  if (n > 0)
    J.leftCols(n) = jacobian(p, current, &current.linear, false); // each on its own basis
  for (Eigen::Index l = 0; l < L; ++l)
  {
    // r = b - A c: d r / d Re c_l = -A_l, d r / d Im c_l = -i A_l
    const Eigen::VectorXcd col = -current.columns.col(l);
    J.block(0, n + 2 * l, N, 1) = col.real();
    J.block(N, n + 2 * l, N, 1) = col.imag();
    const Eigen::VectorXcd icol = Complex(0, 1) * col;
    J.block(0, n + 2 * l + 1, N, 1) = icol.real();
    J.block(N, n + 2 * l + 1, N, 1) = icol.imag();
  }
  const double dof = static_cast<double>(2 * N - total);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(total, total, std::nan(""));
  if (dof > 0)
    cov = (cost / dof) * (J.transpose() * J).completeOrthogonalDecomposition().pseudoInverse();
  result.correlation.resize(total, total);
  for (Eigen::Index r = 0; r < total; ++r)
    for (Eigen::Index c = 0; c < total; ++c)
      result.correlation(r, c) = cov(r, c) / std::sqrt(cov(r, r) * cov(c, c));

  result.fitted = rotorAt(p);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const Parameter& q = m_parameters[static_cast<std::size_t>(i)];
    FittedValue v;
    v.name = q.name;
    v.unit = q.unit;
    v.initial = q.start;
    v.value = q.valueAt(p(i));
    v.atBound = std::abs(p(i)) >= q.bound * (1.0 - 1e-9);
    const double sp = std::sqrt(cov(i, i));
    v.standardDeviation =
      q.kind == Parameter::Kind::LogPath || q.kind == Parameter::Kind::ModalDamping ? v.value * sp
                                                                                    : sp;
    result.values.push_back(v);
  }
  auto polarValues =
    [&](const std::string& name, const std::string& unit, double scale, Eigen::Index l)
  {
    const Complex c = current.linear(l);
    const Eigen::Index o = n + 2 * l;
    const Eigen::Matrix2d S = cov.block<2, 2>(o, o);
    const double m = std::abs(c);
    const Eigen::Vector2d gm(c.real() / m, c.imag() / m);
    const Eigen::Vector2d gp(-c.imag() / (m * m), c.real() / (m * m));
    result.values.push_back(
      { name + " magnitude", unit, 0.0, m * scale, std::sqrt(gm.dot(S * gm)) * scale });
    result.values.push_back({ name + " phase",
                              "deg",
                              0.0,
                              std::arg(c) * 180.0 / kPi,
                              std::sqrt(gp.dot(S * gp)) * 180.0 / kPi });
  };
  const auto D = static_cast<Eigen::Index>(m_nominal.disks.size());
  for (Eigen::Index d = 0; d < D; ++d)
  {
    const auto& disk = result.fitted.disks[static_cast<std::size_t>(d)];
    const Complex u = current.linear(d);
    result.unbalancesKgM.push_back(u);
    result.fitted.unbalances.push_back(
      { "residual unbalance of " + (disk.name.empty() ? "disk " + std::to_string(d) : disk.name),
        disk.positionM,
        std::abs(u),
        std::arg(u) * 180.0 / kPi });
    polarValues("residual unbalance of " +
                  (disk.name.empty() ? "disk " + std::to_string(d) : disk.name),
                "g mm",
                1e6,
                d);
  }
  if (m_settings.fitRunout)
  {
    result.runoutM = current.linear(D);
    polarValues("1X runout at probe " + m_settings.probe, "um", 1e6, D);
  }
  result.channelAngleDeg = angleAt(p);
  for (auto& probe : result.fitted.probes)
    if (probe.name == m_settings.probe)
      probe.angleDeg = result.channelAngleDeg;
  result.modelAtSamples = current.model;
  return result;
}

std::vector<std::complex<double>> RunUpFit::predict(const RunUpFitResult& result,
                                                    const std::string& probe,
                                                    const std::vector<double>& speedsRpm)
{
  const auto it = std::find_if(result.fitted.probes.begin(),
                               result.fitted.probes.end(),
                               [&](const model::Probe& p) { return p.name == probe; });
  if (it == result.fitted.probes.end())
    throw std::invalid_argument("run-up fit: the model has no probe '" + probe + "'");
  const DiskResponses h = diskResponses(result.fitted, it->positionM, speedsRpm);
  const double a = it->angleDeg * kPi / 180.0;
  std::vector<std::complex<double>> out;
  for (std::size_t k = 0; k < speedsRpm.size(); ++k)
  {
    Complex v = result.runoutM;
    for (Eigen::Index d = 0; d < h.x.cols(); ++d)
      v += result.unbalancesKgM[static_cast<std::size_t>(d)] *
           (std::cos(a) * h.x(static_cast<Eigen::Index>(k), d) +
            std::sin(a) * h.y(static_cast<Eigen::Index>(k), d));
    out.push_back(v);
  }
  return out;
}

ResonanceFigures resonanceFigures(const std::vector<double>& speeds,
                                  const std::vector<double>& amps,
                                  double fromRpm,
                                  double toRpm)
{
  if (speeds.size() != amps.size() || speeds.empty())
    throw std::invalid_argument("resonance figures: speeds and amplitudes differ in length");
  ResonanceFigures f;
  std::size_t peak = speeds.size();
  for (std::size_t k = 0; k < speeds.size(); ++k)
    if (speeds[k] >= fromRpm && speeds[k] <= toRpm &&
        (peak == speeds.size() || amps[k] > amps[peak]))
      peak = k;
  if (peak == speeds.size())
    throw std::invalid_argument("resonance figures: no sample in the speed window");
  f.peakRpm = speeds[peak];
  f.peakAmplitude = amps[peak];
  const double half = amps[peak] / std::sqrt(2.0);
  f.lowerHalfPowerRpm = f.upperHalfPowerRpm = std::nan("");
  for (std::size_t k = peak; k-- > 0;)
    if (amps[k] <= half)
    {
      const double t = (half - amps[k]) / (amps[k + 1] - amps[k]);
      f.lowerHalfPowerRpm = speeds[k] + t * (speeds[k + 1] - speeds[k]);
      break;
    }
  for (std::size_t k = peak + 1; k < speeds.size(); ++k)
    if (amps[k] <= half)
    {
      const double t = (amps[k - 1] - half) / (amps[k - 1] - amps[k]);
      f.upperHalfPowerRpm = speeds[k - 1] + t * (speeds[k] - speeds[k - 1]);
      break;
    }
  f.dampingRatio = (f.upperHalfPowerRpm - f.lowerHalfPowerRpm) / (2.0 * f.peakRpm);
  return f;
}

std::vector<std::complex<double>> movingVectorAverage(const std::vector<std::complex<double>>& v,
                                                      int points)
{
  const int half = std::max(points, 1) / 2;
  std::vector<std::complex<double>> out(v.size());
  const auto n = static_cast<int>(v.size());
  for (int k = 0; k < n; ++k)
  {
    const int lo = std::max(0, k - half), hi = std::min(n - 1, k + half);
    std::complex<double> sum = 0.0;
    for (int j = lo; j <= hi; ++j)
      sum += v[static_cast<std::size_t>(j)];
    out[static_cast<std::size_t>(k)] = sum / static_cast<double>(hi - lo + 1);
  }
  return out;
}

std::vector<double> movingAverage(const std::vector<double>& v, int points)
{
  const int half = std::max(points, 1) / 2;
  std::vector<double> out(v.size());
  const auto n = static_cast<int>(v.size());
  for (int k = 0; k < n; ++k)
  {
    const int lo = std::max(0, k - half), hi = std::min(n - 1, k + half);
    double sum = 0.0;
    for (int j = lo; j <= hi; ++j)
      sum += v[static_cast<std::size_t>(j)];
    out[static_cast<std::size_t>(k)] = sum / static_cast<double>(hi - lo + 1);
  }
  return out;
}

namespace
{
RunUpComparison compareRunUpWith(const RunUpFitResult& result,
                                 const std::vector<RunUpSample>& samples,
                                 const std::string& probe,
                                 double firstFromRpm,
                                 double firstToRpm,
                                 double secondFromRpm,
                                 double secondToRpm,
                                 int smoothingPoints,
                                 bool transient)
{
  RunUpComparison c;
  c.samples = samples.size();
  std::vector<double> speeds;
  std::vector<Complex> measured;
  for (const auto& s : samples)
  {
    speeds.push_back(s.speedRpm);
    measured.push_back(s.phasorM);
  }
  const std::vector<Complex> model = transient ? RunUpFit::predictTransient(result, probe, speeds)
                                               : RunUpFit::predict(result, probe, speeds);
  std::vector<double> am, aModel;
  for (std::size_t k = 0; k < samples.size(); ++k)
  {
    am.push_back(std::abs(measured[k]));
    aModel.push_back(std::abs(model[k]));
  }
  c.measuredFirst =
    resonanceFigures(speeds, movingAverage(am, smoothingPoints), firstFromRpm, firstToRpm);
  c.modelFirst =
    resonanceFigures(speeds, movingAverage(aModel, smoothingPoints), firstFromRpm, firstToRpm);
  c.measuredSecond = resonanceFigures(speeds, am, secondFromRpm, secondToRpm);
  // The steady state on a 1 rpm grid; the transient exists per revolution only.
  std::vector<double> grid;
  std::vector<double> aGrid;
  if (transient)
  {
    grid = speeds;
    aGrid = aModel;
  }
  else
  {
    for (double s = std::floor(speeds.front()); s <= speeds.back(); s += 1.0)
      grid.push_back(s);
    for (const Complex& v : RunUpFit::predict(result, probe, grid))
      aGrid.push_back(std::abs(v));
  }
  c.modelSecond = resonanceFigures(grid, aGrid, secondFromRpm, secondToRpm);
  c.modelFirstRaw = resonanceFigures(grid, aGrid, firstFromRpm, firstToRpm);
  auto rms = [&](const std::vector<Complex>& ref, double& amp, double& phase)
  {
    double sa = 0.0, sp = 0.0;
    for (std::size_t k = 0; k < ref.size(); ++k)
    {
      const double ra = (std::abs(model[k]) - std::abs(ref[k])) / std::abs(ref[k]);
      const double dp = std::arg(model[k] / ref[k]) * 180.0 / kPi;
      sa += ra * ra;
      sp += dp * dp;
    }
    amp = std::sqrt(sa / static_cast<double>(ref.size()));
    phase = std::sqrt(sp / static_cast<double>(ref.size()));
  };
  rms(measured, c.amplitudeRmsRelative, c.phaseRmsDeg);
  rms(movingVectorAverage(measured, smoothingPoints),
      c.amplitudeRmsRelativeSmoothed,
      c.phaseRmsDegSmoothed);
  return c;
}
} // namespace

RunUpComparison compareRunUp(const RunUpFitResult& result,
                             const std::vector<RunUpSample>& samples,
                             const std::string& probe,
                             double firstFromRpm,
                             double firstToRpm,
                             double secondFromRpm,
                             double secondToRpm,
                             int smoothingPoints)
{
  return compareRunUpWith(result,
                          samples,
                          probe,
                          firstFromRpm,
                          firstToRpm,
                          secondFromRpm,
                          secondToRpm,
                          smoothingPoints,
                          false);
}

RunUpComparison compareRunUpTransient(const RunUpFitResult& result,
                                      const std::vector<RunUpSample>& samples,
                                      const std::string& probe,
                                      double firstFromRpm,
                                      double firstToRpm,
                                      double secondFromRpm,
                                      double secondToRpm,
                                      int smoothingPoints)
{
  return compareRunUpWith(result,
                          samples,
                          probe,
                          firstFromRpm,
                          firstToRpm,
                          secondFromRpm,
                          secondToRpm,
                          smoothingPoints,
                          true);
}

namespace
{
std::string fmtNumber(const char* format, double v)
{
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}
} // namespace

std::vector<std::string> runUpFitNotes(const RunUpFitResult& r,
                                       const RunUpComparison& c,
                                       const std::string& source,
                                       const std::string& probe,
                                       bool fittedAngle)
{
  const auto fmt = fmtNumber;
  std::vector<std::string> notes;
  notes.push_back(
    "The notes above are the nominal model's; where they give a bearing stiffness, disk "
    "position, damping or unbalance, the fitted values below replace it.");
  notes.push_back(
    "Fitted (sim::updating::RunUpFit, rotortwin-cli fit-runup) to the measured raw 1X run-up " +
    source + " (probe " + probe + ", " + std::to_string(c.samples) +
    " per-revolution vectors): separable least squares, the residual unbalance of each disk "
    "and the 1X runout vector linear, the structural parameters by Levenberg-Marquardt; "
    "weights 1/sqrt(|P|^2 + (0.5 um)^2); standard deviations from s^2 (J^T J)^-1 over all "
    "parameters.");
  for (const auto& v : r.values)
    notes.push_back(
      "Fitted: " + v.name + " = " + fmt("%.6g", v.value) + (v.unit.empty() ? "" : " " + v.unit) +
      ", standard deviation " + fmt("%.3g", v.standardDeviation) +
      (v.unit.empty() ? "" : " " + v.unit) +
      (v.initial != 0.0 ? " (start " + fmt("%.6g", v.initial) + ")" : "") +
      (v.atBound ? "; AT ITS BOUND: the data pull it further, the deviation is local" : ""));
  notes.push_back(
    "Assumption: the run-up channel is plane 1 X, as the campaign author's script defaults (the "
    "channel is not recorded); its direction " +
    fmt("%.1f", r.channelAngleDeg) + " deg from +x towards +y " +
    (fittedAngle ? "was fitted." : "(the model's probe angle) was held."));
  notes.push_back("Not part of the rotor: the 1X runout vector of the raw channel (fitted above); "
                  "add it to the model's 1X to compare with raw, not runout-compensated data.");
  notes.push_back(
    "Figures, model vs measured (first resonance from the 15-point moving average of the "
    "amplitude and its half-power points, as the campaign's README derives 1648 rpm and 0.040): "
    "first critical " +
    fmt("%.1f", c.modelFirst.peakRpm) + " vs " + fmt("%.1f", c.measuredFirst.peakRpm) +
    " rpm, damping ratio " + fmt("%.4f", c.modelFirst.dampingRatio) + " vs " +
    fmt("%.4f", c.measuredFirst.dampingRatio) + "; second peak " +
    fmt("%.1f", c.modelSecond.peakRpm) + " vs " + fmt("%.1f", c.measuredSecond.peakRpm) +
    " rpm (raw); 1X amplitude rms " + fmt("%.1f", 100 * c.amplitudeRmsRelative) + " %, phase rms " +
    fmt("%.1f", c.phaseRmsDeg) + " deg against the raw vectors (" +
    fmt("%.1f", 100 * c.amplitudeRmsRelativeSmoothed) + " %, " +
    fmt("%.1f", c.phaseRmsDegSmoothed) + " deg against their 15-point moving vector average).");
  return notes;
}

} // namespace rotortwin::sim::updating
