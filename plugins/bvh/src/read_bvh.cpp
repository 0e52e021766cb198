#include "inkrig/bvh/read_bvh.h"

#include "half_angle_sin_cos.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_set>

namespace inkrig::bvh {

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

Result<MotionImport> parse(std::string_view text) {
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
    if (!(frameTime > 0.0) || !std::isfinite(1.0 / frameTime))
        return parseError(tokens.tokenLine(),
                          "Frame Time must be a positive number of seconds, "
                          "found " +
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
    std::vector<JointPlan> plans(jointCount);
    std::vector<int> channelOrder(valueCount);  // value indices grouped by joint
    {
        std::vector<int> counts(jointCount, 0);
        for (const Channel& channel : channels)
            ++counts[size_t(channel.joint)];
        int first = 0;
        for (size_t j = 0; j < jointCount; ++j) {
            plans[j] = {first, 0};
            first += counts[j];
        }
        for (size_t v = 0; v < valueCount; ++v) {
            JointPlan& plan = plans[size_t(channels[v].joint)];
            channelOrder[size_t(plan.firstChannel + plan.channelCount++)] = int(v);
        }
    }
    std::vector<ChannelKind> kinds(valueCount);
    for (size_t c = 0; c < valueCount; ++c)
        kinds[c] = channels[size_t(channelOrder[c])].kind;
    // The row's angles, in the grouped order, gathered for one pass of halfAngleSinCos().
    std::vector<int> angleValues;
    for (size_t c = 0; c < valueCount; ++c)
        if (kinds[c] >= ChannelKind::RotationX)
            angleValues.push_back(channelOrder[c]);
    std::vector<double> angles(angleValues.size()), sines(angleValues.size()),
        cosines(angleValues.size());

    // Never trust the declared count for the allocation: a row has at least 2 bytes a value.
    const size_t remaining = text.size() - std::min(text.size(), tokens.position());
    const size_t reserveFrames =
        std::min<size_t>(size_t(declaredFrames), remaining / (2 * valueCount) + 1);
    clip.rotations.reserve(reserveFrames * jointCount);
    clip.translations.reserve(reserveFrames * jointCount);

    std::vector<double> values(valueCount);
    const char* p = text.data() + std::min(text.size(), tokens.position());
    const char* const end = text.data() + text.size();
    int line = tokens.line();
    size_t frames = 0;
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
                    return parseError(line, "expected a number, found " +
                                                quoted(std::string_view(p, size_t(stop - p))) +
                                                " (value " + std::to_string(count + 1) + " of " +
                                                std::to_string(valueCount) + ")");
                }
                if (!std::isfinite(values[count])) [[unlikely]]
                    return parseError(
                        line, "value " + std::to_string(count + 1) + " is not a finite number");
                p = next;
            } else {
                while (p != end && !isSpace(*p))
                    ++p;
            }
            ++count;
        }
        if (count != valueCount) {
            if (p == end && count < valueCount) {
                result.warnings.push_back(
                    "line " + std::to_string(line) + ": the file ends in the middle of frame " +
                    std::to_string(frames + 1) + " (" + std::to_string(count) + " of " +
                    std::to_string(valueCount) + " values); that frame was dropped");
                break;
            }
            return parseError(line, "expected " + std::to_string(valueCount) + " values, found " +
                                        std::to_string(count));
        }

        for (size_t a = 0; a < angleValues.size(); ++a)
            angles[a] = values[size_t(angleValues[a])];
        halfAngleSinCos(angles.data(), sines.data(), cosines.data(), angles.size());
        size_t angle = 0;
        clip.rotations.resize(clip.rotations.size() + jointCount);
        clip.translations.resize(clip.translations.size() + jointCount);
        Eigen::Quaterniond* rotations = clip.rotations.data() + frames * jointCount;
        Eigen::Vector3d* translations = clip.translations.data() + frames * jointCount;
        for (size_t j = 0; j < jointCount; ++j) {
            const JointPlan& plan = plans[j];
            Eigen::Vector3d translation = clip.joints[j].offset;
            double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
            for (int c = plan.firstChannel; c < plan.firstChannel + plan.channelCount; ++c) {
                const double value = values[size_t(channelOrder[size_t(c)])];
                const ChannelKind kind = kinds[size_t(c)];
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

    if (frames != size_t(declaredFrames))
        result.warnings.push_back("line " + std::to_string(framesLine) + ": the file declares " +
                                  std::to_string(declaredFrames) + " frames but has " +
                                  std::to_string(frames) + "; the " + std::to_string(frames) +
                                  " present are used");
    return result;
}

}  // namespace

Result<MotionImport> readBvh(std::string_view text) {
    try {
        return parse(text);
    } catch (const std::bad_alloc&) {
        return fail(ErrorCode::ParseError, "the motion is too large to fit in memory");
    }
}

Result<MotionImport> readBvhFile(const std::filesystem::path& path) {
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
    auto result = readBvh(text);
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
