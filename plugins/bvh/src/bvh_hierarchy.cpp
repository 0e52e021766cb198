#include "bvh_hierarchy.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_set>

#include "bvh_tokens.h"

namespace inkrig::bvh::detail {

using anim::kMaxMotionCoordinate;
using anim::MotionJoint;

namespace {

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return (x | 0x20) == (y | 0x20);
           });
}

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

}  // namespace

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
                    return parseError(tokens.tokenLine(), "OFFSET of \"" + joint.name +
                                                              "\": " + shown +
                                                              " is beyond ±10^7 file units");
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

}  // namespace inkrig::bvh::detail
