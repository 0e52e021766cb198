#include "inkrig/io/write_outline_json.h"

#include <charconv>
#include <cmath>

#include "inkrig/io/read_outline_json.h"

namespace inkrig::io {
namespace {

// std::to_chars gives the shortest text that parses back to the same double.
void appendNumber(QByteArray& out, double value) {
    if (!std::isfinite(value)) {
        out += "null";
        return;
    }
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr - buffer);
}

void appendPoints(QByteArray& out, const geometry::Outline& outline) {
    const bool withPressure =
        !outline.pressure.empty() && outline.pressure.size() == outline.points.size();
    out += '[';
    for (size_t i = 0; i < outline.points.size(); ++i) {
        if (i > 0)
            out += ", ";
        out += '[';
        appendNumber(out, outline.points[i].x());
        out += ", ";
        appendNumber(out, outline.points[i].y());
        if (withPressure) {
            out += ", ";
            appendNumber(out, outline.pressure[i]);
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
