#pragma once
/// Root of a scalar function on a bracket by the Illinois variant of regula falsi (Dowell and
/// Jarratt, BIT 11, 1971): the secant through the bracket ends, with the retained end's value
/// halved whenever the same end is kept twice, which restores superlinear convergence where
/// plain regula falsi stalls. Used for critical speeds, g(s) = 60 f_d(s) - n s [rpm].

#include <cmath>

namespace rotortwin::sim
{

/// g(a) = ga and g(b) = gb must have opposite signs. Stops when the bracket is narrower than
/// `tolerance` or after `maxIterations`; returns the last secant point. `g` may carry state
/// (a tracked mode) from one call to the next: it is called at each new point in order.
template<class Function>
double illinoisRoot(double a,
                    double b,
                    double ga,
                    double gb,
                    double tolerance,
                    Function&& g,
                    int maxIterations = 200)
{
  for (int k = 0; k < maxIterations && std::abs(b - a) > tolerance; ++k)
  {
    const double c = (a * gb - b * ga) / (gb - ga);
    const double gc = g(c);
    if (gc * gb < 0)
    {
      a = b;
      ga = gb;
    }
    else
      ga *= 0.5;
    b = c;
    gb = gc;
    if (gc == 0.0)
      break;
  }
  return b;
}

} // namespace rotortwin::sim
