"""Checks of command-line arguments that argparse's types cannot make, done before any work.

A command that would run for seconds and then fail to write its plot, or pass ``--seed -1``
to numpy, refuses at once with one line instead (:class:`~vmpin.errors.InvalidOption`,
exit code 2).
"""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

from ..errors import InvalidOption
from ..options import seed as _seed


def seed(value: object) -> int:
    """``--seed``: an int >= 0 (argparse has already refused what is not an int)."""
    return _seed(value, "--seed")


def output_file(path: str | None, flag: str) -> None:
    """A file the command writes at its end: its folder must exist and be writable, and the path
    must not be a folder."""
    if path is None:
        return
    target = Path(path).expanduser()
    folder = target.parent
    if target.is_dir():
        raise InvalidOption(f"{flag} {path}: is a folder, not a file", option=flag, value=path)
    if not folder.is_dir():
        raise InvalidOption(f"{flag} {path}: folder '{folder}' does not exist", option=flag, value=path)
    if not os.access(folder, os.W_OK):
        raise InvalidOption(f"{flag} {path}: folder '{folder}' is not writable", option=flag, value=path)


def plot_file(path: str | None, flag: str = "--plot") -> None:
    """``--plot FILE.png``: writable as :func:`output_file`, and matplotlib (extra ``plot``) installed."""
    if path is None:
        return
    if importlib.util.find_spec("matplotlib") is None:
        raise InvalidOption(f"{flag} needs matplotlib: pip install 'vmpin[plot]'", option=flag, value=path)
    output_file(path, flag)


def add_model_options(parser) -> None:
    """``--lock``, ``--package-dir`` and ``--xacro-arg``: how the model file is read."""
    parser.add_argument("--lock", action="append", default=[], metavar="JOINT[=VALUE]",
                        help="remove this joint at VALUE (default: its home position), e.g. the joints of a "
                             "closed loop (repeatable)")
    parser.add_argument("--package-dir", action="append", default=[], metavar="DIR",
                        help="where package://NAME/ and $(find NAME) look for NAME (repeatable)")
    parser.add_argument("--xacro-arg", action="append", default=[], metavar="NAME:=VALUE",
                        help="a <xacro:arg> value for a .xacro file (repeatable)")


def model_options(args) -> dict:
    """The keyword arguments of :func:`vmpin.load` that :func:`add_model_options` gave."""
    from ..models.locking import parse_lock

    xacro_args = {}
    for text in args.xacro_arg:
        name, sep, value = text.partition(":=")
        if not sep or not name:
            raise InvalidOption(f"--xacro-arg {text!r}: give NAME:=VALUE")
        xacro_args[name] = value
    return {"lock": dict(parse_lock(text) for text in args.lock), "package_dirs": list(args.package_dir),
            "xacro_args": xacro_args}
