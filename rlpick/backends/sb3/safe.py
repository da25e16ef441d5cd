"""Safe RL in the SB3 backend: ``ppo_lagrangian``, ``pid_lagrangian``, ``trpo_lagrangian``.

The constrained algorithms are PPO and TRPO with :func:`rlpick.safe.lagrangian.
lagrangian_callback`; the policy, the run folder, presets, evaluation, Ctrl-C saving and
``rlpick eval`` are the SB3 backend's own. Any other on-policy algorithm tracks costs when
given ``--cost-limit`` or ``--cost`` (that is how ``--baseline ppo`` measures the price of
safety). This module plans the safety part of a run, builds its callback and summarises
costs; torch and SB3 are imported by the functions that need them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rlpick.backends.sb3 import algorithms as algos
from rlpick.backends.sb3.baseline import baseline_options
from rlpick.backends.sb3.baseline import baseline_request as sibling_request
from rlpick.backends.sb3.hyperparams import Layer, split_keys
from rlpick.errors import UsageError
from rlpick.safe.multipliers import PARAMETERS

if TYPE_CHECKING:
    from rlpick.backends.api import RunRequest
    from rlpick.envs import EnvFactory
    from rlpick.safe.lagrangian import CostLog

#: Run-block and ``-p`` keys of the safety part (not constructor arguments of the SB3 class).
SAFE_KEYS: dict[str, str] = {
    "cost_limit": "budget on the expected episode cost",
    "lagrangian_lr": "step size of the Lagrange multiplier (gradient ascent)",
    "lagrangian_init": "starting value of the Lagrange multiplier",
    "pid_kp": "PID Lagrangian: proportional gain",
    "pid_ki": "PID Lagrangian: integral gain",
    "pid_kd": "PID Lagrangian: derivative gain",
    "pid_delay": "PID Lagrangian: weight on the past in the smoothed cost, in [0, 1)",
}
COST_CRITIC_FILE = "cost_critic.pt"


@dataclass(frozen=True)
class SafePlan:
    """The safety part of a run: the limit, the multiplier rule, where costs come from."""

    rule: str | None  # "gradient", "pid", or None: costs are tracked, not constrained
    params: dict[str, float]
    cost_limit: float
    limit_source: str
    cost: str  # "" the env's own info["cost"]; else module:function
    baseline: Any = None  # the Plan of the unconstrained run drawn beside this one
    notes: tuple[str, ...] = field(default=())

    def to_json(self) -> dict[str, Any]:
        return {
            "multiplier_rule": self.rule,
            "multiplier_params": dict(self.params),
            "cost_limit": self.cost_limit,
            "cost_limit_source": self.limit_source,
            "cost_source": self.cost or "info['cost'] from the env",
        }


def split_layers(layers: Sequence[Layer]) -> tuple[list[Layer], dict[str, tuple[Any, str]]]:
    """The layers without the safety keys, and those keys' values with their source."""
    return split_keys(layers, SAFE_KEYS)


def wants_safety(algorithm: algos.Sb3Algorithm, request: RunRequest) -> bool:
    return algorithm.safety is not None or any(
        request.option(name) is not None for name in ("cost_limit", "cost")
    )


def plan_safety(
    algorithm: algos.Sb3Algorithm,
    request: RunRequest,
    factory: EnvFactory,
    env_name: str,
    layers: Sequence[Layer],
) -> tuple[SafePlan | None, list[Layer]]:
    """Check the safety options and take the safety keys out of the hyperparameter layers.

    A probe env is stepped once (so a missing or negative cost fails before any folder
    exists); ``factory`` is the env constructor without costs."""
    stripped, found = split_layers(layers)
    if not wants_safety(algorithm, request):
        if request.option("baseline") is not None and not algorithm.model_based:
            raise UsageError(
                f"--baseline applies to the constrained and the model-based algorithms, "
                f"not to {algorithm.id}",
                hint="for example: rlpick run ppo_lagrangian rlpick/SafeNavigation-v0 "
                "--baseline ppo, or rlpick run mbpo Pendulum-v1 --baseline sac",
            )
        return None, list(layers)  # a safety key in -p stays and is refused as unknown
    if not algorithm.on_policy:
        raise UsageError(
            f"--cost-limit and --cost need an on-policy algorithm; {algorithm.id} is off-policy",
            hint="constrained methods rlpick runs: ppo_lagrangian, pid_lagrangian, trpo_lagrangian",
        )
    cost = str(request.option("cost") or "")
    check_costs(replace(factory, cost=cost), env_name)
    env_id = factory.env_id
    rule = algorithm.safety
    allowed = {"cost_limit", *PARAMETERS.get(rule or "", ())}
    for key, (value, where) in found.items():
        if key not in allowed:
            takers = [
                a.id for a in algos.ALGORITHMS.values() if a.safety and key in PARAMETERS[a.safety]
            ]
            raise UsageError(
                f"{key} (from {where}) does not apply to {algorithm.id}",
                hint=f"{key} is a parameter of: {', '.join(takers)}",
            )
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or value < 0
            or not math.isfinite(value)
        ):
            raise UsageError(f"{key} (from {where}) must be a number >= 0, got {value!r}")
    params = {k: float(v) for k, (v, _) in found.items() if k != "cost_limit"}
    if rule is not None:
        from rlpick.safe.multipliers import make_multiplier

        make_multiplier(rule, params)  # checks the values once more, before anything runs

    limit_option = request.option("cost_limit")
    if limit_option is not None:
        limit, source = float(limit_option), "--cost-limit"
    elif "cost_limit" in found:
        limit, source = float(found["cost_limit"][0]), found["cost_limit"][1]
    else:
        from rlpick.safe.tasks import suggested_limit

        suggested = suggested_limit(env_id or "")
        if suggested is None:
            raise UsageError(
                f"{algorithm.id} needs a cost limit: give --cost-limit D (a budget on the "
                "expected episode cost)",
                hint="the bundled tasks have suggested limits: " + ", ".join(_bundled()),
            )
        limit, source = suggested, f"suggested limit of {env_id}"
    notes = [f"cost limit {limit:g} per episode ({source})"]
    if rule is None:
        notes.append(f"{algorithm.id} is unconstrained: costs are measured, not limited")
    return (
        SafePlan(
            rule, params, limit, source, str(request.option("cost") or ""), notes=tuple(notes)
        ),
        stripped,
    )


def _bundled() -> list[str]:
    from rlpick.safe.tasks import TASKS

    return [f"{task} (limit {limit:g}: {what})" for task, (limit, what) in TASKS.items()]


def check_baseline(name: str, action_kind: str) -> str:
    """The catalog id of ``--baseline`` (an unconstrained on-policy SB3 algorithm)."""
    chosen = name.strip().lower().replace("-", "_")
    fitting = [
        a.id
        for a in algos.ALGORITHMS.values()
        if a.on_policy
        and a.safety is None
        and a.supports(action_kind)
        and not a.recurrent
        and not a.masking
        and a.id != "ars"
    ]
    if chosen not in fitting:
        raise UsageError(
            f"--baseline {name}: the baseline must be an unconstrained on-policy algorithm "
            f"for {action_kind.replace('_', '-')} actions",
            hint="choose one of: " + ", ".join(fitting),
        )
    return chosen


# -- training ----------------------------------------------------------------------------
def make_callback(safe: SafePlan, log: CostLog) -> Any:
    from rlpick.safe.lagrangian import lagrangian_callback
    from rlpick.safe.multipliers import make_multiplier

    multiplier = None if safe.rule is None else make_multiplier(safe.rule, safe.params)
    return lagrangian_callback(safe.cost_limit, multiplier, log)


def _mean_ci95(values: Sequence[float]) -> tuple[float | None, float | None]:
    """Mean and 95% CI half-width (Student's t, as the bandit and tabular runners report)."""
    if not values:
        return None, None
    import numpy as np

    from rlpick.bandits.stats import mean_and_ci, t_quantile

    mean, ci = mean_and_ci(
        np.asarray(values, dtype=float), t_quantile(len(values)) if len(values) > 1 else None
    )
    return float(mean), None if ci is None else float(ci)


def summary(
    safe: SafePlan,
    log: CostLog,
    eval_costs: Sequence[float],
    eval_points: Sequence[tuple[int, float]],
    baseline: Mapping[str, Any] | None,
) -> dict[str, Any]:
    """The safety fields of ``result.json``."""
    mean, ci = _mean_ci95(eval_costs)
    over = sum(c > safe.cost_limit for c in eval_costs)
    n = len(eval_costs)
    last = log.updates[-1].multiplier if log.updates else None
    return {
        **safe.to_json(),
        "eval_cost_mean": mean,
        "eval_cost_ci95": ci,
        "eval_costs": list(eval_costs),
        "violation_fraction": over / n if n else None,
        "within_limit_fraction": (n - over) / n if n else None,
        "multiplier_final": last,
        "multiplier": [
            {"timesteps": u.timesteps, "value": u.multiplier, "episode_cost": u.episode_cost}
            for u in log.updates
        ],
        "eval_cost_curve": [{"timesteps": t, "cost_mean": c} for t, c in eval_points],
        "training_episodes": [
            {"timesteps": e.timesteps, "return": e.ret, "cost": e.cost} for e in log.episodes
        ],
        "baseline": baseline,
    }


def save_critic(callback: Any, run_dir: Path) -> Path | None:
    if getattr(callback, "critic", None) is None:
        return None
    return callback.save(run_dir / COST_CRITIC_FILE)  # type: ignore[no-any-return]


def plot(path: Path, result: Mapping[str, Any], baseline: Mapping[str, Any] | None) -> Path:
    """Three panels against env steps: return, episode cost with the limit, multiplier."""
    import numpy as np

    from rlpick.plots import pyplot, save

    plt = pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    safe = result["safe"]
    runs = [(result["algorithm"], result, "tab:blue")]
    if baseline is not None:
        runs.append((f"{baseline['algorithm']} (unconstrained)", baseline, "tab:red"))
    for label, run, colour in runs:
        episodes = run["safe"]["training_episodes"]
        if episodes:
            x = np.array([e["timesteps"] for e in episodes])
            window = max(1, min(50, len(episodes) // 10))
            for ax, key in ((axes[0], "return"), (axes[1], "cost")):
                y = np.array([e[key] for e in episodes], dtype=float)
                if window > 1:
                    y = np.convolve(y, np.ones(window) / window, mode="valid")
                    ax.plot(
                        x[window - 1 :],
                        y,
                        color=colour,
                        label=f"{label}, training (mean of {window})",
                    )
                else:
                    ax.plot(x, y, color=colour, label=f"{label}, training")
        evals = run.get("evaluations") or []
        if evals:
            axes[0].plot(
                [p["timesteps"] for p in evals],
                [p["mean"] for p in evals],
                "o--",
                color=colour,
                markersize=3,
                label=f"{label}, evaluation",
            )
        curve = run["safe"]["eval_cost_curve"]
        if curve:
            axes[1].plot(
                [p["timesteps"] for p in curve],
                [p["cost_mean"] for p in curve],
                "o--",
                color=colour,
                markersize=3,
                label=f"{label}, evaluation",
            )
    axes[1].axhline(safe["cost_limit"], color="black", linestyle=":", label="cost limit")
    steps = [m["timesteps"] for m in safe["multiplier"]]
    axes[2].plot(steps, [m["value"] for m in safe["multiplier"]], color="tab:blue")
    axes[0].set_ylabel("episode return")
    axes[1].set_ylabel("episode cost")
    axes[2].set_ylabel("Lagrange multiplier")
    axes[2].set_xlabel("env steps")
    axes[0].set_title(f"{result['algorithm']} on {result['env']} (seed {result['seed']})")
    for ax in axes[:2]:
        ax.legend(fontsize="x-small", loc="best")
    for ax in axes:
        ax.grid(alpha=0.3)
    return save(fig, path)


# -- planning helpers that touch the env ------------------------------------------------
def check_costs(factory: Any, name: str) -> None:
    """Step a probe env once, so a missing or negative cost fails before any folder exists."""
    from rlpick.envs import build

    env = build(factory, name)
    try:
        env.reset(seed=0)
        env.step(env.action_space.sample())
    finally:
        env.close()


def baseline_request(
    request: RunRequest,
    chosen: str,
    budget: int,
    n_envs: int,
    safe: SafePlan,
    same_class: dict[str, Any] | None,
) -> RunRequest:
    """The request of the unconstrained run beside a constrained one. ``same_class``: the
    constrained run's hyperparameters, when the baseline is the same SB3 class (so the two
    runs differ by the constraint alone)."""
    options = baseline_options(request, budget, n_envs)
    options["cost_limit"] = safe.cost_limit
    if same_class is not None:
        options["hyperparam"] = same_class
    return sibling_request(request, chosen, options)


def recorded(venv: Any) -> Any:
    from rlpick.safe.lagrangian import recorded_costs

    return recorded_costs(venv)


@dataclass
class Tracking:
    """The cost side of one training run: the callback, its log and the eval-cost recorder."""

    log: CostLog
    callback: Any
    recorder: Any

    @classmethod
    def start(cls, safe: SafePlan | None, eval_venv: Any) -> Tracking | None:
        if safe is None:
            return None
        from rlpick.safe.lagrangian import CostLog

        recorder = eval_venv
        while not hasattr(recorder, "costs"):  # under VecNormalize, when the run normalises
            recorder = recorder.venv
        log = CostLog(safe.cost_limit)
        return cls(log, make_callback(safe, log), recorder)

    def summary(
        self,
        safe: SafePlan,
        points: Sequence[Any],
        episodes: int,
        final: Any,
        baseline: Any,
    ) -> dict[str, Any]:
        """Costs per periodic evaluation (``episodes`` each, in order) and of the final one."""
        costs = list(self.recorder.costs)
        curve = []
        for k, point in enumerate(points):
            chunk = costs[k * episodes : (k + 1) * episodes]
            if chunk:
                curve.append((int(point.timesteps), sum(chunk) / len(chunk)))
        final_costs = costs[len(points) * episodes :][-final.episodes :] if final else []
        other = None
        if baseline is not None and baseline.safe is not None:
            other = {
                "algorithm": baseline.algorithm,
                "run_dir": str(baseline.run_dir),
                "eval_return_mean": None
                if baseline.final_eval is None
                else baseline.final_eval.mean,
                "eval_cost_mean": baseline.safe["eval_cost_mean"],
                "violation_fraction": baseline.safe["violation_fraction"],
            }
        return summary(safe, self.log, final_costs, curve, other)
