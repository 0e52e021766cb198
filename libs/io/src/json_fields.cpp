#include "inkrig/io/json_fields.h"

#include <cmath>

namespace inkrig::io {

std::string shownNumber(double value) {
    return QString::number(value, 'g', 10).toStdString();
}

JsonFields::JsonFields(QJsonObject object, std::string path, std::string whole)
    : m_object(std::move(object)), m_path(std::move(path)), m_whole(std::move(whole)) {}

std::string JsonFields::at(const char* key) const {
    return m_path.empty() ? key : m_path + "." + key;
}

Result<void> JsonFields::missing(const char* key) const {
    return fail(ErrorCode::ParseError,
                (m_path.empty() ? m_whole : m_path) + " has no \"" + key + "\"");
}

Result<void> JsonFields::require(std::initializer_list<const char*> keys) const {
    for (const char* key : keys)
        if (!has(key))
            return missing(key);
    return {};
}

Result<void> JsonFields::number(const char* key, double& out) const {
    if (!has(key))
        return {};
    const QJsonValue v = value(key);
    if (!v.isDouble() || !std::isfinite(v.toDouble()))
        return jsonTypeError(at(key), "a number", v);
    out = v.toDouble();
    return {};
}

Result<void> JsonFields::numberWithin(const char* key, double& out, double low, double high,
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

Result<void> JsonFields::integer(const char* key, int& out) const {
    if (!has(key))
        return {};
    const QJsonValue v = value(key);
    const double d = v.toDouble(0.5);
    if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 1e9)
        return jsonTypeError(at(key), "a whole number", v);
    out = static_cast<int>(d);
    return {};
}

Result<void> JsonFields::boolean(const char* key, bool& out) const {
    if (!has(key))
        return {};
    const QJsonValue v = value(key);
    if (!v.isBool())
        return jsonTypeError(at(key), "true or false", v);
    out = v.toBool();
    return {};
}

Result<void> JsonFields::text(const char* key, std::string& out) const {
    if (!has(key))
        return {};
    const QJsonValue v = value(key);
    if (!v.isString())
        return jsonTypeError(at(key), "a string", v);
    out = v.toString().toStdString();
    return {};
}

Result<QJsonArray> JsonFields::array(const char* key, bool required) const {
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

Result<JsonFields> JsonFields::object(const char* key) const {
    if (!has(key))
        return JsonFields({}, at(key), m_whole);
    const QJsonValue v = value(key);
    if (!v.isObject())
        return jsonTypeError(at(key), "an object", v);
    return JsonFields(v.toObject(), at(key), m_whole);
}

}  // namespace inkrig::io
