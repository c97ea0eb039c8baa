"""Turn a held ball in the BOP belt gripper: plan the belt primitives from one grasp to
another, run the plan in physics, then record one primitive and plot the ball's path.

    python examples/python/inhand_turn.py [--degrees 40] [--out turn.png]

The ball (25 mm radius, 50 g, made by trimesh) is held between BOP's two belt fingers at
the hand frame G. The goal grasp has the ball turned about G's x axis (the thesis's pitch)
and y axis (roll); `inhand_plan` finds a sequence of primitives (RRT-Connect over the
quasi-static belt model) and, with `execute`, runs it on rapier3d with the closed-loop
controllers. Then a pitch primitive alone is simulated with its run recorded, read back
with `Trajectory.load`, and the ball's rotation over time is plotted.
"""

from __future__ import annotations

import argparse
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import numpy.typing as npt
import trimesh

import graspkit as gk


def turned(angle_x: float, angle_y: float) -> npt.NDArray[np.float64]:
    """X_OG: G turned `angle_x` about x then `angle_y` about y (radians), at O's origin."""
    cx, sx, cy, sy = np.cos(angle_x), np.sin(angle_x), np.cos(angle_y), np.sin(angle_y)
    X = np.eye(4)
    X[:3, :3] = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]]) @ np.array(
        [[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    return X


def rotation_angle(X: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """The rotation angle of each pose in a (T, 4, 4) stack relative to the first, rad."""
    R0 = X[0, :3, :3]
    rel = np.einsum("ij,tjk->tik", R0.T, X[:, :3, :3])
    cos: npt.NDArray[np.float64] = (np.trace(rel, axis1=1, axis2=2) - 1.0) / 2.0
    angle: npt.NDArray[np.float64] = np.arccos(np.clip(cos, -1.0, 1.0))
    return angle


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--degrees", type=float, default=40.0, help="turn about x and y")
    parser.add_argument("--seed", type=int, default=0, help="the planner's seed")
    parser.add_argument("--out", default="turn.png", help="the plot (PNG)")
    args = parser.parse_args()

    ball = gk.Mesh.from_trimesh(trimesh.creation.icosphere(subdivisions=3, radius=0.025),
                                name="ball")
    angle = np.radians(args.degrees)
    target = {"mass": 0.05, "mu": 0.5}
    capability = gk.inhand_capability(ball, target=target)
    for p in capability.primitives:
        print(f"{p['primitive']:<9} available {p['available']:.4f}, needed {p['required']:.4f}"
              f" -> {'moves it' if p['feasible'] else 'cannot move it'}")

    r = gk.inhand_plan(ball, np.eye(4), turned(angle, angle), seed=args.seed,
                       execute={"mass": 0.05})
    plan = r.plan
    print(f"plan: solved {plan['solved']}, {len(plan['steps'])} primitives, "
          f"ends {plan['error'] * 1e3:.1f} mm (10 cm = pi rad) from the goal")
    for s in plan["steps"]:
        print(f"  {s['primitive']:<9} {s['amount']:+.3f}")
    if r.execution is not None:
        print(f"in physics: held {r.execution['held']}, "
              f"ends {r.execution['error'] * 1e3:.1f} mm from the goal")
    else:
        # The trees met but the replayed steps end outside the tolerance: not run.
        print("in physics: not run (the plan was not solved; try another --seed)")

    with tempfile.TemporaryDirectory() as tmp:
        record = pathlib.Path(tmp) / "pitch.json"
        run = gk.inhand_primitive(ball, "pitch", angle, target=target, record=str(record))
        trace = gk.Trajectory.load(record)
    change = run.trials[0]["change"]
    print(f"pitch by {angle:.3f} rad: reached {change['pitch']:.3f} rad in "
          f"{run.trials[0]['duration']:.2f} s, held {run.trials[0]['held']}")

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(trace.t, np.degrees(rotation_angle(trace.X_WO)), label="ball (simulated)")
    ax.axhline(args.degrees, color="grey", linestyle="--", label="asked")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("rotation of the ball (deg)")
    ax.set_title("BOP pitch primitive, closed loop (after closing and settling)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
