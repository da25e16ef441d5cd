"""CEM through the trajectory-sampling code path PETS uses, on a known linear-quadratic problem."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from rlpick.mbrl.cem import CEMConfig, CEMPlanner, optimise, trajectory_returns  # noqa: E402
from rlpick.mbrl.known import never_done  # noqa: E402

HORIZON = 5  # short enough that the ranking sees the first action (CEM is noisy in 10-D)
ACTION_COST = 0.1


class Integrator:
    """The exact model s' = s + a as a one-member 'ensemble' (deterministic)."""

    elites = (0,)

    def sample_grouped(
        self, obs: Any, act: Any, *, members: Any, generator: Any
    ) -> tuple[Any, None]:
        return obs + act, None


def quadratic_reward(obs: Any, act: Any, next_obs: Any) -> Any:
    return -(obs[:, 0] ** 2 + ACTION_COST * act[:, 0] ** 2)


def lqr_gains(horizon: int) -> list[float]:
    """Finite-horizon LQR for s' = s + a, cost sum_t s_t^2 + 0.1 a_t^2: a_t = -g_t s_t.

    With P_H = 0: min_a 0.1 a^2 + P (s + a)^2 = s^2 * 0.1 P / (0.1 + P) at a = -P/(0.1+P) s,
    so P_t = 1 + 0.1 P_{t+1} / (0.1 + P_{t+1}) and g_t = P_{t+1} / (0.1 + P_{t+1}).
    """
    p, gains = 0.0, []
    for _ in range(horizon):
        gains.append(p / (ACTION_COST + p))
        p = 1 + ACTION_COST * p / (ACTION_COST + p)
    return gains[::-1]


def objective(obs: float, generator: Any) -> Any:
    return lambda actions: trajectory_returns(
        Integrator(),
        np.array([obs]),
        actions,
        particles=1,
        propagation="ts_inf",
        reward_fn=quadratic_reward,
        done_fn=never_done,
        generator=generator,
    )


CONFIG = CEMConfig(horizon=HORIZON, population=400, elites=40, iterations=8, particles=1)


@pytest.mark.parametrize("s0", [0.8, -0.5, 0.3])
def test_cem_finds_the_lqr_first_action(s0: float) -> None:
    torch.set_num_threads(1)
    generator = torch.Generator().manual_seed(0)
    planner = CEMPlanner(CONFIG, np.array([-1.0]), np.array([1.0]), generator=generator)
    action = planner.plan(objective(s0, generator))
    gains = lqr_gains(HORIZON)
    assert gains[0] == pytest.approx(0.916, abs=0.001)  # the hand-derived fixed point
    assert action.shape == (1,)
    assert action[0] == pytest.approx(-gains[0] * s0, abs=0.01)


def test_mpc_with_warm_starts_tracks_the_lqr_trajectory() -> None:
    generator = torch.Generator().manual_seed(1)
    planner = CEMPlanner(CONFIG, np.array([-1.0]), np.array([1.0]), generator=generator)
    s, s_lqr = 0.9, 0.9
    gain = lqr_gains(HORIZON)[0]  # receding horizon: always the first gain
    cost = cost_lqr = 0.0
    for _ in range(8):
        a = float(planner.plan(objective(s, generator))[0])
        cost += s**2 + ACTION_COST * a**2
        s += a
        a_lqr = -gain * s_lqr
        cost_lqr += s_lqr**2 + ACTION_COST * a_lqr**2
        s_lqr += a_lqr
    assert abs(s - s_lqr) < 0.03
    assert cost == pytest.approx(cost_lqr, rel=0.02)


def test_actions_stay_within_bounds_and_nan_is_never_chosen() -> None:
    generator = torch.Generator().manual_seed(2)
    low, high = torch.tensor([-0.2]), torch.tensor([0.2])
    seen: list[Any] = []

    def returns(actions: Any) -> Any:
        seen.append(actions)
        value = -(actions[:, :, 0] - 1.0).pow(2).sum(1)  # the optimum, 1.0, is out of bounds
        value[actions[:, 0, 0] > 0.15] = torch.nan
        return value

    mean = optimise(returns, torch.zeros(5, 1), low, high, CONFIG, generator)
    assert all(((a >= -0.2) & (a <= 0.2)).all() for a in seen)
    assert 0.1 < float(mean[0, 0]) <= 0.15  # pushed towards 1.0, but never into the NaNs
    assert float(mean[1:, 0].min()) > 0.18


def test_ts_inf_keeps_particles_on_their_members() -> None:
    """With two members that disagree, TS-inf averages two whole trajectories: one per member."""

    class TwoMembers:
        elites = (0, 1)

        def sample_grouped(self, obs: Any, act: Any, *, members: Any, generator: Any) -> Any:
            drift = torch.where(members == 0, 1.0, -1.0).reshape(-1, 1, 1)
            return obs + drift, obs[..., 0] * 0 + 1.0

    def reward(obs: Any, act: Any, next_obs: Any) -> Any:
        return next_obs[:, 0] ** 2

    actions = torch.zeros(3, 4, 1)
    kwargs: dict[str, Any] = {"reward_fn": reward, "done_fn": never_done}
    ts_inf = trajectory_returns(
        TwoMembers(),
        np.zeros(1),
        actions,
        particles=2,
        propagation="ts_inf",
        generator=torch.Generator().manual_seed(0),
        **kwargs,
    )
    # Each particle drifts steadily: 1 + 4 + 9 + 16 = 30 for both.
    assert ts_inf.tolist() == [30.0, 30.0, 30.0]
    ts_1 = trajectory_returns(
        TwoMembers(),
        np.zeros(1),
        actions,
        particles=2,
        propagation="ts_1",
        generator=torch.Generator().manual_seed(0),
        **kwargs,
    )
    assert (ts_1 < 30.0).all()  # switching members cancels the drift somewhere
    learned = trajectory_returns(
        TwoMembers(),
        np.zeros(1),
        actions,
        particles=2,
        propagation="ts_inf",
        reward_fn=None,
        done_fn=never_done,
        generator=torch.Generator().manual_seed(0),
    )
    assert learned.tolist() == [4.0, 4.0, 4.0]  # the model's own reward, 1 per step


def test_termination_zeroes_later_rewards() -> None:
    def done(obs: Any, act: Any, next_obs: Any) -> Any:
        return next_obs[:, 0] >= 2.0

    actions = torch.ones(1, 5, 1)  # s = 1, 2 (terminates), 3, 4, 5
    returns = trajectory_returns(
        Integrator(),
        np.zeros(1),
        actions,
        particles=1,
        propagation="ts_inf",
        reward_fn=lambda o, a, n: torch.ones(len(o)),
        done_fn=done,
        generator=torch.Generator().manual_seed(0),
    )
    assert returns.tolist() == [2.0]  # the terminating step still pays; later ones do not
