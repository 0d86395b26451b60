#pragma once
/// Fault-force identification by equivalent harmonic loads (Bachschmid, Pennacchi and Vania,
/// "Identification of multiple faults in rotor systems", J. Sound Vib. 254(2), 327-366, 2002).
///
/// Given measured nx vectors R_meas (probe phasors, one or several speeds, one harmonic order at
/// a time) and the healthy model, the fault is represented by an equivalent load system at one
/// candidate node j. With the probe receptances P(Omega, n) (ProbeReceptance.h) the model
/// response is linear in the unknown load parameters x:
///
///     R_model = A_j x,   A_j stacked over the measured speeds,
///
/// and x follows from complex linear least squares. The relative residual
///
///     delta_j = sqrt( |A_j x - R_meas|^2 / |R_meas|^2 )
///
/// mapped along the shaft locates the fault at its minimum. Load models per order:
///   Unbalance       one complex unknown U = m e e^{i phi} [kg m]; forward 1x force
///                   F = U Omega^2 (1, -i) on (x, y) (HarmonicLoad.h forward pattern), so a
///                   single U explains every speed.
///   Force           Fx, Fy [N], constant over speed (e.g. the 2x misalignment reaction at a
///                   coupling: Sekhar and Prabhu, J. Sound Vib. 185(4), 1995).
///   ForceAndMoment  Fx, Fy [N] and Mx, My [N m] on (thetaX, thetaY).
/// Phasors follow HarmonicLoad.h: fx(t) = Re(Fx e^{i n Omega t}), so |Fx| is the amplitude and
/// arg(Fx) the phase p of fx = |Fx| cos(n Omega t + p).
///
/// Two faults at once (section 4 of the same paper: multiple faults): the equivalent loads at two
/// candidate nodes j < k, R_model = [A_j A_k] [x_j; x_k], fitted for every pair. The receptances
/// are shared by all pairs: the Gram matrix A^H A of every node's columns and A^H b are formed
/// once, so a pair costs one small (2u x 2u) solve, and
///     |A x - b|^2 = |b|^2 - Re(x^H A^H b)    at the least-squares x.
/// Whether the second fault is needed is an F-test on the nested fits (real counts: m complex
/// equations are 2m real ones, u complex unknowns 2u real ones):
///     F = ((S1 - S2) / (2u)) / (S2 / (2m - 4u)),
/// S1, S2 the squared residuals of the best single and the best pair; the second fault is
/// accepted when the upper-tail probability of F(2u, 2m - 4u) is below alpha / pairs
/// (Bonferroni: the best of all pairs is tested, not one chosen in advance; default alpha 0.01).
/// Weighting: measurement noise on nx vectors is roughly proportional to the amplitude (gain,
/// calibration, runout scatter), so the pair search weights each equation by 1 / |R_meas|
/// (Weighting::Relative, the maximum-likelihood fit for relative noise, and the one for which
/// the F-test's equal-variance assumption holds); the single-fault map keeps the plain
/// residual by default (Weighting::Absolute).
///
/// The receptances come from one sparse LU of Z^T per speed and order (SparseHarmonicSolver.h):
/// Z^T X = Cp^T gives the probe rows of Z^-1 for every DOF at once (reciprocity); the dense LU
/// is kept as the reference path (ReceptanceSolver::Dense).
///
/// The thesis' random search is kept as a baseline (MonteCarloForceSearch): random magnitudes
/// and phases of the same unknowns at each candidate node, the lowest residual wins.

#include "sim/RotorAssembler.h"

#include <Eigen/Dense>

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace rotortwin::sim::faults
{

/// One measured harmonic vector set: the probe phasors at one speed and order. Phasors are
/// A e^{-i phi} for r(t) = A cos(n Omega t - phi) (A zero-to-peak [m], phi the phase lag).
/// A probe without a measurement holds NaN (it is left out of the fit).
struct HarmonicMeasurement
{
  double speedRpm = 0.0;
  int order = 1;
  Eigen::VectorXcd probePhasors; ///< one per model probe, model order
};

/// The phasor of r(t) = A cos(n Omega t - phi).
std::complex<double> phasorFromAmplitudePhase(double amplitudeM, double phaseLagDeg);

enum class EquivalentLoad
{
  Unbalance,
  Force,
  ForceAndMoment
};
std::string toString(EquivalentLoad load);

struct CandidateFit
{
  std::size_t node = 0;
  double positionM = 0.0;
  double relativeResidual = 0.0;
  /// Unbalance: {U}; Force: {Fx, Fy}; ForceAndMoment: {Fx, Fy, Mx, My}.
  Eigen::VectorXcd parameters;
};

/// The identification for one harmonic order.
struct OrderIdentification
{
  int order = 1;
  EquivalentLoad load = EquivalentLoad::Unbalance;
  std::vector<CandidateFit> candidates; ///< every candidate node, ascending z (the residual map)
  std::size_t best = 0;                 ///< index into candidates
  std::size_t measurementCount = 0;     ///< complex equations used
  std::size_t evaluations = 0;          ///< residual evaluations (Monte Carlo baseline)
  std::string method;                   ///< "least-squares" or "montecarlo"

  const CandidateFit& bestFit() const { return candidates.at(best); }
  /// Physical reading of the best fit: "unbalance 31.2 g mm at 45.0 deg at z = 0.275 m" or
  /// "force Fx 1.20 N (phase 30.0 deg), Fy ...".
  std::string describeBest() const;
};

struct MonteCarloSearchOptions
{
  std::size_t samplesPerNode = 3000;
  std::uint64_t seed = 1;
  /// Range of each unknown's magnitude: uniform in [min, max] (the thesis: 0.1..100 N).
  double forceMinN = 0.1, forceMaxN = 100.0;
  double momentMinNm = 0.001, momentMaxNm = 10.0;
  /// Unbalance magnitudes are drawn log-uniformly in [min, max] kg m.
  double unbalanceMinKgM = 1e-7, unbalanceMaxKgM = 1e-3;
};

/// Least-squares weighting of the measured phasors (see the header comment).
enum class Weighting
{
  Absolute, ///< |A x - b|^2
  Relative  ///< sum |(A x - b)_i / b_i|^2 (1 / |b_i| floored at 1e-3 max |b|)
};

/// Two faults found together (same order and load model at both positions).
struct PairFit
{
  std::size_t nodeA = 0, nodeB = 0; ///< nodeA < nodeB
  double positionAM = 0.0, positionBM = 0.0;
  double relativeResidual = 0.0;
  Eigen::VectorXcd parametersA, parametersB; ///< as CandidateFit::parameters
};

struct TwoFaultIdentification
{
  int order = 1;
  EquivalentLoad load = EquivalentLoad::Unbalance;
  OrderIdentification single; ///< the one-fault least squares (residual map)
  PairFit bestPair;
  std::size_t pairsTried = 0;
  /// F statistic of the second fault, its upper-tail probability, the degrees of freedom.
  double fStatistic = 0.0, pValue = 1.0;
  int dof1 = 0, dof2 = 0;
  double alpha = 1e-2;
  Weighting weighting = Weighting::Relative;
  bool secondFaultNeeded = false;
  /// The faults in physical terms: the single fault unless the second is needed (or
  /// forceTwo), then both, with the residuals and the F-test.
  std::string describe(bool forceTwo = false) const;
};

/// Upper-tail probability of the F distribution, P(F(d1, d2) > f) = I_{d2/(d2+d1 f)}(d2/2, d1/2)
/// (regularized incomplete beta by its continued fraction, Numerical Recipes 6.4).
double fDistributionUpperTail(double f, double d1, double d2);

enum class ReceptanceSolver
{
  Sparse, ///< sparse LU of Z^T per speed (default)
  Dense   ///< dense LU (reference)
};

class FaultForceIdentifier
{
public:
  /// Probe receptances at every measured speed and order are computed once here (one LU each).
  /// Throws std::invalid_argument for measurements of the wrong size, negative speeds, or no
  /// finite phasor. The assembler must outlive the identifier.
  FaultForceIdentifier(const RotorAssembler& healthy,
                       std::vector<HarmonicMeasurement> data,
                       ReceptanceSolver solver = ReceptanceSolver::Sparse);

  /// The orders present in the data, ascending.
  std::vector<int> orders() const;
  /// Complex least squares at every node (or at the given candidate nodes).
  OrderIdentification leastSquares(int order,
                                   EquivalentLoad load,
                                   const std::vector<std::size_t>& candidateNodes = {},
                                   Weighting weighting = Weighting::Absolute) const;
  /// One fault, then the best pair of distinct candidate nodes, and the F-test deciding whether
  /// the second is needed. Throws std::invalid_argument when there are too few equations for
  /// two faults (2m - 4u < 1).
  TwoFaultIdentification twoFaults(int order,
                                   EquivalentLoad load,
                                   double alpha = 1e-2,
                                   const std::vector<std::size_t>& candidateNodes = {},
                                   Weighting weighting = Weighting::Relative) const;
  /// The receptance (measured probes x DOFs) of block k, in data order (for tests).
  const Eigen::MatrixXcd& receptance(std::size_t k) const { return m_blocks.at(k).receptance; }
  /// The thesis' random search over the same unknowns, as a baseline.
  OrderIdentification monteCarlo(int order,
                                 EquivalentLoad load,
                                 const MonteCarloSearchOptions& options,
                                 const std::vector<std::size_t>& candidateNodes = {}) const;

  /// Default load model per order: Unbalance at 1x, Force otherwise.
  static EquivalentLoad defaultLoadFor(int order)
  {
    return order == 1 ? EquivalentLoad::Unbalance : EquivalentLoad::Force;
  }

private:
  struct Block
  {
    double omega = 0.0;
    int order = 1;
    Eigen::MatrixXcd receptance; ///< measured probes x DOFs
    Eigen::VectorXcd measured;   ///< measured probes
  };
  /// A_j for one node, stacked over the blocks of that order; b the stacked measurements.
  void system(std::size_t node,
              int order,
              EquivalentLoad load,
              Eigen::MatrixXcd& a,
              Eigen::VectorXcd& b) const;
  std::vector<std::size_t> nodesOrAll(const std::vector<std::size_t>& nodes) const;

  const RotorAssembler& m_assembler;
  std::vector<Block> m_blocks;
};

} // namespace rotortwin::sim::faults
