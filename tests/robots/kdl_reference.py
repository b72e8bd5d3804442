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

# case name -> (URDF file, relative to the repository, and the tip links)
CASES = {
    "panda": ("public/robots/panda/panda_arm_hand.urdf", ["panda_hand"]),
    "panda-fingers": ("public/robots/panda/panda_arm_hand.urdf", ["panda_leftfinger", "panda_rightfinger"]),
    "iiwa14": ("public/robots/iiwa14/iiwa14_no_collision.urdf", ["iiwa_link_ee"]),
    "prismatic-arm": ("tests/data/urdf/prismatic-arm.urdf", ["tool"]),
    "continuous-scara": ("tests/data/urdf/continuous-scara.urdf", ["tcp"]),
    "biped-tree": ("tests/data/urdf/biped-tree.urdf", ["left_foot", "right_foot"]),
    "solo12": ("public/robots/solo12/solo12.urdf", ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]),
}


def floats(text, default):
    return [float(x) for x in text.split()] if text is not None else default


def read_urdf(path):
    """The joints of a URDF file by child link: name, type, parent, origin, axis, limits."""
    robot = ET.parse(path).getroot()
    assert robot.tag == "robot", path
    by_child = {}
    for j in robot.findall("joint"):  # direct children only (not <transmission>'s joints)
        origin = j.find("origin")
        axis = j.find("axis")
        limit = j.find("limit")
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


def main():
    os.makedirs(OUT, exist_ok=True)
    for case, (file, tips) in CASES.items():
        by_child = read_urdf(os.path.join(REPO, file))
        paths = {tip: path_to(by_child, tip) for tip in tips}
        movable = []
        for tip in tips:
            for j in paths[tip]:
                if j["type"] != "fixed" and j not in movable:
                    movable.append(j)
        rng = random.Random(SEED)
        vectors = [{j["name"]: 0.0 for j in movable}]
        for _ in range(SAMPLES):
            q = {}
            for j in movable:
                lo, hi = j["limits"] if j["limits"] is not None else (-math.pi, math.pi)
                q[j["name"]] = lo + (hi - lo) * rng.random()
            vectors.append(q)
        samples = []
        for q in vectors:
            out = {"q": q, "tips": {}}
            for tip in tips:
                chain = kdl_chain(paths[tip])
                names = [j["name"] for j in paths[tip] if j["type"] != "fixed"]
                qa = kdl.JntArray(len(names))
                for i, n in enumerate(names):
                    qa[i] = q[n]
                f = kdl.Frame()
                assert kdl.ChainFkSolverPos_recursive(chain).JntToCart(qa, f) >= 0
                jac = kdl.Jacobian(len(names))
                assert kdl.ChainJntToJacSolver(chain).JntToJac(qa, jac) >= 0
                out["tips"][tip] = {
                    "joints": names,
                    "frame": [[f.M[r, k] for k in range(3)] + [f.p[r]] for r in range(3)] + [[0.0, 0.0, 0.0, 1.0]],
                    "jacobian": [[jac[r, k] for k in range(len(names))] for r in range(6)],
                }
            samples.append(out)
        doc = {
            "about": "Orocos KDL reference (PyKDL 1.5.1, Debian); written by tests/robots/kdl_reference.py",
            "urdf": file,
            "tips": tips,
            "seed": SEED,
            "samples": samples,
        }
        with open(os.path.join(OUT, case + ".json"), "w") as fh:
            json.dump(doc, fh, indent=1)
            fh.write("\n")
        print(case, len(samples), "samples,", len(movable), "movable joints")


if __name__ == "__main__":
    main()
