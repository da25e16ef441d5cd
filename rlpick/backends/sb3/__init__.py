"""The Stable-Baselines3 backend of ``rlpick run``, in parts a reader can take one at a time.

* ``algorithms``: which SB3 / sb3-contrib class runs each catalog id, and on which spaces;
* ``hyperparams``: the layered configuration (SB3 default < catalog default < env preset
  < ``--hyperparam``) with the source of every value, and its conversion into SB3 objects;
* ``envs``: env creation, the custom-env checker, the action-space check, VecNormalize;
* ``training``: the callbacks (progress, periodic evaluation, early stop);
* ``report``: the run folder's files, ``result.json`` and ``learning_curve.png``;
* ``safe``: the constrained algorithms' part of a run (cost limit, multiplier, costs);
* ``mbpo``: MBPO's part of a run (SAC on real and imagined data from a dynamics ensemble);
* ``runner``: plan and train; ``render``: the terminal view; ``commands``: ``rlpick eval``.

This package (the declarations below), ``algorithms`` and ``hyperparams`` import no SB3,
torch or gymnasium; everything heavy is imported inside functions.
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
    Command,
    Option,
)
from rlpick.backends.comparison import COMPARE_OPTIONS
from rlpick.backends.sb3.spec import check_spec

PANEL = "Stable-Baselines3 (ppo, sac, dqn, ...)"
SAFE_PANEL = "Safe RL on SB3 (ppo_lagrangian, pid_lagrangian, trpo_lagrangian)"

BACKEND = Backend(
    key="sb3",
    title="Stable-Baselines3 / sb3-contrib",
    target="a gymnasium env id (CartPole-v1), module:Class or module:env-id",
    panel=PANEL,
    runner="rlpick.backends.sb3.runner",
    renderer="rlpick.backends.sb3.render",
    options=(
        TIMESTEPS,
        Option("n_envs", "int", "Parallel envs.", ge=1),
        Option(
            "vec_env",
            "str",
            "How the envs run: dummy (in turn) or subproc (in processes).",
            choices=("dummy", "subproc"),
        ),
        Option(
            "device", "str", "Torch device: auto, cpu or cuda.", choices=("auto", "cpu", "cuda")
        ),
        EVAL_FREQ,
        EVAL_EPISODES,
        EARLY_STOP,
        Option("base", "str", "HER: the off-policy algorithm under it (sac, td3, dqn, ...)."),
        Option(
            "cost_limit",
            "real",
            "Safe RL: budget on the expected episode cost.",
            panel=SAFE_PANEL,
            default_text="the task's suggested limit",
            ge=0,
        ),
        Option(
            "cost",
            "str",
            "Safe RL: module:function giving each step's cost (obs, action, next_obs) -> "
            "cost >= 0, for envs without info['cost'].",
            panel=SAFE_PANEL,
        ),
        BASELINE,
        MODEL_REWARD,
        MODEL_TERMINATION,
        HYPERPARAM,
        ENV_KWARGS,
        *COMPARE_OPTIONS,
    ),
    examples={"discrete": "CartPole-v1", "*": "Pendulum-v1"},
    takes_env=True,
    members="rlpick.backends.sb3.members",
    check_spec=check_spec,
    commands=(Command("eval", "rlpick.backends.sb3.commands:eval_run"),),
    packages=("stable-baselines3", "sb3-contrib", "gymnasium", "torch"),
    policy_loader="rlpick.backends.sb3.policy:load_policy",
)
