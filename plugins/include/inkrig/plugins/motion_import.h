#pragma once

#include <string>
#include <vector>

#include "inkrig/anim/motion.h"

namespace inkrig::plugins {

/// What a motion importer returns: the clip, and what the user should know about the file that
/// did not stop the import ("the file declares 3069 frames but has 3070 rows"). Plugins only
/// return data: the app wraps it in one undoable command.
struct MotionImport {
    anim::MotionClip clip;
    std::vector<std::string> warnings;  ///< one sentence each, in file order
};

}  // namespace inkrig::plugins
