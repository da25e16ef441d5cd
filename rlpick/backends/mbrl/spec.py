"""The keys a PETS run block (and ``-p``) may set, their defaults, and their checks.

Light: no torch. One flat table, so a catalog preset and ``-p horizon=25`` read alike. The
model keys are named as MBPO's (``ensemble_size``, ``elites``, ``model_hidden``, ...), so the
shared ensemble is configured the same way on both backends.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from rlpick.backends.api import SpecProblem
from rlpick.backends.keytable import BUDGET, Key, KeyTable
from rlpick.backends.keytable import int_check as _int
from rlpick.backends.keytable import real_check as _real

if TYPE_CHECKING:
    from rlpick.catalog import RunSpec

PETS_DEFAULT = (
    "rlpick default (tuned on Pendulum-v1; rlpick.mbrl.cem.CEMConfig compares the paper's)"
)


#: Every key with its default: rlpick.mbrl's PETS defaults, tuned on Pendulum-v1 for a
#: planning step of some 25 ms on one CPU core (benchmarks/mbrl_pets_probe.py; the
#: docstring of rlpick.mbrl.cem.CEMConfig compares them with the paper's).
KEYS: dict[str, Key] = {
    # the dynamics ensemble (rlpick.mbrl.ensemble.EnsembleConfig; rlpick.mbrl.pets.PETS_ENSEMBLE)
    "ensemble_size": Key(5, _int("members of the dynamics ensemble")),
    "elites": Key(5, _int("members used for planning: the best on held-out data")),
    "model_hidden": Key(32, _int("units per hidden layer of each member")),
    "model_layers": Key(2, _int("hidden layers of each member")),
    "model_lr": Key(1.0e-3, _real("learning rate of the dynamics ensemble", gt=0)),
    "model_max_epochs": Key(
        0,
        _int("most training epochs per refit; 0: until model_patience epochs bring no gain", ge=0),
    ),
    "model_patience": Key(
        20, _int("epochs without a gain in held-out likelihood that end a refit")
    ),
    # the planner (rlpick.mbrl.cem.CEMConfig)
    "horizon": Key(25, _int("planning horizon in steps")),
    "population": Key(100, _int("action sequences sampled per CEM iteration")),
    "cem_elites": Key(10, _int("best sequences that refit the sampling distribution")),
    "iterations": Key(3, _int("CEM iterations per step")),
    "alpha": Key(0.1, _real("weight of the previous distribution in each CEM update", ge=0, lt=1)),
    "particles": Key(5, _int("TS-inf particles per action sequence, each bound to one member")),
    # the loop (rlpick.mbrl.pets.PetsConfig)
    "random_steps": Key(200, _int("random-action steps before the first model fit")),
    "train_every": Key(
        0, _int("env steps between model refits; 0: at the end of every episode (PETS)", ge=0)
    ),
}
TABLE = KeyTable("pets", KEYS, BUDGET)


def check_spec(algorithm_id: str, spec: RunSpec) -> list[SpecProblem]:
    if algorithm_id != "pets":
        return [SpecProblem("runner", f"the mbrl backend runs pets only, not {algorithm_id!r}")]
    return TABLE.spec_problems(spec)
