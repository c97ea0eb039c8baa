"""MuJoCo's torsional friction against the limit surface, on graspkit's torsion test
(crates/simulation/tests/quasi_static.rs): a 1 kg box, 240 × 50 × 60 mm, held from above by
the robotiq-2f85's pads d = 5, 7 and 9 cm from its centre of mass, μ 0.5, gravity on, the
hand still for 1 s; "held" is under 8 mm of slip. Prints, for condim 3 and 4, the squeeze
per jaw from which MuJoCo holds, as a fraction of F*, the squeeze at which the pads' limit
surface (uniform pressure over 22 × 38 mm) just carries the box's weight and moment.

Usage (after scripts/agreement.sh installed MuJoCo):
  target/agreement-venv/bin/python scripts/agreement_torsion.py target/release/graspkit
"""

import math
import os
import subprocess
import sys
import tempfile

import mujoco
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import agreement as A  # noqa: E402

G = 9.80665
PAD = (0.022, 0.038)
SIZE = (0.24, 0.05, 0.06)
MASS = 1.0


def patch_capacity(normal, mu, load, n=60, k=400):
    """Largest s with s · load (an in-plane force along z, a moment about the normal)
    carried by one pad: min over directions u of the support function over u · load."""
    a, b = PAD
    xs = -a / 2 + a * (np.arange(n) + 0.5) / n
    zs = -b / 2 + b * (np.arange(n) + 0.5) / n
    X, Z = np.meshgrid(xs, zs)
    cell, p = (a / n) * (b / n), normal / (a * b)
    best = math.inf
    for i in range(k):
        phi = math.pi * (i + 0.5) / k - math.pi / 2
        uz, ut = math.cos(phi), math.sin(phi) / (0.5 * math.hypot(a, b))
        dot = uz * load[0] + ut * load[1]
        if dot > 0:
            best = min(best, mu * p * cell * np.hypot(ut * Z, uz - ut * X).sum() / dot)
    return best


def holds(box, d, force, mu):
    A.MU, A.FORCE = mu, force
    inertia = [[MASS * (SIZE[1] ** 2 + SIZE[2] ** 2) / 12, 0, 0],
               [0, MASS * (SIZE[0] ** 2 + SIZE[2] ** 2) / 12, 0],
               [0, 0, MASS * (SIZE[0] ** 2 + SIZE[1] ** 2) / 12]]
    props = {"mass": MASS, "center_of_mass": {"x": 0, "y": 0, "z": 0}, "inertia": inertia}
    sim = A.Sim(box, 1.0, props)
    m, data = sim.model, sim.data
    q = np.array([0.0, 1.0, 0.0, 0.0])  # G's approach down −z of the box, closing along y
    p_OE = np.array([d, 0.0, 0.0]) + A.rotate(q, [0, 0, -0.15])
    data.mocap_pos[0], data.mocap_quat[0] = p_OE, q
    data.qpos[sim.palm:sim.palm + 3], data.qpos[sim.palm + 3:sim.palm + 7] = p_OE, q
    for j in sim.joints:
        data.qpos[j] = 0.0425
    mujoco.mj_forward(m, data)
    data.ctrl[:] = -0.1
    for _ in range(int(1.0 / A.DT)):
        mujoco.mj_step(m, data)
    m.opt.gravity[:] = [0, 0, -G]
    ref = sim.in_hand()
    for _ in range(int(1.0 / A.DT)):
        mujoco.mj_step(m, data)
    return np.linalg.norm(sim.in_hand() - ref) < 0.008


def main():
    gk = sys.argv[1]
    mu = 0.5
    with tempfile.TemporaryDirectory() as work:
        box = os.path.join(work, "box.stl")
        subprocess.run([gk, "mesh", "make", "box", "--size", ",".join(map(str, SIZE)), "-o", box],
                       check=True, capture_output=True)
        for condim in (3, 4):
            A.CONDIM = condim
            for d in (0.05, 0.07, 0.09):
                f_star = 1.0 / patch_capacity(1.0, mu, (MASS * G / 2, MASS * G * d / 2))
                lo, hi = 0.2 * f_star, 5 * f_star
                for _ in range(10):
                    mid = math.sqrt(lo * hi)
                    lo, hi = (lo, mid) if holds(box, d, mid, mu) else (mid, hi)
                print(f"condim {condim}, d {d} m: F* {f_star:.1f} N; MuJoCo holds from "
                      f"{hi:.1f} N = {hi / f_star:.2f} F*", flush=True)


if __name__ == "__main__":
    main()
