#!/usr/bin/env python3
"""Writes the bundled mesh objects of models/objects/ (committed; run again only to change them).

    python3 tools/make_object_meshes.py models/objects

Every object stands on z = 0 with its main axis on z, in metres. Each is a closed, outward
oriented surface, so that graspsim measures its volume and inertia exactly, and each comes in
another file format so that the assimp path is exercised by the bundled scenarios:

  bottle.obj        body, shoulder, neck and cap: one surface of revolution (nearly convex: it
                    collides as its hull)
  mug.glb           a cup (hollow, 4 mm wall) with a handle; glTF binary, y up as glTF
                    requires (graspsim turns it z up)
  mug_body.stl,     its pre-decomposed convex collision parts: the cup as a solid cylinder and
  mug_handle_N.stl  the handle in 6 segments (binary STL)
  cereal_box.ply    a box, ascii PLY
"""
import json
import math
import os
import struct
import sys

SEGMENTS = 64  # around the axis


def revolve(profile):
    """A closed surface from a profile [(r, z)] running from the bottom centre to the top centre
    (r = 0 at both ends), counter-clockwise seen from outside."""
    verts, faces = [], []
    rings = []
    for r, z in profile:
        if r == 0:
            rings.append([len(verts)])
            verts.append((0.0, 0.0, z))
            continue
        ring = []
        for k in range(SEGMENTS):
            a = 2 * math.pi * k / SEGMENTS
            ring.append(len(verts))
            verts.append((r * math.cos(a), r * math.sin(a), z))
        rings.append(ring)
    for lower, upper in zip(rings, rings[1:]):
        for k in range(SEGMENTS):
            k1 = (k + 1) % SEGMENTS
            if len(lower) == 1:
                faces.append((lower[0], upper[k1], upper[k]))
            elif len(upper) == 1:
                faces.append((lower[k], lower[k1], upper[0]))
            else:
                faces.append((lower[k], lower[k1], upper[k1]))
                faces.append((lower[k], upper[k1], upper[k]))
    return verts, faces


def orient_outward(verts, faces):
    """Flips every face when the signed volume is negative (the profile ran the other way)."""
    vol = 0.0
    for a, b, c in faces:
        ax, ay, az = verts[a]
        bx, by, bz = verts[b]
        cx, cy, cz = verts[c]
        vol += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6
    if vol < 0:
        faces = [(a, c, b) for a, b, c in faces]
    return faces


def torus_arc(centre_x, centre_z, major, minor, start, stop, n_arc, n_tube=16, capped=True):
    """A tube of radius `minor` along an arc of radius `major` in the x-z plane about
    (centre_x, 0, centre_z), from angle start to stop (radians, 0 = +x), with flat end caps."""
    verts, faces = [], []
    rings = []
    for i in range(n_arc + 1):
        t = start + (stop - start) * i / n_arc
        cx, cz = centre_x + major * math.cos(t), centre_z + major * math.sin(t)
        nx, nz = math.cos(t), math.sin(t)  # radial in the arc plane
        ring = []
        for j in range(n_tube):
            p = 2 * math.pi * j / n_tube
            ring.append(len(verts))
            verts.append((cx + minor * math.cos(p) * nx, minor * math.sin(p), cz + minor * math.cos(p) * nz))
        rings.append(ring)
    for r0, r1 in zip(rings, rings[1:]):
        for j in range(n_tube):
            j1 = (j + 1) % n_tube
            faces.append((r0[j], r0[j1], r1[j1]))
            faces.append((r0[j], r1[j1], r1[j]))
    if capped:
        for ring, flip in ((rings[0], True), (rings[-1], False)):
            centre = len(verts)
            xs = [verts[k] for k in ring]
            verts.append(tuple(sum(v[d] for v in xs) / len(xs) for d in range(3)))
            for j in range(n_tube):
                a, b = ring[j], ring[(j + 1) % n_tube]
                faces.append((centre, b, a) if flip else (centre, a, b))
    return verts, orient_outward(verts, faces)


def merge(*meshes):
    verts, faces = [], []
    for v, f in meshes:
        base = len(verts)
        verts += v
        faces += [(a + base, b + base, c + base) for a, b, c in f]
    return verts, faces


def box(sx, sy, sz):
    v = [(x * sx / 2, y * sy / 2, z * sz) for z in (0, 1) for y in (-1, 1) for x in (-1, 1)]
    f = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4),
         (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5)]
    return v, orient_outward(v, f)


def write_obj(path, mesh, comment):
    verts, faces = mesh
    with open(path, "w") as out:
        out.write(f"# {comment}\n# written by tools/make_object_meshes.py; metres, z up\n")
        for x, y, z in verts:
            out.write(f"v {x:.6f} {y:.6f} {z:.6f}\n")
        for a, b, c in faces:
            out.write(f"f {a + 1} {b + 1} {c + 1}\n")


def write_ply(path, mesh, comment):
    verts, faces = mesh
    with open(path, "w") as out:
        out.write("ply\nformat ascii 1.0\n")
        out.write(f"comment {comment}; written by tools/make_object_meshes.py; metres, z up\n")
        out.write(f"element vertex {len(verts)}\nproperty float x\nproperty float y\nproperty float z\n")
        out.write(f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
        for x, y, z in verts:
            out.write(f"{x:.6f} {y:.6f} {z:.6f}\n")
        for a, b, c in faces:
            out.write(f"3 {a} {b} {c}\n")


def write_stl(path, mesh, comment):
    verts, faces = mesh
    with open(path, "wb") as out:
        out.write(comment.encode()[:80].ljust(80, b" "))
        out.write(struct.pack("<I", len(faces)))
        for a, b, c in faces:
            pa, pb, pc = verts[a], verts[b], verts[c]
            u = [pb[i] - pa[i] for i in range(3)]
            w = [pc[i] - pa[i] for i in range(3)]
            n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
            norm = math.sqrt(sum(x * x for x in n)) or 1.0
            out.write(struct.pack("<3f", *(x / norm for x in n)))
            for p in (pa, pb, pc):
                out.write(struct.pack("<3f", *p))
            out.write(b"\0\0")


def write_glb(path, mesh):
    verts, faces = mesh
    verts = [(x, z, -y) for x, y, z in verts]  # glTF is y up
    positions = b"".join(struct.pack("<3f", *v) for v in verts)
    indices = b"".join(struct.pack("<3I", *f) for f in faces)
    lo = [min(v[i] for v in verts) for i in range(3)]
    hi = [max(v[i] for v in verts) for i in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "graspsim tools/make_object_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "mug"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [{"byteLength": len(positions) + len(indices)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices), "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(verts), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5125, "count": 3 * len(faces), "type": "SCALAR"},
        ],
    }
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary = positions + indices
    binary += b"\0" * (-len(binary) % 4)
    with open(path, "wb") as out:
        out.write(struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(binary)))
        out.write(struct.pack("<I4s", len(text), b"JSON") + text)
        out.write(struct.pack("<I4s", len(binary), b"BIN\0") + binary)


def main(folder):
    os.makedirs(folder, exist_ok=True)
    # Bottle: body radius 33 mm to 130 mm, shoulder to the 13 mm neck at 175 mm, cap 15 mm
    # wide from 205 to 225 mm.
    profile = [(0, 0.0), (0.031, 0.0), (0.033, 0.002), (0.033, 0.130)]
    for i in range(1, 9):  # the shoulder, a quarter sine from the body to the neck
        t = i / 8
        profile.append((0.013 + 0.020 * math.cos(t * math.pi / 2), 0.130 + 0.045 * t))
    profile += [(0.013, 0.205), (0.015, 0.205), (0.015, 0.225), (0, 0.225)]
    v, f = revolve(profile)
    write_obj(os.path.join(folder, "bottle.obj"), (v, orient_outward(v, f)), "bottle: 66 mm body, 225 mm tall")

    # Mug: a cup of outer radius 38 mm, 95 mm tall, 4 mm wall, 6 mm bottom; a handle tube of
    # 6 mm radius on an arc of 25 mm radius centred 6 mm outside the wall at mid-height.
    r_out, r_in, height, bottom = 0.038, 0.034, 0.095, 0.006
    cup = revolve([(0, 0.0), (r_out, 0.0), (r_out, height), (r_in, height), (r_in, bottom), (0, bottom)])
    cup = (cup[0], orient_outward(*cup))
    handle_centre_x, handle_centre_z, major, minor = r_out + 0.006, 0.050, 0.025, 0.006
    # The arc meets the wall where x = r_out - 1 mm: angle from the arc centre.
    reach = math.acos((r_out - 0.001 - handle_centre_x) / major)
    handle = torus_arc(handle_centre_x, handle_centre_z, major, minor, -reach, reach, 24)
    write_glb(os.path.join(folder, "mug.glb"), merge(cup, handle))
    body = revolve([(0, 0.0), (r_out, 0.0), (r_out, height), (0, height)])
    write_stl(os.path.join(folder, "mug_body.stl"), (body[0], orient_outward(*body)), "mug body (convex part)")
    parts = 6
    for p in range(parts):
        a0 = -reach + 2 * reach * p / parts
        a1 = -reach + 2 * reach * (p + 1) / parts
        # One step of the arc with an 8-sided tube: a convex prism.
        segment = torus_arc(handle_centre_x, handle_centre_z, major, minor, a0, a1, 1, n_tube=8)
        write_stl(os.path.join(folder, f"mug_handle_{p}.stl"), segment, f"mug handle segment {p} (convex part)")

    write_ply(os.path.join(folder, "cereal_box.ply"), box(0.060, 0.190, 0.250), "cereal box 60 x 190 x 250 mm")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "models/objects")
