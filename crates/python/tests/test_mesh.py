import numpy as np
import pytest

import graspkit as gk

CUBE_V = np.array(
    [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
    dtype=float,
) * 0.05
CUBE_F = np.array(
    [[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
     [2, 3, 7], [2, 7, 6], [1, 2, 6], [1, 6, 5], [0, 4, 7], [0, 7, 3]]
)


def test_cube_from_arrays_has_the_analytic_volume_and_centre():
    m = gk.Mesh.from_arrays(CUBE_V, CUBE_F, name="cube")
    info = m.info(density=1000.0)
    assert info.volume == pytest.approx(0.05**3, rel=1e-12)
    assert info.mass == pytest.approx(0.125, rel=1e-12)
    c = info.center_of_mass
    assert [c["x"], c["y"], c["z"]] == pytest.approx([0.025] * 3, abs=1e-15)
    # The inertia of a solid cube about its centre: m a^2 / 6 on the diagonal.
    assert info.inertia[0][0] == pytest.approx(0.125 * 0.05**2 / 6, rel=1e-9)
    assert info.watertight and info.orientation_consistent


def triangles(v, f):
    """Each triangle's corners, as a sorted list of coordinate tuples (order-free)."""
    return sorted(tuple(map(tuple, v[t])) for t in f)


def test_arrays_round_trip_with_shapes_and_dtypes():
    m = gk.Mesh.from_arrays(CUBE_V, CUBE_F)
    assert m.vertices.shape == (8, 3) and m.vertices.dtype == np.float64
    assert m.faces.shape == (12, 3) and m.faces.dtype == np.uint32
    assert len(m) == 12
    # Welding may renumber the vertices; the triangles stay the same.
    assert triangles(m.vertices, m.faces) == triangles(CUBE_V, CUBE_F)


def test_duplicate_vertices_are_welded():
    soup_v = CUBE_V[CUBE_F.reshape(-1)]
    soup_f = np.arange(36).reshape(12, 3)
    m = gk.Mesh.from_arrays(soup_v, soup_f)
    assert m.vertices.shape == (8, 3) and m.info().watertight


def test_lists_and_int32_faces_are_accepted():
    m = gk.Mesh.from_arrays(CUBE_V.tolist(), CUBE_F.astype(np.int32))
    assert len(m) == 12


def test_info_matches_the_cli(cli, ball):
    expected = cli.json("mesh", "info", ball, "--json")
    got = gk.Mesh.load(ball).info().to_dict()
    assert got == expected


def test_scale_is_applied_and_recorded(ball):
    m = gk.Mesh.load(ball, scale=2.0)
    assert m.scale == 2.0
    assert m.info().bounding_sphere["radius"] == pytest.approx(0.06, rel=1e-6)
    assert m.source == ball and m.name == "ball"


def test_trimesh_meshes_convert():
    trimesh = pytest.importorskip("trimesh")
    tm = trimesh.creation.box(extents=(0.05, 0.06, 0.1))
    m = gk.Mesh.from_trimesh(tm, name="tbox")
    assert m.info().volume == pytest.approx(tm.volume, rel=1e-12)
    assert m.name == "tbox"


def test_builtin_objects_load_by_name():
    m = gk.Mesh.load("ketchup")
    assert m.info().volume > 0


@pytest.mark.parametrize(
    "vertices, faces, message",
    [
        (CUBE_V[:, :2], CUBE_F, "vertices: expected an (N, 3) array"),
        (CUBE_V, CUBE_F[:, :2], "faces: expected an (M, 3) array"),
        (CUBE_V, CUBE_F + 8, "refers to vertex 8"),
        (CUBE_V, -CUBE_F - 1, "refers to vertex -1"),
        (np.where(CUBE_V == 0, np.nan, CUBE_V), CUBE_F, "non-finite"),
        (CUBE_V * 1e308, CUBE_F, "more than 1000 m from the origin"),
        (CUBE_V, np.zeros((0, 3), dtype=int), "no triangles"),
        ("not an array", CUBE_F, "vertices"),
    ],
)
def test_bad_arrays_raise_input_errors(vertices, faces, message):
    with pytest.raises(gk.InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        gk.Mesh.from_arrays(vertices, faces)


def test_bad_files_name_the_file(work):
    (work / "junk.stl").write_bytes(b"solid x\nthis is not stl\n")
    with pytest.raises(gk.GraspkitError, match="junk.stl"):
        gk.Mesh.load("junk.stl")
    with pytest.raises(gk.InputError, match="missing.stl"):
        gk.Mesh.load("missing.stl")
    with pytest.raises(gk.GraspkitError, match="/dev/zero"):
        gk.Mesh.load("/dev/zero")
    with pytest.raises(gk.InputError, match="scale"):
        gk.Mesh.load("ketchup", scale=-1.0)


def test_make_builds_what_mesh_make_writes(cli):
    cli.run("mesh", "make", "cylinder", "--radius", "0.02", "--height", "0.1", "--segments", "48",
            "-o", "can.stl")
    made = gk.Mesh.make("cylinder", name="can", radius=0.02, height=0.1, segments=48)
    from_file = gk.Mesh.load("can.stl")
    assert made.info().volume == pytest.approx(from_file.info().volume, rel=1e-6)
    assert len(made) == len(from_file)
    # Left out, segments and rings are the CLI's defaults (64, 32).
    cli.run("mesh", "make", "sphere", "--radius", "0.03", "-o", "ball.stl")
    assert len(gk.Mesh.make("sphere", radius=0.03)) == len(gk.Mesh.load("ball.stl"))
    with pytest.raises(gk.InputError, match="missing field `radius`"):
        gk.Mesh.make("sphere")
    with pytest.raises(gk.InputError, match="radius"):
        gk.Mesh.make("sphere", radius=-1.0, segments=8, rings=4)
