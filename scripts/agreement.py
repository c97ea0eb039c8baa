"""Lift-test agreement between graspkit (rapier3d) and MuJoCo: the same grasps, the same
gripper envelope (the built-in robotiq-2f85: housing, two pads on independent,
force-limited slides) and the same protocol; a confusion matrix per object.

Run through scripts/agreement.sh, which builds graspkit and installs MuJoCo into a local
virtual environment. A measurement tool: no test depends on it (issue 14).

Protocol (graspkit's `simulate lift` defaults): the open hand at X_OG, gravity off, the
jaws close at 0.1 m/s and squeeze with 40 N each (for 0.1 s after they stop); gravity on,
0.25 s still, lift 10 cm in 1 s (minimum jerk), shake 2 s (±15 mm along x and y and
±0.2 rad about x and y through the grasp frame's origin at 2 Hz, ramped over 0.25 s),
hold 0.5 s. μ 0.8. Verdicts: penetrates at start (the open hand overlaps the object by
more than 1 mm), closed on nothing, dropped (no touch for 0.1 s or 5 cm from where the
hand held it), slipped (20 mm or more), held.
"""

import json
import math
import os
import subprocess
import sys
from collections import Counter, defaultdict

import mujoco
import numpy as np

MU = 0.8
FORCE = 40.0
DT = 0.001
# Contact stiffness as MuJoCo's time constant, s: 4 steps, the stiffest that stays stable at
# dt 1 ms (MuJoCo's default 0.02 lets the pads sink into the object and its soft friction
# creep; see docs/benchmarks.md, "Agreement with MuJoCo").
CONTACT_TIMECONST = 0.004
# graspkit's `SimSettings::jaw_damping`: a jaw's drive resists being back-driven with up to
# this fraction of its effort (a gear train is not freely back-drivable), as joint friction.
JAW_DAMPING = 0.1
# Reflected drive inertia of a jaw, kg. Without it the 40 g jaw's force-limited velocity
# servo is unstable at dt 1 ms (a clamped actuator loses MuJoCo's implicit damping): the
# force flipped between ±40 N every step and the jaws closed at 0.46 m/s, not 0.1 m/s,
# knocking light objects away. 40 N · dt / 1 kg = 0.04 m/s per step keeps it tracking.
JAW_ARMATURE = 1.0


# Contact dimensionality: 3, sliding friction only. MuJoCo's multi-point convex collision
# gives a pad several contact points whose lever arms already resist spin — 1.7–1.8 times
# the pads' limit surface on the torsion test (scripts/agreement_torsion.py) — and condim
# 4's torsional coefficient (μ times the pad's mean lever arm, 12 mm) adds to it at every
# point (2.0–2.1 times).
CONDIM = 3


def contact_attrs():
    """The friction attributes of every geom."""
    if CONDIM == 4:
        return f'friction="{MU} {MU * 0.012} 0.0001" condim="4"'
    return f'friction="{MU}" condim="3"'


def gripper_xml():
    """The robotiq-2f85 envelope of crates/gripper/assets/robotiq_2f85 (E at the flange)."""
    fingers = ""
    for name, side in (("left", 1), ("right", -1)):
        fingers += f"""
      <body name="{name}" gravcomp="1">
        <joint name="{name}" type="slide" axis="0 {side} 0" range="0 0.0425" damping="0"
               frictionloss="{JAW_DAMPING * FORCE}" armature="{JAW_ARMATURE}"/>
        <geom name="{name}_pad" type="box" size="0.011 0.003 0.019" pos="0 {0.003 * side} 0.15"
              density="1500" {contact_attrs()}/>
        <geom name="{name}_body" type="box" size="0.011 0.007 0.0345" pos="0 {0.013 * side} 0.1345"
              density="1500" {contact_attrs()}/>
      </body>"""
    # The palm is a free body welded to a mocap target: a teleported mocap body has no
    # velocity, so friction (velocity-level in MuJoCo) would let the pads slide past.
    return f"""
    <body name="target" mocap="true"/>
    <body name="palm" gravcomp="1">
      <freejoint/>
      <geom name="housing" type="box" size="0.0375 0.045 0.05" pos="0 0 0.05"
            {contact_attrs()}/>{fingers}
    </body>"""


def object_xml(mesh_file, scale, props, parts):
    """The object body: graspkit's mass properties (`mesh info`: the mesh's own centre of
    mass and inertia, not its hull's, which MuJoCo would compute for a concave mesh), and
    as collision geometry the mesh (MuJoCo collides with its convex hull) or, for a grasp
    graspkit tested against its V-HACD decomposition, the same convex parts."""
    friction = contact_attrs()
    if parts is None:
        assets = f'<mesh name="object" file="{os.path.abspath(mesh_file)}" scale="{scale} {scale} {scale}"/>'
        geoms = f'<geom name="object" type="mesh" mesh="object" {friction}/>'
    else:
        assets = "".join(
            f'<mesh name="part{k}" vertex="{" ".join(f"{c:.9g}" for v in part for c in v)}"/>'
            for k, part in enumerate(parts)
        )
        geoms = "".join(f'<geom type="mesh" mesh="part{k}" {friction}/>' for k in range(len(parts)))
    c, i = props["center_of_mass"], props["inertia"]
    inertial = (
        f'<inertial pos="{c["x"]} {c["y"]} {c["z"]}" mass="{props["mass"]}" '
        f'fullinertia="{i[0][0]} {i[1][1]} {i[2][2]} {i[0][1]} {i[0][2]} {i[1][2]}"/>'
    )
    return assets, f'<body name="object"><freejoint/>{inertial}{geoms}</body>'


def model_xml(mesh_file, scale, props, parts):
    assets, body = object_xml(mesh_file, scale, props, parts)
    actuators = "".join(
        f'<velocity name="{n}" joint="{n}" kv="2000" forcerange="-{FORCE} {FORCE}" forcelimited="true"/>'
        for n in ("left", "right")
    )
    return f"""
<mujoco>
  <compiler inertiafromgeom="auto"/>
  <option timestep="{DT}" gravity="0 0 0" cone="elliptic" impratio="10" noslip_iterations="5" integrator="implicitfast"/>
  <default><geom solref="{CONTACT_TIMECONST} 1"/></default>
  <asset>{assets}</asset>
  <worldbody>
    {body}
    {gripper_xml()}
  </worldbody>
  <contact>
    <exclude body1="palm" body2="left"/><exclude body1="palm" body2="right"/>
    <exclude body1="left" body2="right"/>
  </contact>
  <equality><weld body1="target" body2="palm" solref="0.002 1"/></equality>
  <actuator>{actuators}</actuator>
</mujoco>"""


def quat_wxyz(q):
    return np.array([q["w"], q["x"], q["y"], q["z"]])


def mul_quat(a, b):
    out = np.zeros(4)
    mujoco.mju_mulQuat(out, a, b)
    return out


def rotate(q, v):
    out = np.zeros(3)
    mujoco.mju_rotVecQuat(out, np.asarray(v, float), q)
    return out


def axis_angle(axis, angle):
    out = np.zeros(4)
    mujoco.mju_axisAngle2Quat(out, np.asarray(axis, float), angle)
    return out


def smoothstep(x):
    x = min(max(x, 0.0), 1.0)
    return x * x * (3 - 2 * x)


def wrist_motion(t):
    """Displacement and rotation of the wrist t seconds after gravity came on."""
    t = max(t - 0.25, 0.0)
    s = min(t / 1.0, 1.0)
    d = np.array([0.0, 0.0, 0.1 * s**3 * (10 - 15 * s + 6 * s * s)])
    r = np.array([1.0, 0, 0, 0])
    ts = t - 1.0
    if 0 < ts <= 2.0:
        env = smoothstep(ts / 0.25) * smoothstep((2.0 - ts) / 0.25)
        w = 2 * math.pi * 2.0
        sn, cs = math.sin(w * ts), math.cos(w * ts)
        d = d + np.array([0.015 * sn, 0.015 * cs, 0.0]) * env
        r = mul_quat(axis_angle([1, 0, 0], 0.2 * sn * env), axis_angle([0, 1, 0], 0.2 * cs * env))
    return d, r


class Sim:
    def __init__(self, mesh_file, scale, props, parts=None):
        self.model = mujoco.MjModel.from_xml_string(model_xml(mesh_file, scale, props, parts))
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.obj = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "object")
        self.fingers = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n) for n in ("left", "right")]
        self.hand = set(self.fingers) | {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "palm")}
        self.palm_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "palm")
        palm = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "palm")
        self.palm = m.jnt_qposadr[m.body_jntadr[palm]]
        self.joints = [m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in ("left", "right")]

    def touching(self):
        d, m = self.data, self.model
        for c in d.contact[: d.ncon]:
            b1, b2 = m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]
            if (b1 == self.obj and b2 in self.hand) or (b2 == self.obj and b1 in self.hand):
                if c.dist < 1e-4:
                    return True
        return False

    def deepest(self):
        d, m = self.data, self.model
        depth = 0.0
        for c in d.contact[: d.ncon]:
            b1, b2 = m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]
            if self.obj in (b1, b2) and (b1 in self.hand or b2 in self.hand):
                depth = max(depth, -c.dist)
        return depth

    def in_hand(self):
        d = self.data
        mid = (d.xpos[self.fingers[0]] + d.xpos[self.fingers[1]]) / 2
        inv = d.xquat[self.palm_body] * np.array([1, -1, -1, -1])
        return rotate(inv, d.xpos[self.obj] - mid)

    def lift(self, X_OG):
        """The verdict of one grasp: X_OG as (position, quaternion wxyz)."""
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        p_OG, q_OG = X_OG
        # X_OE = X_OG · X_GE with X_GE = translation (0, 0, −0.15).
        p_OE = p_OG + rotate(q_OG, [0, 0, -0.15])
        d.mocap_pos[0], d.mocap_quat[0] = p_OE, q_OG
        d.qpos[self.palm : self.palm + 3] = p_OE
        d.qpos[self.palm + 3 : self.palm + 7] = q_OG
        for a in self.joints:
            d.qpos[a] = 0.0425
        m.opt.gravity[:] = 0
        mujoco.mj_forward(m, d)
        if self.deepest() > 1e-3:
            return "penetrates at start"
        d.ctrl[:] = -0.1
        still, prev = 0, d.qpos[self.joints].copy()
        for _ in range(int(1.0 / DT)):
            mujoco.mj_step(m, d)
            q = d.qpos[self.joints].copy()
            still = still + 1 if np.all(np.abs(q - prev) < 1e-6 * DT * 240) else 0
            prev = q
            if still >= int(0.05 / DT):
                break
        for _ in range(int(0.1 / DT)):
            mujoco.mj_step(m, d)
        if not self.touching():
            return "closed on nothing"
        m.opt.gravity[:] = [0, 0, -9.80665]
        ref = self.in_hand()
        untouched, slip = 0, 0.0
        for k in range(1, int(3.75 / DT) + 1):
            dp, r = wrist_motion(k * DT)
            # T = translate(p_G0 + d) · rotate(r) · translate(−p_G0), applied to X_WE0.
            q = mul_quat(r, q_OG)
            d.mocap_quat[0] = q
            d.mocap_pos[0] = p_OG + dp + rotate(r, p_OE - p_OG)
            mujoco.mj_step(m, d)
            untouched = 0 if self.touching() else untouched + 1
            slip = float(np.linalg.norm(self.in_hand() - ref))
            if untouched * DT > 0.1 or slip > 0.05:
                return "dropped"
        return "slipped" if slip >= 0.02 else "held"


def run(cmd, env=None):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, env=env).stdout


def mass_properties(gk, path, scale, mass):
    """graspkit's mass properties of the mesh (centre of mass and inertia about it, in the
    mesh frame), scaled to the lift test's mass."""
    info = json.loads(run([gk, "mesh", "info", path, "--scale", scale, "--json"]))
    k = mass / info["mass"]
    return {"mass": mass, "center_of_mass": info["center_of_mass"],
            "inertia": [[k * x for x in row] for row in info["inertia"]]}


def decomposition(cache):
    """The V-HACD parts graspkit computed into its cache folder (one object per folder), or
    None when no grasp needed them."""
    folder = os.path.join(cache, "graspkit", "vhacd")
    files = sorted(os.listdir(folder)) if os.path.isdir(folder) else []
    if not files:
        return None
    assert len(files) == 1, f"one decomposition expected in {folder}"
    with open(os.path.join(folder, files[0])) as f:
        return json.load(f)


def perturbed(records):
    """The first planned grasps moved 2 cm along the pads (x of G), 2 cm back along the
    approach, and 1 cm across the closing axis: grasps near the edge of holding."""
    out = []
    for r in records[:6]:
        for k, offset in enumerate(([0.02, 0, 0], [0, 0, -0.02], [0, 0.01, 0])):
            q = quat_wxyz(r["pose"]["orientation"])
            p = np.array([r["pose"]["position"][a] for a in "xyz"]) + rotate(q, offset)
            c = json.loads(json.dumps(r))
            c["id"] = 10_000 + 10 * r["id"] + k
            c["pose"]["position"] = {"x": p[0], "y": p[1], "z": p[2]}
            out.append(c)
    return out


def main():
    gk, work, *objects = sys.argv[1:]
    table = {}
    disagreements = defaultdict(Counter)
    for spec in objects:
        name, path, scale = spec.split("=")[0], *spec.split("=")[1].split("@")
        grasps = os.path.join(work, f"{name}.json")
        run([gk, "plan", "--object", path, "--scale", scale, "--gripper", "robotiq-2f85",
             "--grasps", "40", "--out", grasps, "--quiet"])
        with open(grasps) as f:
            file = json.load(f)
        file["grasps"] = file["grasps"] + perturbed(file["grasps"])
        with open(grasps, "w") as f:
            json.dump(file, f)
        # A cache folder of this object's own, so that its decomposition is the one file in it.
        cache = os.path.join(work, f"{name}.cache")
        ours = json.loads(run([gk, "simulate", "lift", "--object", path, "--scale", scale,
                               "--gripper", "robotiq-2f85", "--grasps", grasps, "--json"],
                              env={**os.environ, "XDG_CACHE_HOME": cache}))
        props = mass_properties(gk, path, scale, ours["mass"])
        sims = {False: Sim(path, float(scale), props)}
        parts = decomposition(cache)
        if parts is not None:
            sims[True] = Sim(path, float(scale), props, parts)
        matrix = Counter()
        # Planned grasps (not the perturbed ones) that start inside the object, per engine.
        planned_inside = [0, 0]
        for rec, v in zip(file["grasps"], ours["grasps"]):
            q = quat_wxyz(rec["pose"]["orientation"])
            p = np.array([rec["pose"]["position"][a] for a in "xyz"])
            # The collision shape graspkit tested this grasp against: hull or decomposition.
            theirs = sims[v["collision_parts"] > 1].lift((p, q))
            mine = v["failure"] or "held"
            matrix[(mine, theirs)] += 1
            if rec["id"] < 10_000:
                planned_inside[0] += mine == "penetrates at start"
                planned_inside[1] += theirs == "penetrates at start"
            if (mine == "held") != (theirs == "held"):
                disagreements[name][(mine, theirs)] += 1
        total = sum(matrix.values())
        if total == 0:
            print(f"{name}: no grasp planned", flush=True)
            continue
        table[name] = (matrix, ours["mass"], planned_inside)
        agree = sum(n for (a, b), n in matrix.items() if (a == "held") == (b == "held"))
        print(f"{name}: {agree}/{total} agree on held ({100 * agree / total:.0f} %): {dict(matrix)}", flush=True)
    print("\n| object | mass kg | grasps | agree | graspkit held / MuJoCo held | planned grasps penetrating at start (graspkit / MuJoCo) | disagreements (graspkit, MuJoCo) |")
    print("|---|---|---|---|---|---|---|")
    all_agree = all_total = 0
    for name, (matrix, mass, inside) in table.items():
        total = sum(matrix.values())
        agree = sum(n for (a, b), n in matrix.items() if (a == "held") == (b == "held"))
        ours_held = sum(n for (a, _), n in matrix.items() if a == "held")
        theirs_held = sum(n for (_, b), n in matrix.items() if b == "held")
        dis = ", ".join(f"{n}× ({a}, {b})" for (a, b), n in disagreements[name].most_common())
        print(f"| {name} | {mass:.3f} | {total} | {100 * agree / total:.0f} % | {ours_held} / {theirs_held} | {inside[0]} / {inside[1]} | {dis or '-'} |")
        all_agree += agree
        all_total += total
    print(f"\nAll: {all_agree}/{all_total} verdicts agree on held or not ({100 * all_agree / all_total:.1f} %).")


if __name__ == "__main__":
    main()
