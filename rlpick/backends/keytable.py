"""A backend's flat table of run-block keys: defaults, checks, and settings in layers.

Light (no torch). A catalog run block's ``defaults`` and presets and ``-p key=value`` all
name keys of one table, so they read alike; ``layer`` applies one source of values and
records where each value came from. Used by the mbrl (PETS) and dreamer backends.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from rlpick.backends.api import SpecProblem
from rlpick.errors import UsageError
from rlpick.values import Check

if TYPE_CHECKING:
    from rlpick.backends.api import RunRequest
    from rlpick.catalog import RunPreset, RunSpec
    from rlpick.envs import EnvTarget


@dataclass(frozen=True)
class Key:
    """One run-block key: its default, its check and what it means."""

    default: Any
    check: Check


def int_check(help_text: str, ge: float = 1) -> Check:
    return Check("int", help_text, ge=ge)


def real_check(
    help_text: str, *, ge: float | None = None, gt: float | None = None, lt: float | None = None
) -> Check:
    return Check("real", help_text, ge=ge, gt=gt, lt=lt)


#: Budget keys a run block may set as well (they have their own flags).
BUDGET = {
    "timesteps": int_check("training budget in env steps"),
    "eval_freq": int_check("evaluate every N env steps"),
    "eval_episodes": int_check("episodes per evaluation"),
}


@dataclass(frozen=True)
class Layered:
    """Settings after every layer, each with the label of where its value came from; the
    budget keys taken out of ``params`` into the run's schedule."""

    params: dict[str, Any]
    sources: dict[str, str]
    preset_key: str | None
    preset: RunPreset | None
    budget: int
    eval_freq: int  # at most the budget
    eval_episodes: int

    def notes(
        self, target: EnvTarget, entry: str, threshold: float | None, early_stop: bool
    ) -> list[str]:
        """What a user should know about the settings: no preset, no reward threshold."""
        found = []
        if self.preset is None:
            found.append(f"no preset for {target.name} in {entry}: rlpick's defaults (untuned)")
        if early_stop and threshold is None:
            found.append(f"{target.name} has no reward threshold: training runs the whole budget")
        return found


@dataclass(frozen=True)
class KeyTable:
    """The keys of one algorithm (``name`` in messages) plus the budget keys."""

    name: str
    keys: Mapping[str, Key]
    budget: Mapping[str, Check]

    def defaults(self) -> dict[str, Any]:
        return {k: key.default for k, key in self.keys.items()}

    def check_of(self, name: str) -> Check | None:
        return self.keys[name].check if name in self.keys else self.budget.get(name)

    def known(self) -> str:
        return ", ".join(sorted({*self.keys, *self.budget}))

    def problems_in(self, values: Mapping[str, Any]) -> list[tuple[str, str]]:
        """(key, message) for each unknown key or bad value."""
        found = []
        for name, value in values.items():
            check = self.check_of(name)
            if check is None:
                found.append((name, f"unknown key for {self.name} (known: {self.known()})"))
                continue
            try:
                check.apply(value)
            except ValueError as exc:
                found.append((name, str(exc)))
        return found

    def spec_problems(self, spec: RunSpec) -> list[SpecProblem]:
        """Every problem in a run block's defaults and presets."""
        blocks = [("defaults", spec.defaults)]
        blocks += [(f"presets.{env}.values", p.values) for env, p in spec.presets.items()]
        return [
            SpecProblem(f"{where}.{key}", message)
            for where, values in blocks
            for key, message in self.problems_in(values)
        ]

    def layer(
        self,
        params: dict[str, Any],
        sources: dict[str, str],
        values: Mapping[str, Any],
        label: str,
    ) -> None:
        """Apply ``values`` (from ``label``) over ``params``; a bad one is a UsageError."""
        for key, value in values.items():
            check = self.check_of(key)
            if check is None:
                raise UsageError(
                    f"{label}: {key!r} is not a setting of {self.name}",
                    hint=f"known: {self.known()}",
                )
            try:
                params[key] = check.apply(value)
            except ValueError as exc:
                raise UsageError(f"{label}: {key} {exc}") from None
            sources[key] = label

    def layered(
        self,
        request: RunRequest,
        target: EnvTarget,
        *,
        entry: str,
        default_label: str,
        budget: int,
        eval_freq: int,
        eval_episodes: int,
    ) -> Layered:
        """rlpick's defaults (and ``budget`` timesteps) < the catalog ``entry``'s run.defaults
        < its preset for the env < ``--hyperparam`` < the budget flags. ``eval_freq`` (capped
        at the budget) and ``eval_episodes`` apply when no layer sets them."""
        params: dict[str, Any] = {**self.defaults(), "timesteps": budget}
        sources = dict.fromkeys(params, default_label)
        spec = request.spec
        keys = (target.env_id, target.name)
        preset_key = next((k for k in keys if k and k in spec.presets), None)
        preset = spec.presets[preset_key] if preset_key else None
        self.layer(params, sources, spec.defaults, f"{entry} run.defaults")
        if preset is not None:
            self.layer(params, sources, preset.values, f"preset {preset_key}")
        self.layer(params, sources, request.option("hyperparam") or {}, "--hyperparam")
        for key in self.budget:
            if request.option(key) is not None:
                params[key], sources[key] = request.option(key), f"--{key.replace('_', '-')}"
        total = int(params.pop("timesteps"))
        return Layered(
            params,
            sources,
            preset_key,
            preset,
            budget=total,
            eval_freq=min(int(params.pop("eval_freq", eval_freq)), total),
            eval_episodes=int(params.pop("eval_episodes", eval_episodes)),
        )


def settings_json(plan: Any) -> dict[str, Any]:
    """The result fields of a plan's settings: each value with its source, the preset, the
    evaluation schedule and the plan's notes (``plan`` has ``params``, ``sources``,
    ``preset_key``, ``preset``, ``eval_freq``, ``eval_episodes`` and ``notes``)."""
    preset = plan.preset
    return {
        "hyperparams": {k: {"value": v, "source": plan.sources[k]} for k, v in plan.params.items()},
        "preset": None
        if preset is None
        else {"env": plan.preset_key, "tuned": preset.tuned, "source": preset.source},
        "eval_freq": plan.eval_freq,
        "eval_episodes": plan.eval_episodes,
        "notes": list(plan.notes),
    }
