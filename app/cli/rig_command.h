#pragma once

#include <QStringList>

namespace inkrig::cli {

/// `inkrig rig <input> -o out.glb [options]`; `arguments` starts after "rig".
int runRigCommand(const QStringList& arguments);

}  // namespace inkrig::cli
