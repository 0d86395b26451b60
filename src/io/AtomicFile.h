#pragma once
/// The atomic file writer, as the io layer offers it: the one writer of the project is
/// model/AtomicFile.h (mkstemp beside the target, no symlink followed, flushed, renamed over the
/// target; on failure the temporary is removed and the error names the file and the system's
/// reason). These names let io and its users call it as io::writeFileAtomically.

#include "model/AtomicFile.h"

namespace rotortwin::io
{

using model::FileWriteError;
using model::temporaryPatternFor;
using model::writeFileAtomically;

} // namespace rotortwin::io
