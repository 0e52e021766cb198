#pragma once

#include <QStringList>

#include "inkrig/document/document_state.h"
#include "inkrig/rig/make_demo_motion.h"

namespace inkrig::cli {

/// Gives `state` the demo clip (rig::makeDemoMotion() of its first skeleton, keyed at every
/// frame) as its animation; returns the clip. `state` must have a rig.
rig::SampledClip addDemoMotion(document::DocumentState& state);

/// `inkrig rig <input> -o out.glb [options]`; `arguments` starts after "rig".
int runRigCommand(const QStringList& arguments);

}  // namespace inkrig::cli
