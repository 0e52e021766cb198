// Reading a project file (every version since the first), saving and loading one.

#include "inkrig/document/project_file.h"

#include <cmath>
#include <numbers>
#include <optional>

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "file_vocabulary.h"
#include "inkrig/io/json_values.h"
#include "inkrig/io/read_whole_file.h"
#include "inkrig/io/write_file_atomically.h"

namespace inkrig::document {
namespace {

using namespace detail;
using io::JsonFields;
using io::jsonIndexPath;
using io::jsonTypeError;
using io::readList;
using io::readNumbers;
using io::shownNumber;

constexpr const char* kFormatName = "inkrig-project";

Result<Stroke> readStroke(const QJsonValue& value, const std::string& path) {
    if (!value.isObject())
        return jsonTypeError(path, "a stroke {\"id\": …, \"points\": […]}", value);
    const JsonFields fields(value.toObject(), path);
    if (!fields.has("id"))
        return std::unexpected(fields.missing("id").error());
    int id = 0;
    INKRIG_TRY(fields.integer("id", id));
    if (id < 1)
        return fail(ErrorCode::ParseError, fields.at("id") + ": must be 1 or more");
    auto outline = io::readOutlineValue(value, path);
    if (!outline)
        return std::unexpected(outline.error());
    return Stroke{static_cast<StrokeId>(id), std::move(*outline)};
}

Result<rig::Pose> readPose(const QJsonValue& value, const std::string& path) {
    if (!value.isObject())
        return jsonTypeError(path, "a pose {\"rotations\": […], \"rootTranslation\": […]}", value);
    const JsonFields fields(value.toObject(), path);
    rig::Pose pose;
    if (fields.has("rootTranslation")) {
        auto t = readNumbers<3>(fields.value("rootTranslation"), fields.at("rootTranslation"),
                                "[x, y, z]");
        if (!t)
            return std::unexpected(t.error());
        pose.rootTranslation = geometry::Vec3((*t)[0], (*t)[1], (*t)[2]);
    }
    auto rotations = fields.array("rotations", true);
    if (!rotations)
        return std::unexpected(rotations.error());
    for (qsizetype j = 0; j < rotations->size(); ++j) {
        auto q = readNumbers<4>((*rotations)[j], jsonIndexPath(fields.at("rotations"), j),
                                "a quaternion [x, y, z, w]");
        if (!q)
            return std::unexpected(q.error());
        pose.rotations.emplace_back((*q)[3], (*q)[0], (*q)[1], (*q)[2]);
    }
    return pose;
}

Result<rig::PieceEdit> readPieceEdit(const QJsonValue& value, const std::string& path) {
    if (!value.isObject())
        return jsonTypeError(path, "a piece {\"piece\": [x, y], \"to\": [x, y]}", value);
    const JsonFields fields(value.toObject(), path);
    if (!fields.has("piece"))
        return std::unexpected(fields.missing("piece").error());
    rig::PieceEdit edit;
    auto piece = readNumbers<2>(fields.value("piece"), fields.at("piece"), "[x, y]");
    if (!piece)
        return std::unexpected(piece.error());
    edit.piece = geometry::Vec2((*piece)[0], (*piece)[1]);
    INKRIG_TRY(fields.boolean("free", edit.free));
    if (!edit.free) {
        if (!fields.has("to"))
            return fail(ErrorCode::ParseError, path + " has neither \"to\" nor \"free\"");
        auto to = readNumbers<2>(fields.value("to"), fields.at("to"), "[x, y]");
        if (!to)
            return std::unexpected(to.error());
        edit.to = geometry::Vec2((*to)[0], (*to)[1]);
    }
    return edit;
}

Result<rig::JointEdit> readJointEdit(const QJsonValue& value, const std::string& path) {
    if (!value.isObject())
        return jsonTypeError(path, "a joint edit {\"kind\": …, \"at\": [x, y]}", value);
    const JsonFields fields(value.toObject(), path);
    if (!fields.has("kind"))
        return std::unexpected(fields.missing("kind").error());
    if (!fields.has("at"))
        return std::unexpected(fields.missing("at").error());
    rig::JointEdit edit;
    INKRIG_TRY(fields.choice("kind", kJointEditKinds, edit.kind));
    auto at = readNumbers<2>(fields.value("at"), fields.at("at"), "[x, y]");
    if (!at)
        return std::unexpected(at.error());
    edit.at = geometry::Vec2((*at)[0], (*at)[1]);
    if (edit.kind == rig::JointEditKind::SetType) {
        if (!fields.has("type"))
            return std::unexpected(fields.missing("type").error());
        INKRIG_TRY(fields.choice("type", kJointTypes, edit.type));
        auto limits = fields.object("limits");
        if (!limits)
            return std::unexpected(limits.error());
        // The limits that apply to the type are held within their ranges here, as the studio
        // holds them (rig::validJointLimits()): a hinge whose range leaves out its rest makes
        // a skeleton nothing can export.
        constexpr double kHalfTurn = std::numbers::pi;
        constexpr const char* kNegative = "an angle from -π to 0 (radians)";
        constexpr const char* kPositive = "an angle from 0 to π (radians)";
        const bool hinge = edit.type == rig::JointType::Hinge;
        // A hinge's min and max, a ball's swing and twist; the others are read as they are.
        const auto angle = [&](bool applies, const char* key, double& out, double low, double high,
                               const char* range) {
            return applies ? limits->numberWithin(key, out, low, high, range)
                           : limits->number(key, out);
        };
        INKRIG_TRY(angle(hinge, "min", edit.limits.minAngle, -kHalfTurn, 0.0, kNegative));
        INKRIG_TRY(angle(hinge, "max", edit.limits.maxAngle, 0.0, kHalfTurn, kPositive));
        INKRIG_TRY(angle(!hinge, "swing", edit.limits.swing, 0.0, kHalfTurn, kPositive));
        INKRIG_TRY(angle(!hinge, "twist", edit.limits.twist, 0.0, kHalfTurn, kPositive));
    }
    return edit;
}

Result<MotionSource> readMotion(const JsonFields& fields, int version) {
    MotionSource motion;
    // Before version 6 retargeting let feet slide: old projects' keys were made so.
    if (version < 6)
        motion.params.plantFeet = false;
    INKRIG_TRY(fields.text("clip", motion.clipPath));
    INKRIG_TRY(fields.choice("plane", kRetargetPlanes, motion.params.plane));
    INKRIG_TRY(fields.choice("view", kSketchViews, motion.params.view));
    INKRIG_TRY(fields.boolean("moveRoot", motion.params.moveRoot));
    INKRIG_TRY(fields.number("flatThreshold", motion.params.flatThreshold));
    INKRIG_TRY(fields.boolean("respectGuessedLimits", motion.params.respectGuessedLimits));
    INKRIG_TRY(fields.boolean("layerLimbs", motion.params.layerLimbs));
    INKRIG_TRY(fields.boolean("plantFeet", motion.params.plantFeet));
    auto mapping = readMapping(fields);
    if (!mapping)
        return std::unexpected(mapping.error());
    motion.mapping = std::move(*mapping);
    return motion;
}

Result<std::vector<std::string>> readNames(const QJsonValue& value, const std::string& path) {
    if (!value.isArray())
        return jsonTypeError(path, "an array of joint names", value);
    std::vector<std::string> names;
    const QJsonArray array = value.toArray();
    for (qsizetype i = 0; i < array.size(); ++i) {
        if (!array[i].isString())
            return jsonTypeError(jsonIndexPath(path, i), "a joint name", array[i]);
        names.push_back(array[i].toString().toStdString());
    }
    return names;
}

Result<void> readParameters(const JsonFields& root, int version, Project& project) {
    auto inflation = root.object("inflation");
    if (!inflation)
        return std::unexpected(inflation.error());
    geometry::InflationParams& i = project.inflation;
    INKRIG_TRY(inflation->choice("mode", kInflationModes, i.mode));
    INKRIG_TRY(inflation->number("spacing", i.spacing));
    INKRIG_TRY(inflation->number("relativeSpacing", i.relativeSpacing));
    INKRIG_TRY(inflation->integer("smoothingPasses", i.smoothingPasses));
    INKRIG_TRY(inflation->integer("rings", i.rings));
    INKRIG_TRY(inflation->number("amount", i.amount));
    INKRIG_TRY(inflation->boolean("prune", i.prune));
    INKRIG_TRY(inflation->boolean("fillHoles", i.fillHoles));

    auto joints = root.object("joints");
    if (!joints)
        return std::unexpected(joints.error());
    rig::JointParams& j = project.rig.joints;
    // Before version 4 skeletons were not made symmetric: old projects keep theirs.
    if (version < 4)
        j.symmetric = false;
    INKRIG_TRY(joints->number("sensitivity", j.sensitivity));
    INKRIG_TRY(joints->number("minPartSize", j.minPartSize));
    INKRIG_TRY(joints->boolean("chains", j.chains));
    INKRIG_TRY(joints->number("chainAspect", j.chainAspect));
    INKRIG_TRY(joints->boolean("symmetric", j.symmetric));
    INKRIG_TRY(joints->number("chainSpacing", j.chainSpacing));
    INKRIG_TRY(joints->number("bendAngle", j.bendAngle));

    auto types = root.object("jointTypes");
    if (!types)
        return std::unexpected(types.error());
    rig::JointTypeParams& t = project.rig.types;
    constexpr double kHalfTurn = std::numbers::pi;
    constexpr const char* kAngle = "an angle from 0 to π (radians)";
    INKRIG_TRY(types->numberWithin("hingeAspect", t.hingeAspect, 0.0, 1e6, "from 0 to 10^6"));
    INKRIG_TRY(types->numberWithin("hingeLimit", t.hingeLimit, 0.0, kHalfTurn, kAngle));
    INKRIG_TRY(types->numberWithin("chainLimit", t.chainLimit, 0.0, kHalfTurn, kAngle));
    INKRIG_TRY(types->numberWithin("ballSwing", t.ballSwing, 0.0, kHalfTurn, kAngle));
    INKRIG_TRY(types->numberWithin("ballTwist", t.ballTwist, 0.0, kHalfTurn, kAngle));

    auto weights = root.object("weights");
    if (!weights)
        return std::unexpected(weights.error());
    // Before version 7 the default was the falloff along the spine: old files keep it.
    if (version < 7)
        project.rig.weights.method = rig::WeightMethod::Smooth;
    INKRIG_TRY(weights->choice("method", kWeightMethods, project.rig.weights.method));
    INKRIG_TRY(weights->number("blend", project.rig.weights.blend));
    return {};
}

// A clip's frame rate and length within anim::kMinFramesPerSecond…kMaxFramesPerSecond and
// anim::kMaxClipFrames, or the field that breaks them.
Result<void> checkClipTiming(double framesPerSecond, double length) {
    if (!(framesPerSecond >= anim::kMinFramesPerSecond &&
          framesPerSecond <= anim::kMaxFramesPerSecond))
        return fail(ErrorCode::ParseError,
                    "animation.framesPerSecond: must be from 1 to 1000, found " +
                        shownNumber(framesPerSecond));
    if (!(length >= 0.0))
        return fail(ErrorCode::ParseError,
                    "animation.length: must be 0 or more, found " + shownNumber(length));
    if (!(length * framesPerSecond <= double(anim::kMaxClipFrames)))
        return fail(ErrorCode::ParseError,
                    "animation.length: " + shownNumber(length) + " s at " +
                        shownNumber(framesPerSecond) +
                        " frames a second is more than 500 000 frames, the most a clip has");
    return {};
}

// Version 1: a pose per frame, read as a linear key per frame.
Result<anim::Clip> readFrameAnimation(const JsonFields& clip) {
    if (!clip.has("framesPerSecond"))
        return std::unexpected(clip.missing("framesPerSecond").error());
    rig::SampledClip sampled;
    INKRIG_TRY(clip.number("framesPerSecond", sampled.framesPerSecond));
    INKRIG_TRY(checkClipTiming(sampled.framesPerSecond, 0.0));
    auto frames = readList<rig::Pose>(clip, "frames", true, readPose);
    if (!frames)
        return std::unexpected(frames.error());
    sampled.frames = std::move(*frames);
    for (size_t f = 1; f < sampled.frames.size(); ++f)
        if (sampled.frames[f].rotations.size() != sampled.frames[0].rotations.size())
            return fail(ErrorCode::ParseError, "animation.frames[" + std::to_string(f) +
                                                   "]: a different number of rotations");
    return anim::keyEveryFrame(sampled);
}

Result<anim::Interpolation> readInterpolation(const QJsonValue& value, const std::string& path) {
    anim::Interpolation interpolation = anim::Interpolation::Smooth;
    if (auto read = choiceOf(value, path, kInterpolations, interpolation); !read)
        return std::unexpected(read.error());
    return interpolation;
}

// A key [time, value…, "interpolation"] with N numbers of value.
template <int N>
Result<std::pair<std::array<double, N + 1>, anim::Interpolation>> readKey(const QJsonValue& value,
                                                                          const std::string& path,
                                                                          const char* expected) {
    if (!value.isArray() || value.toArray().size() != N + 2)
        return jsonTypeError(path, expected, value);
    const QJsonArray array = value.toArray();
    std::array<double, N + 1> numbers{};
    for (int i = 0; i <= N; ++i) {
        if (!array[i].isDouble() || !std::isfinite(array[i].toDouble()))
            return jsonTypeError(jsonIndexPath(path, i), "a number", array[i]);
        numbers[i] = array[i].toDouble();
    }
    auto interpolation = readInterpolation(array[N + 1], jsonIndexPath(path, N + 1));
    if (!interpolation)
        return std::unexpected(interpolation.error());
    return std::pair{numbers, *interpolation};
}

// Version 2: key-framed tracks.
Result<anim::Clip> readKeyAnimation(const JsonFields& fields) {
    anim::Clip clip;
    INKRIG_TRY(fields.require({"framesPerSecond", "length"}));
    INKRIG_TRY(fields.number("framesPerSecond", clip.framesPerSecond));
    INKRIG_TRY(fields.number("length", clip.length));
    INKRIG_TRY(checkClipTiming(clip.framesPerSecond, clip.length));
    INKRIG_TRY(fields.boolean("looping", clip.looping));
    auto tracks = fields.array("tracks", true);
    if (!tracks)
        return std::unexpected(tracks.error());
    for (qsizetype j = 0; j < tracks->size(); ++j) {
        const std::string path = jsonIndexPath("animation.tracks", j);
        if (!(*tracks)[j].isArray())
            return jsonTypeError(path, "an array of keys", (*tracks)[j]);
        const QJsonArray keys = (*tracks)[j].toArray();
        std::vector<anim::RotationKey> track;
        for (qsizetype k = 0; k < keys.size(); ++k) {
            auto key =
                readKey<4>(keys[k], jsonIndexPath(path, k), "a key [time, x, y, z, w, \"smooth\"]");
            if (!key)
                return std::unexpected(key.error());
            const auto& n = key->first;
            track.push_back({n[0], Eigen::Quaterniond(n[4], n[1], n[2], n[3]), key->second});
        }
        clip.rotations.emplace_back();
        clip.rotations.back().assign(std::move(track));
    }
    auto root = fields.array("root", false);
    if (!root)
        return std::unexpected(root.error());
    std::vector<anim::TranslationKey> keys;
    for (qsizetype k = 0; k < root->size(); ++k) {
        auto key = readKey<3>((*root)[k], jsonIndexPath("animation.root", k),
                              "a key [time, x, y, z, \"smooth\"]");
        if (!key)
            return std::unexpected(key.error());
        const auto& n = key->first;
        keys.push_back({n[0], Eigen::Vector3d(n[1], n[2], n[3]), key->second});
    }
    clip.rootTranslation.assign(std::move(keys));
    return clip;
}

Result<int> readVersion(const JsonFields& root) {
    const QJsonValue format = root.value("format");
    if (!format.isString() || format.toString() != QLatin1String(kFormatName))
        return fail(ErrorCode::ParseError,
                    "this is not an Inkrig project (it has no \"format\": \"inkrig-project\")");
    if (!root.has("version"))
        return std::unexpected(root.missing("version").error());
    int version = 0;
    INKRIG_TRY(root.integer("version", version));
    if (version < 1)
        return fail(ErrorCode::ParseError,
                    "version: must be 1 or more, found " + std::to_string(version));
    if (version > kProjectFormatVersion)
        return fail(ErrorCode::NewerVersion,
                    "the project was saved by a newer Inkrig (project format " +
                        std::to_string(version) + "); this one reads formats up to " +
                        std::to_string(kProjectFormatVersion) + ". Update Inkrig to open it");
    return version;
}

// One above the largest stroke id (1 with none): what a project made by code uses.
}  // namespace

Result<ProjectFile> readProject(const QByteArray& data) {
    if (data.trimmed().isEmpty())
        return fail(ErrorCode::EmptyInput, "the project file is empty");
    auto parsed = io::parseJson(data);
    if (!parsed)
        return std::unexpected(parsed.error());
    if (!parsed->isObject())
        return fail(ErrorCode::ParseError,
                    "this is not an Inkrig project (expected a JSON object at the top level)");
    const JsonFields root(parsed->object(), "", "the project");
    ProjectFile file;
    auto version = readVersion(root);
    if (!version)
        return std::unexpected(version.error());
    file.version = *version;
    if (root.has("recoveryOf")) {
        if (!root.value("recoveryOf").isString())
            return jsonTypeError("recoveryOf", "a file path", root.value("recoveryOf"));
        file.recoveryOf = root.value("recoveryOf").toString();
    }
    Project& project = file.project;
    auto strokes = readList<Stroke>(root, "strokes", true, readStroke);
    if (!strokes)
        return std::unexpected(strokes.error());
    project.strokes = std::move(*strokes);
    if (root.has("nextStrokeId")) {  // version 5
        int next = 0;
        INKRIG_TRY(root.integer("nextStrokeId", next));
        if (next < 1)
            return fail(ErrorCode::ParseError,
                        "nextStrokeId: must be 1 or more, found " + std::to_string(next));
        project.nextStrokeId = static_cast<StrokeId>(next);
    }
    INKRIG_TRY(readParameters(root, *version, project));
    auto edits = readList<rig::JointEdit>(root, "jointEdits", false, readJointEdit);
    if (!edits)
        return std::unexpected(edits.error());
    project.jointEdits = std::move(*edits);
    auto pieces = readList<rig::PieceEdit>(root, "pieces", false, readPieceEdit);
    if (!pieces)
        return std::unexpected(pieces.error());
    project.pieceEdits = std::move(*pieces);
    auto names = readList<std::vector<std::string>>(root, "jointNames", false, readNames);
    if (!names)
        return std::unexpected(names.error());
    project.jointNames = std::move(*names);
    auto poses = readList<rig::Pose>(root, "poses", false, readPose);
    if (!poses)
        return std::unexpected(poses.error());
    project.poses = std::move(*poses);
    const QJsonValue animation = root.value("animation");
    if (!animation.isNull() && !animation.isUndefined()) {
        if (!animation.isObject())
            return jsonTypeError("animation", "an object or null", animation);
        auto clip = file.version == 1
                        ? readFrameAnimation(JsonFields(animation.toObject(), "animation"))
                        : readKeyAnimation(JsonFields(animation.toObject(), "animation"));
        if (!clip)
            return std::unexpected(clip.error());
        project.animation = std::move(*clip);
    }
    const QJsonValue motion = root.value("motion");
    if (!motion.isNull() && !motion.isUndefined()) {
        if (!motion.isObject())
            return jsonTypeError("motion", "an object or null", motion);
        auto source = readMotion(JsonFields(motion.toObject(), "motion"), file.version);
        if (!source)
            return std::unexpected(source.error());
        project.motion = std::move(*source);
    }
    return file;
}

QString projectBackupPath(const QString& path) {
    return path + QStringLiteral(".bak");
}

Result<void> saveProjectFile(const Project& project, const QString& path, bool keepBackup,
                             const QString& recoveryOf) {
    auto keepPrevious = [&]() -> Result<void> {
        if (!keepBackup || !QFile::exists(path))
            return {};
        const QString backup = projectBackupPath(path);
        QFile::remove(backup);
        if (!QFile::copy(path, backup))
            return fail(ErrorCode::WriteFailed,
                        "cannot save '" + path.toStdString() +
                            "': the previous version could not be kept as " +
                            fileName(backup).toStdString());
        return {};
    };
    return io::writeFileAtomically(path, writeProject(project, recoveryOf),
                                   {.verb = "save", .beforeReplace = keepPrevious});
}

Result<ProjectFile> loadProjectFile(const QString& path) {
    return loadNamedFile(path, readProject);
}

}  // namespace inkrig::document
