#include "rig_command.h"

#include <cstdio>
#include <numbers>

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "cli_common.h"
#include "inkrig/anim/clip.h"
#include "inkrig/document/document_files.h"
#include "inkrig/document/write_rigged_gltf.h"
#include "inkrig/io/write_file_atomically.h"
#include "inkrig/rig/build_rig.h"
#include "inkrig/rig/make_demo_motion.h"

namespace inkrig::cli {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

QString originName(rig::JointOrigin origin) {
    switch (origin) {
        case rig::JointOrigin::Root:
            return "root";
        case rig::JointOrigin::Limb:
            return "limb";
        case rig::JointOrigin::Connection:
            return "connection";
        case rig::JointOrigin::Chain:
            return "chain";
        case rig::JointOrigin::Manual:
            return "manual";
    }
    return "unknown";
}

QJsonArray point(const geometry::Vec3& p) {
    return {p.x(), p.y(), p.z()};
}

// The skeleton report (documented in the README, "Rig report").
QByteArray rigReport(const std::vector<rig::ShapeRig>& rigs) {
    QJsonArray shapes;
    for (size_t s = 0; s < rigs.size(); ++s) {
        const rig::Skeleton& skeleton = rigs[s].skeleton;
        auto name = [&](int joint) {
            return QString::fromStdString(
                document::riggedJointNodeName(static_cast<int>(s), skeleton.joints[joint].name));
        };
        QJsonArray joints, bones;
        for (int j = 0; j < static_cast<int>(skeleton.joints.size()); ++j) {
            const rig::Joint& joint = skeleton.joints[j];
            QJsonObject limits;
            if (joint.type == rig::JointType::Hinge) {
                limits = {{"min", joint.limits.minAngle * kDegrees},
                          {"max", joint.limits.maxAngle * kDegrees}};
            } else {
                limits = {{"swing", joint.limits.swing * kDegrees},
                          {"twist", joint.limits.twist * kDegrees}};
            }
            const geometry::Vec3 axis = joint.orientation * geometry::Vec3::UnitZ();
            QJsonObject entry{
                {"name", name(j)},
                {"parent", joint.parent >= 0 ? QJsonValue(name(joint.parent)) : QJsonValue()},
                {"position", point(joint.position)},
                {"type", joint.type == rig::JointType::Hinge ? "hinge" : "ball"},
                {"origin", originName(joint.origin)},
                {"limits", limits}};
            if (joint.type == rig::JointType::Hinge)
                entry["axis"] = point(axis);
            joints.append(entry);
        }
        for (const rig::Bone& bone : skeleton.bones) {
            QJsonArray points;
            for (const rig::BoneFrame& frame : bone.frames)
                points.append(point(frame.position));
            bones.append(QJsonObject{
                {"joint", name(bone.joint)},
                {"end", bone.endJoint >= 0 ? QJsonValue(name(bone.endJoint)) : QJsonValue()},
                {"length", bone.length},
                {"points", points}});
        }
        shapes.append(QJsonObject{{"root", name(0)},
                                  {"rigid", skeleton.joints.size() == 1},
                                  {"joints", joints},
                                  {"bones", bones}});
    }
    return QJsonDocument(QJsonObject{{"format", "inkrig-rig-report"},
                                     {"version", 1},
                                     {"units", "sketch"},
                                     {"angles", "degrees"},
                                     {"shapes", shapes}})
        .toJson(QJsonDocument::Indented);
}

}  // namespace

rig::SampledClip addDemoMotion(document::DocumentState& state) {
    rig::SampledClip clip = rig::makeDemoMotion(state.rigs->front().skeleton);
    state.animation = std::make_shared<const anim::Clip>(anim::keyEveryFrame(clip));
    return clip;
}

int runRigCommand(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Inflates a closed outline, finds its skeleton and joints, binds the skin and writes a\n"
        "rigged binary glTF (.glb) for Blender, Godot, three.js and game engines.");
    parser.addPositionalArgument("input", "Outline file, SVG or image.");
    const QCommandLineOption output({"o", "output"}, "The .glb file to write.", "file");
    const QCommandLineOption demoMotion = demoMotionOption();
    const QCommandLineOption report("report", "Also write the skeleton as JSON.", "rig.json");
    parser.addOptions({output, demoMotion, report});
    const RigOptions rigOptions(parser);
    const InflationOptions inflation(parser);
    if (auto done = parseCommandLine(parser, "rig", "<input> -o <out.glb>", arguments))
        return *done;

    const auto paths = inputAndOutput(parser, "rig", output, "out.glb");
    if (!paths)
        return paths.error();
    const QString& inputPath = paths->input;
    const QString& outputPath = paths->output;
    if (QFileInfo(outputPath).suffix().toLower() != "glb")
        return usageError("rig",
                          "cannot write '" + outputPath + "': a rigged model is written as .glb");
    const auto inflationParams = inflation.read(parser);
    if (!inflationParams)
        return usageError("rig", inflationParams.error());
    const auto rigParams = rigOptions.read(parser);
    if (!rigParams)
        return usageError("rig", rigParams.error());

    const auto start = std::chrono::steady_clock::now();
    auto opened = document::importOutlines(inputPath, *inflationParams, *rigParams);
    if (!opened) {
        printError(opened.error());
        return kExitBadInput;
    }
    printWarnings(opened->warnings);
    const double milliseconds = millisecondsSince(start);
    document::DocumentState& state = opened->state;
    const geometry::Model& model = *state.model;
    const std::vector<rig::ShapeRig>* rigs = state.rigs.get();

    rig::SampledClip clip;
    if (parser.isSet(demoMotion))
        clip = addDemoMotion(state);
    if (auto written = document::exportState(state, outputPath); !written) {
        printError(written.error());
        return kExitFailure;
    }
    if (parser.isSet(report)) {
        if (auto written = io::writeFileAtomically(parser.value(report), rigReport(*rigs));
            !written) {
            printError(written.error());
            return kExitFailure;
        }
    }

    size_t joints = 0, hinges = 0, bones = 0, vertices = 0;
    rig::WeightJumps jumps;
    for (size_t s = 0; s < rigs->size(); ++s) {
        const rig::WeightJumps shape =
            rig::measureWeightJumps(model.shapes[s].surface.triangles, (*rigs)[s].weights);
        jumps.largest = std::max(jumps.largest, shape.largest);
        jumps.edges += shape.edges;
        jumps.overHalf += shape.overHalf;
        jumps.overNineTenths += shape.overNineTenths;
        const rig::Skeleton& skeleton = (*rigs)[s].skeleton;
        joints += skeleton.joints.size();
        bones += skeleton.bones.size();
        for (const rig::Joint& j : skeleton.joints)
            hinges += j.type == rig::JointType::Hinge;
        vertices += model.shapes[s].surface.positions.size();
    }
    const size_t outlines = state.strokes->size();
    std::printf("input            %s (%zu outline%s)\n", qPrintable(inputPath), outlines,
                outlines == 1 ? "" : "s");
    std::printf("shapes           %zu\n", model.shapes.size());
    std::printf("vertices         %zu\n", vertices);
    std::printf("joints           %zu (%zu hinge, %zu ball)\n", joints, hinges, joints - hinges);
    std::printf("bones            %zu\n", bones);
    std::printf(
        "weight jumps     largest %.3f across an edge; %d of %d edges above 0.5, %d above "
        "0.9\n",
        jumps.largest, jumps.overHalf, jumps.edges, jumps.overNineTenths);
    if (parser.isSet(demoMotion))
        std::printf("animation        %.1f s at %.0f fps\n", clip.durationSeconds(),
                    clip.framesPerSecond);
    std::printf("time             %.2f ms (outline to rig)\n", milliseconds);
    std::printf("wrote            %s%s%s\n", qPrintable(outputPath),
                parser.isSet(report) ? ", " : "",
                parser.isSet(report) ? qPrintable(parser.value(report)) : "");
    return kExitOk;
}

}  // namespace inkrig::cli
