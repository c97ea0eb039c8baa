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
