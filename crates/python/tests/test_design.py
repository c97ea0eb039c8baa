import pytest

import graspkit as gk


def test_design_matches_the_cli(cli, ball):
    expected = cli.json("design", "--object", ball, "--poses", "10", "--max-modules", "4",
                        "--bases", "linear,circular", "--json", "--quiet")
    got = gk.design([gk.Mesh.load(ball)], poses=10, max_modules=4, bases=["linear", "circular"])
    assert untimed(got.to_dict()) == untimed(expected)
    assert got.found["fingers"] == expected["found"]["fingers"]


def untimed(x):
    """`x` without its wall-clock fields (the only ones that differ between runs)."""
    if isinstance(x, dict):
        return {k: untimed(v) for k, v in x.items() if "seconds" not in k}
    if isinstance(x, list):
        return [untimed(v) for v in x]
    return x


def test_design_refuses_unknown_options_and_in_memory_meshes(ball):
    with pytest.raises(gk.InputError, match="unknown field `q_desire`"):
        gk.design([ball], q_desire=0.2)
    made = gk.Mesh.make("sphere", radius=0.03, segments=16, rings=8)
    with pytest.raises(gk.InputError, match="a Mesh made from arrays has no file"):
        gk.design([made])
