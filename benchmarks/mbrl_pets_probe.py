"""PETS sample-efficiency probe on Pendulum-v1 (issue 19). Run from the repo root:

    python benchmarks/mbrl_pets_probe.py                      # rlpick's defaults, seeds 0 1 2
    python benchmarks/mbrl_pets_probe.py --seeds 0 --population 100 --particles 5

Each seed trains PETS with the known Pendulum reward, evaluates the current controller
every ``--eval-every`` env steps on ``--eval-episodes`` separate episodes, and stops when the
mean evaluation return first reaches ``--threshold`` (or the budget runs out). Reported per
seed: env steps to the threshold, wall time (training and evaluation), training seconds per
env step (planning and model fits, no evaluation), and the planning time of one step with
the final model. One torch thread per process.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, replace
from typing import Any


def one_seed(seed: int, args: dict[str, Any]) -> dict[str, Any]:
    import gymnasium as gym
    import numpy as np
    import torch

    from rlpick.mbrl.cem import CEMConfig
    from rlpick.mbrl.pets import PETS_CEM, PETS_ENSEMBLE, EvalPoint, PetsConfig, PetsTrainer

    torch.set_num_threads(1)
    cem = replace(
        PETS_CEM,
        **{k: args[k] for k in ("population", "particles", "horizon", "iterations") if args[k]},
    )
    if args["population"] and not args["elites"]:
        cem = replace(cem, elites=max(1, cem.population // 10))
    if args["elites"]:
        cem = replace(cem, elites=args["elites"])
    ensemble = replace(
        PETS_ENSEMBLE, **{k: args[k] for k in ("hidden", "layers", "members") if args[k]}
    )
    if args["members"]:
        ensemble = replace(ensemble, elites=min(ensemble.elites, args["members"]))
    config = PetsConfig(ensemble=ensemble, cem=CEMConfig(**asdict(cem)))
    trainer = PetsTrainer(lambda: gym.make("Pendulum-v1"), config, seed=seed)
    reached: int | None = None

    def on_eval(point: EvalPoint) -> bool:
        nonlocal reached
        if point.mean >= args["threshold"] and reached is None:
            reached = point.timesteps
        return reached is not None

    started = time.perf_counter()
    history = trainer.run(
        args["budget"],
        eval_every=args["eval_every"],
        eval_episodes=args["eval_episodes"],
        on_eval=on_eval,
    )
    wall = time.perf_counter() - started
    eval_s = sum(p.duration_s for p in history.evaluations)
    obs = np.array([np.cos(2.0), np.sin(2.0), 0.5], dtype=np.float32)
    trainer.act(obs)
    t0 = time.perf_counter()
    for _ in range(20):
        trainer.act(obs)
    plan_s = (time.perf_counter() - t0) / 20
    return {
        "seed": seed,
        "steps_to_threshold": reached,
        "steps": history.steps,
        "curve": [(p.timesteps, round(p.mean, 1)) for p in history.evaluations],
        "wall_s": round(wall, 1),
        "eval_s": round(eval_s, 1),
        "train_s_per_step": round((wall - eval_s) / history.steps, 4),
        "plan_s": round(plan_s, 4),
        "fit_s": round(sum(r.time_s for r in history.rounds), 1),
        "fit_epochs": [r.epochs for r in history.rounds],
        "config": asdict(config),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--budget", type=int, default=3000)
    parser.add_argument("--eval-every", type=int, default=200)
    parser.add_argument("--eval-episodes", type=int, default=3)
    parser.add_argument("--threshold", type=float, default=-200.0)
    parser.add_argument("--workers", type=int, default=1)
    for name in ("population", "elites", "particles", "horizon", "iterations"):
        parser.add_argument(f"--{name}", type=int, default=0, help="0: the default")
    for name in ("hidden", "layers", "members"):
        parser.add_argument(f"--{name}", type=int, default=0, help="0: the default")
    parser.add_argument("--json", action="store_true", help="print the full results as JSON")
    args = vars(parser.parse_args())
    with ProcessPoolExecutor(args["workers"]) as pool:
        results = list(pool.map(one_seed, args["seeds"], [args] * len(args["seeds"])))
    if args["json"]:
        print(json.dumps(results, indent=1))
    for r in results:
        print(
            f"seed {r['seed']}: steps to {args['threshold']:g}: {r['steps_to_threshold']}, "
            f"wall {r['wall_s']} s (eval {r['eval_s']} s), train {r['train_s_per_step']} s/step, "
            f"plan {r['plan_s']} s, fits {r['fit_s']} s {r['fit_epochs']}, curve {r['curve']}"
        )
    reached = [r["steps_to_threshold"] for r in results]
    if all(s is not None for s in reached):
        print(f"steps to threshold: mean {statistics.mean(reached):.0f}, max {max(reached)}")
    else:
        print(
            f"not reached on seeds {[r['seed'] for r in results if r['steps_to_threshold'] is None]}"
        )
    print("config:", json.dumps(results[0]["config"]))


if __name__ == "__main__":
    main()
