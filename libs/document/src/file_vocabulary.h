#pragma once

// What the project file and the mapping file share (libs/document's own; not installed): the
// words the files say for each enum, the mapping's entries and per-group views, and loading a
// file with its name in every message.

#include <array>

#include <QFileInfo>
#include <QString>

#include "inkrig/document/project.h"
#include "inkrig/io/json_fields.h"
#include "inkrig/io/json_writer.h"
#include "inkrig/io/read_whole_file.h"
#include "inkrig/rig/joint_edits.h"

// Returns the error of an expression that failed (a Result) from the function it is in.
#define INKRIG_TRY(expression)                                      \
    do {                                                            \
        if (auto inkrigTried = (expression); !inkrigTried)          \
            return std::unexpected(std::move(inkrigTried.error())); \
    } while (false)

namespace inkrig::document::detail {

// ---- The file's vocabulary: one table per enum, read and written from the same pairs, so that
// reordering an enum never changes what a file means.

inline constexpr std::array kInflationModes{io::Named{geometry::InflationMode::Smooth, "smooth"},
                                            io::Named{geometry::InflationMode::Teddy, "teddy"}};
inline constexpr std::array kWeightMethods{io::Named{rig::WeightMethod::Heat, "heat"},
                                           io::Named{rig::WeightMethod::Smooth, "smooth"},
                                           io::Named{rig::WeightMethod::Paper, "paper"}};
inline constexpr std::array kInterpolations{io::Named{anim::Interpolation::Constant, "constant"},
                                            io::Named{anim::Interpolation::Linear, "linear"},
                                            io::Named{anim::Interpolation::Smooth, "smooth"}};
inline constexpr std::array kJointEditKinds{io::Named{rig::JointEditKind::Add, "add"},
                                            io::Named{rig::JointEditKind::Remove, "remove"},
                                            io::Named{rig::JointEditKind::SetType, "setType"}};
inline constexpr std::array kJointTypes{io::Named{rig::JointType::Hinge, "hinge"},
                                        io::Named{rig::JointType::Ball, "ball"}};
inline constexpr std::array kRetargetPlanes{io::Named{anim::RetargetPlane::Sketch, "sketch"},
                                            io::Named{anim::RetargetPlane::Full3D, "3d"}};
inline constexpr std::array kSketchViews{io::Named{anim::SketchView::Auto, "auto"},
                                         io::Named{anim::SketchView::Front, "front"},
                                         io::Named{anim::SketchView::Side, "side"}};
inline constexpr std::array kLimbGroupNames{io::Named{anim::LimbGroup::Body, "body"},
                                            io::Named{anim::LimbGroup::Arms, "arms"},
                                            io::Named{anim::LimbGroup::Legs, "legs"}};
inline constexpr std::array kLegRoleNames{
    io::Named{anim::LegRole::Front, "front"}, io::Named{anim::LegRole::Hind, "hind"},
    io::Named{anim::LegRole::Left, "left"}, io::Named{anim::LegRole::Right, "right"}};

/// The mapping's entries, one a line at `indent`: [{"joint": …, "source": …}, …].
void writeMappingEntries(io::JsonWriter& w, const anim::MotionMapping& mapping, const char* indent);
/// The mapping's per-group views: [{"group": "body", "view": "auto"}, …], every group.
void writeGroupViews(io::JsonWriter& w, const anim::GroupViews& views);
/// The legs' roles by hand: [{"joint": …, "role": "front"}, …].
void writeLegRoles(io::JsonWriter& w, const std::vector<anim::LegRoleEdit>& roles);
/// A mapping's "mapping" entries, "views" and "legRoles" under `fields`, checked (no joint
/// twice, no group twice, no leg twice).
Result<anim::MotionMapping> readMapping(const io::JsonFields& fields);

inline QString fileName(const QString& path) {
    return QFileInfo(path).fileName();
}

/// A file's bytes parsed by `read`; every message starts with the file's name.
template <class Read>
auto loadNamedFile(const QString& path, Read read) -> decltype(read(QByteArray())) {
    const std::string name = fileName(path).toStdString();
    const Result<QByteArray> data = io::readWholeFile(path, name);
    if (!data)
        return std::unexpected(data.error());
    auto result = read(*data);
    if (!result)
        return fail(result.error().code, name + ": " + result.error().message);
    return result;
}

}  // namespace inkrig::document::detail
