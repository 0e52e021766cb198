#include "bvh_motion.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <exception>
#include <optional>
#include <system_error>
#include <thread>

#include "bvh_text.h"
#include "half_angle_sin_cos.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace inkrig::bvh::detail {

using anim::kMaxClipFrames;
using anim::kMaxMotionCoordinate;
using anim::MotionClip;
using anim::MotionJoint;

namespace {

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
                    read.error = rowError(
                        line, "value " + std::to_string(count + 1) +
                                  (std::isfinite(values[count]) ? " is beyond ±10^7"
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

// Groups the channels by joint, keeping each joint's listed order (the composition order).
MotionPlan planMotion(const std::vector<MotionJoint>& joints,
                      const std::vector<Channel>& channels) {
    const size_t jointCount = joints.size();
    const size_t valueCount = channels.size();
    MotionPlan plan;
    plan.joints = &joints;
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
    return plan;
}

std::unexpected<Error> tooManyRows(int framesLine, size_t rows) {
    return parseError(framesLine, "the motion has " + std::to_string(rows) +
                                      " rows: a clip has at most 500 000 frames");
}

// The rows read on the calling thread, the clip's frames growing a row at a time.
Result<size_t> readOnOneThread(const MotionPlan& plan, const MotionSection& section,
                               MotionClip& clip, std::vector<std::string>& warnings) {
    const size_t motionBytes = size_t(section.end - section.begin);
    const size_t jointCount = clip.joints.size();
    const size_t valueCount = plan.valueCount;
    // A row has at least 2 bytes (a digit and a line break): only a section this large can
    // hold more rows than a clip has frames, and only then are they counted first.
    if (motionBytes > 2 * kMaxClipFrames)
        if (const size_t rows = countRows(section.begin, section.end).rows; rows > kMaxClipFrames)
            return tooManyRows(section.framesLine, rows);
    // Never trust the declared count for the allocation: a row has at least 2
    // bytes a value.
    const size_t reserveFrames =
        std::min<size_t>(section.declaredFrames, motionBytes / (2 * valueCount) + 1);
    clip.rotations.reserve(reserveFrames * jointCount);
    clip.translations.reserve(reserveFrames * jointCount);
    RowsRead read =
        readRows(plan, section.begin, section.end, section.line, {&clip, 0, std::nullopt});
    if (read.error)
        return std::unexpected(*std::move(read.error));
    if (read.warning)
        warnings.push_back(*std::move(read.warning));
    return read.frames;
}

// The rows read on several threads: split into pieces at line breaks, each piece's rows and
// lines counted (its first frame and line), then the pieces read into their frames in place.
Result<size_t> readInPieces(const MotionPlan& plan, const MotionSection& section, unsigned threads,
                            size_t pieces, MotionClip& clip, std::vector<std::string>& warnings) {
    const size_t jointCount = clip.joints.size();
    const std::vector<const char*> bounds = splitAtLines(section.begin, section.end, pieces);
    const size_t count = bounds.size() - 1;
    std::vector<PieceCount> counts(count);
    forEachPiece(count, threads,
                 [&](size_t i) { counts[i] = countRows(bounds[i], bounds[i + 1]); });
    std::vector<int> firstLines(count);
    std::vector<size_t> firstFrames(count);
    size_t rows = 0;
    int line = section.line;
    for (size_t i = 0; i < count; ++i) {
        firstLines[i] = line;
        firstFrames[i] = rows;
        line += counts[i].lineBreaks;
        rows += counts[i].rows;
    }
    if (rows > kMaxClipFrames)
        return tooManyRows(section.framesLine, rows);
    clip.rotations.resize(rows * jointCount);
    clip.translations.resize(rows * jointCount);
    std::vector<RowsRead> reads(count);
    forEachPiece(count, threads, [&](size_t i) {
        reads[i] = readRows(plan, bounds[i], bounds[i + 1], firstLines[i],
                            {&clip, firstFrames[i], counts[i].rows});
    });
    // As one thread would have stopped: at the first error, the earliest piece's.
    size_t frames = 0;
    for (size_t i = 0; i < count; ++i) {
        if (reads[i].error)
            return std::unexpected(*std::move(reads[i].error));
        if (reads[i].warning)
            warnings.push_back(*std::move(reads[i].warning));
        frames += reads[i].frames;
    }
    clip.rotations.resize(frames * jointCount);  // less a last row cut short
    clip.translations.resize(frames * jointCount);
    return frames;
}

}  // namespace

Result<size_t> readMotionRows(const MotionSection& section, const std::vector<Channel>& channels,
                              const ReadBvhOptions& options, MotionClip& clip,
                              std::vector<std::string>& warnings) {
    const MotionPlan plan = planMotion(clip.joints, channels);
    const size_t motionBytes = size_t(section.end - section.begin);
    // Several threads for a large section only (and at least two pieces of kMinPieceBytes).
    unsigned threads = 1;
    if (motionBytes >= options.threadThresholdBytes && motionBytes >= 2 * kMinPieceBytes)
        threads = options.threads != 0 ? options.threads
                                       : std::max(1u, std::thread::hardware_concurrency());
    if (threads < 2)
        return readOnOneThread(plan, section, clip, warnings);
    const size_t pieces =
        std::min<size_t>(size_t(threads) * kPiecesPerThread, motionBytes / kMinPieceBytes);
    return readInPieces(plan, section, threads, pieces, clip, warnings);
}

}  // namespace inkrig::bvh::detail
