"""Fast vectorised Beta sampling for Thompson sampling: Cheng's algorithm on float32 arrays.

Thompson sampling draws one Beta(a, b) sample per seed and arm at every step and pulls the
arm with the largest; that is almost all of its time. Drawing each sample as a ratio of two
gammas costs two rejection samplers per value. Cheng's algorithm BA (1978) draws Beta(a, b)
directly, by rejection from a log-logistic hat, with two uniforms u1, u2 per candidate:

    V = beta ln(u1 / (1 - u1)),   W = a e^V,
    accept if  alpha ln(alpha / (b + W)) + gamma V - ln 4 >= ln(u1^2 u2),
    and then X = W / (b + W),

where alpha = a + b, beta = sqrt((alpha - 2) / (2ab - alpha)) for min(a, b) > 1 (1 when
min(a, b) = 1, where this formula gives 1 too or 0/0) and gamma = a + 1/beta. It accepts
68% to 100% of candidates (75% at Beta(1, 5), 88% for large shapes). As in Cheng's
algorithm BB, ``a`` in these formulas is the smaller shape; for a > b the sample is
b / (b + W), which keeps the cancellation in the test small when the shapes are large.

Everything runs on whole float32 arrays, in a numerically stable form of the same test:
with L = ln(u1 / (1 - u1)), V = beta L and y = (a / alpha) expm1(V), b + W = alpha (1 + y),
so the test is ``gamma beta L - alpha log1p(y) >= ln(4 u1^2 u2)``. L and ln(4 u1^2 u2) do
not depend on the shapes, so they are made in chunks of 40,000 candidates (the first
candidates of several steps at once: they are independent of each other and of the
shapes, so making them early changes no distribution) from raw 64-bit words: each 32-bit
half-word gives a float32 uniform on a grid of 2^-23 (strictly inside (0, 1)), about half
the cost of ``Generator.random(dtype=float32)``. What is left per
candidate is eight array operations. The sample is kept as its logit, ln(X / (1 - X)) =
ln(W / b) = V + ln(a / b) (and -V + ln(b / a) with the shapes swapped back): two more
operations, and it orders the samples as X does.

Rejected candidates (10 to 25%) are drawn again, two candidates each and the first
accepted kept, then four each for the few that rejected both, until none is left; so every
value has the Beta distribution exactly, up to float32 resolution.

The uniforms come from an SFC64 generator seeded from the caller's generator (four 63-bit
words from it, through numpy's SeedSequence) the first time the caller's generator is seen:
its raw words cost about 20% less than PCG64's here (2.0 against 2.4 ns a word), and the
same caller state still gives the same draws.

The arm each seed pulls is the argmax of its samples. Arrays are laid out (arms, seeds), so
that the max over arms is an elementwise maximum of rows (numpy's argmax along a short
last axis costs a loop per seed).

Shapes must be >= 1 (a Beta prior with alpha, beta >= 1; the caller falls back to numpy
otherwise) and are held in float32, exact while they stay below 2^24. The per-element
constants are recomputed only where a shape changed: one arm per seed per step.
"""

from __future__ import annotations

import numpy as np

_SHIFT = np.uint32(9)
_ONE = np.float32(1.0)
_FOUR = np.float32(4.0)
#: candidates made at a time (at least one step's worth)
_CHUNK = 40_000
#: most rounds of redraws before giving up (each round accepts >= 68% of candidates)
_MAX_ROUNDS = 40


class _Uniforms:
    """Per candidate: L = ln(u1 / (1 - u1)) and q = ln(4 u1^2 u2), u1 and u2 uniform.

    Made ``size`` at a time from the generator's raw output and handed out in slices.
    Each 32-bit half-word gives 23 random mantissa bits of a float32 in [s, 2s) (s = 1 for
    u1, 4 for 4 u2); subtracting s (1 - 2^-24) leaves (k + 1/2) s 2^-23, k = 0 .. 2^23 - 1,
    exactly: uniform on a grid, strictly inside (0, s).
    """

    def __init__(self, size: int) -> None:
        self.size = size
        self.rng: np.random.Generator | None = None
        self.bits: np.random.SFC64 | None = None
        self.logit = np.empty(0, dtype=np.float32)
        self.log_u = np.empty(0, dtype=np.float32)
        self.pos = 0

    def take(self, rng: np.random.Generator, count: int) -> tuple[np.ndarray, np.ndarray]:
        if rng is not self.rng or self.pos + count > self.logit.size:
            self._refill(rng, max(self.size, count))
        end = self.pos + count
        taken = self.logit[self.pos : end], self.log_u[self.pos : end]
        self.pos = end
        return taken

    def _refill(self, rng: np.random.Generator, size: int) -> None:
        if rng is not self.rng or self.bits is None:
            # SFC64 gives a raw word in about 20% less time than PCG64; it is seeded from
            # the caller's generator, so the same generator state gives the same draws.
            self.bits = np.random.SFC64(rng.integers(0, 2**63, size=4))
        half = self.bits.random_raw(size).view(np.uint32)
        np.right_shift(half, _SHIFT, out=half)
        u = half.view(np.float32)
        u1, u2 = u[:size], u[size:]
        np.bitwise_or(half[:size], _ONE.view(np.uint32), out=half[:size])
        np.bitwise_or(half[size:], _FOUR.view(np.uint32), out=half[size:])
        u1 -= np.float32(1.0 - 2.0**-24)
        u2 -= np.float32(4.0 * (1.0 - 2.0**-24))  # now 4 u2
        if self.logit.size != size:
            self.logit = np.empty(size, dtype=np.float32)
        logit = self.logit
        np.subtract(1.0, u1, out=logit)
        np.divide(u1, logit, out=logit)
        np.log(logit, out=logit)
        u2 *= u1
        u2 *= u1
        np.log(u2, out=u2)
        self.log_u = u2
        self.rng = rng
        self.pos = 0


def _test(
    logit: np.ndarray,
    log_u: np.ndarray,
    beta: np.ndarray,
    gamma_beta: np.ndarray,
    c: np.ndarray,
    alpha: np.ndarray,
    v: np.ndarray,
    tmp: np.ndarray,
    rejected: np.ndarray,
) -> None:
    """Cheng's test on one candidate per element: writes V and whether it is rejected.

    Overwrites ``logit``. The constants broadcast against the rest.
    """
    np.multiply(logit, beta, out=v)
    np.expm1(v, out=tmp)
    tmp *= c  # y = (a / alpha) (e^V - 1)
    np.log1p(tmp, out=tmp)
    tmp *= alpha
    logit *= gamma_beta  # gamma V
    logit -= tmp
    np.less(logit, log_u, out=rejected)


class BetaSampler:
    """Shapes (a, b), given as arrays of shape (seeds, arms); draws Beta(a, b) samples and
    the arm with the largest sample for every seed."""

    def __init__(self, a: np.ndarray, b: np.ndarray) -> None:
        if a.ndim != 2 or a.shape != b.shape:
            raise ValueError("BetaSampler needs shapes of shape (seeds, arms)")
        if a.min() < 1 or b.min() < 1:
            raise ValueError("BetaSampler needs shapes >= 1")
        self.seeds, self.arms = a.shape
        self.n = n = a.size
        self._ab = np.array([a.T, b.T], dtype=np.float32, order="C")  # (2, arms, seeds)
        self._a = self._ab[0].reshape(-1)
        self._b = self._ab[1].reshape(-1)
        self._seed = np.arange(self.seeds)
        # Cheng's constants per element, for the smaller shape lo: beta, gamma beta, c = lo
        # / alpha and alpha; and ln(X / (1 - X)) = sign V + ln(a / b), sign = 1 for a <= b
        # else -1. One flat array each: 1-d fancy indexing is the fast kind.
        self.beta, self.gamma_beta, self.c, self.alpha, self.sign, self.shift = (
            np.empty(n, dtype=np.float32) for _ in range(6)
        )
        self._refresh(np.arange(n), first=True)
        # the first candidates of every step (several steps' worth at a time: a candidate
        # costs about 5.5 ns in chunks of 10,000 and 4.5 ns in chunks of 40,000), then the
        # redraws (about 0.3 n a step)
        self._uniforms = _Uniforms(n * max(1, _CHUNK // n))
        self._spares = _Uniforms(max(n // 10, _CHUNK))
        self._v = np.empty(n, dtype=np.float32)
        self._tmp = np.empty(n, dtype=np.float32)
        self._rejected = np.empty(n, dtype=bool)
        self._x = np.empty((self.arms, self.seeds), dtype=np.float32)
        # a redraw round tests 2 candidates each, or 4 once fewer than n / 10 are left
        self._redraw_v = np.empty(2 * n, dtype=np.float32)
        self._redraw_tmp = np.empty(2 * n, dtype=np.float32)
        self._redraw_rejected = np.empty(2 * n, dtype=bool)
        # argmax over arms: the max of each column, then the lowest arm that attains it
        index = np.int8 if self.arms < 128 else np.int32
        self._reverse = np.arange(self.arms - 1, -1, -1, dtype=index)[:, None]
        self._best = np.empty(self.seeds, dtype=np.float32)
        self._is_best = np.empty((self.arms, self.seeds), dtype=bool)
        self._ranks = np.empty((self.arms, self.seeds), dtype=index)
        self._rank = np.empty(self.seeds, dtype=index)

    @property
    def shapes(self) -> tuple[np.ndarray, np.ndarray]:
        """The current (a, b), each of shape (seeds, arms)."""
        return self._ab[0].T, self._ab[1].T

    def _refresh(self, where: np.ndarray, first: bool = False) -> None:
        a, b = self._a[where], self._b[where]
        alpha = a + b
        ratio = alpha - 2.0
        denominator = a * b
        denominator += denominator
        denominator -= alpha  # 2ab - alpha = a (b - 1) + b (a - 1) > 0 unless a = b = 1
        if first:  # only a prior can be Beta(1, 1), for which beta = 1
            ratio[denominator == 0] = denominator[denominator == 0] = 1.0
        ratio /= denominator
        beta = np.sqrt(ratio, out=ratio)  # 1 where min(a, b) = 1
        self.beta[where] = beta
        lo = np.minimum(a, b)
        beta *= lo
        beta += 1.0  # gamma beta = lo beta + 1
        self.gamma_beta[where] = beta
        self.alpha[where] = alpha
        self.c[where] = np.divide(lo, alpha, out=lo)
        sign = np.less_equal(a, b, out=denominator)
        sign += sign
        sign -= 1.0
        self.sign[where] = sign
        self.shift[where] = np.log(np.divide(a, b, out=alpha), out=alpha)

    def add(self, arms: np.ndarray, successes: np.ndarray) -> None:
        """Count one Bernoulli reward (0 or 1) for the arm each seed pulled.

        A success raises ``a`` by one, a failure ``b``: one shape per seed changes.
        """
        flat = arms * self.seeds
        flat += self._seed
        self._ab.reshape(-1)[flat + self.n * (successes < 0.5)] += 1.0
        self._refresh(flat)

    def sample(self, rng: np.random.Generator) -> np.ndarray:
        """One Beta(a, b) draw per element, float32, shape (seeds, arms)."""
        x: np.ndarray = 1.0 / (1.0 + np.exp(-self._draw(rng).T))
        return x

    def choose(self, rng: np.random.Generator) -> np.ndarray:
        """Draw the samples; return the arm with the largest for every seed (the lowest
        such arm on a tie, as ``argmax``), an int array of shape (seeds,). The samples are
        compared as logits, which order them the same way."""
        return self._argmax(self._draw(rng))

    def _argmax(self, x: np.ndarray) -> np.ndarray:
        """``x.T.argmax(axis=1)`` for x of shape (arms, seeds), with row operations."""
        best, is_best, ranks, rank = self._best, self._is_best, self._ranks, self._rank
        np.maximum.reduce(x, axis=0, out=best)
        np.equal(x, best, out=is_best)
        np.multiply(is_best, self._reverse, out=ranks)  # arms - 1 - arm where x is largest
        np.maximum.reduce(ranks, axis=0, out=rank)
        arms: np.ndarray = np.subtract(self.arms - 1, rank, dtype=np.intp)
        return arms

    def _draw(self, rng: np.random.Generator) -> np.ndarray:
        """ln(X / (1 - X)) for one Beta(a, b) draw X per element, shape (arms, seeds)."""
        n, v, rejected = self.n, self._v, self._rejected
        logit, log_u = self._uniforms.take(rng, n)
        _test(logit, log_u, self.beta, self.gamma_beta, self.c, self.alpha, v, self._tmp, rejected)
        rest = rejected.nonzero()[0]
        for _ in range(_MAX_ROUNDS):
            if not rest.size:
                break
            # two candidates each at first, then four for the few that rejected both
            rest = self._redraw(rng, rest, 2 if rest.size * 10 > n else 4)
        else:
            raise RuntimeError("Beta sampler: candidates keep being rejected")
        x = self._x.reshape(-1)
        np.multiply(self.sign, v, out=x)
        x += self.shift
        return self._x

    def _redraw(self, rng: np.random.Generator, rest: np.ndarray, r: int) -> np.ndarray:
        """Draw V again at ``rest`` (elements whose candidate was rejected) from ``r``
        candidates each, the first accepted one kept; return those that accepted none."""
        m = rest.size
        logit, log_u = self._spares.take(rng, r * m)
        v = self._redraw_v[: r * m].reshape(r, m)
        rejected = self._redraw_rejected[: r * m].reshape(r, m)
        _test(
            logit.reshape(r, m),
            log_u.reshape(r, m),
            self.beta[rest],
            self.gamma_beta[rest],
            self.c[rest],
            self.alpha[rest],
            v,
            self._redraw_tmp[: r * m].reshape(r, m),
            rejected,
        )
        chosen, still = v[0], rejected[0]  # still: every candidate so far rejected
        for j in range(1, r):
            np.copyto(chosen, v[j], where=still)
            np.logical_and(still, rejected[j], out=still)
        self._v[rest] = chosen
        left: np.ndarray = rest[still]
        return left
