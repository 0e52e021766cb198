#include "inkrig/bvh/read_bvh.h"

#include "half_angle_sin_cos.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <unordered_set>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace inkrig::bvh {

using anim::kMaxClipFrames;
using anim::kMaxFramesPerSecond;
using anim::kMaxMotionCoordinate;
using anim::kMinFramesPerSecond;
using anim::MotionClip;
using anim::MotionJoint;
using plugins::MotionImport;

namespace {

// One channel of one joint: which joint, what it drives.
enum class ChannelKind : unsigned char {
    PositionX,
    PositionY,
    PositionZ,
    RotationX,
    RotationY,
    RotationZ
};

struct Channel {
    int joint;
    ChannelKind kind;
};

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\f' || c == '\v';
}
bool isSpace(char c) {
    return isBlank(c) || c == '\n' || c == '\r';
}

std::string quoted(std::string_view token) {
    if (token.empty())
        return "the end of the file";
    constexpr size_t kShown = 40;
    std::string text(1, '"');
    text.append(token.substr(0, kShown));
    if (token.size() > kShown)
        text.append("…");
    text.push_back('"');
    return text;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return (x | 0x20) == (y | 0x20);
           });
}

// Powers of ten that are exact doubles.
constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Parses one number at `p`: the token must end at whitespace or the end of the text.
// Returns the end of the number, or nullptr when the token is not a number.
//
// Plain decimals ("-12.345678") with at most 19 digits, a value of at most 2^53 without the
// point and at most 22 decimals take an exact shortcut: m / 10^k with both exact doubles is one
// correctly rounded IEEE division, so it is the double std::from_chars gives (Clinger's fast
// path), at a third of its cost. Everything else (exponents, long mantissas, inf, nan) goes
// to std::from_chars.
// Reads the run of decimal digits at `p` into `mantissa` (mantissa · 10^n + the digits),
// adding the run's length to `digits`. Eight bytes at a time where the text allows: find the
// first byte that is not a digit, then combine the digits before it with three multiplies.
[[gnu::always_inline]] inline const char* readDigits(const char* p, const char* end,
                                                     uint64_t& mantissa, int& digits) {
    static constexpr uint64_t kPowers[] = {1,      10,      100,      1000,     10000,
                                           100000, 1000000, 10000000, 100000000};
    while (end - p >= 8) {
        uint64_t chunk;
        std::memcpy(&chunk, p, 8);
        chunk ^= 0x3030303030303030u;  // '0'..'9' become 0..9, every other byte 10 or more
        const uint64_t nonDigit = ((chunk + 0x7676767676767676u) | chunk) & 0x8080808080808080u;
        const int count = nonDigit ? std::countr_zero(nonDigit) >> 3 : 8;
        if (count == 0)
            return p;
        uint64_t value = chunk << (8 * (8 - count));  // drop the bytes after the digits
        value = ((value & 0x0F0F0F0F0F0F0F0Fu) * 2561) >> 8;
        value = ((value & 0x00FF00FF00FF00FFu) * 6553601) >> 16;
        value = ((value & 0x0000FFFF0000FFFFu) * 42949672960001u) >> 32;
        mantissa = mantissa * kPowers[count] + value;  // wraps past 19 digits: rejected then
        digits += count;
        p += count;
        if (count < 8)
            return p;
    }
    while (p != end && unsigned(*p - '0') < 10u) {
        mantissa = mantissa * 10 + unsigned(*p - '0');
        ++p;
        ++digits;
    }
    return p;
}

// Parses one number at `p`: the token must end at whitespace or the end of the text.
// Returns the end of the number, or nullptr when the token is not a number.
//
// Plain decimals ("-12.345678") with at most 19 digits, a value of at most 2^53 without the
// point and at most 22 decimals take an exact shortcut: m / 10^k with both exact doubles is one
// correctly rounded IEEE division, so it is the double std::from_chars gives (Clinger's fast
// path), at a fraction of its cost. Everything else (exponents, long mantissas, inf, nan)
// goes to std::from_chars.
[[gnu::always_inline]] inline const char* parseNumber(const char* p, const char* end,
                                                      double& value) {
    const char* q = p;
    const bool negative = q != end && *q == '-';
    if (q != end && (*q == '-' || *q == '+'))
        ++q;
    uint64_t mantissa = 0;
    int digits = 0;
    q = readDigits(q, end, mantissa, digits);
    int decimals = 0;
    if (q != end && *q == '.') {
        ++q;
        const int before = digits;
        q = readDigits(q, end, mantissa, digits);
        decimals = digits - before;
    }
    if (digits > 0 && digits <= 19 && mantissa <= (uint64_t(1) << 53) && decimals <= 22 &&
        (q == end || isSpace(*q))) {
        const double magnitude = double(mantissa) / kPowersOfTen[decimals];
        value = negative ? -magnitude : magnitude;
        return q;
    }
    const char* start = p;
    if (p != end && *p == '+')
        ++p;
    auto [next, error] = std::from_chars(p, end, value);
    if (error != std::errc() || (next != end && !isSpace(*next)) || (start != p && *p == '-'))
        return nullptr;
    return next;
}

// Header parsing: whitespace-separated tokens with line numbers; braces are tokens of their own.
class Tokens {
public:
    explicit Tokens(std::string_view text) : m_text(text) {}

    // The next token (empty at the end of the text); m_tokenLine is its line (at the end of the
    // text, the line of the last token: errors there name a line the user can see).
    std::string_view next() {
        skipSpace();
        if (m_pos >= m_text.size())
            return {};
        m_tokenLine = m_line;
        const size_t start = m_pos;
        if (m_pos < m_text.size() && (m_text[m_pos] == '{' || m_text[m_pos] == '}'))
            return m_text.substr(m_pos++, 1);
        while (m_pos < m_text.size() && !isSpace(m_text[m_pos]) && m_text[m_pos] != '{' &&
               m_text[m_pos] != '}')
            ++m_pos;
        return m_text.substr(start, m_pos - start);
    }

    // The next token if it is on the current line (empty otherwise, nothing consumed).
    std::string_view nextOnLine() {
        size_t pos = m_pos;
        while (pos < m_text.size() && isBlank(m_text[pos]))
            ++pos;
        if (pos >= m_text.size() || m_text[pos] == '\n' || m_text[pos] == '\r')
            return {};
        return next();
    }

    // The rest of the current line up to a '{' (not consumed), without surrounding blanks.
    std::string_view restOfLine() {
        while (m_pos < m_text.size() && isBlank(m_text[m_pos]))
            ++m_pos;
        m_tokenLine = m_line;
        const size_t start = m_pos;
        while (m_pos < m_text.size() && m_text[m_pos] != '\n' && m_text[m_pos] != '\r' &&
               m_text[m_pos] != '{')
            ++m_pos;
        size_t stop = m_pos;
        while (stop > start && isBlank(m_text[stop - 1]))
            --stop;
        return m_text.substr(start, stop - start);
    }

    // Moves past the rest of the current line and its line break.
    void skipLine() {
        while (m_pos < m_text.size() && m_text[m_pos] != '\n' && m_text[m_pos] != '\r')
            ++m_pos;
        skipLineBreak();
    }

    int tokenLine() const { return m_tokenLine; }
    int line() const { return m_line; }
    size_t position() const { return m_pos; }

private:
    void skipLineBreak() {
        if (m_pos >= m_text.size())
            return;
        if (m_text[m_pos] == '\r') {
            ++m_pos;
            if (m_pos < m_text.size() && m_text[m_pos] == '\n')
                ++m_pos;
            ++m_line;
        } else if (m_text[m_pos] == '\n') {
            ++m_pos;
            ++m_line;
        }
    }

    void skipSpace() {
        while (m_pos < m_text.size() && isSpace(m_text[m_pos])) {
            if (m_text[m_pos] == '\n' || m_text[m_pos] == '\r')
                skipLineBreak();
            else
                ++m_pos;
        }
    }

    std::string_view m_text;
    size_t m_pos = 0;
    int m_line = 1;
    int m_tokenLine = 1;
};

std::unexpected<Error> parseError(int line, const std::string& message) {
    return fail(ErrorCode::ParseError, "line " + std::to_string(line) + ": " + message);
}

// What readHierarchy() gives the motion reader.
struct Hierarchy {
    std::vector<MotionJoint> joints;
    std::vector<Channel> channels;  // in the order their values appear on a motion row
};

Result<double> readNumber(Tokens& tokens, std::string_view what) {
    const std::string_view token = tokens.next();
    double value = 0.0;
    if (token.empty() || !parseNumber(token.data(), token.data() + token.size(), value))
        return parseError(tokens.tokenLine(),
                          "expected " + std::string(what) + ", found " + quoted(token));
    if (!std::isfinite(value))
        return parseError(tokens.tokenLine(),
                          std::string(what) + " is not finite: " + quoted(token));
    return value;
}

std::optional<ChannelKind> channelKind(std::string_view name) {
    static constexpr std::string_view kNames[] = {"Xposition", "Yposition", "Zposition",
                                                  "Xrotation", "Yrotation", "Zrotation"};
    for (size_t i = 0; i < 6; ++i)
        if (equalsIgnoringCase(name, kNames[i]))
            return ChannelKind(i);
    return std::nullopt;
}

Result<Hierarchy> readHierarchy(Tokens& tokens, std::vector<std::string>& warnings) {
    Hierarchy result;
    std::string_view token = tokens.next();
    if (token.empty())
        return fail(ErrorCode::ParseError, "the file is empty");
    if (token != "HIERARCHY")
        return parseError(tokens.tokenLine(),
                          "expected HIERARCHY at the start of a BVH file, found " + quoted(token));
    token = tokens.next();
    if (token != "ROOT")
        return parseError(tokens.tokenLine(),
                          "expected ROOT after HIERARCHY, found " + quoted(token));

    std::unordered_set<std::string> names;
    struct Open {
        int joint;
        int line;
        unsigned char positionAxes = 0;  // bit per axis with a position channel
    };
    std::vector<Open> open;

    // Reads "<name>" and "{" after ROOT or JOINT and opens the joint.
    auto openJoint = [&](std::string_view keyword, int parent) -> Result<void> {
        const std::string_view name = tokens.restOfLine();
        const int line = tokens.tokenLine();
        if (name.empty())
            return parseError(line, "expected a joint name after " + std::string(keyword));
        if (!names.insert(std::string(name)).second)
            return parseError(line, "joint name \"" + std::string(name) + "\" is used twice");
        if (tokens.next() != "{")
            return parseError(tokens.tokenLine(),
                              "expected '{' after joint name \"" + std::string(name) + "\"");
        MotionJoint joint;
        joint.name = std::string(name);
        joint.parent = parent;
        result.joints.push_back(std::move(joint));
        open.push_back({int(result.joints.size()) - 1, line});
        return {};
    };
    if (auto opened = openJoint("ROOT", -1); !opened)
        return std::unexpected(opened.error());

    while (!open.empty()) {
        token = tokens.next();
        const int line = tokens.tokenLine();
        Open& current = open.back();
        MotionJoint& joint = result.joints[size_t(current.joint)];
        if (token.empty()) {
            return parseError(line, "the file ends inside the hierarchy: expected '}' closing \"" +
                                        joint.name + "\" (opened on line " +
                                        std::to_string(current.line) + ")");
        } else if (token == "OFFSET") {
            for (int axis = 0; axis < 3; ++axis) {
                auto value = readNumber(tokens, "3 numbers after OFFSET");
                if (!value)
                    return std::unexpected(value.error());
                if (!(std::abs(*value) <= kMaxMotionCoordinate)) {
                    char shown[32];
                    std::snprintf(shown, sizeof shown, "%g", *value);
                    return parseError(tokens.tokenLine(), "OFFSET of \"" + joint.name + "\": " +
                                                              shown + " is beyond ±10^7 file units");
                }
                joint.offset[axis] = *value;
            }
        } else if (token == "CHANNELS") {
            if (joint.endSite)
                return parseError(line, "an End Site has no CHANNELS");
            const std::string_view countToken = tokens.nextOnLine();
            int count = -1;
            auto [next, error] =
                std::from_chars(countToken.data(), countToken.data() + countToken.size(), count);
            if (countToken.empty() || error != std::errc() ||
                next != countToken.data() + countToken.size() || count < 0 || count > 6)
                return parseError(line,
                                  "expected a channel count from 0 to 6 after CHANNELS, "
                                  "found " +
                                      quoted(countToken));
            unsigned char seen = 0;
            for (int c = 0; c < count; ++c) {
                const std::string_view name = tokens.nextOnLine();
                if (name.empty())
                    return parseError(line, "CHANNELS declares " + std::to_string(count) +
                                                " channels but lists " + std::to_string(c));
                const std::optional<ChannelKind> kind = channelKind(name);
                if (!kind)
                    return parseError(line, "unknown channel " + quoted(name) +
                                                " (expected Xposition, Yposition, Zposition, "
                                                "Xrotation, Yrotation or Zrotation)");
                if (seen & (1u << unsigned(*kind)))
                    return parseError(line, "channel " + quoted(name) + " is listed twice");
                seen |= (1u << unsigned(*kind));
                result.channels.push_back({current.joint, *kind});
            }
            if (const std::string_view extra = tokens.nextOnLine(); !extra.empty())
                return parseError(line, "CHANNELS declares " + std::to_string(count) +
                                            " channels but lists more: " + quoted(extra));
            current.positionAxes |= seen & 7u;
        } else if (token == "JOINT") {
            if (joint.endSite)
                return parseError(line, "an End Site cannot have child joints");
            if (auto opened = openJoint("JOINT", current.joint); !opened)
                return std::unexpected(opened.error());
        } else if (token == "End") {
            if (joint.endSite)
                return parseError(line, "an End Site cannot have an End Site");
            if (tokens.nextOnLine() != "Site")
                return parseError(line, "expected \"End Site\"");
            if (tokens.next() != "{")
                return parseError(tokens.tokenLine(), "expected '{' after End Site");
            MotionJoint end;
            end.name = joint.name + "_End";
            for (int suffix = 2; names.contains(end.name); ++suffix)
                end.name = joint.name + "_End" + std::to_string(suffix);
            names.insert(end.name);
            end.parent = current.joint;
            end.endSite = true;
            result.joints.push_back(std::move(end));
            open.push_back({int(result.joints.size()) - 1, line});
        } else if (token == "}") {
            const unsigned char axes = current.positionAxes;
            if (axes != 0 && axes != 7)
                warnings.push_back("line " + std::to_string(current.line) + ": joint \"" +
                                   joint.name +
                                   "\" has position channels on some axes only; the others "
                                   "keep the offset");
            open.pop_back();
        } else if (token == "ROOT") {
            return parseError(line, "a second ROOT inside \"" + joint.name +
                                        "\"; only one skeleton per file is supported");
        } else {
            return parseError(line, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in \"" +
                                        joint.name + "\", found " + quoted(token));
        }
    }
    return result;
}

// Rotation of the quaternion q by an elementary rotation about one axis: q · (c, s·axis),
// with c, s the cosine and sine of half the angle.
inline void rotateAbout(ChannelKind kind, double c, double s, double& w, double& x, double& y,
                        double& z) {
    const double w0 = w, x0 = x, y0 = y, z0 = z;
    switch (kind) {
        case ChannelKind::RotationX:
            w = w0 * c - x0 * s;
            x = x0 * c + w0 * s;
            y = y0 * c + z0 * s;
            z = z0 * c - y0 * s;
            break;
        case ChannelKind::RotationY:
            w = w0 * c - y0 * s;
            x = x0 * c - z0 * s;
            y = y0 * c + w0 * s;
            z = z0 * c + x0 * s;
            break;
        default:
            w = w0 * c - z0 * s;
            x = x0 * c + y0 * s;
            y = y0 * c - x0 * s;
            z = z0 * c + w0 * s;
            break;
    }
}

// The motion reader's per-joint plan: which row values drive which channel.
struct JointPlan {
    int firstChannel = 0;  // index into the flat channel list
    int channelCount = 0;
};

// What the row reader needs to know of the skeleton; the same for every row and every thread.
struct MotionPlan {
    const std::vector<MotionJoint>* joints = nullptr;  // their offsets
    size_t valueCount = 0;                             // values a row
    std::vector<JointPlan> plans;                      // a joint's channels in channelOrder
    std::vector<int> channelOrder;                     // value indices grouped by joint
    std::vector<ChannelKind> kinds;                    // the kind of each of channelOrder
    std::vector<int> angleValues;  // the row's angles, in the grouped order, for halfAngleSinCos()
};

// Where readRows() puts its frames, from frame `first` of `clip` on. With a `capacity` the
// vectors already hold those frames (a piece read on a thread: at most `capacity` rows, written
// in place); without one they grow by a frame a row (the single-thread reader).
struct FrameTarget {
    MotionClip* clip = nullptr;
    size_t first = 0;
    std::optional<size_t> capacity;
};

// What readRows() found: the frames read, the first error (reading stops there) and the
// warning about a last row that the end of the text cuts short (that row is not read).
struct RowsRead {
    size_t frames = 0;
    std::optional<Error> error;
    std::optional<std::string> warning;
};

Error rowError(int line, const std::string& message) {
    return parseError(line, message).error();
}

// Reads the motion rows of [p, end), which starts at the beginning of line `line`: blank lines
// are skipped, every other line is one frame of exactly plan.valueCount values. The one row
// reader, for the whole motion section or for a piece of it (pieces end after a line break,
// so only the last one can end in the middle of a row).
RowsRead readRows(const MotionPlan& plan, const char* p, const char* const end, int line,
                  const FrameTarget& target) {
    RowsRead read;
    MotionClip& clip = *target.clip;
    const std::vector<MotionJoint>& joints = *plan.joints;
    const size_t jointCount = joints.size();
    const size_t valueCount = plan.valueCount;
    const size_t angleCount = plan.angleValues.size();
    std::vector<double> values(valueCount), angles(angleCount), sines(angleCount),
        cosines(angleCount);
    size_t& frames = read.frames;
    while (p != end) {
        while (p != end && isBlank(*p))
            ++p;
        if (p == end)
            break;
        if (*p == '\n' || *p == '\r') {
            p += (*p == '\r' && p + 1 != end && p[1] == '\n') ? 2 : 1;
            ++line;
            continue;
        }
        size_t count = 0;
        while (true) {
            while (p != end && isBlank(*p))
                ++p;
            if (p == end || *p == '\n' || *p == '\r')
                break;
            if (count < valueCount) {
                const char* next = parseNumber(p, end, values[count]);
                if (!next) {
                    const char* stop = p;
                    while (stop != end && !isSpace(*stop))
                        ++stop;
                    read.error = rowError(line, "expected a number, found " +
                                                    quoted(std::string_view(p, size_t(stop - p))) +
                                                    " (value " + std::to_string(count + 1) +
                                                    " of " + std::to_string(valueCount) + ")");
                    return read;
                }
                // One comparison: NaN and infinities fail it too.
                if (!(std::abs(values[count]) <= kMaxMotionCoordinate)) [[unlikely]] {
                    read.error = rowError(line, "value " + std::to_string(count + 1) +
                                                    (std::isfinite(values[count])
                                                         ? " is beyond ±10^7"
                                                         : " is not a finite number"));
                    return read;
                }
                p = next;
            } else {
                while (p != end && !isSpace(*p))
                    ++p;
            }
            ++count;
        }
        if (count != valueCount) {
            if (p == end && count < valueCount) {
                read.warning =
                    "line " + std::to_string(line) + ": the file ends in the middle of frame " +
                    std::to_string(target.first + frames + 1) + " (" + std::to_string(count) +
                    " of " + std::to_string(valueCount) + " values); that frame was dropped";
                break;
            }
            read.error = rowError(line, "expected " + std::to_string(valueCount) +
                                            " values, found " + std::to_string(count));
            return read;
        }

        for (size_t a = 0; a < angleCount; ++a)
            angles[a] = values[size_t(plan.angleValues[a])];
        halfAngleSinCos(angles.data(), sines.data(), cosines.data(), angleCount);
        size_t angle = 0;
        if (!target.capacity) {
            clip.rotations.resize(clip.rotations.size() + jointCount);
            clip.translations.resize(clip.translations.size() + jointCount);
        } else if (frames == *target.capacity) [[unlikely]] {  // the rows were miscounted
            read.error = rowError(line, "internal error: more motion rows than counted");
            return read;
        }
        Eigen::Quaterniond* rotations =
            clip.rotations.data() + (target.first + frames) * jointCount;
        Eigen::Vector3d* translations =
            clip.translations.data() + (target.first + frames) * jointCount;
        for (size_t j = 0; j < jointCount; ++j) {
            const JointPlan& jointPlan = plan.plans[j];
            Eigen::Vector3d translation = joints[j].offset;
            double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
            for (int c = jointPlan.firstChannel;
                 c < jointPlan.firstChannel + jointPlan.channelCount; ++c) {
                const double value = values[size_t(plan.channelOrder[size_t(c)])];
                const ChannelKind kind = plan.kinds[size_t(c)];
                if (kind <= ChannelKind::PositionZ) {
                    translation[int(kind)] = value;
                } else {
                    rotateAbout(kind, cosines[angle], sines[angle], w, x, y, z);
                    ++angle;
                }
            }
            rotations[j] = Eigen::Quaterniond(w, x, y, z);
            translations[j] = translation;
        }
        ++frames;
        if (p != end)
            p += (*p == '\r' && p + 1 != end && p[1] == '\n') ? 2 : 1;
        ++line;
    }
    return read;
}

// The first line break ('\n' or '\r') in [p, end), or end.
const char* findLineBreak(const char* p, const char* const end) {
#if defined(__SSE2__)
    const __m128i lf = _mm_set1_epi8('\n');
    const __m128i cr = _mm_set1_epi8('\r');
    while (end - p >= 16) {
        const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        const unsigned mask = unsigned(
            _mm_movemask_epi8(_mm_or_si128(_mm_cmpeq_epi8(bytes, lf), _mm_cmpeq_epi8(bytes, cr))));
        if (mask != 0)
            return p + std::countr_zero(mask);
        p += 16;
    }
#endif
    while (p != end && *p != '\n' && *p != '\r')
        ++p;
    return p;
}

// Past the line break at `p` (CRLF is one).
const char* afterLineBreak(const char* p, const char* const end) {
    return p + ((*p == '\r' && p + 1 != end && p[1] == '\n') ? 2 : 1);
}

// The rows (lines that are not blank, as readRows() sees them) and the line breaks in a piece.
struct PieceCount {
    size_t rows = 0;
    int lineBreaks = 0;
};

PieceCount countRows(const char* p, const char* const end) {
    PieceCount count;
    while (p != end) {
        while (p != end && isBlank(*p))
            ++p;
        if (p == end)
            break;
        if (*p != '\n' && *p != '\r') {
            ++count.rows;
            p = findLineBreak(p, end);
            if (p == end)
                break;
        }
        p = afterLineBreak(p, end);
        ++count.lineBreaks;
    }
    return count;
}

// Splits [begin, end) into at most `count` pieces of about the same size, each but the last
// ending just after a line break: the bounds, begin first and end last.
std::vector<const char*> splitAtLines(const char* const begin, const char* const end,
                                      size_t count) {
    std::vector<const char*> bounds{begin};
    const size_t size = size_t(end - begin);
    for (size_t k = 1; k < count; ++k) {
        const char* lineBreak =
            findLineBreak(std::max(bounds.back(), begin + size / count * k), end);
        if (lineBreak == end)
            break;
        const char* next = afterLineBreak(lineBreak, end);
        if (next == end)
            break;
        bounds.push_back(next);
    }
    bounds.push_back(end);
    return bounds;
}

// Runs work(i) for every i < count on up to `threads` threads, this one included, each taking
// the next undone i when it is free (a thread that the machine slows down takes fewer). An
// exception from work(i) is thrown here once all are done (the lowest i's, if several).
template <class Work>
void forEachPiece(size_t count, unsigned threads, const Work& work) {
    std::vector<std::exception_ptr> failures(count);
    std::atomic<size_t> next{0};
    const auto run = [&] {
        for (size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < count;) {
            try {
                work(i);
            } catch (...) {
                failures[i] = std::current_exception();
            }
        }
    };
    {
        std::vector<std::jthread> helpers;
        helpers.reserve(threads);
        for (unsigned t = 1; t < threads && t < count; ++t) {
            try {
                helpers.emplace_back(run);
            } catch (const std::system_error&) {
                break;  // no more threads to be had: fewer do the work
            }
        }
        run();
    }  // joins the helpers
    for (const std::exception_ptr& failure : failures)
        if (failure)
            std::rethrow_exception(failure);
}

// Pieces of the motion section per thread: more than one, so that a thread the machine holds
// up leaves its share to the others; and no smaller than kMinPieceBytes.
constexpr size_t kPiecesPerThread = 4;
constexpr size_t kMinPieceBytes = 16 * 1024;

Result<MotionImport> parse(std::string_view text, const ReadBvhOptions& options) {
    if (text.starts_with("\xEF\xBB\xBF"))  // a UTF-8 byte order mark
        text.remove_prefix(3);
    MotionImport result;
    Tokens tokens(text);
    auto hierarchy = readHierarchy(tokens, result.warnings);
    if (!hierarchy)
        return std::unexpected(hierarchy.error());

    std::string_view token = tokens.next();
    if (token.empty())
        return parseError(tokens.tokenLine(),
                          "missing MOTION section (the file ends after the "
                          "hierarchy)");
    if (token != "MOTION")
        return parseError(tokens.tokenLine(),
                          "expected MOTION after the hierarchy, found " + quoted(token));

    // "Frames: 125" (also "Frames:125").
    token = tokens.next();
    if (!token.starts_with("Frames:"))
        return parseError(tokens.tokenLine(),
                          "expected \"Frames:\" after MOTION, found " + quoted(token));
    std::string_view countToken = token.substr(7);
    if (countToken.empty())
        countToken = tokens.nextOnLine();
    long long declaredFrames = -1;
    {
        auto [next, error] = std::from_chars(countToken.data(),
                                             countToken.data() + countToken.size(), declaredFrames);
        if (countToken.empty() || error != std::errc() ||
            next != countToken.data() + countToken.size() || declaredFrames < 0)
            return parseError(tokens.tokenLine(),
                              "expected a frame count after \"Frames:\", "
                              "found " +
                                  quoted(countToken));
    }
    const int framesLine = tokens.tokenLine();

    // "Frame Time: 0.0333" (also "Frame Time:0.0333").
    token = tokens.next();
    std::string_view timeToken;
    if (token == "Frame") {
        const std::string_view time = tokens.nextOnLine();
        if (time.starts_with("Time:")) {
            timeToken = time.substr(5);
            if (timeToken.empty())
                timeToken = tokens.nextOnLine();
        } else {
            token = "";
        }
    } else {
        token = "";
    }
    if (token.empty())
        return parseError(tokens.tokenLine(), "expected \"Frame Time:\" after the frame count");
    double frameTime = 0.0;
    if (timeToken.empty() ||
        !parseNumber(timeToken.data(), timeToken.data() + timeToken.size(), frameTime))
        return parseError(tokens.tokenLine(),
                          "expected a number of seconds after \"Frame "
                          "Time:\", found " +
                              quoted(timeToken));
    if (!(frameTime >= 1.0 / kMaxFramesPerSecond && frameTime <= 1.0 / kMinFramesPerSecond))
        return parseError(tokens.tokenLine(),
                          "Frame Time must be from 0.001 to 1 second (1 to 1000 frames a "
                          "second), found " +
                              quoted(timeToken));
    if (const std::string_view extra = tokens.nextOnLine(); !extra.empty())
        return parseError(tokens.tokenLine(),
                          "unexpected " + quoted(extra) + " after the frame time");
    tokens.skipLine();

    MotionClip& clip = result.clip;
    clip.joints = std::move(hierarchy->joints);
    clip.framesPerSecond = 1.0 / frameTime;
    const std::vector<Channel>& channels = hierarchy->channels;
    const size_t jointCount = clip.joints.size();
    const size_t valueCount = channels.size();
    if (valueCount == 0)
        return parseError(framesLine, "no joint has CHANNELS: there is no motion to read");

    // Group the channels by joint, keeping each joint's listed order (the composition order).
    MotionPlan plan;
    plan.joints = &clip.joints;
    plan.valueCount = valueCount;
    plan.plans.resize(jointCount);
    plan.channelOrder.resize(valueCount);
    {
        std::vector<int> counts(jointCount, 0);
        for (const Channel& channel : channels)
            ++counts[size_t(channel.joint)];
        int first = 0;
        for (size_t j = 0; j < jointCount; ++j) {
            plan.plans[j] = {first, 0};
            first += counts[j];
        }
        for (size_t v = 0; v < valueCount; ++v) {
            JointPlan& jointPlan = plan.plans[size_t(channels[v].joint)];
            plan.channelOrder[size_t(jointPlan.firstChannel + jointPlan.channelCount++)] = int(v);
        }
    }
    plan.kinds.resize(valueCount);
    for (size_t c = 0; c < valueCount; ++c)
        plan.kinds[c] = channels[size_t(plan.channelOrder[c])].kind;
    for (size_t c = 0; c < valueCount; ++c)
        if (plan.kinds[c] >= ChannelKind::RotationX)
            plan.angleValues.push_back(plan.channelOrder[c]);

    const char* const begin = text.data() + std::min(text.size(), tokens.position());
    const char* const end = text.data() + text.size();
    const size_t motionBytes = size_t(end - begin);
    // Several threads for a large section only (and at least two pieces of kMinPieceBytes).
    unsigned threads = 1;
    if (motionBytes >= options.threadThresholdBytes && motionBytes >= 2 * kMinPieceBytes)
        threads = options.threads != 0 ? options.threads
                                       : std::max(1u, std::thread::hardware_concurrency());
    const size_t pieces =
        std::min<size_t>(size_t(threads) * kPiecesPerThread, motionBytes / kMinPieceBytes);
    auto tooManyRows = [&](size_t rows) {
        return parseError(framesLine, "the motion has " + std::to_string(rows) +
                                          " rows: a clip has at most 500 000 frames");
    };
    size_t frames = 0;
    if (threads < 2) {
        // A row has at least 2 bytes (a digit and a line break): only a section this large can
        // hold more rows than a clip has frames, and only then are they counted first.
        if (motionBytes > 2 * kMaxClipFrames)
            if (const size_t rows = countRows(begin, end).rows; rows > kMaxClipFrames)
                return tooManyRows(rows);
        // One thread. Never trust the declared count for the allocation: a row has at least 2
        // bytes a value.
        const size_t reserveFrames =
            std::min<size_t>(size_t(declaredFrames), motionBytes / (2 * valueCount) + 1);
        clip.rotations.reserve(reserveFrames * jointCount);
        clip.translations.reserve(reserveFrames * jointCount);
        RowsRead read = readRows(plan, begin, end, tokens.line(), {&clip, 0, std::nullopt});
        if (read.error)
            return std::unexpected(*std::move(read.error));
        if (read.warning)
            result.warnings.push_back(*std::move(read.warning));
        frames = read.frames;
    } else {
        // Several threads: split the rows into pieces at line breaks, count each piece's rows
        // and lines (its first frame and line), then read the pieces into their frames.
        const std::vector<const char*> bounds = splitAtLines(begin, end, pieces);
        const size_t count = bounds.size() - 1;
        std::vector<PieceCount> counts(count);
        forEachPiece(count, threads,
                     [&](size_t i) { counts[i] = countRows(bounds[i], bounds[i + 1]); });
        std::vector<int> firstLines(count);
        std::vector<size_t> firstFrames(count);
        size_t rows = 0;
        int line = tokens.line();
        for (size_t i = 0; i < count; ++i) {
            firstLines[i] = line;
            firstFrames[i] = rows;
            line += counts[i].lineBreaks;
            rows += counts[i].rows;
        }
        if (rows > kMaxClipFrames)
            return tooManyRows(rows);
        clip.rotations.resize(rows * jointCount);
        clip.translations.resize(rows * jointCount);
        std::vector<RowsRead> reads(count);
        forEachPiece(count, threads, [&](size_t i) {
            reads[i] = readRows(plan, bounds[i], bounds[i + 1], firstLines[i],
                                {&clip, firstFrames[i], counts[i].rows});
        });
        // As one thread would have stopped: at the first error, the earliest piece's.
        for (size_t i = 0; i < count; ++i) {
            if (reads[i].error)
                return std::unexpected(*std::move(reads[i].error));
            if (reads[i].warning)
                result.warnings.push_back(*std::move(reads[i].warning));
            frames += reads[i].frames;
        }
        clip.rotations.resize(frames * jointCount);  // less a last row cut short
        clip.translations.resize(frames * jointCount);
    }

    if (frames != size_t(declaredFrames))
        result.warnings.push_back("line " + std::to_string(framesLine) + ": the file declares " +
                                  std::to_string(declaredFrames) + " frames but has " +
                                  std::to_string(frames) + "; the " + std::to_string(frames) +
                                  " present are used");
    return result;
}
}  // namespace

Result<MotionImport> readBvh(std::string_view text, const ReadBvhOptions& options) {
    try {
        return parse(text, options);
    } catch (const std::bad_alloc&) {
        return fail(ErrorCode::ParseError, "the motion is too large to fit in memory");
    }
}

Result<MotionImport> readBvhFile(const std::filesystem::path& path, const ReadBvhOptions& options) {
    const std::string name = path.filename().string();
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
        return fail(ErrorCode::FileNotFound, name + ": no such file");
    std::string text;
    {
        std::FILE* file = std::fopen(path.c_str(), "rb");
        if (!file)
            return fail(ErrorCode::FileUnreadable, name + ": cannot open the file");
        const auto size = std::filesystem::file_size(path, error);
        if (!error) {
            text.resize(size_t(size));
            text.resize(std::fread(text.data(), 1, text.size(), file));
        }
        const bool failed = error || std::ferror(file);
        std::fclose(file);
        if (failed)
            return fail(ErrorCode::FileUnreadable, name + ": cannot read the file");
    }
    auto result = readBvh(text, options);
    if (!result)
        return fail(result.error().code, name + ": " + result.error().message);
    return result;
}

bool looksLikeBvh(std::string_view head) {
    if (head.starts_with("\xEF\xBB\xBF"))
        head.remove_prefix(3);
    while (!head.empty() && isSpace(head.front()))
        head.remove_prefix(1);
    return head.starts_with("HIERARCHY");
}

}  // namespace inkrig::bvh
