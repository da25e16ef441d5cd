"""Every `rlpick catalog` command through CliRunner, on the real catalog."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

import rlpick
from rlpick.cli import app

runner = CliRunner()


def invoke(*args: str) -> tuple[int, str]:
    result = runner.invoke(app, list(args))
    return result.exit_code, result.output


def invoke_json(*args: str) -> object:
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_version_and_help() -> None:
    code, out = invoke("--version")
    assert code == 0 and out.strip() == f"rlpick {rlpick.__version__}"
    code, out = invoke("--help")
    assert code == 0 and "catalog" in out and "run" in out


def test_list_shows_a_table_of_every_entry() -> None:
    code, out = invoke("catalog", "list")
    assert code == 0
    assert "ppo" in out and "Proximal Policy" in out and "value_iteration" in out


def test_list_json_has_the_documented_fields() -> None:
    data = invoke_json("catalog", "list")
    assert isinstance(data, list) and len(data) >= 5
    ppo = next(d for d in data if d["id"] == "ppo")
    assert {"id", "name", "family", "year", "action_spaces", "runnable", "references"} <= set(ppo)
    assert ppo["family"] == "policy_gradient" and ppo["runnable"] is True
    assert ppo["references"][0]["arxiv"] == "1707.06347"


@pytest.mark.parametrize(
    ("args", "must", "must_not"),
    [
        (["--action-space", "continuous"], {"ppo", "sac"}, {"dqn", "ucb1"}),
        (["--family", "bandits"], {"ucb1"}, {"ppo"}),
        (["--regime", "planning"], {"value_iteration"}, {"sac"}),
        (["--model-access", "given"], {"value_iteration"}, {"dqn"}),
        (["--flag", "entropy_regularised"], {"sac"}, {"dqn", "ppo"}),
        (["--runnable"], {"ppo", "ucb1", "value_iteration"}, set()),
    ],
)
def test_list_filters(args: list[str], must: set[str], must_not: set[str]) -> None:
    ids = {d["id"] for d in invoke_json("catalog", "list", *args)}  # type: ignore[union-attr]
    assert must <= ids
    assert not (must_not & ids)


def test_runnable_filter_excludes_what_rlpick_cannot_run() -> None:
    data = invoke_json("catalog", "list", "--runnable")
    assert all(d["runnable"] for d in data)  # type: ignore[union-attr,index]
    everything = invoke_json("catalog", "list")
    assert len(everything) >= len(data)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--action-space", "continous"], "--action-space 'continous' is not a known value"),
        (["--flag", "fast"], "--flag 'fast' is not a known value"),
        (["--family", "bandit"], "unknown family 'bandit'; did you mean 'bandits'?"),
    ],
)
def test_list_rejects_unknown_filter_values(args: list[str], message: str) -> None:
    code, out = invoke("catalog", "list", *args)
    assert code in (1, 2)
    assert message in out
    assert "Traceback" not in out


@pytest.mark.parametrize(
    "name", ["ppo", "PPO", "Proximal Policy Optimization", "proximal-policy-optimization"]
)
def test_show_resolves_id_name_and_alias(name: str) -> None:
    code, out = invoke("catalog", "show", name)
    assert code == 0
    for heading in (
        "Properties",
        "When to use",
        "Strengths",
        "Weaknesses",
        "Pitfalls",
        "Key hyperparameters",
        "Implementations",
        "References",
    ):
        assert heading in out
    assert "stable_baselines3.PPO" in out
    assert "1707.06347" in out
    assert "sb3 runner: Presets are RL Baselines3 Zoo" in " ".join(out.split())  # the run note
    assert out.rstrip().splitlines()[-1].startswith("Run it: rlpick run ppo CartPole-v1")


def test_show_unknown_name_suggests_close_matches() -> None:
    code, out = invoke("catalog", "show", "PPOO")
    assert code == 1
    assert "unknown algorithm 'PPOO'; did you mean 'ppo'" in out


def test_show_json_is_the_whole_entry_with_lineage_and_run_command() -> None:
    data = invoke_json("catalog", "show", "sac")
    assert isinstance(data, dict)
    assert data["id"] == "sac" and data["properties"]["action_spaces"] == ["continuous"]
    assert data["run_commands"][0] == "rlpick run sac Pendulum-v1"
    assert set(data["lineage"]) == {"improves_on", "improved_by"}


def test_search_ranks_names_first_and_finds_trust_region_methods() -> None:
    hits = invoke_json("catalog", "search", "trust", "region")
    ids = [h["id"] for h in hits]  # type: ignore[union-attr,index]
    assert {"ppo", "trpo"} <= set(ids[:5])
    hits = invoke_json("catalog", "search", "Soft", "Actor-Critic")
    assert hits[0]["id"] == "sac"  # type: ignore[index]
    code, out = invoke("catalog", "search", "zzzzqqq")
    assert code == 0 and "no entry matches" in out


def test_tree_lists_families_and_entries() -> None:
    code, out = invoke("catalog", "tree")
    assert code == 0
    assert "Exact planning / dynamic programming" in out and "value_iteration" in out
    data = invoke_json("catalog", "tree", "--family", "bandits")
    assert [f["id"] for f in data] == ["bandits"]  # type: ignore[union-attr,index]
    assert "ucb1" in [a["id"] for a in data[0]["algorithms"]]  # type: ignore[index]


def test_compare_puts_entries_side_by_side() -> None:
    code, out = invoke("catalog", "compare", "ppo", "sac")
    assert code == 0
    assert "action spaces" in out and "strengths" in out and "hyperparameters" in out
    data = invoke_json("catalog", "compare", "PPO", "SAC")
    assert data["algorithms"] == ["ppo", "sac"]  # type: ignore[index]
    rows = {r["field"]: r["values"] for r in data["rows"]}  # type: ignore[index]
    assert rows["regime"] == ["on_policy", "off_policy"]
    code, out = invoke("catalog", "compare", "ppo")
    assert code == 2 and "at least two" in out


def test_schema_is_a_strict_json_schema(tmp_path: Path) -> None:
    result = runner.invoke(app, ["catalog", "schema"])
    assert result.exit_code == 0
    schema = json.loads(result.stdout)
    assert schema["additionalProperties"] is False
    assert {"id", "name", "family", "properties", "references"} <= set(schema["required"])
    target = tmp_path / "schema.json"
    assert runner.invoke(app, ["catalog", "schema", "-o", str(target)]).exit_code == 0
    assert json.loads(target.read_text()) == schema
    again = runner.invoke(app, ["catalog", "schema", "-o", str(target)])
    assert again.exit_code == 1 and "already exists" in again.output


def test_validate_the_real_catalog() -> None:
    code, out = invoke("catalog", "validate")
    assert code == 0 and out.startswith("valid:")
    data = invoke_json("catalog", "validate")
    assert data["valid"] is True and data["problems"] == []  # type: ignore[index]


def test_debug_shows_the_traceback() -> None:
    result = runner.invoke(app, ["--debug", "catalog", "show", "nothing-like-this"])
    assert result.exit_code == 1
    assert result.exception is not None and type(result.exception).__name__ == "NotFoundError"
