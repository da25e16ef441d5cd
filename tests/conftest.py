"""Shared fixtures: the real catalog, and small catalogs built in tmp_path from real entries."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
REAL_CATALOG = REPO / "catalog"


@pytest.fixture(autouse=True)
def _isolated_cache(
    tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Every test gets its own catalog cache, so no test sees another's pickles."""
    monkeypatch.setenv("RLPICK_CACHE_DIR", str(tmp_path_factory.mktemp("cache")))
    monkeypatch.delenv("RLPICK_CATALOG", raising=False)


def real_entry(algorithm_id: str) -> dict[str, Any]:
    data: dict[str, Any] = yaml.safe_load(
        (REAL_CATALOG / "algorithms" / f"{algorithm_id}.yaml").read_text()
    )
    return data


@pytest.fixture
def make_catalog(tmp_path: Path) -> Callable[..., Path]:
    """Build ``tmp_path/catalog`` with the real families and the given entries.

    ``make_catalog(ppo=None, sac={"year": 2019})`` copies real entries (with overrides);
    a string value is written verbatim as that file's text.
    """

    def build(**entries: dict[str, Any] | str | None) -> Path:
        root = tmp_path / "catalog"
        (root / "algorithms").mkdir(parents=True, exist_ok=True)
        shutil.copy(REAL_CATALOG / "families.yaml", root / "families.yaml")
        for name, value in entries.items():
            path = root / "algorithms" / f"{name}.yaml"
            if isinstance(value, str):
                path.write_text(value)
                continue
            data = (
                real_entry(name) if (REAL_CATALOG / "algorithms" / f"{name}.yaml").exists() else {}
            )
            data.update(value or {})
            data = {k: v for k, v in data.items() if v is not DELETE}
            path.write_text(yaml.safe_dump(data, sort_keys=False))
        return root

    return build


DELETE = object()
"""Pass as an override value to remove that key from a copied entry."""


class RunCli:
    """``rlpick run`` through typer's CliRunner, for the run-backend tests."""

    def invoke(self, args: str) -> Any:
        import shlex

        from typer.testing import CliRunner

        from rlpick.cli import app

        return CliRunner().invoke(app, ["run", *shlex.split(args)])

    def json(self, args: str) -> dict[str, Any]:
        import json

        result = self.invoke(args + " --json")
        assert result.exit_code == 0, result.output
        data: dict[str, Any] = json.loads(result.stdout)
        return data

    def refused(self, args: str, folder: Path, code: int, words: list[str]) -> None:
        """The run exits ``code`` with each of ``words`` in its message, no traceback, and
        writes no result into ``folder``."""
        result = self.invoke(f"{args} -f {folder}")
        assert result.exit_code == code, result.output
        for word in words:
            assert word in result.output
        assert "Traceback" not in result.output
        assert not any(folder.rglob("result.json"))


@pytest.fixture
def run_cli() -> RunCli:
    return RunCli()


@pytest.fixture
def user_module(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Callable[[str, str], str]:
    """``user_module(name, source)`` writes a module a user would give as ``name:function``
    (a cost, reward or termination function, an env class) and puts it on ``sys.path``."""
    import textwrap

    def write(name: str, source: str) -> str:
        (tmp_path / f"{name}.py").write_text(textwrap.dedent(source))
        monkeypatch.syspath_prepend(str(tmp_path))
        return name

    return write
