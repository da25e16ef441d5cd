"""The exact solvers: known answers, agreement between methods, brute force, stated bounds."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rlpick.errors import RlpickError, UsageError
from rlpick.mdp import (
    backward_induction,
    evaluate_finite,
    evaluate_policy,
    gauss_seidel_value_iteration,
    linear_programming,
    make_mdp,
    modified_policy_iteration,
    policy_iteration,
    value_iteration,
)
from rlpick.mdp.generate import random_dense, random_sparse, two_state_example
from rlpick.mdp.model import TabularMDP, sparse_from_dense

#: V* of pymdptoolbox's two-state example at gamma 0.9 (R's MDPtoolbox mdp_LP prints
#: 42.44186 36.04651); by hand: V = (I - 0.9 P_pi)^-1 R_pi with pi = (1, 0).
TWO_STATE_V = np.array([42.44186046511628, 36.04651162790698])


def chain() -> TabularMDP:
    """Three states, hand-solvable. Action 0 moves right (reward 0 from s0, 10 from s1 into the
    terminal s2); action 1 stays (reward 1 in s0, 0.5 in s1). At gamma 0.9:
    V(s1) = max(10, 0.5/0.1 = 5) = 10 by moving; V(s0) = max(0.9*10 = 9, 1/0.1 = 10) = 10 by staying.
    """
    P = np.zeros((2, 3, 3))
    P[0, 0, 1] = P[0, 1, 2] = P[0, 2, 2] = 1.0
    P[1, 0, 0] = P[1, 1, 1] = P[1, 2, 2] = 1.0
    R = np.array([[0.0, 1.0], [10.0, 0.5], [0.0, 0.0]])
    return make_mdp(P, R, 0.9, terminal=[False, False, True], name="chain")


def exact_V(mdp: TabularMDP) -> np.ndarray:
    """V* by brute force over every deterministic policy (tiny models only)."""
    best = None
    for combo in itertools.product(range(mdp.n_actions), repeat=mdp.n_states):
        V = evaluate_policy(mdp, np.array(combo))
        best = V if best is None else np.maximum(best, V)
    assert best is not None
    return best


SOLVERS = [
    value_iteration,
    gauss_seidel_value_iteration,
    policy_iteration,
    modified_policy_iteration,
    linear_programming,
]


@pytest.mark.parametrize("solver", SOLVERS, ids=lambda f: f.__name__)
def test_two_state_known_answer(solver) -> None:  # type: ignore[no-untyped-def]
    sol = solver(two_state_example())
    assert sol.policy.tolist() == [1, 0]
    assert np.allclose(sol.V, TWO_STATE_V, atol=1e-5)
    assert np.all(np.abs(sol.V - TWO_STATE_V) <= sol.bound + 1e-9)


@pytest.mark.parametrize("solver", SOLVERS, ids=lambda f: f.__name__)
def test_three_state_chain_by_hand(solver) -> None:  # type: ignore[no-untyped-def]
    sol = solver(chain())
    assert np.allclose(sol.V, [10.0, 10.0, 0.0], atol=1e-5)
    assert sol.policy[:2].tolist() == [1, 0]


def test_value_iteration_follows_the_span_rule_and_corrects_the_last_iterate() -> None:
    # pymdptoolbox's docs: 26 iterations at epsilon 0.01, V = (40.05, 33.65), the raw
    # iterate, 2.4 away from V*. The same rule here gives the same count, and values
    # within epsilon/2 of V*.
    sol = value_iteration(two_state_example(), epsilon=0.01)
    assert sol.iterations == 26
    assert sol.converged
    assert np.max(np.abs(sol.V - TWO_STATE_V)) <= 0.005
    assert sol.bound <= 0.005
    assert sol.policy_bound <= 0.01


def test_policy_value_matches_a_direct_linear_solve() -> None:
    mdp = two_state_example()
    pi = np.array([1, 0])
    P_pi = mdp.P[pi, np.arange(2)]
    direct = np.linalg.solve(np.eye(2) - 0.9 * P_pi, mdp.R[np.arange(2), pi])
    assert np.allclose(evaluate_policy(mdp, pi), direct, atol=1e-12)
    assert np.allclose(direct, TWO_STATE_V)
    stochastic = np.array([[0.0, 1.0], [1.0, 0.0]])
    assert np.allclose(evaluate_policy(mdp, stochastic), direct, atol=1e-12)
    mixed = np.array([[0.5, 0.5], [0.5, 0.5]])
    P_mix = 0.5 * (mdp.P[0] + mdp.P[1])
    want = np.linalg.solve(np.eye(2) - 0.9 * P_mix, mdp.R.mean(axis=1))
    assert np.allclose(evaluate_policy(mdp, mixed), want, atol=1e-12)


def _agree(mdp: TabularMDP, epsilon: float = 1e-8) -> None:
    ref = policy_iteration(mdp)
    V_star = ref.V
    for sol in (
        value_iteration(mdp, epsilon=epsilon),
        modified_policy_iteration(mdp, epsilon=epsilon, m=5),
        linear_programming(mdp),
    ):
        assert sol.converged, sol.algorithm
        assert np.max(np.abs(sol.V - V_star)) <= max(sol.bound, 1e-7) + 1e-9, sol.algorithm
        # The policies may break ties differently; their values must be optimal.
        V_pi = evaluate_policy(mdp, sol.policy)
        assert np.max(V_star - V_pi) <= max(sol.policy_bound, 1e-7) + 1e-9, sol.algorithm
    V_pi = evaluate_policy(mdp, ref.policy)
    assert np.allclose(V_pi, V_star, atol=1e-9)


def test_solvers_agree_on_random_dense_and_sparse_models() -> None:
    rng = np.random.default_rng(7)
    _agree(random_dense(60, 3, rng, gamma=0.95))
    _agree(random_sparse(400, 4, 5, rng, gamma=0.99))


def test_dense_and_sparse_forms_give_the_same_answer() -> None:
    dense = random_dense(40, 3, np.random.default_rng(3), gamma=0.9)
    sparse = make_mdp(sparse_from_dense(dense.P), dense.R, 0.9)
    a, b = value_iteration(dense), value_iteration(sparse)
    assert a.iterations == b.iterations
    assert np.allclose(a.V, b.V, atol=1e-12)
    assert np.array_equal(a.policy, b.policy)


def test_large_sparse_policy_iteration_goes_iterative_and_stays_exact() -> None:
    # Above 3000 states the evaluation is GMRES (no dense S x S), still exact to 1e-9.
    mdp = random_sparse(4000, 2, 4, np.random.default_rng(11), gamma=0.95)
    pi = policy_iteration(mdp)
    vi = value_iteration(mdp, epsilon=1e-9)
    assert pi.converged and np.max(np.abs(pi.V - vi.V)) <= 1e-8


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n_states=st.integers(1, 7),
    n_actions=st.integers(1, 3),
    gamma=st.floats(0.0, 0.97),
    successors=st.integers(1, 3),
    sparse=st.booleans(),
)
def test_solvers_agree_on_generated_models(
    seed: int, n_states: int, n_actions: int, gamma: float, successors: int, sparse: bool
) -> None:
    rng = np.random.default_rng(seed)
    if sparse:
        mdp = random_sparse(n_states, n_actions, min(successors, n_states), rng, gamma)
    else:
        mdp = random_dense(n_states, n_actions, rng, gamma)
    _agree(mdp)
    if n_actions**n_states <= 300:
        assert np.allclose(policy_iteration(mdp).V, exact_V(mdp), atol=1e-8)


def _brute_force_finite(mdp: TabularMDP, horizon: int, gamma: float) -> np.ndarray:
    """max over every time-dependent deterministic policy of its T-step return, per state."""
    S, A = mdp.n_states, mdp.n_actions
    best = np.full(S, -np.inf)
    for flat in itertools.product(range(A), repeat=S * horizon):
        policies = np.array(flat).reshape(horizon, S)
        best = np.maximum(best, evaluate_finite(mdp, policies, gamma=gamma))
    return best


@pytest.mark.parametrize("seed", range(4))
def test_backward_induction_matches_brute_force(seed: int) -> None:
    rng = np.random.default_rng(seed)
    mdp = random_dense(2 + seed % 2, 2, rng, gamma=0.9)
    for horizon, gamma in ((1, 1.0), (3, 1.0), (3, 0.8)):
        sol = backward_induction(mdp, horizon, gamma=gamma)
        assert sol.V.shape == (horizon + 1, mdp.n_states)
        assert sol.policy.shape == (horizon, mdp.n_states)
        assert np.allclose(sol.V[horizon], 0.0)
        assert np.allclose(sol.V[0], _brute_force_finite(mdp, horizon, gamma), atol=1e-12)
        assert np.allclose(evaluate_finite(mdp, sol.policy, gamma=gamma), sol.V[0], atol=1e-12)


def test_backward_induction_by_hand_is_time_dependent() -> None:
    sol = backward_induction(chain(), 2, gamma=1.0)
    # Two steps to go: s0 moves (0 + 10), s1 stays then exits (0.5 + 10). One step: s0 stays.
    assert np.allclose(sol.V[0], [10.0, 10.5, 0.0])
    assert np.allclose(sol.V[1], [1.0, 10.0, 0.0])
    assert sol.policy[0, :2].tolist() == [0, 1]
    assert sol.policy[1, :2].tolist() == [1, 0]


def test_gamma_zero_is_the_myopic_policy() -> None:
    mdp = two_state_example().with_gamma(0.0)
    for solver in SOLVERS:
        sol = solver(mdp)
        assert np.allclose(sol.V, mdp.R.max(axis=1))
        assert sol.policy.tolist() == mdp.R.argmax(axis=1).tolist()


def test_gamma_one_without_a_horizon_is_refused() -> None:
    mdp = two_state_example().with_gamma(1.0)
    for solver in SOLVERS:
        with pytest.raises(UsageError, match="horizon"):
            solver(mdp)
    assert backward_induction(mdp, 5).converged


@pytest.mark.parametrize("gamma", [-0.1, 1.5, float("nan")])
def test_a_gamma_outside_0_1_is_refused_by_every_solver(gamma: float) -> None:
    mdp = two_state_example()
    for solver in SOLVERS:
        with pytest.raises(UsageError, match=r"gamma must be in \[0, 1\]"):
            solver(mdp, gamma=gamma)
    with pytest.raises(UsageError, match=r"gamma must be in \[0, 1\]"):
        backward_induction(mdp, 5, gamma=gamma)


def test_iteration_cap_is_reported_not_hidden() -> None:
    sol = value_iteration(two_state_example(), epsilon=1e-12, max_iter=3)
    assert sol.iterations == 3 and not sol.converged
    # The bound still holds at the cap.
    assert np.all(np.abs(sol.V - TWO_STATE_V) <= sol.bound + 1e-9)


def test_bad_solver_arguments() -> None:
    mdp = two_state_example()
    with pytest.raises(UsageError, match="epsilon"):
        value_iteration(mdp, epsilon=0)
    with pytest.raises(UsageError, match="m "):
        modified_policy_iteration(mdp, m=-1)
    with pytest.raises(UsageError, match="horizon"):
        backward_induction(mdp, 0)
    with pytest.raises(RlpickError, match="policy"):
        evaluate_policy(mdp, np.array([0, 5]))
    with pytest.raises(RlpickError, match="stochastic"):
        evaluate_policy(mdp, np.array([[0.5, 0.6], [1.0, 0.0]]))


def test_terminal_states_do_not_bootstrap() -> None:
    # s0 -> s1 with reward 1; s1 is terminal even though the file says it pays 100 forever.
    P = np.zeros((1, 2, 2))
    P[0, 0, 1] = 1.0
    P[0, 1, 1] = 1.0
    R = np.array([[1.0], [100.0]])
    mdp = make_mdp(P, R, 0.9, terminal=[False, True])
    assert np.allclose(value_iteration(mdp).V, [1.0, 0.0], atol=1e-6)
