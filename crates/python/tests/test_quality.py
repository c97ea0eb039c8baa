import json

import numpy as np
import pytest

import graspkit as gk
from conftest import EXAMPLES

# Four contacts on a 0.05 m sphere at the corners of a tetrahedron, normals to the centre:
# force closure with friction.
TETRA = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float)
TETRA_P = TETRA / np.linalg.norm(TETRA, axis=1, keepdims=True) * 0.05
TETRA_N = -TETRA_P / 0.05


def test_antipodal_pair_without_friction_is_not_force_closure():
    p = np.array([[0.03, 0, 0], [-0.03, 0, 0]])
    n = np.array([[-1.0, 0, 0], [1.0, 0, 0]])
    q = gk.quality(p, n, torque_scale=1 / 0.03, mu=0.0)
    assert not q.force_closure and q.epsilon == 0.0


def test_tetrahedron_grasp_is_force_closure():
    q = gk.quality(TETRA_P, TETRA_N, torque_scale=20.0, mu=0.5)
    assert q.force_closure and q.epsilon > 0.05
    assert q.wrenches == 32 and q.rank == 6


def test_epsilon_grows_with_friction():
    eps = [gk.quality(TETRA_P, TETRA_N, torque_scale=20.0, mu=mu).epsilon for mu in (0.2, 0.5, 1.0)]
    assert eps[0] < eps[1] < eps[2]


def test_matches_the_cli_on_the_example_file(cli):
    path = str(EXAMPLES / "tetrahedron_grasp.json")
    expected = cli.json("quality", path, "--json")
    f = json.load(open(path))
    p = [[c["point"][k] for k in "xyz"] for c in f["contacts"]]
    n = [[c["normal"][k] for k in "xyz"] for c in f["contacts"]]
    com = [f["center_of_mass"][k] for k in "xyz"]
    q = gk.quality(p, n, torque_scale=f["torque_scale"], mu=f.get("mu", 0.5),
                   edges=f.get("edges", 8), center_of_mass=com)
    assert q.to_dict() == expected


def random_grasps(b: int, k: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(b, k, 3))
    d /= np.linalg.norm(d, axis=2, keepdims=True)
    return 0.05 * d, -d


def test_batch_equals_one_by_one_and_has_the_right_dtypes():
    p, n = random_grasps(64, 4)
    batch = gk.quality_batch(p, n, torque_scale=20.0, mu=0.5)
    assert len(batch) == 64
    assert batch.epsilon.shape == (64,) and batch.epsilon.dtype == np.float64
    assert batch.force_closure.dtype == np.bool_
    for i in range(64):
        q = gk.quality(p[i], n[i], torque_scale=20.0, mu=0.5)
        assert batch.epsilon[i] == q.epsilon
        assert batch.volume[i] == q.volume
        assert batch.force_closure[i] == q.force_closure
    assert 0 < batch.force_closure.sum() < 64


def test_batch_does_not_depend_on_threads():
    p, n = random_grasps(200, 4, seed=1)
    one = gk.quality_batch(p, n, torque_scale=20.0, threads=1)
    two = gk.quality_batch(p, n, torque_scale=20.0, threads=2)
    np.testing.assert_array_equal(one.epsilon, two.epsilon)
    np.testing.assert_array_equal(one.volume, two.volume)


def test_batch_takes_a_torque_scale_and_centre_per_grasp():
    p, n = random_grasps(8, 4, seed=2)
    scales = np.linspace(10, 30, 8)
    coms = np.zeros((8, 3))
    batch = gk.quality_batch(p, n, torque_scale=scales, center_of_mass=coms)
    for i in (0, 7):
        q = gk.quality(p[i], n[i], torque_scale=scales[i])
        assert batch.epsilon[i] == q.epsilon


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(mu=-1.0), "mu must be a finite number >= 0"),
        (dict(mu=float("nan")), "mu must be a finite number >= 0"),
        (dict(edges=2), "edges must be between 3 and 256"),
        (dict(torque_scale=0.0), "torque_scale must be a positive number"),
        (dict(torque_scale=1e308), "torque_scale must be a positive number"),
        (dict(center_of_mass=[0, 0]), "center_of_mass: expected 3 numbers"),
    ],
)
def test_bad_models_raise_input_errors(kwargs, message):
    args = dict(torque_scale=20.0)
    args.update(kwargs)
    with pytest.raises(gk.InputError, match=message):
        gk.quality(TETRA_P, TETRA_N, **args)


def test_bad_contacts_name_the_contact():
    n = TETRA_N.copy()
    n[2] = 0.0
    with pytest.raises(gk.InputError, match=r"contacts\[2\].normal"):
        gk.quality(TETRA_P, n, torque_scale=20.0)
    with pytest.raises(gk.InputError, match="4 points but 3 normals"):
        gk.quality(TETRA_P, TETRA_N[:3], torque_scale=20.0)
    p, n = random_grasps(4, 4)
    p[3, 1, 0] = np.inf
    with pytest.raises(gk.InputError, match=r"grasps\[3\]: contacts\[1\].point"):
        gk.quality_batch(p, n, torque_scale=20.0)
    with pytest.raises(gk.InputError, match="expected 4 values"):
        gk.quality_batch(p, n, torque_scale=np.ones(3))
