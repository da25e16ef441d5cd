"""The model-based planning backend of ``rlpick run``: PETS (Chua et al. 2018).

PETS has no policy network: each step it plans an action sequence by the cross-entropy
method through a probabilistic dynamics ensemble (trajectory sampling), acts on the first
action and replans. The ensemble is :mod:`rlpick.mbrl.ensemble`, the one MBPO (on the sb3
backend) uses too; the planner and the loop are :mod:`rlpick.mbrl.cem` and
:mod:`rlpick.mbrl.pets`.

* ``spec``: the run block's keys (planner, model, loop) and their checks;
* ``runner``: plan and run; ``render``: the terminal view; ``evaluate`` replans with a
  saved model (``rlpick eval RUN_DIR``).

This package holds declarations only; torch and gymnasium are imported when a run starts.
"""

from __future__ import annotations

from rlpick.backends.api import (
    BASELINE,
    EARLY_STOP,
    ENV_KWARGS,
    EVAL_EPISODES,
    EVAL_FREQ,
    HYPERPARAM,
    MODEL_REWARD,
    MODEL_TERMINATION,
    TIMESTEPS,
    Backend,
)
from rlpick.backends.mbrl.spec import check_spec

PANEL = "Model-based planning (pets)"

BACKEND = Backend(
    key="mbrl",
    title="rlpick's model-based planners (PETS: CEM through a dynamics ensemble)",
    target="a gymnasium env id with continuous actions (Pendulum-v1), module:Class or module:env-id",
    panel=PANEL,
    runner="rlpick.backends.mbrl.runner",
    renderer="rlpick.backends.mbrl.render",
    options=(
        TIMESTEPS,
        EVAL_FREQ,
        EVAL_EPISODES,
        EARLY_STOP,
        MODEL_REWARD,
        MODEL_TERMINATION,
        BASELINE,
        HYPERPARAM,
        ENV_KWARGS,
    ),
    examples={"*": "Pendulum-v1"},
    takes_env=True,
    check_spec=check_spec,
    packages=("torch", "gymnasium", "stable-baselines3"),
    evaluate="rlpick.backends.mbrl.runner:evaluate_run",
)
