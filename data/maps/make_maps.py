#!/usr/bin/env python3
"""Regenerates the bundled obstacle maps (deterministic, no randomness). All cover a 50 m x 50 m
world with the lower-left corner at (0, 0), leave the start (10, 10) and goal (40, 40) areas open,
and block the straight line between them.

  campus.geojson   GeoJSON FeatureCollection: an L-shaped building, a building with a courtyard
                   (a hole), a wall (LineString + width) and trees (Point + radius)
  warehouse.pgm    ROS map_server image (100 x 100 px at 0.5 m) of shelf rows, with warehouse.yaml
  rooms64.map      MovingAI octile map, 64 x 64 cells (use resolution 0.78125 for 50 m): four rooms
                   with wide doorways
  rooms64.map.scen MovingAI problems on rooms64.map (for `swarmform plan --scen`): 16 start/goal pairs
                   drawn from the free cells with a fixed linear congruential sequence, optimal octile
                   lengths from this file's own Dijkstra search (8-connected, diagonal sqrt(2), no
                   corner cutting: a diagonal move needs both orthogonal neighbours free)
Run: python3 data/maps/make_maps.py  (writes next to itself)
"""
import heapq
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def campus():
    def feature(fid, geom, **props):
        return {"type": "Feature", "id": fid, "properties": props, "geometry": geom}
    feats = [
        # An L-shaped building across the diagonal.
        feature("hall", {"type": "Polygon", "coordinates": [[[18, 20], [30, 20], [30, 24], [22, 24], [22, 32],
                                                             [18, 32], [18, 20]]]}),
        # A building with a courtyard.
        feature("library", {"type": "Polygon", "coordinates": [
            [[27, 28], [35, 28], [35, 34], [27, 34], [27, 28]],
            [[29, 30], [29, 32], [33, 32], [33, 30], [29, 30]]]}),
        # A garden wall.
        feature("wall", {"type": "LineString", "coordinates": [[8, 26], [14, 30], [14, 38]]}, width=0.6),
        feature("tree1", {"type": "Point", "coordinates": [24, 14]}, radius=1.2),
        feature("tree2", {"type": "Point", "coordinates": [36, 22]}, radius=1.0),
        feature("kiosk", {"type": "MultiPolygon", "coordinates": [
            [[[33, 12], [36, 12], [36, 15], [33, 15], [33, 12]]],
            [[[38, 14], [40, 14], [39, 16], [38, 14]]]]}),
    ]
    with open(os.path.join(HERE, "campus.geojson"), "w") as f:
        json.dump({"type": "FeatureCollection", "features": feats}, f, indent=1)
        f.write("\n")


def warehouse():
    w = h = 100  # 0.5 m pixels
    img = [[254] * w for _ in range(h)]  # free (map_server writes 254 for free)

    def block(x0, y0, x1, y1):  # world metres, y up
        for py in range(h):
            for px in range(w):
                x, y = (px + 0.5) * 0.5, (h - 1 - py + 0.5) * 0.5
                if x0 <= x <= x1 and y0 <= y <= y1:
                    img[py][px] = 0
    # Shelf rows running diagonally offset, aisles 4 m wide.
    for i, y in enumerate((17, 23, 29, 35)):
        off = 0 if i % 2 == 0 else 6
        block(15 + off, y, 29 + off, y + 1.5)
    block(22, 8, 23, 14)       # a pillar line near the start corridor
    block(40, 20, 44, 24)      # a loading dock block
    # Unknown (gray) pixels that map_server would call unknown: free by default.
    for px in range(80, 90):
        img[5][px] = 205
    with open(os.path.join(HERE, "warehouse.pgm"), "wb") as f:
        f.write(b"P5\n# swarmform warehouse map, 0.5 m per pixel\n100 100\n255\n")
        f.write(bytes(v for row in img for v in row))
    with open(os.path.join(HERE, "warehouse.yaml"), "w") as f:
        f.write("image: warehouse.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")


def rooms():
    n = 64
    g = [["." for _ in range(n)] for _ in range(n)]
    for i in range(n):
        g[0][i] = g[n - 1][i] = g[i][0] = g[i][n - 1] = "@"
    # A cross of walls (row 31-32, column 31-32) with 10-cell doorways.
    for i in range(n):
        for k in (31, 32):
            g[k][i] = "@"
            g[i][k] = "@"
    for i in list(range(10, 20)) + list(range(44, 54)):
        for k in (31, 32):
            g[k][i] = "."
            g[i][k] = "."
    for i in range(28, 36):  # keep the centre of the cross solid
        for k in range(28, 36):
            if 31 <= i <= 32 or 31 <= k <= 32:
                g[i][k] = "@"
    # A few trees in the lower-left room, away from the start.
    for r, c in ((40, 22), (36, 26), (44, 26)):
        g[r][c] = "T"
    with open(os.path.join(HERE, "rooms64.map"), "w") as f:
        f.write("type octile\nheight %d\nwidth %d\nmap\n" % (n, n))
        for row in g:
            f.write("".join(row) + "\n")
    return g


def octile_lengths(g, sx, sy):
    """Dijkstra from (column sx, row sy) over the free cells ('.'): {(x, y): length}."""
    h, w = len(g), len(g[0])
    free = lambda x, y: 0 <= x < w and 0 <= y < h and g[y][x] == "."
    dist = {(sx, sy): 0.0}
    heap = [(0.0, sx, sy)]
    while heap:
        d, x, y = heapq.heappop(heap)
        if d > dist[(x, y)]:
            continue
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if (dx, dy) == (0, 0) or not free(x + dx, y + dy):
                    continue
                if dx and dy and not (free(x + dx, y) and free(x, y + dy)):
                    continue  # no corner cutting
                nd = d + (math.sqrt(2.0) if dx and dy else 1.0)
                if nd < dist.get((x + dx, y + dy), math.inf):
                    dist[(x + dx, y + dy)] = nd
                    heapq.heappush(heap, (nd, x + dx, y + dy))
    return dist


def rooms_scen(g, count=16):
    free = [(x, y) for y in range(len(g)) for x in range(len(g[0])) if g[y][x] == "."]
    state = 2026

    def draw():
        nonlocal state
        state = (state * 6364136223846793005 + 1442695040888963407) % (1 << 64)
        return free[(state >> 33) % len(free)]
    with open(os.path.join(HERE, "rooms64.map.scen"), "w") as f:
        f.write("version 1\n")
        for _ in range(count):
            (sx, sy), (gx, gy) = draw(), draw()
            opt = octile_lengths(g, sx, sy)[(gx, gy)]
            f.write("%d\trooms64.map\t%d\t%d\t%d\t%d\t%d\t%d\t%.8f\n"
                    % (int(opt // 4), len(g[0]), len(g), sx, sy, gx, gy, opt))


if __name__ == "__main__":
    campus()
    warehouse()
    rooms_scen(rooms())
