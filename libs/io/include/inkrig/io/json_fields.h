#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include "inkrig/base/error.h"
#include "inkrig/io/json_values.h"

// Reading our own JSON files (projects, mappings) field by field, each message naming the
// place in the file ("strokes[2].id: must be 1 or more") and what was found there.
namespace inkrig::io {

/// One name of a file's vocabulary: an enum value and the word a file says for it. A format
/// keeps one table of these per enum, read and written from the same pairs, so that
/// reordering an enum never changes what a file means.
template <class Enum>
struct Named {
    Enum value;
    const char* name;
};
// Spelled out for compilers without deduction for aggregates (clang before 17).
template <class Enum>
Named(Enum, const char*) -> Named<Enum>;

/// The name of `value` in `table` (the table's first name when it has none).
template <class Enum, size_t N>
const char* nameIn(const std::array<Named<Enum>, N>& table, Enum value) {
    for (const Named<Enum>& entry : table)
        if (entry.value == value)
            return entry.name;
    return table.front().name;
}

/// `value` as one of the names in `table`, or a ParseError at `path` naming them.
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

/// A number as a message shows it ("1e-300", "30").
std::string shownNumber(double value);

/// The fields of one JSON object, read with their place in the file for messages. A field that
/// is missing leaves its output as it was (the default); one of the wrong kind is an error.
class JsonFields {
public:
    /// `path`: where the object is ("" for the top level); `whole`: what the top level is
    /// called in messages ("the project").
    JsonFields(QJsonObject object, std::string path, std::string whole = "the file");

    std::string at(const char* key) const;  ///< the key's place: "path.key"
    bool has(const char* key) const { return m_object.contains(key); }
    QJsonValue value(const char* key) const { return m_object.value(key); }

    /// ParseError "<place> has no \"key\"".
    Result<void> missing(const char* key) const;
    /// missing() for the first of `keys` the object lacks; nothing when it has them all.
    Result<void> require(std::initializer_list<const char*> keys) const;
    /// A finite number.
    Result<void> number(const char* key, double& out) const;
    /// A number from `low` to `high`, `range` saying so in words ("from 0 to 180°").
    Result<void> numberWithin(const char* key, double& out, double low, double high,
                              const char* range) const;
    /// A whole number of at most 10^9 in size.
    Result<void> integer(const char* key, int& out) const;
    Result<void> boolean(const char* key, bool& out) const;
    Result<void> text(const char* key, std::string& out) const;
    /// One of the names in `table`.
    template <class Enum, size_t N>
    Result<void> choice(const char* key, const std::array<Named<Enum>, N>& table, Enum& out) const {
        if (!has(key))
            return {};
        return choiceOf(value(key), at(key), table, out);
    }
    /// An array (empty when missing and not `required`).
    Result<QJsonArray> array(const char* key, bool required) const;
    /// An object (empty when missing).
    Result<JsonFields> object(const char* key) const;

private:
    QJsonObject m_object;
    std::string m_path, m_whole;
};

/// A fixed-size array of finite numbers: [x, y], [x, y, z], [x, y, z, w].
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

/// The array under `key`, each item read by `read(value, its place)`.
template <class Item, class Read>
Result<std::vector<Item>> readList(const JsonFields& fields, const char* key, bool required,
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

}  // namespace inkrig::io
