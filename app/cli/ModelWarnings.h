#pragma once
/// The model-conditioning warnings of sim/ModelConditioning.h as the CLI shows them: one line
/// per warning on standard error ("rotortwin-cli COMMAND: warning: FEATURE: MESSAGE"), so that
/// the answer on standard output stays as it was, and a "warnings" array in --json output.

#include "sim/ModelConditioning.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace rotortwin::cli
{

inline void printModelWarnings(const std::string& command,
                               const std::vector<sim::ConditioningWarning>& warnings)
{
  for (const auto& w : warnings)
    std::cerr << "rotortwin-cli " << command << ": warning: " << w.feature << ": " << w.message
              << "\n";
}

inline nlohmann::ordered_json modelWarningsJson(
  const std::vector<sim::ConditioningWarning>& warnings)
{
  auto list = nlohmann::ordered_json::array();
  for (const auto& w : warnings)
    list.push_back({ { "feature", w.feature }, { "message", w.message } });
  return list;
}

} // namespace rotortwin::cli
