"""Plan, validate, store and select grasps for a mesh loaded with trimesh; plot them.

    python examples/python/plan_select.py [MESH] [--out qualities.png]

Without MESH, a 66 mm x 120 mm can made by trimesh. The grasps are planned for the
Franka hand (graspkit's default planner for a parallel jaw: antipodal), kept only if they
pass the physics lift test, stored in a database, and ranked for a Panda arm seeing the
object 0.55 m in front of it (examples/select.yaml). The plot shows every stored grasp's
Ferrari-Canny epsilon, best first, and which one the selection picked.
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

EXAMPLES = pathlib.Path(__file__).resolve().parents[1]


def object_pose() -> npt.NDArray[np.float64]:
    """X_BO: the object standing 0.55 m in front of the robot's base, turned 30 degrees."""
    angle = np.radians(30.0)
    X = np.eye(4)
    X[:2, :2] = [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]
    X[:3, 3] = [0.55, 0.0, 0.06]
    return X


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", help="STL, OBJ or PLY in metres (default: a can)")
    parser.add_argument("--out", default="grasp_qualities.png", help="the plot (PNG)")
    parser.add_argument("--grasps", type=int, default=20, help="grasps to keep")
    args = parser.parse_args()

    if args.mesh:
        tm = trimesh.load_mesh(args.mesh)
        name = pathlib.Path(args.mesh).stem
    else:
        tm = trimesh.creation.cylinder(radius=0.033, height=0.12, sections=64)
        name = "can"
    mesh = gk.Mesh.from_trimesh(tm, name=name)
    info = mesh.info()
    print(f"{mesh}: {info.volume * 1e6:.1f} cm^3, {info.mass:.3f} kg at 1000 kg/m^3")

    hand = gk.Gripper.builtin("panda-hand")
    seen: list[int] = []
    result = gk.plan(mesh, hand, grasps=args.grasps, seed=1, validate=True,
                     progress=lambda p: seen.append(int(p["restarts_done"])))
    grasps = result.grasps
    summary = result.summary
    print(f"planned with {summary.planner}: {summary.written} grasps kept "
          f"after {summary.restarts} restarts ({summary.stop})")
    if result.validation is not None:
        v = result.validation
        print(f"lift test: {v.held} of {v.tested} held")

    with tempfile.TemporaryDirectory() as tmp:
        db = gk.GraspDb(pathlib.Path(tmp) / "grasps.db")
        db.import_grasps(grasps, object=mesh)
        selection = db.selector(EXAMPLES / "select.yaml").select(name, object_pose(), top=3)
    best = selection.best
    print(f"selected grasp {best} of {selection.candidates}" if best is not None
          else "no reachable grasp")

    eps = grasps.epsilon
    colours = ["tab:orange" if i == best else "tab:blue" for i in grasps.ids.tolist()]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.bar(np.arange(len(eps)), eps, color=colours)
    ax.set_xlabel("grasp (best first)")
    ax.set_ylabel("Ferrari-Canny epsilon")
    ax.set_title(f"{name}: {len(eps)} lift-tested grasps, selected in orange")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
