#pragma once
/// Files the workbench reads whole (project files, run documents, recovery files) are refused,
/// before a byte is read, when reading them would need more memory than this machine can give
/// one file (model::fileSizeProblem: half of its memory), naming the file, its size and the
/// machine's memory (issue 13, item 7).

#include <QFile>
#include <QString>

namespace rotortwin::workbench
{

/// Memory the project reader holds at most per byte of the file: the bytes, Qt's JSON tree of
/// the whole file, and while a run is read its run document again as the JSON library's tree
/// and its typed result (twin::kRunDocumentReadBytesPerFileByte, for the part of the file it
/// is). Qt's tree is taken to cost what the library's does (13.4 bytes per byte of one-digit
/// numbers, measured for the library), rounded up to 16.
double projectReadBytesPerFileByte();

/// Why `file` (open or not), read by a reader holding up to `bytesPerFileByte` bytes per byte
/// of it, cannot be read here: "the file is 96 GB; reading it would need about ..."; empty
/// when it fits.
QString fileSizeProblemOf(const QFile& file, double bytesPerFileByte);

/// Throws ProjectError "FILE: the file is ..." when fileSizeProblemOf says so.
void refuseWhatCannotBeHeld(const QFile& file, double bytesPerFileByte);

} // namespace rotortwin::workbench
