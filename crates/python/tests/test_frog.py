"""The FROG flexure from Python: the same data and fit as the CLI's, and refusals."""

import numpy as np
import pytest

import graspkit


def test_noise_free_data_fit_gives_back_the_reference_poles() -> None:
    t, angle, torque = graspkit.frog_flexure_data(noise=0.0, duration=1800.0)
    assert t.shape == angle.shape == torque.shape
    assert t[1] == pytest.approx(0.05)
    report = graspkit.frog_flexure_fit(angle, torque, 0.05, compare_reference=True)
    assert report.reference["pole_error"] < 0.10
    assert report.reference["zero_error"] < 0.10
    assert len(report.model["branches"]) == 5
    assert 0.0 < report.relaxation < 1.0


def test_the_fit_equals_the_cli_on_the_same_csv(cli) -> None:  # type: ignore[no-untyped-def]
    cli.run("frog", "flexure-data", "-o", "chirp.csv", "--duration", "600")
    expected = cli.json("frog", "flexure-fit", "--data", "chirp.csv", "--json")
    data = np.loadtxt(cli.cwd / "chirp.csv", delimiter=",", skiprows=1)
    report = graspkit.frog_flexure_fit(data[:, 1], data[:, 2], data[1, 0])
    assert report.samples == expected["samples"]
    assert len(report.poles) == len(expected["poles"])
    for a, b in zip(report.poles, expected["poles"]):
        assert a == pytest.approx(b, rel=1e-9)


def test_bad_arrays_are_input_errors() -> None:
    with pytest.raises(graspkit.InputError, match="angles but"):
        graspkit.frog_flexure_fit(np.zeros(20), np.zeros(21), 0.05)
    with pytest.raises(graspkit.InputError, match="not finite"):
        graspkit.frog_flexure_fit(np.full(20, np.nan), np.zeros(20), 0.05)
    with pytest.raises(graspkit.InputError, match="positive sample period"):
        graspkit.frog_flexure_fit(np.zeros(20), np.zeros(20), 0.0)
    with pytest.raises(graspkit.InputError, match="16 samples"):
        graspkit.frog_flexure_fit(np.zeros(3), np.zeros(3), 0.05)
