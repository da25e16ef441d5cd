"""An SB3 run block's defaults and presets: hyperparameter names and values, without SB3."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from rlpick.backends.api import SpecProblem

if TYPE_CHECKING:
    from rlpick.catalog import RunSpec


def valid_names(algorithm_id: str) -> tuple[str, set[str]] | None:
    """(class name, accepted keys) for a catalog id; HER takes what any of its bases takes."""
    from rlpick.backends.sb3 import algorithms as algos
    from rlpick.backends.sb3.hyperparams import RUN_KEYS
    from rlpick.backends.sb3.signatures import SIGNATURES

    algorithm = algos.ALGORITHMS.get(algorithm_id)
    if algorithm is None:
        return None
    if algorithm.goal_relabelling:
        paths = [algos.ALGORITHMS[b].path for b in algos.HER_BASES]
        names = set().union(*(SIGNATURES[p] for p in paths)) - {"replay_buffer_class"}
        return "HER (on " + ", ".join(algos.HER_BASES) + ")", names | set(RUN_KEYS)
    names = set(SIGNATURES[algorithm.path]) | set(RUN_KEYS)
    if algorithm.safety is not None:
        from rlpick.backends.sb3.safe import SAFE_KEYS

        names |= set(SAFE_KEYS)
    if algorithm.model_based:
        from rlpick.backends.sb3.mbpo import MODEL_KEYS

        names |= set(MODEL_KEYS)
    return algorithm.class_name, names


def check_spec(algorithm_id: str, spec: RunSpec) -> list[SpecProblem]:
    from rlpick.backends.sb3.hyperparams import check_values

    found = valid_names(algorithm_id)
    if found is None:
        from rlpick.backends.sb3.algorithms import ALGORITHMS

        known = ", ".join(ALGORITHMS)
        return [
            SpecProblem("runner", f"the sb3 backend has no class for {algorithm_id!r} ({known})")
        ]
    class_name, names = found
    blocks = [("defaults", spec.defaults)]
    blocks += [(f"presets.{env}.values", preset.values) for env, preset in spec.presets.items()]
    problems = [
        SpecProblem(f"{where}.{key}", message)
        for where, values in blocks
        for key, message in check_values(values, names, class_name)
    ]
    from rlpick.backends.sb3.algorithms import ALGORITHMS

    if ALGORITHMS[algorithm_id].model_based:
        problems += _model_problems(blocks)
    return problems


def _model_problems(blocks: list[tuple[str, Any]]) -> list[SpecProblem]:
    """MBPO's model keys checked by value too, as a run would check them."""
    from rlpick.backends.sb3.mbpo import MODEL_KEYS, check_model_value
    from rlpick.errors import UsageError

    found = []
    for where, values in blocks:
        for key in MODEL_KEYS.keys() & values.keys():
            try:
                check_model_value(key, values[key], f"{where}.{key}")
            except UsageError as exc:
                found.append(SpecProblem(f"{where}.{key}", exc.message))
    return found
