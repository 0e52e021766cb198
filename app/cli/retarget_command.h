#pragma once

#include <QStringList>

namespace inkrig::cli {

/// inkrig retarget <outline or project> <clip.bvh> -o <out.glb|out.inkrig> [--plane sketch|3d]
/// [--mapping map.json] [--write-mapping map.json] [--keep-root]
int runRetargetCommand(const QStringList& arguments);

}  // namespace inkrig::cli
