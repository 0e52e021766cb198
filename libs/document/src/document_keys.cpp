// The document's commands on the pose, the animation's keys and clip, and retargeting.

#include "inkrig/document/document.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <QFileInfo>

#include "document_edits.h"

namespace inkrig::document {

using namespace detail;

// Pose and animation

namespace {

// The clip of a state, or a new one for the first shape's joints.
anim::Clip clipToEdit(const DocumentState& state) {
    if (!state.animation->rotations.empty())
        return *state.animation;
    return anim::Clip::forJoints(state.rigs->front().skeleton.joints.size(), 30.0, 0.0);
}

// Groups key references by track: joint → indices (−1 is the root).
std::map<int, std::vector<size_t>> byTrack(std::span<const KeyRef> keys) {
    std::map<int, std::vector<size_t>> tracks;
    for (const KeyRef& key : keys)
        tracks[key.joint].push_back(key.index);
    return tracks;
}

}  // namespace

Result<void> Document::poseJoint(int shape, int joint, const Eigen::Quaterniond& rotation,
                                 DragId drag, std::optional<PoseTime> at) {
    if (auto valid = checkJoint(shape, joint); !valid)
        return valid;
    if (at && (!std::isfinite(at->time) || at->time < 0.0))
        return fail(ErrorCode::InvalidParameter, "a key's time must be 0 or later");
    const bool onTimeline = at && shape == 0;
    std::vector<rig::Pose> poses = *m_state.poses;
    rig::Pose& pose = poses[shape];
    if (onTimeline && !m_state.animation->rotations.empty())
        pose = animationPose(at->time);
    pose.rotations[joint] = rig::normalizedOrIdentity(rotation);
    pose = rig::clampToLimits((*m_state.rigs)[shape].skeleton, pose);
    DocumentState state = m_state;
    if (onTimeline && at->autoKey) {
        anim::Clip clip = clipToEdit(m_state);
        auto& track = clip.rotations[joint];
        // A key already there keeps its interpolation: auto-key changes values, not curves.
        const auto existing = std::ranges::find_if(
            track.keys(), [&](const auto& key) { return std::abs(key.time - at->time) <= 1e-9; });
        track.setKey(
            at->time, pose.rotations[joint],
            existing != track.keys().end() ? existing->interpolation : anim::Interpolation::Smooth);
        clip.length = std::max(clip.length, at->time);
        state.animation = share(std::move(clip));
    }
    state.poses = share(std::move(poses));
    return push(undoEntry(UndoStep::PoseJoint, {jointName(shape, joint)}), std::move(state), drag);
}

Result<void> Document::setRootTranslation(int shape, const geometry::Vec3& translation,
                                          DragId drag) {
    if (auto valid = checkJoint(shape, 0); !valid)
        return valid;
    if (!translation.allFinite())
        return fail(ErrorCode::InvalidParameter, "the root translation must be finite");
    std::vector<rig::Pose> poses = *m_state.poses;
    poses[shape].rootTranslation = translation;
    DocumentState state = m_state;
    state.poses = share(std::move(poses));
    return push(undoEntry(UndoStep::MoveRoot), std::move(state), drag);
}

Result<void> Document::resetPose() {
    std::vector<rig::Pose> poses;
    for (const rig::ShapeRig& rig : *m_state.rigs)
        poses.push_back(rig::Pose::rest(rig.skeleton));
    if (poses == *m_state.poses)
        return {};
    DocumentState state = m_state;
    state.poses = share(std::move(poses));
    return push(undoEntry(UndoStep::ResetPose), std::move(state));
}

Result<void> Document::setAnimation(anim::Clip clip) {
    if (!clip.rotations.empty()) {
        if (m_state.rigs->empty())
            return invalidEdit(tr("there is no skeleton to animate"));
        if (const std::string problem = clip.validate(m_state.rigs->front().skeleton.joints.size());
            !problem.empty())
            return fail(ErrorCode::InvalidParameter, problem);
    }
    const UndoStep step =
        clip.rotations.empty() ? UndoStep::RemoveAnimation : UndoStep::SetAnimation;
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(undoEntry(step), std::move(state));
}

bool KeyClipboard::empty() const {
    return root.empty() &&
           std::ranges::all_of(rotations, [](const auto& keys) { return keys.empty(); });
}

Result<void> Document::checkKeys(std::span<const KeyRef> keys) const {
    const anim::Clip& clip = *m_state.animation;
    for (const KeyRef& key : keys) {
        const size_t size = key.joint < 0 ? clip.rootTranslation.size()
                            : key.joint < int(clip.rotations.size())
                                ? clip.rotations[key.joint].size()
                                : 0;
        if (key.index >= size)
            return invalidEdit(tr("there is no key %1 on that track").arg(key.index));
    }
    if (keys.empty())
        return invalidEdit(tr("no keys are selected"));
    return {};
}

Result<void> Document::insertKeys(std::span<const int> joints, bool root, double time,
                                  anim::Interpolation interpolation) {
    if (m_state.rigs->empty())
        return invalidEdit(tr("there is no skeleton to animate"));
    if (!std::isfinite(time) || time < 0.0)
        return fail(ErrorCode::InvalidParameter, "a key's time must be 0 or later");
    const rig::Pose& pose = m_state.poses->front();
    anim::Clip clip = clipToEdit(m_state);
    for (int joint : joints) {
        if (joint < 0 || joint >= int(clip.rotations.size()))
            return invalidEdit(tr("there is no joint %1 to key").arg(joint));
        clip.rotations[joint].setKey(time, pose.rotations[joint], interpolation);
    }
    if (root)
        clip.rootTranslation.setKey(time, pose.rootTranslation, interpolation);
    if (joints.empty() && !root)
        return invalidEdit(tr("select the joints to key"));
    clip.length = std::max(clip.length, time);
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(undoEntry(UndoStep::InsertKeyframe), std::move(state));
}

Result<void> Document::removeKeys(std::span<const KeyRef> keys) {
    if (auto valid = checkKeys(keys); !valid)
        return valid;
    anim::Clip clip = *m_state.animation;
    for (const auto& [joint, indices] : byTrack(keys)) {
        if (joint < 0)
            clip.rootTranslation.removeKeys(indices);
        else
            clip.rotations[joint].removeKeys(indices);
    }
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(undoEntry(keys.size() == 1 ? UndoStep::DeleteKey : UndoStep::DeleteKeys),
                std::move(state));
}

Result<std::vector<KeyRef>> Document::moveKeys(std::span<const KeyRef> keys, double offset,
                                               DragId drag) {
    if (auto valid = checkKeys(keys); !valid)
        return std::unexpected(valid.error());
    if (!std::isfinite(offset))
        return fail(ErrorCode::InvalidParameter, "the offset must be a finite number of seconds");
    anim::Clip clip = *m_state.animation;
    std::vector<KeyRef> moved;
    for (const auto& [joint, indices] : byTrack(keys)) {
        auto place = [&](auto& track) {
            std::vector<double> times;
            double earliest = std::numeric_limits<double>::infinity();
            for (size_t i : indices)
                earliest = std::min(earliest, track.keys()[i].time);
            const double applied = std::max(offset, -earliest);
            for (size_t i : indices)
                times.push_back(track.keys()[i].time + applied);
            track.moveKeys(indices, offset);
            for (double t : times)
                for (size_t i = 0; i < track.size(); ++i)
                    if (std::abs(track.keys()[i].time - t) < 1e-9)
                        moved.push_back({joint, i});
        };
        if (joint < 0)
            place(clip.rootTranslation);
        else
            place(clip.rotations[joint]);
    }
    double last = clip.length;
    for (const auto& track : clip.rotations)
        if (!track.empty())
            last = std::max(last, track.keys().back().time);
    if (!clip.rootTranslation.empty())
        last = std::max(last, clip.rootTranslation.keys().back().time);
    clip.length = last;
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    if (auto pushed = push(undoEntry(UndoStep::MoveKeys), std::move(state), drag); !pushed)
        return std::unexpected(pushed.error());
    std::ranges::sort(moved);
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    return moved;
}

Result<void> Document::setKeyInterpolation(std::span<const KeyRef> keys,
                                           anim::Interpolation interpolation) {
    if (auto valid = checkKeys(keys); !valid)
        return valid;
    anim::Clip clip = *m_state.animation;
    for (const KeyRef& key : keys) {
        if (key.joint < 0)
            clip.rootTranslation.setInterpolation(key.index, interpolation);
        else
            clip.rotations[key.joint].setInterpolation(key.index, interpolation);
    }
    const char* names[] = {"Constant", "Linear", "Smooth"};
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(undoEntry(UndoStep::SetInterpolation, {tr(names[static_cast<int>(interpolation)])}),
                std::move(state));
}

Result<void> Document::setClipTiming(double framesPerSecond, double length, bool looping) {
    if (m_state.rigs->empty())
        return invalidEdit(tr("there is no skeleton to animate"));
    anim::Clip clip = clipToEdit(m_state);
    clip.framesPerSecond = framesPerSecond;
    clip.length = length;
    clip.looping = looping;
    if (const std::string problem = clip.validate(clip.rotations.size()); !problem.empty())
        return fail(ErrorCode::InvalidParameter, problem);
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(undoEntry(UndoStep::ChangeClipTiming), std::move(state));
}

KeyClipboard Document::copyKeys(double from, double to, std::span<const int> joints) const {
    KeyClipboard clipboard;
    const anim::Clip& clip = *m_state.animation;
    clipboard.rotations.resize(clip.rotations.size());
    for (int joint : joints) {
        if (joint < 0)
            clipboard.root = clip.rootTranslation.copyRange(from, to);
        else if (joint < int(clip.rotations.size()))
            clipboard.rotations[joint] = clip.rotations[joint].copyRange(from, to);
    }
    return clipboard;
}

Result<void> Document::pasteKeys(const KeyClipboard& keys, double time) {
    if (m_state.rigs->empty())
        return invalidEdit(tr("there is no skeleton to animate"));
    if (keys.empty())
        return invalidEdit(tr("there are no copied keys to paste"));
    if (!std::isfinite(time) || time < 0.0)
        return fail(ErrorCode::InvalidParameter, "keys are pasted at 0 or later");
    anim::Clip clip = clipToEdit(m_state);
    if (keys.rotations.size() > clip.rotations.size())
        return invalidEdit(tr("the keys were copied from another skeleton"));
    double last = clip.length;
    for (size_t j = 0; j < keys.rotations.size(); ++j) {
        clip.rotations[j].paste(keys.rotations[j], time);
        if (!clip.rotations[j].empty())
            last = std::max(last, clip.rotations[j].keys().back().time);
    }
    clip.rootTranslation.paste(keys.root, time);
    if (!clip.rootTranslation.empty())
        last = std::max(last, clip.rootTranslation.keys().back().time);
    clip.length = last;
    DocumentState state = m_state;
    state.animation = share(std::move(clip));
    return push(undoEntry(UndoStep::PasteKeys), std::move(state));
}

Result<anim::RetargetTally> Document::retargetMotion(const anim::MotionClip& clip,
                                                     MotionSource source) {
    if (m_state.rigs->empty())
        return std::unexpected(
            invalidEdit(tr("there is no skeleton to retarget the motion onto")).error());
    if (auto current = checkSkeletonCurrent(); !current)
        return std::unexpected(current.error());
    auto retargeted =
        anim::retargetMotion(clip, m_state.rigs->front().skeleton, source.mapping, source.params);
    if (!retargeted)
        return std::unexpected(retargeted.error());
    DocumentState state = m_state;
    state.animation = share(std::move(retargeted->clip));
    state.motion = share(std::move(source));
    const QString name = QFileInfo(QString::fromStdString(state.motion->clipPath)).fileName();
    if (auto pushed = push(name.isEmpty() ? undoEntry(UndoStep::RetargetMotion)
                                          : undoEntry(UndoStep::RetargetClip, {name}),
                           std::move(state));
        !pushed)
        return std::unexpected(pushed.error());
    return std::move(retargeted->tally);
}

rig::Pose Document::animationPose(double time) const {
    if (m_state.rigs->empty())
        return {};
    if (m_state.animation->rotations.empty())
        return m_state.poses->front();
    rig::Pose pose;
    anim::samplePose(*m_state.animation, anim::hingeJoints(m_state.rigs->front().skeleton), time,
                     pose);
    return pose;
}

}  // namespace inkrig::document
