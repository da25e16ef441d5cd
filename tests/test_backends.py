"""Conformance of every registered backend: one set of checks run over the registry.

A new backend is picked up by these tests as soon as its registry line exists; its tiny
real run is declared in ``SMOKE`` (a backend without one fails ``test_every_backend_has_a_smoke_run``).
"""

from __future__ import annotations

import importlib.util
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from typer.testing import CliRunner

from rlpick.backends import BACKENDS, COMMANDS, all_backends, get
from rlpick.backends.api import Backend, Option
from rlpick.backends.envelope import SCHEMA
from rlpick.catalog import check_catalog, load_catalog
from rlpick.cli import app

REPO = Path(__file__).resolve().parents[1]
HEAVY = ("torch", "stable_baselines3", "sb3_contrib", "gymnasium", "ray", "matplotlib", "scipy")
KEYS = list(BACKENDS)

#: backend -> (ALGO TARGET [flags...]) of a run that takes a few seconds, or a pytest mark.
SMOKE: dict[str, list[str]] = {
    "exact": ["value_iteration", "FrozenLake-v1", "--episodes", "20", "--seed", "1"],
    "bandit": ["ucb1,thompson_sampling", "bernoulli:0.2,0.8", "--steps", "200", "--seeds", "4"],
    "tabular": ["q_learning,sarsa", "FrozenLake-v1", "--steps", "300", "--seeds", "4"],
    "sb3": ["ppo", "CartPole-v1", "-n", "256", "--eval-freq", "128", "--eval-episodes", "2"],
    "rllib": ["appo", "CartPole-v1", "--engine", "rllib", "--iterations", "1"],
    "tianshou": ["double_dqn", "CartPole-v1", "-n", "300", "--eval-freq", "150"],
    "imitation": ["bc", "CartPole-v1", "--expert", "random", "--demos", "2", "--epochs", "2"],
    "marl": [
        "mappo",
        "vmas:balance",
        "-n",
        "200",
        "--eval-episodes",
        "1",
        "--n-envs",
        "2",
        "--env-kwargs",
        "max_steps=10",
        "-p",
        "num_cells=[16]",
        "-p",
        "on_policy_collected_frames_per_batch=200",
        "-p",
        "on_policy_minibatch_size=100",
        "-p",
        "on_policy_n_minibatch_iters=1",
    ],
    "mbrl": [
        "pets",
        "Pendulum-v1",
        "-n",
        "60",
        "--eval-freq",
        "60",
        "--eval-episodes",
        "1",
        "--env-kwargs",
        "max_episode_steps=30",
        "-p",
        "random_steps=30",
        "-p",
        "population=40",
        "-p",
        "cem_elites=4",
        "-p",
        "iterations=2",
        "-p",
        "horizon=5",
        "-p",
        "particles=5",
        "-p",
        "model_max_epochs=2",
    ],
    "dreamer": [
        "dreamerv3",
        "Pendulum-v1",
        "-n",
        "60",
        "--eval-episodes",
        "1",
        "--env-kwargs",
        "max_episode_steps=30",
        "-p",
        "hidden=16",
        "-p",
        "rnn_hidden=8",
        "-p",
        "batch_size=2",
        "-p",
        "seq_len=8",
        "-p",
        "frames_per_batch=30",
        "-p",
        "updates_per_batch=1",
    ],
}
#: Backends whose smoke run needs an optional extra: backend -> the module that provides it
#: (a submodule when an older release of the package lacks it: torchrl<0.15 has no DreamerV3).
EXTRAS = {
    "rllib": "ray.rllib",
    "tianshou": "tianshou",
    "marl": "benchmarl",
    "dreamer": "torchrl.objectives.dreamer_v3",
}
SLOW = {"rllib"}  # starts Ray: ~30 s


def _backend_params() -> list[Any]:
    return [pytest.param(key, id=key) for key in KEYS]


def test_the_registry_imports_no_backend_and_every_backend_package_is_light() -> None:
    code = (
        "import sys, importlib\n"
        "import rlpick.backends as registry\n"
        "before = {m for m in sys.modules if m.startswith('rlpick.backends.')}\n"
        "for key in registry.BACKENDS: registry.get(key)\n"
        f"print(sorted(before), sorted(m for m in {HEAVY!r} if m in sys.modules))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    assert done.stdout.strip() == "[] []"


@pytest.mark.parametrize("key", _backend_params())
def test_a_backend_declares_itself_completely(key: str) -> None:
    backend = get(key)
    assert isinstance(backend, Backend) and backend.key == key
    assert backend.title and backend.target and backend.panel
    assert "*" in backend.examples and all(backend.examples.values())
    for module in (backend.runner, backend.renderer):
        assert module.startswith(f"rlpick.backends.{key}."), module
        assert importlib.util.find_spec(module) is not None, module
    names = [o.name for o in backend.options]
    assert len(names) == len(set(names)), f"{key}: an option is declared twice"


@pytest.mark.parametrize("key", _backend_params())
def test_options_are_typed_documented_and_their_defaults_pass_their_own_checks(key: str) -> None:
    for option in get(key).options:
        where = f"{key}.{option.name}"
        assert isinstance(option, Option), where
        assert re.fullmatch(r"[a-z][a-z0-9_]*", option.name), where
        assert option.kind in ("int", "real", "str", "bool", "assignments"), where
        assert option.help and option.help[0].isupper() and option.help.endswith("."), where
        bounded = any(b is not None for b in (option.ge, option.gt, option.le, option.lt))
        assert not bounded or option.kind in ("int", "real"), f"{where}: bounds on a non-number"
        assert not option.choices or option.kind == "str", f"{where}: choices on a non-str"
        if option.default is not None:
            assert option.convert(option.default) == option.default, where
        assert option.describe(), where


def test_an_option_shared_by_backends_has_one_kind() -> None:
    kinds: dict[str, set[str]] = {}
    for backend in all_backends():
        for option in backend.options:
            kinds.setdefault(option.name, set()).add(option.kind)
    assert {name: k for name, k in kinds.items() if len(k) > 1} == {}


def test_a_flag_belongs_to_one_option_name() -> None:
    """Two names with one flag would send the value to whichever Click registers last."""
    names: dict[str, set[str]] = {}
    for backend in all_backends():
        for option in backend.options:
            names.setdefault(option.flag, set()).add(option.name)
    assert {flag: n for flag, n in names.items() if len(n) > 1} == {}


def test_run_help_has_a_panel_per_backend_with_its_flags() -> None:
    result = CliRunner().invoke(app, ["run", "--help"], env={"COLUMNS": "200"})
    assert result.exit_code == 0
    first: dict[str, str] = {}  # an option shared by backends shows in the first one's panel
    for backend in all_backends():
        for option in backend.options:
            first.setdefault(option.name, backend.key)
    for backend in all_backends():
        if any(first[option.name] == backend.key for option in backend.options):
            assert backend.panel in result.stdout
        for option in backend.options:
            assert option.flag in result.stdout, option.flag


@pytest.mark.parametrize("key", _backend_params())
def test_every_catalog_run_block_passes_check_spec(key: str) -> None:
    backend = get(key)
    assert backend.check_spec is not None, f"{key} has no check_spec"
    checked = 0
    for algorithm in load_catalog().algorithms:
        for spec in algorithm.run:
            if spec.runner == key:
                assert backend.check_spec(algorithm.id, spec) == [], algorithm.id
                checked += 1
    assert checked > 0, f"no catalog entry runs on {key}"


def test_registry_commands_are_the_ones_the_backends_declare() -> None:
    declared: dict[str, set[str]] = {}
    for backend in all_backends():
        for command in backend.commands:
            declared.setdefault(command.group or command.name, set()).add(backend.key)
            assert command.load() is not None
    assert {name: set(keys) for name, keys in COMMANDS.items()} == declared


def test_every_backend_has_a_smoke_run() -> None:
    assert set(SMOKE) == set(BACKENDS)


def test_the_published_schema_is_the_envelope_schema() -> None:
    published = json.loads((REPO / "docs" / "result.schema.json").read_text(encoding="utf-8"))
    assert published == SCHEMA
    jsonschema.Draft202012Validator.check_schema(SCHEMA)


def _installed(module: str) -> bool:
    """Whether ``module`` can be found; its parent packages are imported only when the
    top-level one is installed (``ray.rllib`` needs ``import ray`` to be looked up)."""
    if importlib.util.find_spec(module.partition(".")[0]) is None:
        return False
    try:
        return importlib.util.find_spec(module) is not None
    except ImportError:
        return False


def _smoke_params() -> list[Any]:
    params = []
    for key in KEYS:
        marks = [pytest.mark.slow] if key in SLOW else []
        params.append(pytest.param(key, id=key, marks=marks))
    return params


@pytest.mark.parametrize("key", _smoke_params())
def test_a_tiny_run_succeeds_and_its_json_and_result_file_fit_the_schema(
    key: str, tmp_path: Path
) -> None:
    extra = EXTRAS.get(key)
    if extra is not None and not _installed(extra):
        pytest.skip(f"the {key} backend's optional extra ({extra}) is not installed")
    result = CliRunner().invoke(app, ["run", *SMOKE[key], "-f", str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    jsonschema.validate(data, SCHEMA)
    assert data["runner"] == key and data["status"] in ("completed", "stopped_early")
    run_dir = Path(data["run_dir"])
    saved = json.loads((run_dir / "result.json").read_text(encoding="utf-8"))
    jsonschema.validate(saved, SCHEMA)
    assert {k: saved[k] for k in ("runner", "algorithm", "seed")} == {
        k: data[k] for k in ("runner", "algorithm", "seed")
    }
    listed = [f.rstrip("/") for f in data["files"]]
    assert "result.json" in listed
    assert all((run_dir / name).exists() for name in listed), listed


# -- the three typos of issue 12 fail `rlpick catalog validate` ------------------------------
@pytest.mark.parametrize(
    ("entry", "old", "new", "where"),
    [
        ("ucb1", "      c: 2.0", "      cc: 2.0", "run[0].defaults.cc"),
        ("ppo", "gae_lambda: 0.8", "gae_lambdaa: 0.8", "presets.CartPole-v1.values.gae_lambdaa"),
        (
            "ppo",
            "learning_rate: {schedule: linear",
            "learning_rate: {schedule: linaer",
            "presets.CartPole-v1.values.learning_rate",
        ),
        (
            "mbpo",
            "rollout_schedule: [1, 1, 1, 1]",
            "rollout_schedule: [1, 1, 1]",
            "presets.Pendulum-v1.values.rollout_schedule",
        ),
    ],
    ids=["ucb1-cc", "ppo-gae_lambdaa", "schedule-linaer", "mbpo-schedule"],
)
def test_a_typo_in_a_run_block_fails_validation(
    tmp_path: Path, entry: str, old: str, new: str, where: str
) -> None:
    root = tmp_path / "catalog"
    shutil.copytree(REPO / "catalog", root)
    path = root / "algorithms" / f"{entry}.yaml"
    text = path.read_text(encoding="utf-8")
    assert text.count(old) == 1
    path.write_text(text.replace(old, new), encoding="utf-8")
    catalog, problems = check_catalog(root)
    assert catalog is None
    assert [(p.file.name, p.location.endswith(where)) for p in problems] == [
        (f"{entry}.yaml", True)
    ]
    result = CliRunner().invoke(app, ["catalog", "validate", str(root)])
    assert result.exit_code == 1 and where in result.stdout


def test_the_options_page_is_written_from_the_declarations() -> None:
    from rlpick.backends.docs import page

    written = (REPO / "docs" / "options.md").read_text(encoding="utf-8")
    assert written == page(), "rewrite it with python -m rlpick.backends.docs"
    for backend in all_backends():
        for option in backend.options:
            assert f"`{option.flag}`" in written, option.flag
