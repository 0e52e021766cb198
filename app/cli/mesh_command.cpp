#include "mesh_command.h"

#include <cstdio>

#include <QCommandLineParser>

#include "cli_common.h"
#include "inkrig/document/write_mesh_file.h"
#include "inkrig/geometry/build_model.h"

namespace inkrig::cli {

int runMeshCommand(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Inflates a closed outline into a watertight 3D mesh.\n"
        "Input: an outline file (.json), an SVG drawing or a silhouette image (.png, .gif, .jpg).\n"
        "Output: .obj, .ply, .stl or .glb, chosen by the file name.");
    parser.addPositionalArgument("input", "Outline file, SVG or image.");
    const QCommandLineOption output({"o", "output"}, "Mesh file to write.", "file");
    parser.addOption(output);
    const InflationOptions inflation(parser);
    if (auto done = parseCommandLine(parser, "mesh", "<input> -o <out>", arguments))
        return *done;
    const auto paths = inputAndOutput(parser, "mesh", output, "out.obj");
    if (!paths)
        return paths.error();
    const QString& inputPath = paths->input;
    const QString& outputPath = paths->output;
    if (!document::meshFileFormatForPath(outputPath))
        return usageError(
            "mesh", "cannot write '" + outputPath + "': use a .obj, .ply, .stl or .glb file name");
    const auto params = inflation.read(parser);
    if (!params)
        return usageError("mesh", params.error());

    auto loaded = loadModel(inputPath, *params);
    if (!loaded)
        return loaded.error();
    const double milliseconds = millisecondsSince(loaded->start);
    const geometry::Model& model = loaded->model;
    const io::OutlineFile& file = loaded->file;

    if (auto written = document::writeMeshFile(model, outputPath); !written) {
        printError(written.error());
        return kExitFailure;
    }
    size_t samples = 0, vertices = 0, triangles = 0;
    for (const auto& shape : model.shapes) {
        samples += shape.triangulation.points.size();
        vertices += shape.surface.positions.size();
        triangles += shape.surface.triangles.size();
    }
    std::printf("input            %s (%zu outline%s)\n", qPrintable(inputPath),
                file.outlines.size(), file.outlines.size() == 1 ? "" : "s");
    std::printf("shapes           %zu\n", model.shapes.size());
    std::printf("contour samples  %zu (spacing %.3g)\n", samples,
                model.shapes.front().shape.spacing);
    std::printf("vertices         %zu\n", vertices);
    std::printf("triangles        %zu\n", triangles);
    std::printf("mode             %s\n", qPrintable(inflation.modeName(parser)));
    std::printf("time             %.2f ms (outline to mesh)\n", milliseconds);
    std::printf("wrote            %s\n", qPrintable(outputPath));
    return kExitOk;
}

}  // namespace inkrig::cli
