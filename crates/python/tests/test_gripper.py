import numpy as np
import pytest

import graspkit as gk


def test_every_builtin_loads_with_its_joints():
    names = gk.Gripper.builtin_names()
    assert "robotiq-2f85" in names and "barrett" in names
    for name in names:
        g = gk.Gripper.builtin(name)
        assert g.name == name or name == "modular"
        assert g.open_joints.shape == (len(g.joint_names),)
        assert g.open_joints.dtype == np.float64


def test_describe_matches_gripper_show(cli):
    expected = cli.json("gripper", "show", "barrett", "--json")
    assert gk.Gripper.builtin("barrett").describe().to_dict() == expected


def test_parallel_jaw_reports_its_opening():
    assert gk.Gripper.builtin("robotiq-2f85").max_opening == pytest.approx(0.085, abs=1e-3)
    assert gk.Gripper.builtin("barrett").max_opening is None


def test_export_then_from_urdf_round_trips(work):
    urdf = gk.Gripper.builtin("robotiq-2f85").export(work / "hand")
    g = gk.Gripper.from_urdf(urdf)
    ref = gk.Gripper.builtin("robotiq-2f85")
    assert g.joint_names == ref.joint_names and g.link_names == ref.link_names
    assert g.describe().to_dict() == ref.describe().to_dict()


def test_unknown_and_broken_grippers_raise():
    with pytest.raises(gk.InputError, match="unknown gripper 'robotiq'"):
        gk.Gripper.builtin("robotiq")
    with pytest.raises(gk.GraspkitError, match="nothing.urdf"):
        gk.Gripper.from_urdf("nothing.urdf")
