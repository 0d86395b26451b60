#pragma once
/// What a CLI run may allocate: refuse an option that would need more memory than the machine
/// has before allocating, with the figure (model/MemoryBudget.h, shared with the file readers).

#include "model/MemoryBudget.h"

namespace rotortwin::cli
{
using model::memoryProblem;
using model::memoryText;
using model::physicalMemoryBytes;
} // namespace rotortwin::cli
