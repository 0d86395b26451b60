#include "workbench/FileSpectra.h"

#include <QObject>

#include <cmath>

namespace rotortwin::workbench
{
namespace
{

enum class SpectrumKind
{
  DecibelLevel,
  LinearAmplitude,
  FrfMagnitude,
};

SpectrumKind kindOf(const io::SpectrumChannel& s)
{
  if (!s.magnitudeOnly)
    return SpectrumKind::FrfMagnitude;
  return s.decibel ? SpectrumKind::DecibelLevel : SpectrumKind::LinearAmplitude;
}

} // namespace

views::SpectrumData fileSpectra(const io::RigLog& log,
                                const QString& nameSuffix,
                                QStringList* omitted)
{
  views::SpectrumData data;
  if (log.spectra.empty())
    return data;
  const io::SpectrumChannel& first = log.spectra.front();
  const SpectrumKind kind = kindOf(first);
  data.unit = QString::fromStdString(first.unit);
  data.decibel = kind == SpectrumKind::DecibelLevel;
  if (kind == SpectrumKind::FrfMagnitude)
    data.amplitudeTitle = data.unit.isEmpty()
                            ? QObject::tr("FRF magnitude |H|")
                            : QObject::tr("FRF magnitude |H| [%1]").arg(data.unit);
  else if (kind == SpectrumKind::LinearAmplitude)
    data.amplitudeTitle = data.unit.isEmpty()
                            ? QObject::tr("Amplitude (as in the file)")
                            : QObject::tr("Amplitude [%1] (as in the file)").arg(data.unit);
  for (const io::SpectrumChannel& s : log.spectra)
  {
    if (kindOf(s) != kind || s.unit != first.unit)
    {
      if (omitted)
        *omitted << QString::fromStdString(s.name);
      continue;
    }
    views::SpectrumCurve curve;
    curve.name = QString::fromStdString(s.name) + nameSuffix;
    curve.frequencyHz = s.frequencyHz;
    curve.amplitude.reserve(s.values.size());
    for (const auto& v : s.values)
      curve.amplitude.push_back(kind == SpectrumKind::FrfMagnitude ? std::abs(v) : v.real());
    data.curves.push_back(std::move(curve));
  }
  return data;
}

QString noTimeSeriesNote(const io::RigLog& log)
{
  QStringList names;
  for (const auto& s : log.spectra)
    names << QString::fromStdString(s.name);
  return QObject::tr("This log holds no time series, only frequency data (%1).\n"
                     "It is shown in the Spectrum view.")
    .arg(names.join(QStringLiteral(", ")));
}

} // namespace rotortwin::workbench
