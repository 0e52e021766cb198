#include "march_squares.h"

#include <cstdint>
#include <unordered_map>

namespace inkrig::io {
namespace {

// The padded grid has (w + 2) x (h + 2) samples; padded sample (i, j) is image pixel
// (i - 1, j - 1), whose centre is at (i - 0.5, j - 0.5) in pixel coordinates. Every edge
// between two neighbouring samples has an id: horizontal edges first, then vertical ones.
struct Grid {
    const ForegroundField& field;
    int w;  // padded size
    int h;

    explicit Grid(const ForegroundField& f) : field(f), w(f.width + 2), h(f.height + 2) {}

    double value(int i, int j) const {
        if (i <= 0 || j <= 0 || i > field.width || j > field.height)
            return 0.0;
        return field.values[static_cast<size_t>(j - 1) * field.width + (i - 1)];
    }
    bool inside(int i, int j) const { return value(i, j) > field.threshold; }

    std::int64_t horizontalEdge(int i, int j) const {
        return static_cast<std::int64_t>(j) * (w - 1) + i;
    }
    std::int64_t verticalEdge(int i, int j) const {
        return static_cast<std::int64_t>(w - 1) * h + static_cast<std::int64_t>(j) * w + i;
    }

    // Where the boundary crosses an edge, interpolated between the two sample values.
    geometry::Vec2 crossing(std::int64_t edge) const {
        const std::int64_t verticalStart = static_cast<std::int64_t>(w - 1) * h;
        if (edge < verticalStart) {
            const int j = static_cast<int>(edge / (w - 1));
            const int i = static_cast<int>(edge % (w - 1));
            const double a = value(i, j);
            const double b = value(i + 1, j);
            const double t = (field.threshold - a) / (b - a);
            return {i - 0.5 + t, j - 0.5};
        }
        const std::int64_t local = edge - verticalStart;
        const int j = static_cast<int>(local / w);
        const int i = static_cast<int>(local % w);
        const double a = value(i, j);
        const double b = value(i, j + 1);
        const double t = (field.threshold - a) / (b - a);
        return {i - 0.5, j - 0.5 + t};
    }
};

}  // namespace

std::vector<std::vector<geometry::Vec2>> marchSquares(const ForegroundField& field) {
    const Grid grid(field);
    // next[e] is the edge the boundary reaches after crossing edge e. Only edges on the
    // boundary are stored: a dense table would take gigabytes for a large photo.
    std::unordered_map<std::int64_t, std::int64_t> next;
    std::vector<std::int64_t> starts;

    for (int j = 0; j + 1 < grid.h; ++j) {
        for (int i = 0; i + 1 < grid.w; ++i) {
            // Corners clockwise on screen: top-left, top-right, bottom-right, bottom-left;
            // cell side k runs from corner k to corner k + 1: top, right, bottom, left.
            const bool in[4] = {grid.inside(i, j), grid.inside(i + 1, j), grid.inside(i + 1, j + 1),
                                grid.inside(i, j + 1)};
            if (in[0] == in[1] && in[1] == in[2] && in[2] == in[3])
                continue;
            const std::int64_t side[4] = {grid.horizontalEdge(i, j), grid.verticalEdge(i + 1, j),
                                          grid.horizontalEdge(i, j + 1), grid.verticalEdge(i, j)};
            int entering[2];  // sides crossed from background into figure
            int leaving[2];
            int enteringCount = 0;
            int leavingCount = 0;
            for (int k = 0; k < 4; ++k) {
                const bool from = in[k];
                const bool to = in[(k + 1) % 4];
                if (!from && to)
                    entering[enteringCount++] = k;
                if (from && !to)
                    leaving[leavingCount++] = k;
            }
            if (enteringCount == 1) {
                next[side[entering[0]]] = side[leaving[0]];
                starts.push_back(side[entering[0]]);
            } else {
                // Saddle: cut off each background corner, so the two figure corners stay
                // joined. The background corner k lies between sides k - 1 (leaving the
                // figure) and k (entering it).
                for (int n = 0; n < 2; ++n) {
                    const int k = entering[n];
                    next[side[k]] = side[(k + 3) % 4];
                    starts.push_back(side[k]);
                }
            }
        }
    }

    // Every boundary edge is left exactly once, so following next from any edge closes a
    // loop; erasing the edges followed marks them done.
    std::vector<std::vector<geometry::Vec2>> loops;
    for (const std::int64_t start : starts) {
        auto it = next.find(start);
        if (it == next.end())
            continue;
        std::vector<geometry::Vec2> loop;
        while (it != next.end()) {
            loop.push_back(grid.crossing(it->first));
            const std::int64_t following = it->second;
            next.erase(it);
            it = next.find(following);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace inkrig::io
