"""The loader reports every problem at once, each as `file: location: message`."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
from conftest import DELETE, REAL_CATALOG, real_entry
from typer.testing import CliRunner

from rlpick.backends import BACKENDS
from rlpick.catalog import check_catalog, load_catalog
from rlpick.cli import app
from rlpick.errors import CatalogInvalid

SEEDS = ("ppo", "dqn", "sac", "value_iteration", "ucb1")


def _problems(root: Path, monkeypatch: pytest.MonkeyPatch) -> list[str]:
    monkeypatch.chdir(root.parent)
    catalog, problems = check_catalog(Path("catalog"))
    assert catalog is None
    return [str(p) for p in problems]


def test_seed_entries_alone_form_a_valid_catalog(make_catalog: Callable[..., Path]) -> None:
    root = make_catalog(**{name: {"related": []} for name in SEEDS})
    catalog, problems = check_catalog(root)
    assert problems == []
    assert catalog is not None and sorted(catalog.ids) == sorted(SEEDS)


@pytest.mark.parametrize(
    ("files", "expected"),
    [
        (
            {"broken": "id: broken\nname: [unclosed\nfamily: x\n"},
            "catalog/algorithms/broken.yaml: line 3: YAML syntax error: while parsing a flow sequence",
        ),
        (
            {"ppo": {"colour": "red", "related": []}},
            "catalog/algorithms/ppo.yaml: colour: unknown key",
        ),
        (
            {"ppo": {"year": "new", "related": []}},
            "catalog/algorithms/ppo.yaml: year: input should be a valid integer, unable to parse "
            "string as an integer (got str 'new')",
        ),
        (
            {"ppo": {"summary": DELETE, "related": []}},
            "catalog/algorithms/ppo.yaml: summary: required field is missing",
        ),
        (
            {"ppo": {"related": [{"id": "nope", "relation": "improves_on"}]}},
            "catalog/algorithms/ppo.yaml: related[0].id: 'nope' is not a catalog id",
        ),
        (
            {
                "ppo": {
                    "related": [],
                    "properties": {
                        **real_entry("ppo")["properties"],
                        "action_spaces": ["continous"],
                    },
                }
            },
            "catalog/algorithms/ppo.yaml: properties.action_spaces[0]: 'continous' is not one of the "
            "allowed values (discrete, continuous, multi_discrete or hybrid)",
        ),
        (
            {
                "ppo": {"related": []},
                "ppo_copy": {**real_entry("ppo"), "related": [], "aliases": []},
            },
            "catalog/algorithms/ppo_copy.yaml: id: duplicate id 'ppo' (also in ppo.yaml)",
        ),
        (
            {"ppo": {"related": [], "run": [{"runner": "jax"}]}},
            "catalog/algorithms/ppo.yaml: run[0].runner: unknown runner 'jax' "
            f"(known: {', '.join(BACKENDS)})",
        ),
        (
            {"ppo": {"related": [], "family": "deep_stuff"}},
            "catalog/algorithms/ppo.yaml: family: unknown family 'deep_stuff'",
        ),
    ],
    ids=[
        "yaml-syntax",
        "unknown-key",
        "wrong-type",
        "missing-field",
        "dangling-related",
        "unknown-vocabulary",
        "duplicate-id",
        "unknown-runner",
        "unknown-family",
    ],
)
def test_each_problem_is_reported_as_file_location_message(
    make_catalog: Callable[..., Path],
    monkeypatch: pytest.MonkeyPatch,
    files: dict[str, object],
    expected: str,
) -> None:
    root = make_catalog(**files)
    problems = _problems(root, monkeypatch)
    assert any(p.startswith(expected) for p in problems), problems


def test_several_problems_in_one_run_are_all_reported(
    make_catalog: Callable[..., Path], monkeypatch: pytest.MonkeyPatch
) -> None:
    root = make_catalog(
        ppo={"colour": "red", "year": "new"},
        sac={"summary": DELETE, "related": [{"id": "ghost", "relation": "alternative_to"}]},
        dqn={"related": [{"id": "ghost", "relation": "alternative_to"}]},
        broken="id: [\n",
    )
    problems = _problems(root, monkeypatch)
    # libyaml and pure-Python PyYAML word syntax errors differently; the line is what matters.
    assert problems[0].startswith("catalog/algorithms/broken.yaml: line 2: YAML syntax error: ")
    assert problems[1:] == [
        "catalog/algorithms/dqn.yaml: related[0].id: 'ghost' is not a catalog id",
        "catalog/algorithms/ppo.yaml: year: input should be a valid integer, unable to parse "
        "string as an integer (got str 'new')",
        "catalog/algorithms/ppo.yaml: colour: unknown key",
        "catalog/algorithms/sac.yaml: summary: required field is missing",
    ]


def test_an_invalid_catalog_refuses_to_load_and_the_cli_lists_problems(
    make_catalog: Callable[..., Path], monkeypatch: pytest.MonkeyPatch
) -> None:
    root = make_catalog(ppo={"colour": "red", "related": []}, dqn={"year": 1800, "related": []})
    with pytest.raises(CatalogInvalid) as info:
        load_catalog(root)
    assert len(info.value.problems) == 2
    monkeypatch.chdir(root.parent)
    result = CliRunner().invoke(app, ["catalog", "validate", "catalog"])
    assert result.exit_code == 1
    assert "catalog/algorithms/ppo.yaml: colour: unknown key" in result.output
    assert (
        "catalog/algorithms/dqn.yaml: year: input should be greater than or equal to 1900"
        in result.output
    )
    assert "2 problems" in result.output
    listing = CliRunner().invoke(app, ["--catalog", str(root), "catalog", "list"])
    assert listing.exit_code == 1
    assert "the catalog has 2 problems" in listing.output


def test_improves_on_must_not_point_at_a_newer_entry(
    make_catalog: Callable[..., Path], monkeypatch: pytest.MonkeyPatch
) -> None:
    root = make_catalog(
        ppo={"related": []},
        dqn={"related": [{"id": "ppo", "relation": "improves_on"}]},
    )
    assert _problems(root, monkeypatch) == [
        "catalog/algorithms/dqn.yaml: related[0].id: improves_on 'ppo' (2017) but is dated earlier (2013)"
    ]


def test_the_cache_is_invalidated_when_a_file_changes(make_catalog: Callable[..., Path]) -> None:
    root = make_catalog(ppo={"related": []}, dqn={"related": []})
    assert load_catalog(root).get("ppo").year == 2017
    assert load_catalog(root).get("ppo").year == 2017  # from the cache
    path = root / "algorithms" / "ppo.yaml"
    path.write_text(path.read_text().replace("year: 2017", "year: 2016"))
    assert load_catalog(root).get("ppo").year == 2016


def test_a_missing_catalog_folder_is_a_clear_error(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["--catalog", str(tmp_path / "nowhere"), "catalog", "list"])
    assert result.exit_code == 1
    assert "does not exist" in result.output
    assert "Traceback" not in result.output


def test_a_number_that_yaml_reads_as_text_is_reported_with_its_fix(
    make_catalog: Callable[..., Path], monkeypatch: pytest.MonkeyPatch
) -> None:
    # PyYAML (YAML 1.1) reads 1e5 and 1.0e5 as strings: the runner would get "1e5".
    text = (REAL_CATALOG / "algorithms" / "ppo.yaml").read_text()
    assert "      n_timesteps: 100000\n" in text
    root = make_catalog(
        ppo=text.replace("      n_timesteps: 100000\n", "      n_timesteps: 1e5\n", 1)
    )
    problems = _problems(root, monkeypatch)
    assert (
        "catalog/algorithms/ppo.yaml: run[0].defaults.n_timesteps: '1e5' is a string to YAML, "
        "not a number; write 1.0e+5 (YAML 1.1 floats need a dot and a signed exponent)"
    ) in problems, problems


def test_a_catalog_error_survives_pickling_between_processes() -> None:
    import pickle

    from rlpick.errors import CatalogInvalid

    error = CatalogInvalid(["a.yaml: bad", "b.yaml: worse"])
    again = pickle.loads(pickle.dumps(error))
    assert again.problems == error.problems and again.message == error.message
