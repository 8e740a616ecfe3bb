"""The arguments every subcommand shares: the pose (degrees, millimetres), the design, the
assembly modes and ``--json``; the parser that reports a usage error in one line."""

from __future__ import annotations

import argparse
import math
import re
from dataclasses import dataclass

import numpy as np

from ..errors import InvalidDesignError
from ..errors import InvalidOptionError
from ..errors import InvalidPoseError
from ..geometry import BRANCH_INPUT_NAMES
from ..geometry import MODES
from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..grid import DEFAULT_MAX_POSES

__all__ = ["Failed", "HelpRequested", "Parser", "ParserExit", "UsageError", "add_design",
           "add_json", "add_max_poses", "add_modes", "add_pose", "angle_range", "design_from",
           "input_angle", "jsonable", "modes_from", "number", "pose_command", "pose_header",
           "pose_inputs", "pose_radians", "positive"]


class UsageError(Exception):
    """A command line argparse cannot read (exit status 2)."""


class HelpRequested(Exception):  # noqa: N818 - not an error: the help text to print
    """``--help``: the text to print on stdout (exit status 0)."""

    def __init__(self, text):
        super().__init__("help requested")
        self.text = text


class ParserExit(Exception):  # noqa: N818 - argparse's own exit, returned as a status
    """argparse asked to exit with ``status`` (and a message for stderr)."""

    def __init__(self, status, message=None):
        super().__init__(message)
        self.status = status
        self.message = message


@dataclass(frozen=True)
class Failed:
    """What a handler returns when it has an output to print and no solution: ``output``
    (printed as usual, e.g. fk's empty solution list with --json) and the error of the
    status-1 line."""

    output: object
    error: Exception


NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*([eE][-+]?\d+)?|\.\d+([eE][-+]?\d+)?|inf(inity)?|nan)$",
                             re.IGNORECASE)
"""What a negative number looks like on the command line ('-5', '-1e3', '-.5', '-5.',
'-2.5e+1', '-inf', '-nan'): argparse's own pattern ('-5', '-.5' only) took '-1e3' for an
option. No option of urr2rru looks like a number."""


LOOKS_NUMERIC = re.compile(r"^-[0-9.]")
"""An argument that starts like a negative number: a value, or a typo of one."""


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line (no usage dump), that reads negative
    numbers in every notation as values, and that returns instead of exiting."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def error(self, message):
        raise UsageError(f"{self.prog}: {message}")

    def parse_known_args(self, args=None, namespace=None):
        # '-1e-', '-5..2': neither a number nor an option (no option of urr2rru starts
        # with a digit or a dot); argparse would take it for an unknown option and then
        # report a missing argument ("required: z0"), so say what it is
        for arg in (args or ()):
            if (isinstance(arg, str) and LOOKS_NUMERIC.match(arg)
                    and not NEGATIVE_NUMBER.match(arg)):
                raise UsageError(f"{self.prog}: not a number: {arg!r}")
        return super().parse_known_args(args, namespace)

    def exit(self, status=0, message=None):
        raise ParserExit(status, message)

    def print_help(self, file=None):
        if file is not None:
            return super().print_help(file)
        raise HelpRequested(self.format_help())


def number(text):
    """A finite number (argparse type)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


def input_angle(text):
    """An input angle [deg], or '-' (also '_' or 'x') for the input that --drop ignores."""
    if text in ("-", "_", "x"):
        return float("nan")
    return number(text)


def add_pose(parser):
    """Positional BETA GAMMA Z0 (degrees, degrees, millimetres)."""
    parser.add_argument("beta", type=number, help="rotation about Y [deg]")
    parser.add_argument("gamma", type=number, help="rotation about u [deg]")
    parser.add_argument("z0", type=number, help="platform height below the base [mm]")


def pose_radians(args):
    """(beta [rad], gamma [rad], z0 [mm]) of the parsed pose, validated in the units it was
    typed in (degrees): |beta|, |gamma| < 90 deg, z0 > 0 mm."""
    for name in ("beta", "gamma"):
        value = getattr(args, name)
        if not abs(value) < 90:
            raise InvalidPoseError(f"pose: {name} = {value:g} deg is outside (-90, 90) deg")
    if not args.z0 > 0:
        raise InvalidPoseError(f"pose: z0 = {args.z0:g} mm must be > 0 mm (Z points down "
                               "from the base)")
    return np.radians(args.beta), np.radians(args.gamma), args.z0


def angle_range(args, name):
    """A (LOW, HIGH) option [deg] (dest ``name``) validated in degrees: within (-90, 90),
    LOW <= HIGH; returned in radians."""
    low, high = getattr(args, name)
    option = f"--{name.replace('_', '-')}"
    if not (abs(low) < 90 and abs(high) < 90):
        raise InvalidPoseError(f"{args.command}: {option} {low:g} {high:g} must lie within "
                               "(-90, 90) deg")
    if low > high:
        raise InvalidOptionError(f"{args.command}: {option} LOW HIGH needs LOW <= HIGH, got "
                                 f"{low:g} {high:g}")
    return float(np.radians(low)), float(np.radians(high))


def add_design(parser, joint_limit=False):
    """--l, --e1, --e2, --H [mm] (defaults: the paper's) and, if asked, --limit-deg."""
    g = parser.add_argument_group("design (mm; defaults are the paper's)")
    g.add_argument("--l", type=number, default=PAPER_DESIGN.l, help="link length l")
    g.add_argument("--e1", type=number, default=PAPER_DESIGN.e1, help="platform half-diagonal e1")
    g.add_argument("--e2", type=number, default=PAPER_DESIGN.e2, help="base half-diagonal e2")
    g.add_argument("--H", type=number, default=PAPER_DESIGN.H, help="tool length H")
    if joint_limit:
        g.add_argument("--limit-deg", type=number,
                       default=float(np.degrees(PAPER_DESIGN.joint_limit)),
                       help="joint-angle limit theta_Timax [deg] (default: the paper's 50)")


def design_from(args):
    """The Design of the parsed design options (--limit-deg validated in degrees first)."""
    limit = getattr(args, "limit_deg", None)
    if limit is not None and not (0 < limit < 90 and np.radians(limit) > 0):
        raise InvalidDesignError(f"{args.command}: --limit-deg must be in (0, 90) deg (and "
                                 f"not below 1e-300 deg), got {limit:g}")
    extra = {} if limit is None else {"joint_limit": float(np.radians(limit))}
    return Design(l=args.l, e1=args.e1, e2=args.e2, H=args.H, **extra)


def count(text):
    """A whole number >= 1 (argparse type; '1e8' is read as 100000000)."""
    value = number(text)
    if value < 1 or value != int(value):
        raise argparse.ArgumentTypeError(f"not a whole number >= 1: {text!r}")
    return int(value)


def count0(text):
    """A whole number >= 0 (argparse type)."""
    value = number(text)
    if value < 0 or value != int(value):
        raise argparse.ArgumentTypeError(f"not a whole number >= 0: {text!r}")
    return int(value)


def add_max_poses(parser):
    """--max-poses: the grid size limit (default :data:`urr2rru.grid.DEFAULT_MAX_POSES`)."""
    parser.add_argument("--max-poses", type=count, default=None,
                        help=f"refuse grids of more poses (default {DEFAULT_MAX_POSES:.0e}; "
                             "the grid's size and memory are computed before it is built)")


def add_modes(parser):
    """--modes: the assembly mode of each branch."""
    parser.add_argument("--modes", default="out,out,out,out",
                        help="assembly mode of each branch, 'out' or 'in', or one for all four "
                             "(default: out,out,out,out, the mode of the paper's Table 1)")


def modes_from(args):
    """--modes "out,in,out,out" (or one mode for all four branches) -> a 4-tuple."""
    modes = tuple(m.strip() for m in args.modes.split(","))
    if len(modes) == 1:
        modes = modes * 4
    if len(modes) != 4 or any(m not in MODES for m in modes):
        raise InvalidOptionError(f"{args.command}: --modes takes four of 'out'/'in', "
                           f"e.g. out,in,out,out; got {args.modes!r}")
    return modes


def positive(args, *names):
    """Raise InvalidOptionError unless every option ``names`` (dest names) is > 0; the
    message names the option as typed (``--step-deg``) and its value."""
    for name in names:
        value = getattr(args, name)
        if not value > 0:
            raise InvalidOptionError(f"{args.command}: --{name.replace('_', '-')} must be "
                                     f"positive, got {value:g}")


def pose_command(subparsers, name, help, handler, modes=True):
    """A subcommand on one pose: BETA GAMMA Z0, --modes (if ``modes``), --json and the
    design options. Returns the parser, for the subcommand's own options."""
    p = subparsers.add_parser(name, help=help)
    add_pose(p)
    if modes:
        add_modes(p)
    add_json(p)
    add_design(p)
    p.set_defaults(handler=handler)
    return p


def pose_inputs(args):
    """(beta [rad], gamma [rad], z0 [mm], design, modes) of a pose command's arguments."""
    return (*pose_radians(args), design_from(args), modes_from(args))


def pose_header(args, modes, theta):
    """The part every pose command's JSON starts with: the pose as typed, the modes and the
    input angles [deg] (``theta`` [rad], (4,))."""
    return {"pose": {"beta_deg": args.beta, "gamma_deg": args.gamma, "z0_mm": args.z0},
            "modes": list(modes),
            "theta_deg": [float(v) for v in np.degrees(theta)],
            "theta_names": list(BRANCH_INPUT_NAMES)}


def jsonable(obj):
    """``obj`` with numpy scalars and arrays turned into Python numbers and lists, tuples
    into lists, and non-finite floats into None (strict JSON, RFC 8259, has no NaN or
    Infinity; a command states the reason for a missing value beside it)."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer, int)):
        return int(obj)
    if isinstance(obj, (np.floating, float)):
        return float(obj) if math.isfinite(obj) else None
    return obj


def add_json(parser):
    """--json: print JSON instead of text."""
    parser.add_argument("--json", action="store_true", help="print JSON")
