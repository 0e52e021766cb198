#include "inkrig/io/json_writer.h"

#include <QJsonArray>
#include <QJsonDocument>

#include "inkrig/io/json_values.h"

namespace inkrig::io {

void JsonWriter::number(double value) {
    appendJsonNumber(m_out, value);
}

void JsonWriter::string(const QString& text) {
    // QJsonDocument does the escaping; strip the brackets of the one-element array.
    const QByteArray json = QJsonDocument(QJsonArray{text}).toJson(QJsonDocument::Compact);
    m_out += json.mid(1, json.size() - 2);
}

void JsonWriter::name(const char* text) {
    m_out += '"';
    m_out += text;
    m_out += '"';
}

void JsonWriter::key(const char* name) {
    m_out += '"';
    m_out += name;
    m_out += "\": ";
}

void JsonWriter::numbers(std::initializer_list<double> values) {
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

void JsonWriter::numbersThen(std::initializer_list<double> values, const char* text) {
    m_out += '[';
    for (double value : values) {
        number(value);
        m_out += ", ";
    }
    name(text);
    m_out += ']';
}

void JsonWriter::field(const char* name) {
    if (!m_first)
        m_out += ", ";
    m_first = false;
    key(name);
}

}  // namespace inkrig::io
