#!/usr/bin/env python3
"""Generate Inkrig's bundled sample sketches (the Figure 4 set of Yang & Wuensche).

Each figure is modelled as a union of simple 2D primitives (circles, ellipses,
tapered capsules along polylines, rounded boxes, polygons) combined into a
signed-distance-like field with a smooth minimum.  The zero level set is
extracted with marching squares, the outer loop is smoothed and resampled like
a pen stroke (irregular 2-8 unit steps, denser on curves) and given a tiny
deterministic wobble.  Every outline is then checked: simple polygon, point
spacing, no zig-zags, no part thinner than 4 % and no gap narrower than 3 % of
the figure's bounding-box diagonal.  Any failure aborts with an error.

Standard library only; deterministic (same bytes on every run):

    python3 tools/sketches/make_sketches.py [output_dir [name ...]]

The default output directory is resources/sketches next to this tool; by
default every figure is written.  The summary line per figure gives the
thinnest part and narrowest gap as a fraction of the bounding-box diagonal
(">8%" when nothing comes within twice the 4 % limit).
"""

import json
import math
import os
import random
import sys

CELL = 2.5          # marching-squares grid spacing (design units)
CENTRE = (400.0, 400.0)   # every figure's bounding box is centred here
MIN_STEP, MAX_STEP = 2.0, 8.0
WOBBLE = 0.8        # wobble amplitude (units), <= 1
MAX_TURN_DEG = 50.0
THIN_FRACTION = 0.04
GAP_FRACTION = 0.03


class SketchError(Exception):
    pass


# --------------------------------------------------------------------------
# Field primitives.  Each primitive is (bbox, function); bbox = (x0, y0, x1, y1).


def _rot(ang_deg):
    a = math.radians(ang_deg)
    return math.cos(a), math.sin(a)


def circle(cx, cy, r):
    def f(x, y):
        return math.hypot(x - cx, y - cy) - r
    return ((cx - r, cy - r, cx + r, cy + r), f)


def ellipse(cx, cy, rx, ry, ang=0.0):
    c, s = _rot(ang)

    def f(x, y):
        dx, dy = x - cx, y - cy
        u = dx * c + dy * s
        v = -dx * s + dy * c
        k0 = math.hypot(u / rx, v / ry)
        k1 = math.hypot(u / (rx * rx), v / (ry * ry))
        if k1 < 1e-12:
            return -min(rx, ry)
        return k0 * (k0 - 1.0) / k1
    r = max(rx, ry)
    return ((cx - r, cy - r, cx + r, cy + r), f)


def capsule(ax, ay, bx, by, ra, rb=None):
    """Tapered capsule (exact uneven-capsule distance)."""
    if rb is None:
        rb = ra
    dx, dy = bx - ax, by - ay
    h = math.hypot(dx, dy)
    if h <= abs(ra - rb) + 1e-9:
        raise SketchError("capsule too short for its taper")
    ux, uy = dx / h, dy / h
    b = (ra - rb) / h
    a = math.sqrt(1.0 - b * b)

    def f(x, y):
        px, py = x - ax, y - ay
        along = px * ux + py * uy
        across = abs(-px * uy + py * ux)
        k = -b * across + a * along
        if k < 0.0:
            return math.hypot(across, along) - ra
        if k > a * h:
            return math.hypot(across, along - h) - rb
        return across * a + along * b - ra
    r = max(ra, rb)
    return ((min(ax, bx) - r, min(ay, by) - r, max(ax, bx) + r, max(ay, by) + r), f)


def limb(points, radii):
    """Hard union of tapered capsules along a polyline (radius per vertex)."""
    parts = [capsule(points[i][0], points[i][1], points[i + 1][0], points[i + 1][1],
                     radii[i], radii[i + 1]) for i in range(len(points) - 1)]
    return ("min", parts)


def rbox(cx, cy, hw, hh, r, ang=0.0):
    """Rounded box: centre, half extents, corner radius, rotation in degrees."""
    c, s = _rot(ang)

    def f(x, y):
        dx, dy = x - cx, y - cy
        u = abs(dx * c + dy * s) - (hw - r)
        v = abs(-dx * s + dy * c) - (hh - r)
        out = math.hypot(max(u, 0.0), max(v, 0.0))
        return out + min(max(u, v), 0.0) - r
    e = math.hypot(hw, hh)
    return ((cx - e, cy - e, cx + e, cy + e), f)


def polygon(pts, r=0.0):
    """Polygon (any simple one) offset outwards by r (rounds its corners)."""
    n = len(pts)

    def f(x, y):
        d = float("inf")
        inside = False
        j = n - 1
        for i in range(n):
            xi, yi = pts[i]
            xj, yj = pts[j]
            ex, ey = xj - xi, yj - yi
            wx, wy = x - xi, y - yi
            t = (wx * ex + wy * ey) / (ex * ex + ey * ey)
            t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
            qx, qy = wx - ex * t, wy - ey * t
            dd = qx * qx + qy * qy
            if dd < d:
                d = dd
            if (yi > y) != (yj > y) and x < xi + (y - yi) * ex / ey:
                inside = not inside
            j = i
        d = math.sqrt(d)
        return (-d if inside else d) - r
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    return ((min(xs) - r, min(ys) - r, max(xs) + r, max(ys) + r), f)


def U(k, *children):
    """Smooth union with blend radius k."""
    return ("smin", k, list(children))


def transform(node, s, dx=0.0, dy=0.0):
    """Scale a node by s about the origin, then move it by (dx, dy)."""
    if isinstance(node, tuple) and len(node) == 2 and callable(node[1]):
        (x0, y0, x1, y1), f = node
        return ((x0 * s + dx, y0 * s + dy, x1 * s + dx, y1 * s + dy),
                lambda x, y, f=f: s * f((x - dx) / s, (y - dy) / s))
    kind = node[0]
    if kind == "min":
        return ("min", [transform(c, s, dx, dy) for c in node[1]])
    return ("smin", node[1] * s, [transform(c, s, dx, dy) for c in node[2]])


def mirror(points):
    return [(-x, y) for x, y in points]


# --------------------------------------------------------------------------
# Field evaluation on a grid.


class Grid:
    def __init__(self, x0, y0, nx, ny, h):
        self.x0, self.y0, self.nx, self.ny, self.h = x0, y0, nx, ny, h


def _smin(a, b, k):
    d = a - b
    if d >= k or d <= -k:
        return a if a < b else b
    hh = (k - abs(d)) / k
    return (a if a < b else b) - hh * hh * k * 0.25


def _bbox(node):
    if isinstance(node, tuple) and len(node) == 2 and callable(node[1]):
        return node[0]
    kind = node[0]
    if kind == "min":
        boxes = [_bbox(c) for c in node[1]]
    else:
        boxes = [_bbox(c) for c in node[2]]
    return (min(b[0] for b in boxes), min(b[1] for b in boxes),
            max(b[2] for b in boxes), max(b[3] for b in boxes))


def _evaluate(node, grid, cap):
    """Values of node at every grid node, clamped to <= cap far away."""
    if isinstance(node, tuple) and len(node) == 2 and callable(node[1]):
        (bx0, by0, bx1, by1), f = node
        vals = [cap] * (grid.nx * grid.ny)
        m = cap
        i0 = max(0, int(math.floor((bx0 - m - grid.x0) / grid.h)))
        i1 = min(grid.nx - 1, int(math.ceil((bx1 + m - grid.x0) / grid.h)))
        j0 = max(0, int(math.floor((by0 - m - grid.y0) / grid.h)))
        j1 = min(grid.ny - 1, int(math.ceil((by1 + m - grid.y0) / grid.h)))
        for j in range(j0, j1 + 1):
            y = grid.y0 + j * grid.h
            row = j * grid.nx
            for i in range(i0, i1 + 1):
                v = f(grid.x0 + i * grid.h, y)
                vals[row + i] = v if v < cap else cap
        return vals
    kind = node[0]
    if kind == "min":
        arrays = [_evaluate(c, grid, cap) for c in node[1]]
        return [min(vs) for vs in zip(*arrays)]
    if kind == "smin":
        k = node[1]
        arrays = [_evaluate(c, grid, cap) for c in node[2]]
        out = arrays[0]
        for arr in arrays[1:]:
            out = [_smin(a, b, k) for a, b in zip(out, arr)]
        return out
    raise SketchError("unknown node " + repr(kind))


def _marching_squares(vals, grid):
    nx, ny, h = grid.nx, grid.ny, grid.h
    vals = [v if v != 0.0 else 1e-9 for v in vals]
    points = {}

    def edge_point(key):
        if key in points:
            return
        kind, i, j = key
        fa = vals[j * nx + i]
        if kind == "h":
            fb = vals[j * nx + i + 1]
            t = fa / (fa - fb)
            points[key] = (grid.x0 + (i + t) * h, grid.y0 + j * h)
        else:
            fb = vals[(j + 1) * nx + i]
            t = fa / (fa - fb)
            points[key] = (grid.x0 + i * h, grid.y0 + (j + t) * h)

    links = {}

    def link(a, b):
        edge_point(a)
        edge_point(b)
        links.setdefault(a, []).append(b)
        links.setdefault(b, []).append(a)

    for j in range(ny - 1):
        for i in range(nx - 1):
            v0 = vals[j * nx + i]
            v1 = vals[j * nx + i + 1]
            v2 = vals[(j + 1) * nx + i + 1]
            v3 = vals[(j + 1) * nx + i]
            s0, s1, s2, s3 = v0 < 0, v1 < 0, v2 < 0, v3 < 0
            e = []
            if s0 != s1:
                e.append(("h", i, j))
            if s1 != s2:
                e.append(("v", i + 1, j))
            if s3 != s2:
                e.append(("h", i, j + 1))
            if s0 != s3:
                e.append(("v", i, j))
            if len(e) == 2:
                link(e[0], e[1])
            elif len(e) == 4:
                centre = (v0 + v1 + v2 + v3) * 0.25
                eb, er, et, el = e
                if (centre < 0) == s0:
                    link(eb, er)
                    link(et, el)
                else:
                    link(el, eb)
                    link(er, et)
    loops = []
    seen = set()
    for start in sorted(links):
        if start in seen:
            continue
        loop = [start]
        seen.add(start)
        prev, cur = None, start
        while True:
            nbrs = links[cur]
            nxt = nbrs[0] if nbrs[0] != prev else nbrs[1]
            if nxt == start:
                break
            if nxt in seen:
                raise SketchError("marching squares produced a broken loop")
            seen.add(nxt)
            loop.append(nxt)
            prev, cur = cur, nxt
        loops.append([points[k] for k in loop])
    return loops


def signed_area(poly):
    a = 0.0
    n = len(poly)
    for i in range(n):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % n]
        a += x0 * y1 - x1 * y0
    return 0.5 * a


def outer_loop(node):
    """The outer zero-level loop of a field, counter-clockwise."""
    bx0, by0, bx1, by1 = _bbox(node)
    pad = 6 * CELL
    x0, y0 = bx0 - pad, by0 - pad
    nx = int(math.ceil((bx1 - bx0 + 2 * pad) / CELL)) + 1
    ny = int(math.ceil((by1 - by0 + 2 * pad) / CELL)) + 1
    grid = Grid(x0, y0, nx, ny, CELL)
    vals = _evaluate(node, grid, 40.0)
    loops = _marching_squares(vals, grid)
    if not loops:
        raise SketchError("empty figure")
    loops.sort(key=lambda l: -abs(signed_area(l)))
    if len(loops) != 1:
        x, y = loops[1][0]
        raise SketchError("figure has %d boundary loops (a hole or a loose piece near (%.0f, %.0f))"
                          % (len(loops), x, y))
    loop = loops[0]
    if signed_area(loop) < 0:
        loop.reverse()
    return loop


# --------------------------------------------------------------------------
# Curve processing: uniform resampling, smoothing, pen-like sampling, wobble.


def _cumlen(poly):
    s = [0.0]
    n = len(poly)
    for i in range(n):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % n]
        s.append(s[-1] + math.hypot(x1 - x0, y1 - y0))
    return s


def _point_at(poly, cum, t):
    """Point at arc length t (0 <= t < total) along the closed polygon."""
    lo, hi = 0, len(poly)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if cum[mid] <= t:
            lo = mid
        else:
            hi = mid
    seg = cum[lo + 1] - cum[lo]
    u = 0.0 if seg <= 0 else (t - cum[lo]) / seg
    x0, y0 = poly[lo]
    x1, y1 = poly[(lo + 1) % len(poly)]
    return (x0 + (x1 - x0) * u, y0 + (y1 - y0) * u)


def resample_uniform(poly, step):
    cum = _cumlen(poly)
    total = cum[-1]
    n = max(8, int(round(total / step)))
    return [_point_at(poly, cum, total * k / n) for k in range(n)]


def smooth(poly, passes):
    n = len(poly)
    for _ in range(passes):
        for lam in (0.5, -0.53):
            poly = [(poly[i][0] + lam * (0.5 * (poly[i - 1][0] + poly[(i + 1) % n][0]) - poly[i][0]),
                     poly[i][1] + lam * (0.5 * (poly[i - 1][1] + poly[(i + 1) % n][1]) - poly[i][1]))
                    for i in range(n)]
    return poly


def _curvatures(poly):
    """Unsigned curvature estimate at each vertex of a finely sampled loop."""
    n = len(poly)
    out = []
    for i in range(n):
        ax, ay = poly[i - 2]
        bx, by = poly[i]
        cx, cy = poly[(i + 2) % n]
        a = math.hypot(bx - ax, by - ay)
        b = math.hypot(cx - bx, cy - by)
        c = math.hypot(cx - ax, cy - ay)
        cross = abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))
        out.append(0.0 if a * b * c < 1e-12 else 2.0 * cross / (a * b * c))
    return out


def pen_sample(poly, rng):
    """Irregular samples like a pen stroke: slower (denser) on curves."""
    fine = resample_uniform(poly, 1.0)
    kappa = _curvatures(fine)
    # smooth the curvature a little so step lengths change gradually
    n = len(fine)
    win = 4
    kappa = [sum(kappa[(i + d) % n] for d in range(-win, win + 1)) / (2 * win + 1) for i in range(n)]
    cum = _cumlen(fine)
    total = cum[-1]
    # smoothly varying "pen speed" with integer frequencies so it closes up
    terms = [(rng.randint(2, 9), rng.uniform(0, 2 * math.pi), rng.uniform(0.5, 1.0)) for _ in range(3)]
    norm = sum(t[2] for t in terms)
    steps = []
    t = 0.0
    while t < total:
        idx = min(n - 1, int(t))
        phase = sum(a * math.sin(2 * math.pi * f * t / total + p) for f, p, a in terms) / norm
        base = 5.0 + 1.6 * phase + rng.uniform(-0.5, 0.5)
        step = max(2.7, min(7.2, base / (1.0 + 9.0 * kappa[idx])))
        steps.append(step)
        t += step
    # stretch the steps a little so the last one closes the loop exactly
    scale = total / t
    samples = []
    t = rng.uniform(0.0, 2.0)
    for step in steps:
        samples.append(_point_at(fine, cum, t % total))
        t += step * scale
    return samples


def wobble(poly, rng):
    """Offset along the normal by a smooth, closed, small wobble (<= WOBBLE)."""
    n = len(poly)
    cum = _cumlen(poly)
    total = cum[-1]
    fmax = max(3, int(total / 45.0))
    fmin = max(2, int(total / 220.0))
    terms = [(rng.randint(fmin, fmax), rng.uniform(0, 2 * math.pi), rng.uniform(0.4, 1.0)) for _ in range(4)]
    norm = sum(t[2] for t in terms)
    out = []
    for i in range(n):
        px, py = poly[i - 1]
        qx, qy = poly[(i + 1) % n]
        tx, ty = qx - px, qy - py
        tl = math.hypot(tx, ty)
        nx, ny = ty / tl, -tx / tl   # outward normal for a CCW loop
        s = cum[i]
        w = sum(a * math.sin(2 * math.pi * f * s / total + p) for f, p, a in terms) / norm
        w = WOBBLE * 0.85 * w + rng.uniform(-0.1, 0.1)
        out.append((poly[i][0] + nx * w, poly[i][1] + ny * w))
    return out


# --------------------------------------------------------------------------
# Checks.


def _seg_intersect(p1, p2, p3, p4):
    """True if closed segments p1p2 and p3p4 intersect or touch."""
    def orient(a, b, c):
        v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        return 0 if abs(v) < 1e-12 else (1 if v > 0 else -1)

    def on_seg(a, b, c):
        return (min(a[0], b[0]) - 1e-12 <= c[0] <= max(a[0], b[0]) + 1e-12 and
                min(a[1], b[1]) - 1e-12 <= c[1] <= max(a[1], b[1]) + 1e-12)
    o1 = orient(p1, p2, p3)
    o2 = orient(p1, p2, p4)
    o3 = orient(p3, p4, p1)
    o4 = orient(p3, p4, p2)
    if o1 != o2 and o3 != o4:
        return True
    if o1 == 0 and on_seg(p1, p2, p3):
        return True
    if o2 == 0 and on_seg(p1, p2, p4):
        return True
    if o3 == 0 and on_seg(p3, p4, p1):
        return True
    if o4 == 0 and on_seg(p3, p4, p2):
        return True
    return False


def check_simple(poly, label):
    n = len(poly)
    segs = []
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        segs.append((a, b, min(a[0], b[0]), max(a[0], b[0]), min(a[1], b[1]), max(a[1], b[1])))
    for i in range(n):
        a, b, ax0, ax1, ay0, ay1 = segs[i]
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue
            c, d, cx0, cx1, cy0, cy1 = segs[j]
            if cx0 > ax1 or cx1 < ax0 or cy0 > ay1 or cy1 < ay0:
                continue
            if _seg_intersect(a, b, c, d):
                raise SketchError("%s: segments %d and %d cross or touch" % (label, i, j))
    # adjacent segments must not fold back onto each other
    for i in range(n):
        a, b, c = poly[i - 1], poly[i], poly[(i + 1) % n]
        if (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) <= 0 and \
                abs((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])) < 1e-9:
            raise SketchError("%s: segments fold back at point %d" % (label, i))


def check_spacing_and_turns(poly, label):
    n = len(poly)
    if len(set(poly)) != n:
        raise SketchError("%s: repeated point" % label)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        d = math.hypot(b[0] - a[0], b[1] - a[1])
        if not (MIN_STEP <= d <= MAX_STEP):
            raise SketchError("%s: step %d has length %.2f at (%.0f, %.0f)" % (label, i, d, a[0], a[1]))
    for i in range(n):
        a, b, c = poly[i - 1], poly[i], poly[(i + 1) % n]
        ang = math.atan2(b[1] - a[1], b[0] - a[0])
        ang2 = math.atan2(c[1] - b[1], c[0] - b[0])
        turn = abs((ang2 - ang + math.pi) % (2 * math.pi) - math.pi)
        if math.degrees(turn) > MAX_TURN_DEG:
            raise SketchError("%s: sharp turn of %.0f deg at point %d (%.0f, %.0f)"
                              % (label, math.degrees(turn), i, b[0], b[1]))


def point_in_polygon(x, y, poly):
    inside = False
    n = len(poly)
    j = n - 1
    for i in range(n):
        xi, yi = poly[i]
        xj, yj = poly[j]
        if (yi > y) != (yj > y) and x < xi + (y - yi) * (xj - xi) / (yj - yi):
            inside = not inside
        j = i
    return inside


def check_widths(poly, diag, label):
    """No part thinner than THIN_FRACTION*diag, no gap narrower than GAP_FRACTION*diag.

    Two boundary points closer than the limit but far apart along the curve
    (more than 3x their distance) face each other across the inside (a thin
    part) or across the outside (a gap)."""
    thin = THIN_FRACTION * diag
    gap = GAP_FRACTION * diag
    reach = 2.0 * thin
    cum = _cumlen(poly)
    total = cum[-1]
    # bucket the points so only near pairs are tested
    cells = {}
    for i, (x, y) in enumerate(poly):
        cells.setdefault((int(x // reach), int(y // reach)), []).append(i)
    worst_thin, worst_gap = float("inf"), float("inf")
    for i, (x, y) in enumerate(poly):
        cx, cy = int(x // reach), int(y // reach)
        for ddx in (-1, 0, 1):
            for ddy in (-1, 0, 1):
                for j in cells.get((cx + ddx, cy + ddy), ()):
                    if j <= i:
                        continue
                    d = math.hypot(poly[j][0] - x, poly[j][1] - y)
                    if d >= reach:
                        continue
                    arc = abs(cum[j] - cum[i])
                    arc = min(arc, total - arc)
                    if arc <= 3.0 * d + 4.0:
                        continue
                    mx, my = 0.5 * (x + poly[j][0]), 0.5 * (y + poly[j][1])
                    if point_in_polygon(mx, my, poly):
                        worst_thin = min(worst_thin, d)
                        if d < thin:
                            raise SketchError("%s: part only %.1f wide near (%.0f, %.0f); need %.1f"
                                              % (label, d, mx, my, thin))
                    else:
                        worst_gap = min(worst_gap, d)
                        if d < gap:
                            raise SketchError("%s: gap only %.1f wide near (%.0f, %.0f); need %.1f"
                                              % (label, d, mx, my, gap))
    return worst_thin, worst_gap


# --------------------------------------------------------------------------
# Figures.  Design coordinates: y up, roughly centred on the origin.


def fig_egg():
    pts = []
    for k in range(240):
        t = 2 * math.pi * k / 240
        s = math.sin(t)
        x = 158.0 * math.cos(t) * (1.0 - 0.13 * s)
        y = 212.0 * s
        pts.append((x, y))
    c, s = _rot(-9.0)
    pts = [(x * c - y * s, x * s + y * c) for x, y in pts]
    return [polygon(pts)]


def fig_sea_star():
    arms = []
    # angle, length, base radius, tip radius, bend (degrees)
    spec = [(90, 225, 56, 24, 8), (163, 215, 54, 23, -6), (236, 228, 57, 24, 10),
            (308, 218, 55, 23, -9), (20, 222, 56, 24, 5)]
    for ang, length, r0, r1, bend in spec:
        pts, radii = [], []
        for k in range(4):
            u = k / 3.0
            a = math.radians(ang + bend * u * u)
            d = 30 + (length - 30) * u
            pts.append((d * math.cos(a), d * math.sin(a)))
            radii.append(r0 + (r1 - r0) * u)
        arms.append(limb(pts, radii))
    return [U(38.0, circle(0, 0, 78), *arms)]


def fig_doll():
    head = ellipse(0, 210, 52, 58)
    neck = capsule(0, 120, 0, 165, 17)
    dress = polygon([(-48, 122), (48, 122), (86, -30), (44, -44), (0, -48), (-44, -44), (-86, -30)], 24)
    arms = [limb([(s * 40, 118), (s * 118, 78), (s * 182, 40)], [22, 19, 17]) for s in (-1, 1)]
    hands = [circle(s * 194, 33, 24) for s in (-1, 1)]
    legs = [limb([(s * 44, -45), (s * 54, -150), (s * 60, -225)], [25, 21, 19]) for s in (-1, 1)]
    feet = [ellipse(s * 76, -238, 36, 17, 0) for s in (-1, 1)]
    body = U(8.0, dress, neck)
    return [U(12.0, head, body, U(10.0, arms[0], hands[0]), U(10.0, arms[1], hands[1]),
              U(10.0, legs[0], feet[0]), U(10.0, legs[1], feet[1]))]



def _ray(x, y, ang, d):
    a = math.radians(ang)
    return (x + d * math.cos(a), y + d * math.sin(a))


def _finger(x, y, ang, length, r0, r1, curl=0.0):
    """A finger-like limb starting at (x, y) heading ang degrees, 3 segments."""
    pts, radii = [(x, y)], [r0]
    a = ang
    for k in range(3):
        a += curl
        x, y = _ray(x, y, a, length / 3.0)
        pts.append((x, y))
        radii.append(r0 + (r1 - r0) * (k + 1) / 3.0)
    return limb(pts, radii)


def fig_hand():
    palm = U(30.0, rbox(0, 0, 98, 100, 48, 0), ellipse(-52, -28, 58, 78, -35))
    wrist = rbox(6, -138, 66, 55, 22, 0)
    fingers = [
        _finger(-68, 62, 113, 150, 23, 21, -1.5),   # index
        _finger(-16, 86, 96, 168, 24, 21, -0.5),    # middle
        _finger(40, 80, 78, 152, 23, 20, 0.8),      # ring
        _finger(84, 48, 58, 116, 21, 19, 2.0),      # little
    ]
    thumb = limb([(-75, -40), (-140, 8), (-190, 56), (-216, 98)], [33, 28, 24, 22])
    return [U(16.0, U(44.0, palm, wrist), thumb, *fingers)]


def fig_lobster():
    carapace = U(24.0, ellipse(0, 40, 68, 98), ellipse(0, 142, 38, 36))
    tail = U(12.0, *[ellipse(0, y, rx, 25) for y, rx in
                    ((-64, 60), (-102, 56), (-139, 51), (-173, 45), (-204, 38))])
    fan = polygon([(-16, -214), (16, -214), (74, -262), (30, -285), (0, -277),
                   (-30, -285), (-74, -262)], 12)
    body = U(14.0, carapace, U(24.0, tail, fan))
    parts = [body]
    for side in (1, -1):
        def m(pts):
            return pts if side > 0 else mirror(pts)
        arm = limb(m([(50, 118), (124, 150), (166, 192)]), [21, 19, 22])
        palm = ellipse(side * 182, 240, 46, 64, -side * 10)
        fingers = U(6.0, limb(m([(212, 282), (232, 322), (224, 360), (206, 386)]), [22, 20, 19, 18.5]),
                    limb(m([(150, 286), (140, 318), (148, 350)]), [21, 19, 18.5]))
        claw = U(14.0, arm, U(12.0, palm, fingers))
        t = 18.5
        legs = [limb(m([(60, 60), (132, 76), (190, 58)]), [20, t, t]),
                limb(m([(64, 4), (136, -6), (180, -50)]), [20, t, t]),
                limb(m([(58, -40), (110, -92), (128, -150)]), [20, t, t])]
        antenna = limb(m([(30, 160), (44, 236), (56, 300), (70, 348)]), [20, 19, t, t])
        parts += [claw, antenna] + legs
    return [transform(U(20.0, *parts), 0.82)]


def _shell(cx, cy, big, growth, theta0, turn_blend=40.0, n=180, aspect=1.0):
    """Side view of a coiled shell: a logarithmic spiral over one turn whose
    radius drops back (smoothly, over turn_blend degrees) where the coil ends."""
    b = math.log(growth) / (2 * math.pi)
    pts = []
    for k in range(n):
        u = k / n                       # 0..1 around the turn
        th = math.radians(theta0) + 2 * math.pi * u
        r = big * math.exp(b * 2 * math.pi * (u - 1.0))
        tail = 1.0 - turn_blend / 360.0
        if u > tail:                    # ease back down to the small radius
            w = (u - tail) / (1.0 - tail)
            w = 0.5 - 0.5 * math.cos(math.pi * w)
            r = r * (1 - w) + (big / growth) * w
        pts.append((cx + aspect * r * math.cos(th), cy + r * math.sin(th)))
    return polygon(pts)


def fig_snail():
    foot = limb([(-250, -72), (-170, -66), (-40, -58), (110, -52), (190, -36)],
                [15, 24, 34, 36, 36])
    neck = limb([(170, -40), (212, 0), (226, 44)], [36, 34, 32])
    head = ellipse(228, 52, 34, 36, -10)
    stalks = [limb([(214, 70), (200, 120), (186, 168)], [15, 14, 14]),
              limb([(240, 70), (256, 116), (276, 160)], [15, 14, 14])]
    eyes = [circle(184, 176, 19), circle(280, 168, 19)]
    shell = _shell(-40, 82, 150, 1.6, -50.0, aspect=1.12)
    animal = U(14.0, U(18.0, foot, neck), head, U(8.0, stalks[0], eyes[0]), U(8.0, stalks[1], eyes[1]))
    return [U(16.0, animal, shell)]



def fig_robot():
    """Six separately drawn, overlapping outlines."""
    body = rbox(0, 0, 105, 122, 14)
    head = U(10.0, rbox(0, 160, 74, 64, 16), rbox(0, 100, 34, 30, 8))
    parts = [body, head]
    for s in (-1, 1):
        ang = -42.0 if s > 0 else 180 + 42.0
        ax, ay = _ray(s * 70, 86, ang, 85)
        arm = rbox(ax, ay, 92, 29, 12, ang)
        hx, hy = _ray(s * 70, 86, ang, 180)
        hand = U(10.0, arm, circle(hx, hy, 39))
        parts.append(hand)
    for s in (-1, 1):
        leg = U(10.0, rbox(s * 54, -178, 32, 88, 12), rbox(s * 66, -268, 50, 22, 10))
        parts.append(leg)
    return parts



def _foot(x, y, heading, toe_len, toe_r, spread, pad_r):
    """A foot pad with three claws fanned around heading (degrees)."""
    toes = []
    for k in (-1, 0, 1):
        a = heading + k * spread
        tx, ty = _ray(x, y, a, toe_len)
        toes.append(capsule(x, y, tx, ty, toe_r + 3, toe_r))
    return U(16.0, circle(x, y, pad_r), *toes)


def fig_crocodile():
    """Top view: long snout, eye bumps, heavy body, splayed legs with claws, long tail."""
    body = U(40.0, ellipse(-10, 0, 170, 88), ellipse(120, 0, 70, 62))
    head = U(26.0, ellipse(196, 0, 50, 50), capsule(206, 0, 372, 0, 40, 25), circle(370, 0, 29))
    eyes = [circle(204, s * 42, 20) for s in (-1, 1)]
    tail = limb([(-150, 0), (-250, 16), (-350, 2), (-430, -12), (-480, -10)], [70, 50, 34, 24, 20])
    parts = [body, U(10.0, head, *eyes), tail]
    t = 19.5
    for s in (-1, 1):
        front = U(12.0, limb([(100, s * 60), (114, s * 100), (134, s * 114)], [27, 25, 24]),
                  _foot(140, s * 120, s * 60, 52, t, 52, 25))
        rear = U(12.0, limb([(-104, s * 66), (-120, s * 104), (-142, s * 118)], [28, 26, 25]),
                 _foot(-148, s * 124, s * 122, 52, t, 52, 26))
        parts += [front, rear]
    return [transform(U(20.0, *parts), 0.64)]


def fig_dragonfly():
    """Top view: bulging eyes, thorax, four long wings, long thin abdomen."""
    head = U(10.0, circle(0, 246, 24), circle(-37, 257, 28), circle(37, 257, 28))
    thorax = ellipse(0, 146, 34, 64)
    abdomen = limb([(0, 110), (0, -40), (-4, -200), (4, -320)], [22, 20, 19, 18])
    parts = [U(16.0, head, capsule(0, 196, 0, 236, 17), thorax), abdomen]
    for s in (-1, 1):
        for y0, ang, dist, rx, ry in ((174, 8, 152, 128, 32), (106, -17, 146, 122, 36)):
            a = ang if s > 0 else 180 - ang
            cx, cy = _ray(0, y0, a, dist)
            rx_, ry_ = _ray(0, y0, a, 44)
            wing = U(14.0, ellipse(cx, cy, rx, ry, a), capsule(0, y0, rx_, ry_, 17))
            parts.append(wing)
    return [transform(U(14.0, *parts), 0.9)]


def fig_desk_lamp():
    """Side view: heavy base, lower and upper arm at an angle, conical shade."""
    base = U(20.0, rbox(0, -205, 118, 24, 14), ellipse(0, -180, 64, 30))
    lower = capsule(0, -172, 118, 28, 16)
    elbow = U(8.0, circle(118, 28, 25), circle(*_ray(118, 28, 10, 30), 19))
    upper = capsule(118, 28, -34, 158, 16)
    top = circle(-34, 158, 21)
    ax, ay = -34.0, 158.0
    shade_dir = -112.0
    pts = []
    for dist, half in ((14, 24), (70, 44), (118, 68), (150, 90)):
        cx, cy = _ray(ax, ay, shade_dir, dist)
        px, py = _ray(0, 0, shade_dir + 90, half)
        pts.append((cx + px, cy + py))
        pts.insert(0, (cx - px, cy - py))
    shade = polygon(pts, 9)
    arm = U(10.0, U(12.0, lower, elbow), U(12.0, upper, elbow))
    return [U(14.0, base, arm, U(12.0, upper, top), U(14.0, top, shade))]


def fig_deer():
    """Side view, facing right: body, 4 thin legs, neck, head with two antlers."""
    t = 17.5
    body = U(30.0, ellipse(-20, 0, 168, 54, 2), ellipse(100, 8, 58, 56))
    neck = limb([(116, 24), (172, 106), (198, 150)], [36, 28, 26])
    head = U(18.0, ellipse(224, 160, 46, 32, -20), capsule(226, 158, 296, 126, 27, 19))
    front_antler = U(14.0, limb([(218, 184), (236, 246)], [20, 19]),
                     limb([(236, 246), (278, 306)], [19, t]),
                     limb([(236, 246), (222, 326)], [19, t]),
                     limb([(224, 206), (274, 226)], [19, t]))
    back_antler = U(14.0, limb([(198, 184), (160, 236)], [20, 19]),
                    limb([(160, 236), (150, 312)], [19, t]),
                    limb([(160, 236), (96, 282)], [19, t]))
    legs = [
        limb([(132, -16), (142, -120), (146, -222)], [22, 19, t]),
        limb([(62, -20), (52, -122), (36, -220)], [22, 19, t]),
        limb([(-104, -22), (-92, -120), (-86, -222)], [26, 20, t]),
        limb([(-176, -4), (-190, -116), (-182, -222)], [26, 20, t]),
    ]
    hooves = [ellipse(x + 7, -228, 22, 15) for x in (146, 36, -86, -182)]
    legs = [U(8.0, leg, hoof) for leg, hoof in zip(legs, hooves)]
    return [transform(U(16.0, body, neck, U(10.0, head, front_antler, back_antler), *legs), 0.86)]



FIGURES = {
    "doll": (fig_doll, 1001),
    "hand": (fig_hand, 1002),
    "lobster": (fig_lobster, 1003),
    "snail": (fig_snail, 1004),
    "egg": (fig_egg, 1005),
    "sea_star": (fig_sea_star, 1006),
    "robot": (fig_robot, 1007),
    "crocodile": (fig_crocodile, 1008),
    "dragonfly": (fig_dragonfly, 1009),
    "desk_lamp": (fig_desk_lamp, 1010),
    "deer": (fig_deer, 1011),
}

ORDER = ["doll", "hand", "lobster", "snail", "egg", "sea_star", "robot",
         "crocodile", "dragonfly", "desk_lamp", "deer"]


# --------------------------------------------------------------------------
# Driver.


def _fmt(v):
    s = "%.2f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def to_json(outlines):
    lines = ['{"outlines": [']
    for oi, outline in enumerate(outlines):
        pts = ["[%s, %s]" % (_fmt(x), _fmt(y)) for x, y in outline]
        rows = []
        for k in range(0, len(pts), 8):
            rows.append("  " + (" [" if k == 0 else "  ") + ", ".join(pts[k:k + 8]))
        body = ",\n".join(rows) + "]"
        lines.append(body + ("," if oi + 1 < len(outlines) else ""))
    lines.append("]}")
    return "\n".join(lines) + "\n"


def build(name):
    make, seed = FIGURES[name]
    rng = random.Random(seed)
    parts = make()
    loops = [outer_loop(p) for p in parts]
    union_loop = outer_loop(("min", parts)) if len(parts) > 1 else loops[0]
    xs = [p[0] for l in loops for p in l]
    ys = [p[1] for l in loops for p in l]
    dx = CENTRE[0] - 0.5 * (min(xs) + max(xs))
    dy = CENTRE[1] - 0.5 * (min(ys) + max(ys))
    width, height = max(xs) - min(xs), max(ys) - min(ys)
    diag = math.hypot(width, height)
    if not (280.0 <= max(width, height) <= 620.0):
        raise SketchError("%s: figure is %.0f x %.0f units" % (name, width, height))
    outlines = []
    for k, loop in enumerate(loops):
        label = "%s outline %d" % (name, k + 1)
        fine = smooth(resample_uniform(loop, 1.0), 3)
        pen = wobble(pen_sample(fine, rng), rng)
        pen = [(round(x + dx, 2), round(y + dy, 2)) for x, y in pen]
        if signed_area(pen) <= 0:
            raise SketchError("%s: not counter-clockwise" % label)
        check_spacing_and_turns(pen, label)
        check_simple(pen, label)
        check_widths(pen, diag, label)
        outlines.append(pen)
    # the united shape (what the mesher sees) must meet the width rules too
    union = [(x + dx, y + dy) for x, y in smooth(resample_uniform(union_loop, 3.0), 2)]
    thin, gap = check_widths(union, diag, name + " (united)")
    return outlines, {"width": width, "height": height, "diag": diag,
                      "perimeter": _cumlen(union)[-1], "thin": thin, "gap": gap}


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = argv[1] if len(argv) > 1 else os.path.join(here, "..", "..", "resources", "sketches")
    os.makedirs(out_dir, exist_ok=True)
    names = [n for n in ORDER if n in FIGURES]
    if len(argv) > 2:
        names = argv[2:]
    for name in names:
        outlines, info = build(name)
        text = to_json(outlines)
        if len(text) >= 40000:
            raise SketchError("%s: file too large (%d bytes)" % (name, len(text)))
        with open(os.path.join(out_dir, name + ".json"), "w", newline="\n") as fh:
            fh.write(text)
        n = sum(len(o) for o in outlines)
        print("%-10s outlines %d  points %4d  box %3.0f x %3.0f  perimeter/(1.1%% diag) %4.0f  "
              "thinnest %s  narrowest gap %s"
              % (name, len(outlines), n, info["width"], info["height"],
                 info["perimeter"] / (0.011 * info["diag"]),
                 ">8%" if info["thin"] == float("inf") else "%.1f%%" % (100 * info["thin"] / info["diag"]),
                 ">8%" if info["gap"] == float("inf") else "%.1f%%" % (100 * info["gap"] / info["diag"])))


if __name__ == "__main__":
    try:
        main(sys.argv)
    except SketchError as err:
        sys.stderr.write("make_sketches: error: %s\n" % err)
        sys.exit(1)
