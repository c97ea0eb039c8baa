import numpy as np
import pytest

import graspkit as gk


@pytest.fixture
def planned(cli, box):
    cli.run("plan", "--object", box, "--gripper", "robotiq-2f85", "--grasps", "4", "--seed", "0",
            "--out", "box.yaml", "--quiet")
    return box, "box.yaml"


def test_lift_verdicts_match_the_cli(cli, planned):
    box, grasps = planned
    expected = cli.json("simulate", "lift", "--object", box, "--gripper", "robotiq-2f85",
                        "--grasps", grasps, "--json")
    got = gk.simulate_lift(gk.Mesh.load(box), "robotiq-2f85", grasps).to_dict()
    strip = lambda r: [{k: v for k, v in g.items() if k != "wall_seconds"} for g in r["grasps"]]
    assert strip(got) == strip(expected)
    assert got["held"] == expected["held"] and got["mass"] == expected["mass"]


def test_lift_of_a_plan_in_memory(planned):
    box, _ = planned
    m = gk.Mesh.load(box)
    r = gk.plan(m, "robotiq-2f85", grasps=4, seed=0)
    lift = gk.simulate_lift(m, "robotiq-2f85", r.grasps, mass=0.2)
    assert len(lift.grasps) == 4 and lift.mass == pytest.approx(0.2)
    assert all(g["failure"] in (None, "slipped", "dropped", "closed on nothing",
                                "penetrates at start") for g in lift.grasps)
    assert lift.held >= 1, lift.grasps


def test_bad_lift_requests_raise(planned):
    box, grasps = planned
    m = gk.Mesh.load(box)
    with pytest.raises(gk.InputError, match="force must be a positive number"):
        gk.simulate_lift(m, "robotiq-2f85", grasps, force=-1)
    with pytest.raises(gk.InputError, match="collision: expected auto, hull or decomposition"):
        gk.simulate_lift(m, "robotiq-2f85", grasps, collision="mesh")
    with pytest.raises(gk.InputError, match="mu must be"):
        gk.simulate_lift(m, "robotiq-2f85", grasps, mu=float("nan"))
    with pytest.raises(gk.GraspkitError, match="missing.yaml"):
        gk.simulate_lift(m, "robotiq-2f85", "missing.yaml")


def test_a_recorded_lift_test_reads_back(cli, planned):
    box, grasps = planned
    m = gk.Mesh.load(box)
    first = gk.GraspFile.read(grasps).ids[0]
    r = gk.simulate_lift(m, "robotiq-2f85", grasps, record="lift.json", record_id=int(first))
    cli.run("simulate", "lift", "--object", box, "--gripper", "robotiq-2f85", "--grasps",
            grasps, "--record", "cli.json", "--record-id", str(first))
    run = gk.Trajectory.load("lift.json")
    assert run.grasp_id == first
    verdict = next(g for g in r.grasps if g["id"] == first)
    assert run.verdict == (verdict["failure"] or "held")
    # The same run as the CLI's recording, frame for frame.
    cli_run = gk.Trajectory.load("cli.json")
    assert np.array_equal(run.t, cli_run.t) and np.array_equal(run.X_WO, cli_run.X_WO)
    assert np.array_equal(run.X_WL, cli_run.X_WL)
    # Held: the object ends about the 10 cm lift higher than it started.
    if run.verdict == "held":
        assert run.X_WO[-1, 2, 3] - run.X_WO[0, 2, 3] == pytest.approx(0.1, abs=0.02)
