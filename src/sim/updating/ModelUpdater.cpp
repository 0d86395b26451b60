// The JSON library's type and range errors carry the JSON pointer of the value at fault, which
// model::plainJsonError puts into words. The library keeps this variant in its own ABI-tagged
// namespace, so this file links beside files built without it.
#define JSON_DIAGNOSTICS 1

#include "sim/updating/ModelUpdater.h"
#include "core/Conventions.h"
#include "model/JsonErrorText.h"

#include "sim/IncrementalAssembly.h"
#include "sim/ModalAnalysis.h"
#include "sim/ParameterPath.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace rotortwin::sim::updating
{

using nlohmann::json;

std::string UpdateTarget::label() const
{
  char buf[160];
  switch (kind)
  {
    case Kind::Frequency:
      std::snprintf(buf,
                    sizeof buf,
                    "frequency %.4g Hz (%s, %g rpm)",
                    frequencyHz,
                    direction.c_str(),
                    speedRpm);
      break;
    case Kind::Damping:
      std::snprintf(buf,
                    sizeof buf,
                    "damping %.4g at %.4g Hz (%s)",
                    dampingRatio,
                    frequencyHz,
                    direction.c_str());
      break;
    case Kind::Vector:
      std::snprintf(buf, sizeof buf, "1x %s at %g rpm", probe.c_str(), speedRpm);
      break;
  }
  return buf;
}

std::vector<UpdateTarget> parseUpdateTargets(const std::string& text, const std::string& fileName)
{
  std::vector<UpdateTarget> out;
  try
  {
    const json j = json::parse(text);
    const json& arr = j.at("targets");
    for (std::size_t k = 0; k < arr.size(); ++k)
    {
      const json& t = arr[k];
      const std::string where = "/targets/" + std::to_string(k);
      UpdateTarget u;
      const std::string kind = t.at("kind").get<std::string>();
      u.weight = t.value("weight", 1.0);
      u.speedRpm = t.value("speed_rpm", 0.0);
      u.direction = t.value("direction", "any");
      u.sigma = t.value("sigma", 0.0);
      if (!(u.sigma >= 0.0) || !std::isfinite(u.sigma))
        throw std::invalid_argument(where + "/sigma: must be non-negative");
      if (kind == "frequency")
      {
        u.kind = UpdateTarget::Kind::Frequency;
        u.frequencyHz = t.at("frequency_hz").get<double>();
      }
      else if (kind == "damping")
      {
        u.kind = UpdateTarget::Kind::Damping;
        u.frequencyHz = t.at("frequency_hz").get<double>();
        u.dampingRatio = t.at("damping_ratio").get<double>();
      }
      else if (kind == "vector")
      {
        u.kind = UpdateTarget::Kind::Vector;
        u.probe = t.at("probe").get<std::string>();
        u.amplitudeM = t.at("amplitude_m").get<double>();
        u.phaseDeg = t.value("phase_deg", 0.0);
        if (!(u.speedRpm > 0.0))
          throw std::invalid_argument(where + "/speed_rpm: must be positive for a vector");
      }
      else
        throw std::invalid_argument(where + "/kind: '" + kind + "' (frequency, damping, vector)");
      if (u.direction != "x" && u.direction != "y" && u.direction != "any")
        throw std::invalid_argument(where + "/direction: '" + u.direction + "' (x, y, any)");
      if (!(u.weight > 0.0) || !std::isfinite(u.weight))
        throw std::invalid_argument(where + "/weight: must be positive");
      out.push_back(u);
    }
  }
  catch (const json::exception& e)
  {
    throw std::invalid_argument(fileName + ": " + model::plainJsonError(e.what(), text));
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(fileName + ": " + e.what());
  }
  return out;
}

ModelUpdater::ModelUpdater(model::Rotor rotor,
                           std::vector<std::string> parameterPaths,
                           std::vector<UpdateTarget> targets)
  : m_rotor(std::move(rotor))
  , m_paths(std::move(parameterPaths))
  , m_targets(std::move(targets))
{
  if (m_paths.empty())
    throw std::invalid_argument("update: no parameters");
  if (m_targets.empty())
    throw std::invalid_argument("update: no targets");
  for (const std::string& p : m_paths)
  {
    const double v = ParameterPath(p, m_rotor).value(m_rotor);
    if (!(v > 0.0))
      throw std::invalid_argument("update: parameter '" + p + "' is " + std::to_string(v) +
                                  "; log-parametrised updating needs a positive start value");
    m_nominal.push_back(v);
  }
  for (const UpdateTarget& t : m_targets)
  {
    if ((t.kind != UpdateTarget::Kind::Vector && !(t.frequencyHz > 0.0)) ||
        (t.kind == UpdateTarget::Kind::Damping && !(t.dampingRatio > 0.0)) ||
        (t.kind == UpdateTarget::Kind::Vector && !(t.amplitudeM > 0.0)))
      throw std::invalid_argument("update: target '" + t.label() + "' needs a positive value");
    if (t.kind == UpdateTarget::Kind::Vector)
    {
      bool found = false;
      for (const auto& p : m_rotor.probes)
        found = found || p.name == t.probe;
      if (!found)
        throw std::invalid_argument("update: target probe '" + t.probe + "' is not in the model");
    }
  }
  bool anyVector = false;
  for (const UpdateTarget& t : m_targets)
    anyVector = anyVector || t.kind == UpdateTarget::Kind::Vector;
  if (anyVector && IncrementalAssembly::covers(m_paths))
  {
    m_incremental = std::make_shared<const IncrementalAssembly>(m_rotor);
    m_fastAssembly = true;
  }
}

Eigen::Index ModelUpdater::residualCount() const
{
  Eigen::Index m = 0;
  for (const UpdateTarget& t : m_targets)
    m += t.kind == UpdateTarget::Kind::Vector ? 2 : 1;
  return m;
}

model::Rotor ModelUpdater::rotorAt(const Eigen::VectorXd& p) const
{
  model::Rotor r = m_rotor;
  for (std::size_t k = 0; k < m_paths.size(); ++k)
    ParameterPath(m_paths[k], r).set(r, m_nominal[k] * std::exp(p(static_cast<Eigen::Index>(k))));
  return r;
}

namespace
{
/// Share of lateral motion along x of a mode shape.
double xShare(const Eigen::VectorXcd& shape, const DofLayout& layout)
{
  double ex = 0.0, ey = 0.0;
  for (std::size_t n = 0; n < layout.nodeCount; ++n)
  {
    ex += std::norm(shape(static_cast<Eigen::Index>(layout.index(n, Dof::X))));
    ey += std::norm(shape(static_cast<Eigen::Index>(layout.index(n, Dof::Y))));
  }
  return ex / std::max(ex + ey, 1e-300);
}

const ComplexMode& matchMode(const std::vector<ComplexMode>& modes,
                             const UpdateTarget& t,
                             const DofLayout& layout)
{
  const ComplexMode* best = nullptr;
  double bestDist = 1e300;
  for (const ComplexMode& m : modes)
  {
    if (m.overdamped || m.whirl == Whirl::Torsional)
      continue;
    const double share = xShare(m.shape, layout);
    if ((t.direction == "x" && share < 0.5) || (t.direction == "y" && share > 0.5))
      continue;
    const double d = std::abs(m.naturalFrequencyHz - t.frequencyHz);
    if (d < bestDist)
    {
      bestDist = d;
      best = &m;
    }
  }
  if (best == nullptr)
    throw std::runtime_error("update: no model mode matches target '" + t.label() + "'");
  return *best;
}
} // namespace

Eigen::VectorXd ModelUpdater::residuals(const Eigen::VectorXd& p,
                                        std::vector<double>* modelValues) const
{
  return residualsOf(p, modelValues, Select::All);
}

Eigen::VectorXd ModelUpdater::residualsOf(const Eigen::VectorXd& p,
                                          std::vector<double>* modelValues,
                                          Select select) const
{
  const model::Rotor rotor = rotorAt(p);
  bool needAssembler = select != Select::Vectors;
  if (select != Select::Modes && !m_fastAssembly)
    needAssembler = true;
  bool anyModal = false;
  for (const UpdateTarget& t : m_targets)
    anyModal = anyModal || t.kind != UpdateTarget::Kind::Vector;
  std::unique_ptr<RotorAssembler> assembler;
  if (needAssembler && (anyModal || !m_fastAssembly))
    assembler = std::make_unique<RotorAssembler>(rotor);
  std::map<double, std::vector<ComplexMode>> modesBySpeed;
  std::map<double, Eigen::VectorXcd> vectorsBySpeed;
  std::unique_ptr<ModalAnalysis> modal;
  Eigen::VectorXd r = Eigen::VectorXd::Zero(residualCount());
  if (modelValues)
    modelValues->clear();
  Eigen::Index row = 0;
  for (const UpdateTarget& t : m_targets)
  {
    if (t.kind == UpdateTarget::Kind::Vector)
    {
      if (select == Select::Modes)
      {
        row += 2;
        continue;
      }
      auto it = vectorsBySpeed.find(t.speedRpm);
      if (it == vectorsBySpeed.end())
      {
        Eigen::VectorXcd phasors;
        if (m_fastAssembly)
        {
          const double omega = rotortwin::radPerSFromRpm(t.speedRpm);
          const sim::SparseHarmonicFactorization lu(m_incremental->at(rotor, t.speedRpm), omega, 1);
          phasors =
            m_incremental->probeRows() * lu.solve(m_incremental->unbalanceLoad(rotor, omega));
        }
        else
          phasors = sim::unbalanceProbePhasors(*assembler, t.speedRpm);
        it = vectorsBySpeed.emplace(t.speedRpm, phasors).first;
      }
      std::size_t probe = 0;
      while (rotor.probes[probe].name != t.probe)
        ++probe;
      const std::complex<double> model = it->second(static_cast<Eigen::Index>(probe));
      const std::complex<double> meas = phasorFromLag(t.amplitudeM, t.phaseDeg);
      const std::complex<double> d = (model - meas) / std::abs(meas) * t.weight;
      r(row++) = d.real();
      r(row++) = d.imag();
      if (modelValues)
        modelValues->push_back(std::abs(model));
      continue;
    }
    if (select == Select::Vectors)
    {
      ++row;
      continue;
    }
    if (!modal)
      modal = std::make_unique<ModalAnalysis>(*assembler, ModalSolver::Reduced);
    auto it = modesBySpeed.find(t.speedRpm);
    if (it == modesBySpeed.end())
      it = modesBySpeed.emplace(t.speedRpm, modal->modesAt(t.speedRpm, 12, true)).first;
    const ComplexMode& m = matchMode(it->second, t, assembler->layout());
    if (t.kind == UpdateTarget::Kind::Frequency)
    {
      r(row++) = t.weight * (m.naturalFrequencyHz - t.frequencyHz) / t.frequencyHz;
      if (modelValues)
        modelValues->push_back(m.naturalFrequencyHz);
    }
    else
    {
      r(row++) = t.weight * (m.dampingRatio - t.dampingRatio) / t.dampingRatio;
      if (modelValues)
        modelValues->push_back(m.dampingRatio);
    }
  }
  return r;
}

Eigen::MatrixXd ModelUpdater::jacobian(const Eigen::VectorXd& p,
                                       const Eigen::VectorXd& r0,
                                       const UpdateOptions& options) const
{
  return jacobianReporting(p, r0, options, {});
}

Eigen::MatrixXd ModelUpdater::jacobianReporting(const Eigen::VectorXd& p,
                                                const Eigen::VectorXd& r0,
                                                const UpdateOptions& options,
                                                const std::function<void(double)>& onShare) const
{
  const auto checkCancel = [&options]
  {
    if (options.cancelRequested && options.cancelRequested())
      throw UpdateCancelled(0);
  };
  const auto n = static_cast<Eigen::Index>(m_paths.size());
  const Eigen::Index m = residualCount();
  const double h = options.finiteDifferenceStep;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  bool anyModal = false, anyVector = false;
  for (const UpdateTarget& t : m_targets)
  {
    anyModal = anyModal || t.kind != UpdateTarget::Kind::Vector;
    anyVector = anyVector || t.kind == UpdateTarget::Kind::Vector;
  }
  // Progress: one step per parameter and loop (modal rows, vector rows).
  const double steps = static_cast<double>(n) * ((anyModal ? 1 : 0) + (anyVector ? 1 : 0));
  double stepsDone = 0.0;
  const auto stepDone = [&]
  {
    stepsDone += 1.0;
    if (onShare)
      onShare(std::min(stepsDone / std::max(steps, 1.0), 1.0));
  };
  // Modal rows by central differences of the eigenvalue problem.
  if (anyModal)
  {
    const double hm = options.modalFiniteDifferenceStep;
    for (Eigen::Index k = 0; k < n; ++k)
    {
      checkCancel();
      Eigen::VectorXd qp = p, qm = p;
      qp(k) += hm;
      qm(k) -= hm;
      const Eigen::VectorXd d =
        (residualsOf(qp, nullptr, Select::Modes) - residualsOf(qm, nullptr, Select::Modes)) /
        (2.0 * hm);
      Eigen::Index row = 0;
      for (const UpdateTarget& t : m_targets)
      {
        if (t.kind == UpdateTarget::Kind::Vector)
        {
          row += 2;
          continue;
        }
        J(row, k) = d(row);
        ++row;
      }
      stepDone();
    }
  }
  if (!anyVector)
    return J;
  if (!(options.analyticSensitivities && m_fastAssembly))
  {
    // Plain path: forward differences of whole solutions (vector rows only).
    for (Eigen::Index k = 0; k < n; ++k)
    {
      checkCancel();
      Eigen::VectorXd q = p;
      q(k) += h;
      const Eigen::VectorXd d = (residualsOf(q, nullptr, Select::Vectors) - r0) / h;
      Eigen::Index row = 0;
      for (const UpdateTarget& t : m_targets)
      {
        if (t.kind != UpdateTarget::Kind::Vector)
        {
          ++row;
          continue;
        }
        J(row, k) = d(row);
        J(row + 1, k) = d(row + 1);
        row += 2;
      }
      stepDone();
    }
    return J;
  }
  // Vector rows: dR/dp_k = Cp Z^-1 (dF_k - dZ_k Q) from one LU of Z per speed; dZ_k, dF_k by
  // central differences of the assembled matrices (no factorization) at p +- h e_k.
  const model::Rotor rotor = rotorAt(p);
  std::vector<model::Rotor> plus, minus;
  for (Eigen::Index k = 0; k < n; ++k)
  {
    Eigen::VectorXd q = p;
    q(k) += h;
    plus.push_back(rotorAt(q));
    q(k) -= 2.0 * h;
    minus.push_back(rotorAt(q));
  }
  std::map<double, Eigen::MatrixXcd> dPhasorsBySpeed; // probes x parameters
  Eigen::Index row = 0;
  for (const UpdateTarget& t : m_targets)
  {
    if (t.kind != UpdateTarget::Kind::Vector)
    {
      ++row;
      continue;
    }
    auto it = dPhasorsBySpeed.find(t.speedRpm);
    if (it == dPhasorsBySpeed.end())
    {
      const double omega = rotortwin::radPerSFromRpm(t.speedRpm);
      const sim::SparseHarmonicFactorization lu(m_incremental->at(rotor, t.speedRpm), omega, 1);
      const Eigen::VectorXcd q = lu.solve(m_incremental->unbalanceLoad(rotor, omega));
      Eigen::MatrixXcd rhs(q.size(), n);
      for (Eigen::Index k = 0; k < n; ++k)
      {
        checkCancel();
        const auto ku = static_cast<std::size_t>(k);
        const sim::SparseMatrixC dz =
          (m_incremental->at(plus[ku], t.speedRpm).dynamicStiffness(omega, 1) -
           m_incremental->at(minus[ku], t.speedRpm).dynamicStiffness(omega, 1)) /
          std::complex<double>(2.0 * h);
        const Eigen::VectorXcd df = (m_incremental->unbalanceLoad(plus[ku], omega) -
                                     m_incremental->unbalanceLoad(minus[ku], omega)) /
                                    (2.0 * h);
        rhs.col(k) = df - dz * q;
      }
      it = dPhasorsBySpeed.emplace(t.speedRpm, m_incremental->probeRows() * lu.solve(rhs)).first;
    }
    std::size_t probe = 0;
    while (rotor.probes[probe].name != t.probe)
      ++probe;
    const double scale = t.weight / std::abs(phasorFromLag(t.amplitudeM, t.phaseDeg));
    for (Eigen::Index k = 0; k < n; ++k)
    {
      const std::complex<double> d = it->second(static_cast<Eigen::Index>(probe), k) * scale;
      J(row, k) = d.real();
      J(row + 1, k) = d.imag();
    }
    row += 2;
  }
  for (Eigen::Index k = 0; k < n; ++k)
    stepDone(); // the analytic vector rows come from one solve per speed
  return J;
}

UpdateResult ModelUpdater::run(const UpdateOptions& options) const
{
  const auto n = static_cast<Eigen::Index>(m_paths.size());
  const Eigen::Index m = residualCount();
  UpdateResult result;
  for (const UpdateTarget& t : m_targets)
  {
    if (t.kind == UpdateTarget::Kind::Vector)
    {
      result.targetLabels.push_back(t.label() + " (real)");
      result.targetLabels.push_back(t.label() + " (imag)");
    }
    else
      result.targetLabels.push_back(t.label());
  }
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd r = residuals(p, &result.modelBefore);
  result.residualsBefore = r;
  result.costBefore = r.squaredNorm();
  double lambda = options.initialLambda;
  double cost = result.costBefore;
  const double bound = options.logBound;
  if (!(bound > 0.0))
    throw std::invalid_argument("update: logBound must be positive");
  // Progress: the start point's Jacobian is step 0 of maxIterations + 1, iteration k's step and
  // Jacobian step k; a report carries the iterations completed so far.
  const int maxIterations = std::max(options.maxIterations, 0);
  int done = 0; // iterations completed (accepted steps whose Jacobian is known)
  const auto report = [&](int completed, double position)
  {
    if (!options.progress)
      return;
    UpdateProgress u;
    u.iteration = completed;
    u.maxIterations = maxIterations;
    u.cost = cost;
    u.costBefore = result.costBefore;
    u.fraction = std::clamp(position / static_cast<double>(maxIterations + 1), 0.0, 1.0);
    options.progress(u);
  };
  const auto checkCancel = [&]
  {
    if (options.cancelRequested && options.cancelRequested())
      throw UpdateCancelled(done);
  };
  // The Jacobian of step `step` (0: start point; k: after iteration k's accepted step).
  auto jacobianAt = [&](const Eigen::VectorXd& at, const Eigen::VectorXd& r0, int step)
  {
    try
    {
      return jacobianReporting(
        at, r0, options, [&](double share) { report(std::max(step - 1, 0), step + share); });
    }
    catch (const UpdateCancelled&)
    {
      throw UpdateCancelled(done);
    }
  };
  checkCancel();
  Eigen::MatrixXd J = jacobianAt(p, r, 0);
  report(0, 1.0);
  for (int it = 0; it < maxIterations; ++it)
  {
    checkCancel();
    result.iterations = it + 1;
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    // Free parameters: not held at a bound by a gradient pointing out of the box.
    std::vector<Eigen::Index> free;
    for (Eigen::Index k = 0; k < n; ++k)
    {
      const bool atUpper = p(k) >= bound * (1.0 - 1e-12) && -g(k) > 0.0;
      const bool atLower = p(k) <= -bound * (1.0 - 1e-12) && -g(k) < 0.0;
      if (!atUpper && !atLower)
        free.push_back(k);
    }
    if (free.empty())
    {
      result.converged = true; // every parameter pinned at a bound
      break;
    }
    const auto nf = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd Af(nf, nf);
    Eigen::VectorXd gf(nf);
    double maxDiag = 0.0;
    for (Eigen::Index a = 0; a < nf; ++a)
    {
      gf(a) = g(free[static_cast<std::size_t>(a)]);
      for (Eigen::Index b = 0; b < nf; ++b)
        Af(a, b) = A(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
      maxDiag = std::max(maxDiag, Af(a, a));
    }
    bool accepted = false;
    for (int tries = 0; tries < 16 && !accepted; ++tries)
    {
      // Marquardt scaling with a floor: a parameter whose column has (nearly) vanished still
      // gets damping relative to the others instead of an unbounded step.
      Eigen::MatrixXd Al = Af;
      for (Eigen::Index k = 0; k < nf; ++k)
        Al(k, k) += lambda * std::max(Af(k, k), std::max(1e-9 * maxDiag, 1e-300));
      const Eigen::VectorXd dpf = Al.ldlt().solve(-gf);
      // Per-parameter trust region (a factor e^2 per iteration, robust mode matching) and
      // projection onto the box; other parameters keep their full step.
      Eigen::VectorXd pNew = p;
      for (Eigen::Index a = 0; a < nf; ++a)
      {
        const Eigen::Index k = free[static_cast<std::size_t>(a)];
        pNew(k) = std::clamp(p(k) + std::clamp(dpf(a), -2.0, 2.0), -bound, bound);
      }
      checkCancel(); // one model evaluation per trial step
      Eigen::VectorXd rNew;
      try
      {
        rNew = residuals(pNew, nullptr);
      }
      catch (const std::exception&)
      {
        lambda *= 4.0;
        continue;
      }
      const double costNew = rNew.squaredNorm();
      if (std::isfinite(costNew) && costNew < cost)
      {
        const double decrease = (cost - costNew) / std::max(cost, 1e-300);
        const double step = (pNew - p).norm();
        p = pNew;
        r = rNew;
        cost = costNew;
        lambda = std::max(lambda / 3.0, 1e-12);
        accepted = true;
        if (decrease < options.tolerance || step < options.tolerance || cost < 1e-28)
          result.converged = true;
      }
      else
        lambda *= 4.0;
    }
    if (!accepted)
    {
      result.converged = true; // no descent direction left: a (local) minimum
      break;
    }
    J = jacobianAt(p, r, it + 1);
    done = it + 1;
    report(done, done + 1.0);
    if (result.converged)
      break;
  }
  result.residualsAfter = residuals(p, &result.modelAfter);
  result.costAfter = result.residualsAfter.squaredNorm();
  result.updated = rotorAt(p);

  // Known measurement sigmas: weight the rows by 1 / (residual sigma) and use s^2 = 1.
  bool knownVariance = true;
  for (const UpdateTarget& t : m_targets)
    knownVariance = knownVariance && t.sigma > 0.0;
  Eigen::MatrixXd Js = J;
  if (knownVariance)
  {
    Eigen::Index row = 0;
    for (const UpdateTarget& t : m_targets)
    {
      const double ref = t.kind == UpdateTarget::Kind::Frequency ? t.frequencyHz
                         : t.kind == UpdateTarget::Kind::Damping ? t.dampingRatio
                                                                 : t.amplitudeM;
      const double residualSigma = t.weight * t.sigma / ref;
      const int rows = t.kind == UpdateTarget::Kind::Vector ? 2 : 1;
      for (int k = 0; k < rows; ++k)
        Js.row(row++) /= residualSigma;
    }
  }
  for (Eigen::Index k = 0; k < n; ++k)
    if (std::abs(p(k)) >= bound * (1.0 - 1e-12))
      result.warnings.push_back("parameter '" + m_paths[static_cast<std::size_t>(k)] +
                                "' ended at its bound (factor " + std::to_string(std::exp(p(k))) +
                                " of nominal): a target it acts on is out of reach");
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinU | Eigen::ComputeThinV);
  result.singularValues = svd.singularValues();
  const double smax = result.singularValues.size() ? result.singularValues(0) : 0.0;
  Eigen::VectorXd invS2 = Eigen::VectorXd::Zero(result.singularValues.size());
  std::vector<bool> identifiable(static_cast<std::size_t>(n), true);
  for (Eigen::Index k = 0; k < result.singularValues.size(); ++k)
  {
    const double s = result.singularValues(k);
    if (s > 1e-8 * smax && s > 0.0)
      invS2(k) = 1.0 / (s * s);
    else
    {
      Eigen::Index worst = 0;
      svd.matrixV().col(k).cwiseAbs().maxCoeff(&worst);
      identifiable[static_cast<std::size_t>(worst)] = false;
    }
  }
  // The rank-deficient directions have no finite variance: mark them infinite.
  const Eigen::MatrixXd covUnit = svd.matrixV() * invS2.asDiagonal() * svd.matrixV().transpose();
  const double s2 = knownVariance ? 1.0
                    : m > n       ? cost / static_cast<double>(m - n)
                                  : std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd cov = s2 * covUnit;
  result.correlation = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b)
    {
      const double d = std::sqrt(covUnit(a, a) * covUnit(b, b));
      result.correlation(a, b) = d > 0.0 ? covUnit(a, b) / d : (a == b ? 1.0 : 0.0);
    }
  for (Eigen::Index k = 0; k < n; ++k)
  {
    ParameterEstimate e;
    e.path = m_paths[static_cast<std::size_t>(k)];
    e.initial = m_nominal[static_cast<std::size_t>(k)];
    e.value = e.initial * std::exp(p(k));
    e.identifiable = identifiable[static_cast<std::size_t>(k)];
    e.standardDeviation = e.identifiable ? e.value * std::sqrt(std::max(cov(k, k), 0.0))
                                         : std::numeric_limits<double>::infinity();
    if (e.identifiable && std::isfinite(e.standardDeviation) && e.standardDeviation > e.value)
      e.identifiable = false;
    if (!e.identifiable)
      result.warnings.push_back("parameter '" + e.path +
                                "' is not identifiable from these targets (near-zero singular "
                                "value of the sensitivity matrix or standard deviation larger "
                                "than the value)");
    result.parameters.push_back(e);
  }
  if (m <= n && !knownVariance)
    result.warnings.push_back("as many parameters as residuals (" + std::to_string(n) +
                              " >= " + std::to_string(m) +
                              "): exact fit, no residual variance, standard deviations unknown");
  if (!result.converged)
    result.warnings.push_back("Levenberg-Marquardt stopped at the iteration limit");
  return result;
}

std::string updateResultJson(const UpdateResult& r)
{
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json params = json::array();
  for (const auto& p : r.parameters)
    params.push_back({ { "path", p.path },
                       { "initial", p.initial },
                       { "value", p.value },
                       { "std", num(p.standardDeviation) },
                       { "identifiable", p.identifiable } });
  json corr = json::array();
  for (Eigen::Index a = 0; a < r.correlation.rows(); ++a)
  {
    json row = json::array();
    for (Eigen::Index b = 0; b < r.correlation.cols(); ++b)
      row.push_back(num(r.correlation(a, b)));
    corr.push_back(row);
  }
  json res = json::array();
  for (std::size_t k = 0; k < r.targetLabels.size(); ++k)
    res.push_back({ { "target", r.targetLabels[k] },
                    { "before", r.residualsBefore(static_cast<Eigen::Index>(k)) },
                    { "after", r.residualsAfter(static_cast<Eigen::Index>(k)) } });
  std::vector<double> sv(r.singularValues.data(),
                         r.singularValues.data() + r.singularValues.size());
  return json{
    { "parameters", params },
    { "correlation", corr },
    { "residuals", res },
    { "model_before", r.modelBefore },
    { "model_after", r.modelAfter },
    { "cost_before", r.costBefore },
    { "cost_after", r.costAfter },
    { "iterations", r.iterations },
    { "converged", r.converged },
    { "singular_values", sv },
    { "warnings", r.warnings }
  }.dump(1);
}

} // namespace rotortwin::sim::updating
