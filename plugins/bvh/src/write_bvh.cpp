#include "inkrig/bvh/write_bvh.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

#include <sys/stat.h>
#include <unistd.h>

namespace inkrig::bvh {

using anim::MotionClip;

namespace {

void appendNumber(std::string& out, double value, int decimals) {
    char buffer[64];
    auto [end, error] =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    if (error != std::errc())  // beyond 1e40 or so: only scientific fits
        end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    out.append(buffer, end);
}

void appendVector(std::string& out, const Eigen::Vector3d& v, int decimals) {
    for (int axis = 0; axis < 3; ++axis) {
        out += ' ';
        appendNumber(out, v[axis], decimals);
    }
}

// Angles (radians) a, b, c with R = R_i(a) · R_j(b) · R_k(c) for the axis order (i, j, k).
std::array<double, 3> eulerAngles(const Eigen::Matrix3d& r, const std::array<int, 3>& order) {
    const int i = order[0], j = order[1], k = order[2];
    // +1 for the cyclic orders XYZ, YZX, ZXY; −1 for the others.
    const double sign = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    const double sinB = std::clamp(sign * r(i, k), -1.0, 1.0);
    return {std::atan2(-sign * r(j, k), r(k, k)), std::asin(sinB),
            std::atan2(-sign * r(i, j), r(i, i))};
}

}  // namespace

Result<std::string> writeBvh(const MotionClip& clip, const WriteBvhOptions& options) {
    if (const std::string broken = clip.validate(); !broken.empty())
        return fail(ErrorCode::InvalidParameter, "cannot write the clip as BVH: " + broken);
    std::array<int, 3> order{};
    {
        const std::string& text = options.rotationOrder;
        bool ok = text.size() == 3;
        unsigned seen = 0;
        for (size_t a = 0; ok && a < 3; ++a) {
            const int axis = text[a] - 'X';
            ok = axis >= 0 && axis < 3 && !(seen & (1u << axis));
            if (ok) {
                seen |= 1u << axis;
                order[a] = axis;
            }
        }
        if (!ok)
            return fail(ErrorCode::InvalidParameter,
                        "rotation order \"" + text + "\" is not a permutation of XYZ");
    }
    if (options.decimals < 0 || options.decimals > 17)
        return fail(ErrorCode::InvalidParameter, "decimals must be from 0 to 17");
    if (clip.joints.front().endSite)
        return fail(ErrorCode::InvalidParameter, "the root cannot be an End Site");

    const size_t jointCount = clip.joints.size();
    std::vector<std::vector<size_t>> children(jointCount);
    for (size_t j = 1; j < jointCount; ++j)
        children[size_t(clip.joints[j].parent)].push_back(j);
    auto hasPositions = [&](size_t j) { return j == 0 || options.positionsOnEveryJoint; };

    std::string out = "HIERARCHY\n";
    std::string channelsRotation;
    for (int axis : order)
        channelsRotation += std::string(" ") + char('X' + axis) + "rotation";

    // Depth-first, with an explicit stack: (joint, whether its block is being closed).
    std::vector<std::pair<size_t, bool>> stack{{0, false}};
    std::vector<int> depth(jointCount, 0);
    while (!stack.empty()) {
        const auto [j, closing] = stack.back();
        stack.pop_back();
        const std::string indent = std::string(size_t(depth[j]), '\t');
        if (closing) {
            out += indent + "}\n";
            continue;
        }
        const anim::MotionJoint& joint = clip.joints[j];
        if (joint.endSite)
            out += indent + "End Site\n";
        else
            out += indent + (j == 0 ? "ROOT " : "JOINT ") + joint.name + "\n";
        out += indent + "{\n";
        out += indent + "\tOFFSET";
        appendVector(out, joint.offset, options.decimals);
        out += '\n';
        if (!joint.endSite) {
            out += indent + "\tCHANNELS " +
                   (hasPositions(j) ? "6 Xposition Yposition Zposition" : "3") + channelsRotation +
                   "\n";
        }
        stack.push_back({j, true});
        for (auto child = children[j].rbegin(); child != children[j].rend(); ++child) {
            depth[*child] = depth[j] + 1;
            stack.push_back({*child, false});
        }
    }

    out += "MOTION\nFrames: " + std::to_string(clip.frameCount()) + "\nFrame Time: ";
    {
        char buffer[64];
        const auto end =
            std::to_chars(buffer, buffer + sizeof buffer, 1.0 / clip.framesPerSecond).ptr;
        out.append(buffer, end);
        out += '\n';
    }
    constexpr double kDegrees = 180.0 / std::numbers::pi;
    for (size_t f = 0; f < clip.frameCount(); ++f) {
        bool first = true;
        for (size_t j = 0; j < jointCount; ++j) {
            if (clip.joints[j].endSite)
                continue;
            if (hasPositions(j)) {
                const Eigen::Vector3d& t = clip.translation(f, j);
                for (int axis = 0; axis < 3; ++axis) {
                    if (!first)
                        out += ' ';
                    first = false;
                    appendNumber(out, t[axis], options.decimals);
                }
            }
            const std::array<double, 3> angles =
                eulerAngles(clip.rotation(f, j).toRotationMatrix(), order);
            for (double angle : angles) {
                if (!first)
                    out += ' ';
                first = false;
                appendNumber(out, angle * kDegrees, options.decimals);
            }
        }
        out += '\n';
    }
    return out;
}

Result<void> writeBvhFile(const MotionClip& clip, const std::filesystem::path& path,
                          const WriteBvhOptions& options) {
    auto text = writeBvh(clip, options);
    if (!text)
        return std::unexpected(text.error());
    // Atomically: a temporary file beside the target replaces it only once complete.
    const std::string where = "cannot write " + path.string() + ": ";
    std::string temporary = path.string() + ".XXXXXX";
    const int descriptor = ::mkstemp(temporary.data());
    if (descriptor < 0)
        return fail(ErrorCode::WriteFailed, where + std::strerror(errno));
    ::fchmod(descriptor, 0644);
    const char* data = text->data();
    size_t left = text->size();
    int error = 0;
    while (left > 0) {
        const ssize_t written = ::write(descriptor, data, left);
        if (written < 0 && errno == EINTR)
            continue;
        if (written <= 0) {
            error = written < 0 ? errno : ENOSPC;
            break;
        }
        data += written;
        left -= size_t(written);
    }
    if (!error && ::fsync(descriptor) != 0 && errno != EINVAL)
        error = errno;
    if (::close(descriptor) != 0 && !error)
        error = errno;
    if (!error && std::rename(temporary.c_str(), path.c_str()) != 0)
        error = errno;
    if (error) {
        std::remove(temporary.c_str());
        return fail(ErrorCode::WriteFailed, where + std::strerror(error));
    }
    return {};
}

}  // namespace inkrig::bvh
