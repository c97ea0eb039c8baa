import subprocess
import sys

from conftest import EXAMPLES


def run_example(work, script: str, *args: str) -> subprocess.CompletedProcess:
    """`python examples/python/SCRIPT ARGS` in `work`, as a user runs it (Agg backend)."""
    out = subprocess.run(
        [sys.executable, str(EXAMPLES / "python" / script), *args],
        capture_output=True, text=True, env={"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin",
                                              "XDG_CACHE_HOME": str(work / "cache")},
    )
    assert out.returncode == 0, out.stderr
    return out


def is_png(path) -> bool:
    return path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_plan_select_example_runs_and_plots(work):
    out = run_example(work, "plan_select.py", "--grasps", "8", "--out", "q.png")
    assert "selected grasp" in out.stdout or "no reachable grasp" in out.stdout
    assert is_png(work / "q.png")


def test_the_inhand_example_plans_runs_and_plots(work):
    out = run_example(work, "inhand_turn.py", "--degrees", "30", "--out", "turn.png")
    assert "plan: solved True" in out.stdout, out.stdout
    assert "in physics: held" in out.stdout and "pitch by 0.524 rad" in out.stdout
    assert is_png(work / "turn.png")
