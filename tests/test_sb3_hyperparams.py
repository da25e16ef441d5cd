"""Hyperparameters as layered data: precedence, sources, checks, conversion, and the catalog's own
run blocks validated against the real SB3 classes."""

from __future__ import annotations

import pytest

from rlpick.backends.sb3 import algorithms as algos
from rlpick.backends.sb3.hyperparams import (
    CATALOG_DEFAULT,
    CLI,
    SB3_DEFAULT,
    Layer,
    constructor_defaults,
    normalize_kwargs,
    resolve,
    split_keys,
    to_sb3,
)
from rlpick.backends.sb3.mbpo import MODEL_KEYS
from rlpick.backends.sb3.safe import split_layers
from rlpick.catalog import load_catalog
from rlpick.errors import RlpickError, UsageError
from rlpick.safe.multipliers import make_multiplier


def _ppo():
    return algos.load_class(algos.get("ppo"))


def test_precedence_sb3_default_then_catalog_then_preset_then_cli():
    layers = [
        Layer(CATALOG_DEFAULT, {"n_steps": 64, "gamma": 0.95, "n_epochs": 5}, "defaults"),
        Layer("preset CartPole-v1 (tuned)", {"gamma": 0.98, "n_epochs": 20}, "preset"),
        Layer(CLI, {"n_epochs": 3}, "--hyperparam", user=True),
    ]
    config = resolve(_ppo(), layers, class_name="PPO")
    assert (config["n_steps"], config.source("n_steps")) == (64, CATALOG_DEFAULT)
    assert (config["gamma"], config.source("gamma")) == (0.98, "preset CartPole-v1 (tuned)")
    assert (config["n_epochs"], config.source("n_epochs")) == (3, CLI)
    assert (config["vf_coef"], config.source("vf_coef")) == (0.5, SB3_DEFAULT)
    assert "vf_coef" not in config.chosen() and config.chosen()["n_epochs"] == 3


def test_sb3_defaults_come_from_the_class_signature():
    defaults = constructor_defaults(_ppo())
    assert defaults["learning_rate"] == 3e-4 and defaults["n_steps"] == 2048
    assert not {"env", "seed", "device", "policy", "verbose"} & set(defaults)


def test_misspelled_cli_key_is_a_usage_error_with_suggestion_and_the_valid_list():
    with pytest.raises(UsageError) as err:
        resolve(
            _ppo(), [Layer(CLI, {"learning_rat": 0.1}, "--hyperparam", user=True)], class_name="PPO"
        )
    assert "did you mean 'learning_rate'" in err.value.message
    assert err.value.hint is not None and "n_epochs" in err.value.hint


def test_unknown_key_in_the_catalog_is_blamed_on_the_file():
    layer = Layer(CATALOG_DEFAULT, {"nsteps": 5}, "catalog/algorithms/ppo.yaml run.defaults")
    with pytest.raises(RlpickError) as err:
        resolve(_ppo(), [layer], class_name="PPO")
    assert not isinstance(err.value, UsageError)
    assert "catalog/algorithms/ppo.yaml" in err.value.message and "'n_steps'" in err.value.message


def test_fixed_keys_cannot_be_overridden():
    dqn = algos.load_class(algos.get("dqn"))
    fixed = {"replay_buffer_class": "HerReplayBuffer"}
    config = resolve(dqn, [], class_name="DQN", fixed=fixed)
    assert config.source("replay_buffer_class") == "rlpick"
    with pytest.raises(UsageError, match="set by rlpick"):
        resolve(
            dqn,
            [Layer(CLI, {"replay_buffer_class": "ReplayBuffer"}, "--hyperparam", user=True)],
            class_name="DQN",
            fixed=fixed,
        )


@pytest.mark.parametrize(
    ("values", "message"),
    [
        ({"n_timesteps": 0}, "at least 1"),
        ({"n_envs": 2.5}, "whole number"),
        ({"n_timesteps": "1.0e5"}, "read as text"),
        ({"learning_rate": {"schedule": "cosine", "start": 1}}, "schedule must look like"),
        ({"learning_rate": {"schedule": "linear", "start": "fast"}}, "must be a number"),
        ({"policy_kwargs": {"activation_fn": "sigmoidish"}}, "activation_fn must be one of"),
        ({"policy_kwargs": [64, 64]}, "must be a mapping"),
        ({"normalize": {"norm_obs": True, "clip": 5}}, "unknown options"),
        ({"normalize": "yes"}, "true, false or a mapping"),
        ({"train_freq": [1, "epoch"]}, "train_freq must be"),
        ({"policy": 3}, "policy name"),
    ],
)
def test_malformed_values_are_usage_errors(values, message):
    with pytest.raises(UsageError, match=message):
        resolve(
            _ppo() if "train_freq" not in values else algos.load_class(algos.get("sac")),
            [Layer(CLI, values, "--hyperparam", user=True)],
            class_name="X",
        )


def test_action_noise_must_be_a_typed_mapping():
    sac = algos.load_class(algos.get("sac"))
    with pytest.raises(UsageError, match="action_noise"):
        resolve(
            sac, [Layer(CLI, {"action_noise": {"type": "pink"}}, "-p", user=True)], class_name="SAC"
        )


def test_structured_values_become_sb3_objects():
    import numpy as np
    import torch
    from stable_baselines3.common.noise import NormalActionNoise

    td3 = algos.load_class(algos.get("td3"))
    values = {
        "learning_rate": {"schedule": "linear", "start": 1.0e-3},
        "action_noise": {"type": "normal", "sigma": 0.1},
        "train_freq": [1, "episode"],
        "policy_kwargs": {
            "net_arch": [8, 8],
            "activation_fn": "tanh",
            "optimizer_class": "rmsprop",
        },
    }
    kwargs = to_sb3(resolve(td3, [Layer(CLI, values, "-p", user=True)], class_name="TD3"), (2,))
    assert kwargs["learning_rate"](1.0) == pytest.approx(1e-3)
    assert kwargs["learning_rate"](0.5) == pytest.approx(5e-4)
    assert kwargs["learning_rate"](0.0) == pytest.approx(0.0)
    assert isinstance(kwargs["action_noise"], NormalActionNoise)
    assert np.allclose(kwargs["action_noise"]._sigma, [0.1, 0.1])
    assert kwargs["train_freq"] == (1, "episode")
    assert kwargs["policy_kwargs"]["activation_fn"] is torch.nn.Tanh
    assert kwargs["policy_kwargs"]["optimizer_class"] is torch.optim.RMSprop


def test_normalize_copies_gamma_from_the_agent_and_is_off_by_default():
    ppo = _ppo()
    assert normalize_kwargs(resolve(ppo, [], class_name="PPO")) is None
    on = resolve(
        ppo, [Layer(CLI, {"normalize": True, "gamma": 0.9}, "-p", user=True)], class_name="PPO"
    )
    assert normalize_kwargs(on) == {"gamma": 0.9}
    obs_only = resolve(
        ppo, [Layer(CLI, {"normalize": {"norm_reward": False}}, "-p", user=True)], class_name="PPO"
    )
    assert normalize_kwargs(obs_only) == {"norm_reward": False, "gamma": 0.99}


# -- the catalog's run blocks, checked against the classes that will receive them ------------
def _sb3_specs():
    catalog = load_catalog()
    for algorithm in catalog.algorithms:
        spec = algorithm.run_spec("sb3")
        if spec is not None:
            yield algorithm, spec


SB3_SPECS = [pytest.param(a, s, id=a.id) for a, s in _sb3_specs()]


def test_every_runnable_sb3_id_has_a_class_and_the_catalog_names_all_of_them():
    in_catalog = {a.id for a, _ in _sb3_specs()}
    assert in_catalog == set(algos.ALGORITHMS)


@pytest.mark.parametrize(("algorithm", "spec"), SB3_SPECS)
def test_catalog_defaults_and_presets_are_valid_for_the_class(algorithm, spec):
    entry = algos.get(algorithm.id)
    bases = [algos.ALGORITHMS[b] for b in algos.HER_BASES] if entry.goal_relabelling else [entry]
    assert "n_timesteps" in spec.defaults, "every entry gives a default budget"
    for runs_on in bases:
        cls = algos.load_class(runs_on)
        fixed = {"replay_buffer_class": "HerReplayBuffer"} if entry.goal_relabelling else None
        defaults = Layer(CATALOG_DEFAULT, spec.defaults, f"{algorithm.id} defaults")
        for env, preset in spec.presets.items():
            assert preset.source.strip(), f"{algorithm.id} preset {env} needs a source"
            layer = Layer(f"preset {env}", preset.values, f"{algorithm.id} presets.{env}")
            layers, safe_values = split_layers([defaults, layer])
            layers, model_values = split_keys(layers, MODEL_KEYS)
            assert not model_values or entry.model_based, "model keys only in mbpo"
            if entry.safety is not None:  # the multiplier's settings, checked by their rule
                make_multiplier(entry.safety, {k: v for k, (v, _) in safe_values.items()})
            else:
                assert not safe_values, "safety keys only in the constrained entries"
            config = resolve(cls, layers, class_name=runs_on.class_name, fixed=fixed)
            shape = (1,) if runs_on.supports(algos.CONTINUOUS) else None
            to_sb3(config, shape)
            assert config["n_timesteps"] >= 1000


def test_presets_cover_the_classic_control_envs_they_can_run():
    catalog = load_catalog()
    ppo = catalog.get("ppo").run_spec("sb3")
    assert {
        "CartPole-v1",
        "Acrobot-v1",
        "MountainCar-v0",
        "MountainCarContinuous-v0",
        "Pendulum-v1",
        "LunarLander-v3",
    } <= set(ppo.presets)
    assert ppo.presets["CartPole-v1"].tuned and "Zoo" in ppo.presets["CartPole-v1"].source
    assert catalog.get("crossq").run_spec("sb3").presets["Pendulum-v1"].tuned is False


def test_the_signature_table_matches_the_installed_classes() -> None:
    """backends/sb3/signatures.py lets the catalog be checked without SB3; it must be true."""
    from rlpick.backends.sb3.hyperparams import constructor_defaults
    from rlpick.backends.sb3.signatures import SIGNATURES

    installed = {
        a.path: tuple(sorted(constructor_defaults(algos.load_class(a))))
        for a in algos.ALGORITHMS.values()
        if not a.goal_relabelling
    }
    assert installed == SIGNATURES, "regenerate with python -m rlpick.backends.sb3.signatures"
