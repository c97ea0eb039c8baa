"""Renders designed grippers holding their objects to one PNG (docs/images/design/).

Used by scripts/design_pictures.sh; needs matplotlib and PyYAML (that script makes a
virtual environment for them). For each DIR written by `graspkit design --out DIR`, the
best grasp of grasps-NAME.yaml is posed with `graspkit grasp eval --export scene.obj` and
the scene drawn flat-shaded with matplotlib (painter's order, so overlaps can look wrong
where faces interleave; good enough to see what holds what).
"""
import json
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

COLOURS = {"object": (0.85, 0.45, 0.2), "contacts": (0.9, 0.1, 0.1)}
GRIPPER = (0.45, 0.55, 0.75)
LIGHT = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])


def scene(graspkit, name, out):
    """Writes OUT/scene.obj: the object and the gripper at its best grasp."""
    grasp = yaml.safe_load((out / f"grasps-{name}.yaml").read_text())["grasps"][0]
    pose = {k: grasp["pose"][k] for k in ("position", "orientation")}
    pose["joints"] = grasp["joints"]
    (out / "pose.json").write_text(json.dumps(pose))
    urdf = next(out.glob("*.urdf"))
    subprocess.check_call(
        [graspkit, "grasp", "eval", "--object", name, "--gripper", str(urdf),
         "--pose", str(out / "pose.json"), "--export", str(out / "scene.obj")],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return urdf.stem


def read_obj(path):
    vertices, groups, group = [], {}, "object"
    for line in path.read_text().splitlines():
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            vertices.append([float(x) for x in t[1:4]])
        elif t[0] in ("g", "o"):
            group = " ".join(t[1:])
        elif t[0] == "f":
            groups.setdefault(group, []).append([int(x.split("/")[0]) - 1 for x in t[1:4]])
    return np.array(vertices), groups


def draw(ax, path, title):
    v, groups = read_obj(path)
    for group, faces in groups.items():
        tris = v[np.array(faces)]
        n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        shade = 0.35 + 0.65 * np.clip(n @ LIGHT, 0.0, 1.0)
        colour = np.array(COLOURS.get(group, GRIPPER))
        ax.add_collection3d(Poly3DCollection(
            tris, facecolors=np.clip(colour * shade[:, None], 0, 1), edgecolors="none"))
    lo, hi = v.min(0), v.max(0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=25, azim=-60)
    ax.set_axis_off()
    ax.set_title(title, fontsize=10)


def main():
    graspkit, png, *runs = sys.argv[1:]
    fig = plt.figure(figsize=(16, 8.5), dpi=90)
    for k, run in enumerate(runs):
        name, out = run.split("=", 1)
        out = Path(out)
        gripper = scene(graspkit, name, out)
        draw(fig.add_subplot(2, (len(runs) + 1) // 2, k + 1, projection="3d"),
             out / "scene.obj", f"{name}: {gripper}")
    fig.tight_layout()
    fig.savefig(png)


if __name__ == "__main__":
    main()
