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
    with pytest.raises(gk.InputError, match="has none"):
        gk.inhand_capability(gk.Mesh.make("sphere", radius=0.02, segments=16, rings=8))
