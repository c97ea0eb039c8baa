#!/usr/bin/env python3
"""Writes graspkit's built-in FROG (crates/gripper/assets/frog/frog.urdf and frog.yaml).

The model follows the thesis's §4.1.1 (../shared seeds, "Don't Over Think It", ch. 4)
where it gives numbers and states what it assumes where it does not; the URDF's header
lists both. Run from the repository root: python3 scripts/frog_asset.py
"""
import math
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "crates/gripper/assets/frog"

FINGERS = 5
RING = 0.072          # finger centre lines on this radius (inner faces 130 mm apart)
WIDTH = 0.020         # tangential
THICK = 0.014         # radial
BASE, PROX, DIST = 0.020, 0.038, 0.040  # link lengths, m
GUIDE = (THICK / 2 + 0.004, DIST - 0.008)  # cable guide on the distal link's back: (y, z)
PALM_R, PALM_T = 0.090, 0.020
UPPER = math.radians(50)       # proximal: the guides meet near the axis past this
UPPER_DISTAL = math.radians(40)
LOWER = math.radians(-20)
FLEXURE_K = 0.048     # N m/rad: the reference flexure's instantaneous stiffness
DISTAL_K = 2 * FLEXURE_K  # a thicker distal flexure
BACKSTOP_K = 2.4      # N m/rad added below the straight pose (50x the flexure)
EFFORT = 0.8          # N m: 10 N at the spool, the guide's ~80 mm lever


def fmt(x):
    return f"{x:.6g}"


def urdf():
    header = f"""<?xml version="1.0"?>
<!-- graspkit's FROG (thesis ch. 4, §4.1.1), collision envelope only; grasp metadata,
     flexure springs and the cable in frog.yaml. Written by scripts/frog_asset.py.
     From the thesis: five fingers, each three links joined by two flexures; one
     tension-controlled cable routed around the backs of the fingers over roller guides,
     through the first finger's proximal flexure centre to a 23 mm spool; 10 N design
     tension; teflon bowden tube (mu 0.1) the only sliding friction; 180 mm across, ideal
     largest grasp 130 mm; proximal joint softer than the distal seen from the cable.
     Assumed (the thesis gives no drawing dimensions): finger centre lines on a 72 mm
     radius (inner faces 130 mm apart), links {BASE*1e3:.0f} (glued base), {PROX*1e3:.0f} (proximal)
     and {DIST*1e3:.0f} mm (distal), {WIDTH*1e3:.0f} mm wide, {THICK*1e3:.0f} mm thick; flexure axes on the link centre
     line, the proximal bending -20..50 degrees, the distal -20..40 (then the tips meet; further, the
     guides meet near the hand's axis and the cable's pentagon folds); a guide on each distal link's back, {GUIDE[1]*1e3:.0f} mm up it
     (near the tip: the long lever the thesis's 4.7 eps / 1.6 eps contact forces imply);
     the cable a pentagon through the guides, anchored at finger 0's guide and
     leaving from it to the spool through that finger's proximal flexure centre; the
     bowden tube a quarter turn (pi/2 rad; the thesis gives its mu, not its wrap). Flexures: proximal 0.048 N m/rad (the instantaneous
     stiffness of graspkit's reference flexure, crates/frog), distal twice that (thicker,
     so it bends little before the proximal link touches), a backstop adding 2.4 N m/rad
     below straight. The joint efforts ({EFFORT} N m) are for the kinematic planner only: the
     simulator drives the cable. -->
<robot name="frog">
  <link name="palm">
    <collision>
      <origin xyz="0 0 {fmt(-PALM_T / 2)}"/>
      <geometry>
        <cylinder radius="{fmt(PALM_R)}" length="{fmt(PALM_T)}"/>
      </geometry>
    </collision>
  </link>
"""
    links, joints = [], []
    for i in range(FINGERS):
        for l, length in enumerate([BASE, PROX, DIST]):
            links.append(f"""  <link name="f{i}_l{l}">
    <collision>
      <origin xyz="0 0 {fmt(length / 2)}"/>
      <geometry>
        <box size="{fmt(WIDTH)} {fmt(THICK)} {fmt(length)}"/>
      </geometry>
    </collision>
  </link>
""")
    for i in range(FINGERS):
        a = 2 * math.pi * i / FINGERS
        joints.append(f"""  <joint name="f{i}_j0" type="fixed">
    <origin xyz="{fmt(RING * math.cos(a))} {fmt(RING * math.sin(a))} 0" rpy="0 0 {fmt(a - math.pi / 2)}"/>
    <parent link="palm"/>
    <child link="f{i}_l0"/>
  </joint>
""")
    for j, (parent_len, name) in enumerate([(BASE, "j1"), (PROX, "j2")], start=1):
        for i in range(FINGERS):
            mimic = "" if (i == 0 and j == 1) else '\n    <mimic joint="f0_j1" multiplier="1" offset="0"/>'
            joints.append(f"""  <joint name="f{i}_{name}" type="revolute">
    <origin xyz="0 0 {fmt(parent_len)}"/>
    <parent link="f{i}_l{j - 1}"/>
    <child link="f{i}_l{j}"/>
    <axis xyz="1 0 0"/>
    <limit lower="{fmt(LOWER)}" upper="{fmt(UPPER if j == 1 else UPPER_DISTAL)}" effort="{EFFORT}" velocity="0"/>{mimic}
  </joint>
""")
    return header + "".join(links) + "".join(joints) + "</robot>\n"


def xyz(x, y, z, indent):
    p = " " * indent
    return f'{p}x: {fmt(x)}\n{p}"y": {fmt(y)}\n{p}z: {fmt(z)}\n'


def yaml():
    out = ["# Grasp metadata of graspkit's FROG (graspkit gripper sidecar; docs/gripper-format.md).\n",
           "# Written by scripts/frog_asset.py; the URDF's header says what is assumed. For the\n",
           "# kinematic planner the first proximal flexure is the closing joint and every other\n",
           "# flexure follows it and keeps closing once blocked; the simulator instead pulls the\n",
           "# cable (tendon) against the flexure springs.\n",
           "name: frog\nroot_link: palm\n"]
    out.append("grasp_frame:\n  position:\n" + xyz(0, 0, BASE + PROX, 4)
               + "  orientation:\n    x: 0.0\n    \"y\": 0.0\n    z: 0.0\n    w: 1.0\n")
    out.append("closing:\n  f0_j1: 1.0\nkeeps_closing:\n")
    for j in ("j1", "j2"):
        for i in range(FINGERS):
            if not (i == 0 and j == "j1"):
                out.append(f"- f{i}_{j}\n")
    # The approach posture: every flexure straight (the limits' middle would bend them).
    out.append("eigengrasps:\n  mean:\n")
    for i in range(FINGERS):
        for j in ("j1", "j2"):
            out.append(f"    f{i}_{j}: 0.0\n")
    out.append("  basis:\n  - f0_j1: 1.0\n  bounds:\n"
               f"  - - 0.0\n    - {fmt(UPPER)}\n")
    out.append("contact_sets:\n  envelope:\n")
    for i in range(FINGERS):
        for l, length in ((1, PROX), (2, DIST)):
            for z in (0.3 * length, 0.75 * length):
                out.append(f"  - link: f{i}_l{l}\n    point:\n" + xyz(0, -THICK / 2, z, 6)
                           + "    normal:\n" + xyz(0, -1, 0, 6))
    out.append("springs:\n")
    for j in ("j1", "j2"):
        for i in range(FINGERS):
            k = FLEXURE_K if j == "j1" else DISTAL_K
            out.append(f"  f{i}_{j}:\n    stiffness: {fmt(k)}\n    rest: 0.0\n"
                       f"    backstop:\n      angle: 0.0\n      stiffness: {BACKSTOP_K}\n")
    out.append("tendon:\n  spool_radius: 0.0115\n  max_tension: 10.0\n"
               f"  friction:\n    mu: 0.1\n    wrap: {fmt(math.pi / 2)}\n  route:\n")
    guide = lambda i: f"  - link: f{i}_l2\n    point:\n" + xyz(0, GUIDE[0], GUIDE[1], 6)
    for i in list(range(FINGERS)) + [0]:
        out.append(guide(i))
    out.append("  - link: f0_l0\n    point:\n" + xyz(0, 0, BASE, 6))
    return "".join(out)


if __name__ == "__main__":
    (OUT / "frog.urdf").write_text(urdf())
    (OUT / "frog.yaml").write_text(yaml())
