#pragma once
/// The frequency-domain channels a log file itself holds (LabVIEW spectra, UFF 58 spectra and
/// FRFs, complex FRFs of a .mat file), as data for the Spectrum view. They are shown as the
/// file gives them: a magnitude-only spectrum in dB as levels in dB re 1 of its unit, a linear
/// one as amplitude in its unit, a complex FRF as its magnitude |H|. Nothing is recomputed.

#include "io/RigLog.h"
#include "views/ViewData.h"

#include <QString>
#include <QStringList>

namespace rotortwin::workbench
{

/// Spectrum-view data for the log's spectra. The view has one amplitude axis, so it holds the
/// spectra of the first one's kind (dB level, linear amplitude or FRF magnitude) and unit;
/// `omitted` (when given) receives the names of the others. Empty curves when the log has no
/// spectra. `nameSuffix` is appended to each curve name (e.g. " (simulated)").
views::SpectrumData fileSpectra(const io::RigLog& log,
                                const QString& nameSuffix = {},
                                QStringList* omitted = nullptr);

/// The Time traces view's note for a log that has spectra but no time series.
QString noTimeSeriesNote(const io::RigLog& log);

} // namespace rotortwin::workbench
