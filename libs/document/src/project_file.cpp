#include "inkrig/document/project_file.h"

#include <cmath>
#include <numbers>
#include <optional>

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "inkrig/io/json_values.h"
#include "inkrig/io/read_whole_file.h"
#include "inkrig/io/write_file_atomically.h"

namespace inkrig::document {
namespace {

constexpr const char* kFormatName = "inkrig-project";

// ---- Writing: our own output, so that the layout is fixed (one stroke a line) and every
// number is the shortest text that reads back to the same double.

class Writer {
public:
    QByteArray take() { return std::move(m_out); }

    void raw(const char* text) { m_out += text; }
    void number(double value) { io::appendJsonNumber(m_out, value); }
    void integer(long long value) { m_out += QByteArray::number(value); }
    void boolean(bool value) { m_out += value ? "true" : "false"; }
    void string(const QString& text) {
        // QJsonDocument does the escaping; strip the brackets of the one-element array.
        const QByteArray json = QJsonDocument(QJsonArray{text}).toJson(QJsonDocument::Compact);
        m_out += json.mid(1, json.size() - 2);
    }
    // A fixed name of ours, which needs no escaping.
    void name(const char* text) {
        m_out += '"';
        m_out += text;
        m_out += '"';
    }
    void key(const char* name) {
        m_out += '"';
        m_out += name;
        m_out += "\": ";
    }
    void numbers(std::initializer_list<double> values) {
        m_out += '[';
        bool first = true;
        for (double value : values) {
            if (!first)
                m_out += ", ";
            first = false;
            number(value);
        }
        m_out += ']';
    }
    void quaternion(const Eigen::Quaterniond& q) { numbers({q.x(), q.y(), q.z(), q.w()}); }
    // [a, b, …, "name"]: an animation key.
    void numbersThen(std::initializer_list<double> values, const char* text) {
        m_out += '[';
        for (double value : values) {
            number(value);
            m_out += ", ";
        }
        name(text);
        m_out += ']';
    }

    // An object on one line: {"a": 1, "b": 2}.
    template <class Fields>
    void inlineObject(Fields&& fields) {
        m_out += '{';
        m_first = true;
        fields();
        m_out += '}';
    }
    void field(const char* name) {
        if (!m_first)
            m_out += ", ";
        m_first = false;
        key(name);
    }

private:
    QByteArray m_out;
    bool m_first = true;
};

// ---- The file's vocabulary: one table per enum, read and written from the same pairs, so that
// reordering an enum never changes what a file means.

template <class Enum>
struct Named {
    Enum value;
    const char* name;
};

constexpr std::array kInflationModes{Named{geometry::InflationMode::Smooth, "smooth"},
                                     Named{geometry::InflationMode::Teddy, "teddy"}};
constexpr std::array kWeightMethods{Named{rig::WeightMethod::Smooth, "smooth"},
                                    Named{rig::WeightMethod::Paper, "paper"}};
constexpr std::array kInterpolations{Named{anim::Interpolation::Constant, "constant"},
                                     Named{anim::Interpolation::Linear, "linear"},
                                     Named{anim::Interpolation::Smooth, "smooth"}};
constexpr std::array kJointEditKinds{Named{rig::JointEditKind::Add, "add"},
                                     Named{rig::JointEditKind::Remove, "remove"},
                                     Named{rig::JointEditKind::SetType, "setType"}};
constexpr std::array kJointTypes{Named{rig::JointType::Hinge, "hinge"},
                                 Named{rig::JointType::Ball, "ball"}};
constexpr std::array kRetargetPlanes{Named{anim::RetargetPlane::Sketch, "sketch"},
                                     Named{anim::RetargetPlane::Full3D, "3d"}};
constexpr std::array kSketchViews{Named{anim::SketchView::Auto, "auto"},
                                  Named{anim::SketchView::Front, "front"},
                                  Named{anim::SketchView::Side, "side"}};
constexpr std::array kLimbGroupNames{Named{anim::LimbGroup::Body, "body"},
                                     Named{anim::LimbGroup::Arms, "arms"},
                                     Named{anim::LimbGroup::Legs, "legs"}};

// The name of `value` in `table` (every enum value has one; the tests write each).
template <class Enum, size_t N>
const char* nameIn(const std::array<Named<Enum>, N>& table, Enum value) {
    for (const Named<Enum>& entry : table)
        if (entry.value == value)
            return entry.name;
    return table.front().name;
}

void writeStroke(Writer& w, const Stroke& stroke) {
    w.inlineObject([&] {
        w.field("id");
        w.integer(stroke.id);
        w.field("hole");
        w.boolean(stroke.outline.hole);
        w.field("points");
        w.raw("[");
        for (size_t i = 0; i < stroke.outline.points.size(); ++i) {
            if (i > 0)
                w.raw(", ");
            w.numbers({stroke.outline.points[i].x(), stroke.outline.points[i].y()});
        }
        w.raw("]");
        if (!stroke.outline.pressure.empty()) {
            w.field("pressure");
            w.raw("[");
            for (size_t i = 0; i < stroke.outline.pressure.size(); ++i) {
                if (i > 0)
                    w.raw(", ");
                w.number(stroke.outline.pressure[i]);
            }
            w.raw("]");
        }
    });
}

void writePose(Writer& w, const rig::Pose& pose) {
    w.inlineObject([&] {
        w.field("rootTranslation");
        w.numbers({pose.rootTranslation.x(), pose.rootTranslation.y(), pose.rootTranslation.z()});
        w.field("rotations");
        w.raw("[");
        for (size_t j = 0; j < pose.rotations.size(); ++j) {
            if (j > 0)
                w.raw(", ");
            w.quaternion(pose.rotations[j]);
        }
        w.raw("]");
    });
}

template <class Item, class Write>
void writeList(Writer& w, const std::vector<Item>& items, Write write) {
    if (items.empty()) {
        w.raw("[]");
        return;
    }
    w.raw("[\n");
    for (size_t i = 0; i < items.size(); ++i) {
        w.raw("    ");
        write(items[i]);
        w.raw(i + 1 < items.size() ? ",\n" : "\n");
    }
    w.raw("  ]");
}

// The mapping's entries, one a line, at `indent` spaces.
void writeMappingEntries(Writer& w, const anim::MotionMapping& mapping, const char* indent) {
    if (mapping.joints.empty()) {
        w.raw("[]");
        return;
    }
    w.raw("[\n");
    for (size_t i = 0; i < mapping.joints.size(); ++i) {
        const anim::MappedJoint& m = mapping.joints[i];
        w.raw(indent);
        w.inlineObject([&] {
            w.field("joint");
            w.string(QString::fromStdString(m.joint));
            w.field("source");
            w.string(QString::fromStdString(m.motionJoint));
            w.field("end");
            w.string(QString::fromStdString(m.motionEndJoint));
            w.field("mirrored");
            w.boolean(m.mirrored);
            w.field("relative");
            w.boolean(m.relative);
        });
        w.raw(i + 1 < mapping.joints.size() ? ",\n" : "\n");
    }
    w.raw(indent + 2);  // the closing bracket one level out
    w.raw("]");
}

// The mapping's per-group views: [{"group": "body", "view": "auto"}, …], every group.
void writeGroupViews(Writer& w, const anim::GroupViews& views) {
    w.raw("[");
    for (anim::LimbGroup group : anim::kLimbGroups) {
        if (group != anim::LimbGroup::Body)
            w.raw(", ");
        w.inlineObject([&] {
            w.field("group");
            w.name(nameIn(kLimbGroupNames, group));
            w.field("view");
            w.name(nameIn(kSketchViews, views[group]));
        });
    }
    w.raw("]");
}

// ---- Reading

using io::jsonIndexPath;
using io::jsonTypeError;

// A number as a message shows it ("1e-300", "30").
std::string shownNumber(double value) {
    return QString::number(value, 'g', 10).toStdString();
}

// `value` as one of the names in `table`, or an error naming them.
template <class Enum, size_t N>
Result<void> choiceOf(const QJsonValue& value, const std::string& path,
                      const std::array<Named<Enum>, N>& table, Enum& out) {
    const QString text = value.toString();
    for (const Named<Enum>& entry : table)
        if (value.isString() && text == QLatin1String(entry.name)) {
            out = entry.value;
            return {};
        }
    std::string expected = "one of";
    for (size_t i = 0; i < N; ++i)
        expected += std::string(i == 0 ? " \"" : ", \"") + table[i].name + "\"";
    return jsonTypeError(path, expected.c_str(), value);
}

// The fields of one JSON object, read with their place in the file for messages.
class Fields {
public:
    Fields(QJsonObject object, std::string path)
        : m_object(std::move(object)), m_path(std::move(path)) {}

    std::string at(const char* key) const { return m_path.empty() ? key : m_path + "." + key; }
    bool has(const char* key) const { return m_object.contains(key); }
    QJsonValue value(const char* key) const { return m_object.value(key); }

    Result<void> missing(const char* key) const {
        return fail(ErrorCode::ParseError, (m_path.empty() ? std::string("the project") : m_path) +
                                               " has no \"" + key + "\"");
    }

    // A number; `fallback` when the key is missing, or an error when there is none.
    Result<void> number(const char* key, double& out) const {
        if (!has(key))
            return {};
        const QJsonValue v = value(key);
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return jsonTypeError(at(key), "a number", v);
        out = v.toDouble();
        return {};
    }
    // A number from `low` to `high`, `range` saying so in words ("from 0 to 180°").
    Result<void> numberWithin(const char* key, double& out, double low, double high,
                              const char* range) const {
        double value = out;
        if (auto read = number(key, value); !read)
            return read;
        if (!(value >= low && value <= high))
            return fail(ErrorCode::ParseError,
                        at(key) + ": must be " + range + ", found " + shownNumber(value));
        out = value;
        return {};
    }
    Result<void> integer(const char* key, int& out) const {
        if (!has(key))
            return {};
        const QJsonValue v = value(key);
        const double d = v.toDouble(0.5);
        if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 1e9)
            return jsonTypeError(at(key), "a whole number", v);
        out = static_cast<int>(d);
        return {};
    }
    Result<void> boolean(const char* key, bool& out) const {
        if (!has(key))
            return {};
        const QJsonValue v = value(key);
        if (!v.isBool())
            return jsonTypeError(at(key), "true or false", v);
        out = v.toBool();
        return {};
    }
    Result<void> text(const char* key, std::string& out) const {
        if (!has(key))
            return {};
        const QJsonValue v = value(key);
        if (!v.isString())
            return jsonTypeError(at(key), "a string", v);
        out = v.toString().toStdString();
        return {};
    }
    // One of the names in `table`.
    template <class Enum, size_t N>
    Result<void> choice(const char* key, const std::array<Named<Enum>, N>& table, Enum& out) const {
        if (!has(key))
            return {};
        return choiceOf(value(key), at(key), table, out);
    }
    Result<QJsonArray> array(const char* key, bool required) const {
        if (!has(key)) {
            if (required)
                return std::unexpected(missing(key).error());
            return QJsonArray{};
        }
        const QJsonValue v = value(key);
        if (!v.isArray())
            return jsonTypeError(at(key), "an array", v);
        return v.toArray();
    }
    Result<Fields> object(const char* key) const {
        if (!has(key))
            return Fields({}, at(key));
        const QJsonValue v = value(key);
        if (!v.isObject())
            return jsonTypeError(at(key), "an object", v);
        return Fields(v.toObject(), at(key));
    }

private:
    QJsonObject m_object;
    std::string m_path;
};

#define INKRIG_TRY(expression)                                      \
    do {                                                            \
        if (auto inkrigTried = (expression); !inkrigTried)          \
            return std::unexpected(std::move(inkrigTried.error())); \
    } while (false)

// A fixed-size array of numbers: [x, y], [x, y, z], [x, y, z, w].
template <int N>
Result<std::array<double, N>> readNumbers(const QJsonValue& value, const std::string& path,
                                          const char* expected) {
    if (!value.isArray() || value.toArray().size() != N)
        return jsonTypeError(path, expected, value);
    const QJsonArray array = value.toArray();
    std::array<double, N> numbers{};
    for (int i = 0; i < N; ++i) {
        if (!array[i].isDouble() || !std::isfinite(array[i].toDouble()))
            return jsonTypeError(jsonIndexPath(path, i), "a number", array[i]);
        numbers[i] = array[i].toDouble();
    }
    return numbers;
}

Result<Stroke> readStroke(const QJsonValue& value, const std::string& path) {
    if (!value.isObject())
        return jsonTypeError(path, "a stroke {\"id\": …, \"points\": […]}", value);
    const Fields fields(value.toObject(), path);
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
    const Fields fields(value.toObject(), path);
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
    const Fields fields(value.toObject(), path);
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
    const Fields fields(value.toObject(), path);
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
        INKRIG_TRY(limits->number("min", edit.limits.minAngle));
        INKRIG_TRY(limits->number("max", edit.limits.maxAngle));
        INKRIG_TRY(limits->number("swing", edit.limits.swing));
        INKRIG_TRY(limits->number("twist", edit.limits.twist));
    }
    return edit;
}

Result<anim::MappedJoint> readMappedJoint(const QJsonValue& value, const std::string& path) {
    if (!value.isObject())
        return jsonTypeError(path, "a mapping entry {\"joint\": …, \"source\": …}", value);
    const Fields fields(value.toObject(), path);
    for (const char* key : {"joint", "source"})
        if (!fields.has(key))
            return std::unexpected(fields.missing(key).error());
    anim::MappedJoint m;
    INKRIG_TRY(fields.text("joint", m.joint));
    INKRIG_TRY(fields.text("source", m.motionJoint));
    INKRIG_TRY(fields.text("end", m.motionEndJoint));
    INKRIG_TRY(fields.boolean("mirrored", m.mirrored));
    INKRIG_TRY(fields.boolean("relative", m.relative));
    if (m.joint.empty())
        return fail(ErrorCode::ParseError, fields.at("joint") + ": must name a joint");
    return m;
}

template <class Item, class Read>
Result<std::vector<Item>> readList(const Fields& fields, const char* key, bool required,
                                   Read read) {
    auto array = fields.array(key, required);
    if (!array)
        return std::unexpected(array.error());
    std::vector<Item> items;
    items.reserve(array->size());
    for (qsizetype i = 0; i < array->size(); ++i) {
        auto item = read((*array)[i], jsonIndexPath(fields.at(key), i));
        if (!item)
            return std::unexpected(item.error());
        items.push_back(std::move(*item));
    }
    return items;
}

Result<anim::MotionMapping> readMapping(const Fields& fields) {
    auto entries = readList<anim::MappedJoint>(fields, "mapping", true, readMappedJoint);
    if (!entries)
        return std::unexpected(entries.error());
    anim::MotionMapping mapping;
    mapping.joints = std::move(*entries);
    auto views = fields.array("views", false);
    if (!views)
        return std::unexpected(views.error());
    std::array<bool, 3> seen{};
    for (qsizetype i = 0; i < views->size(); ++i) {
        const std::string path = jsonIndexPath(fields.at("views"), i);
        if (!(*views)[i].isObject())
            return jsonTypeError(path, "a view {\"group\": …, \"view\": …}", (*views)[i]);
        const Fields entry((*views)[i].toObject(), path);
        for (const char* key : {"group", "view"})
            if (!entry.has(key))
                return std::unexpected(entry.missing(key).error());
        anim::LimbGroup group = anim::LimbGroup::Body;
        anim::SketchView view = anim::SketchView::Auto;
        INKRIG_TRY(entry.choice("group", kLimbGroupNames, group));
        INKRIG_TRY(entry.choice("view", kSketchViews, view));
        if (seen[size_t(group)])
            return fail(ErrorCode::ParseError, path + ": the group \"" +
                                                   std::string(anim::limbGroupName(group)) +
                                                   "\" has a view already");
        seen[size_t(group)] = true;
        mapping.views[group] = view;
    }
    for (size_t i = 0; i < mapping.joints.size(); ++i)
        for (size_t k = 0; k < i; ++k)
            if (mapping.joints[k].joint == mapping.joints[i].joint)
                return fail(ErrorCode::ParseError, jsonIndexPath(fields.at("mapping"), i) +
                                                       ": joint \"" + mapping.joints[i].joint +
                                                       "\" is mapped twice");
    return mapping;
}

Result<MotionSource> readMotion(const Fields& fields, int version) {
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

Result<void> readParameters(const Fields& root, int version, Project& project) {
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
Result<anim::Clip> readFrameAnimation(const Fields& clip) {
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
Result<anim::Clip> readKeyAnimation(const Fields& fields) {
    anim::Clip clip;
    for (const char* key : {"framesPerSecond", "length"})
        if (!fields.has(key))
            return std::unexpected(fields.missing(key).error());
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

Result<int> readVersion(const Fields& root) {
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
long long nextStrokeIdOf(const std::vector<Stroke>& strokes) {
    long long next = 1;
    for (const Stroke& stroke : strokes)
        next = std::max(next, static_cast<long long>(stroke.id) + 1);
    return next;
}

QString fileName(const QString& path) {
    return QFileInfo(path).fileName();
}

}  // namespace

QByteArray writeProject(const Project& project, const QString& recoveryOf) {
    Writer w;
    w.raw("{\n  \"format\": \"inkrig-project\",\n  \"version\": ");
    w.integer(kProjectFormatVersion);
    if (!recoveryOf.isNull()) {
        w.raw(",\n  ");
        w.key("recoveryOf");
        w.string(recoveryOf);
    }
    w.raw(",\n  ");
    w.key("strokes");
    writeList(w, project.strokes, [&](const Stroke& stroke) { writeStroke(w, stroke); });
    w.raw(",\n  ");
    w.key("nextStrokeId");
    w.integer(project.nextStrokeId != 0 ? project.nextStrokeId : nextStrokeIdOf(project.strokes));

    const geometry::InflationParams& i = project.inflation;
    w.raw(",\n  ");
    w.key("inflation");
    w.inlineObject([&] {
        w.field("mode");
        w.name(nameIn(kInflationModes, i.mode));
        w.field("spacing");
        w.number(i.spacing);
        w.field("relativeSpacing");
        w.number(i.relativeSpacing);
        w.field("smoothingPasses");
        w.integer(i.smoothingPasses);
        w.field("rings");
        w.integer(i.rings);
        w.field("amount");
        w.number(i.amount);
        w.field("prune");
        w.boolean(i.prune);
        w.field("fillHoles");
        w.boolean(i.fillHoles);
    });
    const rig::JointParams& j = project.rig.joints;
    w.raw(",\n  ");
    w.key("joints");
    w.inlineObject([&] {
        w.field("sensitivity");
        w.number(j.sensitivity);
        w.field("minPartSize");
        w.number(j.minPartSize);
        w.field("chains");
        w.boolean(j.chains);
        w.field("chainAspect");
        w.number(j.chainAspect);
        w.field("chainSpacing");
        w.number(j.chainSpacing);
        w.field("bendAngle");
        w.number(j.bendAngle);
        w.field("symmetric");
        w.boolean(j.symmetric);
    });
    const rig::JointTypeParams& t = project.rig.types;
    w.raw(",\n  ");
    w.key("jointTypes");
    w.inlineObject([&] {
        w.field("hingeAspect");
        w.number(t.hingeAspect);
        w.field("hingeLimit");
        w.number(t.hingeLimit);
        w.field("chainLimit");
        w.number(t.chainLimit);
        w.field("ballSwing");
        w.number(t.ballSwing);
        w.field("ballTwist");
        w.number(t.ballTwist);
    });
    w.raw(",\n  ");
    w.key("weights");
    w.inlineObject([&] {
        w.field("method");
        w.name(nameIn(kWeightMethods, project.rig.weights.method));
        w.field("blend");
        w.number(project.rig.weights.blend);
    });
    w.raw(",\n  ");
    w.key("jointEdits");
    writeList(w, project.jointEdits, [&](const rig::JointEdit& edit) {
        w.inlineObject([&] {
            w.field("kind");
            w.name(nameIn(kJointEditKinds, edit.kind));
            w.field("at");
            w.numbers({edit.at.x(), edit.at.y()});
            if (edit.kind == rig::JointEditKind::SetType) {
                w.field("type");
                w.name(nameIn(kJointTypes, edit.type));
                w.field("limits");
                w.inlineObject([&] {
                    w.field("min");
                    w.number(edit.limits.minAngle);
                    w.field("max");
                    w.number(edit.limits.maxAngle);
                    w.field("swing");
                    w.number(edit.limits.swing);
                    w.field("twist");
                    w.number(edit.limits.twist);
                });
            }
        });
    });
    w.raw(",\n  ");
    w.key("pieces");
    writeList(w, project.pieceEdits, [&](const rig::PieceEdit& edit) {
        w.inlineObject([&] {
            w.field("piece");
            w.numbers({edit.piece.x(), edit.piece.y()});
            if (edit.free) {
                w.field("free");
                w.boolean(true);
            } else {
                w.field("to");
                w.numbers({edit.to.x(), edit.to.y()});
            }
        });
    });
    w.raw(",\n  ");
    w.key("jointNames");
    writeList(w, project.jointNames, [&](const std::vector<std::string>& names) {
        w.raw("[");
        for (size_t k = 0; k < names.size(); ++k) {
            if (k > 0)
                w.raw(", ");
            w.string(QString::fromStdString(names[k]));
        }
        w.raw("]");
    });
    w.raw(",\n  ");
    w.key("poses");
    writeList(w, project.poses, [&](const rig::Pose& pose) { writePose(w, pose); });
    w.raw(",\n  ");
    w.key("animation");
    if (project.animation.rotations.empty()) {
        w.raw("null");
    } else {
        const anim::Clip& clip = project.animation;
        w.raw("{\n    \"framesPerSecond\": ");
        w.number(clip.framesPerSecond);
        w.raw(", \"length\": ");
        w.number(clip.length);
        w.raw(", \"looping\": ");
        w.boolean(clip.looping);
        w.raw(",\n    \"tracks\": [\n");
        for (size_t j = 0; j < clip.rotations.size(); ++j) {
            w.raw("      [");
            const auto& keys = clip.rotations[j].keys();
            for (size_t k = 0; k < keys.size(); ++k) {
                if (k > 0)
                    w.raw(", ");
                const Eigen::Quaterniond& q = keys[k].value;
                w.numbersThen({keys[k].time, q.x(), q.y(), q.z(), q.w()},
                              nameIn(kInterpolations, keys[k].interpolation));
            }
            w.raw(j + 1 < clip.rotations.size() ? "],\n" : "]\n");
        }
        w.raw("    ],\n    \"root\": [");
        const auto& root = clip.rootTranslation.keys();
        for (size_t k = 0; k < root.size(); ++k) {
            if (k > 0)
                w.raw(", ");
            const Eigen::Vector3d& p = root[k].value;
            w.numbersThen({root[k].time, p.x(), p.y(), p.z()},
                          nameIn(kInterpolations, root[k].interpolation));
        }
        w.raw("]\n  }");
    }
    w.raw(",\n  ");
    w.key("motion");
    if (project.motion.empty()) {
        w.raw("null");
    } else {
        const MotionSource& motion = project.motion;
        w.raw("{\n    \"clip\": ");
        w.string(QString::fromStdString(motion.clipPath));
        w.raw(", \"plane\": ");
        w.name(nameIn(kRetargetPlanes, motion.params.plane));
        w.raw(", \"view\": ");
        w.name(nameIn(kSketchViews, motion.params.view));
        w.raw(", \"moveRoot\": ");
        w.boolean(motion.params.moveRoot);
        w.raw(", \"flatThreshold\": ");
        w.number(motion.params.flatThreshold);
        w.raw(", \"respectGuessedLimits\": ");
        w.boolean(motion.params.respectGuessedLimits);
        w.raw(", \"layerLimbs\": ");
        w.boolean(motion.params.layerLimbs);
        w.raw(", \"plantFeet\": ");
        w.boolean(motion.params.plantFeet);
        w.raw(",\n    \"views\": ");
        writeGroupViews(w, motion.mapping.views);
        w.raw(",\n    \"mapping\": ");
        writeMappingEntries(w, motion.mapping, "      ");
        w.raw("\n  }");
    }
    w.raw("\n}\n");
    return w.take();
}

QByteArray writeMotionMapping(const anim::MotionMapping& mapping) {
    Writer w;
    w.raw("{\n  \"format\": \"inkrig-mapping\",\n  \"version\": ");
    w.integer(kMappingFormatVersion);
    w.raw(",\n  \"views\": ");
    writeGroupViews(w, mapping.views);
    w.raw(",\n  \"mapping\": ");
    writeMappingEntries(w, mapping, "    ");
    w.raw("\n}\n");
    return w.take();
}

Result<anim::MotionMapping> readMotionMapping(const QByteArray& data) {
    if (data.trimmed().isEmpty())
        return fail(ErrorCode::EmptyInput, "the mapping file is empty");
    auto parsed = io::parseJson(data);
    if (!parsed)
        return std::unexpected(parsed.error());
    if (!parsed->isObject() || parsed->object().value("format") != QLatin1String("inkrig-mapping"))
        return fail(ErrorCode::ParseError,
                    "this is not an Inkrig mapping (expected {\"format\": \"inkrig-mapping\", …})");
    const Fields root(parsed->object(), "");
    int version = 0;
    INKRIG_TRY(root.integer("version", version));
    if (version > kMappingFormatVersion)
        return fail(ErrorCode::NewerVersion, "the mapping was written by a newer Inkrig (version " +
                                                 std::to_string(version) +
                                                 "); this one reads versions up to " +
                                                 std::to_string(kMappingFormatVersion));
    return readMapping(root);
}

Result<ProjectFile> readProject(const QByteArray& data) {
    if (data.trimmed().isEmpty())
        return fail(ErrorCode::EmptyInput, "the project file is empty");
    auto parsed = io::parseJson(data);
    if (!parsed)
        return std::unexpected(parsed.error());
    if (!parsed->isObject())
        return fail(ErrorCode::ParseError,
                    "this is not an Inkrig project (expected a JSON object at the top level)");
    const Fields root(parsed->object(), "");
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
                        ? readFrameAnimation(Fields(animation.toObject(), "animation"))
                        : readKeyAnimation(Fields(animation.toObject(), "animation"));
        if (!clip)
            return std::unexpected(clip.error());
        project.animation = std::move(*clip);
    }
    const QJsonValue motion = root.value("motion");
    if (!motion.isNull() && !motion.isUndefined()) {
        if (!motion.isObject())
            return jsonTypeError("motion", "an object or null", motion);
        auto source = readMotion(Fields(motion.toObject(), "motion"), file.version);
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

namespace {

// A file's bytes parsed by `read`; every message starts with the file's name.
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

}  // namespace

Result<ProjectFile> loadProjectFile(const QString& path) {
    return loadNamedFile(path, readProject);
}

Result<anim::MotionMapping> loadMotionMappingFile(const QString& path) {
    return loadNamedFile(path, readMotionMapping);
}

Result<void> saveMotionMappingFile(const anim::MotionMapping& mapping, const QString& path) {
    return io::writeFileAtomically(path, writeMotionMapping(mapping), {.verb = "save"});
}

}  // namespace inkrig::document
