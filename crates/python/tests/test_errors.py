import subprocess

import pytest

import graspkit as gk


def test_every_error_is_a_graspkit_error():
    for e in (gk.InputError, gk.NotFoundError, gk.CorruptDataError, gk.GraspkitIOError,
              gk.InternalError):
        assert issubclass(e, gk.GraspkitError) and issubclass(e, Exception)


@pytest.mark.parametrize(
    "args, call",
    [
        (["mesh", "info", "missing.stl"], lambda: gk.Mesh.load("missing.stl").info()),
        (["mesh", "info", "junk.stl"], lambda: gk.Mesh.load("junk.stl").info()),
        (["gripper", "show", "nohand"], lambda: gk.Gripper.load("nohand")),
    ],
)
def test_messages_are_the_cli_s(cli, work, args, call):
    (work / "junk.stl").write_bytes(b"\x00" * 90)
    out = cli.run(*args, check=False)
    assert out.returncode == 2
    with pytest.raises(gk.GraspkitError) as e:
        call()
    assert out.stderr.strip() == f"error: {e.value}"


def test_hostile_paths_raise_instead_of_crashing(work):
    for path in ["/dev/zero", "/", "../../../../etc/passwd.stl", "\x00"]:
        with pytest.raises((gk.GraspkitError, ValueError)):
            gk.Mesh.load(path)


def test_an_interpreter_survives_bad_input():
    code = ("import graspkit as gk, numpy as np\n"
            "for bad in [np.zeros((0, 3)), np.full((3, 3), 1e308), np.ones((3, 3))]:\n"
            "    try: gk.Mesh.from_arrays(bad, [[0, 1, 2]])\n"
            "    except gk.GraspkitError: pass\n"
            "print('alive')\n")
    import sys
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "alive", out.stderr
