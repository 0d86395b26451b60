#pragma once
/// What runs before the window's first paint, for measuring it: with ROTORTWIN_STARTUP_TRACE=1
/// in the environment, traceStartup() writes one line per phase to standard error, with the
/// milliseconds since the process started (wall time, from the kernel's start time of the
/// process, so the dynamic loader's share counts) and the GUI thread's CPU milliseconds. Without
/// the variable it does nothing.

namespace rotortwin::workbench
{

void traceStartup(const char* phase);

} // namespace rotortwin::workbench
