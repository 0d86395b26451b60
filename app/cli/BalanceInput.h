#pragma once
/// Vector tables (io/VectorTable.h) for balancing (sim/balancing/BalancingInput.h).

#include "io/VectorTable.h"
#include "sim/balancing/BalancingInput.h"
#include "sim/balancing/CampaignScores.h"

#include <string>
#include <vector>

namespace rotortwin::cli
{

/// Reads a table for balancing: the campaign's features file opens with the shipped
/// response-to-added-mass mapping (rk4-campaign-response), any other with the mapping its header
/// picks. Only 1X vectors are kept.
io::VectorTable readBalancingTable(const std::string& path);

/// The table's 1X vectors with their run names.
std::vector<sim::balancing::VectorRecord> recordsOf(const io::VectorTable& table);

/// The labelled conditions of the RK 4 campaign's features table: rows grouped by the
/// attribute `condition_id`, the truth from `U1_re/_im`, `U2_re/_im` (g mm, rig frame), trial
/// conditions the single-disk ones (config D1, D2) and the baseline. Throws std::runtime_error
/// naming the file when the table lacks these attributes.
std::vector<sim::balancing::LabelledCondition> campaignConditions(
  const io::VectorTable& table,
  const std::vector<sim::balancing::BalancingChannel>& channels);

} // namespace rotortwin::cli
