#!/usr/bin/python3
"""Reference FK and Jacobians of URDF robots from Orocos KDL, for tests/robots/kdl.test.ts.

Regenerate (Debian; the tests themselves need only the JSON this writes, not KDL):

    apt-get install -y python3-pykdl
    /usr/bin/python3 tests/robots/kdl_reference.py

It writes tests/data/urdf-kdl/<case>.json for every case in CASES. Debian's python3 with its
python3-pykdl (1.5.1), and xml.etree for the URDF: KDL's Python bindings have no URDF parser,
so the chain is built here from KDL Joint, Frame and Segment objects, the way ROS's kdl_parser
does it (a segment per URDF joint: its joint at the joint origin F, axis F.M·axis, and f_tip = F).
This reader of URDF is written separately from src/robots/urdf.ts on purpose: the two agree
only if both read the format as its specification says.

For each case and each sample (q = 0, then SAMPLES random joint vectors from random.Random(SEED),
uniform within the limits; continuous joints in [-pi, pi]) and each tip it records:
  - frame: the tip link's frame in the root link's frame, 4x4 row-major (ChainFkSolverPos_recursive);
  - jacobian: the 6xn geometric Jacobian, rows v_x v_y v_z w_x w_y w_z, reference point at the
    tip, expressed in the root frame (ChainJntToJacSolver), columns in the path's joint order;
  - joints: the names of the path's movable joints (the Jacobian's columns).

Mimic joints. A URDF joint M with <mimic joint="L" multiplier="a" offset="b"/> (defaults a = 1,
b = 0) follows L: q_M = a*q_L + b. L may itself be a mimic joint; the chain is resolved to its
root leader R, composing the maps: if q_L = a_L*q_R + b_L then q_M = (a*a_L)*q_R + (a*b_L + b).
The coordinates of a case are then the non-mimic movable joints on the union of the tips' paths
plus every root leader that a mimic joint on those paths follows (even one on no path), in order
of first appearance walking each tip's path from the root, tips in order, a leader taking the
place where it or its first follower appears. A sample's q holds the coordinates only; each
path joint's value is expanded from them (q_j = a_j*q_c(j) + b_j, with a_j = 1, b_j = 0 for a
joint that is its own coordinate). A leader is sampled uniformly within the intersection of its
own limits ([-pi, pi] if continuous) and, for each follower on the paths that has limits,
[(lo_M - b_M)/a_M, (hi_M - b_M)/a_M] (ends swapped when a_M < 0), so every joint stays within
its own limits. KDL has no mimic joints: it computes FK and the 6 x n_path per-joint Jacobian
J_j of each tip's chain exactly as without them, and the coordinate Jacobian follows by the
chain rule, dx/dq_c = sum over the path's joints j with coordinate c of (dx/dq_j)(dq_j/dq_c):

    J_c = sum_{j : c(j) = c} a_j * J_j.

For a case with a mimic joint on its paths, each tip then records joints = the coordinates that
move it (in the case's coordinate order) and jacobian = those summed columns, and also
kdl_joints (the path's movable joints), kdl_q (their expanded values, by name) and kdl_jacobian
(KDL's per-joint Jacobian) so that a reader can redo the sum; the file adds coordinates (each
coordinate's name, sampled limits and followers on the paths with their resolved multiplier and
offset). Before writing, every summed column is checked against a central difference of KDL's
FK in that coordinate, (FK(q + h e_c) - FK(q - h e_c)) / 2h with h = FD_STEP, in position and
rotation (the angular part from dR R^T), to FD_TOLERANCE: the data proves the chain rule rather
than assuming it. Cases without mimic joints are written exactly as before.
"""
import json
import math
import os
import random
import xml.etree.ElementTree as ET

import PyKDL as kdl

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
OUT = os.path.join(REPO, "tests", "data", "urdf-kdl")
SEED = 2323
SAMPLES = 24
# the finite-difference check of the mimic cases' summed Jacobian columns
FD_STEP = 1e-6
FD_TOLERANCE = 1e-6
# rounding allowed in the check that each follower's value is within its limits
LIMIT_SLACK = 1e-12

# case name -> (URDF file, relative to the repository, and the tip links)
CASES = {
    "panda": ("public/robots/panda/panda_arm_hand.urdf", ["panda_hand"]),
    "panda-fingers": ("public/robots/panda/panda_arm_hand.urdf", ["panda_leftfinger", "panda_rightfinger"]),
    "iiwa14": ("public/robots/iiwa14/iiwa14_no_collision.urdf", ["iiwa_link_ee"]),
    "prismatic-arm": ("tests/data/urdf/prismatic-arm.urdf", ["tool"]),
    "continuous-scara": ("tests/data/urdf/continuous-scara.urdf", ["tcp"]),
    "biped-tree": ("tests/data/urdf/biped-tree.urdf", ["left_foot", "right_foot"]),
    "solo12": ("public/robots/solo12/solo12.urdf", ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]),
    "mimic-arm": ("tests/data/urdf/mimic-arm.urdf", ["tool"]),
    "mimic-gripper": ("tests/data/urdf/mimic-gripper.urdf", ["left_tip", "right_tip"]),
    # one tip whose path holds only followers of a leader (finger_joint) that is not on it
    "mimic-gripper-right": ("tests/data/urdf/mimic-gripper.urdf", ["right_tip"]),
}


def floats(text, default):
    return [float(x) for x in text.split()] if text is not None else default


def read_urdf(path):
    """The joints of a URDF file by child link: name, type, parent, origin, axis, limits, mimic."""
    robot = ET.parse(path).getroot()
    assert robot.tag == "robot", path
    by_child = {}
    for j in robot.findall("joint"):  # direct children only (not <transmission>'s joints)
        origin = j.find("origin")
        axis = j.find("axis")
        limit = j.find("limit")
        mimic = j.find("mimic")
        by_child[j.find("child").get("link")] = {
            "name": j.get("name"),
            "type": j.get("type"),
            "parent": j.find("parent").get("link"),
            "xyz": floats(origin.get("xyz") if origin is not None else None, [0.0, 0.0, 0.0]),
            "rpy": floats(origin.get("rpy") if origin is not None else None, [0.0, 0.0, 0.0]),
            # URDF: a missing axis is (1, 0, 0)
            "axis": floats(axis.get("xyz") if axis is not None else None, [1.0, 0.0, 0.0]),
            "limits": (
                (float(limit.get("lower", "0")), float(limit.get("upper", "0")))
                if limit is not None and j.get("type") in ("revolute", "prismatic")
                else None
            ),
            # URDF: <mimic joint= multiplier="1" offset="0">, the defaults when left out
            "mimic": (
                {
                    "joint": mimic.get("joint"),
                    "multiplier": float(mimic.get("multiplier", "1")),
                    "offset": float(mimic.get("offset", "0")),
                }
                if mimic is not None
                else None
            ),
        }
    return by_child


def path_to(by_child, tip):
    """The joints from the root link down to `tip`."""
    path = []
    link = tip
    while link in by_child:
        path.append(by_child[link])
        link = by_child[link]["parent"]
    return list(reversed(path))


def kdl_chain(path):
    chain = kdl.Chain()
    for j in path:
        # F = Trans(xyz) * RPY(roll, pitch, yaw); KDL's RPY is rotation about the fixed x, y, z
        frame = kdl.Frame(kdl.Rotation.RPY(*j["rpy"]), kdl.Vector(*j["xyz"]))
        if j["type"] == "fixed":
            joint = kdl.Joint(j["name"], kdl.Joint.Fixed)
        else:
            a = kdl.Vector(*j["axis"])
            a = a / a.Norm()
            kind = kdl.Joint.TransAxis if j["type"] == "prismatic" else kdl.Joint.RotAxis
            joint = kdl.Joint(j["name"], frame.p, frame.M * a, kind)
        chain.addSegment(kdl.Segment(j["name"], joint, frame))
    return chain


def resolve(by_name, j):
    """The root leader of joint j and the map q_j = a*q_root + b, followed through mimics of mimics."""
    a, b = 1.0, 0.0
    seen = [j["name"]]
    while j["mimic"] is not None:
        m = j["mimic"]
        assert m["joint"] in by_name, "%s mimics %r, which is no joint" % (j["name"], m["joint"])
        # q_j = m*q_L + o and q_L = a'*q_R + b'  =>  composing from j outwards: a <- a*m, b <- a*o + b
        b = a * m["offset"] + b
        a = a * m["multiplier"]
        j = by_name[m["joint"]]
        assert j["name"] not in seen, "mimic loop: %s" % " -> ".join(seen + [j["name"]])
        assert j["type"] != "fixed", "%s mimics the fixed joint %s" % (seen[-1], j["name"])
        seen.append(j["name"])
    return j, a, b


def coordinate_limits(leader, followers):
    """The leader's range in which it and every follower (joint, a, b) stay within their limits."""
    lo, hi = leader["limits"] if leader["limits"] is not None else (-math.pi, math.pi)
    for j, a, b in followers:
        if j["limits"] is None:
            continue
        flo, fhi = j["limits"]
        if a == 0:
            assert flo <= b <= fhi, "%s is fixed at %g, outside its limits" % (j["name"], b)
            continue
        # flo <= a*q + b <= fhi  <=>  q in [(flo - b)/a, (fhi - b)/a], ends swapped when a < 0
        ends = sorted(((flo - b) / a, (fhi - b) / a))
        lo, hi = max(lo, ends[0]), min(hi, ends[1])
    assert lo <= hi, "%s: no value keeps every follower within its limits" % leader["name"]
    return lo, hi


def tip_frame(chain, qs):
    qa = kdl.JntArray(len(qs))
    for i, v in enumerate(qs):
        qa[i] = v
    f = kdl.Frame()
    assert kdl.ChainFkSolverPos_recursive(chain).JntToCart(qa, f) >= 0
    return f


def main():
    os.makedirs(OUT, exist_ok=True)
    worst_fd = [0.0, 0.0]  # position rows, rotation rows
    for case, (file, tips) in CASES.items():
        by_child = read_urdf(os.path.join(REPO, file))
        by_name = {j["name"]: j for j in by_child.values()}
        paths = {tip: path_to(by_child, tip) for tip in tips}
        # each path joint's coordinate and map: joint name -> (coordinate joint, a, b)
        coord_of = {}
        coordinates = []
        followers = {}
        for tip in tips:
            for j in paths[tip]:
                if j["type"] == "fixed":
                    continue
                leader, a, b = resolve(by_name, j)
                coord_of[j["name"]] = (leader, a, b)
                if leader not in coordinates:
                    coordinates.append(leader)
                if leader is not j:
                    followers.setdefault(leader["name"], [])
                    if j["name"] not in [f[0]["name"] for f in followers[leader["name"]]]:
                        followers[leader["name"]].append((j, a, b))
        mimic = bool(followers)
        limits = {c["name"]: coordinate_limits(c, followers.get(c["name"], [])) for c in coordinates}
        rng = random.Random(SEED)
        vectors = [{c["name"]: 0.0 for c in coordinates}]
        for _ in range(SAMPLES):
            q = {}
            for c in coordinates:
                lo, hi = limits[c["name"]]
                q[c["name"]] = lo + (hi - lo) * rng.random()
            vectors.append(q)

        def expand(q, names):
            # q_j = a_j*q_c(j) + b_j
            return [coord_of[n][1] * q[coord_of[n][0]["name"]] + coord_of[n][2] for n in names]

        samples = []
        for q in vectors:
            out = {"q": q, "tips": {}}
            for tip in tips:
                chain = kdl_chain(paths[tip])
                names = [j["name"] for j in paths[tip] if j["type"] != "fixed"]
                qs = expand(q, names)
                if mimic:  # every joint within its own limits (q = 0 too: these robots are made so)
                    for n, v in zip(names, qs):
                        lim = by_name[n]["limits"]
                        assert lim is None or lim[0] - LIMIT_SLACK <= v <= lim[1] + LIMIT_SLACK, (case, n, v)
                f = tip_frame(chain, qs)
                qa = kdl.JntArray(len(names))
                for i, v in enumerate(qs):
                    qa[i] = v
                jac = kdl.Jacobian(len(names))
                assert kdl.ChainJntToJacSolver(chain).JntToJac(qa, jac) >= 0
                per_joint = [[jac[r, k] for k in range(len(names))] for r in range(6)]
                frame = [[f.M[r, k] for k in range(3)] + [f.p[r]] for r in range(3)] + [[0.0, 0.0, 0.0, 1.0]]
                if not mimic:
                    out["tips"][tip] = {"joints": names, "frame": frame, "jacobian": per_joint}
                    continue
                # J_c = sum over the path's joints j with coordinate c of a_j*J_j
                cols = [c["name"] for c in coordinates if any(coord_of[n][0] is c for n in names)]
                summed = [[0.0] * len(cols) for _ in range(6)]
                for k, n in enumerate(names):
                    c = cols.index(coord_of[n][0]["name"])
                    for r in range(6):
                        summed[r][c] += coord_of[n][1] * per_joint[r][k]
                # check: the summed column equals the central difference of FK in that coordinate
                for c, cn in enumerate(cols):
                    plus, minus = dict(q), dict(q)
                    plus[cn] += FD_STEP
                    minus[cn] -= FD_STEP
                    fp, fm = tip_frame(chain, expand(plus, names)), tip_frame(chain, expand(minus, names))
                    v = [(fp.p[r] - fm.p[r]) / (2 * FD_STEP) for r in range(3)]
                    # [w]x = dR/dq R^T
                    dr = [[(fp.M[r, k] - fm.M[r, k]) / (2 * FD_STEP) for k in range(3)] for r in range(3)]
                    w_x = [[sum(dr[r][k] * f.M[m, k] for k in range(3)) for m in range(3)] for r in range(3)]
                    w = [w_x[2][1], w_x[0][2], w_x[1][0]]
                    for r, d in enumerate(v + w):
                        err = abs(d - summed[r][c])
                        worst_fd[r // 3] = max(worst_fd[r // 3], err)
                        assert err < FD_TOLERANCE, (case, tip, cn, r, d, summed[r][c])
                out["tips"][tip] = {
                    "joints": cols,
                    "frame": frame,
                    "jacobian": summed,
                    "kdl_joints": names,
                    "kdl_q": dict(zip(names, qs)),
                    "kdl_jacobian": per_joint,
                }
            samples.append(out)
        doc = {
            "about": "Orocos KDL reference (PyKDL 1.5.1, Debian); written by tests/robots/kdl_reference.py",
            "urdf": file,
            "tips": tips,
            "seed": SEED,
        }
        if mimic:
            doc["coordinates"] = [
                {
                    "name": c["name"],
                    "limits": list(limits[c["name"]]),
                    "followers": [
                        {"joint": j["name"], "multiplier": a, "offset": b} for j, a, b in followers.get(c["name"], [])
                    ],
                }
                for c in coordinates
            ]
        doc["samples"] = samples
        with open(os.path.join(OUT, case + ".json"), "w") as fh:
            json.dump(doc, fh, indent=1)
            fh.write("\n")
        print(
            case,
            len(samples),
            "samples,",
            len(coordinates),
            "coordinates,",
            len(coord_of),
            "movable joints:",
            ", ".join(c["name"] for c in coordinates),
        )
    print("summed Jacobian columns vs central difference of FK, worst |difference|: v %.3g, w %.3g" % tuple(worst_fd))


if __name__ == "__main__":
    main()
