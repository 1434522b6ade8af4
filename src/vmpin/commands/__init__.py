"""One module per ``vmpin`` subcommand: ``add_arguments(parser)`` and ``run(args) -> int``.

This file holds what the commands share with ``cli.py``: the table of commands
(:data:`COMMANDS`; adding a command is one file here and one entry there) and the
exit codes. ``progress.py`` is the progress line the commands print.
"""

from __future__ import annotations

import enum

COMMANDS = {
    "models": "list the models vmpin can load",
    "check": "check Property 1 (bounded M) and Property 2 (skew Mdot - 2C) per formulation",
    "certify": "certified bounds of Property 1's constants d1 and d2 (branch and bound, round-off included)",
    "bench": "time every formulation beside the raw Pinocchio calls",
    "view": "show a robot and its singular configurations in a browser (meshcat)",
    "simulate": "simulate in a formulation's coordinates, with a passivity-based controller if asked",
}


class ExitCode(enum.IntEnum):
    """Public exit codes of the ``vmpin`` command."""

    OK = 0            #: ran, and everything asked for holds
    FAILED = 1        #: ran, and a checked property or target does not hold
    BAD_INPUT = 2     #: bad input or usage (argparse uses 2 as well)
    INTERNAL = 3      #: internal error
    # (a closed stdout, ``vmpin check X | head``, ends quietly with 141: ``cli.STDOUT_CLOSED``)
