"""Command-line interface: ``urr2rru ik | fk | errata``.

Degrees and millimetres on the command line and in the output; radians and
millimetres inside. Every command has ``--json``. Errors print one line to
stderr and exit with status 2 (bad input) or 1 (no solution), no traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np

from .errors import NoSolutionError, Urr2rruError

__all__ = ["main"]

_EXTENSIONS = ("_cli_mobility", "_cli_velocity", "_cli_workspace")
"""Modules of the chapters that add subcommands, each with ``register(subparsers,
parser_class)`` (imported when the parser is built)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, no usage dump
        raise _UsageError(f"{self.prog}: {message}")


class _UsageError(Exception):
    pass


def _number(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


def _input_angle(text):
    if text in ("-", "_", "x"):
        return float("nan")
    return _number(text)


def _add_design(p):
    g = p.add_argument_group("design (mm; defaults are the paper's)")
    g.add_argument("--l", type=_number, default=400.0, help="link length l")
    g.add_argument("--e1", type=_number, default=250.0, help="platform half-diagonal e1")
    g.add_argument("--e2", type=_number, default=400.0, help="base half-diagonal e2")
    g.add_argument("--H", type=_number, default=50.0, help="tool length H")


def _modes(text, command):
    """--modes "out,in,out,out" (or one mode for all four branches) -> a 4-tuple."""
    modes = tuple(m.strip() for m in text.split(","))
    if len(modes) == 1:
        modes = modes * 4
    if len(modes) != 4 or any(m not in ("out", "in") for m in modes):
        raise Urr2rruError(f"{command}: --modes takes four of 'out'/'in', "
                           f"e.g. out,in,out,out; got {text!r}")
    return modes


def _design(args):
    from .geometry import Design
    return Design(l=args.l, e1=args.e1, e2=args.e2, H=args.H)


def _parser():
    p = _Parser(prog="urr2rru", description="Kinematics of the 2URR-2RRU parallel mechanism "
                "(Wang & Zhang 2018), recomputed. Degrees and millimetres.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    ik = sub.add_parser("ik", help="inverse kinematics of a pose")
    ik.add_argument("beta", type=_number, help="rotation about Y [deg]")
    ik.add_argument("gamma", type=_number, help="rotation about u [deg]")
    ik.add_argument("z0", type=_number, help="platform height below the base [mm]")
    ik.add_argument("--modes", default="out,out,out,out",
                    help="assembly mode of each branch, 'out' or 'in' (default: out,out,out,out,"
                         " the mode of the paper's Table 1)")
    ik.add_argument("--json", action="store_true", help="print JSON")
    _add_design(ik)

    fk = sub.add_parser("fk", help="forward kinematics: every assembly mode for the inputs")
    for name in ("t13", "t23", "t32", "t42"):
        fk.add_argument(name, type=_input_angle,
                        help=f"theta{name[1:]} [deg] ('-' for the dropped input)")
    fk.add_argument("--drop", type=int, choices=(1, 2, 3, 4),
                    help="ignore this branch's input and predict it")
    fk.add_argument("--tol", type=_number, default=0.01,
                    help="accepted input residual [deg] for four inputs (default 0.01)")
    fk.add_argument("--json", action="store_true", help="print JSON")
    _add_design(fk)

    lt = sub.add_parser("lti", help="local transmission index at a pose (§7)")
    lt.add_argument("beta", type=_number, help="rotation about Y [deg]")
    lt.add_argument("gamma", type=_number, help="rotation about u [deg]")
    lt.add_argument("z0", type=_number, help="platform height below the base [mm]")
    lt.add_argument("--reading", choices=("paper", "best-combination"), default="paper",
                    help="how the redundancy counts in Γ (default: the paper's minimum)")
    lt.add_argument("--json", action="store_true", help="print JSON")
    _add_design(lt)
    lt.set_defaults(handler=_lti)

    er = sub.add_parser("errata", help="the errata registry")
    er.add_argument("--json", action="store_true", help="print JSON")
    import importlib
    for module in _EXTENSIONS:  # the subcommands of the other chapters
        if isinstance(module, str):
            module = importlib.import_module(f"urr2rru.{module}")
        module.register(sub, _Parser)
    return p


def _ik(args):
    from .geometry import tool_tip
    from .position import inverse_kinematics
    modes = _modes(args.modes, "ik")
    design = _design(args)
    b, g = np.radians(args.beta), np.radians(args.gamma)
    sol = inverse_kinematics(b, g, args.z0, design, modes=modes)
    out = {
        "pose": {"beta_deg": args.beta, "gamma_deg": args.gamma, "z0_mm": args.z0},
        "modes": list(modes),
        "theta_deg": [float(v) for v in np.degrees(sol.theta)],
        "theta_names": ["theta13", "theta23", "theta32", "theta42"],
        "proximal_deg": [float(v) for v in np.degrees(sol.proximal)],
        "proximal_names": ["theta12", "theta22", "theta31", "theta41"],
        "joint_deg": [float(v) for v in np.degrees(sol.joint)],
        "elbows_mm": sol.elbows.tolist(),
        "platform_points_mm": sol.platform.tolist(),
        "tool_tip_mm": tool_tip(design, b, g, args.z0).tolist(),
        "design": {"l": design.l, "e1": design.e1, "e2": design.e2, "H": design.H},
    }
    if args.json:
        return out
    lines = [f"pose: beta = {args.beta:g} deg, gamma = {args.gamma:g} deg, z0 = {args.z0:g} mm"
             f"  (modes {','.join(modes)})"]
    for name, v in zip(out["theta_names"], out["theta_deg"]):
        lines.append(f"  {name} = {v:10.4f} deg")
    lines.append("  tool tip = (" + ", ".join(f"{v:.3f}" for v in out["tool_tip_mm"]) + ") mm")
    return "\n".join(lines)


def _fk(args):
    from .position import forward_kinematics
    design = _design(args)
    theta_deg = [args.t13, args.t23, args.t32, args.t42]
    missing = [i + 1 for i, v in enumerate(theta_deg) if math.isnan(v)]
    if missing and (args.drop is None or missing != [args.drop]):
        raise _UsageError("urr2rru fk: an input given as '-' must be the one named by --drop")
    sols = forward_kinematics(np.radians(theta_deg), design, drop=args.drop,
                              tol=np.radians(args.tol))
    out = {
        "inputs_deg": [None if math.isnan(v) else v for v in theta_deg],
        "drop": args.drop,
        "tol_deg": args.tol,
        "solutions": [{
            "beta_deg": float(np.degrees(s.beta)),
            "gamma_deg": float(np.degrees(s.gamma)),
            "z0_mm": s.z0,
            "residual_deg": float(np.degrees(s.residual)),
            "closure_mm": s.closure_mm,
            "modes": list(s.modes),
            "predicted_deg": None if s.predicted is None
            else {m: float(np.degrees(v)) for m, v in s.predicted.items()},
        } for s in sols],
    }
    if not sols:  # with --json the empty list is printed too, before the error line
        if args.json:
            print(json.dumps(out, indent=2))
        raise NoSolutionError("no pose reproduces these inputs"
                              + ("" if args.drop else f" within {args.tol:g} deg"))
    if args.json:
        return out
    lines = [f"{len(sols)} solution(s):"]
    for s in out["solutions"]:
        pred = ""
        if s["predicted_deg"] is not None:
            pred = "  predicted theta: " + ", ".join(
                f"{m} {v:.4f}" for m, v in s["predicted_deg"].items())
        lines.append(f"  beta = {s['beta_deg']:9.4f} deg  gamma = {s['gamma_deg']:9.4f} deg  "
                     f"z0 = {s['z0_mm']:9.3f} mm  residual = {s['residual_deg']:.2e} deg  "
                     f"modes {','.join(m or '-' for m in s['modes'])}{pred}")
    return "\n".join(lines)


def _lti(args):
    from .transmission import COMBINATIONS, local_transmission_index
    design = _design(args)
    r = local_transmission_index(np.radians(args.beta), np.radians(args.gamma), args.z0, design,
                                 reading=args.reading)
    eta = {}
    for c, (i, j) in enumerate(COMBINATIONS):
        drive = [k for k in (1, 2, 3, 4) if k not in (i, j)]
        eta[f"locked {i},{j}"] = {f"branch {k}": float(r["eta"][c, n])
                                  for n, k in enumerate(drive)}
    out = {
        "pose": {"beta_deg": args.beta, "gamma_deg": args.gamma, "z0_mm": args.z0},
        "lambda": [float(v) for v in r["lambda"]],
        "eta": eta,
        "Gamma": float(r["Gamma"]),
        "reading": args.reading,
        "assumptions": [
            "transmission wrench of branch i: unit force along the chord B_iA_i (reciprocal "
            "to its passive joints)",
            "lambda_i = |$I_i o $T_i| / max, max over forces through A_i = l (the link length)",
            "two branches locked (actuators held): output twist reciprocal to their "
            "transmission wrenches and to the three independent constraint wrenches",
            "eta = |$O o $T_k| / |velocity of A_k under $O| for each driving branch k",
            "Gamma = min of all lambda and eta (paper) or min(min lambda, max over lock "
            "combinations of the smaller eta) (best-combination)",
        ],
    }
    if args.json:
        return out
    lines = ["lambda = " + ", ".join(f"{v:.4f}" for v in out["lambda"])]
    for name, vals in eta.items():
        lines.append(f"  {name}: " + ", ".join(f"eta({k}) = {v:.4f}" for k, v in vals.items()))
    lines.append(f"Gamma ({args.reading}) = {out['Gamma']:.4f}")
    return "\n".join(lines)


def _errata(args):
    from .errata import records
    recs = records()
    if args.json:
        return recs
    return "\n".join(f"{r['id']:24s} {r['where']:9s} {r['title']}" for r in recs)


def main(argv=None):
    """Entry point of the ``urr2rru`` command; returns the exit status."""
    try:
        args = _parser().parse_args(argv)
        handler = getattr(args, "handler", None) or {"ik": _ik, "fk": _fk,
                                                      "errata": _errata}[args.command]
        result = handler(args)
    except _UsageError as exc:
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
            print(json.dumps(result, indent=2, ensure_ascii=False))
        sys.stdout.flush()
    except BrokenPipeError:  # e.g. piped into `head`: not an error of ours
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
