"""The scenario table: answers -> what an expert expects, against the real catalog.

Each row cites where the expectation comes from: the primer's quick-reference table and its
text (shared/reference/rl-primer.txt), Stable-Baselines3's RL Tips guide (summarised in
shared/reference/ecosystem.md), or the field beyond both (issue 4). `first` lists the
acceptable first picks; `top` must all be among the first three; `not_top` must not be;
`excluded` must be ruled out; `partner` is the algorithm an add-on runs on; `note` must
appear among the cautions (of the answers or of a top pick); `good` is how many of the first
three fit well, `weak` must be among them as weak fits. A change of recommendation shows up
as a diff here.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest

from rlpick.catalog import Catalog, load_catalog
from rlpick.catalog.rules import Match
from rlpick.recommend import Recommendation, Recommender


@dataclass(frozen=True)
class Row:
    source: str
    setting: str
    answers: dict[str, str]
    first: tuple[str, ...]
    top: tuple[str, ...] = ()
    excluded: tuple[str, ...] = ()
    never_first: tuple[str, ...] = ()
    partner: tuple[str, ...] = ()  # acceptable partners for the first pick
    note: str | None = None
    command: str | None = None
    flags: tuple[str, ...] = field(default=())  # every good top-3 pick has one of these
    not_top: tuple[str, ...] = ()
    good: int | None = None
    weak: tuple[str, ...] = ()


#: Entries the runner branches (sb3, rllib) deliver. Until one is in the catalog, the
#: rows that name it are skipped and rules.yaml holds back its references (a separate commit
#: that is reverted when they land; `test_the_rules_name_the_pending_entries_once_they_land`
#: fails if that is forgotten). Any other id a row names must exist.
PENDING = frozenset(
    {
        "a2c",
        "ape_x",
        "appo",
        "ars",
        "crossq",
        "ddpg",
        "her",
        "impala",
        "maskable_ppo",
        "qr_dqn",
        "recurrent_ppo",
        "td3",
        "tqc",
        "trpo",
    }
)

PRIMER_TABLE = "primer, quick-reference table"
PRIMER = "primer, text"
SB3 = "SB3 RL Tips guide"
BEYOND = "issue 4, beyond both"
#: Issue 15: problem-defining answers decide; few fits are reported as few.
TIERS = "issue 15, what defines the problem decides"

ROWS = [
    # -- the primer's quick-reference table, every row ----------------------------------------
    Row(
        PRIMER_TABLE,
        "discrete actions, limited compute",
        {"actions": "discrete", "compute": "limited"},
        first=("dqn", "double_dqn"),
        top=("dqn", "double_dqn"),
    ),
    Row(
        PRIMER_TABLE,
        "simplicity and stability",
        {"priority": "stability"},
        first=("ppo",),
        command="rlpick run ppo CartPole-v1",
    ),
    Row(
        PRIMER_TABLE,
        "continuous actions, sample efficiency matters",
        {"actions": "continuous", "priority": "sample_efficiency"},
        first=("sac",),
        command="rlpick run sac Pendulum-v1",
    ),
    Row(
        PRIMER_TABLE,
        "continuous actions, deterministic policy needed",
        {"actions": "continuous", "policy": "deterministic"},
        first=("td3",),
        never_first=("ddpg",),
        command="rlpick run td3 Pendulum-v1",
    ),
    Row(
        PRIMER_TABLE,
        "sparse rewards, goal-conditioned",
        {"reward": "sparse", "goal_conditioned": "yes"},
        first=("her",),
        partner=("sac",),
        command="rlpick run her stable_baselines3.common.envs:BitFlippingEnv --env-kwargs continuous=true --base sac",
    ),
    Row(
        PRIMER_TABLE,
        "known dynamics",
        {"dynamics": "known"},
        first=("mbpo", "dreamer", "dreamerv3"),
        top=("mbpo",),
    ),
    Row(
        PRIMER_TABLE,
        "learnable dynamics",
        {"dynamics": "learnable"},
        first=("mbpo", "dreamer", "dreamerv3"),
        top=("mbpo",),
    ),
    Row(
        "issue 19",
        "learnable dynamics, continuous actions, state vectors: the ensemble methods, runnable",
        {"dynamics": "learnable", "actions": "continuous", "observations": "state"},
        first=("mbpo",),
        top=("mbpo", "pets"),
        command="rlpick run mbpo Pendulum-v1",
    ),
    Row(
        "issue 19",
        "learnable dynamics from pixels: a latent world model",
        {"dynamics": "learnable", "actions": "continuous", "observations": "pixels"},
        first=("dreamerv3", "dreamer"),
        top=("dreamerv3",),
    ),
    Row(
        PRIMER_TABLE,
        "distributed, massive scale",
        {"scale": "cluster"},
        first=("impala", "ape_x", "appo"),
        top=("impala", "ape_x", "appo"),
        note="Ape-X is no longer in RLlib",
    ),
    Row(
        PRIMER_TABLE,
        "strong KL guarantees",
        {"priority": "kl_guarantee"},
        first=("trpo",),
        command="rlpick run trpo CartPole-v1",
    ),
    # -- the primer's text ----------------------------------------------------------------------
    Row(
        PRIMER,
        "a bandit",
        {"states": "single"},
        first=("thompson_sampling", "ucb1"),
        top=("thompson_sampling", "ucb1"),
        never_first=("epsilon_greedy",),
        command="rlpick run thompson_sampling bernoulli:0.1,0.5,0.9",
    ),
    Row(
        PRIMER,
        "small states, known model",
        {"states": "small", "dynamics": "known"},
        first=("policy_iteration", "value_iteration"),
        top=("policy_iteration", "value_iteration"),
        command="rlpick run value_iteration FrozenLake-v1",
    ),
    Row(
        PRIMER,
        "small states, known model, finite horizon",
        {"states": "small", "dynamics": "known", "horizon": "finite"},
        first=("backward_induction",),
        excluded=("value_iteration",),
    ),
    Row(
        PRIMER,
        "many cores and a fast simulator",
        {"parallel": "yes", "priority": "wall_clock"},
        first=("a2c", "a3c", "ppo"),
        top=("ppo", "a2c"),
    ),
    Row(
        PRIMER,
        "DDPG is never the first pick: continuous, deterministic, cheap",
        {"actions": "continuous", "policy": "deterministic", "compute": "limited"},
        first=("td3",),
        never_first=("ddpg",),
    ),
    Row(
        PRIMER,
        "hard exploration",
        {"exploration": "hard"},
        first=("rnd", "icm", "go_explore"),
        top=("rnd", "icm"),
        flags=("intrinsic_motivation",),
    ),
    # -- Stable-Baselines3's guide --------------------------------------------------------------
    Row(
        SB3,
        "discrete, one process",
        {"actions": "discrete", "parallel": "no"},
        first=("dqn", "qr_dqn", "double_dqn"),
        top=("qr_dqn", "dqn"),
    ),
    Row(
        SB3,
        "discrete, parallel",
        {"actions": "discrete", "parallel": "yes"},
        first=("ppo", "a2c"),
        top=("ppo", "a2c"),
    ),
    Row(
        SB3,
        "continuous, one process",
        {"actions": "continuous", "parallel": "no"},
        first=("sac", "td3", "tqc", "crossq"),
        top=("sac", "td3", "tqc"),
    ),
    Row(
        SB3,
        "continuous, parallel",
        {"actions": "continuous", "parallel": "yes"},
        first=("ppo", "trpo", "a2c"),
        top=("ppo", "trpo", "a2c"),
    ),
    Row(
        SB3,
        "goal-conditioned, continuous",
        {"goal_conditioned": "yes", "actions": "continuous"},
        first=("her",),
        partner=("sac", "td3", "tqc"),
    ),
    Row(
        SB3,
        "goal-conditioned, discrete",
        {"goal_conditioned": "yes", "actions": "discrete"},
        first=("her",),
        partner=("dqn", "qr_dqn"),
    ),
    # -- beyond both ------------------------------------------------------------------------------
    Row(
        BEYOND,
        "offline: only a dataset",
        {"data": "offline"},
        first=("cql", "iql", "td3_bc", "bcq"),
        top=("cql", "iql"),
        excluded=("ppo", "sac", "dqn", "td3"),
    ),
    Row(
        BEYOND,
        "expert demonstrations",
        {"data": "demonstrations"},
        first=("bc", "dagger", "gail"),
        top=("bc", "dagger"),
        flags=("imitation",),
    ),
    Row(
        BEYOND,
        "online without demonstrations rules out imitation",
        {"data": "online"},
        first=("ppo",),
        excluded=("bc", "dagger", "gail", "cql"),
    ),
    Row(
        BEYOND,
        "multi-agent",
        {"agents": "multi"},
        first=("mappo", "qmix", "maddpg"),
        top=("mappo", "maddpg"),
        excluded=("ppo", "dqn", "sac"),
        flags=("multi_agent",),
    ),
    Row(
        BEYOND,
        "partial observability",
        {"observability": "partial"},
        first=("recurrent_ppo", "r2d2", "drqn"),
        flags=("recurrent",),
        command="rlpick run recurrent_ppo CartPole-v1",
    ),
    Row(
        BEYOND,
        "action masking",
        {"action_masking": "yes"},
        first=("maskable_ppo",),
        command="rlpick run maskable_ppo sb3_contrib.common.envs:InvalidActionEnvDiscrete "
        "--env-kwargs dim=80 --env-kwargs n_invalid_actions=60",
    ),
    Row(
        BEYOND,
        "safety constraints",
        {"constraints": "yes"},
        first=("ppo_lagrangian", "cpo"),
        top=("ppo_lagrangian", "cpo"),
        flags=("constrained",),
    ),
    Row(
        BEYOND,
        "fine-tuning a language model",
        {"domain": "llm"},
        first=("rlhf_ppo", "grpo", "dpo"),
        top=("rlhf_ppo", "grpo", "dpo"),
        excluded=("ppo", "sac"),
    ),
    Row(
        BEYOND,
        "LLM with a preference dataset",
        {"domain": "llm", "data": "offline"},
        first=("dpo",),
        excluded=("rlhf_ppo", "grpo"),
    ),
    Row(
        BEYOND,
        "LLM with a reward to sample against",
        {"domain": "llm", "data": "online"},
        first=("grpo", "rlhf_ppo"),
        excluded=("dpo",),
    ),
    Row(
        BEYOND,
        "risk: the spread of returns",
        {"risk": "yes"},
        first=("qr_dqn", "iqn", "tqc"),
        top=("qr_dqn", "iqn", "tqc"),
        flags=("distributional",),
    ),
    Row(
        BEYOND,
        "hierarchical tasks",
        {"hierarchical": "yes"},
        first=("option_critic", "hiro", "feudal_networks"),
        top=("hiro", "option_critic"),
    ),
    Row(
        BEYOND,
        "small states, unknown dynamics",
        {"states": "small", "dynamics": "unknown"},
        first=("q_learning", "sarsa"),
        top=("q_learning", "sarsa"),
        excluded=("value_iteration", "dqn"),
    ),
    Row(
        "Sutton and Barto 2018, chapter 5 summary (issue 13)",
        "small states, unknown dynamics, observations that hide part of the state",
        {"states": "small", "dynamics": "unknown", "observability": "partial"},
        first=("q_learning", "monte_carlo_control", "sarsa"),
        top=("monte_carlo_control",),  # it does not bootstrap, so a non-Markov state hurts less
    ),
    Row(BEYOND, "nothing answered", {}, first=("ppo",), note="answer more"),
    Row(
        BEYOND,
        "a contextual bandit",
        {"states": "single", "context": "yes"},
        first=("linucb", "linear_thompson_sampling"),
        flags=(),
    ),
    Row(
        BEYOND,
        "an adversarial bandit",
        {"states": "single", "adversarial": "yes"},
        first=("exp3",),
        top=("exp3", "epsilon_greedy"),
    ),
    # -- issue 15: an answer that defines the problem outranks every preference ---------------
    Row(
        TIERS,
        "a cost budget on a real robot, where samples are dear",
        {
            "constraints": "yes",
            "actions": "continuous",
            "priority": "sample_efficiency",
            "parallel": "no",
        },
        first=("sac_lagrangian", "safety_layer", "cpo", "ppo_lagrangian"),
        not_top=("sac", "crossq", "tqc"),
        flags=("constrained",),
        good=3,
    ),
    Row(
        TIERS,
        "recordings of experts for a game where random play never scores",
        {"data": "demonstrations", "exploration": "hard", "reward": "sparse"},
        first=("dqfd", "bc", "sqil", "gail", "dagger"),
        not_top=("rnd", "icm", "go_explore"),
        flags=("imitation",),
    ),
    Row(
        TIERS,
        "a long assembly task in sub-tasks, samples dear",
        {"hierarchical": "yes", "actions": "continuous", "priority": "sample_efficiency"},
        first=("hiro",),
        weak=("sac",),
        good=1,
    ),
    Row(
        TIERS,
        "a trading agent that cares about tail losses, many simulators",
        {"risk": "yes", "actions": "continuous", "parallel": "yes", "priority": "stability"},
        first=("tqc", "d4pg"),
        top=("tqc", "d4pg"),
        weak=("ppo",),
        good=2,
    ),
    Row(
        TIERS,
        "velocities hidden from a continuous controller, samples dear",
        {"observability": "partial", "actions": "continuous", "priority": "sample_efficiency"},
        first=("dreamer", "dreamerv2", "dreamerv3", "recurrent_ppo"),
        not_top=("sac", "crossq", "tqc"),
        flags=("recurrent",),
    ),
    Row(
        TIERS,
        "an opponent sets the prices: stochastic bandits are weak fits",
        {"states": "single", "adversarial": "yes", "context": "no"},
        first=("exp3",),
        not_top=("ucb1", "thompson_sampling", "kl_ucb"),
        weak=("epsilon_greedy",),
        good=1,
    ),
    Row(
        TIERS,
        "click rates that drift with the season",
        {"states": "single", "adversarial": "drifting"},
        first=("discounted_ucb", "sliding_window_ucb"),
        top=("discounted_ucb", "sliding_window_ucb"),
        not_top=("ucb1", "thompson_sampling"),
        good=2,
    ),
    Row(
        TIERS,
        "heads-up poker: zero-sum with hidden cards",
        {"agents": "multi", "agent_structure": "zero_sum", "information": "imperfect"},
        first=("psro", "nfsp", "cfr", "cfr_plus"),
        excluded=("alphazero", "mcts", "qmix"),
        flags=("imperfect_information",),
    ),
    Row(
        TIERS,
        "a two-player board game with known rules (the agents question's own example)",
        {
            "agents": "multi",
            "agent_structure": "zero_sum",
            "information": "perfect",
            "dynamics": "known",
        },
        first=("alphazero", "alphago_zero", "muzero", "expert_iteration"),
        not_top=("mappo", "maddpg", "qmix"),
        flags=("self_play",),
    ),
    Row(
        TIERS,
        "a warehouse team with one shared reward and several discrete motors each",
        {"agents": "multi", "agent_structure": "cooperative", "actions": "multi_discrete"},
        first=("mappo",),
        excluded=("alphazero", "nfsp"),
    ),
    Row(
        TIERS,
        "one player against a known simulator that can be saved and restored",
        {"agents": "single", "dynamics": "known", "states": "large", "reset": "yes"},
        first=("mcts", "alphazero", "muzero", "go_explore"),
        not_top=("mbpo", "dreamer", "dreamerv3"),
    ),
    Row(
        TIERS,
        "a tool choice with a continuous strength (hybrid actions), one environment",
        {"actions": "hybrid", "parallel": "no"},
        first=("mp_dqn", "p_dqn"),
        top=("mp_dqn",),
    ),
    Row(
        TIERS,
        "hybrid actions with many parallel simulators",
        {"actions": "hybrid", "parallel": "yes", "priority": "wall_clock"},
        first=("h_ppo",),
    ),
    Row(
        TIERS,
        "a torque limit that must hold at every step",
        {"constraints": "yes", "constraint_type": "state_wise", "actions": "continuous"},
        first=("safety_layer",),
        good=1,
        weak=("ppo_lagrangian",),
    ),
    Row(
        TIERS,
        "learning on the real robot: the budget must hold during training",
        {
            "constraints": "yes",
            "constraint_phase": "training",
            "actions": "continuous",
            "priority": "sample_efficiency",
        },
        first=("cpo", "safety_layer", "pcpo"),
        flags=("safe_exploration",),
    ),
    Row(
        TIERS,
        "a language model with only good answers to copy",
        {"domain": "llm", "llm_signal": "demonstrations"},
        first=("sft",),
        good=1,
    ),
    Row(
        TIERS,
        "a language model with thumbs-up/down labels",
        {"domain": "llm", "llm_signal": "labels", "data": "offline"},
        first=("kto",),
        weak=("dpo",),
    ),
    Row(
        TIERS,
        "maths problems with a checker",
        {"domain": "llm", "llm_signal": "verifiable", "data": "online"},
        first=("grpo", "rloo"),
        top=("grpo", "rloo"),
        excluded=("dpo", "kto", "sft"),
    ),
    Row(
        TIERS,
        "logs of a tuned production controller",
        {"data": "offline", "dataset_quality": "expert", "actions": "continuous"},
        first=("bc",),
    ),
    Row(
        TIERS,
        "logs of a random exploration policy: cloning is a weak fit",
        {"data": "offline", "dataset_quality": "random", "actions": "continuous"},
        first=("iql", "cql", "td3_bc", "bcq"),
        not_top=("bc",),
    ),
    Row(
        TIERS,
        "offline pretraining, then fine-tuning on the robot",
        {"data": "offline", "fine_tune": "yes", "actions": "continuous"},
        first=("iql", "cal_ql", "awac"),
        top=("iql", "cal_ql", "awac"),
        flags=("offline_to_online",),
    ),
    Row(
        TIERS,
        "surgeon recordings, no score, the surgeon can label new states",
        {"data": "demonstrations", "reward_signal": "no", "expert_queries": "yes"},
        first=("dagger",),
        good=1,
        excluded=("dqfd", "ppo", "sac"),
    ),
    Row(
        TIERS,
        "fixed recordings, no reward: imitation or inverse RL only",
        {"data": "demonstrations", "reward_signal": "no", "expert_queries": "no"},
        first=("bc", "gail", "sqil"),
        excluded=("dagger", "dqfd", "ppo"),
        flags=("reward_free",),
    ),
    Row(
        TIERS,
        "demonstrations plus a game score: RL from demonstrations",
        {"data": "demonstrations", "reward_signal": "yes", "actions": "discrete"},
        first=("dqfd", "qdagger"),
        not_top=("bc",),
    ),
    Row(
        TIERS,
        "camera images, continuous control, samples dear",
        {"observations": "pixels", "actions": "continuous", "priority": "sample_efficiency"},
        first=("dreamer", "dreamerv2", "dreamerv3", "drq_v2"),
        flags=("pixels",),
    ),
    Row(
        TIERS,
        "a repeated two-player pricing game with one state",
        {"agents": "multi", "states": "single"},
        first=("exp3",),
        note="repeated matrix game",
    ),
    Row(
        TIERS,
        "every action always valid: masking machinery is not a good fit",
        {"states": "large", "actions": "discrete", "action_masking": "no", "parallel": "yes"},
        first=("ppo", "a2c"),
        not_top=("maskable_ppo",),
    ),
    Row(
        BEYOND,
        "contradictory: a bandit with only a dataset",
        {"states": "single", "data": "offline"},
        first=("thompson_sampling", "ucb1"),
        note="off-policy bandit evaluation",
    ),
]


@pytest.fixture(scope="module")
def engine() -> Recommender:
    catalog: Catalog = load_catalog()
    return Recommender(catalog)


def _cautions(result: Recommendation) -> list[str]:
    found = list(result.cautions)
    for ranked in result.recommendations:
        found += ranked.cautions
    return found


def _named(row: Row) -> set[str]:
    return {*row.first, *row.top, *row.excluded, *row.never_first, *row.partner}


@pytest.mark.parametrize("row", ROWS, ids=[f"{r.source}: {r.setting}" for r in ROWS])
def test_scenario(engine: Recommender, row: Row) -> None:
    waiting = sorted(i for i in _named(row) & PENDING if i not in engine.catalog)
    if waiting:
        pytest.skip(f"needs {', '.join(waiting)}, still on the runner branches")
    result = engine.recommend(row.answers, top=3)
    assert result.fits, [r.violations for r in result.closest]
    picks = [r.id for r in result.recommendations]
    assert picks[0] in row.first, f"first pick {picks[0]}; top three {picks}"
    assert set(row.top) <= set(picks), f"top three {picks}"
    assert picks[0] not in row.never_first
    excluded = {r.id for r in result.excluded}
    assert set(row.excluded) <= excluded, set(row.excluded) - excluded
    if row.partner:
        assert result.recommendations[0].partner in row.partner
        step = result.recommendations[0].next_step
        assert step is not None and step.command is not None
        assert step.command.endswith(f"--base {result.recommendations[0].partner}")
    if row.note is not None:
        assert any(row.note in c for c in _cautions(result)), _cautions(result)
    if row.command is not None:
        step = result.recommendations[0].next_step
        assert step is not None and step.command == row.command
    assert not set(row.not_top) & set(picks), f"top three {picks}"
    fits = {r.id: r.fit for r in result.recommendations}
    if row.good is not None:
        assert list(fits.values()).count("good") == row.good, fits
    for algorithm_id in row.weak:
        assert fits.get(algorithm_id) == "weak", fits
        weak = next(r for r in result.recommendations if r.id == algorithm_id)
        assert weak.weak_because and result.fit_note() is not None
    for ranked in result.recommendations:
        if row.flags and ranked.fit == "good":
            assert any(ranked.algorithm.properties.has(f) for f in row.flags), ranked.id
        why = ranked.reasons if ranked.fit == "good" else ranked.weak_because
        assert why, f"{ranked.id} is recommended without a reason"


def test_every_row_names_real_entries(engine: Recommender) -> None:
    for row in ROWS:
        for algorithm_id in _named(row) - PENDING:
            assert algorithm_id in engine.catalog, f"{row.setting}: {algorithm_id}"


def test_the_rules_name_the_pending_entries_once_they_land(engine: Recommender) -> None:
    landed = {i for i in PENDING if i in engine.catalog}
    if landed != PENDING:
        pytest.skip(f"still pending: {', '.join(sorted(PENDING - landed))}")
    named = {i for m in _all_matches(engine) for i in m.ids}
    assert named >= PENDING, (
        "every pending entry has landed: revert the commit that holds back their rule "
        f"references (missing: {', '.join(sorted(PENDING - named))})"
    )


def test_a_reason_names_the_answers_behind_it(engine: Recommender) -> None:
    result = engine.recommend({"actions": "discrete", "compute": "limited"})
    dqn = next(r for r in result.recommendations if r.id == "dqn")
    assert any("(compute=limited, actions=discrete)" in str(r) for r in dqn.reasons)


def test_distributed_picks_run_on_rllib(engine: Recommender) -> None:
    if "impala" not in engine.catalog:
        pytest.skip("needs impala, still on the rllib branch")
    result = engine.recommend({"scale": "cluster", "actions": "discrete"}, top=5)
    commands = {r.id: r.next_step.command for r in result.recommendations if r.next_step}
    assert commands["impala"] == "rlpick run impala CartPole-v1"
    ppo = engine.recommend({"scale": "cluster", "actions": "discrete"}, why_not=["ppo"])
    assert ppo.why_not[0].status in ("recommended", "ranked")
    step = engine._next_step(engine.catalog.get("ppo"), {"scale": "cluster"}, None, None)
    assert step.command == "rlpick run ppo CartPole-v1 --engine rllib"


def _all_matches(engine: Recommender) -> list[Match]:
    rules = engine.catalog.rules
    found: list[Match | None] = []
    for c in rules.constraints:
        found += [c.require, c.exclude]
    found += [p.match for p in rules.preferences] + [c.match for c in rules.cautions]
    found += [m for comp in rules.companions for m in (comp.match, comp.partner)]
    found += [e.match for e in rules.examples]
    stack = [m for m in found if m is not None]
    every: list[Match] = []
    while stack:
        match = stack.pop()
        every.append(match)
        stack += [*match.all_of, *match.any_of, *((match.unless,) if match.unless else ())]
    return every


def test_the_index_agrees_with_match_entry_by_entry(engine: Recommender) -> None:
    matches = _all_matches(engine)
    assert len(matches) > 100
    for match in matches:
        expected = {a.id for a in engine.catalog.algorithms if match.matches(a)}
        assert engine.members(match) == expected, match
