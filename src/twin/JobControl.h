#pragma once
/// How a long use case reports progress and learns of a cancel, without knowing the front end:
/// `progress(f)` with f in [0, 1] (from the thread the use case runs on), and `check()` between
/// steps, which throws the front end's own cancel exception when the user cancelled (the
/// workbench's AnalysisContext::check, a CLI's signal flag). Both may be empty.

#include <functional>

namespace rotortwin::twin
{

struct JobControl
{
  std::function<void(double fraction)> progress;
  std::function<void()> check;

  void report(double fraction) const
  {
    if (progress)
      progress(fraction);
  }
  void checkCancel() const
  {
    if (check)
      check();
  }
};

} // namespace rotortwin::twin
