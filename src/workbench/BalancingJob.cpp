#include "workbench/BalancingJob.h"

#include "twin/Balancing.h"

#include <QCoreApplication>

#include <cmath>

namespace rotortwin::workbench
{

namespace
{
namespace sb = sim::balancing;

/// The context lupdate gives a tr() call in this namespace (its texts are in the .ts files
/// under it; another context here would never find their translations).
QString tr(const char* text)
{
  return QCoreApplication::translate("rotortwin::workbench", text);
}

QString num(double v, int decimals)
{
  return QString::number(v, 'f', decimals);
}
} // namespace

BalancingJobOutcome runBalancingJob(const BalancingJobInput& in, const std::atomic<bool>* cancel)
{
  BalancingJobOutcome out;
  out.methodUsed = in.method;
  try
  {
    twin::BalancingOptions o;
    o.rotor = in.rotor;
    o.modelPath = in.modelPath.toStdString();
    o.method = in.method.toStdString();
    o.reference = { in.reference.path.trimmed().toStdString(),
                    in.reference.run.trimmed().toStdString() };
    o.state = { in.state.path.trimmed().toStdString(), in.state.run.trimmed().toStdString() };
    const bool trials = in.method == QLatin1String("icm") || in.method == QLatin1String("hybrid") ||
                        (in.fitFrame && in.method != QLatin1String("calibration"));
    const BalancingStep* steps[] = { &in.trialOne, &in.trialTwo };
    if (trials)
      for (std::size_t k = 0; k < in.trials.size() && k < 2; ++k)
      {
        if (steps[k]->path.trimmed().isEmpty())
        {
          if (in.method == QLatin1String("icm") || in.method == QLatin1String("hybrid"))
            throw std::runtime_error(
              tr("%1: no vector file given")
                .arg(k == 0 ? tr("Trial on plane 1") : tr("Trial on plane 2"))
                .toStdString());
          break;
        }
        o.trialSteps.push_back(
          { steps[k]->path.trimmed().toStdString(), steps[k]->run.trimmed().toStdString() });
        o.trials.push_back(in.trials[k]);
      }
    for (const auto& p : in.planes)
      o.planes.push_back(p.toStdString());
    if (in.method != QLatin1String("calibration"))
      o.frame = in.frame;
    o.fitFrame = in.fitFrame;
    for (const auto& [key, choice] : in.channelChoice)
      o.channelChoice[{ key.first.toStdString(), key.second }] = choice;
    o.screwMassesKg = in.screwMassesKg;
    o.holes = in.holes;
    o.maxHolesPerPlane = in.maxHolesPerPlane;
    if (in.reference.path.trimmed().isEmpty())
      throw std::runtime_error(
        tr("%1: no vector file given").arg(tr("Reference run")).toStdString());
    const twin::BalancingResult r = twin::runBalancing(o, cancel);
    out.methodUsed = QString::fromStdString(r.methodUsed);
    out.channels = r.channels;
    out.plan = r.plan;
    out.frame = r.frame;
    out.rotorMassKg = r.rotorMassKg;
    out.frameSource =
      r.frameSource == "calibration"
        ? tr("from the calibration (%1)").arg(QString::fromStdString(r.calibrationSource))
      : r.frameSource == "fitted"
        ? tr("fitted from the trial runs (twin gain %1)").arg(num(r.twinGain, 3))
        : tr("as entered");

    out.bookkeeping << tr("Angles are on the disk's hole scale, counted %1 from its 0 deg mark.")
                         .arg(out.frame.sense == sb::AngleSense::AgainstRotation
                                ? tr("against the rotation")
                                : tr("with the rotation"));
    out.bookkeeping << tr("The keyphasor sees the 0 deg mark at %1 deg (model frame), %2.")
                         .arg(num(out.frame.keyphasorOffsetDeg, 1), out.frameSource);
    for (std::size_t k = 0; k < o.trials.size(); ++k)
    {
      const auto& t = o.trials[k];
      out.bookkeeping << tr("Trial %1 on %2: %3 g at %4 mm, %5 deg, %6, %7.")
                           .arg(k + 1)
                           .arg(in.planes.value(static_cast<int>(t.plane)))
                           .arg(num(t.massKg * 1e3, 2), num(t.radiusM * 1e3, 1), num(t.angleDeg, 1))
                           .arg(t.action == sb::TrialAction::Added ? tr("added") : tr("removed"))
                           .arg(t.leftOn ? tr("left on for the correction")
                                         : tr("taken off after its run"));
    }
    out.bookkeeping << tr("The correction is added: screw the masses listed into the holes. To "
                          "remove material instead, remove the same mass 180 deg away.");
    if (r.leftOnKgM.size() && r.leftOnKgM.norm() > 0.0)
      out.bookkeeping << tr(
        "Trial weights left on are part of the correction: do not take them off.");
  }
  catch (const twin::BalancingCancelled&)
  {
    out.cancelled = true;
  }
  catch (const std::exception& e)
  {
    out.error = QString::fromStdString(e.what());
  }
  return out;
}

} // namespace rotortwin::workbench
