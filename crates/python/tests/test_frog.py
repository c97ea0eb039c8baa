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


def test_a_soft_grasp_from_a_calibration_file_touches_the_distal_links(cli) -> None:  # type: ignore[no-untyped-def]
    cli.run("mesh", "make", "sphere", "--radius", "0.035", "-o", "ball.stl")
    cal = graspkit.frog_calibrate(trials=2, output=str(cli.cwd / "cal.json"))
    assert cal.trials == 2 and len(cal.position) == len(cal.tension)
    report = graspkit.frog_grasp(
        str(cli.cwd / "ball.stl"), mode="soft", epsilon=0.5, calibration=str(cli.cwd / "cal.json")
    )
    assert report.grasp_type == "distal"
    assert report.settled
    expected = cli.json(
        "frog", "grasp", "--object", "ball.stl", "--mode", "soft", "--epsilon", "0.5",
        "--calibration", "cal.json", "--json",
    )
    assert report.total_force == pytest.approx(expected["total_force"], rel=1e-9)


def test_an_unknown_mode_is_an_input_error(cli) -> None:  # type: ignore[no-untyped-def]
    cli.run("mesh", "make", "sphere", "--radius", "0.035", "-o", "ball.stl")
    with pytest.raises(graspkit.InputError, match="'hard' or 'soft'"):
        graspkit.frog_grasp(str(cli.cwd / "ball.stl"), mode="gentle")


def test_pull_matches_the_cli(cli) -> None:  # type: ignore[no-untyped-def]
    cli.run("mesh", "make", "cylinder", "--radius", "0.035", "--height", "0.1", "-o", "can.stl")
    report = graspkit.frog_pull(str(cli.cwd / "can.stl"), modes=["hard"], speed=0.02, mu=1.0)
    assert [p["mode"] for p in report.pulls] == ["hard"]
    assert report.pulls[0]["end"] == "left"
    expected = cli.json(
        "frog", "pull", "--object", "can.stl", "--mode", "hard", "--speed", "0.02",
        "--mu", "1.0", "--json",
    )
    assert report.pulls[0]["peak"] == pytest.approx(expected["pulls"][0]["peak"], rel=1e-9)
    with pytest.raises(graspkit.InputError, match="'hard' or 'soft'"):
        graspkit.frog_pull(str(cli.cwd / "can.stl"), modes=["firm"])
