#include "inkrig/document/document_files.h"

#include <QFileInfo>

#include "inkrig/document/project_file.h"
#include "inkrig/document/write_mesh_file.h"
#include "inkrig/document/write_rigged_gltf.h"
#include "inkrig/io/read_outlines.h"

namespace inkrig::document {
namespace {

// The state of `project`, its loading's and its model's warnings after `warnings`.
Result<OpenedState> openedState(const Project& project, std::vector<std::string> warnings) {
    auto state = stateOfProject(project, &warnings);
    if (!state)
        return std::unexpected(state.error());
    OpenedState opened;
    opened.state = std::move(*state);
    opened.warnings = std::move(warnings);
    for (std::string& warning : warningMessages(opened.state.model->warnings))
        opened.warnings.push_back(std::move(warning));
    return opened;
}

}  // namespace

std::vector<std::string> warningMessages(const Warnings& warnings) {
    std::vector<std::string> messages;
    messages.reserve(warnings.size());
    for (const Warning& warning : warnings)
        messages.push_back(warning.message);
    return messages;
}

Result<OpenedState> loadProject(const QString& path) {
    auto file = loadProjectFile(path);
    if (!file)
        return std::unexpected(file.error());
    auto opened = openedState(file->project, {});
    if (!opened)
        return fail(opened.error().code,
                    QFileInfo(path).fileName().toStdString() + ": " + opened.error().message);
    opened->version = file->version;
    opened->recoveryOf = file->recoveryOf;
    return opened;
}

Result<OpenedState> projectFromOutlines(std::span<const geometry::Outline> outlines,
                                        const Warnings& fileWarnings,
                                        const geometry::InflationParams& inflation,
                                        const rig::RigParams& rig) {
    Project project;
    for (size_t i = 0; i < outlines.size(); ++i)
        project.strokes.push_back({static_cast<StrokeId>(i + 1), outlines[i]});
    project.inflation = inflation;
    project.rig = rig;
    return openedState(project, warningMessages(fileWarnings));
}

Result<OpenedState> importOutlines(const QString& path, const geometry::InflationParams& inflation,
                                   const rig::RigParams& rig) {
    auto file = io::readOutlines(path);
    if (!file)
        return std::unexpected(file.error());
    return projectFromOutlines(file->outlines, file->warnings, inflation, rig);
}

Result<void> exportState(const DocumentState& state, const QString& path) {
    const auto format = meshFileFormatForPath(path);
    if (!format)
        return fail(ErrorCode::UnsupportedFormat,
                    "cannot write '" + path.toStdString() + "': use .glb, .obj, .ply or .stl");
    if (!state.model || state.model->shapes.empty())
        return fail(ErrorCode::EmptyInput, "there is nothing to export: draw an outline first");
    if (*format != MeshFileFormat::Glb)
        return writeMeshFile(*state.model, path);
    const rig::SampledClip clip = bakedAnimation(state);
    return writeRiggedGltf(*state.model, *state.rigs, clip.frames.empty() ? nullptr : &clip, path);
}

}  // namespace inkrig::document
