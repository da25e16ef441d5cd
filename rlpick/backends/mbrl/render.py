"""The terminal view of a PETS run, its plan, and ``rlpick eval`` of a saved run."""

from __future__ import annotations

from typing import TYPE_CHECKING

from rich.markup import escape
from rich.table import Table

from rlpick.backends.sb3.render import model_rows
from rlpick.render.tables import eval_point_text

if TYPE_CHECKING:
    from rich.console import Console

    from rlpick.backends.mbrl.runner import PetsEval, PetsResult, Plan


def _table(title: str) -> Table:
    table = Table(title=escape(title), show_header=False, title_justify="left", show_edge=False)
    table.add_column("what", style="bold")
    table.add_column("value", overflow="fold")
    return table


def render_plan(plan: Plan, console: Console) -> None:
    p = plan.params
    console.print(
        f"pets on {escape(plan.env_name)}: {plan.budget:,} env steps, CEM horizon "
        f"{p['horizon']}, population {p['population']}, {p['particles']} particles, "
        f"ensemble of {p['ensemble_size']} ({p['elites']} elites); seed {plan.seed} "
        f"({plan.seed_source})"
    )
    for note in plan.notes:
        console.print(f"[yellow]note:[/] {escape(note)}")


def render(result: PetsResult, console: Console) -> None:
    data = result.to_json()
    table = _table(f"pets on {result.plan.env_name}")
    status = {"completed": "done", "stopped_early": "stopped early: reward threshold reached"}
    seconds = result.plan_seconds_per_step
    rows = [
        ("status", status.get(result.status, result.status)),
        ("seed", str(result.plan.seed)),
        ("timesteps", f"{result.steps:,} of {result.plan.budget:,}"),
        (
            "wall time",
            f"{result.time_s:.1f} s"
            + ("" if seconds is None else f" ({1000 * seconds:.0f} ms of planning per step)"),
        ),
        ("last evaluation", eval_point_text(result.last_eval)),
        ("best evaluation", eval_point_text(result.best_eval)),
    ]
    preset = result.plan.preset
    rows.append(
        (
            "preset",
            "none (rlpick defaults)"
            if preset is None
            else f"{result.plan.preset_key} ({'tuned' if preset.tuned else 'untuned'})",
        )
    )
    rows += model_rows(data["model_based"], "pets")
    rows.append(("run folder", str(result.run_dir)))
    for what, value in rows:
        table.add_row(what, escape(value))
    console.print(table)
    for note in result.plan.notes:
        console.print(f"[yellow]note:[/] {escape(note)}")
    if result.run_dir is not None:
        console.print(f"check it again: rlpick eval {escape(str(result.run_dir))}")


def render_eval(report: PetsEval, console: Console) -> None:
    data = report.to_json()
    table = _table(f"pets on {report.env}: {report.run_dir}")
    table.add_row("episodes", str(data["episodes"]))
    table.add_row("return", f"{data['mean']:.2f} ± {data['std']:.2f}")
    table.add_row("seed", str(report.seed))
    console.print(table)
