#include "fuzz_support.h"

#include <cstdio>
#include <cstdlib>

#include "inkrig/anim/retarget_motion.h"
#include "inkrig/bvh/read_bvh.h"
#include "inkrig/document/document_state.h"
#include "inkrig/io/read_outlines.h"

namespace inkrig::fuzz {

void brokenPromise(const std::string& what) {
    std::fprintf(stderr, "fuzz: broken promise: %s\n", what.c_str());
    std::abort();
}

QByteArray bytesOf(const unsigned char* data, size_t size) {
    return QByteArray::fromRawData(reinterpret_cast<const char*>(data), qsizetype(size));
}

const rig::Skeleton& dollSkeleton() {
    static const rig::Skeleton skeleton = [] {
        auto file = io::readOutlines(INKRIG_RESOURCES_DIR "/sketches/doll.json");
        if (!file)
            brokenPromise("the doll does not read: " + file.error().message);
        document::Project project;
        for (size_t i = 0; i < file->outlines.size(); ++i)
            project.strokes.push_back({document::StrokeId(i + 1), file->outlines[i]});
        auto state = document::stateOfProject(project);
        if (!state || state->rigs->empty())
            brokenPromise("the doll has no skeleton");
        return state->rigs->front().skeleton;
    }();
    return skeleton;
}

const anim::MotionClip& walkClip() {
    static const anim::MotionClip clip = [] {
        auto read = bvh::readBvhFile(INKRIG_RESOURCES_DIR "/motions/walk.bvh");
        if (!read)
            brokenPromise("walk.bvh does not read: " + read.error().message);
        anim::MotionClip shortClip = std::move(read->clip);
        const size_t values = 8 * shortClip.joints.size();
        shortClip.rotations.resize(values);
        shortClip.translations.resize(values);
        return shortClip;
    }();
    return clip;
}

void retargetOntoDoll(const anim::MotionClip& clip, const anim::MotionMapping& mapping) {
    const rig::Skeleton& skeleton = dollSkeleton();
    for (const anim::RetargetPlane plane :
         {anim::RetargetPlane::Sketch, anim::RetargetPlane::Full3D}) {
        anim::RetargetParams params;
        params.plane = plane;
        const auto retargeted = anim::retargetMotion(clip, skeleton, mapping, params);
        if (!retargeted)
            continue;
        if (const std::string broken = retargeted->clip.validate(skeleton.joints.size());
            !broken.empty())
            brokenPromise("retargetMotion() gave a clip that does not validate: " + broken);
    }
}

}  // namespace inkrig::fuzz
