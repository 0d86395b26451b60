#pragma once
/// How large a mesh the solvers can hold, checked before anything is allocated (by the model
/// reader for max_element_length_m and by buildMesh for a length given as an option).

#include <cstddef>
#include <optional>
#include <string>

namespace rotortwin::model
{

/// Most shaft elements a mesh may have. The full model's matrices are dense: with 4 degrees of
/// freedom per node, M, C, G and K of n elements take 4 * (4 (n + 1))^2 * 8 bytes, about 2 GB at
/// 2000 elements, and the state-space eigenproblem twice the size again; beyond that the machine
/// (24 GB) runs out before an answer.
inline constexpr std::size_t kMaxMeshElements = 2000;

/// Why a shaft of `shaftLengthM` meshed at `maxElementLengthM` would be too large to solve, with
/// the figures (elements, memory, the smallest length that fits); empty when it fits. Counts
/// ceil(L / maxElementLengthM) elements, a lower bound of what the mesher makes.
std::optional<std::string> meshSizeProblem(double shaftLengthM, double maxElementLengthM);

} // namespace rotortwin::model
