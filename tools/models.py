#!/usr/bin/env python3
"""Writes the example model files in examples/models/ (run from the
repository root), wound counter-clockwise seen from outside:
- torus.obj: a torus of quads in two usemtl groups (the inner and outer
  halves of the ring), %.6f coordinates;
- icosphere.ply: an icosahedron subdivided twice onto the unit sphere (320
  faces), binary little-endian, each vertex with its normal (which the
  library reads past) and a uchar-counted int list per face.
The output is deterministic."""
import math
import struct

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

def icosphere(path, levels=2):
    t = (1 + 5 ** 0.5) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
             (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    def unit(v):
        l = math.sqrt(sum(x * x for x in v))
        return tuple(x / l for x in v)
    verts = [unit(v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
             (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mids, out = {}, []
        def mid(a, b):
            k = (min(a, b), max(a, b))
            if k not in mids:
                verts.append(unit(tuple((verts[a][i] + verts[b][i]) / 2 for i in range(3))))
                mids[k] = len(verts) - 1
            return mids[k]
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = out
    head = ("ply\nformat binary_little_endian 1.0\ncomment icosphere, %d faces (tools/models.py)\n"
            "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
            "property float nx\nproperty float ny\nproperty float nz\n"
            "element face %d\nproperty list uchar int vertex_indices\nend_header\n") % (len(faces), len(verts), len(faces))
    body = b"".join(struct.pack("<6f", *(v + v)) for v in verts)
    body += b"".join(struct.pack("<B3i", 3, *f) for f in faces)
    open(path, "wb").write(head.encode("ascii") + body)

torus("examples/models/torus.obj")
icosphere("examples/models/icosphere.ply")
