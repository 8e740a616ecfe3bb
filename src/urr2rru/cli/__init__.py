"""Command-line interface ``urr2rru``: one module per section of the paper, each adding its
subcommands (``ik``/``fk`` §3, ``mobility`` §2, ``jacobian`` §4, ``singularity`` §5,
``workspace`` §6, ``lti`` §7, ``design``/``atlas`` beyond the paper,
``errata``/``claims``).

Degrees and millimetres on the command line and in the output; radians and millimetres
inside. Every command has ``--json``. Errors print one line to stderr and exit with
status 2 (bad input) or 1 (no solution), never a traceback.
"""

from __future__ import annotations

import json
import os
import sys

from ..errors import NoSolutionError
from ..errors import Urr2rruError
from . import design
from . import errata
from . import mobility
from . import position
from . import singularity
from . import transmission
from . import velocity
from . import workspace
from .arguments import Parser
from .arguments import UsageError
from .arguments import jsonable

__all__ = ["main", "parser"]

SECTIONS = (position, mobility, velocity, singularity, workspace, transmission, design, errata)
"""The modules that add subcommands, each with ``register(subparsers)``."""


def parser():
    """The argparse parser of every subcommand."""
    p = Parser(prog="urr2rru", description="Kinematics of the 2URR-2RRU parallel mechanism "
               "(Wang & Zhang 2018), recomputed. Degrees and millimetres.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)
    for section in SECTIONS:
        section.register(sub)
    return p


def main(argv=None):
    """Entry point of the ``urr2rru`` command; returns the exit status."""
    try:
        args = parser().parse_args(argv)
        result = args.handler(args)
    except UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except NoSolutionError as exc:
        print(f"urr2rru: no solution: {exc}", file=sys.stderr)
        return 1
    except Urr2rruError as exc:
        print(f"urr2rru: {exc}", file=sys.stderr)
        return 2
    try:
        if isinstance(result, str):
            print(result)
        else:
            print(json.dumps(jsonable(result), indent=2, ensure_ascii=False, allow_nan=False))
        sys.stdout.flush()
    except BrokenPipeError:  # e.g. piped into `head`: not an error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0
