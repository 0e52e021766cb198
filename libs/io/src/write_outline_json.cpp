#include "inkrig/io/write_outline_json.h"

#include "inkrig/io/json_values.h"
#include "inkrig/io/read_outline_json.h"

namespace inkrig::io {
namespace {

void appendPoints(QByteArray& out, const geometry::Outline& outline) {
    const bool withPressure =
        !outline.pressure.empty() && outline.pressure.size() == outline.points.size();
    out += '[';
    for (size_t i = 0; i < outline.points.size(); ++i) {
        if (i > 0)
            out += ", ";
        out += '[';
        appendJsonNumber(out, outline.points[i].x());
        out += ", ";
        appendJsonNumber(out, outline.points[i].y());
        if (withPressure) {
            out += ", ";
            appendJsonNumber(out, outline.pressure[i]);
        }
        out += ']';
    }
    out += ']';
}

}  // namespace

QByteArray writeOutlineJson(std::span<const geometry::Outline> outlines) {
    QByteArray out;
    out += "{\n  \"version\": " + QByteArray::number(kOutlineJsonVersion) + ",\n";
    out += "  \"outlines\": [";
    for (size_t i = 0; i < outlines.size(); ++i) {
        out += i == 0 ? "\n    " : ",\n    ";
        if (outlines[i].hole) {
            out += "{\"hole\": true, \"points\": ";
            appendPoints(out, outlines[i]);
            out += '}';
        } else {
            appendPoints(out, outlines[i]);
        }
    }
    out += outlines.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

}  // namespace inkrig::io
