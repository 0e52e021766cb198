#pragma once

#include <QString>
#include <QStringList>

// The bundled sample sketches and motion clips, wherever the studio runs from.
namespace inkrig::studio {

/// The folder of the bundled resources (it holds sketches/ and motions/), or an empty string
/// when there is none: <application dir>/../share/inkrig where the studio is installed (so an
/// installed tree works wherever it is moved), else, for a studio run from its build tree, the
/// checkout's resources/. $INKRIG_RESOURCE_DIR, when set, comes first.
QString findResourceDirectory();

/// The example sketches (sketches/*.json) and motion clips (motions/*.bvh) in the resource
/// folder, absolute paths sorted by name; empty without a resource folder.
QStringList exampleSketches();
QStringList exampleMotions();

}  // namespace inkrig::studio
