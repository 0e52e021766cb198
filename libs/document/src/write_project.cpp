// Writing a project file: our own output, so that the layout is fixed (one stroke a line) and
// every number is the shortest text that reads back to the same double.

#include "inkrig/document/project_file.h"

#include <algorithm>

#include "file_vocabulary.h"

namespace inkrig::document {
namespace {

using namespace detail;
using io::JsonWriter;

void writeStroke(JsonWriter& w, const Stroke& stroke) {
    w.inlineObject([&] {
        w.integerField("id", stroke.id);
        w.booleanField("hole", stroke.outline.hole);
        w.field("points");
        w.raw("[");
        for (size_t i = 0; i < stroke.outline.points.size(); ++i) {
            if (i > 0)
                w.raw(", ");
            w.numbers({stroke.outline.points[i].x(), stroke.outline.points[i].y()});
        }
        w.raw("]");
        if (!stroke.outline.pressure.empty()) {
            w.field("pressure");
            w.raw("[");
            for (size_t i = 0; i < stroke.outline.pressure.size(); ++i) {
                if (i > 0)
                    w.raw(", ");
                w.number(stroke.outline.pressure[i]);
            }
            w.raw("]");
        }
    });
}

void writePose(JsonWriter& w, const rig::Pose& pose) {
    w.inlineObject([&] {
        w.field("rootTranslation");
        w.numbers({pose.rootTranslation.x(), pose.rootTranslation.y(), pose.rootTranslation.z()});
        w.field("rotations");
        w.raw("[");
        for (size_t j = 0; j < pose.rotations.size(); ++j) {
            if (j > 0)
                w.raw(", ");
            w.quaternion(pose.rotations[j]);
        }
        w.raw("]");
    });
}

template <class Item, class Write>
void writeList(JsonWriter& w, const std::vector<Item>& items, Write write) {
    if (items.empty()) {
        w.raw("[]");
        return;
    }
    w.raw("[\n");
    for (size_t i = 0; i < items.size(); ++i) {
        w.raw("    ");
        write(items[i]);
        w.raw(i + 1 < items.size() ? ",\n" : "\n");
    }
    w.raw("  ]");
}

// The mapping's entries, one a line, at `indent` spaces.
// One above the largest stroke id (1 with none): what a project made by code uses.
long long nextStrokeIdOf(const std::vector<Stroke>& strokes) {
    long long next = 1;
    for (const Stroke& stroke : strokes)
        next = std::max(next, static_cast<long long>(stroke.id) + 1);
    return next;
}

}  // namespace

QByteArray writeProject(const Project& project, const QString& recoveryOf) {
    JsonWriter w;
    w.raw("{\n  \"format\": \"inkrig-project\",\n  \"version\": ");
    w.integer(kProjectFormatVersion);
    if (!recoveryOf.isNull()) {
        w.raw(",\n  ");
        w.key("recoveryOf");
        w.string(recoveryOf);
    }
    w.raw(",\n  ");
    w.key("strokes");
    writeList(w, project.strokes, [&](const Stroke& stroke) { writeStroke(w, stroke); });
    w.raw(",\n  ");
    w.key("nextStrokeId");
    w.integer(project.nextStrokeId != 0 ? project.nextStrokeId : nextStrokeIdOf(project.strokes));

    const geometry::InflationParams& i = project.inflation;
    w.raw(",\n  ");
    w.key("inflation");
    w.inlineObject([&] {
        w.nameField("mode", nameIn(kInflationModes, i.mode));
        w.numberField("spacing", i.spacing);
        w.numberField("relativeSpacing", i.relativeSpacing);
        w.integerField("smoothingPasses", i.smoothingPasses);
        w.integerField("rings", i.rings);
        w.numberField("amount", i.amount);
        w.booleanField("prune", i.prune);
        w.booleanField("fillHoles", i.fillHoles);
    });
    const rig::JointParams& j = project.rig.joints;
    w.raw(",\n  ");
    w.key("joints");
    w.inlineObject([&] {
        w.numberField("sensitivity", j.sensitivity);
        w.numberField("minPartSize", j.minPartSize);
        w.booleanField("chains", j.chains);
        w.numberField("chainAspect", j.chainAspect);
        w.numberField("chainSpacing", j.chainSpacing);
        w.numberField("bendAngle", j.bendAngle);
        w.booleanField("symmetric", j.symmetric);
    });
    const rig::JointTypeParams& t = project.rig.types;
    w.raw(",\n  ");
    w.key("jointTypes");
    w.inlineObject([&] {
        w.numberField("hingeAspect", t.hingeAspect);
        w.numberField("hingeLimit", t.hingeLimit);
        w.numberField("chainLimit", t.chainLimit);
        w.numberField("ballSwing", t.ballSwing);
        w.numberField("ballTwist", t.ballTwist);
    });
    w.raw(",\n  ");
    w.key("weights");
    w.inlineObject([&] {
        w.nameField("method", nameIn(kWeightMethods, project.rig.weights.method));
        w.numberField("blend", project.rig.weights.blend);
    });
    w.raw(",\n  ");
    w.key("jointEdits");
    writeList(w, project.jointEdits, [&](const rig::JointEdit& edit) {
        w.inlineObject([&] {
            w.nameField("kind", nameIn(kJointEditKinds, edit.kind));
            w.field("at");
            w.numbers({edit.at.x(), edit.at.y()});
            if (edit.kind == rig::JointEditKind::SetType) {
                w.nameField("type", nameIn(kJointTypes, edit.type));
                w.field("limits");
                w.inlineObject([&] {
                    w.numberField("min", edit.limits.minAngle);
                    w.numberField("max", edit.limits.maxAngle);
                    w.numberField("swing", edit.limits.swing);
                    w.numberField("twist", edit.limits.twist);
                });
            }
        });
    });
    w.raw(",\n  ");
    w.key("pieces");
    writeList(w, project.pieceEdits, [&](const rig::PieceEdit& edit) {
        w.inlineObject([&] {
            w.field("piece");
            w.numbers({edit.piece.x(), edit.piece.y()});
            if (edit.free) {
                w.booleanField("free", true);
            } else {
                w.field("to");
                w.numbers({edit.to.x(), edit.to.y()});
            }
        });
    });
    w.raw(",\n  ");
    w.key("jointNames");
    writeList(w, project.jointNames, [&](const std::vector<std::string>& names) {
        w.raw("[");
        for (size_t k = 0; k < names.size(); ++k) {
            if (k > 0)
                w.raw(", ");
            w.string(QString::fromStdString(names[k]));
        }
        w.raw("]");
    });
    w.raw(",\n  ");
    w.key("poses");
    writeList(w, project.poses, [&](const rig::Pose& pose) { writePose(w, pose); });
    w.raw(",\n  ");
    w.key("animation");
    if (project.animation.rotations.empty()) {
        w.raw("null");
    } else {
        const anim::Clip& clip = project.animation;
        w.raw("{\n    \"framesPerSecond\": ");
        w.number(clip.framesPerSecond);
        w.raw(", \"length\": ");
        w.number(clip.length);
        w.raw(", \"looping\": ");
        w.boolean(clip.looping);
        w.raw(",\n    \"tracks\": [\n");
        for (size_t j = 0; j < clip.rotations.size(); ++j) {
            w.raw("      [");
            const auto& keys = clip.rotations[j].keys();
            for (size_t k = 0; k < keys.size(); ++k) {
                if (k > 0)
                    w.raw(", ");
                const Eigen::Quaterniond& q = keys[k].value;
                w.numbersThen({keys[k].time, q.x(), q.y(), q.z(), q.w()},
                              nameIn(kInterpolations, keys[k].interpolation));
            }
            w.raw(j + 1 < clip.rotations.size() ? "],\n" : "]\n");
        }
        w.raw("    ],\n    \"root\": [");
        const auto& root = clip.rootTranslation.keys();
        for (size_t k = 0; k < root.size(); ++k) {
            if (k > 0)
                w.raw(", ");
            const Eigen::Vector3d& p = root[k].value;
            w.numbersThen({root[k].time, p.x(), p.y(), p.z()},
                          nameIn(kInterpolations, root[k].interpolation));
        }
        w.raw("]\n  }");
    }
    w.raw(",\n  ");
    w.key("motion");
    if (project.motion.empty()) {
        w.raw("null");
    } else {
        const MotionSource& motion = project.motion;
        w.raw("{\n    \"clip\": ");
        w.string(QString::fromStdString(motion.clipPath));
        w.raw(", \"plane\": ");
        w.name(nameIn(kRetargetPlanes, motion.params.plane));
        w.raw(", \"view\": ");
        w.name(nameIn(kSketchViews, motion.params.view));
        w.raw(", \"moveRoot\": ");
        w.boolean(motion.params.moveRoot);
        w.raw(", \"flatThreshold\": ");
        w.number(motion.params.flatThreshold);
        w.raw(", \"respectGuessedLimits\": ");
        w.boolean(motion.params.respectGuessedLimits);
        w.raw(", \"layerLimbs\": ");
        w.boolean(motion.params.layerLimbs);
        w.raw(", \"plantFeet\": ");
        w.boolean(motion.params.plantFeet);
        w.raw(",\n    \"views\": ");
        writeGroupViews(w, motion.mapping.views);
        w.raw(",\n    \"legRoles\": ");
        writeLegRoles(w, motion.mapping.legRoles);
        w.raw(",\n    \"mapping\": ");
        writeMappingEntries(w, motion.mapping, "      ");
        w.raw("\n  }");
    }
    w.raw("\n}\n");
    return w.take();
}

}  // namespace inkrig::document
