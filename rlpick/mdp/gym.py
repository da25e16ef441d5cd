"""gymnasium envs with a tabular model (``env.unwrapped.P``) -> TabularMDP.

``P[s][a]`` is a list of ``(prob, next_state, reward, terminated)``. A terminated transition
ends the episode, so it must not bootstrap. States entered only by terminating transitions
(FrozenLake's holes and goal, CliffWalking's goal, Taxi's delivered states) become terminal:
absorbing with value 0. If some state is also entered without termination from a live state,
terminating transitions go to one extra absorbing state instead, which is exact in every case.

What is not in ``P`` is not in the model: the env's time limit (the solution is for the
untimed problem; the roll-out check runs with it) and anything ``step()`` does on its own
(Taxi's ``fickle_passenger``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rlpick.errors import RlpickError
from rlpick.mdp.model import GridInfo, TabularMDP, make_mdp

#: Action glyphs per env family (gymnasium's action numbering).
_FROZEN_LAKE_ACTIONS = ("left", "down", "right", "up")
_FROZEN_LAKE_ARROWS = ("←", "↓", "→", "↑")
_CLIFF_ACTIONS = ("up", "right", "down", "left")
_CLIFF_ARROWS = ("↑", "→", "↓", "←")
_TAXI_ACTIONS = ("south", "north", "east", "west", "pickup", "dropoff")


def has_tabular_model(env: Any) -> bool:
    P = getattr(env.unwrapped, "P", None)
    return isinstance(P, dict) and bool(P)


def from_env(env: Any, gamma: float, *, name: str | None = None) -> TabularMDP:
    """Convert a made env (any wrappers) whose unwrapped env has a tabular ``P``."""
    base = env.unwrapped
    spec_id = getattr(getattr(env, "spec", None), "id", None) or type(base).__name__
    name = name or spec_id
    if not has_tabular_model(env):
        raise RlpickError(
            f"{name} has no tabular model (env.unwrapped.P), so exact solvers cannot run on it",
            hint=f"see which algorithms learn from samples instead: rlpick recommend --env {name}",
        )
    table: dict[int, dict[int, list[tuple[float, int, float, bool]]]] = base.P
    n_states = len(table)
    n_actions = int(getattr(base.action_space, "n", 0)) or len(table[0])
    if sorted(table) != list(range(n_states)):
        raise RlpickError(f"{name}: env.unwrapped.P must be keyed by states 0..{n_states - 1}")

    # One flat pass over the dict; numpy does the rest.
    try:
        flat = [
            (a * n_states + s, p, nxt, r, done)
            for s in range(n_states)
            for a in range(n_actions)
            for (p, nxt, r, done) in table[s][a]
        ]
    except (KeyError, TypeError, ValueError) as exc:
        raise RlpickError(
            f"{name}: env.unwrapped.P is not in gymnasium's toy_text form "
            f"(P[s][a] = [(prob, next_state, reward, terminated), ...]): {exc}"
        ) from None
    arr = np.array(flat, dtype=np.float64).reshape(-1, 5)
    row_arr = arr[:, 0].astype(np.int64)
    prob_arr = arr[:, 1]
    col_arr = arr[:, 2].astype(np.int64)
    end_arr = (arr[:, 4] != 0) & (prob_arr > 0)
    expected = np.bincount(row_arr, weights=prob_arr * arr[:, 3], minlength=n_actions * n_states)
    R = expected.reshape(n_actions, n_states).T.copy()

    terminal = np.zeros(n_states, dtype=bool)
    terminal[col_arr[end_arr]] = True
    live_source = ~terminal[row_arr % n_states]
    leaks = live_source & ~end_arr & terminal[col_arr]
    time_limit = getattr(getattr(env, "spec", None), "max_episode_steps", None)
    notes = (
        [
            f"the env's time limit ({time_limit} steps) is not part of P: V is for the untimed problem"
        ]
        if time_limit
        else []
    )
    state_names = _state_names(base, n_states)
    if leaks.any():
        # Some terminal-looking state is also entered without termination: send every
        # terminating transition to one extra absorbing state instead.
        terminal = np.zeros(n_states + 1, dtype=bool)
        terminal[n_states] = True
        col_arr = np.where(end_arr, n_states, col_arr)
        row_arr = (row_arr // n_states) * (n_states + 1) + row_arr % n_states
        R = np.vstack([R, np.zeros((1, n_actions))])
        state_names = (*(state_names or map(str, range(n_states))), "end")
        n_states += 1
        notes.append("terminating transitions go to an extra absorbing state 'end'")
    if getattr(base, "fickle_passenger", False):
        notes.append(
            "fickle_passenger acts inside step(), not in P: the solution ignores it, and the "
            "roll-out will show the difference"
        )

    from scipy.sparse import csr_array

    P = csr_array(
        (prob_arr, (row_arr, col_arr)), shape=(n_actions * n_states, n_states), dtype=np.float64
    )
    P.sum_duplicates()
    start = np.zeros(n_states)
    distrib = getattr(base, "initial_state_distrib", None)
    if distrib is not None and len(distrib) == len(table):
        start[: len(distrib)] = np.asarray(distrib, dtype=np.float64)
        start /= start.sum()
    else:
        start[int(getattr(base, "s", 0) or 0)] = 1.0
    return make_mdp(
        P,
        R,
        gamma,
        terminal=terminal,
        start=start,
        name=name,
        state_names=state_names,
        action_names=_action_names(base, n_actions),
        grid=_grid(base, len(table)),
        notes=tuple(notes),
        time_limit=int(time_limit) if time_limit else None,
        where=name,
    )


def _state_names(base: Any, n_states: int) -> tuple[str, ...] | None:
    """Readable Taxi states: taxi row and column, passenger (R, G, Y, B or in taxi), destination."""
    if type(base).__name__ != "TaxiEnv" or n_states != 500 or not hasattr(base, "decode"):
        return None
    places = ("R", "G", "Y", "B", "taxi")
    names = []
    for s in range(n_states):
        row, col, passenger, dest = base.decode(s)
        names.append(f"({row},{col}) p:{places[passenger]} d:{places[dest]}")
    return tuple(names)


def _action_names(base: Any, n_actions: int) -> tuple[str, ...] | None:
    kind = type(base).__name__
    names = {
        "FrozenLakeEnv": _FROZEN_LAKE_ACTIONS,
        "CliffWalkingEnv": _CLIFF_ACTIONS,
        "TaxiEnv": _TAXI_ACTIONS,
    }.get(kind)
    return names if names is not None and len(names) == n_actions else None


def _grid(base: Any, n_states: int) -> GridInfo | None:
    """Where each state lies on the grid, for FrozenLake- and CliffWalking-like envs."""
    kind = type(base).__name__
    if kind == "FrozenLakeEnv":
        desc = np.asarray(base.desc).astype("U1")
        kinds = {"S": "start", "G": "goal", "H": "hole", "F": "free"}
        cells = tuple(kinds.get(c, "free") for c in desc.ravel())
        if len(cells) == n_states:
            return GridInfo(shape=desc.shape, cells=cells, arrows=_FROZEN_LAKE_ARROWS)
    if kind == "CliffWalkingEnv":
        shape = tuple(int(x) for x in base.shape)
        cliff = np.asarray(base._cliff).ravel()
        cells_list = ["cliff" if c else "free" for c in cliff]
        cells_list[int(base.start_state_index)] = "start"
        cells_list[int(np.ravel_multi_index((shape[0] - 1, shape[1] - 1), shape))] = "goal"
        if len(cells_list) == n_states:
            return GridInfo(
                shape=(shape[0], shape[1]), cells=tuple(cells_list), arrows=_CLIFF_ARROWS
            )
    return None
