"""Command-line interface ``urr2rru``: one module per section of the paper, each adding its
subcommands (``ik``/``fk`` §3, ``mobility`` §2, ``jacobian`` §4, ``singularity`` §5,
``workspace`` §6, ``lti`` §7, ``statics`` (the redundant actuation), ``stiffness``/``accuracy``,
``design``/``atlas`` beyond the paper, ``export`` (MuJoCo), ``errata``/``claims``).

Degrees and millimetres on the command line and in the output; radians and millimetres
inside. Every command has ``--json`` (strict JSON: a value that does not exist is null
with a reason beside it). Errors print one line to stderr and exit with status 2 (bad
input) or 1 (no solution, or the output could not be written), never a traceback, also
for ``--help`` or a closed or full stdout. Negative numbers are values
(``urr2rru ik 5 -1e3 550``).
"""

from __future__ import annotations

import json
import os
import sys

from ..errors import NoSolutionError
from ..errors import OutputError
from ..errors import Urr2rruError
from ..parallel import environment_threads
from . import design
from . import errata
from . import export
from . import mobility
from . import position
from . import singularity
from . import statics
from . import stiffness
from . import transmission
from . import velocity
from . import workspace
from .arguments import Failed
from .arguments import HelpRequested
from .arguments import Parser
from .arguments import ParserExit
from .arguments import UsageError
from .arguments import jsonable

__all__ = ["main", "parser"]

SECTIONS = (position, mobility, velocity, singularity, workspace, transmission, statics,
            stiffness, design,
            export, errata)
"""The modules that add subcommands, each with ``register(subparsers)``."""


def parser():
    """The argparse parser of every subcommand."""
    p = Parser(prog="urr2rru", description="Kinematics of the 2URR-2RRU parallel mechanism "
               "(Wang & Zhang 2018), recomputed. Degrees and millimetres.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)
    for section in SECTIONS:
        section.register(sub)
    return p


def _render(result):
    """The text a handler's result prints: a string as it is, anything else as strict JSON
    (RFC 8259: no NaN or Infinity; a missing value is null with its reason beside it)."""
    if isinstance(result, str):
        return result
    return json.dumps(jsonable(result), indent=2, ensure_ascii=False, allow_nan=False)


def _error(message, status):
    """One line on stderr; returns ``status``. Never on stdout: with stderr closed
    (``2>&-``, ``sys.stderr`` is None, where ``print`` would fall back to stdout) the
    status is all that is left, as with the coreutils."""
    stream = sys.stderr
    if stream is None:
        return status
    try:
        print(message, file=stream)
        stream.flush()
    except (OSError, ValueError):  # stderr closed or full too: the status is all that is left
        pass
    return status


def _silence_stdout():
    """After a failed write: point stdout's descriptor at /dev/null, so that the
    interpreter's final flush of what is still buffered does not report it again (a
    multi-line "Exception ignored" on stderr)."""
    try:
        fd = os.open(os.devnull, os.O_WRONLY)
    except OSError:  # pragma: no cover - no /dev/null
        return
    try:
        target = sys.stdout.fileno()
        if target != fd:
            os.dup2(fd, target)
    except (AttributeError, OSError, ValueError):  # no descriptor behind sys.stdout
        pass
    finally:
        if fd > 2:
            os.close(fd)


def _emit(text):
    """Print ``text`` on stdout; False (after one line on stderr) if it could not be
    written: a closed descriptor (``>&-``: ``sys.stdout`` is None), a full disk
    (``>/dev/full``). A closed pipe, as into ``head``, is not an error of ours: True."""
    stream = sys.stdout
    if stream is None:
        _error("urr2rru: cannot write the output: standard output is closed", 1)
        return False
    try:
        print(text, file=stream)
        stream.flush()
    except BrokenPipeError:
        _silence_stdout()
    except (OSError, ValueError) as exc:  # a full disk, a closed descriptor
        _silence_stdout()
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
        _error(f"urr2rru: cannot write the output: {reason}", 1)
        return False
    return True


def _run(argv):
    """(text for stdout or None, status, error line or None) of one command line."""
    try:
        args = parser().parse_args(argv)
        environment_threads()  # a bad URR2RRU_THREADS: the same line in every subcommand
        result = args.handler(args)
        if isinstance(result, Failed):
            text = None if result.output is None else _render(result.output)
            return text, 1, f"urr2rru: no solution: {result.error}"
        return _render(result), 0, None
    except HelpRequested as exc:
        return exc.text.rstrip("\n"), 0, None
    except ParserExit as exc:
        return None, exc.status, (exc.message or "").strip() or None
    except UsageError as exc:
        return None, 2, str(exc)
    except NoSolutionError as exc:
        return None, 1, f"urr2rru: no solution: {exc}"
    except OutputError as exc:
        return None, 1, f"urr2rru: {exc}"
    except Urr2rruError as exc:
        return None, 2, f"urr2rru: {exc}"
    except MemoryError:
        return None, 1, ("urr2rru: out of memory: the computation needs more memory than is "
                         "available; use a coarser grid or a smaller --max-poses")


def main(argv=None):
    """Entry point of the ``urr2rru`` command; returns the exit status: 0 done, 1 no
    solution (or the output could not be written), 2 bad input. Nothing escapes: an error
    is one line on stderr, ``--help`` returns 0."""
    text, status, error = _run(argv)
    if text is not None and not _emit(text):
        return 1  # the output is lost: its one line said so
    if error is not None:
        return _error(error, status)
    return status
