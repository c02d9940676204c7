"""A controller written in Python: every agent is given one cell of the shape and flies to it.

Registered as ``py_assign``. At the first step the shape's black cells are thinned to N evenly
spread ones (farthest-point sampling) and matched to the agents (each agent takes the nearest free
one, in order of distance); then each agent tracks its carrot on the path plus its cell's offset in
the layer, and is pushed away from neighbours and obstacles closer than r_avoid. A prototype of a
law, for the Python controller API; the C++ controllers are the real ones.
"""
import numpy as np

import swarmform


def _spread(cells, n):
    chosen = [int(np.argmin(np.linalg.norm(cells - cells.mean(axis=0), axis=1)))]
    d = np.linalg.norm(cells - cells[chosen[0]], axis=1)
    for _ in range(n - 1):
        k = int(np.argmax(d))
        chosen.append(k)
        d = np.minimum(d, np.linalg.norm(cells - cells[k], axis=1))
    return cells[chosen]


class AssignmentLaw:
    def __init__(self, gain=2.0, repulsion=3.0):
        self.gain = gain
        self.repulsion = repulsion
        self.offsets = None

    def __call__(self, s):
        p = s.position
        n = len(p)
        if self.offsets is None or len(self.offsets) != n:
            targets = _spread(s.cells, n)
            rel = p - p.mean(axis=0)
            free = list(range(n))
            offsets = np.zeros((n, 2))
            # Greedy matching by the agents' place in the swarm (deterministic: no random tie-break).
            for i in np.argsort(-np.linalg.norm(rel, axis=1), kind="stable"):
                k = min(free, key=lambda j: float(np.sum((targets[j] - rel[i]) ** 2)))
                free.remove(k)
                offsets[i] = targets[k]
            self.offsets = offsets
        heading = s.layer_pose[:, 2]
        c, si = np.cos(heading), np.sin(heading)
        off = np.stack([c * self.offsets[:, 0] - si * self.offsets[:, 1],
                        si * self.offsets[:, 0] + c * self.offsets[:, 1]], axis=1)
        v = self.gain * (s.target + off - p)
        # Pairwise repulsion within r_avoid (N is small in a prototype: O(N^2) is fine).
        d = p[:, None, :] - p[None, :, :]
        dist = np.linalg.norm(d, axis=2)
        np.fill_diagonal(dist, np.inf)
        close = dist < s.r_avoid
        push = np.where(close, s.r_avoid / np.maximum(dist, 1e-6) - 1.0, 0.0)
        v += self.repulsion * np.sum(push[:, :, None] * d / np.maximum(dist, 1e-6)[:, :, None], axis=1)
        near = s.obstacle_distance < s.r_avoid
        away = p - s.obstacle_point
        norm = np.maximum(np.linalg.norm(away, axis=1), 1e-6)
        v[near] += (self.repulsion * 4 * (s.r_avoid / np.maximum(s.obstacle_distance[near], 1e-3) - 1.0) /
                    norm[near])[:, None] * away[near]
        return v


swarmform.register_controller("py_assign", AssignmentLaw(), "flies each agent to its own cell (Python prototype)")
