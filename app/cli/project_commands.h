#pragma once

#include <expected>

#include <QStringList>

#include "inkrig/document/document.h"

namespace inkrig::cli {

/// Opens a project file into `doc`, printing its load warnings: the file's format version, or
/// the exit code of the error already printed.
std::expected<int, int> openProject(document::Document& doc, const QString& path);
/// Reads an outline file, SVG or image into `doc` (a stroke per outline, every stage built with
/// these parameters), printing warnings: the number of outlines, or the exit code of the
/// error already printed.
std::expected<size_t, int> openOutlines(document::Document& doc, const QString& path,
                                        const geometry::InflationParams& inflation,
                                        const rig::RigParams& rig);

/// inkrig new <outline> -o <project.inkrig>: a project from an outline file, SVG or image.
int runNewCommand(const QStringList& arguments);
/// inkrig export <project.inkrig> -o <out.glb|obj|ply|stl>
int runExportCommand(const QStringList& arguments);
/// inkrig info <project.inkrig> [--json]
int runInfoCommand(const QStringList& arguments);

}  // namespace inkrig::cli
