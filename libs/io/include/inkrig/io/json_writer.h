#pragma once

#include <initializer_list>

#include <QByteArray>
#include <QString>

#include <Eigen/Geometry>

// Writing our own JSON files (projects, mappings): the layout is ours (one stroke a line, an
// entry a line) and every number is the shortest text that reads back to the same double.
namespace inkrig::io {

class JsonWriter {
public:
    QByteArray take() { return std::move(m_out); }

    void raw(const char* text) { m_out += text; }
    void number(double value);  ///< appendJsonNumber()
    void integer(long long value) { m_out += QByteArray::number(value); }
    void boolean(bool value) { m_out += value ? "true" : "false"; }
    /// A string, escaped as JSON needs.
    void string(const QString& text);
    /// A fixed name of ours ("smooth", "3d"), which needs no escaping.
    void name(const char* text);
    /// "name":
    void key(const char* name);
    /// [a, b, …]
    void numbers(std::initializer_list<double> values);
    /// [x, y, z, w]
    void quaternion(const Eigen::Quaterniond& q) { numbers({q.x(), q.y(), q.z(), q.w()}); }
    /// [a, b, …, "name"]: an animation key.
    void numbersThen(std::initializer_list<double> values, const char* text);

    /// An object on one line, {"a": 1, "b": 2}: `body` writes its fields with field().
    template <class Body>
    void inlineObject(Body&& body) {
        m_out += '{';
        m_first = true;
        body();
        m_out += '}';
    }
    /// The next field of an inline object: its separator and its key.
    void field(const char* name);
    /// A field and its value, in one call.
    void numberField(const char* name, double value) {
        field(name);
        number(value);
    }
    void integerField(const char* name, long long value) {
        field(name);
        integer(value);
    }
    void booleanField(const char* name, bool value) {
        field(name);
        boolean(value);
    }
    void nameField(const char* name, const char* text) {
        field(name);
        this->name(text);
    }

private:
    QByteArray m_out;
    bool m_first = true;
};

}  // namespace inkrig::io
