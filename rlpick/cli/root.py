"""The root ``rlpick`` command: global options, and the sub-commands registered in one place.

``COMMANDS`` names every sub-command and where it lives. ``main()`` builds only the one the
command line asks for (typer builds a command's whole option tree up front, and importing
every command module would make ``rlpick catalog list`` pay for ``rlpick run``'s forty
options); ``rlpick.cli.app`` (``full_app()``, for tests) has them all.
"""

from __future__ import annotations

import importlib
import sys
from functools import cache
from pathlib import Path
from typing import Annotated, Any

import typer

import rlpick
from rlpick.cli.common import settings

#: name -> (module, attribute, kind, options for typer); kind is "group", "command", "factory"
#: (a function building the command) or "backend" (built from the backends that add it)
COMMANDS: dict[str, tuple[str, str, str, dict[str, Any]]] = {
    "ask": ("rlpick.cli.ask", "ask", "command", {}),
    "recommend": ("rlpick.cli.ask", "recommend", "command", {}),
    "questions": ("rlpick.cli.ask", "questions", "command", {}),
    "catalog": ("rlpick.cli.catalog", "app_for", "group", {}),
    "run": ("rlpick.cli.run", "build_run", "factory", {"no_args_is_help": True}),
    "collect": ("rlpick.cli.data", "collect", "command", {"no_args_is_help": True}),
    "data": ("rlpick.cli.data", "app_for", "group", {}),
    # Commands backends add (rlpick.backends.COMMANDS), built from their declarations.
    "eval": ("rlpick.cli.backend_commands", "command_for", "backend", {}),
    "export": ("rlpick.cli.backend_commands", "command_for", "backend", {}),
}

#: The root help's command list, in typer's order (commands, then groups); a test keeps each
#: line equal to the first line of the command's own help.
SUMMARIES: dict[str, str] = {
    "ask": "Answer a few questions, one at a time, and get ranked recommendations.",
    "recommend": "Recommend algorithms for your answers, without prompts.",
    "questions": "List the questions, their answers and when each is asked.",
    "run": "Run an algorithm on a target: a reference baseline in one command.",
    "collect": "Roll a trained run (or a random policy) out into an offline dataset (D4RL arrays).",
    "eval": "Load a saved run (SB3, Tianshou, imitation, marl, pets, dreamer) and evaluate it.",
    "catalog": "Browse the knowledge base: every algorithm, its facts, sources and pitfalls.",
    "data": "Offline datasets: inspect what `rlpick collect` made.",
    "export": "Write standalone training code that runs without rlpick (on a cluster, say).",
}

#: Root options that take a value (so the value is not mistaken for a command name).
_VALUED_ROOT_OPTIONS = ("--catalog",)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"rlpick {rlpick.__version__}")
        raise typer.Exit()


def root(
    catalog: Annotated[
        Path | None,
        typer.Option(
            "--catalog",
            envvar="RLPICK_CATALOG",
            help="A catalog folder to use instead of the bundled one (families.yaml, algorithms/).",
            show_envvar=True,
        ),
    ] = None,
    debug: Annotated[bool, typer.Option("--debug", help="Show tracebacks for errors.")] = False,
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_version, is_eager=True, help="Show the version and exit."
        ),
    ] = False,
) -> None:
    """Choose a reinforcement-learning algorithm, see why, and run a reference baseline."""
    settings.catalog = catalog
    settings.debug = debug


def build(only: str | None = None, sub: str | None = None) -> typer.Typer:
    """The typer app with every command, or with only ``only`` (a COMMANDS key).

    A group's attribute is a function ``(sub) -> Typer`` that may build only sub-command
    ``sub`` of the group, or a ready Typer.
    """
    app = typer.Typer(
        name="rlpick",
        help="Choose a reinforcement-learning algorithm, see why, and run a reference baseline.",
        no_args_is_help=True,
        rich_markup_mode="rich",
        pretty_exceptions_enable=False,
        context_settings={"help_option_names": ["-h", "--help"]},
        add_completion=False,
    )
    app.callback()(root)
    for name, (module, attribute, kind, options) in COMMANDS.items():
        if only is not None and name != only:
            continue
        target = getattr(importlib.import_module(module), attribute)
        if kind == "factory":  # a function that builds the command function
            app.command(name, **options)(target())
            continue
        if kind == "backend":  # a command or group that backends contribute
            kind, target, options = target(name)
        if kind == "group":
            group = (
                target(sub) if callable(target) and not isinstance(target, typer.Typer) else target
            )
            app.add_typer(group, name=name, **options)
        else:
            app.command(name, **options)(target)
    return app


@cache
def full_app() -> typer.Typer:
    return build()


def requested_command(argv: list[str]) -> tuple[str | None, str | None]:
    """The command named on the command line (if known) and the word after it."""
    skip = False
    for i, arg in enumerate(argv):
        if skip:
            skip = False
        elif arg in _VALUED_ROOT_OPTIONS:
            skip = True
        elif not arg.startswith("-"):
            if arg not in COMMANDS:
                return None, None
            rest = [a for a in argv[i + 1 :] if not a.startswith("-")]
            return arg, rest[0] if rest else None
    return None, None


def main() -> None:
    argv = sys.argv[1:]
    if not argv or argv in (["--help"], ["-h"]):
        print_root_help()
        if not argv:  # typer's no_args_is_help exits with 2
            raise SystemExit(2)
        return
    build(*requested_command(argv))(prog_name="rlpick")


def print_root_help() -> None:
    """``rlpick --help``, drawn without typer's rich help (see rlpick.cli.root_help)."""
    import typer.main
    from rich.console import Console
    from typer.core import TyperGroup

    from rlpick.cli.root_help import render_root_help

    command = typer.main.get_command(build(only=""))
    assert isinstance(command, TyperGroup)  # an app with a callback is a group
    render_root_help(command, SUMMARIES, Console())
