#include "sim/CampbellDiagram.h"

#include "sim/ModeTracking.h"

namespace rotortwin::sim
{

double campbellAnalysisSpeed(double speedRpm)
{
  return speedRpm == 0.0 ? 0.01 : speedRpm;
}

CampbellDiagram computeCampbell(const ModalAnalysis& analysis,
                                const std::vector<double>& speedsRpm,
                                CampbellOptions options)
{
  return trackCampbell(AnalysisModes(analysis), speedsRpm, options);
}

} // namespace rotortwin::sim
