"""Shared fixtures: the CLI binary (to compare against), meshes it makes, a work folder."""

import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
EXAMPLES = REPO / "examples"


def _cli_binary() -> pathlib.Path:
    """$GRASPKIT_BIN, else the workspace's debug build (built now if missing)."""
    given = os.environ.get("GRASPKIT_BIN")
    if given:
        return pathlib.Path(given)
    meta = subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--no-deps"],
        cwd=REPO, check=True, capture_output=True, text=True,
    )
    target = pathlib.Path(json.loads(meta.stdout)["target_directory"])
    subprocess.run(["cargo", "build", "--quiet", "-p", "graspkit-cli"], cwd=REPO, check=True)
    return target / "debug" / "graspkit"


class Cli:
    """Runs `graspkit ARGS...` in a folder; `json()` parses stdout."""

    def __init__(self, binary: pathlib.Path, cwd: pathlib.Path):
        self.binary = binary
        self.cwd = cwd

    def run(self, *args: str, check: bool = True) -> subprocess.CompletedProcess:
        env = dict(os.environ, XDG_CACHE_HOME=str(self.cwd / "cache"))
        out = subprocess.run(
            [str(self.binary), *args], cwd=self.cwd, capture_output=True, text=True, env=env
        )
        if check and out.returncode != 0:
            raise AssertionError(f"graspkit {' '.join(args)} failed: {out.stderr}")
        return out

    def json(self, *args: str):
        return json.loads(self.run(*args).stdout)


@pytest.fixture(scope="session")
def cli_binary() -> pathlib.Path:
    return _cli_binary()


@pytest.fixture
def work(tmp_path, monkeypatch) -> pathlib.Path:
    """A fresh folder, the current directory for the test (relative paths as a user types
    them), with the V-HACD cache inside it."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    return tmp_path


@pytest.fixture
def cli(cli_binary, work) -> Cli:
    return Cli(cli_binary, work)


@pytest.fixture
def ball(cli) -> str:
    """ball.stl: a 30 mm sphere made by the CLI (a relative path)."""
    cli.run("mesh", "make", "sphere", "--radius", "0.03", "--segments", "32", "--rings", "16",
            "-o", "ball.stl")
    return "ball.stl"


@pytest.fixture
def box(cli) -> str:
    """box.stl: 50 x 60 x 100 mm, made by the CLI."""
    cli.run("mesh", "make", "box", "--size", "0.05,0.06,0.1", "-o", "box.stl")
    return "box.stl"
