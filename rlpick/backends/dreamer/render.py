"""The terminal view of a DreamerV3 run, its plan, and ``rlpick eval`` of a saved run."""

from __future__ import annotations

from typing import TYPE_CHECKING

from rich.markup import escape

from rlpick.render.policy import render_policy_eval
from rlpick.render.tables import eval_point_text, summary_table

if TYPE_CHECKING:
    from rich.console import Console

    from rlpick.backends.dreamer.runner import DreamerResult, Plan

render_eval = render_policy_eval


def render_plan(plan: Plan, console: Console) -> None:
    p = plan.params
    console.print(
        f"dreamerv3 on {escape(plan.env_name)}: {plan.budget:,} env steps, "
        f"{p['updates_per_batch']} updates per {p['frames_per_batch']} steps "
        f"({p['batch_size']} x {p['seq_len']} replayed), hidden {p['hidden']}, latent "
        f"{p['categoricals']}x{p['classes']} + {p['rnn_hidden']}; seed {plan.seed} "
        f"({plan.seed_source})"
    )
    for note in plan.notes:
        console.print(f"[yellow]note:[/] {escape(note)}")


def render(result: DreamerResult, console: Console) -> None:
    status = {"completed": "done", "stopped_early": "stopped early: reward threshold reached"}
    speed = result.steps_per_s
    updates = result.updates_per_s
    preset = result.plan.preset
    rows = [
        ("status", status.get(result.status, result.status)),
        ("seed", str(result.plan.seed)),
        ("timesteps", f"{result.steps:,} of {result.plan.budget:,}"),
        (
            "wall time",
            f"{result.time_s:.1f} s"
            + ("" if speed is None else f" ({speed:.1f} env steps/s)")
            + ("" if updates is None else f", {result.updates:,} updates ({updates:.1f}/s)"),
        ),
        ("last evaluation", eval_point_text(result.last_eval)),
        ("best evaluation", eval_point_text(result.best_eval)),
        (
            "preset",
            "none (rlpick defaults)"
            if preset is None
            else f"{result.plan.preset_key} ({'tuned' if preset.tuned else 'untuned'})",
        ),
        ("run folder", str(result.run_dir)),
    ]
    console.print(summary_table(f"dreamerv3 on {result.plan.env_name}", rows))
    for note in result.plan.notes:
        console.print(f"[yellow]note:[/] {escape(note)}")
    if result.run_dir is not None:
        console.print(f"check it again: rlpick eval {escape(str(result.run_dir))}")
