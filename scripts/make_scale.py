#!/usr/bin/env python3
"""Generates the large-swarm scenarios of issue 6 (standard library only; deterministic).

  data/shapes/scale_snowflake_<N>.png   the snowflake of scripts/make_shapes.py, rasterised at a size
                                        that keeps black cells per agent as in the paper scenario
                                        (355 black cells / 30 agents = 11.83)
  data/scenarios/scale_<N>.yaml         N agents on a grid (1.4 m spacing, no overlap, clear of the
                                        obstacles) centred on the goal, where the layer waits: every
                                        agent is in or near the shape, so every step runs the full law
                                        (entering, exploration over its window, avoidance, negotiation)

Usage: scripts/make_scale.py [N ...]   (default: 300 3000 10000 30000 100000)
The raster is computed row by row from exact interval intersections (no per-pixel geometry), with the
same 4 x 4 supersampling rule as make_shapes.py, so a 1800 x 1800 raster takes a few seconds.
"""
import math
import os
import struct
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_shapes import snowflake_segments  # noqa: E402  (one definition of the geometry)

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
PAPER_BLACK, PAPER_N = 355, 30  # data/shapes/snowflake.pgm and data/scenarios/paper.yaml
HEX_R = 0.22                     # hexagonal core of make_shapes.inside_hexagon
SUB = 4


def halfplane_interval(a, b, c, y):
    """x-interval of {x : a x + b y <= c} on the horizontal line y (None = empty, inf = unbounded)."""
    rhs = c - b * y
    if abs(a) < 1e-15:
        return (-math.inf, math.inf) if rhs >= 0 else None
    return (-math.inf, rhs / a) if a > 0 else (rhs / a, math.inf)


def intersect(iv, other):
    if iv is None or other is None:
        return None
    lo, hi = max(iv[0], other[0]), min(iv[1], other[1])
    return (lo, hi) if lo <= hi else None


def hexagon_interval(y):
    iv = (-math.inf, math.inf)
    for k in range(6):
        a = k * math.pi / 3
        iv = intersect(iv, halfplane_interval(math.cos(a), math.sin(a), HEX_R * math.cos(math.pi / 6), y))
    return iv


def capsule_interval(seg, y):
    """Points within hw of segment ab on line y: union of the two end discs and the body (convex)."""
    ax, ay, bx, by, hw = seg
    parts = []
    for cx, cy in ((ax, ay), (bx, by)):
        dy = y - cy
        if dy * dy <= hw * hw:
            r = math.sqrt(hw * hw - dy * dy)
            parts.append((cx - r, cx + r))
    dx, dyv = bx - ax, by - ay
    length = math.hypot(dx, dyv)
    ux, uy = dx / length, dyv / length
    # body: 0 <= (p - a).u <= length and |(p - a) x u| <= hw, all linear in x for a fixed y.
    iv = (-math.inf, math.inf)
    iv = intersect(iv, halfplane_interval(-ux, -uy, -(ax * ux + ay * uy), y))
    iv = intersect(iv, halfplane_interval(ux, uy, length + ax * ux + ay * uy, y))
    # cross = (x - ax) uy - (y - ay) ux
    iv = intersect(iv, halfplane_interval(uy, -ux, hw + ax * uy - ay * ux, y))
    iv = intersect(iv, halfplane_interval(-uy, ux, hw - ax * uy + ay * ux, y))
    if iv is not None:
        parts.append(iv)
    if not parts:
        return None
    return (min(p[0] for p in parts), max(p[1] for p in parts))


def snowflake_raster(size):
    """Rows of booleans (True = black) of the size x size snowflake (make_shapes.write_snowflake rule)."""
    segs = snowflake_segments()
    half = (size - 1) / 2.0
    scale = 1.0 / half
    nsub = size * SUB
    rows = []
    for r in range(size):
        counts = [0] * (size + 1)  # difference array of full-pixel hits, plus partial hits
        partial = [0] * size
        for i in range(SUB):
            y = (half - (r - 0.5 + (i + 0.5) / SUB)) * scale
            ranges = []
            for iv in [hexagon_interval(y)] + [capsule_interval(s, y) for s in segs]:
                if iv is None:
                    continue
                # sub-column g has x = ((g + 0.5) / SUB - 0.5 - half) * scale
                g0 = max(0, math.ceil((iv[0] / scale + half + 0.5) * SUB - 0.5 - 1e-9))
                g1 = min(nsub - 1, math.floor((iv[1] / scale + half + 0.5) * SUB - 0.5 + 1e-9))
                if g0 <= g1:
                    ranges.append((g0, g1))
            ranges.sort()
            merged = []
            for g0, g1 in ranges:
                if merged and g0 <= merged[-1][1] + 1:
                    merged[-1][1] = max(merged[-1][1], g1)
                else:
                    merged.append([g0, g1])
            for g0, g1 in merged:
                c0, c1 = g0 // SUB, g1 // SUB
                if c0 == c1:
                    partial[c0] += g1 - g0 + 1
                    continue
                partial[c0] += SUB - g0 % SUB
                partial[c1] += g1 % SUB + 1
                if c1 > c0 + 1:
                    counts[c0 + 1] += SUB
                    counts[c1] -= SUB
        row, run = [], 0
        for c in range(size):
            run += counts[c]
            row.append(2 * (run + partial[c]) >= SUB * SUB)
        rows.append(row)
    return rows


def write_png(path, rows):
    """8-bit grayscale PNG, black = shape."""
    h, w = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + bytes(0 if v else 255 for v in row) for row in rows)

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def black_count(rows):
    return sum(sum(row) for row in rows)


def sized_snowflake(n):
    """The raster size whose black count per agent is closest to the paper's."""
    target = PAPER_BLACK * n / PAPER_N
    size = max(31, round(31 * math.sqrt(n / PAPER_N)))
    cache = {}

    def black(s):
        if s not in cache:
            cache[s] = snowflake_raster(s)
        return black_count(cache[s])

    for _ in range(4):  # black ~ size^2: a few secant steps, then check the neighbours
        b = black(size)
        nxt = max(31, round(size * math.sqrt(target / b)))
        if nxt == size:
            break
        size = nxt
    best = min((abs(black(s) - target), s) for s in (size - 1, size, size + 1))[1]
    return best, cache[best], black(best)


def write_scenario(path, n, shape_file, size, black):
    l = 0.75 * math.sqrt(math.pi * n / black)  # eq. 3 with r_avoid 1.5
    spacing = 1.4
    cols = math.ceil(math.sqrt(n))
    rows = math.ceil(n / cols)
    half_w, half_h = (cols - 1) * spacing / 2, (rows - 1) * spacing / 2
    extent = (size + 2 * 30) * l / 2  # half the padded layer
    margin = max(extent, half_w + 20.0, half_h + 20.0) + 10.0
    gx = gy = round(margin, 1)
    # Point obstacles just outside the grid's corners and top/bottom edges (inside the gray band):
    # agents spreading out meet them, so avoidance against obstacles runs too.
    gap = 2.5
    obstacles = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            obstacles.append((gx + sx * (half_w + gap), gy + sy * (half_h + gap)))
    for sy in (-1, 1):
        obstacles.append((gx, gy + sy * (half_h + gap)))
    start = (round(gx - half_w - 8.0, 2), gy)
    with open(path, "w", encoding="ascii") as f:
        f.write(f"# Large-swarm benchmark scenario (issue 6), generated by scripts/make_scale.py; do not edit.\n")
        f.write(f"# {n} agents on a {cols} x {rows} grid (1.4 m spacing) centred on the goal, where the snowflake\n")
        f.write(f"# layer waits; the raster ({size} x {size}, {black} black cells) keeps black cells per agent as in\n")
        f.write(f"# the paper scenario (355 / 30), so eq. 3 gives the same cell side l = {l:.4f} m.\n")
        f.write(f"name: scale_{n}\nseed: 1\n")
        f.write(f"map:\n  bounds: [0, 0, {2 * gx:.1f}, {2 * gy:.1f}]\n")
        f.write("obstacles:\n")
        for x, y in obstacles:
            f.write(f"  - {{type: point, position: [{x:.2f}, {y:.2f}]}}\n")
        f.write(f"start: [{start[0]:.2f}, {start[1]:.2f}]\ngoal: [{gx:.1f}, {gy:.1f}]\n")
        f.write("swarm:\n")
        f.write(f"  n: {n}\n")
        f.write(f"  placement: {{type: grid, spacing: {spacing}, center: [{gx:.1f}, {gy:.1f}]}}\n")
        f.write("  body_radius: 0.2\n  r_avoid: 1.5\n  r_sense: 2.5\n  v_max: 5.0\n  informed_fraction: 0.2\n")
        f.write("dt: 0.01\nduration: 2\nrecord_every: 50\n")
        f.write(f"shape:\n  file: ../shapes/{shape_file}\n  K: 30\n  heading: 0\n")
        f.write("controller:\n  name: guided  # the default law; --controller paper runs the literal law with these gains\n  paper: {c1: 50.0, c2: 4.0, c3: 25.0, lambda: 0.4, exp_soft: 0.2, "
                "safety: 1.0, safety_gap: 0.02}\n")
        f.write("reference:\n  speed: 5.0\n  lookahead_steps: 100\n")
        f.write("planner:\n  id: astar\n  clearance: 1.0\n  instances:\n    astar: {type: grid_astar, resolution: 1.0}\n")


def main():
    ns = [int(a) for a in sys.argv[1:]] or [300, 3000, 10000, 30000, 100000]
    for n in ns:
        size, rows, black = sized_snowflake(n)
        name = f"scale_snowflake_{n}.png"
        write_png(os.path.join(ROOT, "data", "shapes", name), rows)
        write_scenario(os.path.join(ROOT, "data", "scenarios", f"scale_{n}.yaml"), n, name, size, black)
        print(f"N = {n}: {size} x {size} raster, {black} black cells ({black / n:.2f} per agent; paper "
              f"{PAPER_BLACK / PAPER_N:.2f})")


if __name__ == "__main__":
    main()
