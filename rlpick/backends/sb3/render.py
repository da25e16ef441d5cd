"""Human output for SB3 runs: the configuration before training, the result after, eval reports."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from rlpick.backends.sb3.hyperparams import SB3_DEFAULT

if TYPE_CHECKING:
    from rlpick.backends.sb3.report import EvalReport, Sb3Result, Stats
    from rlpick.backends.sb3.runner import Plan


def _value(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_value(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    return str(value)


def render_plan(plan: Plan, console: Console) -> None:
    """What the Zoo prints when training starts: env, seed, every hyperparameter and its source."""
    console.rule(f"[bold]{escape(plan.algorithm.id)} on {escape(plan.env.name)}")
    lines = [
        f"seed: {plan.seed} ({plan.seed_source})",
        f"device: {plan.device} ({escape(plan.device_source)})",
        f"envs: {plan.n_envs} x {plan.vec_env}, budget {plan.budget:,} steps",
    ]
    if plan.runs_on is not plan.algorithm:
        lines.append(f"HER on {plan.runs_on.id} ({plan.runs_on.class_name})")
    if plan.preset is not None:
        tuned = "tuned" if plan.preset.tuned else "untuned"
        lines.append(f"preset: {plan.preset_key} ({tuned}; {escape(plan.preset.source)})")
    threshold = plan.threshold
    if plan.eval_freq > 0:
        stop = f"; stop at {threshold:g}" if plan.early_stop and threshold is not None else ""
        lines.append(
            f"evaluation: {plan.eval_episodes} episodes every {plan.eval_freq:,} steps{stop}"
        )
    for line in lines:
        console.print(line)
    table = Table(title="hyperparameters", title_justify="left", show_edge=False)
    table.add_column("name")
    table.add_column("value", overflow="fold")
    table.add_column("source")
    for setting in plan.config.settings:
        style = "dim" if setting.source == SB3_DEFAULT else None
        table.add_row(
            setting.key, escape(_value(setting.value)), escape(setting.source), style=style
        )
    console.print(table)
    for note in plan.notes:
        console.print(f"[yellow]note:[/] {escape(note)}")


def _stats(stats: Stats | None) -> str:
    if stats is None:
        return "-"
    text = f"{stats.mean:.2f} ± {stats.std:.2f} ({stats.episodes} episodes"
    if stats.timesteps is not None:
        text += f", at {stats.timesteps:,} steps"
    return text + ")"


def render(result: Sb3Result, console: Console) -> None:
    """The run's summary: what was reached, how fast, and where the files are."""
    title = f"{result.algorithm} on {result.env}"
    if result.base:
        title += f" (HER on {result.base})"
    table = Table(title=escape(title), show_header=False, title_justify="left", show_edge=False)
    table.add_column("what", style="bold")
    table.add_column("value", overflow="fold")
    status = "interrupted" if result.interrupted else "done"
    if result.early_stopped:
        status = "stopped early: reward threshold reached"
    rows = [
        ("status", status),
        ("seed", str(result.seed)),
        ("timesteps", f"{result.timesteps:,} of {result.budget:,}"),
        ("wall time", f"{result.time_s:.1f} s ({result.steps_per_second:,.0f} steps/s)"),
        ("final evaluation", _stats(result.final_eval)),
        ("best evaluation", _stats(result.best_eval)),
    ]
    if result.reward_threshold is not None:
        reached = "reached" if result.threshold_reached else "not reached"
        if result.solved_at is not None:
            reached += f" at {result.solved_at.timesteps:,} steps, {result.solved_at.time_s:.1f} s"
        rows.append(("threshold", f"{result.reward_threshold:g}: {reached}"))
    if result.preset is not None:
        tuned = "tuned" if result.preset["tuned"] else "untuned"
        rows.append(("preset", f"{result.preset['env']} ({tuned})"))
    else:
        rows.append(("preset", "none (untuned defaults)"))
    rows += _safe_rows(result.safe)
    rows += model_rows(result.model_based, result.algorithm)
    rows.append(("run folder", str(result.run_dir)))
    for what, value in rows:
        table.add_row(what, escape(value))
    console.print(table)
    for note in result.notes:
        console.print(f"[yellow]note:[/] {escape(note)}")
    if result.run_dir is not None:
        console.print(f"check it again: rlpick eval {escape(str(result.run_dir))}")


def _cost(mean: float | None, ci: float | None) -> str:
    if mean is None:
        return "-"
    return f"{mean:.2f}" + ("" if ci is None else f" ± {ci:.2f} (95% CI)")


def _safe_rows(safe: dict[str, Any] | None) -> list[tuple[str, str]]:
    """A safe run's cost lines: the limit, the evaluation cost, the multiplier, the baseline."""
    if safe is None:
        return []
    limit = safe["cost_limit"]
    rows = [("cost limit", f"{limit:g} per episode ({safe['cost_limit_source']})")]
    costs = safe["eval_costs"]
    within = sum(c <= limit for c in costs)
    rows.append(
        (
            "evaluation cost",
            f"{_cost(safe['eval_cost_mean'], safe['eval_cost_ci95'])}; "
            f"{within} of {len(costs)} episodes within the limit",
        )
    )
    if safe["multiplier_rule"] is not None and safe["multiplier_final"] is not None:
        rows.append(("multiplier", f"{safe['multiplier_final']:.3f} ({safe['multiplier_rule']})"))
    other = safe.get("baseline")
    if other is not None:
        ret = other["eval_return_mean"]
        rows.append(
            (
                f"baseline {other['algorithm']}",
                f"return {'-' if ret is None else f'{ret:.2f}'}, "
                f"cost {_cost(other['eval_cost_mean'], None)} "
                f"({other['run_dir']})",
            )
        )
    return rows


def model_rows(model: dict[str, Any] | None, algorithm: str) -> list[tuple[str, str]]:
    """A model-based run's lines: where imagined rewards and endings came from, the model's
    last validation loss, and what the model bought beside the baseline."""
    if model is None:
        return []
    rows = [
        ("imagined rewards", model["reward"]["source"]),
        ("imagined endings", model["termination"]["source"]),
    ]
    rounds = model["model_rounds"]
    if rounds:
        last = rounds[-1]
        rows.append(
            (
                "dynamics model",
                f"{len(rounds)} refits; last holdout MSE {last['holdout_mse']:.4g} on "
                f"{last['real_transitions']:,} real transitions",
            )
        )
    other = model.get("baseline")
    if other is not None:
        best = "-" if other["best_eval"] is None else f"{other['best_eval']['mean']:.2f}"
        rows.append(
            (
                f"baseline {other['algorithm']}",
                f"best evaluation {best}, {other['time_s']:.1f} s ({other['run_dir']})",
            )
        )
    found = model.get("sample_efficiency")
    if found is not None:
        mine, theirs = found["steps"], found["baseline_steps"]
        text = f"return {found['target_return']:.1f}: {algorithm} at {mine:,} steps, "
        text += f"{other['algorithm'] if other else 'baseline'} at " + (
            "never" if theirs is None else f"{theirs:,} steps"
        )
        if found["fewer_steps_factor"] is not None:
            bound = "at least " if found.get("at_first_evaluation") else ""
            text += f" ({bound}{found['fewer_steps_factor']:.1f}x fewer samples)"
        rows.append(("sample efficiency", text))
    return rows


def render_eval(report: EvalReport, console: Console) -> None:
    table = Table(
        title=escape(f"{report.algorithm} on {report.env}: {report.model_file}"),
        show_header=False,
        title_justify="left",
        show_edge=False,
    )
    table.add_column("what", style="bold")
    table.add_column("value", overflow="fold")
    table.add_row("episodes", str(len(report.rewards)))
    table.add_row("return", f"{report.mean:.2f} ± {report.std:.2f}")
    table.add_row("min / max", f"{min(report.rewards):.2f} / {max(report.rewards):.2f}")
    table.add_row("seed", str(report.seed))
    table.add_row("normalisation", escape(report.vecnormalize or "none"))
    if report.training_final_eval:
        stats = report.training_final_eval
        table.add_row(
            "at the end of training",
            f"{stats['mean']:.2f} ± {stats['std']:.2f} ({stats['episodes']} episodes)",
        )
    console.print(table)
