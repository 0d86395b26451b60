#pragma once
/// Warnings about a valid rotor model whose analyses are degenerate or numerically fragile, in
/// the user's words and naming the model feature at fault. The analyses still answer; these say
/// how far the answer can be trusted. Checked (thresholds and why):
///
///  - Lateral support. With no bearing stiffness in x or in y (no bearing, or every stiffness
///    coefficient zero at every table speed) the rotor is free-free in that plane: two
///    rigid-body modes (translation and tilt) of 0 Hz, which meet every n x line at 0 rpm and
///    are not critical speeds; their damping ratio is round-off. With stiffness at a single
///    axial position and no rotational stiffness, the rotor can still tilt freely about it.
///  - Supports far stiffer than the shaft. The shaft's own bending stiffness between the outer
///    bearings is k_shaft = 48 E I / L^3 (a simply supported beam loaded at mid-span, smallest
///    I along the span). A bearing more than 1e9 x k_shaft adds nothing to the low modes that a
///    pinned support would not (a pinned end is reached at about 100-1000 x) but spreads the
///    stiffness matrix over more than 9 more decades: the modes it creates lie far above any
///    speed of interest (up to 1e18 Hz for 1e30 N/m), and of the 15-16 digits of double
///    precision the low modes and damping ratios keep fewer than 7. (1e12 N/m on a 20 mm shaft,
///    a common way to write "pinned", is 1e7 x and passes.)
///  - Very short shaft elements. An element shorter than 1e-3 x its diameter or than 1e-3 x
///    its neighbour's length (a 10 um section between 0.3 m ones) makes the element stiffness
///    scale as 1/l^3 against the neighbours': 1e9 x stiffer for a 1000 x shorter element, the
///    same loss of digits as an over-stiff support. The section it comes from is named.
///  - No damping at all (no bearing damping, no material damping): every resonance of a
///    harmonic response is unbounded and an unbalance response at a critical speed is
///    singular.

#include <string>
#include <vector>

namespace rotortwin::sim
{

class RotorAssembler;

struct ConditioningWarning
{
  /// The model feature at fault in the model file's words ("bearing 'A motor side'",
  /// "section 2", "bearings").
  std::string feature;
  /// What it does to the answers and what to change, one sentence or two.
  std::string message;
};

/// The warnings for an assembled rotor (empty for a well-posed one, e.g. the shipped models).
std::vector<ConditioningWarning> conditioningWarnings(const RotorAssembler& assembler);

/// True when the rotor has no lateral stiffness in x or in y (free-free in that plane).
bool laterallyFree(const RotorAssembler& assembler);

} // namespace rotortwin::sim
