#pragma once
/// Vector tables (io/VectorTable.h) as balancing runs (sim/balancing): channels are the probes at
/// each speed (speeds within 2 % of each other are one speed, the mean of its vectors), the
/// vectors of one channel its repeated acquisitions.

#include "io/VectorTable.h"
#include "model/Rotor.h"
#include "sim/balancing/CampaignScores.h"
#include "sim/balancing/InfluenceMatrix.h"

#include <string>
#include <vector>

namespace rotortwin::cli
{

/// Reads a table for balancing: the campaign's features file opens with the shipped
/// response-to-added-mass mapping (rk4-campaign-response), any other with the mapping its header
/// picks. Only 1X vectors are kept.
io::VectorTable readBalancingTable(const std::string& path);

/// The channels (probe, speed) of the 1X vectors, probes in order of first appearance, speeds
/// ascending.
std::vector<sim::balancing::BalancingChannel> channelsOf(const io::VectorTable& table);

/// All 1X vectors of the table as one run on these channels (each vector within 3 % of a
/// channel's speed is a repeat of it); rows whose run name does not start with `runPrefix` are
/// left out (empty: all).
sim::balancing::BalancingRun runOf(const io::VectorTable& table,
                                   const std::vector<sim::balancing::BalancingChannel>& channels,
                                   const std::string& runPrefix = {});

/// The labelled conditions of the RK 4 campaign's features table: rows grouped by the
/// attribute `condition_id`, the truth from `U1_re/_im`, `U2_re/_im` (g mm, rig frame), trial
/// conditions the single-disk ones (config D1, D2) and the baseline. Throws std::runtime_error
/// naming the file when the table lacks these attributes.
std::vector<sim::balancing::LabelledCondition> campaignConditions(
  const io::VectorTable& table,
  const std::vector<sim::balancing::BalancingChannel>& channels);

/// Mass [kg] and centre of mass [m from the shaft's left end] of the rotor: shaft sections as
/// conical frusta of their material's density (centre of each at its middle), disks as given.
struct RotorMass
{
  double massKg = 0.0;
  double centreOfMassM = 0.0;
};
RotorMass rotorMassOf(const model::Rotor& rotor);

} // namespace rotortwin::cli
