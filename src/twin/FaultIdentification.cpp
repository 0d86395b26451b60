#include "twin/FaultIdentification.h"

#include "sim/RotorAssembler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotortwin::twin
{

namespace
{

using sim::faults::FaultForceIdentifier;
using sim::faults::OrderIdentification;

bool finite(std::complex<double> z)
{
  return std::isfinite(z.real()) && std::isfinite(z.imag());
}

} // namespace

OrderIdentification monteCarloByNode(const FaultForceIdentifier& identifier,
                                     const OrderIdentification& leastSquares,
                                     const sim::faults::MonteCarloSearchOptions& options,
                                     const JobControl& control,
                                     double progressFrom,
                                     double progressTo)
{
  OrderIdentification out;
  out.order = leastSquares.order;
  out.load = leastSquares.load;
  const std::size_t n = leastSquares.candidates.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    control.checkCancel();
    sim::faults::MonteCarloSearchOptions o = options;
    o.seed = options.seed + k;
    const OrderIdentification one =
      identifier.monteCarlo(out.order, out.load, o, { leastSquares.candidates[k].node });
    out.candidates.push_back(one.bestFit());
    out.evaluations += one.evaluations;
    out.measurementCount = one.measurementCount;
    out.method = one.method;
    if (out.candidates.back().relativeResidual < out.candidates[out.best].relativeResidual)
      out.best = out.candidates.size() - 1;
    control.report(progressFrom + (progressTo - progressFrom) * double(k + 1) / double(n));
  }
  return out;
}

FaultIdentificationResult identifyFaults(const io::RigLog& log,
                                         const std::string& source,
                                         const model::Rotor& rotor,
                                         const std::vector<ProbeChannel>& mapping,
                                         const FaultIdentificationOptions& options,
                                         const JobControl& control)
{
  if (options.orders.empty())
    throw std::runtime_error(source + ": no order to identify (1x, 2x or both)");
  if (!log.keyphasorChannel)
    throw std::runtime_error(source + ": no keyphasor channel: 1x vectors need one (map it in "
                                      "the import panel)");
  NxVectorOptions measure;
  measure.orders = { 1, 2 };
  const NxVectorResult v = measureNxVectors(log, rotor, measure, mapping, source);

  FaultIdentificationResult out;
  out.speedRpm = v.speedRpm;
  out.notes = v.notes;
  std::vector<sim::faults::HarmonicMeasurement> data;
  for (const auto& [order, load] : options.orders)
  {
    if (order != 1 && order != 2)
      throw std::runtime_error(source + ": order " + std::to_string(order) +
                               " is not measured (1x and 2x are)");
    sim::faults::HarmonicMeasurement h;
    h.speedRpm = v.speedRpm;
    h.order = order;
    h.probePhasors.resize(static_cast<Eigen::Index>(v.probes.size()));
    for (std::size_t p = 0; p < v.probes.size(); ++p)
      h.probePhasors(static_cast<Eigen::Index>(p)) = v.probes[p].phasorM[order == 1 ? 0 : 1];
    data.push_back(h);
  }
  for (const auto& p : v.probes)
    if (finite(p.phasorM[0]))
    {
      out.largestOneXM = std::max(out.largestOneXM, std::abs(p.phasorM[0]));
      out.largestTwoXM = std::max(out.largestTwoXM, std::abs(p.phasorM[1]));
    }
  control.checkCancel();
  control.report(0.02);
  const sim::RotorAssembler assembler(rotor);
  const FaultForceIdentifier identifier(assembler, data);
  const bool mc = options.monteCarlo;
  const double share = 1.0 / double(options.orders.size());
  for (std::size_t k = 0; k < options.orders.size(); ++k)
  {
    control.checkCancel();
    const auto [order, load] = options.orders[k];
    out.leastSquares.push_back(identifier.leastSquares(order, load));
    control.report(share * (double(k) + (mc ? 0.1 : 1.0)));
    if (mc)
      out.monteCarlo.push_back(monteCarloByNode(identifier,
                                                out.leastSquares.back(),
                                                options.monteCarloOptions,
                                                control,
                                                share * (double(k) + 0.1),
                                                share * double(k + 1)));
  }
  return out;
}

} // namespace rotortwin::twin
