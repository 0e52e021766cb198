#include "inkrig/document/project_file.h"

#include "file_vocabulary.h"
#include "inkrig/io/json_values.h"
#include "inkrig/io/write_file_atomically.h"

namespace inkrig::document {
namespace detail {

using io::JsonFields;
using io::jsonIndexPath;
using io::jsonTypeError;
using io::JsonWriter;
using io::readList;

void writeMappingEntries(JsonWriter& w, const anim::MotionMapping& mapping, const char* indent) {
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
            w.booleanField("mirrored", m.mirrored);
            w.booleanField("relative", m.relative);
        });
        w.raw(i + 1 < mapping.joints.size() ? ",\n" : "\n");
    }
    w.raw(indent + 2);  // the closing bracket one level out
    w.raw("]");
}

// The mapping's per-group views: [{"group": "body", "view": "auto"}, …], every group.
void writeGroupViews(JsonWriter& w, const anim::GroupViews& views) {
    w.raw("[");
    for (anim::LimbGroup group : anim::kLimbGroups) {
        if (group != anim::LimbGroup::Body)
            w.raw(", ");
        w.inlineObject([&] {
            w.nameField("group", nameIn(kLimbGroupNames, group));
            w.nameField("view", nameIn(kSketchViews, views[group]));
        });
    }
    w.raw("]");
}

void writeLegRoles(JsonWriter& w, const std::vector<anim::LegRoleEdit>& roles) {
    w.raw("[");
    for (size_t i = 0; i < roles.size(); ++i) {
        if (i > 0)
            w.raw(", ");
        w.inlineObject([&] {
            w.field("joint");
            w.string(QString::fromStdString(roles[i].joint));
            w.nameField("role", nameIn(kLegRoleNames, roles[i].role));
        });
    }
    w.raw("]");
}

namespace {

// The first entry of `entries` (at `path`) whose joint an earlier one names already.
template <class Entry>
Result<void> noJointTwice(const std::vector<Entry>& entries, const std::string& path,
                          const char* what) {
    for (size_t i = 0; i < entries.size(); ++i)
        for (size_t k = 0; k < i; ++k)
            if (entries[k].joint == entries[i].joint)
                return fail(ErrorCode::ParseError, jsonIndexPath(path, qsizetype(i)) +
                                                       ": joint \"" + entries[i].joint + "\" " +
                                                       what);
    return {};
}

Result<anim::LegRoleEdit> readLegRole(const QJsonValue& value, const std::string& path) {
    if (!value.isObject())
        return jsonTypeError(path, "a leg's role {\"joint\": …, \"role\": …}", value);
    const JsonFields fields(value.toObject(), path);
    INKRIG_TRY(fields.require({"joint", "role"}));
    anim::LegRoleEdit role;
    INKRIG_TRY(fields.text("joint", role.joint));
    INKRIG_TRY(fields.choice("role", kLegRoleNames, role.role));
    if (role.joint.empty())
        return fail(ErrorCode::ParseError, fields.at("joint") + ": must name a joint");
    return role;
}

Result<anim::MappedJoint> readMappedJoint(const QJsonValue& value, const std::string& path) {
    if (!value.isObject())
        return jsonTypeError(path, "a mapping entry {\"joint\": …, \"source\": …}", value);
    const JsonFields fields(value.toObject(), path);
    INKRIG_TRY(fields.require({"joint", "source"}));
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

}  // namespace

Result<anim::MotionMapping> readMapping(const JsonFields& fields) {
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
        const JsonFields entry((*views)[i].toObject(), path);
        INKRIG_TRY(entry.require({"group", "view"}));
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
    INKRIG_TRY(noJointTwice(mapping.joints, fields.at("mapping"), "is mapped twice"));
    auto roles = readList<anim::LegRoleEdit>(fields, "legRoles", false, readLegRole);
    if (!roles)
        return std::unexpected(roles.error());
    mapping.legRoles = std::move(*roles);
    INKRIG_TRY(noJointTwice(mapping.legRoles, fields.at("legRoles"), "has a role already"));
    return mapping;
}

}  // namespace detail

using namespace detail;

QByteArray writeMotionMapping(const anim::MotionMapping& mapping) {
    JsonWriter w;
    w.raw("{\n  \"format\": \"inkrig-mapping\",\n  \"version\": ");
    w.integer(kMappingFormatVersion);
    w.raw(",\n  \"views\": ");
    writeGroupViews(w, mapping.views);
    w.raw(",\n  \"legRoles\": ");
    writeLegRoles(w, mapping.legRoles);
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
    const JsonFields root(parsed->object(), "", "the mapping");
    int version = 0;
    INKRIG_TRY(root.integer("version", version));
    if (version > kMappingFormatVersion)
        return fail(ErrorCode::NewerVersion, "the mapping was written by a newer Inkrig (version " +
                                                 std::to_string(version) +
                                                 "); this one reads versions up to " +
                                                 std::to_string(kMappingFormatVersion));
    return readMapping(root);
}

Result<anim::MotionMapping> loadMotionMappingFile(const QString& path) {
    return loadNamedFile(path, readMotionMapping);
}

Result<void> saveMotionMappingFile(const anim::MotionMapping& mapping, const QString& path) {
    return io::writeFileAtomically(path, writeMotionMapping(mapping), {.verb = "save"});
}

}  // namespace inkrig::document
