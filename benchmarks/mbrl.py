"""Sample efficiency of model-based RL on Pendulum-v1: MBPO and PETS beside SAC's preset.

    python benchmarks/mbrl.py                      # 3 seeds, 2 worker processes
    python benchmarks/mbrl.py --seeds 1 --workers 1 --algos pets,sac

Every run is a real ``rlpick run`` with the catalog's Pendulum-v1 preset (MBPO's and PETS's
are "rlpick default, not tuned"; SAC's is the Zoo's, 20,000 steps), evaluated every
--eval-freq env steps with --eval-episodes deterministic episodes on a separate env. The
figure is the env steps at which the mean evaluation return first reaches --target (-200),
per seed, and the wall time of the whole run (training, model fits and evaluations). The
target of issue 19: MBPO and PETS in at most a third of SAC's steps. Each run uses one torch
thread; runs go to --workers processes side by side.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

ENV = "Pendulum-v1"


def one_run(algo: str, seed: int, eval_freq: int, episodes: int, log_folder: str) -> dict[str, Any]:
    """One real run in this (worker) process; its evaluation curve and wall time."""
    from rlpick.backends.planning import execute, plan_run
    from rlpick.catalog import load_catalog

    options = {"seed": seed, "eval_freq": eval_freq, "eval_episodes": episodes}
    request = plan_run(load_catalog(), algo, ENV, options, engine=None, log_folder=Path(log_folder))
    started = time.perf_counter()
    result = execute(request)
    wall = time.perf_counter() - started
    data = json.loads((Path(result.run_dir) / "result.json").read_text())
    curve = [(int(e["timesteps"]), float(e["mean"])) for e in data["evaluations"]]
    return {
        "algo": algo,
        "seed": seed,
        "curve": curve,
        "wall_s": wall,
        "run_dir": str(result.run_dir),
    }


def first_reaching(curve: list[tuple[int, float]], target: float) -> int | None:
    return next((steps for steps, mean in curve if mean >= target), None)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--algos", default="mbpo,pets,sac")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--target", type=float, default=-200.0)
    parser.add_argument("--eval-freq", type=int, default=250)
    parser.add_argument("--eval-episodes", type=int, default=5)
    parser.add_argument("--log-folder", default=None)
    args = parser.parse_args()
    log_folder = args.log_folder or tempfile.mkdtemp(prefix="rlpick-mbrl-bench-")
    algos = [a.strip() for a in args.algos.split(",") if a.strip()]
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    jobs = [(a, s) for s in seeds for a in algos]
    print(
        f"{ENV}: {', '.join(algos)} x {args.seeds} seeds, eval every {args.eval_freq} steps "
        f"({args.eval_episodes} episodes), target {args.target:g}; runs in {log_folder}"
    )
    results: list[dict[str, Any]] = []
    with ProcessPoolExecutor(args.workers) as pool:
        futures = [
            pool.submit(one_run, a, s, args.eval_freq, args.eval_episodes, log_folder)
            for a, s in jobs
        ]
        for future in futures:
            found = future.result()
            reached = first_reaching(found["curve"], args.target)
            print(
                f"  {found['algo']:5} seed {found['seed']}: reached at {reached} steps, "
                f"best {max(m for _, m in found['curve']):.1f}, {found['wall_s']:.0f} s"
            )
            results.append(found)

    print()
    print(
        f"| algorithm | env steps to {args.target:g} (per seed) | median | wall time per run (s) |"
    )
    print("|---|---|---|---|")
    medians: dict[str, float | None] = {}
    for algo in algos:
        mine = [r for r in results if r["algo"] == algo]
        steps = [first_reaching(r["curve"], args.target) for r in mine]
        reached = [s for s in steps if s is not None]
        median = statistics.median(reached) if len(reached) == len(steps) else None
        medians[algo] = median
        walls = [r["wall_s"] for r in mine]
        shown = ", ".join("never" if s is None else f"{s:,}" for s in steps)
        print(
            f"| {algo} | {shown} | {'-' if median is None else f'{median:,.0f}'} | "
            f"{statistics.median(walls):.0f} |"
        )
    base = medians.get("sac")
    if base:
        print()
        for algo in algos:
            if algo != "sac" and medians.get(algo):
                ratio = base / medians[algo]  # type: ignore[operator]
                verdict = "met" if ratio >= 3 else "not met"
                print(f"{algo}: {ratio:.1f}x fewer env steps than sac (target 3x: {verdict})")


if __name__ == "__main__":
    main()
