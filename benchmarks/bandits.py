"""Bandit simulator speed, side by side with MABWiser, in one run.

    /work/venv/bin/python benchmarks/bandits.py            # the issue's size: 10 arms,
                                                           # 1000 seeds, 100,000 steps
    /work/venv/bin/python benchmarks/bandits.py --quick    # 1000 seeds, 10,000 steps

rlpick plays all seeds at once; MABWiser (installed for this benchmark only:
``pip install mabwiser``) plays one seed at a time through predict() / partial_fit(), the
way its documentation runs a simulation, so it is timed on fewer seeds and steps and both
are reported per seed-step (one pull in one independent run). Both play the same problem
(random-bernoulli:arms=10,seed=0) with the same policies: UCB1 with c = 2 (MABWiser's
alpha = 1), epsilon-greedy with epsilon = 0.1 and Beta-Bernoulli Thompson sampling; the
mean regret of both at MABWiser's horizon is printed as a check that they do the same job.

Times are the best of ``--repeats`` runs (wall clock, time.perf_counter); the CPU time of
the process is printed too, since a busy machine inflates wall-clock time.

Targets (issue 6): UCB1 and epsilon-greedy <= 200 ns per seed-step, Thompson sampling
<= 1.5 us, and at least 1000x less time per seed-step than MABWiser.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from dataclasses import dataclass

import numpy as np

from rlpick.bandits.algorithms import ALGORITHMS, BanditAlgorithm
from rlpick.bandits.problems import BanditProblem, parse_problem
from rlpick.bandits.simulate import simulate

PROBLEM = "random-bernoulli:arms=10,seed=0"
TARGET_NS = {"ucb1": 200.0, "epsilon_greedy": 200.0, "thompson_sampling": 1500.0}
PARAMS = {"ucb1": {"c": 2.0}, "epsilon_greedy": {"epsilon": 0.1}, "thompson_sampling": {}}


@dataclass(frozen=True)
class Timing:
    wall_ns: float  # per seed-step
    cpu_ns: float
    regret: float  # mean regret at the end


def time_rlpick(
    problem: BanditProblem, algorithm: BanditAlgorithm, steps: int, seeds: int, repeats: int
) -> Timing:
    best: Timing | None = None
    for r in range(repeats):
        cpu = time.process_time()
        sim = simulate(problem, algorithm, steps, seeds, np.random.default_rng(r), record=[steps])
        cpu_ns = (time.process_time() - cpu) / (steps * seeds) * 1e9
        timing = Timing(sim.seconds_per_seed_step * 1e9, cpu_ns, float(sim.regret[-1].mean()))
        if best is None or timing.wall_ns < best.wall_ns:
            best = timing
    assert best is not None
    return best


def _mabwiser_policy(algorithm: str) -> object:
    from mabwiser.mab import LearningPolicy  # type: ignore[import-untyped]

    if algorithm == "ucb1":
        return LearningPolicy.UCB1(alpha=1.0)  # mean + alpha sqrt(2 ln t / n): c = 2 alpha^2
    if algorithm == "epsilon_greedy":
        return LearningPolicy.EpsilonGreedy(epsilon=0.1)
    return LearningPolicy.ThompsonSampling()


def time_mabwiser(
    problem: BanditProblem, algorithm: str, steps: int, seeds: int, repeats: int
) -> Timing:
    from mabwiser.mab import MAB

    means = np.asarray(problem.means)
    gaps = means.max() - means
    arms = list(range(problem.arms))
    best: Timing | None = None
    for r in range(repeats):
        rng = np.random.default_rng(r)
        regret = 0.0
        wall = cpu = 0.0
        for seed in range(seeds):
            mab = MAB(arms, _mabwiser_policy(algorithm), seed=seed)
            # one pull of every arm first, as rlpick's index policies do
            mab.fit(arms, (rng.random(problem.arms) < means).astype(int).tolist())
            regret += float(gaps.sum())
            started, cpu_started = time.perf_counter(), time.process_time()
            for _ in range(steps - problem.arms):
                arm = mab.predict()
                mab.partial_fit([arm], [int(rng.random() < means[arm])])
                regret += gaps[arm]
            wall += time.perf_counter() - started
            cpu += time.process_time() - cpu_started
        n = seeds * (steps - problem.arms)
        timing = Timing(wall / n * 1e9, cpu / n * 1e9, regret / seeds)
        if best is None or timing.wall_ns < best.wall_ns:
            best = timing
    assert best is not None
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=100_000)
    parser.add_argument("--seeds", type=int, default=1000)
    parser.add_argument("--mabwiser-steps", type=int, default=2000)
    parser.add_argument("--mabwiser-seeds", type=int, default=3)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--quick", action="store_true", help="10,000 steps instead of 100,000")
    parser.add_argument("--no-mabwiser", action="store_true")
    args = parser.parse_args()
    steps = 10_000 if args.quick else args.steps

    problem = parse_problem(PROBLEM)
    print(f"problem {PROBLEM}: {problem.arms} Bernoulli arms")
    print(
        f"python {platform.python_version()}, numpy {np.__version__}, {os.cpu_count()} cores, "
        f"load average {os.getloadavg()[0]:.1f} at start"
    )
    print(
        f"rlpick: {args.seeds} seeds x {steps:,} steps, best of {args.repeats}; "
        f"MABWiser: {args.mabwiser_seeds} seeds x {args.mabwiser_steps:,} steps"
    )
    print()
    header = (
        f"{'algorithm':18} {'rlpick ns/seed-step':>20} {'(cpu)':>8} {'target':>8}  "
        f"{'MABWiser ns/seed-step':>22} {'speed-up':>10}  "
        f"{'regret@' + format(args.mabwiser_steps, ','):>14} {'(MABWiser)':>10}"
    )
    print(header)
    print("-" * len(header))
    ok = True
    for name in ("ucb1", "epsilon_greedy", "thompson_sampling"):
        algorithm = ALGORITHMS[name].from_params(PARAMS[name])
        ours = time_rlpick(problem, algorithm, steps, args.seeds, args.repeats)
        met = ours.wall_ns <= TARGET_NS[name]
        ok &= met
        line = (
            f"{name:18} {ours.wall_ns:>20,.0f} {ours.cpu_ns:>8,.0f} "
            f"{TARGET_NS[name]:>7,.0f}{'' if met else '!'}  "
        )
        if args.no_mabwiser:
            print(line)
            continue
        theirs = time_mabwiser(
            problem, name, args.mabwiser_steps, args.mabwiser_seeds, args.repeats
        )
        check = time_rlpick(problem, algorithm, args.mabwiser_steps, args.seeds, 1)
        speedup = theirs.wall_ns / ours.wall_ns
        ok &= speedup >= 1000
        print(
            line + f"{theirs.wall_ns:>22,.0f} {speedup:>9,.0f}x{'' if speedup >= 1000 else '!'}  "
            f"{check.regret:>14.1f} {theirs.regret:>10.1f}"
        )
    print()
    print("all targets met" if ok else "some targets missed (marked !)")


if __name__ == "__main__":
    main()
