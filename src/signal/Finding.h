#pragma once
/// One diagnostic finding: what fault a signal points to, why, and how sure the rule is.
/// Produced by signal::diagnoseChannel / diagnoseProbePair (Diagnosis.h) and by the fault
/// identification in src/sim; shown by the CLI's `diagnose` and the workbench.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace rotortwin::signal
{

struct Finding
{
  /// Machine-readable fault kind: "unbalance", "misalignment", "bent_shaft", "rub",
  /// "oil_whirl", "looseness", "bearing_outer_race", "bearing_inner_race", "bearing_ball",
  /// "bearing_cage", "bearing_defect_type_unclear" (BearingDiagnosis.h), ...
  std::string kind;
  /// Human-readable evidence: the numbers the rule looked at.
  std::string evidence;
  /// 0..1: how strongly the evidence supports the kind (a rule's score, not a probability).
  double confidence = 0.0;
  /// Channel (or probe pair "X1/Y1") the finding is based on; empty when not channel-bound.
  std::string channel;
  /// Characteristic frequency of the finding (defect frequency, 1x, ...), when there is one.
  std::optional<double> frequencyHz;
};

/// Sort findings by descending confidence (stable for equal confidence).
inline void sortByConfidence(std::vector<Finding>& findings)
{
  std::stable_sort(findings.begin(),
                   findings.end(),
                   [](const Finding& a, const Finding& b) { return a.confidence > b.confidence; });
}

} // namespace rotortwin::signal
