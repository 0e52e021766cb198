#pragma once

#include <QStringList>

namespace inkrig::cli {

/// inkrig new <outline> -o <project.inkrig>: a project from an outline file, SVG or image.
int runNewCommand(const QStringList& arguments);
/// inkrig export <project.inkrig> -o <out.glb|obj|ply|stl>
int runExportCommand(const QStringList& arguments);
/// inkrig info <project.inkrig> [--json]
int runInfoCommand(const QStringList& arguments);

}  // namespace inkrig::cli
