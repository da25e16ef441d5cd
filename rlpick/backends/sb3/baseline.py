"""The run drawn beside another one (``--baseline``): same env, seed, budget and evaluation.

Safe RL draws an unconstrained run beside a constrained one (the price of safety); MBPO and
PETS draw a model-free run beside a model-based one (what the model bought).
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any

from rlpick.errors import UsageError

if TYPE_CHECKING:
    from rlpick.backends.api import RunRequest


def baseline_options(request: RunRequest, budget: int, n_envs: int) -> dict[str, Any]:
    """The options of the baseline run: same env, budget and evaluation (and costs, for safe
    RL), no early stop, so that the two curves cover the same env steps."""
    keep = ("env_kwargs", "eval_freq", "eval_episodes", "vec_env", "device", "cost")
    options = {k: request.option(k) for k in keep if request.option(k) is not None}
    options["timesteps"] = budget
    options["n_envs"] = n_envs
    options["early_stop"] = False
    return options


def baseline_request(request: RunRequest, chosen: str, options: dict[str, Any]) -> RunRequest:
    """The request of the run beside ``request``: the catalog entry ``chosen`` on sb3, with
    its own defaults and preset, and ``options``."""
    algorithm = request.catalog.get(chosen)
    spec = algorithm.run_spec("sb3")
    if spec is None:
        raise UsageError(f"--baseline {chosen}: the catalog entry has no sb3 run block")
    return replace(request, algorithms=(algorithm,), spec=spec, options=options)
