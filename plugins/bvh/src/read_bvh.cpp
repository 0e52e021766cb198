#include "inkrig/bvh/read_bvh.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <new>
#include <string>
#include <system_error>

#include "bvh_hierarchy.h"
#include "bvh_motion.h"
#include "bvh_text.h"
#include "bvh_tokens.h"

// A BVH file is read in three steps: the hierarchy (bvh_hierarchy.cpp), the motion section's
// header here, and its rows (bvh_motion.cpp), over the tokens and numbers of bvh_text.h.

namespace inkrig::bvh {

using anim::kMaxFramesPerSecond;
using anim::kMinFramesPerSecond;
using anim::MotionClip;
using plugins::MotionImport;

namespace {

using namespace detail;

// What the MOTION section's first lines say.
struct MotionHeader {
    size_t declaredFrames = 0;
    int framesLine = 1;  // the "Frames:" line
    double frameTime = 0.0;
};

// Reads "MOTION", "Frames: N" and "Frame Time: T", leaving `tokens` at the first row's line.
Result<MotionHeader> readMotionHeader(Tokens& tokens) {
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
    return MotionHeader{size_t(declaredFrames), framesLine, frameTime};
}

Result<MotionImport> parse(std::string_view text, const ReadBvhOptions& options) {
    if (text.starts_with("\xEF\xBB\xBF"))  // a UTF-8 byte order mark
        text.remove_prefix(3);
    MotionImport result;
    Tokens tokens(text);
    auto hierarchy = readHierarchy(tokens, result.warnings);
    if (!hierarchy)
        return std::unexpected(hierarchy.error());
    const auto header = readMotionHeader(tokens);
    if (!header)
        return std::unexpected(header.error());
    if (hierarchy->channels.empty())
        return parseError(header->framesLine, "no joint has CHANNELS: there is no motion to read");

    MotionClip& clip = result.clip;
    clip.joints = std::move(hierarchy->joints);
    clip.framesPerSecond = 1.0 / header->frameTime;
    const MotionSection section{text.data() + std::min(text.size(), tokens.position()),
                                text.data() + text.size(), tokens.line(), header->framesLine,
                                header->declaredFrames};
    const auto frames =
        readMotionRows(section, hierarchy->channels, options, clip, result.warnings);
    if (!frames)
        return std::unexpected(frames.error());
    if (*frames != header->declaredFrames)
        result.warnings.push_back("line " + std::to_string(header->framesLine) +
                                  ": the file declares " + std::to_string(header->declaredFrames) +
                                  " frames but has " + std::to_string(*frames) + "; the " +
                                  std::to_string(*frames) + " present are used");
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
