#include "inkrig/rig/attach_pieces.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "inkrig/rig/build_rig.h"

namespace inkrig::rig {

int shapeAt(const geometry::Model& model, const Vec2& point) {
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s < model.shapes.size(); ++s) {
        const auto& loops = model.shapes[s].shape.loops;
        if (loops.empty())
            continue;
        const std::vector<Vec2>& outline = loops.front();
        bool inside = false;
        for (size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
            const Vec2& a = outline[i];
            const Vec2& b = outline[j];
            if ((a.y() > point.y()) != (b.y() > point.y()) &&
                point.x() < (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x())
                inside = !inside;
            best = std::min(best, (a - point).norm());
        }
        if (inside)
            return int(s);
        double nearestHere = std::numeric_limits<double>::infinity();
        for (const Vec2& p : outline)
            nearestHere = std::min(nearestHere, (p - point).norm());
        if (nearestHere <= best) {
            best = nearestHere;
            nearest = int(s);
        }
    }
    return nearest;
}

namespace {

// The joint of a shape whose bones come nearest a point. A bone's first point sits on its joint,
// which its parent's bone reaches too: there it counts as the parent's (a head drawn above the
// shoulders hangs from the body, not from an arm that turns about that point).
std::pair<int, double> nearestJoint(const Skeleton& skeleton, const Vec2& point) {
    int joint = 0;
    double best =
        (skeleton.joints.empty() ? Vec2(0, 0) : Vec2(skeleton.joints[0].position.head<2>()) - point)
            .norm();
    if (skeleton.joints.empty())
        best = std::numeric_limits<double>::infinity();
    for (const Bone& bone : skeleton.bones)
        for (size_t k = 0; k < bone.frames.size(); ++k) {
            const double d = (bone.frames[k].position.head<2>() - point).norm();
            const int owner = k == 0 && skeleton.joints[size_t(bone.joint)].parent >= 0
                                  ? skeleton.joints[size_t(bone.joint)].parent
                                  : bone.joint;
            if (d < best) {
                best = d;
                joint = owner;
            }
        }
    return {joint, best};
}

}  // namespace

std::vector<PieceAttachment> attachPieces(const geometry::Model& model,
                                          std::span<const ShapeRig> rigs,
                                          std::span<const PieceEdit> edits,
                                          std::vector<DroppedJointEdit>* dropped) {
    std::vector<PieceAttachment> attachments(rigs.size());
    if (rigs.size() != model.shapes.size())
        return attachments;
    // The bones' points of each shape in a box: a piece's distance to a box bounds its distance
    // to that shape's bones from below, so the shapes are tried nearest box first and the search
    // stops at the first box farther than the best joint found. Linear in the number of pieces
    // but for the bounds, however many pieces a drawing has.
    std::vector<Eigen::AlignedBox2d> boneBoxes(rigs.size());
    for (size_t t = 0; t < rigs.size(); ++t) {
        const Skeleton& skeleton = rigs[t].skeleton;
        if (!skeleton.joints.empty())
            boneBoxes[t].extend(Vec2(skeleton.joints[0].position.head<2>()));
        for (const Bone& bone : skeleton.bones)
            for (const auto& frame : bone.frames)
                boneBoxes[t].extend(Vec2(frame.position.head<2>()));
    }
    std::vector<std::pair<double, size_t>> order;
    for (size_t s = 1; s < rigs.size(); ++s) {
        const auto& loops = model.shapes[s].shape.loops;
        if (loops.empty())
            continue;
        Eigen::AlignedBox2d pieceBox;
        for (const Vec2& p : loops.front())
            pieceBox.extend(p);
        order.clear();
        for (size_t t = 0; t < s; ++t)
            if (!boneBoxes[t].isEmpty())
                order.emplace_back(boneBoxes[t].exteriorDistance(pieceBox), t);
        std::sort(order.begin(), order.end());
        double best = std::numeric_limits<double>::infinity();
        size_t bestShape = 0;
        for (const auto& [bound, t] : order) {
            if (bound > best)
                break;
            for (const Vec2& p : loops.front()) {
                const auto [joint, distance] = nearestJoint(rigs[t].skeleton, p);
                // Equally near: the earlier shape, as a search in drawing order would find.
                if (distance < best || (distance == best && t < bestShape)) {
                    best = distance;
                    bestShape = t;
                    attachments[s] = {int(t), joint};
                }
            }
        }
    }
    for (size_t e = 0; e < edits.size(); ++e) {
        const PieceEdit& edit = edits[e];
        auto drop = [&](const std::string& why) {
            if (dropped)
                dropped->push_back({int(e), why});
        };
        const int piece = shapeAt(model, edit.piece);
        if (piece < 0) {
            drop("there is no drawing there any more");
            continue;
        }
        if (piece == 0) {
            drop("the body (the largest shape) does not hang from anything");
            continue;
        }
        if (edit.free) {
            attachments[size_t(piece)] = {};
            continue;
        }
        const int target = shapeAt(model, edit.to);
        if (target < 0 || target >= piece) {
            drop("a piece hangs from a larger shape only");
            continue;
        }
        // The joint the user chose: the one at that place.
        const Skeleton& skeleton = rigs[size_t(target)].skeleton;
        int joint = 0;
        for (size_t j = 1; j < skeleton.joints.size(); ++j)
            if ((skeleton.joints[j].position.head<2>() - edit.to).norm() <
                (skeleton.joints[size_t(joint)].position.head<2>() - edit.to).norm())
                joint = int(j);
        attachments[size_t(piece)] = {target, joint};
    }
    return attachments;
}

std::vector<Eigen::Isometry3d> pieceMotions(std::span<const ShapeRig> rigs,
                                            std::span<const Pose> poses) {
    std::vector<Eigen::Isometry3d> motions(rigs.size(), Eigen::Isometry3d::Identity());
    for (size_t s = 0; s < rigs.size(); ++s) {
        const PieceAttachment& a = rigs[s].attachedTo;
        if (!a.attached() || size_t(a.shape) >= s || a.shape >= int(poses.size()))
            continue;
        const Skeleton& target = rigs[size_t(a.shape)].skeleton;
        if (size_t(a.joint) >= target.joints.size())
            continue;
        const Eigen::Isometry3d posed =
            posedTransforms(target, poses[size_t(a.shape)])[size_t(a.joint)];
        const Eigen::Isometry3d rest = restTransforms(target)[size_t(a.joint)];
        motions[s] = motions[size_t(a.shape)] * posed * rest.inverse();
    }
    return motions;
}

}  // namespace inkrig::rig
