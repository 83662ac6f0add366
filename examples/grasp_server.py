#!/usr/bin/env python3
"""A grasp generator that is a process (docs/protocol.md), in plain Python: no numpy, no graspsim.

    perception:
      grasp_generator: {process: [python3, ../examples/grasp_server.py], timeout_s: 5}

graspsim writes one JSON request a line on stdin and reads one JSON answer a line on stdout (the
protocol's version 1). For the target, this proposes level side grasps around a cylinder's axis
(or across a box's faces) at its middle height, ranked by how directly they come from the robot's
base, and skips those wider than the gripper opens. It reads the cloud's header to say in a note
how many points it was given, the way a learned generator would read the points themselves.

    python3 examples/grasp_server.py --selftest    # answers a request of its own
"""
import json
import math
import sys

PROTOCOL_VERSION = 1
CLEARANCE = 0.006  # m the fingers need beyond the object's width


def rotate(q, v):
    """The vector v turned by the unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q
    # v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    ux = (y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0])
    uux = (y * ux[2] - z * ux[1], z * ux[0] - x * ux[2], x * ux[1] - y * ux[0])
    return [v[i] + 2 * w * ux[i] + 2 * uux[i] for i in range(3)]


def quaternion_of(x_axis, y_axis, z_axis):
    """The unit quaternion (w, x, y, z) of the rotation whose columns are the three axes."""
    m = [[x_axis[r], y_axis[r], z_axis[r]] for r in range(3)]
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 2 * math.sqrt(trace + 1)
        q = (0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s)
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2 * math.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = ((m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s)
    elif m[1][1] > m[2][2]:
        s = 2 * math.sqrt(1 + m[1][1] - m[0][0] - m[2][2])
        q = ((m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s)
    else:
        s = 2 * math.sqrt(1 + m[2][2] - m[0][0] - m[1][1])
        q = ((m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s)
    n = math.sqrt(sum(c * c for c in q))
    return [c / n for c in q]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def cloud_points(cloud):
    """The vertex count in the PLY file's header (the points themselves follow it, binary)."""
    with open(cloud["file"], "rb") as f:
        for raw in f:
            line = raw.decode("ascii", "replace").strip()
            if line.startswith("element vertex"):
                return int(line.split()[2])
            if line == "end_header":
                break
    return 0


def side_grasps(request):
    target = request["target"]
    q = target["quaternion_wxyz"]
    up = rotate(q, [0, 0, 1])
    centre, size = target["center"], target["size"]
    base = request["robot_base"]["position"]
    stroke = request["gripper"]["max_stroke"]
    to_base = [base[0] - centre[0], base[1] - centre[1]]
    norm = math.hypot(*to_base) or 1.0
    to_base = [to_base[0] / norm, to_base[1] / norm]
    # The TCP 5 cm below the top (or at mid-height on a short object), on the axis.
    below_top = min(0.05, 0.5 * size[2])
    tcp = [centre[i] + (0.5 * size[2] - below_top) * up[i] for i in range(3)]
    if target["shape"] == "cylinder":
        directions = [(2 * math.pi * k / 16, size[0]) for k in range(16)]
    else:  # across each pair of faces, from both sides
        x_axis = rotate(q, [1, 0, 0])
        yaw0 = math.atan2(x_axis[1], x_axis[0])
        directions = [(yaw0 + k * math.pi / 2, size[1] if k % 2 == 0 else size[0]) for k in range(4)]
    out = []
    for yaw, width in directions:
        if width + CLEARANCE > stroke:
            continue
        approach = [math.cos(yaw), math.sin(yaw), 0.0]  # from the gripper toward the object
        closing = [-math.sin(yaw), math.cos(yaw), 0.0]
        facing = -(approach[0] * to_base[0] + approach[1] * to_base[1])  # 1: straight from the base
        out.append({
            "position": tcp,
            "quaternion_wxyz": quaternion_of(cross(closing, approach), closing, approach),
            "width": width,
            "score": round(0.5 + 0.5 * facing, 6),
        })
    return out


def answer(request):
    if request.get("version") != PROTOCOL_VERSION:
        return {"id": request.get("id"), "error": "grasp_server speaks version %d, got %r"
                % (PROTOCOL_VERSION, request.get("version"))}
    candidates = side_grasps(request)
    notes = ["grasp_server: %d candidates on a %s, from a cloud of %d points"
             % (len(candidates), request["target"]["shape"], cloud_points(request["cloud"]))]
    return {"id": request["id"], "candidates": candidates, "notes": notes}


def selftest():
    import os
    import tempfile
    with tempfile.NamedTemporaryFile("wb", suffix=".ply", delete=False) as f:
        f.write(b"ply\nformat binary_little_endian 1.0\nelement vertex 0\nend_header\n")
    request = {"version": 1, "id": 1, "seed": 0,
               "target": {"shape": "cylinder", "center": [0.5, 0, 0.05], "quaternion_wxyz": [1, 0, 0, 0],
                          "size": [0.06, 0.06, 0.1]},
               "robot_base": {"position": [0, 0, 0], "quaternion_wxyz": [1, 0, 0, 0]},
               "gripper": {"max_stroke": 0.085}, "cloud": {"file": f.name}}
    got = answer(request)
    os.unlink(f.name)
    best = max(got["candidates"], key=lambda c: c["score"])
    assert len(got["candidates"]) == 16 and abs(best["score"] - 1.0) < 1e-6, got
    print("grasp_server selftest: ok")


def main():
    if sys.argv[1:] == ["--selftest"]:
        selftest()
        return
    for line in sys.stdin:
        try:
            reply = answer(json.loads(line))
        except (ValueError, KeyError, TypeError) as e:
            reply = {"id": None, "error": "grasp_server: %s: %s" % (type(e).__name__, e)}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
