"""Command-line interface: ``vmpin models | check | certify | bench | view | simulate``.

Each subcommand lives in ``vmpin/commands/<name>.py`` and exposes
``add_arguments(parser)`` and ``run(args) -> int``; the table of them and the exit
codes are in ``vmpin/commands/__init__.py`` (``ExitCode`` is importable from here too).
This file only wires them, and turns errors into exit codes: a :class:`VmpinError`
or a usage error prints one line and returns 2, anything unexpected returns 3
(``--debug`` shows the traceback). When the reader of stdout goes away
(``vmpin check X | head``) the command stops quietly with 141, the code a shell
reports for a tool ended by SIGPIPE.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import os
import signal
import sys
import traceback
import warnings
from collections.abc import Sequence

from .commands import COMMANDS, ExitCode
from .errors import VmpinError

__all__ = ["COMMANDS", "ExitCode", "build_parser", "main"]

#: Exit code when stdout is closed under us: 128 + SIGPIPE, what a shell shows for ``yes | head``.
STDOUT_CLOSED = 128 + int(getattr(signal, "SIGPIPE", 13))


class _Parser(argparse.ArgumentParser):
    """argparse whose usage errors are one line (exit code 2, as argparse's own)."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(ExitCode.BAD_INPUT, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="vmpin", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    parser.add_argument("--debug", action="store_true", help="show tracebacks")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, help_text in COMMANDS.items():
        module = f"vmpin.commands.{name}"
        if importlib.util.find_spec(module) is None:
            continue
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                       help="show tracebacks")
        p.set_defaults(_module=module)
        importlib.import_module(module).add_arguments(p)
    return parser


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    print(f"vmpin: warning: {message}", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; return the exit code (see :class:`ExitCode`)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.version:
        from . import __version__
        print(__version__)
        return ExitCode.OK
    if not args.command:
        parser.print_help(sys.stderr)
        return ExitCode.BAD_INPUT
    debug = getattr(args, "debug", False)
    with warnings.catch_warnings():
        warnings.simplefilter("always", UserWarning)   # every run reports its warnings (VmpinWarning too)
        if not debug:
            warnings.showwarning = _one_line_warning   # restored by catch_warnings
        return _run(args, debug)


def _run(args: argparse.Namespace, debug: bool) -> int:
    try:
        code = int(importlib.import_module(args._module).run(args))
        sys.stdout.flush()                   # a closed pipe shows here, not at interpreter exit
        return code
    except BrokenPipeError:
        return _stdout_closed()
    except VmpinError as exc:
        if debug:
            traceback.print_exc()
        print(f"vmpin {args.command}: error: {exc}", file=sys.stderr)
        return ExitCode.BAD_INPUT
    except KeyboardInterrupt:
        return 130
    except Exception as exc:  # noqa: BLE001 - the CLI must never end in a bare traceback
        if debug:
            traceback.print_exc()
        print(f"vmpin {args.command}: internal error: {type(exc).__name__}: {exc}"
              " (run with --debug for the traceback)", file=sys.stderr)
        return ExitCode.INTERNAL


def _stdout_closed() -> int:
    """Stop quietly: nothing more can be said on stdout. The output still buffered would fail
    again when Python flushes it at exit, so stdout is pointed at the null device first."""
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, sys.stdout.fileno())
        os.close(null)
    except (OSError, ValueError):        # stdout without a file descriptor (captured in-process)
        pass
    return STDOUT_CLOSED
