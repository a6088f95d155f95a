#!/usr/bin/env python3
"""Generates robots/icub/skin/*.txt, periskin's own iCub skin, on the primitives of icub.urdf.

Skin parts (iCub skin position-file format, engine/skin/skin_layout.h), one file each:
  left/right_forearm.txt   l/r_forearm_dh_frame  384 channels: 24 triangle modules (ids 12k..12k+11)
  left/right_hand.txt      l/r_hand_dh_frame     192 channels: palm 44 taxels in 5 regions (96..143)
  left/right_upper_arm.txt l/r_upper_arm         768 channels: 45 triangle modules
  torso.txt                chest                 768 channels: 56 triangle modules

Triangle module (iCub's 10-pad triangle): channels 12k+0..12k+11; 10 taxels on a triangular
lattice of pitch 6.5 mm (the centre 12k+3, its 6 neighbours and the 3 outer corners) and 2
thermal pads (offsets 6 and 10: all-zero lines, taxel2Repr -2). Every taxel's
representative is its module's centre taxel 12k+3. Modules of side 27.5 mm tile a plane
with a 1 mm gap; the plane is the unrolled cylinder (forearms, upper arms: u = r * angle
around the axis, v along it) or the chest box's front face, so every taxel lies exactly on a
collision primitive with its outward normal. Palm: a 6.5 mm grid on the palm box face (the
z = 0 plane of the hand frame), regions of 11, 11, 11, 7 and 4 taxels with thermal pads at
107, 119, 131 and 139.

Geometry: read from robots/icub/icub.urdf (collision primitives, fixed joint origins; the
arms hang at q = 0). The left side is generated and the right side is its mirror image
(y -> -y in root_link, as the URDF generator mirrors the arms), then expressed in the right
frames; both are checked against their own primitives (|distance| < 1e-6 m).

Usage:
  generate_icub_skin.py              write robots/icub/skin/*.txt (relative to the repository)
  generate_icub_skin.py --check      exit 1 if a committed file differs from the output
  generate_icub_skin.py --output DIR write into DIR
Python 3 standard library only; deterministic output (positions 1e-6 m, normals 1e-6).
"""

import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

PITCH = 0.0065          # m between neighbouring taxels of a module
SIDE = 0.0275           # m, module side
GAP = 0.001             # m between modules
TILE = SIDE + GAP       # tiling triangle side
STRIP = TILE * math.sqrt(3) / 2  # height of a strip of triangles

# ---------------------------------------------------------------------------------------
# 3-vectors and 4x4 homogeneous transforms (lists).
# ---------------------------------------------------------------------------------------


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def scale(a, s):
    return [x * s for x in a]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    return scale(a, 1.0 / norm(a))


def mat_mul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def inverse(X):
    R = [[X[j][i] for j in range(3)] for i in range(3)]
    p = [X[i][3] for i in range(3)]
    t = [-sum(R[i][k] * p[k] for k in range(3)) for i in range(3)]
    return [R[0] + [t[0]], R[1] + [t[1]], R[2] + [t[2]], [0.0, 0.0, 0.0, 1.0]]


def apply(X, p):
    return [sum(X[i][k] * p[k] for k in range(3)) + X[i][3] for i in range(3)]


def rotate(X, v):
    return [sum(X[i][k] * v[k] for k in range(3)) for i in range(3)]


def col(X, j):
    return [X[0][j], X[1][j], X[2][j]]


def from_xyz_rpy(xyz, rpy):
    """URDF origin: R = Rz(y) Ry(p) Rx(r)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    R = [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
         [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
         [-sp, cp * sr, cp * cr]]
    return [R[0] + [xyz[0]], R[1] + [xyz[1]], R[2] + [xyz[2]], [0.0, 0.0, 0.0, 1.0]]


def mirror(p):
    return [p[0], -p[1], p[2]]


# ---------------------------------------------------------------------------------------
# The URDF at q = 0: X_RL of every link (R = root_link) and its collision primitives.
# ---------------------------------------------------------------------------------------


def numbers(s, n=3):
    v = [float(x) for x in (s or "").split()]
    return v if v else [0.0] * n


def origin_of(elem):
    o = elem.find("origin")
    if o is None:
        return from_xyz_rpy([0, 0, 0], [0, 0, 0])
    return from_xyz_rpy(numbers(o.get("xyz")), numbers(o.get("rpy")))


class Model:
    def __init__(self, urdf_file):
        root = ET.parse(urdf_file).getroot()
        self.X_RL = {"root_link": from_xyz_rpy([0, 0, 0], [0, 0, 0])}
        joints = root.findall("joint")
        pending = [j for j in joints if j.find("parent").get("link") != "world"]
        while pending:  # parents before children (joint angles 0: X_PC = origin)
            rest = []
            for j in pending:
                parent, child = j.find("parent").get("link"), j.find("child").get("link")
                if parent in self.X_RL:
                    self.X_RL[child] = mat_mul(self.X_RL[parent], origin_of(j))
                else:
                    rest.append(j)
            assert len(rest) < len(pending), "links not reachable from root_link"
            pending = rest
        self.collisions = {}
        for link in root.findall("link"):
            for c in link.findall("collision"):
                g = c.find("geometry")[0]
                self.collisions[(link.get("name"), c.get("name"))] = (g.tag, dict(g.attrib), origin_of(c))

    def primitive(self, link, name):
        """(kind, attributes, X_RG) of a collision element, in root_link at q = 0."""
        kind, attrib, X_LG = self.collisions[(link, name)]
        return kind, attrib, mat_mul(self.X_RL[link], X_LG)


# ---------------------------------------------------------------------------------------
# Taxel patterns.
# ---------------------------------------------------------------------------------------


def module_taxels():
    """Channel offset -> (a, b) in the module plane (m) for an apex-up module, centroid at 0:
    the centre (3), its six lattice neighbours and the three outer corners; 6 and 10 are the
    thermal pads (no position)."""
    p, h = PITCH, PITCH * math.sqrt(3) / 2
    return {0: (p, 0.0), 1: (1.5 * p, -h), 2: (0.5 * p, -h), 3: (0.0, 0.0), 4: (-0.5 * p, -h),
            5: (-1.5 * p, -h), 7: (-p, 0.0), 8: (-0.5 * p, h), 9: (0.0, 2 * h), 11: (0.5 * p, h)}


def tiling(strips, per_strip):
    """Module centroids and orientations (a, b, up) of `strips` strips of `per_strip`
    triangles, centred on (0, 0); a along the strips, b across them."""
    out = []
    width = (per_strip + 1) / 2.0 * TILE
    for j in range(strips):
        b_lo = (j - strips / 2.0) * STRIP
        for i in range(per_strip):
            up = (i + j) % 2 == 0
            a = -width / 2.0 + (i + 1) * TILE / 2.0
            b = b_lo + (STRIP / 3.0 if up else 2.0 * STRIP / 3.0)
            out.append((a, b, up))
    return out


def module_plane_points(strips, per_strip):
    """channel id -> (a, b) for the tiled modules, module k = channels 12k..12k+11."""
    pts = {}
    for k, (a0, b0, up) in enumerate(tiling(strips, per_strip)):
        # the module's own axes: its apex points along +b (up) or -b, and the strip runs
        # along a; local (x, y) -> plane (a, b) with y toward the apex
        s = 1.0 if up else -1.0
        for off, (x, y) in module_taxels().items():
            pts[12 * k + off] = (a0 + s * x, b0 + s * y)
    return pts, len(tiling(strips, per_strip))


def on_cylinder(X_RG, radius, length, e0_R, plane, turn=0.0):
    """Maps plane points (u around, v along the axis; u = turn at direction e0_R, v = 0 at
    the middle) onto the lateral surface of a cylinder (frame G, axis z, centred):
    id -> (p_R, n_R)."""
    c, z = col(X_RG, 3)[:3], col(X_RG, 2)
    e0 = unit(sub(e0_R, scale(z, dot(e0_R, z))))
    e1 = cross(z, e0)
    out = {}
    for i, (v, u) in plane.items():
        th = (u - turn) / radius
        assert abs(v) < length / 2, "taxel beyond the cylinder's end"
        n = add(scale(e0, math.cos(th)), scale(e1, math.sin(th)))
        out[i] = (add(add(c, scale(n, radius)), scale(z, v)), n)
    return out


def on_box_face(X_RG, size, n_want_R, up_R, plane):
    """Maps plane points (a horizontal, b along up_R) onto the face of a box whose outward
    normal is closest to n_want_R: id -> (p_R, n_R)."""
    best = None
    for ax in range(3):
        for sgn in (1.0, -1.0):
            n = scale(col(X_RG, ax), sgn)
            if best is None or dot(n, n_want_R) > best[0]:
                best = (dot(n, n_want_R), ax, sgn, n)
    _, ax, sgn, n = best
    c = add(col(X_RG, 3)[:3], scale(n, size[ax] / 2.0))
    b_dir = unit(sub(up_R, scale(n, dot(up_R, n))))
    a_dir = cross(b_dir, n)
    out = {}
    for i, (a, b) in plane.items():
        p = add(add(c, scale(a_dir, a)), scale(b_dir, b))
        # the point must lie on the face (within its edges)
        local = rotate(inverse(X_RG), sub(p, col(X_RG, 3)[:3]))
        for k in range(3):
            assert abs(local[k]) <= size[k] / 2 + 1e-12, "taxel off the box face"
        out[i] = (p, n)
    return out


def palm_points():
    """Palm: channel id -> (x, y) in the left hand frame (m), and the representatives.
    Finger side: three regions of 3 columns x 4 rows less one corner (11 taxels); wrist side:
    7 and 4 taxels. Thermal pads 107, 119, 131, 139 have no position."""
    mm = 0.001
    rows = [-3.0, -9.5, -16.0, -22.5]
    pts, reps, rid = {}, {}, 96
    for yc in (-19.5, 0.0, 19.5):
        cells = [(x, yc + dy) for x in rows for dy in (-6.5, 0.0, 6.5)][:11]
        rep = rid + 4  # the middle column of the second row
        for x, y in cells:
            pts[rid] = (x * mm, y * mm)
            reps[rid] = rep
            rid += 1
        rid += 1  # thermal pad: 107, 119, 131
    wrist = [[(-29.0, -19.5), (-29.0, -13.0), (-29.0, -6.5), (-35.5, -19.5), (-35.5, -13.0),
              (-35.5, -6.5), (-42.0, -13.0)],
             [(-29.0, 6.5), (-29.0, 13.0), (-35.5, 6.5), (-35.5, 13.0)]]
    assert rid == 132
    for cells, rep_index in zip(wrist, (4, 0)):
        rep = rid + rep_index
        for x, y in cells:
            pts[rid] = (x * mm, y * mm)
            reps[rid] = rep
            rid += 1
        if rid == 139:
            rid += 1  # thermal pad 139
    assert rid == 144 and len(pts) == 44
    return pts, reps


# ---------------------------------------------------------------------------------------
# The skin parts.
# ---------------------------------------------------------------------------------------


class Part:
    def __init__(self, file, name, frame, channels, taxels, repr_of, thermal, check):
        self.file, self.name, self.frame, self.channels = file, name, frame, channels
        self.taxels = taxels      # id -> (p_F, n_F)
        self.repr_of = repr_of    # id -> representative id (channels without: -1)
        self.thermal = thermal    # ids of thermal pads (-2)
        self.check = check        # (link, collision) the taxels lie on


def express(model, frame, taxels_R):
    X_FR = inverse(model.X_RL[frame])
    return {i: (apply(X_FR, p), rotate(X_FR, n)) for i, (p, n) in taxels_R.items()}


def module_repr(modules):
    reps, thermal = {}, []
    for k in range(modules):
        for off in range(12):
            if off in (6, 10):
                thermal.append(12 * k + off)
            else:
                reps[12 * k + off] = 12 * k + 3
    return reps, thermal


def build_parts(model):
    parts = []
    # Left side in root_link; the right side is its mirror image.
    for side, sname in (("l", "left"), ("r", "right")):
        mir = (lambda t: t) if side == "l" else (lambda t: {i: (mirror(p), mirror(n)) for i, (p, n) in t.items()})
        # forearm: 3 strips of 8 modules along the axis, centred 10 mm (of arc) from -x of
        # the forearm frame, clear of the elbow cylinder that shows through the forearm's end
        kind, at, X_RG = model.primitive("l_forearm", "forearm")
        plane, modules = module_plane_points(3, 8)
        taxels = on_cylinder(X_RG, float(at["radius"]), float(at["length"]),
                             scale(col(model.X_RL["l_forearm_dh_frame"], 0), -1.0), plane, 0.01)
        reps, thermal = module_repr(modules)
        parts.append(Part("%s_forearm.txt" % sname, "%s_forearm" % side, "%s_forearm_dh_frame" % side, 384,
                          express(model, "%s_forearm_dh_frame" % side, mir(taxels)), reps, thermal,
                          ("%s_forearm" % side, "forearm")))
        # upper arm: 9 strips of 5 modules around the cylinder, seam at +x of the upper-arm frame
        kind, at, X_RG = model.primitive("l_shoulder_3", "upper_arm")
        plane, modules = module_plane_points(9, 5)
        taxels = on_cylinder(X_RG, float(at["radius"]), float(at["length"]),
                             scale(col(model.X_RL["l_upper_arm"], 0), -1.0), plane)
        reps, thermal = module_repr(modules)
        parts.append(Part("%s_upper_arm.txt" % sname, "%s_upper_arm" % side, "%s_upper_arm" % side, 768,
                          express(model, "%s_upper_arm" % side, mir(taxels)), reps, thermal,
                          ("%s_shoulder_3" % side, "upper_arm")))
        # palm: on the palm box face whose normal is the hand frame's -z (left hand)
        kind, at, X_RG = model.primitive("l_hand", "palm")
        X_RH = model.X_RL["l_hand_dh_frame"]
        pts, reps = palm_points()
        taxels = {}
        for i, (x, y) in pts.items():
            taxels[i] = (apply(X_RH, [x, y, 0.0]), scale(col(X_RH, 2), -1.0))
        size = numbers(at["size"])
        for i, (p, n) in taxels.items():  # on the palm face
            local = rotate(inverse(X_RG), sub(p, col(X_RG, 3)[:3]))
            assert all(abs(local[k]) <= size[k] / 2 + 1e-9 for k in range(3)), "palm taxel off the box"
        parts.append(Part("%s_hand.txt" % sname, "%s_hand" % side, "%s_hand_dh_frame" % side, 192,
                          express(model, "%s_hand_dh_frame" % side, mir(taxels)), reps, [107, 119, 131, 139],
                          ("%s_hand" % side, "palm")))
    # torso: the chest box's front face (-x of root_link), 7 strips of 8 modules, apex up
    kind, at, X_RG = model.primitive("chest", "chest")
    plane, modules = module_plane_points(7, 8)
    taxels = on_box_face(X_RG, numbers(at["size"]), [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], plane)
    reps, thermal = module_repr(modules)
    parts.append(Part("torso.txt", "torso", "chest", 768, express(model, "chest", taxels), reps, thermal,
                      ("chest", "chest")))
    return parts


# ---------------------------------------------------------------------------------------
# Checks and the writer.
# ---------------------------------------------------------------------------------------


def distance_to_primitive(model, link, name, p_R):
    kind, at, X_RG = model.primitive(link, name)
    q = apply(inverse(X_RG), p_R)
    if kind == "cylinder":
        r, h = float(at["radius"]), float(at["length"]) / 2
        dr, dz = math.hypot(q[0], q[1]) - r, abs(q[2]) - h
        if dr <= 0 and dz <= 0:
            return max(dr, dz)
        return math.hypot(max(dr, 0.0), max(dz, 0.0))
    if kind == "sphere":
        return norm(q) - float(at["radius"])
    if kind == "box":
        d = [abs(q[k]) - float(x) / 2 for k, x in enumerate(numbers(at["size"]))]
        if max(d) <= 0:
            return max(d)
        return math.sqrt(sum(max(x, 0.0) ** 2 for x in d))
    raise ValueError(kind)


def check_part(model, part):
    X_RF = model.X_RL[part.frame]
    link, name = part.check
    for i, (p, n) in part.taxels.items():
        p_R, n_R = apply(X_RF, p), rotate(X_RF, n)
        assert abs(distance_to_primitive(model, link, name, p_R)) < 1e-6, "%s %d off its surface" % (part.file, i)
        # outward: a point 1 mm along the normal is 1 mm outside
        assert abs(distance_to_primitive(model, link, name, add(p_R, scale(n_R, 1e-3))) - 1e-3) < 1e-6, \
            "%s %d: normal not outward" % (part.file, i)
        # and no other primitive covers it
        for (l, c) in model.collisions:
            assert distance_to_primitive(model, l, c, add(p_R, scale(n_R, 1e-3))) > 0.5e-3, \
                "%s %d: inside %s/%s" % (part.file, i, l, c)
    assert len(part.taxels) == len(set(part.taxels)) and max(part.taxels) < part.channels


def num(x, decimals=6):
    s = "%.*f" % (decimals, x)
    return "0" if float(s) == 0.0 else s


def write_part(part):
    out = ["# periskin iCub skin: %s. GENERATED by tools/robots/generate_icub_skin.py on the" % part.name,
           "# collision primitives of robots/icub/icub.urdf; do not edit. Metres, frame %s." % part.frame,
           "name %s" % part.name,
           "frameName %s" % part.frame,
           "spatial_sampling taxel"]
    repr_list = []
    for i in range(part.channels):
        repr_list.append(-2 if i in part.thermal else part.repr_of.get(i, -1) if i in part.taxels else -1)
    while repr_list and repr_list[-1] == -1:
        repr_list.pop()
    lines, line = [], []
    for v in repr_list:
        line.append(str(v))
        if len(line) == 24:
            lines.append(" ".join(line))
            line = []
    if line:
        lines.append(" ".join(line))
    out.append("taxel2Repr ( " + "\n  ".join(lines) + " )")
    out.append("[calibration]")
    for i in range(part.channels):
        if i in part.taxels:
            p, n = part.taxels[i]
            out.append(" ".join(num(x) for x in p) + " " + " ".join(num(x) for x in unit(n)))
        else:
            out.append("0 0 0 0 0 0")
    return "\n".join(out) + "\n"


def generate(urdf_file):
    model = Model(urdf_file)
    parts = build_parts(model)
    for part in parts:
        check_part(model, part)
    return {p.file: write_part(p) for p in parts}, parts


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    robot_dir = os.path.normpath(os.path.join(here, "..", "..", "robots", "icub"))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--urdf", default=os.path.join(robot_dir, "icub.urdf"), help="default: %(default)s")
    ap.add_argument("--output", default=os.path.join(robot_dir, "skin"), help="folder (default: %(default)s)")
    ap.add_argument("--check", action="store_true", help="exit 1 if a file in the folder differs")
    ap.add_argument("--counts", action="store_true", help="print the taxel counts")
    args = ap.parse_args(argv)
    files, parts = generate(args.urdf)
    if args.counts:
        total = 0
        for p in parts:
            sensing = len(p.taxels)
            total += sensing
            print("%-22s %-20s channels %4d taxels %4d" % (p.file, p.frame, p.channels, sensing))
        print("total taxels %d" % total)
    if args.check:
        stale = []
        for name, text in sorted(files.items()):
            try:
                with open(os.path.join(args.output, name), "r", encoding="utf-8", newline="") as f:
                    if f.read() != text:
                        stale.append(name)
            except OSError:
                stale.append(name)
        if stale:
            print("generate_icub_skin: out of date in %s: %s; rerun tools/robots/generate_icub_skin.py"
                  % (args.output, ", ".join(stale)), file=sys.stderr)
            return 1
        return 0
    os.makedirs(args.output, exist_ok=True)
    for name, text in sorted(files.items()):
        path = os.path.join(args.output, name)
        with open(path + ".tmp", "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(path + ".tmp", path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
