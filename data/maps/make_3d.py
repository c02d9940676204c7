#!/usr/bin/env python3
"""Writes the 3D assets of data/scenarios/city3d.yaml beside this script (idempotent):

hut.stl: a closed house (a unit cube with a pyramid roof, 10 m x 10 m x 15 m once scaled in the
scenario); canopy.bt: an OctoMap binary tree of 2 m voxels filling [0, 4]^3 (a clump of foliage).
Both are written by hand from their formats' definitions: no downloaded data.
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))

# The unit cube's corners (index = x + 2y + 4z) and the roof's apex above its centre.
V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)] + [(0.5, 0.5, 1.5)]
FACES = [
    (0, 2, 3), (0, 3, 1),  # floor
    (0, 1, 5), (0, 5, 4), (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5),  # walls
    (4, 5, 8), (5, 7, 8), (7, 6, 8), (6, 4, 8),  # roof
]
lines = ["solid hut"]
for f in FACES:
    lines += ["  facet normal 0 0 0", "    outer loop"] + ["      vertex %g %g %g" % V[i] for i in f]
    lines += ["    endloop", "  endfacet"]
lines.append("endsolid hut")
with open(os.path.join(HERE, "hut.stl"), "w") as out:
    out.write("\n".join(lines) + "\n")

# OctoMap binary: two bytes per node (two bits per child: 01 occupied leaf, 11 inner), inner children
# depth first; child bit 0 is +x, bit 1 +y, bit 2 +z, the root centred on the origin. The root's child 7
# then child 0 fourteen times reach the node over [0, 2 res]^3, whose 8 children are occupied leaves.
data = bytes([0x00, 0xC0]) + bytes([0x03, 0x00]) * 14 + bytes([0xAA, 0xAA])
with open(os.path.join(HERE, "canopy.bt"), "wb") as out:
    out.write(b"# Octomap OcTree binary file\nid OcTree\nsize 24\nres 2\ndata\n" + data)
