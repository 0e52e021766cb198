#pragma once

#include <expected>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace inkrig {

/// What went wrong, as a stable code a caller (or a test) can branch on.
enum class ErrorCode {
    // Outlines and strokes
    EmptyInput,        ///< nothing to work on: no outline, no points
    TooFewPoints,      ///< an outline has fewer than 3 distinct points
    ZeroArea,          ///< an outline encloses no area (all points on a line)
    SelfIntersection,  ///< an outline crosses itself
    OutlineTooThin,    ///< a part is narrower than the sample spacing
    TooLarge,          ///< more outlines, points or shapes than a drawing is allowed
    // Files
    FileNotFound,
    FileUnreadable,     ///< exists but cannot be read (permissions, I/O error)
    UnsupportedFormat,  ///< the file type is not one we read or write
    ParseError,         ///< the file's content is malformed
    NewerVersion,       ///< the file was written by a newer version of Inkrig
    NoForeground,       ///< an image or drawing has no figure in it
    WriteFailed,        ///< an output file could not be written
    // Pipeline
    InvalidParameter,     ///< a parameter is out of its documented range
    TriangulationFailed,  ///< the constrained triangulation could not be built
    SurfaceFailed,        ///< the surface could not be built (a bug if it ever happens)
    // Editing
    InvalidEdit,  ///< an edit does not apply: no joint there, the root cannot be removed, …
};

/// Stable, lower-case name of a code ("self-intersection"), for logs and the command line.
constexpr std::string_view errorCodeName(ErrorCode code) {
    switch (code) {
        case ErrorCode::EmptyInput:
            return "empty-input";
        case ErrorCode::TooFewPoints:
            return "too-few-points";
        case ErrorCode::ZeroArea:
            return "zero-area";
        case ErrorCode::SelfIntersection:
            return "self-intersection";
        case ErrorCode::OutlineTooThin:
            return "outline-too-thin";
        case ErrorCode::TooLarge:
            return "too-large";
        case ErrorCode::FileNotFound:
            return "file-not-found";
        case ErrorCode::FileUnreadable:
            return "file-unreadable";
        case ErrorCode::UnsupportedFormat:
            return "unsupported-format";
        case ErrorCode::ParseError:
            return "parse-error";
        case ErrorCode::NewerVersion:
            return "newer-version";
        case ErrorCode::NoForeground:
            return "no-foreground";
        case ErrorCode::WriteFailed:
            return "write-failed";
        case ErrorCode::InvalidParameter:
            return "invalid-parameter";
        case ErrorCode::TriangulationFailed:
            return "triangulation-failed";
        case ErrorCode::SurfaceFailed:
            return "surface-failed";
        case ErrorCode::InvalidEdit:
            return "invalid-edit";
    }
    return "unknown";
}

/// A failure a user can act on: a code and a message naming the place and the cause
/// ("outline 1 crosses itself near (120.0, 48.5)").
struct Error {
    ErrorCode code;
    std::string message;
};

/// The result of every core function that can fail on bad input.
template <class T>
using Result = std::expected<T, Error>;

/// Shorthand for returning a failure: `return fail(ErrorCode::ZeroArea, "...")`.
inline std::unexpected<Error> fail(ErrorCode code, std::string message) {
    return std::unexpected<Error>(Error{code, std::move(message)});
}

/// Something the user should know that did not stop the work.
enum class WarningCode {
    HolesFilled,      ///< inner outlines were filled in
    SpecksDropped,    ///< tiny separate pieces of an image were ignored
    OutlinesMerged,   ///< overlapping outlines were united into one shape
    SpacingReduced,   ///< the automatic sample spacing was refined for a thin part
    DuplicatePoints,  ///< repeated points were removed from an outline
    LinkedFileIgnored,  ///< an SVG element referring to another file was left out, never read
};

struct Warning {
    WarningCode code;
    std::string message;
};

using Warnings = std::vector<Warning>;

}  // namespace inkrig
