#pragma once
/// The threads the workbench's long work runs on (simulations, imports, autosave, saving,
/// studies, live tuning), apart from Qt's global thread pool. Qt 6.4's raster painter splits
/// large fills across the global pool and waits for them: with every global thread busy with a
/// job of ours, each such paint waited until a job ended (a window frozen for seconds during a
/// save or a run). Work started here leaves the global pool to the painter.

class QThreadPool;

namespace rotortwin::workbench
{

/// Owned by the application object (its jobs are waited for when it is destroyed, as the
/// global pool's are); as many threads as cores, at least two.
QThreadPool* workerPool();

} // namespace rotortwin::workbench
