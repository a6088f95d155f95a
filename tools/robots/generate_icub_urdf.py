#!/usr/bin/env python3
"""Generates robots/icub/icub.urdf, periskin's own iCub upper body, from the iKin DH tables.

The model: a fixed base at the waist (root_link, fixed to a massless `world` link), torso (3 joints), two 7-joint arms with a
hand carrying an extended index finger, a 3-joint neck and the eyes (common tilt, left and
right pan). Joint names are those of the official iCub URDF models, so the same names work
for both. The named frames l/r_forearm_dh_frame, l/r_hand_dh_frame and l/r_eye coincide with
iKin's DH frames (arm getH(7), getH(9); eye getH(7) = camera optical frame).

Kinematics: each physical joint is one URDF revolute joint about z of its DH frame. A moving
link's frame is the DH frame of the joint that moves it, rotated by the joint angle
(F_{i-1} * RotZ(q_i + offset_i)), except `chest` (placed like the official model's chest
relative to the torso DH frame, so the torso skin offset of the official model applies) and
`l_eye`/`r_eye` (the optical frames). The constant part of each DH row goes into the next
joint's <origin>.

Geometry: primitives (box, cylinder, sphere) written here in the root frame at q = 0 for
the left side (mirrored for the right), converted into each link's frame; visual and
collision are the same primitives. Inertials are computed from the primitives (uniform
density per link) and the link masses below.

Usage:
  generate_icub_urdf.py              write robots/icub/icub.urdf (relative to the repository)
  generate_icub_urdf.py --stdout     print the URDF
  generate_icub_urdf.py --check      exit 1 if the committed file differs from the output
  generate_icub_urdf.py --output F   write to F

Python 3 standard library only. The output is deterministic (fixed decimals, no dates).
"""

import argparse
import math
import os
import sys

PI = math.pi
DEG = PI / 180.0

# ---------------------------------------------------------------------------------------
# iKin DH tables: FACTS from robotology/icub-main src/libraries/iKin/src/iKinFwd.cpp
# (commit 24c1a0030f30a6fc82967527e0c39500a1f559f7, BSD-3-Clause), functions
# iCubTorso::allocate, iCubArm::allocate (version "v2": 2.0 <= v < 3.0) and
# iCubEye::allocate (version "v2"), as tabulated in ../shared/reference/icub-kinematics.md.
# Standard (distal) DH: A_i(q) = RotZ(q_i + offset_i) TransZ(d_i) TransX(a_i) RotX(alpha_i);
# chain H(q) = H0 A_0 ... A_{N-1}. Rows: (joint, a [m], d [m], alpha [rad], offset [rad]).
# ---------------------------------------------------------------------------------------
H0_ROWS = ((0, -1, 0), (0, 0, -1), (1, 0, 0))  # root_link -> DH base, iCub versions < 3.0

TORSO_ROWS = (  # iCubTorso; rows 0-1 are shared by the arm and eye chains
    ("torso_pitch", 0.032, 0.0, PI / 2, 0.0),
    ("torso_roll", 0.0, -0.0055, PI / 2, -PI / 2),
    ("torso_yaw", 0.00231, -0.1933, -PI / 2, -PI / 2),  # getH(2): torso skin frame
)

ARM_ROWS = {  # iCubArm "left_v2" / "right_v2", links 3..9 (links 0..2 = torso)
    "l": (
        ("torso_yaw", 0.0233647, -0.1433, -PI / 2, 105.0 * DEG),
        ("l_shoulder_pitch", 0.0, 0.10774, -PI / 2, PI / 2),
        ("l_shoulder_roll", 0.0, 0.0, PI / 2, -PI / 2),
        ("l_shoulder_yaw", 0.015, 0.15228, -PI / 2, 75.0 * DEG),
        ("l_elbow", -0.015, 0.0, PI / 2, 0.0),
        ("l_wrist_prosup", 0.0, 0.1413, PI / 2, -PI / 2),
        ("l_wrist_pitch", 0.0, 0.0, PI / 2, PI / 2),
        ("l_wrist_yaw", 0.0625, -0.02598, 0.0, 0.0),
    ),
    "r": (
        ("torso_yaw", -0.0233647, -0.1433, PI / 2, -105.0 * DEG),
        ("r_shoulder_pitch", 0.0, -0.10774, PI / 2, -PI / 2),
        ("r_shoulder_roll", 0.0, 0.0, -PI / 2, -PI / 2),
        ("r_shoulder_yaw", -0.015, -0.15228, -PI / 2, -105.0 * DEG),
        ("r_elbow", 0.015, 0.0, PI / 2, 0.0),
        ("r_wrist_prosup", 0.0, -0.1413, PI / 2, -PI / 2),
        ("r_wrist_pitch", 0.0, 0.0, PI / 2, PI / 2),
        ("r_wrist_yaw", 0.0625, 0.02598, 0.0, PI),
    ),
}

EYE_ROWS = {  # iCubEye "left_v2" / "right_v2", links 2..7 (links 0..1 = torso)
    s: (
        ("torso_yaw", 0.0, -0.2233, -PI / 2, -PI / 2),
        ("neck_pitch", 0.0095, 0.0, PI / 2, PI / 2),
        ("neck_roll", 0.0, 0.0, -PI / 2, -PI / 2),
        ("neck_yaw", -0.0509, 0.08205, -PI / 2, PI / 2),
        ("eyes_tilt", 0.0, 0.034 if s == "r" else -0.034, -PI / 2, 0.0),
        ("%s_eye_pan_joint" % s, 0.0, 0.0, PI / 2, -PI / 2),
    )
    for s in ("l", "r")
}

# Fixed frames of the official model expressed on the DH frames (facts measured on
# iCubGazeboV2_5_visuomanip, ../shared/reference/icub-skin/README.md): the torso skin frame
# (iCubTorso getH(2)) in `chest`, and the upper-arm skin frame (arm getH(5)) in l/r_upper_arm.
# Given as (xyz, rpy) of X_chest_H2 and X_UpperArm_H5.
X_CHEST_TORSOH2 = ((0.0, 0.1433, 0.002313), (0.0, -PI / 2, 0.0))
X_UPPERARM_H5 = {
    "l": ((0.0002, -0.00073, 0.07198), (-PI / 2, 0.0, 0.0)),
    "r": ((0.0002, 0.00073, 0.07198), (PI / 2, 0.0, -PI)),
}

# Joint position limits [deg]: the robot's limits (icub-models URDF / the bounds iKin is
# aligned to on a robot, ../shared/reference/icub-kinematics.md); iKin's built-in defaults
# differ (see robots/icub/README.md).
LIMITS_DEG = {
    "torso_pitch": (-20.0, 70.0),
    "torso_roll": (-30.0, 30.0),
    "torso_yaw": (-50.0, 50.0),
    "shoulder_pitch": (-95.5, 10.0),
    "shoulder_roll": (0.0, 160.8),
    "shoulder_yaw": (-37.0, 80.0),
    "elbow": (15.0, 106.0),
    "wrist_prosup": (-60.0, 60.0),
    "wrist_pitch": (-80.0, 25.0),
    "wrist_yaw": (-20.0, 25.0),
    "neck_pitch": (-40.0, 22.0),
    "neck_roll": (-20.0, 20.0),
    "neck_yaw": (-50.0, 50.0),
    "eyes_tilt": (-30.0, 30.0),
    "l_eye_pan_joint": (-30.0, 55.0),
    "r_eye_pan_joint": (-55.0, 30.0),
}

# Effort [N m], velocity [rad/s], damping [N m s/rad]: plausible values for an iCub-sized
# robot (not measured; the official model has 50000 placeholders). Efforts are 2.4x (torso
# pitch) to 30x (wrist) the worst static gravity torque of this model over its joint ranges;
# velocities near the robot's speeds.
DRIVE = {
    "torso_pitch": (60.0, 1.5, 0.5),
    "torso_roll": (60.0, 1.5, 0.5),
    "torso_yaw": (40.0, 1.5, 0.5),
    "shoulder_pitch": (30.0, 3.0, 0.1),
    "shoulder_roll": (30.0, 3.0, 0.1),
    "shoulder_yaw": (15.0, 3.0, 0.1),
    "elbow": (15.0, 3.0, 0.1),
    "wrist_prosup": (5.0, 4.0, 0.02),
    "wrist_pitch": (3.0, 4.0, 0.02),
    "wrist_yaw": (3.0, 4.0, 0.02),
    "neck_pitch": (10.0, 3.0, 0.05),
    "neck_roll": (10.0, 3.0, 0.05),
    "neck_yaw": (10.0, 3.0, 0.05),
    "eyes_tilt": (1.0, 6.0, 0.0002),
    "l_eye_pan_joint": (1.0, 6.0, 0.0002),
    "r_eye_pan_joint": (1.0, 6.0, 0.0002),
}

# Link masses [kg]: rounded from the real robot's link masses (upper body about 15 kg with
# the waist; the arms about 2.8 kg each, the head with the neck about 1.8 kg).
MASS = {
    "root_link": 2.0,
    "torso_1": 0.5,
    "torso_2": 0.4,
    "chest": 4.8,
    "shoulder_1": 0.12,
    "shoulder_2": 0.24,
    "shoulder_3": 1.1,
    "elbow_1": 0.27,
    "forearm": 0.64,
    "wrist_1": 0.04,
    "hand": 0.33,
    "hand_index": 0.02,
    "neck_1": 0.13,
    "neck_2": 0.18,
    "head": 1.4,
    "eyes_tilt_frame": 0.02,
    "eye": 0.015,
}

COLOURS = {  # rgba
    "icub_white": (0.92, 0.92, 0.90, 1.0),
    "icub_grey": (0.55, 0.56, 0.60, 1.0),
    "icub_dark": (0.18, 0.18, 0.20, 1.0),
    "icub_skin": (0.93, 0.80, 0.68, 1.0),
    "icub_eye": (0.05, 0.05, 0.05, 1.0),
}

# Index fingertip and finger base in the hand DH frame (left; the right hand has z negated):
# the extended index lies along +x of the hand frame, beside the palm edge (y < 0), 11 mm
# from the palm surface (z = 0, palm normal -z on the left, +z on the right).
UPPER_ARM_AXIS_OFFSET = (0.004, 0.001, 0.0)  # root frame at q = 0, left arm
FINGER_RADIUS = 0.008
FINGER_Y, FINGER_Z = -0.021, 0.011
FINGER_X0, FINGER_TIP_X = 0.0, 0.082

# ---------------------------------------------------------------------------------------
# Rigid transforms as 4x4 nested lists.
# ---------------------------------------------------------------------------------------


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def chain(*ms):
    out = ms[0]
    for m in ms[1:]:
        out = mat_mul(out, m)
    return out


def make(rot, p):
    return [list(rot[0]) + [p[0]], list(rot[1]) + [p[1]], list(rot[2]) + [p[2]], [0.0, 0.0, 0.0, 1.0]]


def identity():
    return make(((1, 0, 0), (0, 1, 0), (0, 0, 1)), (0, 0, 0))


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return make(((1, 0, 0), (0, c, -s), (0, s, c)), (0, 0, 0))


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return make(((c, -s, 0), (s, c, 0), (0, 0, 1)), (0, 0, 0))


def trans(x, y, z):
    return make(((1, 0, 0), (0, 1, 0), (0, 0, 1)), (x, y, z))


def rpy_matrix(r, p, y):
    """URDF convention R = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return (
        (cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
        (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
        (-sp, cp * sr, cp * cr),
    )


def from_xyz_rpy(xyz, rpy):
    return make(rpy_matrix(*rpy), xyz)


def inverse(m):
    r = [[m[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(r[i][k] * m[k][3] for k in range(3)) for i in range(3)]
    return make(r, p)


def pos(m):
    return [m[0][3], m[1][3], m[2][3]]


def col(m, j):
    return [m[0][j], m[1][j], m[2][j]]


def apply(m, p):
    return [sum(m[i][k] * p[k] for k in range(3)) + m[i][3] for i in range(3)]


def rotate(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return [x / n for x in a]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def scale(a, s):
    return [x * s for x in a]


def clean(x, eps=1e-12):
    """Snaps round-off to 0 and +-1 so that printing and rpy extraction are deterministic."""
    if abs(x) < eps:
        return 0.0
    if abs(x - 1.0) < eps:
        return 1.0
    if abs(x + 1.0) < eps:
        return -1.0
    return x


def rpy_of(m):
    """Roll, pitch, yaw (URDF convention) of the rotation of m; robust at pitch = +-90 deg."""
    r = [[clean(m[i][j]) for j in range(3)] for i in range(3)]
    if abs(r[2][0]) >= 1.0 - 1e-12:
        pitch = -math.copysign(PI / 2, r[2][0])
        roll = 0.0
        yaw = math.atan2(-r[0][1], r[1][1])
    else:
        pitch = math.asin(-r[2][0])
        roll = math.atan2(r[2][1], r[2][2])
        yaw = math.atan2(r[1][0], r[0][0])
    return [roll, pitch, yaw]


def dh(a, d, alpha, theta):
    return chain(rot_z(theta), trans(0, 0, d), trans(a, 0, 0), rot_x(alpha))


def dh_const(a, d, alpha):
    """The constant part of a DH row, after its joint rotation."""
    return chain(trans(0, 0, d), trans(a, 0, 0), rot_x(alpha))


def frame_with_z(origin, z):
    """A pose with the given origin and z axis (deterministic completion of x, y)."""
    z = unit(z)
    helper = [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0]
    x = unit(cross(helper, z))
    y = cross(z, x)
    return make(((x[0], y[0], z[0]), (x[1], y[1], z[1]), (x[2], y[2], z[2])), origin)


H0 = make(H0_ROWS, (0, 0, 0))

# ---------------------------------------------------------------------------------------
# DH frames at q = 0, in root_link.
# ---------------------------------------------------------------------------------------


def dh_frames(rows):
    """F[-1] = H0, F[i] = H0 A_0 ... A_i at q = 0 (a dict so that F[-1] works)."""
    frames = {-1: H0}
    m = H0
    for i, (_, a, d, alpha, offset) in enumerate(rows):
        m = mat_mul(m, dh(a, d, alpha, offset))
        frames[i] = m
    return frames


TORSO_F = dh_frames(TORSO_ROWS)
ARM_F = {s: dh_frames(TORSO_ROWS[:2] + ARM_ROWS[s]) for s in "lr"}
EYE_F = {s: dh_frames(TORSO_ROWS[:2] + EYE_ROWS[s]) for s in "lr"}

# ---------------------------------------------------------------------------------------
# The model: links (name, pose at q = 0 in root, mass, primitives), joints, frames.
# ---------------------------------------------------------------------------------------


class Prim:
    """A primitive placed in root_link at q = 0 (X_RG); cylinders along their z axis."""

    def __init__(self, name, kind, X_RG, material, size=None, radius=0.0, length=0.0):
        self.name, self.kind, self.X_RG, self.material = name, kind, X_RG, material
        self.size, self.radius, self.length = size, radius, length

    def volume(self):
        if self.kind == "box":
            return self.size[0] * self.size[1] * self.size[2]
        if self.kind == "cylinder":
            return PI * self.radius ** 2 * self.length
        return 4.0 / 3.0 * PI * self.radius ** 3

    def principal_inertia(self, m):
        if self.kind == "box":
            x, y, z = self.size
            return [m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12]
        if self.kind == "cylinder":
            r, h = self.radius, self.length
            t = m * (3 * r * r + h * h) / 12
            return [t, t, m * r * r / 2]
        i = 2.0 / 5.0 * m * self.radius ** 2
        return [i, i, i]

    def mirrored(self, name):
        """The primitive mirrored in the sagittal plane (y -> -y); M R M stays a rotation."""
        m = [[self.X_RG[i][j] * (-1 if (i == 1) != (j == 1) else 1) for j in range(4)] for i in range(4)]
        return Prim(name, self.kind, m, self.material, self.size, self.radius, self.length)


def box(name, X_RF, centre_F, size, material):
    """A box with edges along the axes of frame F (pose X_RF), centred at centre_F in F."""
    return Prim(name, "box", mat_mul(X_RF, trans(*centre_F)), material, size=tuple(size))


def box_root(name, lo, hi, material):
    return box(name, identity(), [(a + b) / 2 for a, b in zip(lo, hi)], [b - a for a, b in zip(lo, hi)], material)


def cylinder(name, p0, p1, radius, material):
    """A cylinder from point p0 to p1 (root coordinates)."""
    return Prim(name, "cylinder", frame_with_z(scale(add(p0, p1), 0.5), sub(p1, p0)), material,
                radius=radius, length=norm(sub(p1, p0)))


def cylinder_on_axis(name, X_RF, t0, t1, radius, material, offset=(0.0, 0.0)):
    """A cylinder along z of frame F from z = t0 to z = t1, its axis at x, y = offset in F."""
    return cylinder(name, apply(X_RF, [offset[0], offset[1], t0]), apply(X_RF, [offset[0], offset[1], t1]),
                    radius, material)


def sphere(name, p, radius, material):
    return Prim(name, "sphere", trans(*p), material, radius=radius)


class Link:
    def __init__(self, name, X_R0, mass=0.0, prims=(), comment=""):
        self.name, self.X_R0, self.mass, self.prims, self.comment = name, X_R0, mass, list(prims), comment


class Joint:
    def __init__(self, name, kind, parent, child, axis_frame=None, limits=None, drive=None):
        self.name, self.kind, self.parent, self.child = name, kind, parent, child
        self.axis_frame, self.limits, self.drive = axis_frame, limits, drive  # DH frame: z = axis


def on_axis(X_R0, axis_frame):
    """X_R0 with its origin projected onto the z axis of axis_frame (a rotation axis)."""
    o, z = pos(axis_frame), col(axis_frame, 2)
    p = add(o, scale(z, dot(sub(pos(X_R0), o), z)))
    return make([row[:3] for row in X_R0[:3]], p)


def joint_link_frame(axis_frame, offset):
    """A moving link's frame at q = 0: its joint's DH frame rotated by the DH offset."""
    return mat_mul(axis_frame, rot_z(offset))


def generic_name(joint):
    return joint[2:] if joint[:2] in ("l_", "r_") else joint


def build_model():
    links, joints = [], []

    def revolute(name, parent, child_link, axis_frame):
        lo, hi = LIMITS_DEG[name] if name in LIMITS_DEG else LIMITS_DEG[generic_name(name)]
        eff, vel, damp = DRIVE[name] if name in DRIVE else DRIVE[generic_name(name)]
        joints.append(Joint(name, "revolute", parent, child_link.name, axis_frame=axis_frame,
                            limits=(lo * DEG, hi * DEG), drive=(eff, vel, damp)))
        links.append(child_link)

    def fixed(name, parent, child_link):
        joints.append(Joint(name, "fixed", parent, child_link.name))
        links.append(child_link)

    # --- waist and torso -------------------------------------------------------------
    links.append(Link("root_link", identity(), MASS["root_link"], [
        box_root("waist", (-0.05, -0.07, -0.10), (0.05, 0.07, -0.02), "icub_grey")],
        "waist; fixed base; x backward, y right, z up"))

    F = TORSO_F
    t1 = joint_link_frame(F[-1], TORSO_ROWS[0][4])
    revolute("torso_pitch", "root_link", Link("torso_1", t1, MASS["torso_1"], [
        cylinder("torso_pitch_drive", (0.0, -0.035, 0.0), (0.0, 0.035, 0.0), 0.03, "icub_dark")]), F[-1])
    t2 = joint_link_frame(F[0], TORSO_ROWS[1][4])
    revolute("torso_roll", "torso_1", Link("torso_2", t2, MASS["torso_2"], [
        sphere("torso_roll_drive", (0.0, 0.0, 0.032), 0.022, "icub_dark")]), F[0])
    # chest: placed like the official model's chest relative to the torso skin DH frame
    # (iCubTorso getH(2)); its origin lies on the torso_yaw axis (projected, a few um).
    X_R_chest = on_axis(mat_mul(F[2], inverse(from_xyz_rpy(*X_CHEST_TORSOH2))), F[1])
    revolute("torso_yaw", "torso_2", Link("chest", X_R_chest, MASS["chest"], [
        box_root("chest", (-0.082, -0.069, 0.055), (0.05, 0.069, 0.235), "icub_white")],
        "frame as the official model's chest; torso skin: iCubTorso getH(2)"), F[1])

    # --- arms (left written out, right mirrored) --------------------------------------
    for s in "lr":
        A = ARM_F[s]
        rows = TORSO_ROWS[:2] + ARM_ROWS[s]
        side = {}
        # left-side primitives in root at q = 0, from the LEFT DH frames (mirrored for "r")
        L = ARM_F["l"]
        z2, z4 = col(L[2], 2), col(L[4], 2)
        prims = {
            "shoulder_1": [cylinder("shoulder_pitch_drive", add(pos(L[2]), scale(z2, 0.055)),
                                    add(pos(L[2]), scale(z2, 0.078)), 0.025, "icub_dark")],
            "shoulder_2": [sphere("shoulder", pos(L[3]), 0.03, "icub_dark")],
            # upper arm: radius 0.038, axis 4 mm behind the shoulder-yaw axis (fitted to the
            # iCub upper-arm skin, left_arm_mesh.txt); it ends 0.125 m below the shoulder so
            # that the forearm clears it over the whole elbow and prosup ranges
            "shoulder_3": [cylinder("upper_arm", add(pos(L[3]), add(scale(z4, 0.03), UPPER_ARM_AXIS_OFFSET)),
                                    add(pos(L[3]), add(scale(z4, 0.125), UPPER_ARM_AXIS_OFFSET)), 0.038,
                                    "icub_white")],
            "elbow_1": [cylinder_on_axis("elbow", L[5], -0.025, 0.025, 0.022, "icub_dark")],
            # forearm: 0.135 m long, radius 0.037, axis 7 mm from the prosup axis (as the
            # covers of iCub 2.x); in getH(7) the forearm runs from the wrist along -y.
            "forearm": [Prim("forearm", "cylinder", chain(L[7], trans(0.0, -0.0715, 0.007), rot_x(PI / 2)),
                             "icub_white", radius=0.037, length=0.135)],
            "wrist_1": [sphere("wrist", pos(L[7]), 0.02, "icub_dark")],
            # hand frame getH(9): palm surface z = 0 (normal -z), fingers along +x
            "hand": [
                box("palm", L[9], (-0.0225, 0.0, 0.015), (0.055, 0.06, 0.03), "icub_skin"),
                box("curled_fingers", L[9], (0.0185, 0.0095, 0.015), (0.027, 0.041, 0.026), "icub_skin"),
                cylinder("thumb", apply(L[9], (-0.042, -0.034, 0.012)), apply(L[9], (-0.006, -0.034, 0.012)),
                         0.0085, "icub_skin"),
            ],
            "hand_index": [
                cylinder("index_finger", apply(L[9], (FINGER_X0, FINGER_Y, FINGER_Z)),
                         apply(L[9], (FINGER_TIP_X - FINGER_RADIUS, FINGER_Y, FINGER_Z)), FINGER_RADIUS,
                         "icub_skin"),
                sphere("index_fingertip", apply(L[9], (FINGER_TIP_X - FINGER_RADIUS, FINGER_Y, FINGER_Z)),
                       FINGER_RADIUS, "icub_skin"),
            ],
        }
        if s == "r":
            prims = {k: [p.mirrored(p.name) for p in v] for k, v in prims.items()}

        def link(short, X_R0, comment=""):
            return Link("%s_%s" % (s, short), X_R0, MASS[short], prims.get(short, []), comment)

        # rows index: 2 torso_yaw (chest), 3 shoulder_pitch ... 9 wrist_yaw
        names = [r[0] for r in rows]
        moving = [("%s_shoulder_pitch" % s, "chest", "shoulder_1"),
                  ("%s_shoulder_roll" % s, "%s_shoulder_1" % s, "shoulder_2"),
                  ("%s_shoulder_yaw" % s, "%s_shoulder_2" % s, "shoulder_3"),
                  ("%s_elbow" % s, "%s_shoulder_3" % s, "elbow_1"),
                  ("%s_wrist_prosup" % s, "%s_elbow_1" % s, "forearm"),
                  ("%s_wrist_pitch" % s, "%s_forearm" % s, "wrist_1"),
                  ("%s_wrist_yaw" % s, "%s_wrist_1" % s, "hand")]
        for jname, parent, short in moving:
            i = names.index(jname)
            revolute(jname, parent, link(short, joint_link_frame(A[i - 1], rows[i][4])), A[i - 1])
            if short == "shoulder_3":
                fixed("%s_upper_arm_fixed_joint" % s, "%s_shoulder_3" % s, Link(
                    "%s_upper_arm" % s, mat_mul(A[5], inverse(from_xyz_rpy(*X_UPPERARM_H5[s]))),
                    comment="frame as the official model's %s_upper_arm (upper-arm skin)" % s))
            if short == "forearm":
                fixed("%s_forearm_dh_frame_fixed_joint" % s, "%s_forearm" % s, Link(
                    "%s_forearm_dh_frame" % s, A[7], comment="iKin arm getH(7): forearm skin frame"))
            if short == "hand":
                fixed("%s_hand_dh_frame_fixed_joint" % s, "%s_hand" % s, Link(
                    "%s_hand_dh_frame" % s, A[9], comment="iKin arm getH(9): end-effector, palm skin frame"))
                # the extended index finger (one rigid link) and its tip frame: x along the
                # finger, z along the palm normal (the finger pad side), as the official tip
                sz = 1.0 if s == "l" else -1.0
                R_HT = rot_x(PI) if s == "l" else identity()
                base = chain(A[9], trans(FINGER_X0, FINGER_Y, sz * FINGER_Z), R_HT)
                fixed("%s_hand_index_fixed_joint" % s, "%s_hand" % s,
                      link("hand_index", base, "extended index finger (fixed)"))
                fixed("%s_hand_index_tip_fixed_joint" % s, "%s_hand_index" % s, Link(
                    "%s_hand_index_tip" % s, chain(A[9], trans(FINGER_TIP_X, FINGER_Y, sz * FINGER_Z), R_HT),
                    comment="index fingertip: x along the finger, z along the palm normal"))

    # --- neck, head, eyes ----------------------------------------------------------------
    E = EYE_F["l"]  # rows 0..5 are the same for both eyes
    rows = TORSO_ROWS[:2] + EYE_ROWS["l"]
    head_prims = {
        "neck_1": [cylinder_on_axis("neck_pitch_drive", E[2], -0.025, 0.025, 0.02, "icub_dark")],
        "neck_2": [cylinder("neck", pos(E[3]), add(pos(E[3]), (0.0, 0.0, 0.035)), 0.022, "icub_dark")],
        # head: a sphere behind the eyes; its front (x = -0.05) stays behind the eye centres
        "head": [sphere("head", (0.025, 0.0, 0.365), 0.075, "icub_white")],
        "eyes_tilt_frame": [cylinder_on_axis("eye_bar", E[5], -0.02, 0.02, 0.005, "icub_dark")],
    }
    for jname, parent, child in (("neck_pitch", "chest", "neck_1"), ("neck_roll", "neck_1", "neck_2"),
                                 ("neck_yaw", "neck_2", "head"), ("eyes_tilt", "head", "eyes_tilt_frame")):
        i = [r[0] for r in rows].index(jname)
        revolute(jname, parent, Link(child, joint_link_frame(E[i - 1], rows[i][4]), MASS[child],
                                     head_prims[child]), E[i - 1])
    for s in "lr":
        Es = EYE_F[s]
        revolute("%s_eye_pan_joint" % s, "eyes_tilt_frame", Link(
            "%s_eye" % s, Es[7], MASS["eye"], [sphere("eyeball", pos(Es[7]), 0.014, "icub_eye")],
            "iKin eye getH(7): camera optical frame (+z forward, +x right, +y down)"), Es[6])
    return links, joints


# ---------------------------------------------------------------------------------------
# Inertia of a link from its primitives, in the link frame.
# ---------------------------------------------------------------------------------------


def link_inertial(link):
    vols = [p.volume() for p in link.prims]
    total = sum(vols)
    X_LR = inverse(link.X_R0)
    com = [0.0, 0.0, 0.0]
    parts = []
    for p, v in zip(link.prims, vols):
        m = link.mass * v / total
        X_LG = mat_mul(X_LR, p.X_RG)
        parts.append((m, X_LG, p.principal_inertia(m)))
        com = add(com, scale(pos(X_LG), m))
    com = scale(com, 1.0 / link.mass)
    inertia = [[0.0] * 3 for _ in range(3)]
    for m, X_LG, diag in parts:
        R = [row[:3] for row in X_LG[:3]]
        d = sub(pos(X_LG), com)
        for i in range(3):
            for j in range(3):
                rot = sum(R[i][k] * diag[k] * R[j][k] for k in range(3))
                shift = m * ((dot(d, d) if i == j else 0.0) - d[i] * d[j])
                inertia[i][j] += rot + shift
    return com, inertia


# ---------------------------------------------------------------------------------------
# URDF writer (fixed formatting for byte-identical output).
# ---------------------------------------------------------------------------------------


def num(x, decimals=9):
    s = "%.*f" % (decimals, clean(x, 0.5 * 10 ** -decimals))
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def sig(x):
    """Inertia values: 6 significant digits."""
    if abs(x) < 1e-15:
        return "0"
    s = "%.6g" % x
    return s


def vec(v, decimals=9):
    return " ".join(num(x, decimals) for x in v)


def origin_xml(X):
    return '<origin xyz="%s" rpy="%s"/>' % (vec(pos(X)), vec(rpy_of(X)))


def geometry_xml(p):
    if p.kind == "box":
        return '<box size="%s"/>' % vec(p.size)
    if p.kind == "cylinder":
        return '<cylinder radius="%s" length="%s"/>' % (num(p.radius), num(p.length))
    return '<sphere radius="%s"/>' % num(p.radius)


def write_urdf(links, joints):
    by_name = {l.name: l for l in links}
    out = []
    w = out.append
    w('<?xml version="1.0"?>')
    w("<!-- periskin iCub upper body. GENERATED by tools/robots/generate_icub_urdf.py: do not edit;")
    w("     regenerate with `python3 tools/robots/generate_icub_urdf.py`. Kinematics from the")
    w("     iKin DH tables (robotology/icub-main iKinFwd.cpp, arm and eye v2); see")
    w("     robots/icub/README.md. SI units (m, kg, rad). Root frame: x backward, y right, z up. -->")
    w('<robot name="icub">')
    order = []
    seen = set()

    def visit(name):
        order.append(name)
        seen.add(name)
        for j in joints:
            if j.parent == name:
                visit(j.child)

    visit("root_link")
    assert len(order) == len(links), "links not reachable from root_link"
    parent_joint = {j.child: j for j in joints}
    # Fixed base, as in the Gazebo/ROS convention: a massless `world` link fixed to root_link
    # (loaders merge it and fix the model to the world; the world file places root_link).
    w("")
    w("  <!-- fixed base: the waist is fixed to the world (placed by the world file) -->")
    w('  <link name="world"/>')
    w("")
    w('  <joint name="world_to_root_link_joint" type="fixed">')
    w('    <parent link="world"/>')
    w('    <child link="root_link"/>')
    w('    <origin xyz="0 0 0" rpy="0 0 0"/>')
    w("  </joint>")
    for name in order:
        link = by_name[name]
        if name != "root_link":
            j = parent_joint[name]
            w("")
            w('  <joint name="%s" type="%s">' % (j.name, j.kind))
            w('    <parent link="%s"/>' % j.parent)
            w('    <child link="%s"/>' % j.child)
            parent = by_name[j.parent]
            X_PC = mat_mul(inverse(parent.X_R0), link.X_R0)
            w("    " + origin_xml(X_PC))
            if j.kind == "revolute":
                axis_C = rotate(inverse(link.X_R0), col(j.axis_frame, 2))
                w('    <axis xyz="%s"/>' % vec(unit(axis_C)))
                lo, hi = j.limits
                eff, vel, damp = j.drive
                w('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                  % (num(lo), num(hi), num(eff, 3), num(vel, 3)))
                w('    <dynamics damping="%s" friction="0"/>' % num(damp, 4))
            w("  </joint>")
        w("")
        if link.comment:
            w("  <!-- %s -->" % link.comment)
        if link.mass <= 0:
            w('  <link name="%s"/>' % name)
            continue
        w('  <link name="%s">' % name)
        com, inertia = link_inertial(link)
        w("    <inertial>")
        w('      <origin xyz="%s" rpy="0 0 0"/>' % vec(com))
        w('      <mass value="%s"/>' % num(link.mass, 6))
        w('      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>'
          % (sig(inertia[0][0]), sig(inertia[0][1]), sig(inertia[0][2]), sig(inertia[1][1]),
             sig(inertia[1][2]), sig(inertia[2][2])))
        w("    </inertial>")
        X_LR = inverse(link.X_R0)
        for p in link.prims:
            X_LG = mat_mul(X_LR, p.X_RG)
            if p.kind == "sphere":  # orientation is meaningless: write rpy 0
                X_LG = trans(*pos(X_LG))
            rgba = COLOURS[p.material]
            w('    <visual name="%s">' % p.name)
            w("      " + origin_xml(X_LG))
            w("      <geometry>%s</geometry>" % geometry_xml(p))
            w('      <material name="%s"><color rgba="%s"/></material>' % (p.material, vec(rgba, 3)))
            w("    </visual>")
            w('    <collision name="%s">' % p.name)
            w("      " + origin_xml(X_LG))
            w("      <geometry>%s</geometry>" % geometry_xml(p))
            w("    </collision>")
        w("  </link>")
    w("</robot>")
    return "\n".join(out) + "\n"


def check_model(links, joints):
    """Sanity checks on the model itself (raise on failure)."""
    by_name = {l.name: l for l in links}
    for j in joints:
        child = by_name[j.child]
        assert j.parent in by_name, j.parent
        if j.kind == "revolute":
            assert child.mass > 0, j.child
            # URDF rotates the child about an axis through the child origin: that origin must
            # lie on the DH joint axis (z of the joint's DH frame)
            o, z = pos(j.axis_frame), col(j.axis_frame, 2)
            d = sub(pos(child.X_R0), o)
            assert norm(sub(d, scale(z, dot(d, z)))) < 1e-12, "%s: child origin off its axis" % j.name
    names = [l.name for l in links]
    assert len(names) == len(set(names)), "duplicate link names"


def generate():
    links, joints = build_model()
    check_model(links, joints)
    return write_urdf(links, joints)


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    default_out = os.path.normpath(os.path.join(here, "..", "..", "robots", "icub", "icub.urdf"))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--stdout", action="store_true", help="print the URDF instead of writing it")
    ap.add_argument("--check", action="store_true", help="exit 1 if the file differs from the output")
    ap.add_argument("--output", default=default_out, help="output file (default: %(default)s)")
    args = ap.parse_args(argv)
    text = generate()
    if args.stdout:
        sys.stdout.write(text)
        return 0
    if args.check:
        try:
            with open(args.output, "r", encoding="utf-8", newline="") as f:
                current = f.read()
        except OSError as e:
            print("generate_icub_urdf: cannot read %s: %s" % (args.output, e), file=sys.stderr)
            return 1
        if current != text:
            print("generate_icub_urdf: %s is out of date; rerun tools/robots/generate_icub_urdf.py"
                  % args.output, file=sys.stderr)
            return 1
        return 0
    tmp = args.output + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
