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
