"""The vectorised Beta sampler behind Thompson sampling, against scipy's distributions."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy import stats

from rlpick.bandits.algorithms import Tally, ThompsonSampling
from rlpick.bandits.problems import parse_problem
from rlpick.bandits.sampling import BetaSampler, _Uniforms

SHAPES = [
    (1, 1),
    (1, 5),
    (5, 1),
    (2, 3),
    (1, 7),
    (2, 30),
    (30, 2),
    (1.5, 1.0),
    (10, 10),
    (300, 5000),
    (400, 3600),
    (9.0e4, 5.0e3),
    (1, 50_000),
    (2, 1.0e5),
]


def _check_beta(x: np.ndarray, a: float, b: float) -> None:
    n = x.size
    assert stats.kstest(x, stats.beta(a, b).cdf).pvalue > 1e-3
    mean, var = stats.beta(a, b).stats()
    assert x.mean() == pytest.approx(mean, abs=5 * np.sqrt(var / n))
    assert x.var() == pytest.approx(var, rel=0.03)


@pytest.mark.parametrize(("a", "b"), SHAPES)
def test_draws_follow_the_beta_distribution(a: float, b: float) -> None:
    n = 100_000
    sampler = BetaSampler(np.full((n, 1), a), np.full((n, 1), b))
    x = sampler.sample(np.random.default_rng(11)).ravel().astype(float)
    assert x.min() > 0 and x.max() < 1
    _check_beta(x, a, b)


@pytest.mark.parametrize(("a", "b"), [(1, 5), (2, 3), (300, 5000)])
def test_the_check_would_catch_a_slightly_wrong_sampler(a: float, b: float) -> None:
    # the same draws fail against a Beta 3% off in one shape: the test above has power
    n = 100_000
    x = BetaSampler(np.full((n, 1), a), np.full((n, 1), b)).sample(np.random.default_rng(11))
    assert stats.kstest(x.ravel(), stats.beta(a * 1.03, b).cdf).pvalue < 1e-3


@pytest.mark.parametrize(("a", "b"), [(1, 5), (2, 3), (1, 50_000), (9.0e4, 5.0e3)])
def test_redrawn_candidates_follow_the_beta_distribution_too(a: float, b: float) -> None:
    # Every element through the redraw path (two candidates, then four) alone.
    n = 100_000
    sampler = BetaSampler(np.full((n, 1), a), np.full((n, 1), b))
    rng = np.random.default_rng(4)
    rest = np.arange(n)
    rounds = 0
    while rest.size:
        rest = sampler._redraw(rng, rest, 2 if rounds == 0 else 4)
        rounds += 1
    assert rounds >= 2  # some rejected both candidates
    logit = sampler.sign * sampler._v.astype(float) + sampler.shift  # ln(X / (1 - X))
    x = 1 / (1 + np.exp(-logit))
    _check_beta(x, a, b)


def test_uniforms_lie_inside_the_unit_interval_and_are_uniform() -> None:
    logit, log_u = _Uniforms(50_000).take(np.random.default_rng(2), 50_000)
    u1 = 1 / (1 + np.exp(-logit.astype(float)))
    assert stats.kstest(u1, "uniform").pvalue > 1e-3
    assert np.isfinite(logit).all() and np.isfinite(log_u).all()
    # ln(4 u1^2 u2) - 2 ln u1 = ln(4 u2), u2 uniform on (0, 1)
    u2 = np.exp(log_u.astype(float) - 2 * np.log(u1)) / 4
    assert stats.kstest(u2, "uniform").pvalue > 1e-3
    assert stats.pearsonr(u1, u2).pvalue > 1e-3


def test_same_generator_state_same_draws() -> None:
    shapes = np.full((50, 4), 3.0), np.full((50, 4), 8.0)
    one, two = BetaSampler(*shapes), BetaSampler(*shapes)
    for _ in range(3):
        assert np.array_equal(
            one.sample(np.random.default_rng(9)), two.sample(np.random.default_rng(9))
        )


def test_uniforms_are_seeded_from_the_callers_generator() -> None:
    # the raw bits come from SFC64 seeded from the caller's generator: same state, same
    # uniforms; another state, others; a new caller generator reseeds
    def draw(seed: int) -> tuple[np.ndarray, np.ndarray]:
        return _Uniforms(1000).take(np.random.default_rng(seed), 1000)

    one, two = draw(5), draw(5)
    assert all(np.array_equal(x, y) for x, y in zip(one, two, strict=True))
    assert not np.array_equal(one[0], draw(6)[0])
    uniforms = _Uniforms(1000)
    first = uniforms.take(np.random.default_rng(5), 500)[0].copy()
    again = uniforms.take(np.random.default_rng(5), 500)[0]
    assert np.array_equal(first, again)


def test_steps_drawn_from_one_chunk_of_uniforms_are_independent_draws() -> None:
    # the first candidates of several steps come from one chunk of uniforms: every step's
    # draws follow the Beta distribution and are uncorrelated with the previous step's
    n, a, b = 10_000, 3.0, 7.0
    sampler = BetaSampler(np.full((n, 1), a), np.full((n, 1), b))
    assert sampler._uniforms.size == 4 * n  # four steps a chunk
    rng = np.random.default_rng(8)
    steps = [sampler.sample(rng).ravel().astype(float) for _ in range(8)]
    for x in steps:
        assert stats.kstest(x, stats.beta(a, b).cdf).pvalue > 1e-3
    _check_beta(np.concatenate(steps), a, b)
    for x, y in itertools.pairwise(steps):
        assert stats.pearsonr(x, y).pvalue > 1e-3
        assert not np.array_equal(x, y)


def test_same_seed_same_arms_over_many_steps() -> None:
    # chunked uniforms and redraws: a run is a function of the generator's seed
    def arms(seed: int) -> list[list[int]]:
        rng = np.random.default_rng(seed)
        sampler = BetaSampler(np.ones((300, 5)), np.ones((300, 5)))
        chosen = []
        for _ in range(60):  # past the first chunk of uniforms (26 steps)
            pulled = sampler.choose(rng)
            sampler.add(pulled, (rng.random(300) < 0.3 + 0.1 * pulled).astype(float))
            chosen.append(pulled.tolist())
        return chosen

    assert arms(3) == arms(3)
    assert arms(3) != arms(4)


def test_choose_is_the_argmax_of_the_draws() -> None:
    rng = np.random.default_rng(0)
    sampler = BetaSampler(1 + rng.integers(0, 20, (500, 7)), 1 + rng.integers(0, 20, (500, 7)))
    arms = sampler.choose(rng)
    assert np.array_equal(arms, sampler._x.T.argmax(axis=1))  # the logits of the draws
    ties = np.array([[0.5, 0.5, 0.2], [0.1, 0.9, 0.9], [0.3, 0.3, 0.3]], dtype=np.float32)
    tied = BetaSampler(np.ones((3, 3)), np.ones((3, 3)))
    assert tied._argmax(np.ascontiguousarray(ties.T)).tolist() == [0, 1, 0]


def test_updates_move_only_the_counted_shape() -> None:
    sampler = BetaSampler(np.ones((3, 2)), np.ones((3, 2)))
    arms = np.array([0, 1, 0])
    sampler.add(arms, np.array([1.0, 0.0, 1.0]))
    sampler.add(arms, np.array([1.0, 1.0, 0.0]))
    a, b = sampler.shapes
    assert a.tolist() == [[3, 1], [1, 2], [2, 1]]
    assert b.tolist() == [[1, 1], [1, 2], [2, 1]]
    fresh = BetaSampler(a, b)  # the constants are those of the current shapes
    for name in ("beta", "gamma_beta", "c", "alpha", "sign", "shift"):
        assert np.array_equal(getattr(sampler, name), getattr(fresh, name)), name
    a, b = a.T.ravel().astype(float), b.T.ravel().astype(float)  # the sampler's order
    lo, alpha = np.minimum(a, b), a + b
    ratio = np.divide(alpha - 2, 2 * a * b - alpha, out=np.ones_like(a), where=lo > 1)
    beta = np.sqrt(ratio)
    assert np.allclose(sampler.beta, beta)
    assert np.allclose(sampler.gamma_beta, lo * beta + 1)


def test_shapes_below_one_are_refused() -> None:
    with pytest.raises(ValueError):
        BetaSampler(np.full((2, 2), 0.5), np.ones((2, 2)))


@pytest.mark.parametrize("prior", [1.0, 0.5])
def test_thompson_sampling_posterior_with_fast_and_fallback_samplers(prior: float) -> None:
    # Jeffreys' prior (0.5) takes numpy's path; uniform (1) the fast one. Same posterior.
    seeds = 100_000
    tally = Tally(seeds, 2)
    agent = ThompsonSampling(alpha=prior, beta=prior).start(
        parse_problem("bernoulli:0.5,0.5"), tally, 10, np.random.default_rng(3)
    )
    assert (agent.fast is None) == (prior < 1)  # type: ignore[attr-defined]
    for arm, reward in [(0, 1.0), (0, 0.0), (1, 1.0), (1, 1.0), (1, 0.0)]:
        arms, rewards = np.full(seeds, arm), np.full(seeds, reward)
        tally.add(tally.offsets + arms, rewards)
        agent.learn(arms, rewards)
    share = float((agent.choose(6) == 0).mean())
    x = stats.beta(prior + 1, prior + 1).rvs(400_000, random_state=1)
    y = stats.beta(prior + 2, prior + 1).rvs(400_000, random_state=2)
    assert share == pytest.approx((x > y).mean(), abs=0.006)


def test_runs_too_long_for_float32_counts_fall_back_to_numpy() -> None:
    tally = Tally(2, 2)
    problem = parse_problem("bernoulli:0.5,0.5")
    rng = np.random.default_rng(0)
    assert ThompsonSampling().start(problem, tally, 10**6, rng).fast is not None  # type: ignore[attr-defined]
    assert ThompsonSampling().start(problem, tally, 2**24, rng).fast is None  # type: ignore[attr-defined]
