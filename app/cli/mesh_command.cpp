#include "mesh_command.h"

#include <chrono>
#include <cstdio>

#include <QCommandLineParser>
#include <QFileInfo>

#include "inkrig/document/write_mesh_file.h"
#include "inkrig/geometry/build_model.h"
#include "inkrig/io/read_outlines.h"

namespace inkrig::cli {
namespace {

void printError(const Error& error) {
    std::fprintf(stderr, "inkrig: error: %s (%s)\n", error.message.c_str(),
                 std::string(errorCodeName(error.code)).c_str());
}

void printWarnings(const Warnings& warnings) {
    for (const Warning& w : warnings) std::fprintf(stderr, "inkrig: warning: %s\n", w.message.c_str());
}

int usageError(const QString& message) {
    std::fprintf(stderr, "inkrig mesh: %s\nTry 'inkrig mesh --help'.\n", qPrintable(message));
    return kExitBadInput;
}

}  // namespace

int runMeshCommand(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Inflates a closed outline into a watertight 3D mesh.\n"
        "Input: an outline file (.json), an SVG drawing or a silhouette image (.png, .gif, .jpg).\n"
        "Output: .obj, .ply, .stl or .glb, chosen by the file name.");
    parser.addHelpOption();
    parser.addPositionalArgument("input", "Outline file, SVG or image.");
    const QCommandLineOption output({"o", "output"}, "Mesh file to write.", "file");
    const QCommandLineOption mode("mode", "Inflation: smooth (default) or teddy (the paper's).", "mode", "smooth");
    const QCommandLineOption spacing("spacing", "Contour sample spacing in sketch units (default: 1.1% of the outline's size).", "S");
    const QCommandLineOption rings("rings", "Samples per quarter cross-section (default 4).", "N");
    const QCommandLineOption amount("amount", "Inflation height scale (default 1 = round).", "A");
    const QCommandLineOption noPrune("no-prune", "Keep every chordal-axis branch (no Teddy pruning).");
    const QCommandLineOption keepHoles("keep-holes", "Keep holes as tunnels instead of filling them.");
    parser.addOptions({output, mode, spacing, rings, amount, noPrune, keepHoles});
    if (!parser.parse(QStringList{"inkrig mesh"} + arguments)) return usageError(parser.errorText());
    if (parser.isSet("help")) {
        std::fputs(qPrintable(parser.helpText().replace("inkrig mesh [options]", "inkrig mesh [options] <input> -o <out>")), stdout);
        return kExitOk;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1) return usageError("expected one input file");
    if (!parser.isSet(output)) return usageError("missing the output file (-o out.obj)");
    const QString inputPath = positional.front();
    const QString outputPath = parser.value(output);
    if (!document::meshFileFormatForPath(outputPath))
        return usageError("cannot write '" + outputPath + "': use a .obj, .ply, .stl or .glb file name");

    geometry::InflationParams params;
    const QString modeName = parser.value(mode);
    if (modeName == "smooth") params.mode = geometry::InflationMode::Smooth;
    else if (modeName == "teddy") params.mode = geometry::InflationMode::Teddy;
    else return usageError("unknown --mode '" + modeName + "': use smooth or teddy");
    bool ok = true;
    if (parser.isSet(spacing) && !((params.spacing = parser.value(spacing).toDouble(&ok)) > 0 && ok))
        return usageError("--spacing needs a positive number, got '" + parser.value(spacing) + "'");
    if (parser.isSet(rings) && !((params.rings = parser.value(rings).toInt(&ok)), ok))
        return usageError("--rings needs a whole number, got '" + parser.value(rings) + "'");
    if (parser.isSet(amount) && !((params.amount = parser.value(amount).toDouble(&ok)), ok))
        return usageError("--amount needs a number, got '" + parser.value(amount) + "'");
    params.prune = !parser.isSet(noPrune);
    params.fillHoles = !parser.isSet(keepHoles);

    auto file = io::readOutlines(inputPath);
    if (!file) {
        printError(file.error());
        return kExitBadInput;
    }
    printWarnings(file->warnings);

    const auto start = std::chrono::steady_clock::now();
    auto model = geometry::buildModel(file->outlines, params);
    const double milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!model) {
        printError(model.error());
        return kExitBadInput;
    }
    printWarnings(model->warnings);

    if (auto written = document::writeMeshFile(*model, outputPath); !written) {
        printError(written.error());
        return kExitFailure;
    }
    size_t samples = 0, vertices = 0, triangles = 0;
    for (const auto& shape : model->shapes) {
        samples += shape.triangulation.points.size();
        vertices += shape.surface.positions.size();
        triangles += shape.surface.triangles.size();
    }
    std::printf("input            %s (%zu outline%s)\n", qPrintable(inputPath), file->outlines.size(),
                file->outlines.size() == 1 ? "" : "s");
    std::printf("shapes           %zu\n", model->shapes.size());
    std::printf("contour samples  %zu (spacing %.3g)\n", samples, model->shapes.front().shape.spacing);
    std::printf("vertices         %zu\n", vertices);
    std::printf("triangles        %zu\n", triangles);
    std::printf("mode             %s\n", qPrintable(modeName));
    std::printf("time             %.2f ms (outline to mesh)\n", milliseconds);
    std::printf("wrote            %s\n", qPrintable(outputPath));
    return kExitOk;
}

}  // namespace inkrig::cli
