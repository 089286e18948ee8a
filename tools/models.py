#!/usr/bin/env python3
"""Writes the example model files in examples/models/ (run from the
repository root): a torus as an OBJ file of quads, wound counter-clockwise
seen from outside, in two usemtl groups (the inner and outer halves of the
ring). The output is deterministic: %.6f coordinates."""
import math

def torus(path, R=1.0, r=0.35, nu=48, nv=24):
    out = ["# torus: R %g, r %g, %d x %d quads (tools/models.py)" % (R, r, nu, nv), "o torus"]
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            x = (R + r * math.cos(v)) * math.cos(u)
            z = (R + r * math.cos(v)) * math.sin(u)
            y = r * math.sin(v)
            out.append("v %.6f %.6f %.6f" % (x, y, z))
    def idx(i, j):
        return (i % nu) * nv + (j % nv) + 1
    for group, js in (("outer", [j for j in range(nv) if math.cos(2 * math.pi * (j + 0.5) / nv) >= 0]),
                      ("inner", [j for j in range(nv) if math.cos(2 * math.pi * (j + 0.5) / nv) < 0])):
        out.append("usemtl " + group)
        for i in range(nu):
            for j in js:
                # (i, j) -> (i, j+1) -> (i+1, j+1) -> (i+1, j): outward normal
                out.append("f %d %d %d %d" % (idx(i, j), idx(i, j + 1), idx(i + 1, j + 1), idx(i + 1, j)))
    open(path, "w").write("\n".join(out) + "\n")

torus("examples/models/torus.obj")
