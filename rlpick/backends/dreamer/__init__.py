"""The DreamerV3 backend of ``rlpick run``, through TorchRL's library classes.

DreamerV3 (Hafner et al. 2023) learns a recurrent world model with categorical latents and
trains an actor-critic on imagined latent trajectories. The modules and losses are
TorchRL's (``torchrl>=0.15``, the ``dreamer`` extra, which cannot share an env with the
``marl`` extra); rlpick's glue is :mod:`rlpick.dreamer`. State vectors and continuous
actions only: the encoder and decoder are MLPs, not the paper's CNNs.

* ``spec``: the run block's keys (model sizes, update schedule) and their checks;
* ``runner``: plan and run; ``render``: the terminal view; ``evaluate`` acts with a saved
  agent (``rlpick eval RUN_DIR``).

This package holds declarations only; torch and torchrl are imported when a run starts.
"""

from __future__ import annotations

from rlpick.backends.api import (
    EARLY_STOP,
    ENV_KWARGS,
    EVAL_EPISODES,
    EVAL_FREQ,
    HYPERPARAM,
    TIMESTEPS,
    Backend,
)
from rlpick.backends.dreamer.spec import check_spec

BACKEND = Backend(
    key="dreamer",
    title="DreamerV3 from TorchRL's library classes (world model + imagined actor-critic)",
    target="a gymnasium env id with vector observations and continuous actions (Pendulum-v1)",
    panel="World models (dreamerv3)",
    runner="rlpick.backends.dreamer.runner",
    renderer="rlpick.backends.dreamer.render",
    options=(TIMESTEPS, EVAL_FREQ, EVAL_EPISODES, EARLY_STOP, HYPERPARAM, ENV_KWARGS),
    examples={"*": "Pendulum-v1"},
    takes_env=True,
    check_spec=check_spec,
    packages=("torchrl", "tensordict", "torch", "gymnasium"),
    evaluate="rlpick.backends.dreamer.runner:evaluate_run",
)
