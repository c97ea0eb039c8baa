"""What the Python layer costs over the Rust library, on the inputs of the Rust baseline
`cargo bench -p graspkit --bench usecases` (same grasps, same object and pose).

    maturin develop --release          # in crates/python, inside the virtual environment
    python crates/python/bench/overhead.py [--only quality|evaluate|threads]

Prints medians of repeated runs: quality_batch on 10,000 grasps (compare with
quality_batch_10000), evaluate per call (compare with evaluate_prepared_ball), and two
plans in two threads against the same two one after the other (the GIL is released).
"""

from __future__ import annotations

import argparse
import statistics
import threading
import time
from typing import Callable

import numpy as np
import numpy.typing as npt

import graspkit as gk


def spiral_grasps(b: int) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """The Rust bench's grasps: contact k of grasp i is point i + k*b of a golden-angle
    spiral of 4*b points on a 0.05 m sphere, normals to its centre."""
    n = 4 * b
    golden = np.pi * (3.0 - np.sqrt(5.0))
    j = (np.arange(b)[:, None] + np.arange(4)[None, :] * b).astype(float)
    z = 1.0 - 2.0 * (j + 0.5) / n
    r = np.sqrt(1.0 - z * z)
    phi = j * golden
    d = np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1)
    return 0.05 * d, -d


def loop(f: Callable[[], object], calls: int) -> Callable[[], None]:
    """`f` called `calls` times, its results dropped (a per-call cost, not a list's)."""
    def run() -> None:
        for _ in range(calls):
            f()
    return run


def median_seconds(f: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def bench_quality() -> None:
    p, n = spiral_grasps(10_000)
    batch = gk.quality_batch(p, n, torque_scale=20.0, mu=0.5, edges=8)
    print(f"quality_batch, 10,000 grasps ({int(batch.force_closure.sum())} in force closure): "
          f"median {median_seconds(lambda: gk.quality_batch(p, n, torque_scale=20.0), 3):.2f} s")


def ball_and_hand() -> tuple[gk.Mesh, gk.Gripper]:
    ball = gk.Mesh.make("sphere", name="ball", radius=0.03, segments=32, rings=16)
    return ball, gk.Gripper.builtin("robotiq-2f85")


def bench_evaluate() -> None:
    ball, hand = ball_and_hand()
    X = np.eye(4)
    X[:3, :3] = np.diag([1.0, -1.0, -1.0])
    r = gk.evaluate(ball, hand, X)
    assert len(r.contacts) == 2, r
    calls = 2000
    per_call = median_seconds(loop(lambda: gk.evaluate(ball, hand, X), calls), 5) / calls
    print(f"evaluate (robotiq closing on the ball, 2 contacts): median {per_call * 1e6:.1f} us per call")
    far = X.copy()
    far[2, 3] = 0.5
    assert gk.evaluate(ball, hand, far).contacts == []
    missed = median_seconds(loop(lambda: gk.evaluate(ball, hand, far), 20 * calls), 5) / (20 * calls)
    print(f"evaluate (0.5 m above the ball, closing on nothing): median {missed * 1e6:.2f} us per call")


def bench_threads() -> None:
    ball, hand = ball_and_hand()
    def plan() -> gk.PlanResult:
        return gk.plan(ball, hand, grasps=100_000, max_restarts=1536, seed=4, threads=1)

    one = median_seconds(lambda: (plan(), plan()), 3)
    def two_threads() -> None:
        ts = [threading.Thread(target=plan) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
    both = median_seconds(two_threads, 3)
    print(f"two plans (threads=1 each): one after the other {one:.2f} s, "
          f"in two Python threads {both:.2f} s ({one / both:.2f}x)")


BENCHES = {"quality": bench_quality, "evaluate": bench_evaluate, "threads": bench_threads}


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--only", choices=sorted(BENCHES), help="run one of the benchmarks")
    args = parser.parse_args()
    for name, bench in BENCHES.items():
        if args.only in (None, name):
            bench()


if __name__ == "__main__":
    main()
