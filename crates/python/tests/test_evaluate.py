import json

import numpy as np
import pytest

import graspkit as gk


def top_grasp(height: float = 0.1):
    """X_OG above a box standing on z = 0: G's +z (approach) points down, closing along y."""
    X = np.eye(4)
    X[:3, :3] = np.diag([1.0, -1.0, -1.0])
    X[:3, 3] = [0.0, 0.0, height / 2 + 0.01]
    return X


def pose_file(path, X):
    q = _quat_xyzw(X[:3, :3])
    json.dump({"position": dict(zip("xyz", X[:3, 3].tolist())),
               "orientation": dict(zip("xyzw", q))}, open(path, "w"))


def _quat_xyzw(R):
    # R = diag(1, -1, -1): a half turn about x.
    assert np.allclose(R, np.diag([1.0, -1.0, -1.0]))
    return [1.0, 0.0, 0.0, 0.0]


def test_matches_grasp_eval(cli, box):
    X = top_grasp()
    pose_file(cli.cwd / "pose.json", X)
    expected = cli.json("grasp", "eval", "--object", box, "--gripper", "robotiq-2f85",
                        "--pose", "pose.json", "--close", "--json")
    got = gk.evaluate(gk.Mesh.load(box), "robotiq-2f85", X, close=True).to_dict()
    assert got == expected
    assert got["quality"]["force_closure"] and len(got["contacts"]) >= 2


def test_matrix_and_quaternion_poses_agree(box):
    m = gk.Mesh.load(box)
    X = top_grasp()
    a = gk.evaluate(m, "robotiq-2f85", X)
    b = gk.evaluate(m, "robotiq-2f85", (X[:3, 3], [1.0, 0.0, 0.0, 0.0]))
    assert a.to_dict() == b.to_dict()


def test_open_hand_without_closing_touches_nothing(box):
    r = gk.evaluate(gk.Mesh.load(box), gk.Gripper.builtin("robotiq-2f85"), top_grasp(), close=False)
    assert r.contacts == [] and r.quality["epsilon"] == 0.0


def test_joints_by_name_or_array(box):
    m = gk.Mesh.load(box)
    g = gk.Gripper.builtin("robotiq-2f85")
    by_name = gk.evaluate(m, g, top_grasp(), joints={"left_finger_joint": 0.02}, close=False)
    by_array = gk.evaluate(m, g, top_grasp(), joints=[0.02, g.open_joints[1]], close=False)
    assert by_name.joints["left_finger_joint"] == pytest.approx(0.02)
    assert by_name.to_dict() == by_array.to_dict()


@pytest.mark.parametrize(
    "pose, message",
    [
        (np.eye(4) * 2, "pose: matrix: is not a rigid transform"),
        (np.diag([1.0, 1.0, -1.0, 1.0]), "is not a rigid transform"),
        (np.full((4, 4), np.nan), "non-finite"),
        (np.eye(3), "expected a 4x4 matrix"),
        (([0, 0, 0], [0, 0, 0, 2]), "quaternion norm is 2"),
        (([0, 0, 1e308], [0, 0, 0, 1]), "positions must lie within"),
        ("top", "expected a 4x4 matrix"),
    ],
)
def test_bad_poses_raise_input_errors(box, pose, message):
    with pytest.raises(gk.InputError, match=message):
        gk.evaluate(gk.Mesh.load(box), "robotiq-2f85", pose)


def test_bad_joints_raise_input_errors(box):
    m = gk.Mesh.load(box)
    with pytest.raises(gk.InputError, match="no such joint in robotiq-2f85"):
        gk.evaluate(m, "robotiq-2f85", top_grasp(), joints={"thumb": 0.1})
    with pytest.raises(gk.InputError, match="expected 2 numbers, got 3"):
        gk.evaluate(m, "robotiq-2f85", top_grasp(), joints=[0.0, 0.0, 0.0])
    with pytest.raises(gk.InputError, match="must be finite"):
        gk.evaluate(m, "robotiq-2f85", top_grasp(), joints={"left_finger_joint": float("inf")})


def test_contacts_and_joints_as_arrays(box):
    g = gk.Gripper.builtin("robotiq-2f85")
    r = gk.evaluate(gk.Mesh.load(box), g, top_grasp(), close=True)
    d = r.to_dict()
    k = len(d["contacts"])
    assert k >= 2
    assert r.contact_points.shape == (k, 3) and r.contact_points.dtype == np.float64
    assert r.contact_normals.shape == (k, 3)
    for i, c in enumerate(d["contacts"]):
        assert r.contact_points[i].tolist() == [c["point"][a] for a in "xyz"]
        assert r.contact_normals[i].tolist() == [c["normal"][a] for a in "xyz"]
    assert r.joint_values.tolist() == [d["joints"][n] for n in g.joint_names]
    # The arrays are not in the dict (it stays the CLI's JSON) but are listed.
    assert "contact_points" not in d and "contact_points" in dir(r)
    # Each read is a new array: changing one leaves the report as it was.
    r.contact_points[0, 0] = 99.0
    assert r.contact_points[0, 0] == d["contacts"][0]["point"]["x"]
    # Points on the 50 x 60 x 100 mm box centred on O, unit normals.
    half = np.array([0.025, 0.03, 0.05])
    assert np.all(np.abs(r.contact_points) <= half + 1e-4)
    assert np.allclose(np.linalg.norm(r.contact_normals, axis=1), 1.0)


def test_no_contacts_give_empty_arrays(box):
    r = gk.evaluate(gk.Mesh.load(box), "robotiq-2f85", top_grasp(), close=False)
    assert r.contact_points.shape == (0, 3) and r.contact_normals.shape == (0, 3)
