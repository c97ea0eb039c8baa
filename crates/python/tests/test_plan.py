import threading

import numpy as np
import pytest

import graspkit as gk
from conftest import EXAMPLES


def test_same_seed_gives_the_cli_s_file_byte_for_byte(cli, ball):
    cli.run("plan", "--object", ball, "--gripper", "robotiq-2f85", "--grasps", "25",
            "--seed", "3", "--out", "cli.yaml", "--quiet")
    r = gk.plan(gk.Mesh.load(ball), "robotiq-2f85", grasps=25, seed=3)
    r.grasps.write("py.yaml")
    assert (cli.cwd / "py.yaml").read_bytes() == (cli.cwd / "cli.yaml").read_bytes()
    assert len(r) == 25 and r.summary.written == 25


def test_sa_with_the_barrett_matches_the_cli_as_json(cli, ball):
    cli.run("plan", "--object", ball, "--gripper", "barrett", "--planner", "sa",
            "--restarts", "16", "--steps", "500", "--seed", "2", "--out", "cli.json", "--quiet")
    r = gk.plan(gk.Mesh.load(ball), gk.Gripper.builtin("barrett"), planner="sa",
                max_restarts=16, settings={"planner.annealing.steps": 500}, seed=2)
    assert r.grasps.to_text("json") == (cli.cwd / "cli.json").read_text()


def test_velvet_mixed_by_energy_matches_the_cli(cli, ball):
    cli.run("plan", "--object", ball, "--gripper", "velvet", "--contacts", "mixed",
            "--rank", "energy", "--grasps", "12", "--restarts", "32", "--out", "cli.yaml",
            "--quiet")
    r = gk.plan(gk.Mesh.load(ball), "velvet", contacts="mixed", rank="energy", grasps=12,
                max_restarts=32)
    assert r.grasps.to_text() == (cli.cwd / "cli.yaml").read_text()
    energies = [g["energy"] for g in r.grasps.to_dict()["grasps"]]
    assert energies == sorted(energies) and len(energies) == 12
    with pytest.raises(gk.InputError, match="rank: expected epsilon or energy"):
        gk.plan(gk.Mesh.load(ball), "velvet", rank="volume")


def test_a_launch_file_with_overrides(cli, work):
    cli.run("mesh", "make", "bottle", "-o", "bottle.stl")
    text = (EXAMPLES / "plan.yaml").read_text()
    (work / "plan.yaml").write_text(text)
    cli.run("plan", "--config", "plan.yaml", "--object", "bottle.stl", "--grasps", "10",
            "--out", "cli.yaml", "--quiet")
    r = gk.plan(gk.Mesh.load("bottle.stl"), gk.Gripper.load(_gripper_of(text)),
                config="plan.yaml", grasps=10)
    assert r.grasps.to_text() == (work / "cli.yaml").read_text()


def _gripper_of(launch_file: str) -> str:
    import re
    return re.search(r"^gripper:\s*\n\s+name:\s*(\S+)", launch_file, re.M).group(1)


def test_arrays_have_the_grasp_file_s_values(ball):
    r = gk.plan(gk.Mesh.load(ball), "robotiq-2f85", grasps=10, seed=1)
    f = r.grasps
    assert f.poses.shape == (10, 4, 4) and f.poses.dtype == np.float64
    np.testing.assert_allclose(f.poses[:, 3], np.tile([0, 0, 0, 1.0], (10, 1)))
    rot = f.poses[:, :3, :3]
    np.testing.assert_allclose(rot @ rot.transpose(0, 2, 1), np.tile(np.eye(3), (10, 1, 1)), atol=1e-12)
    assert list(f.epsilon) == [g["quality"]["epsilon"] for g in f.to_dict()["grasps"]]
    assert np.all(np.diff(f.epsilon) <= 0), "best first"
    assert f.joints.shape == (10, len(f.joint_names))
    first = f[0]
    assert first.pose["position"]["x"] == pytest.approx(f.poses[0, 0, 3])
    assert f[-1].id == f.ids[-1]


def test_threads_do_not_change_the_grasps(ball):
    m = gk.Mesh.load(ball)
    one = gk.plan(m, "robotiq-2f85", grasps=15, seed=5, threads=1).grasps.to_text()
    two = gk.plan(m, "robotiq-2f85", grasps=15, seed=5, threads=2).grasps.to_text()
    assert one == two


def test_progress_is_reported_and_an_exception_in_it_stops_the_plan(ball):
    seen = []
    gk.plan(gk.Mesh.load(ball), "robotiq-2f85", grasps=5, progress=seen.append)
    assert seen and seen[-1]["relevant"] >= 5 and seen[-1]["restarts_done"] > 0

    def stop(p):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        gk.plan(gk.Mesh.load(ball), "robotiq-2f85", grasps=10_000, max_restarts=1_000_000,
                progress=stop)


def test_nothing_found_says_why(work):
    big = gk.Mesh.from_arrays(
        np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float) * 0.5,
        np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]), name="big")
    r = gk.plan(big, "robotiq-2f85", grasps=5, max_restarts=64)
    assert len(r) == 0 and "wider than the jaws" in r.no_grasp


def test_bad_requests_raise_input_errors(ball):
    m = gk.Mesh.load(ball)
    with pytest.raises(gk.InputError, match="planner: expected sa, normal or antipodal"):
        gk.plan(m, "robotiq-2f85", planner="annealing")
    with pytest.raises(gk.InputError, match="antipodal needs a parallel jaw"):
        gk.plan(m, "barrett", planner="antipodal")
    with pytest.raises(gk.InputError, match="budget.grasps"):
        gk.plan(m, "robotiq-2f85", grasps=0)
    with pytest.raises(gk.InputError, match="mu"):
        gk.plan(m, "robotiq-2f85", mu=-1.0)
    with pytest.raises(gk.InputError, match="no_such_key"):
        gk.plan(m, "robotiq-2f85", settings={"planner.no_such_key": 1})
    with pytest.raises(gk.InputError, match="unknown gripper 'no-such-hand'"):
        gk.plan(m, "no-such-hand")


def test_planning_releases_the_gil(ball):
    """While one thread plans, another runs Python: with the GIL held for the whole call
    it could not finish its loop before the plan returned."""
    m = gk.Mesh.load(ball)
    in_plan = threading.Event()
    done = threading.Event()
    finished_during_plan = []

    def planner():
        in_plan.set()
        gk.plan(m, "robotiq-2f85", grasps=300, max_restarts=4000, seed=9, threads=1)
        done.set()

    def counter():
        in_plan.wait()
        n = 0
        for _ in range(200_000):
            n += 1
        finished_during_plan.append(not done.is_set())

    a, b = threading.Thread(target=planner), threading.Thread(target=counter)
    a.start(); b.start(); a.join(); b.join()
    assert finished_during_plan == [True]
