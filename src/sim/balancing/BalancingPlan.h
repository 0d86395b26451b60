#pragma once
/// A balancing correction from an estimated unbalance: what to mount on each plane, what it
/// leaves, and what the probes will read afterwards.
///
///   U      the unbalance of the measured state per plane (UnbalanceEstimator.h), rig frame;
///   T_on   trial weights still on the rotor (TrialWeight.h);
///   C      the correction to add: C = -(U + T_on), split onto holes and screws (HoleSplit.h);
///   after  the residual U + T_on + C_mounted per plane, its ISO 21940-11 grade
///          (BalanceQuality.h) beside the grade before (of U + T_on), and the vectors expected at
///          every probe and speed, R' = R + H (T_on + C_mounted) (predictAfterAdding).

#include "sim/balancing/BalanceQuality.h"
#include "sim/balancing/HoleSplit.h"
#include "sim/balancing/InfluenceMatrix.h"
#include "sim/balancing/UnbalanceEstimator.h"

#include <complex>
#include <limits>
#include <string>
#include <vector>

namespace rotortwin::sim::balancing
{

struct PlanOptions
{
  EstimateOptions estimate;
  /// Trial weights still on the rotor when the measured state was taken, per matrix plane
  /// (rig frame, kg m); empty: none.
  Eigen::VectorXcd leftOnKgM;
  HolePattern holes;
  std::vector<double> screwMassesKg;
  int maxHolesPerPlane = 2;
  /// For the grade: rotor mass, centre of mass, plane positions (per matrix plane) and the
  /// service speed (NaN: the highest channel speed).
  double rotorMassKg = 0.0;
  double centreOfMassM = 0.0;
  std::vector<double> planePositionsM;
  double serviceSpeedRpm = std::numeric_limits<double>::quiet_NaN();
};

struct PlaneCorrection
{
  std::string plane;
  std::complex<double> correctionKgM; ///< -(U + T_on), rig frame
  HoleSplitResult split;
  std::complex<double> residualAfterKgM; ///< U + T_on + mounted
};

struct ChannelPrediction
{
  BalancingChannel channel;
  std::complex<double> beforeM; ///< measured (project convention)
  std::complex<double> afterM;  ///< expected after the correction
};

struct BalancingPlan
{
  UnbalanceEstimate estimate;
  std::vector<PlaneCorrection> corrections; ///< per estimated plane
  std::vector<ChannelPrediction> predictions;
  BalanceGrade gradeBefore, gradeAfter;
  double serviceSpeedRpm = 0.0;
  bool gradeKnown = false;
};

/// Throws std::invalid_argument as estimateUnbalance and splitOntoHoles do.
BalancingPlan planBalancing(const InfluenceMatrix& matrix,
                            const BalancingRun& state,
                            const PlanOptions& options);

/// The RK 4 kit's screws: what a lab drawer holds (grams): 0.1 to 2.0 g.
std::vector<double> defaultScrewMassesKg();

} // namespace rotortwin::sim::balancing
