"""``rlpick eval RUN_DIR``: load a saved run and evaluate it again, to prove it is usable."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from rlpick.cli.common import JsonOption, handles_errors, print_json, stderr, stdout
from rlpick.cli.reporter import RichReporter
from rlpick.errors import UsageError

if TYPE_CHECKING:
    from rlpick.backends.api import Backend


def _evaluating_backend(run_dir: Path) -> Backend | None:
    """The backend of a run folder another backend wrote, when it evaluates its own runs."""
    from rlpick.backends import BACKENDS, get

    try:
        runner = json.loads((run_dir / "result.json").read_text(encoding="utf-8"))["runner"]
    except (OSError, ValueError, KeyError, TypeError):
        return None  # sb3's own path says what is wrong with the folder
    if runner == "sb3" or runner not in BACKENDS or get(runner).evaluate is None:
        return None
    return get(runner)


@handles_errors
def eval_run(
    run_dir: Annotated[
        Path,
        typer.Argument(metavar="RUN_DIR", help="A run folder, e.g. logs/ppo/CartPole-v1_1."),
    ],
    episodes: Annotated[
        int, typer.Option("--episodes", "-n", help="Evaluation episodes (deterministic).")
    ] = 10,
    best: Annotated[
        bool,
        typer.Option("--best", help="Evaluate the best model instead of the final one."),
    ] = False,
    seed: Annotated[
        int | None,
        typer.Option("--seed", help="Seed of the evaluation env \\[default: the run's seed]."),
    ] = None,
    json_out: JsonOption = False,
) -> None:
    """Load a saved run (SB3, Tianshou, imitation, marl, pets, dreamer) and evaluate it.

    SB3 runs load with their VecNormalize statistics (frozen); a backend with its own
    evaluation (marl: BenchMARL's checkpoint; pets: replanning with the saved model) runs
    it; runs of other backends are evaluated by rolling their saved policy out greedily.
    """
    from rlpick.backends.policies import evaluate, read_run

    own = _evaluating_backend(run_dir)
    if own is not None:
        if best:
            raise UsageError(f"--best applies to SB3 runs; {run_dir} is a {own.key} run")
        found = own.evaluate_run(
            run_dir, episodes=episodes, seed=seed, reporter=RichReporter(stderr())
        )
        print_json(found.to_json()) if json_out else own.render_eval(found, stdout())
        return
    from rlpick.backends.sb3.render import render_eval
    from rlpick.backends.sb3.runner import evaluate_run

    reporter = RichReporter(stderr())
    if read_run(run_dir).get("runner") != "sb3":  # another backend's run: roll its policy out
        from rlpick.render.policy import render_policy_eval

        other = evaluate(run_dir, episodes=episodes, best=best, seed=seed, reporter=reporter)
        print_json(other.to_json()) if json_out else render_policy_eval(other, stdout())
        return
    report = evaluate_run(run_dir, episodes=episodes, best=best, seed=seed, reporter=reporter)
    if json_out:
        print_json(report.to_json())
    else:
        render_eval(report, stdout())
