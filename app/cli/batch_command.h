#pragma once

#include <QStringList>

namespace inkrig::cli {

/// `inkrig batch <folder or files…> -o <out folder> [--jobs N] [--motion clip.bvh] [options]`:
/// rigs every outline file, SVG, image and project into <out folder>/<name>.glb on N worker
/// threads, reports each failure and goes on, and ends with a table of every file. Exit code 0
/// when every file was written, 2 when an input was bad, 1 when a file could not be written
/// (or the output folder cannot be made: then before any work), 130 when interrupted.
int runBatchCommand(const QStringList& arguments);

}  // namespace inkrig::cli
