import subprocess
import sys

from conftest import EXAMPLES


def test_the_plan_select_example_runs_and_plots(work):
    out = subprocess.run(
        [sys.executable, str(EXAMPLES / "python" / "plan_select.py"), "--grasps", "8",
         "--out", "q.png"],
        capture_output=True, text=True, env={"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin",
                                              "XDG_CACHE_HOME": str(work / "cache")},
    )
    assert out.returncode == 0, out.stderr
    assert "selected grasp" in out.stdout or "no reachable grasp" in out.stdout
    assert (work / "q.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_inhand_example_plans_runs_and_plots(work):
    out = subprocess.run(
        [sys.executable, str(EXAMPLES / "python" / "inhand_turn.py"), "--degrees", "30",
         "--out", "turn.png"],
        capture_output=True, text=True, env={"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin",
                                              "XDG_CACHE_HOME": str(work / "cache")},
    )
    assert out.returncode == 0, out.stderr
    assert "plan: solved True" in out.stdout, out.stdout
    assert "in physics: held" in out.stdout and "pitch by 0.524 rad" in out.stdout
    assert (work / "turn.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
