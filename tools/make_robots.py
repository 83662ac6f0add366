#!/usr/bin/env python3
"""Writes the robot models of models/ that stand for users' arms, and the lint traps of
tests/fixtures/lint/ (run from anywhere; the files are committed):

ur5e_yframes/  the bundled UR5e (the same kinematics, masses and collision shapes) written as a
               user's model from another project would be: URDF-style link frames (joints about
               local y or z, one axis flipped, one joint off its body's origin), its own names,
               position actuators with forceranges, OBJ meshes in meshes/ through a relative
               meshdir, an <include>d gripper, a keyframe, one joint without armature, and no tcp
               site (the scenario gives the TCP as a body and an offset).
generic6r/     a 6R arm that is not UR-type (a spherical wrist on an elbow with an offset), with
               the same gripper: numeric IK.
generic7r/     a redundant 7R arm (shoulder, upper-arm roll, elbow with an offset, forearm roll,
               spherical wrist) with the same gripper: numeric IK; as MJCF and as URDF.

Pure Python (no numpy) so that it runs on a bare Debian 12.
"""
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = os.path.join(ROOT, "models")
LINT = os.path.join(ROOT, "tests", "fixtures", "lint")


# ---- small rigid-transform algebra: 4x4 lists ----------------------------------------------

def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def inv(t):
    r = [[t[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(r[i][k] * t[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [p[0]], r[1] + [p[1]], r[2] + [p[2]], [0, 0, 0, 1]]


def trans(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]


def rot(axis, angle):
    x, y, z = axis
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / n, y / n, z / n
    c, s, C = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s, 0],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s, 0],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C, 0],
            [0, 0, 0, 1]]


def dh(theta, d, a, alpha):
    return matmul(matmul(matmul(rot((0, 0, 1), theta), trans(0, 0, d)), trans(a, 0, 0)), rot((1, 0, 0), alpha))


def apply(t, p):
    return [sum(t[i][k] * p[k] for k in range(3)) + t[i][3] for i in range(3)]


def rotate(t, v):
    return [sum(t[i][k] * v[k] for k in range(3)) for i in range(3)]


def quat(t):
    """w x y z of the rotation part."""
    m = t
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        w, x, y, z = 0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2
        w, x, y, z = (m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s
    elif m[1][1] > m[2][2]:
        s = math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2
        w, x, y, z = (m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s
    else:
        s = math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2
        w, x, y, z = (m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s
    return [w, x, y, z]


def g(v):
    return " ".join("%.17g" % (0.0 if abs(x) < 1e-15 else x) for x in v)


def frame_mapping(local_axis, world_axis):
    """The rotation (a signed permutation, det +1, nearest the identity) taking local_axis to
    world_axis; both are +-unit vectors along coordinate axes."""
    best, best_trace = None, -10
    import itertools
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1, -1), repeat=3):
            r = [[0.0] * 3 for _ in range(3)]
            for i in range(3):
                r[i][perm[i]] = signs[i]
            det = (r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
                   + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]))
            if det != 1:
                continue
            mapped = [sum(r[i][k] * local_axis[k] for k in range(3)) for i in range(3)]
            if max(abs(mapped[i] - world_axis[i]) for i in range(3)) > 1e-9:
                continue
            trace = r[0][0] + r[1][1] + r[2][2]
            if trace > best_trace:
                best, best_trace = r, trace
    assert best is not None, (local_axis, world_axis)
    return [best[0] + [0], best[1] + [0], best[2] + [0], [0, 0, 0, 1]]


# ---- meshes ---------------------------------------------------------------------------------

def cylinder_obj(p0, p1, radius, caps, segments=24):
    """A closed cylinder (or a capsule when caps) from p0 to p1, as OBJ text in the frame of p0/p1."""
    ax = [p1[i] - p0[i] for i in range(3)]
    length = math.sqrt(sum(a * a for a in ax))
    u = [a / length for a in ax]
    helper = [1, 0, 0] if abs(u[0]) < 0.9 else [0, 1, 0]
    v = [u[1] * helper[2] - u[2] * helper[1], u[2] * helper[0] - u[0] * helper[2], u[0] * helper[1] - u[1] * helper[0]]
    nv = math.sqrt(sum(a * a for a in v))
    v = [a / nv for a in v]
    w = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    rings = []  # (offset along u from p0, radius)
    cap_rings = 4 if caps else 0
    for k in range(cap_rings, 0, -1):
        a = (math.pi / 2) * k / (cap_rings + 1)
        rings.append((-radius * math.sin(a), radius * math.cos(a)))
    rings += [(0.0, radius), (length, radius)]
    for k in range(1, cap_rings + 1):
        a = (math.pi / 2) * k / (cap_rings + 1)
        rings.append((length + radius * math.sin(a), radius * math.cos(a)))
    verts, faces = [], []
    for s, r in rings:
        for j in range(segments):
            t = 2 * math.pi * j / segments
            verts.append([p0[i] + s * u[i] + r * (math.cos(t) * v[i] + math.sin(t) * w[i]) for i in range(3)])
    bottom_tip = [p0[i] - (radius if caps else 0) * u[i] for i in range(3)]
    top_tip = [p1[i] + (radius if caps else 0) * u[i] for i in range(3)]
    verts += [bottom_tip, top_tip]
    nb, nt = len(verts) - 1, len(verts)  # 1-based indices of the tips
    for ring in range(len(rings) - 1):
        for j in range(segments):
            a = ring * segments + j + 1
            b = ring * segments + (j + 1) % segments + 1
            faces.append((a, b, b + segments))
            faces.append((a, b + segments, a + segments))
    last = (len(rings) - 1) * segments
    for j in range(segments):
        faces.append((nb, (j + 1) % segments + 1, j + 1))
        faces.append((nt, last + j + 1, last + (j + 1) % segments + 1))
    lines = ["# generated by tools/make_robots.py"]
    lines += ["v " + g(p) for p in verts]
    lines += ["f %d %d %d" % f for f in faces]
    return "\n".join(lines) + "\n"


# ---- the UR5e -------------------------------------------------------------------------------

UR5E_DH = [  # d, a, alpha
    (0.1625, 0, math.pi / 2), (0, -0.425, 0), (0, -0.3922, 0),
    (0.1333, 0, math.pi / 2), (0.0997, 0, -math.pi / 2), (0.0996, 0, 0)]

# The bundled model's links (models/ur5e_gripper.xml), in its body frames = DH frames i-1:
# mass, centre of mass, diagonal inertia, and geoms (name, type, fromto, radius).
UR5E_LINKS = [
    (3.761, (0, -0.00193, 0.13689), (0.0104, 0.0104, 0.0068), [("shoulder", "cylinder", (0, 0, 0.09, 0, 0, 0.16), 0.06)]),
    (8.058, (-0.2125, 0, 0.11336), (0.0118, 0.1272, 0.1272),
     [("shoulder_housing", "cylinder", (0, 0, -0.065, 0, 0, 0.19), 0.06), ("upper_arm", "capsule", (-0.06, 0, 0.138, -0.37, 0, 0.138), 0.054)]),
    (2.846, (-0.2422, 0, 0.0265), (0.00228, 0.0376, 0.0376),
     [("elbow_housing", "cylinder", (0, 0, -0.03, 0, 0, 0.19), 0.05), ("forearm", "capsule", (-0.06, 0, 0.01, -0.3922, 0, 0.01), 0.038)]),
    (1.37, (0, -0.01634, 0.1315), (0.00219, 0.00219, 0.0011), [("wrist_1", "cylinder", (0, 0, 0, 0, 0, 0.17), 0.04)]),
    (1.3, (0, 0.01634, 0.0979), (0.00208, 0.00208, 0.00104), [("wrist_2", "cylinder", (0, 0, 0.04, 0, 0, 0.135), 0.04)]),
    (0.365, (0, 0, 0.098441), (0.000195, 0.000195, 0.000292), [("wrist_3", "cylinder", (0, 0, 0.045, 0, 0, 0.0946), 0.038)]),
]
UR5E_LIMITS = [6.283185, 6.283185, 3.141593, 6.283185, 6.283185, 6.283185]
UR5E_TORQUE = [150, 150, 150, 28, 28, 28]


def inertia_in(r, diag):
    """The inertia tensor diag(diag) of one frame, in a frame rotated by r (3x3 part of a 4x4
    taking new-frame vectors to old-frame ones): I_new = R^T I R."""
    full = [[sum(r[k][i] * diag[k] * r[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return [full[0][0], full[1][1], full[2][2], full[0][1], full[0][2], full[1][2]]


GRIPPER = '''<mujoco>
  <!-- The parallel-jaw gripper, renamed; included by ur5e_yframes.xml and generic6r.xml. -->
  <default>
    <default class="hand">
      <geom type="box" contype="1" conaffinity="1" condim="3" rgba="0.15 0.15 0.17 1" group="0"/>
      <joint type="slide" limited="true" range="0 0.0425" damping="100" armature="0.01"/>
      <default class="hand_pad">
        <geom condim="4" friction="1.0 0.01 0.001" solref="0.002 1" solimp="0.95 0.99 0.001"
              priority="1" rgba="0.25 0.25 0.28 1"/>
      </default>
    </default>
  </default>
  <tendon>
    <fixed name="hand_opening">
      <joint joint="left_slide" coef="1"/>
      <joint joint="right_slide" coef="1"/>
    </fixed>
  </tendon>
  <equality>
    <joint name="hand_coupling" joint1="right_slide" joint2="left_slide" polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>
  <actuator>
    <motor name="hand_motor" tendon="hand_opening" ctrllimited="true" ctrlrange="-100 100"/>
  </actuator>
</mujoco>
'''

HAND_BODY = '''<body name="hand" childclass="hand">
  <inertial pos="0 0 0.04" mass="0.5" diaginertia="0.00091 0.00031 0.00081"/>
  <geom name="hand_coupling" type="cylinder" fromto="0 0 0 0 0 0.03" size="0.038"/>
  <geom name="palm" pos="0 0 0.05" size="0.025 0.065 0.02"/>
  <body name="left_finger" pos="0 0 0.07">
    <joint name="left_slide" axis="0 1 0"/>
    <inertial pos="0 0.01 0.04" mass="0.05" diaginertia="2e-5 2e-5 5e-6"/>
    <geom name="left_finger" pos="0 0.011 0.035" size="0.011 0.005 0.035"/>
    <geom name="left_pad" class="hand_pad" pos="0 0.003 0.045" size="0.011 0.003 0.0175"/>
  </body>
  <body name="right_finger" pos="0 0 0.07">
    <joint name="right_slide" axis="0 -1 0"/>
    <inertial pos="0 -0.01 0.04" mass="0.05" diaginertia="2e-5 2e-5 5e-6"/>
    <geom name="right_finger" pos="0 -0.011 0.035" size="0.011 0.005 0.035"/>
    <geom name="right_pad" class="hand_pad" pos="0 -0.003 0.045" size="0.011 0.003 0.0175"/>
  </body>
</body>'''


def indent(text, n):
    return "\n".join((" " * n + line) if line else line for line in text.split("\n"))


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def ur5e_yframes():
    out = os.path.join(MODELS, "ur5e_yframes")
    # DH frames 0..6 of the bundled arm at q = 0, in the base frame (= bundled body frames).
    X = [trans(0, 0, 0)]
    for d, a, alpha in UR5E_DH:
        X.append(matmul(X[-1], dh(0, d, a, alpha)))
    # This model's joint frames: on the same axes (DH z of frame i-1), URDF-style. Joint i turns
    # about local_axis[i]; the frame sits `slide[i]` along the axis from the DH origin (the
    # shoulder and elbow offsets of URDF-style UR models).
    local_axis = [(0, 0, 1), (0, 1, 0), (0, -1, 0), (0, 1, 0), (0, 0, 1), (0, 1, 0)]
    slide = [0.0, 0.138, 0.007, 0.1333, 0.0, 0.0]
    J = []
    for i in range(6):
        z = rotate(X[i], (0, 0, 1))
        world_axis = [round(c) for c in z]
        assert max(abs(world_axis[k] - z[k]) for k in range(3)) < 1e-12
        R = frame_mapping(local_axis[i], world_axis)
        o = apply(X[i], (0, 0, 0))
        o = [o[k] + slide[i] * z[k] for k in range(3)]
        J.append(matmul(trans(*o), R))
    # Joint 5 sits 2 cm below its body's origin (<joint pos>): body 5's frame is J[4] moved up.
    body = list(J)
    body[4] = matmul(J[4], trans(0, 0, 0.02))
    joint_pos = [(0, 0, 0)] * 6
    joint_pos[4] = (0, 0, -0.02)
    tool0 = X[6]  # the flange: DH frame 6

    meshes = []
    links_xml = []
    names = ["link_1", "link_2", "link_3", "link_4", "link_5", "link_6"]
    for i in range(6):
        mass, com, diag, geoms = UR5E_LINKS[i]
        to_dh = matmul(inv(X[i]), body[i])  # this body's frame in the bundled body frame (DH i)
        com_new = apply(inv(to_dh), com)
        inertia = inertia_in(to_dh, diag)
        geom_lines = []
        for gname, gtype, fromto, radius in geoms:
            p0 = apply(inv(to_dh), fromto[:3])
            p1 = apply(inv(to_dh), fromto[3:])
            meshes.append((gname, cylinder_obj(p0, p1, radius, gtype == "capsule")))
            geom_lines.append('<geom name="%s" type="mesh" mesh="%s"/>' % (gname, gname))
        links_xml.append((names[i], body[i], com_new, mass, inertia, geom_lines))

    xml = ['<!-- Generated by tools/make_robots.py: the bundled UR5e in URDF-style frames. -->',
           '<mujoco model="ur5e_yframes">',
           '  <compiler angle="radian" meshdir="meshes"/>',
           '  <include file="hand.xml"/>',
           '  <default>',
           '    <default class="arm">',
           '      <joint type="hinge" limited="true" armature="0.1" damping="0"/>',
           '      <geom contype="1" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" rgba="0.55 0.6 0.66 1"/>',
           '    </default>',
           '  </default>',
           '  <asset>']
    xml += ['    <mesh name="%s" file="%s.obj"/>' % (n, n) for n, _ in meshes]
    xml += ['  </asset>', '  <worldbody>',
            '    <body name="base" childclass="arm">',
            '      <inertial pos="0 0 0.03" mass="4.0" diaginertia="0.0061 0.0061 0.0056"/>',
            '      <geom name="base_mesh" type="mesh" mesh="base_mesh"/>']
    meshes.insert(0, ("base_mesh", cylinder_obj((0, 0, 0), (0, 0, 0.086), 0.075, False)))
    xml.insert(xml.index('  <asset>') + 1, '    <mesh name="base_mesh" file="base_mesh.obj"/>')
    parent = trans(0, 0, 0)
    depth = 6
    for i, (name, frame, com, mass, inertia, geom_lines) in enumerate(links_xml):
        rel = matmul(inv(parent), frame)
        pad = " " * depth
        xml.append('%s<body name="%s" pos="%s" quat="%s">' % (pad, name, g(apply(rel, (0, 0, 0))), g(quat(rel))))
        armature = ' armature="0"' if i == 5 else ''
        pos = ' pos="%s"' % g(joint_pos[i]) if joint_pos[i] != (0, 0, 0) else ''
        xml.append('%s  <joint name="joint_%d" axis="%s" range="%s %s"%s%s/>' %
                   (pad, i + 1, g(local_axis[i]), g([-UR5E_LIMITS[i]]), g([UR5E_LIMITS[i]]), pos, armature))
        xml.append('%s  <inertial pos="%s" mass="%s" fullinertia="%s"/>' % (pad, g(com), g([mass]), g(inertia)))
        for line in geom_lines:
            xml.append(pad + "  " + line)
        parent = frame
        depth += 2
    rel = matmul(inv(parent), tool0)
    pad = " " * depth
    xml.append('%s<body name="tool0" pos="%s" quat="%s">' % (pad, g(apply(rel, (0, 0, 0))), g(quat(rel))))
    xml.append(indent(HAND_BODY, depth + 2))
    xml.append(pad + '</body>')
    for i in range(6, -1, -1):
        xml.append(" " * (4 + 2 * i) + "</body>")
    xml += ['  </worldbody>',
            '  <contact>',
            '    <exclude body1="link_4" body2="link_6"/>',
            '    <exclude body1="left_finger" body2="right_finger"/>',
            '  </contact>',
            '  <actuator>']
    for i in range(6):
        t = UR5E_TORQUE[i]
        xml.append('    <position name="drive_%d" joint="joint_%d" kp="1000" forcelimited="true" forcerange="%d %d"/>' %
                   (i + 1, i + 1, -t, t))
    xml += ['  </actuator>',
            '  <keyframe>',
            '    <key name="home" qpos="0 -1.5708 1.5708 -1.5708 -1.5708 0 0.04 0.04"/>',
            '  </keyframe>',
            '</mujoco>', '']
    write(os.path.join(out, "ur5e_yframes.xml"), "\n".join(xml))
    write(os.path.join(out, "hand.xml"), GRIPPER)
    for name, text in meshes:
        write(os.path.join(out, "meshes", name + ".obj"), text)
    return links_xml, body, joint_pos, local_axis, tool0


def rpy(t):
    """URDF's fixed-axis roll, pitch, yaw of a rotation: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    pitch = math.asin(max(-1.0, min(1.0, -t[2][0])))
    if abs(t[2][0]) < 1 - 1e-12:
        return [math.atan2(t[2][1], t[2][2]), pitch, math.atan2(t[1][0], t[0][0])]
    return [math.atan2(-t[1][2], t[1][1]), pitch, 0.0]


# The hand of hand.xml as URDF links: two prismatic fingers, their pads as named collision
# boxes (the scenario names them; graspsim adds the tendon, coupling and motor on conversion).
URDF_HAND = [
    '  <link name="hand">',
    '    <inertial><origin xyz="0 0 0.04"/><mass value="0.5"/><inertia ixx="0.00091" ixy="0" ixz="0" iyy="0.00031" iyz="0" izz="0.00081"/></inertial>',
    '    <collision name="hand_coupling"><origin xyz="0 0 0.015"/><geometry><cylinder radius="0.038" length="0.03"/></geometry></collision>',
    '    <collision name="palm"><origin xyz="0 0 0.05"/><geometry><box size="0.05 0.13 0.04"/></geometry></collision>',
    '  </link>',
    '  <joint name="hand_mount" type="fixed">',
    '    <parent link="tool0"/>',
    '    <child link="hand"/>',
    '  </joint>']
for side, sign in (("left", 1), ("right", -1)):
    URDF_HAND += [
        '  <link name="%s_finger">' % side,
        '    <inertial><origin xyz="0 %g 0.04"/><mass value="0.05"/><inertia ixx="2e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="5e-6"/></inertial>' % (0.01 * sign),
        '    <collision name="%s_finger"><origin xyz="0 %g 0.035"/><geometry><box size="0.022 0.01 0.07"/></geometry></collision>' % (side, 0.011 * sign),
        '    <collision name="%s_pad"><origin xyz="0 %g 0.045"/><geometry><box size="0.022 0.006 0.035"/></geometry></collision>' % (side, 0.003 * sign),
        '  </link>',
        '  <joint name="%s_slide" type="prismatic">' % side,
        '    <parent link="hand"/>',
        '    <child link="%s_finger"/>' % side,
        '    <origin xyz="0 0 0.07"/>',
        '    <axis xyz="0 %d 0"/>' % sign,
        '    <limit lower="0" upper="0.0425" effort="100" velocity="0.5"/>',
        '  </joint>']


def ur5e_urdf(built):
    """The same arm and hand as URDF, meshes shared with the
    MJCF through package://ur5e_yframes/, and one variant per lint trap in ur5e_yframes/lint/ with the line
    and fragment `graspsim lint` must report (ur5e_yframes/lint/expected.tsv)."""
    links_xml, body, joint_pos, local_axis, tool0 = built
    lines = ['<?xml version="1.0"?>',
             '<!-- Generated by tools/make_robots.py: the UR5e of ur5e_yframes.xml as URDF. -->',
             '<robot name="ur5e_yframes">',
             '  <link name="base">',
             '    <inertial><origin xyz="0 0 0.03"/><mass value="4.0"/>'
             '<inertia ixx="0.0061" ixy="0" ixz="0" iyy="0.0061" iyz="0" izz="0.0056"/></inertial>',
             '    <visual><geometry><mesh filename="package://ur5e_yframes/meshes/base_mesh.obj"/></geometry></visual>',
             '    <collision><geometry><mesh filename="package://ur5e_yframes/meshes/base_mesh.obj"/></geometry></collision>',
             '  </link>']
    parent, parent_frame = "base", trans(0, 0, 0)
    for i, (name, frame, com, mass, inertia, geom_lines) in enumerate(links_xml):
        # URDF joints sit at their link's origin: the link frame is the joint frame J (body
        # frame moved by the joint's pos).
        J = matmul(frame, trans(*joint_pos[i]))
        com_J = [com[k] - joint_pos[i][k] for k in range(3)]
        rel = matmul(inv(parent_frame), J)
        lines.append('  <link name="%s">' % name)
        lines.append('    <inertial><origin xyz="%s"/><mass value="%s"/><inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/></inertial>' %
                     (g(com_J), g([mass]), g([inertia[0]]), g([inertia[3]]), g([inertia[4]]), g([inertia[1]]), g([inertia[5]]), g([inertia[2]])))
        for gl in geom_lines:
            mesh = gl.split('mesh="')[1].split('"')[0]
            origin = '<origin xyz="%s"/>' % g([-c for c in joint_pos[i]]) if joint_pos[i] != (0, 0, 0) else ''
            for kind in ("visual", "collision"):
                lines.append('    <%s>%s<geometry><mesh filename="package://ur5e_yframes/meshes/%s.obj"/></geometry></%s>' %
                             (kind, origin, mesh, kind))
        lines.append('  </link>')
        lines.append('  <joint name="joint_%d" type="revolute">' % (i + 1))
        lines.append('    <parent link="%s"/>' % parent)
        lines.append('    <child link="%s"/>' % name)
        lines.append('    <origin xyz="%s" rpy="%s"/>' % (g(apply(rel, (0, 0, 0))), g(rpy(rel))))
        lines.append('    <axis xyz="%s"/>' % g(local_axis[i]))
        lines.append('    <limit lower="%s" upper="%s" effort="%d" velocity="3.14"/>' % (g([-UR5E_LIMITS[i]]), g([UR5E_LIMITS[i]]), UR5E_TORQUE[i]))
        lines.append('  </joint>')
        parent, parent_frame = name, J
    rel = matmul(inv(parent_frame), tool0)
    lines += ['  <link name="tool0"/>',
              '  <joint name="flange" type="fixed">',
              '    <parent link="%s"/>' % parent,
              '    <child link="tool0"/>',
              '    <origin xyz="%s" rpy="%s"/>' % (g(apply(rel, (0, 0, 0))), g(rpy(rel))),
              '  </joint>'] + URDF_HAND + ['</robot>', '']
    text = "\n".join(lines)
    write(os.path.join(MODELS, "ur5e_yframes", "ur5e_yframes.urdf"), text)

    # Lint traps: (file, replace this, with that, severity, fragment of the message). The line
    # reported is the first line of the replacement.
    start = text.index('  <link name="link_3">\n')
    link3_inertial = text[start:text.index("\n", text.index("\n", start) + 1)]
    traps = [
        ("no_inertial", link3_inertial, '  <link name="link_3">\n    <!-- no inertial -->',
         "error", "moving link 'link_3' has no <inertial>"),
        ("zero_mass", '<mass value="1.3700000000000001"/>', '<mass value="0"/>', "error", "moving link 'link_4' has a missing or zero mass"),
        ("inertia_not_pd", 'ixx="0.0021900000000000001" ixy="0" ixz="0" iyy="0.0011000000000000001"',
         'ixx="-0.0021900000000000001" ixy="0" ixz="0" iyy="0.0011000000000000001"', "error", "inertia of link 'link_4' is not positive definite"),
        ("inertia_triangle", 'ixx="0.0021900000000000001" ixy="0" ixz="0" iyy="0.0011000000000000001"',
         'ixx="0.0001" ixy="0" ixz="0" iyy="0.0011000000000000001"', "error", "inertia of link 'link_4' fails the triangle inequality"),
        ("collision_differs", '<collision><origin xyz="0 0 0.02"/><geometry><mesh filename="package://ur5e_yframes/meshes/wrist_2.obj"/></geometry></collision>',
         '<collision><origin xyz="0 0 0.02"/><geometry><box size="0.3 0.3 0.3"/></geometry></collision>', "warning", "link 'link_5': collision geometry 0.3 x 0.3 x 0.3 m differs from the visual"),
        ("limits_inverted", 'lower="-3.1415929999999999" upper="3.1415929999999999"', 'lower="3.1415929999999999" upper="-3.1415929999999999"',
         "error", "joint 'joint_3' has lower limit 3.141593 >= upper -3.141593"),
        ("zero_effort", 'effort="28" velocity="3.14"/>\n  </joint>\n  <link name="link_5">', 'effort="0" velocity="3.14"/>\n  </joint>\n  <link name="link_5">',
         "error", "joint 'joint_4' has a zero or missing effort"),
        ("no_velocity", 'effort="150" velocity="3.14"/>\n  </joint>\n  <link name="link_2">', 'effort="150"/>\n  </joint>\n  <link name="link_2">', "error", "joint 'joint_1' has a zero or missing velocity limit"),
        ("missing_mesh", 'meshes/forearm.obj"/></geometry></visual>', 'meshes/no_such_forearm.obj"/></geometry></visual>',
         "error", "mesh file 'package://ur5e_yframes/meshes/no_such_forearm.obj' not found"),
        ("mimic", '    <axis xyz="0 1 0"/>\n    <limit lower="-6.2831849999999996" upper="6.2831849999999996" effort="28" velocity="3.14"/>\n  </joint>\n  <link name="tool0"/>',
         '    <axis xyz="0 1 0"/>\n    <mimic joint="joint_5" multiplier="1"/>\n    <limit lower="-6.2831849999999996" upper="6.2831849999999996" effort="28" velocity="3.14"/>\n  </joint>\n  <link name="tool0"/>',
         "warning", "joint 'joint_6' mimics 'joint_5'"),
        ("not_urdf_attribute", '<joint name="joint_2" type="revolute">', '<joint name="joint_2" type="revolute" soft_lower_velocity="1">',
         "warning", "attribute 'soft_lower_velocity' of <joint> is not URDF"),
        ("disconnected", '    <parent link="link_3"/>', '    <parent link="link_2_typo"/>', "error", "names link 'link_2_typo', which does not exist"),
        ("duplicate_link", '  <link name="tool0"/>', '  <link name="link_6"/>', "error", "duplicate link name 'link_6'"),
        ("orphan_link", '  <link name="tool0"/>', '  <link name="tool0"/>\n  <link name="camera_mount"/>', "error",
         "the links are not one tree: 2 links have no parent (base, camera_mount)"),
        ("cycle", '  <link name="tool0"/>', '  <link name="tool0"/>\n  <joint name="back" type="fixed"><parent link="tool0"/><child link="base"/></joint>',
         "error", "is in a cycle of joints"),
    ]
    expected = ["# file\tline\tseverity\tfragment (written by make_robots.py)"]
    for name, old, new, severity, fragment in traps:
        assert text.count(old) == 1, (name, text.count(old))
        variant = text.replace(old, new)
        at = variant.index(new)
        line = variant[:at].count("\n") + 1
        if name == "cycle":
            line = variant.index('<link name="base">')
            line = variant[:line].count("\n") + 1
        if name in ("mimic", "orphan_link"):  # the trap is on the replacement's second line
            line += 1
        write(os.path.join(LINT, name + ".urdf"), variant.replace(
            '<robot name="ur5e_yframes">', '<robot name="ur5e_yframes">\n  <!-- lint trap: %s -->' % name))
        expected.append("%s.urdf\t%d\t%s\t%s" % (name, line + 1, severity, fragment))
    write(os.path.join(LINT, "expected.tsv"), "\n".join(expected) + "\n")


# ---- generic arms from DH parameters ----------------------------------------------------------

# Standard DH (d, a, alpha): an elbow with an offset and a spherical wrist, about a UR5e's reach.
GENERIC_DH = [(0.30, 0.0, -math.pi / 2), (0.0, 0.45, 0.0), (0.0, 0.05, -math.pi / 2),
              (0.42, 0.0, math.pi / 2), (0.0, 0.0, -math.pi / 2), (0.10, 0.0, 0.0)]
GENERIC_LIMITS = [math.pi * 2, math.pi * 2, math.pi * 0.9, math.pi * 2, math.pi * 0.75, math.pi * 2]
GENERIC_TORQUE = [150, 150, 100, 28, 28, 28]
GENERIC_MASS = [4.0, 6.0, 3.0, 1.5, 1.0, 0.4]
# Joint 1's housing stands on the base; joint 4's sits along the forearm (its axis), clear of the
# upper arm when the elbow folds.
GENERIC_HOUSINGS = {0: "0 0 0.005 0 0 0.1", 3: "0 0 0.12 0 0 0.22"}

# A redundant 7R arm laid out as the usual seven-joint cobots are (shoulder yaw and pitch, upper
# arm roll, elbow with a 6 cm offset, forearm roll, spherical wrist), a UR5e's size.
GENERIC7_DH = [(0.24, 0.0, -math.pi / 2), (0.0, 0.0, math.pi / 2), (0.40, 0.06, math.pi / 2),
               (0.0, -0.06, -math.pi / 2), (0.40, 0.0, math.pi / 2), (0.0, 0.0, -math.pi / 2), (0.10, 0.0, 0.0)]
GENERIC7_LIMITS = [math.pi * 2, math.pi * 2, math.pi * 2, math.pi * 0.9, math.pi * 2, math.pi * 0.9, math.pi * 2]
GENERIC7_TORQUE = [150, 150, 150, 150, 28, 28, 28]
GENERIC7_MASS = [4.0, 4.0, 3.0, 2.5, 1.5, 1.0, 0.4]
# Joints 2 and 3 share the shoulder point and 6 and 7 the wrist's: one housing each. Joint 5's
# sits along the forearm (its axis), clear of the upper arm when the elbow folds.
GENERIC7_HOUSINGS = {0: "0 0 0.005 0 0 0.1", 2: None, 4: "0 0 0.12 0 0 0.22", 6: None}


def dh_arm(name, description, dh_table, limits, torque, mass, housings, excludes):
    out = os.path.join(MODELS, name)
    n = len(dh_table)
    xml = ['<!-- Generated by tools/make_robots.py: %s. -->' % description,
           '<mujoco model="%s">' % name,
           '  <compiler angle="radian"/>',
           '  <include file="../ur5e_yframes/hand.xml"/>',
           '  <default>',
           '    <default class="arm">',
           '      <joint type="hinge" limited="true" armature="0.1" damping="0"/>',
           '      <geom contype="1" conaffinity="1" condim="3" rgba="0.8 0.55 0.2 1"/>',
           '    </default>',
           '  </default>',
           '  <worldbody>',
           '    <body name="base" childclass="arm">',
           '      <inertial pos="0 0 0.05" mass="5.0" diaginertia="0.02 0.02 0.02"/>',
           '      <geom name="base_geom" type="cylinder" fromto="0 0 0 0 0 0.1" size="0.08"/>']
    depth = 6
    X = [trans(0, 0, 0.1)]  # joint 1 on top of the base
    for i in range(1, n + 1):
        X.append(matmul(X[i - 1], dh(0, *dh_table[i - 1])))
    for i in range(n):
        rel = matmul(inv(X[i - 1]), X[i]) if i > 0 else X[0]
        pad = " " * depth
        d, a, alpha = dh_table[i]
        xml.append('%s<body name="link_%d" pos="%s" quat="%s">' % (pad, i + 1, g(apply(rel, (0, 0, 0))), g(quat(rel))))
        xml.append('%s  <joint name="joint_%d" axis="0 0 1" range="%s %s"/>' % (pad, i + 1, g([-limits[i]]), g([limits[i]])))
        # The link runs from this joint to the next frame's origin: Tz(d) then Tx(a).
        m = mass[i]
        xml.append('%s  <inertial pos="%s" mass="%s" diaginertia="%s"/>' % (pad, g([a / 2, 0, d / 2]), g([m]), g([0.01 * m] * 3)))
        housing = housings.get(i, "0 0 -0.05 0 0 0.05")
        if housing is not None:
            xml.append('%s  <geom name="joint_%d_housing" type="cylinder" fromto="%s" size="0.055"/>' % (pad, i + 1, housing))
        if d > 0.2:  # a shorter offset is inside the joint housing or the hand
            xml.append('%s  <geom name="link_%d_d" type="capsule" fromto="0 0 0.1 0 0 %s" size="0.035"/>' % (pad, i + 1, g([d - 0.1])))
        if abs(a) > 0.1:  # a shorter offset is inside the joint's housing
            xml.append('%s  <geom name="link_%d_a" type="capsule" fromto="0.1 0 %s %s 0 %s" size="0.035"/>' % (pad, i + 1, g([d]), g([a - 0.1]), g([d])))
        depth += 2
    pad = " " * depth
    xml.append('%s<body name="flange_body" pos="0 0 %s">' % (pad, g([dh_table[-1][0]])))
    xml.append('%s  <site name="flange_site" size="0.005"/>' % pad)
    xml.append('%s  <site name="tool_tip" pos="0 0 0.115" size="0.004"/>' % pad)
    xml.append(indent(HAND_BODY, depth + 2))
    xml.append(pad + '</body>')
    for i in range(n, -1, -1):
        xml.append(" " * (4 + 2 * i) + "</body>")
    xml += ['  </worldbody>', '  <contact>']
    xml += ['    <exclude body1="%s" body2="%s"/>' % pair for pair in excludes]
    xml += ['    <exclude body1="left_finger" body2="right_finger"/>', '  </contact>', '  <actuator>']
    for i in range(n):
        xml.append('    <motor name="motor_%d" joint="joint_%d" ctrllimited="true" ctrlrange="%d %d"/>' %
                   (i + 1, i + 1, -torque[i], torque[i]))
    xml += ['  </actuator>', '</mujoco>', '']
    write(os.path.join(out, name + ".xml"), "\n".join(xml))


def dh_arm_urdf(name, description, dh_table, limits, torque, mass, housings):
    """The arm of dh_arm as URDF (primitives: a capsule becomes a cylinder) with the URDF hand."""
    n = len(dh_table)
    lines = ['<?xml version="1.0"?>',
             '<!-- Generated by tools/make_robots.py: %s, as URDF. -->' % description,
             '<robot name="%s">' % name,
             '  <link name="base">',
             '    <inertial><origin xyz="0 0 0.05"/><mass value="5.0"/>'
             '<inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>']

    def cylinder(kind_name, z0, z1, radius, along_x=False, at_z=0.0):
        length, mid = abs(z1 - z0), 0.5 * (z0 + z1)
        origin = ('<origin xyz="%s" rpy="0 1.5707963267948966 0"/>' % g([mid, 0, at_z]) if along_x
                  else '<origin xyz="%s"/>' % g([0, 0, mid]))
        geometry = '<geometry><cylinder radius="%s" length="%s"/></geometry>' % (g([radius]), g([length]))
        return ['    <%s name="%s">%s%s</%s>' % (kind, kind_name, origin, geometry, kind) for kind in ("visual", "collision")]

    lines += cylinder("base_geom", 0, 0.1, 0.08) + ['  </link>']
    X = [trans(0, 0, 0.1)]
    for i in range(1, n + 1):
        X.append(matmul(X[i - 1], dh(0, *dh_table[i - 1])))
    parent = "base"
    for i in range(n):
        rel = matmul(inv(X[i - 1]), X[i]) if i > 0 else X[0]
        d, a, _ = dh_table[i]
        m = mass[i]
        lines.append('  <link name="link_%d">' % (i + 1))
        lines.append('    <inertial><origin xyz="%s"/><mass value="%s"/><inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/></inertial>' %
                     (g([a / 2, 0, d / 2]), g([m]), g([0.01 * m]), g([0.01 * m]), g([0.01 * m])))
        housing = housings.get(i, "0 0 -0.05 0 0 0.05")
        if housing is not None:
            z = [float(v) for v in housing.split()]
            lines += cylinder("joint_%d_housing" % (i + 1), z[2], z[5], 0.055)
        if d > 0.2:
            lines += cylinder("link_%d_d" % (i + 1), 0.1 - 0.035, d - 0.1 + 0.035, 0.035)
        if abs(a) > 0.1:
            lines += cylinder("link_%d_a" % (i + 1), 0.1 - 0.035, a - 0.1 + 0.035, 0.035, along_x=True, at_z=d)
        lines.append('  </link>')
        lines.append('  <joint name="joint_%d" type="revolute">' % (i + 1))
        lines.append('    <parent link="%s"/>' % parent)
        lines.append('    <child link="link_%d"/>' % (i + 1))
        lines.append('    <origin xyz="%s" rpy="%s"/>' % (g(apply(rel, (0, 0, 0))), g(rpy(rel))))
        lines.append('    <axis xyz="0 0 1"/>')
        lines.append('    <limit lower="%s" upper="%s" effort="%d" velocity="3.14"/>' % (g([-limits[i]]), g([limits[i]]), torque[i]))
        lines.append('  </joint>')
        parent = "link_%d" % (i + 1)
    lines += ['  <link name="tool0"/>',
              '  <joint name="flange" type="fixed">',
              '    <parent link="%s"/>' % parent,
              '    <child link="tool0"/>',
              '    <origin xyz="0 0 %s"/>' % g([dh_table[-1][0]]),
              '  </joint>'] + URDF_HAND + ['</robot>', '']
    write(os.path.join(MODELS, name, name + ".urdf"), "\n".join(lines))


def generic6r():
    dh_arm("generic6r", "a 6R arm that is not UR-type", GENERIC_DH, GENERIC_LIMITS, GENERIC_TORQUE, GENERIC_MASS,
           GENERIC_HOUSINGS, [("link_4", "link_6")])


def generic7r():
    dh_arm("generic7r", "a redundant 7R arm", GENERIC7_DH, GENERIC7_LIMITS, GENERIC7_TORQUE, GENERIC7_MASS,
           GENERIC7_HOUSINGS, [("link_5", "link_7")])
    dh_arm_urdf("generic7r", "a redundant 7R arm", GENERIC7_DH, GENERIC7_LIMITS, GENERIC7_TORQUE, GENERIC7_MASS,
                GENERIC7_HOUSINGS)


if __name__ == "__main__":
    ur5e_urdf(ur5e_yframes())
    generic6r()
    generic7r()
