import json

import numpy as np
import pytest

import graspkit as gk


@pytest.fixture
def small_ball(cli) -> str:
    cli.run("mesh", "make", "sphere", "--radius", "0.025", "-o", "ball25.stl")
    return "ball25.stl"


def test_a_primitive_matches_the_cli(cli, small_ball):
    expected = cli.json("inhand", "primitive", "--object", small_ball, "--mass", "0.05",
                        "--mu", "0.5", "--primitive", "pitch", "--amount", "0.5", "--json")
    got = gk.inhand_primitive(gk.Mesh.load(small_ball), "pitch", 0.5,
                              target={"mass": 0.05, "mu": 0.5})
    assert got.to_dict() == expected
    assert got.trials[0]["change"]["pitch"] == pytest.approx(0.5, abs=0.06)


def test_capability_matches_the_cli(cli, small_ball):
    expected = cli.json("inhand", "capability", "--object", small_ball, "--mass", "0.05",
                        "--json")
    got = gk.inhand_capability(small_ball, target={"mass": 0.05})
    assert got.to_dict() == expected
    assert {p["primitive"] for p in got.primitives} == {"translate", "pitch", "roll"}


def test_bad_in_hand_requests_raise(small_ball):
    with pytest.raises(gk.InputError, match="primitive: expected translate, pitch or roll"):
        gk.inhand_primitive(small_ball, "twist", 1.0)
    with pytest.raises(gk.InputError, match="unknown field `trial`"):
        gk.inhand_primitive(small_ball, "pitch", 1.0, trial=3)
    with pytest.raises(gk.InputError, match="grasp"):
        gk.inhand_capability(small_ball, grasp_force=-1.0)
    with pytest.raises(gk.InputError, match="start: "):
        gk.inhand_plan(small_ball, np.diag([1.0, 1.0, -1.0, 1.0]), np.eye(4))
    with pytest.raises(gk.InputError, match="execute: expected"):
        gk.inhand_plan(small_ball, np.eye(4), np.eye(4), execute=3)
    with pytest.raises(gk.InputError, match="unknown field `mas`"):
        gk.inhand_plan(small_ball, np.eye(4), np.eye(4), execute={"mas": 1.0})


def test_an_in_memory_mesh_is_simulated_as_its_file(cli, small_ball):
    from_file = gk.Mesh.load(small_ball)
    b = gk.inhand_capability(from_file, target={"mass": 0.05})
    arrays = gk.Mesh.from_arrays(from_file.vertices, from_file.faces)
    assert gk.inhand_capability(arrays, target={"mass": 0.05}).to_dict() == b.to_dict()
    # Mesh.make takes the CLI's defaults (64 segments, 32 rings): the same ball, to the
    # STL file's float32 rounding (which moves the belts' clamped readings by a few per
    # cent: contacts on a faceted sphere, so not compared).
    made = gk.Mesh.make("sphere", radius=0.025)
    np.testing.assert_allclose(made.vertices, from_file.vertices, atol=1e-8)
    assert gk.inhand_capability(made, target={"mass": 0.05}).mass == pytest.approx(b.mass)


def _pose_file(path: str, quat, position=(0.0, 0.0, 0.0)) -> str:
    """A grasp pose file, as the CLI reads it."""
    with open(path, "w") as f:
        json.dump({"position": dict(zip("xyz", position)),
                   "orientation": dict(zip("xyzw", quat))}, f)
    return path


TURNED = (0.3, 0.2, 0.1, 0.927)


def test_an_in_hand_plan_matches_the_cli(cli, small_ball):
    a = _pose_file("a.json", (0, 0, 0, 1))
    b = _pose_file("b.json", TURNED)
    expected = cli.json("inhand", "plan", "--object", small_ball, "--from", a, "--to", b,
                        "--json")
    assert expected["plan"]["solved"]
    got = gk.inhand_plan(small_ball, a, b).to_dict()
    # Everything but the wall-clock time.
    assert got["plan"].pop("seconds") > 0
    expected["plan"].pop("seconds")
    assert got == expected
    # The same grasps as arrays plan the same steps.
    arrays = gk.inhand_plan(gk.Mesh.load(small_ball), np.eye(4), ([0, 0, 0], TURNED))
    steps = arrays.plan["steps"]
    assert [s["primitive"] for s in steps] == [s["primitive"] for s in expected["plan"]["steps"]]
    for s, e in zip(steps, expected["plan"]["steps"]):
        assert s["amount"] == pytest.approx(e["amount"], abs=1e-9)
    assert arrays.execution is None


def test_an_executed_in_hand_plan_holds_the_ball(small_ball):
    b = _pose_file("b.json", TURNED)
    r = gk.inhand_plan(small_ball, np.eye(4), b, execute={"mass": 0.02})
    assert r.plan["solved"]
    run = r.execution
    assert run is not None and run["held"]
    assert len(run["steps"]) == len(r.plan["steps"])
    # The run recorded, and the report written as the CLI's --out writes it.
    again = gk.inhand_plan(small_ball, np.eye(4), b, execute={"mass": 0.02},
                           record="plan_run.json", out="plan.json")
    assert again.plan["steps"] == r.plan["steps"]
    trace = gk.Trajectory.load("plan_run.json")
    assert len(trace) > 10 and trace.X_WL.shape[1] == len(trace.links)
    with open("plan.json") as f:
        assert json.load(f)["execution"]["held"] == again.execution["held"]
    with pytest.raises(gk.InputError, match="add --execute"):
        gk.inhand_plan(small_ball, np.eye(4), b, record="x.json")
    far = _pose_file("far.json", (0, 0, 0, 1), (0, 0, 0.2))
    with pytest.raises(gk.InputError, match="far.json: not a grasp the belts can hold"):
        gk.inhand_plan(small_ball, np.eye(4), far)


PINCH = ([0.0, -0.045, 0.0], (-0.5, -0.5, -0.5, 0.5))


@pytest.fixture
def can(cli) -> str:
    cli.run("mesh", "make", "cylinder", "--radius", "0.02", "--height", "0.08", "-o",
            "can.stl")
    return "can.stl"


def test_pull_in_matches_the_cli(cli, can):
    pose = _pose_file("pinch.json", PINCH[1], PINCH[0])
    expected = cli.json("simulate", "pull-in", "--object", can, "--pose", pose, "--mass",
                        "0.1", "--json")
    got = gk.simulate_pull_in(can, "velvet", pose, target={"mass": 0.1})
    assert got.to_dict() == expected
    assert all(n.endswith("distal") for n in got.contacts_before)
    assert got.travel > 0.02
    assert got.pull_out_after > 2 * got.pull_out_before
    velvet = gk.Gripper.builtin("velvet")
    arrays = gk.simulate_pull_in(gk.Mesh.load(can), velvet, PINCH, target={"mass": 0.1})
    assert arrays.contacts_after == got.contacts_after
    assert arrays.travel == pytest.approx(got.travel, abs=1e-3)


def test_bad_pull_in_requests_raise(can):
    with pytest.raises(gk.InputError, match="no belts"):
        gk.simulate_pull_in(can, "robotiq-2f85", PINCH)
    with pytest.raises(gk.InputError, match="joints go in the pose file"):
        gk.simulate_pull_in(can, "velvet", "pinch.json", joints={"a": 1.0})
    with pytest.raises(gk.InputError, match="pose: joints.nope: no such joint"):
        gk.simulate_pull_in(can, "velvet", PINCH, joints={"nope": 1.0})
    with pytest.raises(gk.InputError, match="duration"):
        gk.simulate_pull_in(can, "velvet", PINCH, duration=-1.0)
    with pytest.raises(gk.InputError, match="pose: joints.a: value must be finite"):
        gk.simulate_pull_in(can, "velvet", PINCH, joints={"a": float("nan")})
    with pytest.raises(gk.InputError, match="NaN or infinity"):
        gk.simulate_pull_in(can, "velvet", PINCH, duration=float("nan"))


def test_a_recorded_run_reads_back_as_arrays(small_ball):
    r = gk.inhand_primitive(small_ball, "translate", 0.01, record="run.json",
                            target={"mass": 0.05})
    run = gk.Trajectory.load("run.json")
    assert run.gripper == "bop" and run.object.endswith("ball25.stl")
    assert run.verdict is None and run.grasp_id is None
    n, links = len(run), len(run.links)
    assert n > 10 and links == len(gk.Gripper.builtin("bop").link_names)
    assert run.t.shape == (n,) and np.all(np.diff(run.t) > 0)
    assert run.X_WO.shape == (n, 4, 4) and run.X_WL.shape == (n, links, 4, 4)
    R = run.X_WO[:, :3, :3]
    assert np.allclose(R @ R.transpose(0, 2, 1), np.eye(3), atol=1e-9)
    assert np.all(run.X_WO[:, 3] == [0, 0, 0, 1])
    # The object's travel between the primitive's start and end, seen in the recording:
    # the belts moved it about the 10 mm asked (the report measures it in G).
    assert r.trials[0]["finished"]
    moved = np.linalg.norm(run.X_WO[-1, :3, 3] - run.X_WO[0, :3, 3])
    assert 0.005 < moved < 0.03


def test_bad_recordings_are_refused(work):
    with pytest.raises(gk.GraspkitError, match="missing.json"):
        gk.Trajectory.load("missing.json")
    with open("other.json", "w") as f:
        json.dump({"format": "x/1", "object": "a", "gripper": "b", "trajectory": None}, f)
    with pytest.raises(gk.InputError, match="other.json: format 'x/1'"):
        gk.Trajectory.load("other.json")
    frame = {"t": 0.0, "object": {"position": {"x": 0, "y": 0, "z": 0},
                                  "orientation": {"x": 0, "y": 0, "z": 0, "w": 0}},
             "links": []}
    with open("zero.json", "w") as f:
        json.dump({"format": "graspkit.trajectory/1", "object": "a", "gripper": "b",
                   "trajectory": {"dt": 0.01, "links": [], "frames": [frame]}}, f)
    with pytest.raises(gk.InputError, match=r"zero.json: frames\[0\]"):
        gk.Trajectory.load("zero.json")


def test_modes_match_the_cli(cli):
    cli.run("mesh", "make", "box", "--size", "0.05,0.05,0.05", "-o", "cube50.stl")
    expected = cli.json("inhand", "modes", "--object", "cube50.stl", "--grasps", "60",
                        "--connect", "0", "--json")
    got = gk.inhand_modes("cube50.stl", grasps=60, connect=0)
    # The report's seconds differ run to run; everything else is the same.
    drop = lambda r: {k: v for k, v in r.items() if k not in ("seconds", "cross_mode")}
    assert drop(got.to_dict()) == drop(expected)
    assert len(got.modes) == 6
    assert got.cross_mode["refused"]
    with pytest.raises(gk.InputError, match="grasps must be 1 to"):
        gk.inhand_modes("cube50.stl", grasps=0)
