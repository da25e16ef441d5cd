"""The keys a DreamerV3 run block (and ``-p``) may set, their defaults, and their checks.

Light: no torch. The keys are the fields of :class:`rlpick.dreamer.agent.DreamerConfig`.
The defaults are far smaller than the paper's (its smallest model has 12M parameters) so
that an update takes about a third of a second on one CPU core; they are the settings of
the feasibility runs on Pendulum-v1 (48 updates of 16 x 16 replayed steps per 200 env
steps, learning rate 1e-4 after 100 warm-up updates), not tuned.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from rlpick.backends.api import SpecProblem
from rlpick.backends.keytable import BUDGET, Key, KeyTable, int_check, real_check

if TYPE_CHECKING:
    from rlpick.catalog import RunSpec

DREAMER_DEFAULT = (
    "rlpick default (DreamerV3 paper where sizes do not matter, smaller models for a CPU)"
)

KEYS: dict[str, Key] = {
    # the model sizes
    "hidden": Key(64, int_check("units of every MLP layer (encoder, heads, actor, critic)")),
    "rnn_hidden": Key(32, int_check("size of the deterministic belief (the GRU state)")),
    "categoricals": Key(4, int_check("categorical variables of the stochastic latent")),
    "classes": Key(4, int_check("classes of each categorical variable")),
    # the optimizer and the actor-critic
    "lr": Key(1.0e-4, real_check("learning rate of all three optimizers", gt=0)),
    "lr_warmup": Key(100, int_check("updates of linear learning-rate warm-up", ge=0)),
    "horizon": Key(15, int_check("imagination horizon of the actor-critic (paper: 15)")),
    "gamma": Key(
        1.0, real_check("discount of imagined returns (the continue head also discounts)", gt=0)
    ),
    "lmbda": Key(0.95, real_check("lambda of the TD(lambda) imagined returns (paper: 0.95)", ge=0)),
    "slow_critic_tau": Key(
        0.02, real_check("soft-update rate of the slow critic (paper: 0.02)", gt=0)
    ),
    # the loop
    "batch_size": Key(16, int_check("replayed sequences per update")),
    "seq_len": Key(16, int_check("steps per replayed sequence")),
    "frames_per_batch": Key(200, int_check("env steps collected between rounds of updates")),
    "updates_per_batch": Key(48, int_check("updates after each collected batch")),
    "buffer_size": Key(100_000, int_check("transitions the replay buffer keeps")),
}
TABLE = KeyTable("dreamerv3", KEYS, BUDGET)


def check_spec(algorithm_id: str, spec: RunSpec) -> list[SpecProblem]:
    if algorithm_id != "dreamerv3":
        return [
            SpecProblem("runner", f"the dreamer backend runs dreamerv3 only, not {algorithm_id!r}")
        ]
    return TABLE.spec_problems(spec)
