#include "sim/balancing/BalancingFrame.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim::balancing
{

namespace
{
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

std::string toString(AngleSense sense)
{
  return sense == AngleSense::WithRotation ? "with rotation" : "against rotation";
}

AngleSense parseAngleSense(const std::string& text)
{
  if (text == "with rotation" || text == "with")
    return AngleSense::WithRotation;
  if (text == "against rotation" || text == "against")
    return AngleSense::AgainstRotation;
  throw std::invalid_argument("angle sense '" + text +
                              "' is neither 'with rotation' nor 'against rotation'");
}

double wrapDeg(double angleDeg)
{
  double a = std::fmod(angleDeg + 180.0, 360.0);
  if (a < 0.0)
    a += 360.0;
  return a - 180.0;
}

double BalancingFrame::modelPhaseDeg(double rigAngleDeg) const
{
  const double s = sense == AngleSense::WithRotation ? 1.0 : -1.0;
  return wrapDeg(keyphasorOffsetDeg + s * rigAngleDeg);
}

double BalancingFrame::rigAngleDeg(double modelPhaseDeg) const
{
  const double s = sense == AngleSense::WithRotation ? 1.0 : -1.0;
  return wrapDeg(s * (modelPhaseDeg - keyphasorOffsetDeg));
}

std::complex<double> BalancingFrame::workPhasor(std::complex<double> projectPhasor) const
{
  return sense == AngleSense::WithRotation ? projectPhasor : std::conj(projectPhasor);
}

std::complex<double> BalancingFrame::workCoefficient(std::complex<double> modelResponse) const
{
  const std::complex<double> turn = std::polar(1.0, keyphasorOffsetDeg * kDegToRad);
  return sense == AngleSense::WithRotation ? modelResponse * turn
                                           : std::conj(modelResponse) * std::conj(turn);
}

std::complex<double> polarVector(double magnitude, double angleDeg)
{
  return std::polar(magnitude, angleDeg * kDegToRad);
}

double angleDegOf(std::complex<double> v)
{
  return std::arg(v) / kDegToRad;
}

} // namespace rotortwin::sim::balancing
