"""Cost signals: ``info["cost"]`` from the env itself, or from a user's function.

``--cost module:function`` names ``function(observation, action, next_observation) ->
float``, a non-negative cost per step, which :class:`CostFunction` puts into ``info``. An env
that reports ``info["cost"]`` itself needs nothing; either way every cost is checked to be a
finite number >= 0 as it arrives, so a wrong sign fails the run at once instead of teaching
the agent to seek the cost.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from rlpick.callables import load_callable
from rlpick.errors import RlpickError

CostFn = Callable[[Any, Any, Any], float]

#: What the error for an env without costs says to do.
COST_HINT = (
    "give --cost module:function (a function of observation, action and next observation "
    "returning a cost >= 0), or use a bundled constrained task: "
)


def load_cost_function(spec: str) -> CostFn:
    """The callable that ``module:function`` names; a clear error when it is not one."""
    return load_callable(
        spec,
        flag="--cost",
        example="mycosts:speed_cost",
        signature="f(observation, action, next_observation) -> float",
    )


def checked_cost(value: Any, source: str) -> float:
    """``value`` as a float cost, or an error naming where it came from."""
    try:
        cost = float(value)
    except (TypeError, ValueError):
        raise RlpickError(
            f"{source} returned {value!r}, not a number", hint="a cost is a float >= 0 per step"
        ) from None
    if not math.isfinite(cost) or cost < 0:
        raise RlpickError(
            f"{source} returned the cost {cost!r}; costs must be finite and >= 0",
            hint="a constrained MDP's cost is a non-negative penalty per step; "
            "to reward something, put it in the reward instead",
        )
    return cost


def cost_wrapper(env: Any, fn: CostFn | None, name: str) -> Any:
    """``env`` wrapped so that every step's ``info["cost"]`` is present and checked."""
    import gymnasium

    base: Any = gymnasium.Wrapper

    class CostFunction(base):  # type: ignore[misc]
        """Adds (or checks) ``info["cost"]``."""

        def __init__(self, inner: Any) -> None:
            super().__init__(inner)
            self._obs: Any = None

        def reset(self, **kwargs: Any) -> Any:
            obs, info = self.env.reset(**kwargs)
            self._obs = obs
            return obs, info

        def step(self, action: Any) -> Any:
            obs, reward, terminated, truncated, info = self.env.step(action)
            if fn is not None:
                info = dict(info)
                info["cost"] = checked_cost(fn(self._obs, action, obs), f"--cost function {name}")
            elif "cost" not in info:
                raise RlpickError(
                    f"{name} reports no cost (info['cost'] is missing) and no --cost was given",
                    hint=COST_HINT + ", ".join(bundled_tasks()),
                )
            else:
                info["cost"] = checked_cost(info["cost"], f"{name}'s info['cost']")
            self._obs = obs
            return obs, reward, terminated, truncated, info

    return CostFunction(env)


def bundled_tasks() -> tuple[str, ...]:
    from rlpick.safe.tasks import TASKS

    return tuple(TASKS)
