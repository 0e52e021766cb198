#pragma once

#include <QStringList>

namespace inkrig::cli {

/// `inkrig mesh <input> -o <out> [options]`; `arguments` starts after "mesh".
int runMeshCommand(const QStringList& arguments);

}  // namespace inkrig::cli
