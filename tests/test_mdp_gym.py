"""gymnasium's tabular envs: the conversion, and the solved policy rolled out in the real env."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

from rlpick import envs
from rlpick.errors import RlpickError
from rlpick.mdp import policy_iteration, value_iteration
from rlpick.mdp.gym import from_env
from rlpick.mdp.rollout import rollout


def make(name: str, **kwargs: object) -> gymnasium.Env:  # type: ignore[type-arg]
    return envs.make(envs.resolve(name), dict(kwargs))


def check_rollout(name: str, episodes: int = 1000, **kwargs: object) -> tuple[float, float]:
    env = make(name, **kwargs)
    mdp = from_env(env, 0.99)
    sol = value_iteration(mdp)
    r = rollout(env, mdp, sol.policy, episodes=episodes, seed=0)
    env.close()
    se = r.std / np.sqrt(r.episodes)
    assert abs(r.mean - r.predicted) <= 3.5 * se + 1e-9, (name, r)
    return r.mean, r.predicted


@pytest.mark.parametrize(
    ("name", "kwargs", "expected"),
    [
        ("FrozenLake-v1", {}, 0.74),  # gymnasium: "optimum = 0.74" within 100 steps
        ("FrozenLake-v1", {"map_name": "8x8"}, None),
        ("FrozenLake-v1", {"is_slippery": False}, 1.0),
        ("Taxi", {}, None),
        ("CliffWalking-v1", {}, -13.0),
    ],
    ids=["frozenlake4x4", "frozenlake8x8", "frozenlake-not-slippery", "taxi", "cliffwalking"],
)
def test_rollout_agrees_with_the_model(
    name: str, kwargs: dict[str, object], expected: float | None
) -> None:
    _mean, predicted = check_rollout(name, **kwargs)
    if expected is not None:
        assert predicted == pytest.approx(expected, abs=0.01)


def test_frozenlake_conversion() -> None:
    env = make("FrozenLake-v1")
    mdp = from_env(env, 0.99)
    assert (mdp.n_states, mdp.n_actions) == (16, 4)
    assert mdp.time_limit == 100
    # Holes and the goal are terminal; everything else lives.
    assert np.flatnonzero(mdp.terminal).tolist() == [5, 7, 11, 12, 15]
    # Slippery: from state 0, "down" goes down, left (wall: stay) or right, 1/3 each.
    row = mdp.P[mdp.n_states * 1 + 0].toarray().ravel()
    assert np.allclose(row[[0, 1, 4]], [1 / 3, 1 / 3, 1 / 3])
    # Only the move into the goal pays: R(14, right) = 1/3.
    assert mdp.R[14, 2] == pytest.approx(1 / 3)
    assert mdp.grid is not None and mdp.grid.cells[5] == "hole" and mdp.grid.cells[15] == "goal"
    assert any("time limit" in n for n in mdp.notes)


def test_cliffwalking_cliff_sends_back_without_terminating() -> None:
    mdp = from_env(make("CliffWalking-v1"), 0.99)
    start = 36
    right = 1
    row = mdp.P[right * mdp.n_states + start].toarray().ravel()
    assert row[start] == 1.0 and mdp.R[start, right] == -100.0
    assert np.flatnonzero(mdp.terminal).tolist() == [47]
    assert mdp.time_limit is None
    assert mdp.grid is not None and mdp.grid.cells[37] == "cliff"


def test_taxi_delivered_states_go_through_an_end_state() -> None:
    env = make("Taxi")
    assert env.spec is not None and env.spec.id.startswith("Taxi-v")
    mdp = from_env(env, 0.99)
    # Delivered states are also entered without termination (from other delivered states),
    # so terminating drop-offs go to one extra absorbing state.
    assert mdp.n_states == 501 and mdp.state_names is not None and mdp.state_names[-1] == "end"
    assert mdp.state_names[0] == "(0,0) p:R d:R"  # the decoded names, then 'end'
    assert mdp.terminal.tolist().count(True) == 1 and mdp.terminal[500]
    assert mdp.R.max() == pytest.approx(20.0)
    sol = policy_iteration(mdp)
    assert sol.converged


class _LeakyEnv:
    """Two states: state 1 is entered by a terminating and by a non-terminating transition."""

    def __init__(self) -> None:
        self.unwrapped = self
        self.spec = None
        self.action_space = gymnasium.spaces.Discrete(2)
        self.P = {
            0: {0: [(1.0, 1, 1.0, True)], 1: [(1.0, 1, 0.0, False)]},
            1: {0: [(1.0, 1, 0.0, False)], 1: [(1.0, 0, 0.0, False)]},
        }


def test_an_end_state_without_decoded_names_is_numbered() -> None:
    mdp = from_env(_LeakyEnv(), 0.9)
    assert mdp.state_names == ("0", "1", "end")
    assert mdp.terminal.tolist() == [False, False, True]
    assert mdp.P[0 * 3 + 0].toarray().ravel().tolist() == [0.0, 0.0, 1.0]


def test_env_kwargs_reach_the_env() -> None:
    mdp = from_env(make("FrozenLake-v1", map_name="8x8", is_slippery=False), 0.9)
    assert mdp.n_states == 64 and mdp.nnz == 64 * 4


def test_env_without_a_tabular_model_is_a_clear_error() -> None:
    env = make("CartPole-v1")
    with pytest.raises(RlpickError, match="no tabular model") as err:
        from_env(env, 0.99)
    assert "rlpick recommend --env CartPole-v1" in (err.value.hint or "")
