#pragma once

#include <QStringList>

namespace inkrig::cli {

/// Exit codes of the command line tool.
enum ExitCode : int {
    kExitOk = 0,
    kExitFailure = 1,   ///< the work could not be done (writing failed, internal error)
    kExitBadInput = 2,  ///< the input or the arguments are wrong; the message says how
};

/// `inkrig mesh <input> -o <out> [options]`; `arguments` starts after "mesh".
int runMeshCommand(const QStringList& arguments);

}  // namespace inkrig::cli
