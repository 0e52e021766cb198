#include "project_commands.h"

#include <cstdio>

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include "cli_common.h"
#include "inkrig/document/document.h"
#include "inkrig/document/document_files.h"
#include "inkrig/document/write_mesh_file.h"
#include "inkrig/rig/make_demo_motion.h"

namespace inkrig::cli {
namespace {

// What `inkrig info` reports, and `inkrig new` after writing.
struct Summary {
    size_t strokes = 0, shapes = 0, vertices = 0, triangles = 0;
    size_t joints = 0, hinges = 0, jointEdits = 0;
    double duration = 0.0, framesPerSecond = 0.0;
    size_t frames = 0;

    explicit Summary(const document::Document& doc) {
        strokes = doc.strokes().size();
        shapes = doc.model().shapes.size();
        for (const auto& shape : doc.model().shapes) {
            vertices += shape.surface.positions.size();
            triangles += shape.surface.triangles.size();
        }
        for (const auto& rig : doc.rigs())
            for (const auto& joint : rig.skeleton.joints) {
                ++joints;
                hinges += joint.type == rig::JointType::Hinge;
            }
        jointEdits = doc.jointEdits().size();
        const bool animated = !doc.animation().rotations.empty();
        frames = animated ? doc.animation().frameCount() : 0;
        duration = animated ? doc.animation().length : 0.0;
        framesPerSecond = animated ? doc.animation().framesPerSecond : 0.0;
    }

    void print() const {
        std::printf("strokes          %zu\n", strokes);
        std::printf("shapes           %zu\n", shapes);
        std::printf("vertices         %zu\n", vertices);
        std::printf("triangles        %zu\n", triangles);
        std::printf("joints           %zu (%zu hinge, %zu ball), %zu joint edit%s\n", joints,
                    hinges, joints - hinges, jointEdits, jointEdits == 1 ? "" : "s");
        if (frames)
            std::printf("animation        %.2f s, %zu frames at %g fps\n", duration, frames,
                        framesPerSecond);
        else
            std::printf("animation        none\n");
    }

    QJsonObject json() const {
        return {{"strokes", qint64(strokes)},        {"shapes", qint64(shapes)},
                {"vertices", qint64(vertices)},      {"triangles", qint64(triangles)},
                {"joints", qint64(joints)},          {"hingeJoints", qint64(hinges)},
                {"jointEdits", qint64(jointEdits)},  {"animationSeconds", duration},
                {"animationFrames", qint64(frames)}, {"framesPerSecond", framesPerSecond}};
    }
};

}  // namespace

std::expected<int, int> openProject(document::Document& doc, const QString& path) {
    auto opened = document::loadProject(path);
    if (!opened) {
        printError(opened.error());
        return std::unexpected(kExitBadInput);
    }
    printWarnings(opened->warnings);
    doc.resetToState(std::move(opened->state));
    return opened->version;
}

std::expected<size_t, int> openOutlines(document::Document& doc, const QString& path,
                                        const geometry::InflationParams& inflation,
                                        const rig::RigParams& rig) {
    auto opened = document::importOutlines(path, inflation, rig);
    if (!opened) {
        printError(opened.error());
        return std::unexpected(kExitBadInput);
    }
    printWarnings(opened->warnings);
    doc.resetToState(std::move(opened->state));
    return doc.strokes().size();
}

int runNewCommand(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Makes an Inkrig project from an outline file, SVG or image: each outline becomes a\n"
        "stroke; the surface, skeleton and skin are computed with the given parameters.");
    parser.addPositionalArgument("input", "Outline file, SVG or image.");
    const QCommandLineOption output({"o", "output"}, "The .inkrig project to write.", "file");
    const QCommandLineOption demoMotion = demoMotionOption();
    parser.addOptions({output, demoMotion});
    const RigOptions rigOptions(parser);
    const InflationOptions inflation(parser);
    if (auto done = parseCommandLine(parser, "new", "<input> -o <project.inkrig>", arguments))
        return *done;
    const auto paths = inputAndOutput(parser, "new", output, "project.inkrig");
    if (!paths)
        return paths.error();
    if (QFileInfo(paths->output).suffix().toLower() != "inkrig")
        return usageError("new",
                          "cannot write '" + paths->output + "': a project is written as .inkrig");
    const auto inflationParams = inflation.read(parser);
    if (!inflationParams)
        return usageError("new", inflationParams.error());
    const auto rigParams = rigOptions.read(parser);
    if (!rigParams)
        return usageError("new", rigParams.error());

    const auto start = std::chrono::steady_clock::now();
    document::Document doc;
    const auto outlines = openOutlines(doc, paths->input, *inflationParams, *rigParams);
    if (!outlines)
        return outlines.error();
    if (parser.isSet(demoMotion) && !doc.rigs().empty()) {
        if (auto set = doc.setAnimation(
                anim::keyEveryFrame(rig::makeDemoMotion(doc.rigs().front().skeleton)));
            !set) {
            printError(set.error());
            return kExitFailure;
        }
    }
    const double milliseconds = millisecondsSince(start);
    if (auto saved = doc.save(paths->output); !saved) {
        printError(saved.error());
        return kExitFailure;
    }
    std::printf("input            %s (%zu outline%s)\n", qPrintable(paths->input), *outlines,
                *outlines == 1 ? "" : "s");
    Summary(doc).print();
    std::printf("time             %.2f ms (outline to rig)\n", milliseconds);
    std::printf("wrote            %s\n", qPrintable(paths->output));
    return kExitOk;
}

int runExportCommand(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Exports a project: .glb gets the rigged model with its animation (if any); .obj, .ply\n"
        "and .stl get the surface alone.");
    parser.addPositionalArgument("project", "The .inkrig project.");
    const QCommandLineOption output({"o", "output"}, "The file to write.", "file");
    parser.addOption(output);
    if (auto done = parseCommandLine(parser, "export", "<project.inkrig> -o <out.glb>", arguments))
        return *done;
    const auto paths = inputAndOutput(parser, "export", output, "out.glb");
    if (!paths)
        return paths.error();
    const auto format = document::meshFileFormatForPath(paths->output);
    if (!format)
        return usageError("export",
                          "cannot write '" + paths->output + "': use .glb, .obj, .ply or .stl");
    document::Document doc;
    if (auto opened = openProject(doc, paths->input); !opened)
        return opened.error();
    if (doc.model().shapes.empty()) {
        printError({ErrorCode::EmptyInput, "the project has no strokes to export"});
        return kExitBadInput;
    }
    if (const auto written = document::exportState(doc.state(), paths->output); !written) {
        printError(written.error());
        return kExitFailure;
    }
    std::printf("wrote            %s\n", qPrintable(paths->output));
    return kExitOk;
}

int runInfoCommand(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription("Describes a project: strokes, mesh, skeleton, animation.");
    parser.addPositionalArgument("project", "The .inkrig project.");
    const QCommandLineOption json("json", "Print the description as JSON.");
    parser.addOption(json);
    if (auto done = parseCommandLine(parser, "info", "<project.inkrig>", arguments))
        return *done;
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1)
        return usageError("info", positional.isEmpty() ? "no project given"
                                                       : "give one project, got " +
                                                             QString::number(positional.size()));
    document::Document doc;
    const auto version = openProject(doc, positional[0]);
    if (!version)
        return version.error();
    const Summary summary(doc);
    if (parser.isSet(json)) {
        QJsonObject object = summary.json();
        object["project"] = positional[0];
        object["formatVersion"] = *version;
        std::fputs(QJsonDocument(object).toJson(QJsonDocument::Indented).constData(), stdout);
        return kExitOk;
    }
    std::printf("project          %s (format version %d)\n", qPrintable(positional[0]), *version);
    summary.print();
    return kExitOk;
}

}  // namespace inkrig::cli
