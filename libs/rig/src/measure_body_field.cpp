#include "inkrig/rig/measure_body_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inkrig::rig {
namespace {

// Squared distances along one line to the nearest cell with f = 0 (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas). `f` holds 0 or "infinity" on input.
void distanceLine(std::vector<double>& f, std::vector<double>& out, std::vector<int>& v,
                  std::vector<double>& z) {
    const int n = int(f.size());
    const double inf = std::numeric_limits<double>::infinity();
    v.assign(size_t(n), 0);
    z.assign(size_t(n) + 1, 0.0);
    int k = 0, first = 0;
    while (first < n && f[size_t(first)] == inf)
        ++first;
    if (first == n) {
        out.assign(size_t(n), inf);
        return;
    }
    v[0] = first;
    z[0] = -inf;
    z[1] = inf;
    auto meet = [&](int q, int p) {
        return ((f[size_t(q)] + double(q) * q) - (f[size_t(p)] + double(p) * p)) / (2.0 * (q - p));
    };
    for (int q = first + 1; q < n; ++q) {
        if (f[size_t(q)] == inf)
            continue;
        double s = meet(q, v[size_t(k)]);
        while (s <= z[size_t(k)]) {  // z[0] is −∞: this stops at k = 0
            --k;
            s = meet(q, v[size_t(k)]);
        }
        ++k;
        v[size_t(k)] = q;
        z[size_t(k)] = s;
        z[size_t(k) + 1] = inf;
    }
    out.resize(size_t(n));
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[size_t(k) + 1] < q)
            ++k;
        const int p = v[size_t(k)];
        out[size_t(q)] = double(q - p) * (q - p) + f[size_t(p)];
    }
}

// Euclidean distance, in cells, from every cell to the nearest cell where `target` is true.
std::vector<double> distanceTo(const std::vector<bool>& target, int columns, int rows) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> d(target.size());
    for (size_t i = 0; i < target.size(); ++i)
        d[i] = target[i] ? 0.0 : inf;
    std::vector<double> f, out, z;
    std::vector<int> v;
    for (int r = 0; r < rows; ++r) {
        f.assign(d.begin() + std::ptrdiff_t(r) * columns,
                 d.begin() + std::ptrdiff_t(r + 1) * columns);
        distanceLine(f, out, v, z);
        std::copy(out.begin(), out.end(), d.begin() + std::ptrdiff_t(r) * columns);
    }
    f.resize(size_t(rows));
    for (int c = 0; c < columns; ++c) {
        for (int r = 0; r < rows; ++r)
            f[size_t(r)] = d[size_t(r) * size_t(columns) + size_t(c)];
        distanceLine(f, out, v, z);
        for (int r = 0; r < rows; ++r)
            d[size_t(r) * size_t(columns) + size_t(c)] = std::sqrt(out[size_t(r)]);
    }
    return d;
}

double bilinear(const BodyField& field, const std::vector<float>& values, const Vec2& point,
                double outside) {
    const double x = (point.x() - field.origin.x()) / field.cell;
    const double y = (point.y() - field.origin.y()) / field.cell;
    if (!(x >= 0.0 && y >= 0.0 && x <= field.columns - 1 && y <= field.rows - 1))
        return outside;
    const int c = std::min(int(x), field.columns - 2), r = std::min(int(y), field.rows - 2);
    const double u = x - c, w = y - r;
    auto at = [&](int cc, int rr) {
        return double(values[size_t(rr) * size_t(field.columns) + size_t(cc)]);
    };
    return (1 - w) * ((1 - u) * at(c, r) + u * at(c + 1, r)) +
           w * ((1 - u) * at(c, r + 1) + u * at(c + 1, r + 1));
}

}  // namespace

double BodyField::heightAt(const Vec2& point) const {
    if (empty() || columns < 2 || rows < 2)
        return 0.0;
    return bilinear(*this, height, point, 0.0);
}

double BodyField::distanceAt(const Vec2& point) const {
    if (empty() || columns < 2 || rows < 2)
        return std::numeric_limits<double>::infinity();
    const Vec2 low = origin, high = origin + cell * Vec2(columns - 1, rows - 1);
    if ((point.array() >= low.array()).all() && (point.array() <= high.array()).all())
        return bilinear(*this, distance, point, 0.0);
    const Vec2 clamped = point.cwiseMax(low).cwiseMin(high);
    // Outside the grid: the edge's distance plus the way to the edge (every edge cell is outside).
    return bilinear(*this, distance, clamped, 0.0) + (point - clamped).norm();
}

BodyField measureBodyField(const geometry::Surface& surface, const std::vector<Binding>& bindings) {
    BodyField field;
    if (bindings.size() != surface.positions.size())
        return field;
    std::vector<bool> body(surface.positions.size(), false);
    Eigen::AlignedBox2d box;
    for (size_t v = 0; v < surface.positions.size(); ++v)
        if (bindings[v].joint == 0) {
            body[v] = true;
            box.extend(Vec2(surface.positions[v].x(), surface.positions[v].y()));
        }
    if (box.isEmpty())
        return field;
    double edgeSum = 0.0;
    size_t edges = 0;
    for (const auto& t : surface.triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
            if (!body[size_t(a)] || !body[size_t(b)])
                continue;
            const geometry::Vec3 d = surface.positions[size_t(a)] - surface.positions[size_t(b)];
            edgeSum += std::hypot(d.x(), d.y());
            ++edges;
        }
    const double size = std::max(box.sizes().maxCoeff(), 1e-9);
    const double spacing = edges > 0 ? edgeSum / double(edges) : size / 32.0;
    const double margin = 0.25 * size;
    const double extent = size + 2.0 * margin;
    field.cell = std::max({0.5 * spacing, extent / 256.0, 1e-9});
    field.origin = box.min() - Vec2(margin, margin);
    field.columns = std::max(2, int(std::ceil((box.sizes().x() + 2.0 * margin) / field.cell)) + 1);
    field.rows = std::max(2, int(std::ceil((box.sizes().y() + 2.0 * margin) / field.cell)) + 1);
    const size_t cells = size_t(field.columns) * size_t(field.rows);
    std::vector<float> top(cells, 0.0f);
    std::vector<bool> marked(cells, false);
    auto index = [&](int c, int r) { return size_t(r) * size_t(field.columns) + size_t(c); };
    for (size_t v = 0; v < surface.positions.size(); ++v) {
        if (!body[v])
            continue;
        const geometry::Vec3& p = surface.positions[v];
        const int c = std::clamp(int(std::lround((p.x() - field.origin.x()) / field.cell)), 0,
                                 field.columns - 1);
        const int r = std::clamp(int(std::lround((p.y() - field.origin.y()) / field.cell)), 0,
                                 field.rows - 1);
        marked[index(c, r)] = true;
        top[index(c, r)] = std::max(top[index(c, r)], float(std::abs(p.z())));
    }
    // Close the gaps between vertices: dilate by the spacing, then erode back; heights of
    // filled cells come from their neighbourhood.
    const int k = std::max(1, int(std::ceil(spacing / field.cell)));
    std::vector<bool> dilated(cells, false);
    std::vector<float> dilatedTop(cells, 0.0f);
    for (int r = 0; r < field.rows; ++r)
        for (int c = 0; c < field.columns; ++c) {
            if (!marked[index(c, r)])
                continue;
            for (int dr = -k; dr <= k; ++dr)
                for (int dc = -k; dc <= k; ++dc) {
                    const int cc = c + dc, rr = r + dr;
                    if (cc < 0 || rr < 0 || cc >= field.columns || rr >= field.rows)
                        continue;
                    dilated[index(cc, rr)] = true;
                    dilatedTop[index(cc, rr)] =
                        std::max(dilatedTop[index(cc, rr)], top[index(c, r)]);
                }
        }
    std::vector<bool> inside(cells, false);
    for (int r = 0; r < field.rows; ++r)
        for (int c = 0; c < field.columns; ++c) {
            bool all = dilated[index(c, r)];
            for (int dr = -k; dr <= k && all; ++dr)
                for (int dc = -k; dc <= k && all; ++dc) {
                    const int cc = c + dc, rr = r + dr;
                    all = cc >= 0 && rr >= 0 && cc < field.columns && rr < field.rows &&
                          dilated[index(cc, rr)];
                }
            inside[index(c, r)] = all || marked[index(c, r)];
        }
    field.height.assign(cells, 0.0f);
    for (size_t i = 0; i < cells; ++i)
        if (inside[i])
            field.height[i] = marked[i] ? top[i] : dilatedTop[i];
    std::vector<bool> outside(cells);
    for (size_t i = 0; i < cells; ++i)
        outside[i] = !inside[i];
    const std::vector<double> toInside = distanceTo(inside, field.columns, field.rows);
    const std::vector<double> toOutside = distanceTo(outside, field.columns, field.rows);
    field.distance.resize(cells);
    for (size_t i = 0; i < cells; ++i)
        field.distance[i] = float(inside[i] ? -(toOutside[i] - 0.5) * field.cell
                                            : (toInside[i] - 0.5) * field.cell);
    return field;
}

}  // namespace inkrig::rig
