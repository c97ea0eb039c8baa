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


def test_design_refuses_unknown_options_and_mixed_scales(ball):
    with pytest.raises(gk.InputError, match="unknown field `q_desire`"):
        gk.design([ball], q_desire=0.2)
    with pytest.raises(gk.InputError, match="design: a Mesh at scale 2 in a design at scale 1"):
        gk.design([gk.Mesh.load(ball, 2.0)], scale=1.0)
    with pytest.raises(gk.InputError, match="objects: expected Meshes, paths"):
        gk.design([3])
    with pytest.raises(gk.InputError, match="at least one object"):
        gk.design([])


def test_an_in_memory_mesh_designs_as_its_file(ball):
    from_file = gk.Mesh.load(ball)
    arrays = gk.Mesh.from_arrays(from_file.vertices, from_file.faces, name=ball)
    options = dict(poses=10, max_modules=4, bases=["linear", "circular"])
    a = untimed(gk.design([arrays], **options).to_dict())
    b = untimed(gk.design([from_file], **options).to_dict())
    assert a == b and a["found"] is not None
    # A scaled Mesh is a scaled design: the request takes the Mesh's scale.
    scaled = gk.design([gk.Mesh.load(ball, 1.5)], **options).to_dict()
    by_path = gk.design([ball], scale=1.5, **options).to_dict()
    assert untimed(scaled) == untimed(by_path)


def test_ctrl_c_stops_a_design_within_a_batch(ball):
    calls = []

    def interrupt(p):
        calls.append(p)
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        # Unreachable quality: without the stop it would try every configuration.
        gk.design([ball], poses=10, max_modules=6, q_desired=10.0, progress=interrupt,
                  threads=1)
    # One batch at most (two configurations per thread) ran after the interrupt.
    assert 1 <= len(calls) <= 2

def test_axis_rays_match_the_cli(cli):
    """The rays along the principal axes: one finger of two modules wraps the bottle."""
    expected = cli.json("design", "--object", "ketchup", "--max-modules-per-finger", "3",
                        "--axis-rays", "--json", "--quiet")
    got = gk.design(["ketchup"], max_modules_per_finger=3, axis_rays=True)
    assert untimed(got.to_dict()) == untimed(expected)
    assert got.found["fingers"] == [2]
