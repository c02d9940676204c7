"""A planner written in Python: 8-connected A* on a grid of cells whose centres keep the clearance.

Registered as ``py_grid_astar``; used by the test suite and the example notebook to show a Python
planner beside the C++ grid A* (a C++ planner does the same work some hundred times faster).
"""
import heapq
import math

import numpy as np

import swarmform


class PyGridAStar(swarmform.Planner):
    """8-connected A* on 1 m cells (Python), straight-line segments checked with the world."""
    id = "py_grid_astar"
    resolution = 1.0

    def plan(self, request):
        x0, y0, x1, y1 = self.space.bounds
        h = self.resolution
        w, hgt = int(math.floor((x1 - x0) / h)), int(math.floor((y1 - y0) / h))
        r = request.clearance

        def centre(c):
            return (x0 + (c[0] + 0.5) * h, y0 + (c[1] + 0.5) * h)

        free = {}

        def ok(c):
            if c not in free:
                free[c] = 0 <= c[0] < w and 0 <= c[1] < hgt and self.space.disc_free(*centre(c), r)
            return free[c]

        def cell(p):
            return (int((p[0] - x0) / h), int((p[1] - y0) / h))

        start, goal = cell(request.start), cell(request.goal)
        if not ok(start) or not ok(goal):
            return None
        steps = [(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if dx or dy]
        g = {start: 0.0}
        parent = {start: None}
        heap = [(0.0, start)]
        while heap:
            _, c = heapq.heappop(heap)
            if c == goal:
                break
            for dx, dy in steps:
                n = (c[0] + dx, c[1] + dy)
                # No corner cutting: a diagonal step needs both side cells free.
                if not ok(n) or (dx and dy and not (ok((c[0] + dx, c[1])) and ok((c[0], c[1] + dy)))):
                    continue
                cost = g[c] + math.hypot(dx, dy) * h
                if cost < g.get(n, math.inf):
                    g[n] = cost
                    parent[n] = c
                    hx, hy = abs(n[0] - goal[0]), abs(n[1] - goal[1])
                    heapq.heappush(heap, (cost + (max(hx, hy) + (math.sqrt(2) - 1) * min(hx, hy)) * h, n))
        if goal not in parent:
            return None
        cells = []
        c = goal
        while c is not None:
            cells.append(c)
            c = parent[c]
        pts = [request.start] + [centre(c) for c in reversed(cells[1:-1])] + [request.goal]
        # Shortcut: from each kept point, the farthest later point in straight sight.
        out = [pts[0]]
        i = 0
        while i < len(pts) - 1:
            j = len(pts) - 1
            while j > i + 1 and not self.space.segment_free(pts[i], pts[j], r):
                j -= 1
            out.append(pts[j])
            i = j
        return np.array(out)


swarmform.register_planner(PyGridAStar)
