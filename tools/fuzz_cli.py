"""Fuzz the command line of urr2rru through ``urr2rru.cli.main(argv)`` (issue 12).

Generates command lines (deterministic seed) spanning every subcommand and every class of
hostile input named in issue 12 (special numbers, negative numbers, singular, stretched,
folded and self-motion poses, ill-conditioned forward problems, absurd and scaled designs,
bad options, unbounded grids, closed and full stdout), runs each in process with a timeout
and an address-space cap (``tests/_cli_harness.py``), judges each against the contract and
writes ``build/fuzz_report.json`` and a summary on stdout.

    .venv/bin/python tools/fuzz_cli.py [--seed 12] [--cases 2350] [--timeout 30]
                                       [--out build/fuzz_report.json]

The runs happen in a forked worker process: if a run dies or stalls beyond the in-process
timer (a C loop that does not return to the interpreter), the parent records a hang and
forks a fresh worker for the remaining cases. Exit status: 0 if no run failed, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import select
import sys
import tempfile
import time
from collections import Counter
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

import numpy as np  # noqa: E402

import _cli_harness as H  # noqa: E402

PAPER = H.PAPER
COMMANDS = ("ik", "fk", "lti", "jacobian", "mobility", "stiffness", "accuracy", "singularity",
            "workspace", "design", "atlas", "errata", "claims", "export", "(top level)")
POSE_COMMANDS = ("ik", "lti", "jacobian", "mobility", "stiffness", "accuracy")
MODE_COMMANDS = ("ik", "jacobian", "singularity", "mobility")
FAMILIES = ("valid", "special-number", "negative-positional", "degenerate-pose",
            "fk-ill-conditioned", "absurd-design", "scaled-design", "bad-option", "grid-size",
            "closed-stdout", "usage", "fk-rounded", "fk-near-fold", "fk-near-self-motion",
            "environment", "denormal", "huge")

SPECIAL = ["nan", "NaN", "-nan", "inf", "-inf", "+inf", "Infinity", "-Infinity", "1e300",
           "-1e300", "1e308", "1e309", "-1e309", "1e-300", "-1e-300", "5e-324", "0", "-0",
           "-0.0", "1e-320"]
MALFORMED = ["", "x", "1,5", "0x10", "5deg", "1e", ".", "None", "--", "1e5e5"]
NEGATIVE_FORMS = ["-5", "-1e3", "-1E-3", "-.5", "-0", "-10", "-1e1", "-5.", "-2.5e+1"]


chord, reach_interval = H.chord, H.reach_interval
stretched_z0, self_motion_z0 = H.stretched_z0, H.self_motion_z0


def ik_degrees(beta_deg, gamma_deg, z0, modes=("out",) * 4, d=PAPER):
    """Input angles [deg] of a pose (through the package: these are inputs for fk)."""
    from urr2rru.geometry import Design
    from urr2rru.position import inverse_kinematics
    design = Design(**d)
    th = inverse_kinematics(math.radians(beta_deg), math.radians(gamma_deg), z0, design,
                            modes=modes).theta
    return [float(v) for v in np.degrees(th)]


# ---------------------------------------------------------------------------
# Case generation
# ---------------------------------------------------------------------------

def fmt(rng, x):
    """A number as a user might type it (repr, fixed, scientific)."""
    k = rng.random()
    if k < 0.5:
        return repr(float(x))
    if k < 0.8:
        return f"{x:.4f}"
    return f"{x:.6e}"


def case(argv, family, expect=None, stdout="ok", **meta):
    if argv and argv[0] == "accuracy" and "--samples" not in argv:
        argv = [*argv, "--samples", "300"]  # a short Monte Carlo: the run's time limit
    return {"argv": [str(a) for a in argv], "family": family, "expect": expect,
            "stdout": stdout, "meta": meta}


def valid_pose(rng, d=PAPER, angle=30.0, inner=0.15):
    """A pose well inside the reach (beta, gamma in +-angle deg, z0 in the inner part)."""
    for _ in range(100):
        b, g = rng.uniform(-angle, angle), rng.uniform(-angle, angle)
        iv = reach_interval(math.radians(b), math.radians(g), d)
        if iv is None:
            continue
        lo, hi = iv
        lo = max(lo, 0.2 * d["l"])
        if hi - lo < 1e-6 * d["l"]:
            continue
        z = lo + (hi - lo) * rng.uniform(inner, 1 - inner)
        return b, g, z
    return 0.0, 0.0, 1.25 * d["l"]


def pose_cases(rng, cmd, n):
    out = []
    modes_opt = cmd in MODE_COMMANDS
    while len(out) < n:
        k = rng.random()
        js = ["--json"] if rng.random() < 0.5 else []
        if k < 0.14:  # valid interior
            b, g, z = valid_pose(rng)
            extra = []
            if modes_opt and rng.random() < 0.4:
                extra = ["--modes", ",".join(rng.choice(("out", "in")) for _ in range(4))]
            checks = {"dof": 3} if cmd == "mobility" else {}
            out.append(case([cmd, fmt(rng, b), fmt(rng, g), fmt(rng, z), *extra, *js], "valid",
                            "ok", **checks))
        elif k < 0.26:  # special numbers in one slot
            vals = [fmt(rng, v) for v in valid_pose(rng)]
            vals[rng.randrange(3)] = rng.choice(SPECIAL + MALFORMED)
            bad = any(v.lower().lstrip("+-") in ("nan", "inf", "infinity") or v in MALFORMED
                      or v in ("1e309", "-1e309") for v in vals)
            out.append(case([cmd, *vals, *js], "special-number", "error" if bad else None))
        elif k < 0.36:  # negative numbers written every way
            b, g, z = valid_pose(rng)
            b, g = -abs(b), -abs(g)
            neg = rng.choice(NEGATIVE_FORMS)
            slot = rng.randrange(3)
            vals = [f"{b:.3e}" if rng.random() < 0.5 else fmt(rng, b),
                    f"{g:.3e}" if rng.random() < 0.5 else fmt(rng, g), fmt(rng, z)]
            if slot < 2 and rng.random() < 0.5:
                vals[slot] = neg
            expect = "error" if slot == 2 and vals[2].startswith("-") else None
            if slot < 2 and vals[slot] in ("-1e3",):
                expect = "error"  # -1000 deg
            out.append(case([cmd, *vals, *js], "negative-positional", expect))
        elif k < 0.55:  # degenerate poses
            out.append(degenerate_pose_case(rng, cmd, js))
        elif k < 0.67:  # absurd designs
            out.append(absurd_design_case(rng, cmd, js))
        elif k < 0.77:  # scaled designs
            out.append(scaled_design_case(rng, cmd))
        elif k < 0.9:  # bad options
            b, g, z = valid_pose(rng)
            opt = rng.choice([["--modes", rng.choice(["foo", "out,in", "OUT", "out,,in,out", "",
                                                      "in,out,in,out,in", " out", "in;out"])],
                              ["--json", "--json"], ["--foo"], ["extra"], ["--l"],
                              ["--reading", "x"], ["--modes"], ["--H", rng.choice(["-1", "0"])],
                              ["--e1", "-250"], ["--l", "0"]])
            expect = "error"
            if opt in (["--json", "--json"], ["--H", "0"], ["--modes", " out"]):
                expect = None  # a repeated flag, no tool, a mode with a space: all fine
            if opt[0] == "--reading" and cmd == "lti":
                expect = "error"
            if opt[0] == "--H" and opt[1] == "-1":
                expect = "error"
            out.append(case([cmd, fmt(rng, b), fmt(rng, g), fmt(rng, z), *opt], "bad-option",
                            expect))
        else:  # closed / full stdout on valid commands
            b, g, z = valid_pose(rng)
            mode = rng.choice(("epipe", "enospc", "ebadf"))
            out.append(case([cmd, fmt(rng, b), fmt(rng, g), fmt(rng, z), *js], "closed-stdout",
                            None, stdout=mode))
    return out


def degenerate_pose_case(rng, cmd, js):
    d = PAPER
    kind = rng.choice(["stretched-home", "stretched-tilted", "beyond-reach", "self-motion",
                       "tiny-z0", "near-90", "huge-z0", "on-90"])
    if kind == "stretched-home":
        z = stretched_z0(d) * (1 + rng.choice([0.0, 0.0, 1e-16, -1e-16, 1e-12, -1e-12, 1e-9,
                                               -1e-9]))
        return case([cmd, rng.choice(["0", "-0", "0.0"]), "0", repr(z), *js], "degenerate-pose",
                    None, pose=kind)
    if kind == "stretched-tilted":
        b, g = rng.uniform(-40, 40), rng.uniform(-40, 40)
        iv = reach_interval(math.radians(b), math.radians(g), d)
        if iv is None:
            return case([cmd, fmt(rng, b), fmt(rng, g), "700", *js], "degenerate-pose", None,
                        pose=kind)
        z = iv[1] * (1 + rng.choice([0.0, -1e-13, -1e-10]))
        return case([cmd, repr(b), repr(g), repr(z), *js], "degenerate-pose", None, pose=kind)
    if kind == "beyond-reach":
        b, g = rng.uniform(-40, 40), rng.uniform(-40, 40)
        iv = reach_interval(math.radians(b), math.radians(g), d)
        z = (iv[1] if iv else 700.0) * (1 + rng.choice([1e-6, 1e-3, 0.1]))
        return case([cmd, repr(b), repr(g), repr(z), *js], "degenerate-pose", "error",
                    pose=kind)
    if kind == "self-motion":
        b, g = rng.uniform(-40, 40), rng.uniform(-40, 40)
        z = self_motion_z0(math.radians(b), d)
        return case([cmd, repr(b), repr(g), repr(z), *js], "degenerate-pose", None, pose=kind)
    if kind == "tiny-z0":
        z = rng.choice(["1e-300", "5e-324", "1e-9", "1e-3", "0.5"])
        return case([cmd, "0", "0", z, *js], "degenerate-pose", None, pose=kind)
    if kind == "near-90":
        b = rng.choice(["89.999", "-89.999", "89.9999999999", "0"])
        g = rng.choice(["89.999", "-89.999", "0", "60"])
        return case([cmd, b, g, "500", *js], "degenerate-pose", None, pose=kind)
    if kind == "on-90":
        b, g = rng.choice([("90", "0"), ("0", "-90"), ("-90", "90"), ("270", "0"), ("180", "0")])
        return case([cmd, b, g, "500", *js], "degenerate-pose", "error", pose=kind)
    z = rng.choice(["1e300", "1e6", "1e15"])
    return case([cmd, "0", "0", z, *js], "degenerate-pose", "error", pose=kind)


ABSURD_DESIGNS = [
    ({"l": "1e150"}, None), ({"l": "1e300"}, None), ({"l": "1e-300"}, "error"),
    ({"l": "1e12"}, None), ({"l": "0"}, "error"), ({"l": "-400"}, "error"),
    ({"e1": "1300"}, "error"), ({"e1": "1e150"}, "error"), ({"e2": "0"}, "error"),
    ({"e1": "0"}, "error"), ({"H": "-1"}, "error"), ({"H": "0"}, None), ({"H": "1e300"}, None),
    ({"l": "nan"}, "error"), ({"e2": "inf"}, "error"), ({"H": "-inf"}, "error"),
    ({"e1": "400"}, None), ({"e1": "1e-300"}, None), ({"l": "75.0000001"}, None),
    ({"l": "76", "e1": "1", "e2": "152"}, None), ({"e1": "-0"}, "error"),
]


def absurd_design_case(rng, cmd, js):
    opts, expect = rng.choice(ABSURD_DESIGNS)
    argv = [cmd]
    if cmd in POSE_COMMANDS:
        argv += ["0", "0", "500"]
    elif cmd == "fk":
        argv += ["20", "120", "40", "39.22"]
    elif cmd == "singularity":
        argv += ["--beta", "-10", "10", "--gamma", "-10", "10", "--z0", "400", "600",
                 "--step-deg", "10", "--step-mm", "50"]
    elif cmd == "workspace":
        argv += ["--step-deg", "10", "--step-mm", "20"]
    for k, v in opts.items():
        argv += [f"--{k}", v]
    return case([*argv, *js], "absurd-design", expect, design=opts)


SCALES = [1e-300, 1e-150, 1e-12, 1e-6, 2.5e-6, 1e-3, 2.0, 1e3, 2500.0, 1e6, 1e12, 1e100, 1e150,
          1e200, 1e300]
"""Scales of the paper's design: 2.5e-6 and 2500 are the ends of the design domain (l = 1e-3 and
1e6 mm), inside which the answers must not change; outside it the design must be refused."""


def scaled_design_case(rng, cmd):
    """The same mechanism and pose in other units: every angle and dimensionless output
    must be the same as for the paper's design (checked against the unscaled run)."""
    s = rng.choice(SCALES)
    d = {k: v * s for k, v in PAPER.items()}
    dargs = sum(([f"--{k}", repr(v)] for k, v in d.items()), [])
    if cmd in POSE_COMMANDS:
        b, g, z = valid_pose(rng)
        ref = [cmd, repr(b), repr(g), repr(z), "--json"]
        argv = [cmd, repr(b), repr(g), repr(z * s), *dargs, "--json"]
    elif cmd == "fk":
        b, g, z = valid_pose(rng)
        th = ik_degrees(b, g, z)
        ref = [cmd, *map(repr, th), "--json"]
        argv = [cmd, *map(repr, th), *dargs, "--json"]
    elif cmd == "singularity":
        ref = [cmd, "--beta", "-20", "20", "--gamma", "-20", "20", "--z0", "400", "640",
               "--step-deg", "10", "--step-mm", "40", "--json"]
        argv = [cmd, "--beta", "-20", "20", "--gamma", "-20", "20", "--z0", repr(400 * s),
                repr(640 * s), "--step-deg", "10", "--step-mm", repr(40 * s), *dargs, "--json"]
    else:
        ref = [cmd, "--step-deg", "10", "--step-mm", "20", "--json"]
        argv = [cmd, "--step-deg", "10", "--step-mm", repr(20 * s), *dargs, "--json"]
    return case(argv, "scaled-design", None, scaled_from=ref, scale=s)


def fk_cases(rng, n):
    out = []
    all_modes = [tuple(m) for m in __import__("itertools").product(("out", "in"), repeat=4)]
    while len(out) < n:
        k = rng.random()
        js = ["--json"] if rng.random() < 0.6 else []
        if k < 0.25:  # exact inputs of a pose, any modes, four or three inputs
            b, g, z = valid_pose(rng, angle=50, inner=0.02)
            modes = rng.choice(all_modes)
            th = ik_degrees(b, g, z, modes)
            # exact inputs state their precision: --tol far below the CLI's default 0.01 deg
            # (the rounding of Table 1), so every solution must close its loops exactly
            argv = ["fk", *map(repr, th)]
            drop = None
            if rng.random() < 0.4:
                drop = rng.randrange(1, 5)
                argv[drop] = "-"
                argv += ["--drop", str(drop)]
            out.append(case([*argv, "--tol", "1e-9", *js], "valid", "ok", pose=[b, g, z],
                            modes=modes, drop=drop, exact=True))
        elif k < 0.4:  # ill-conditioned: the all-in pose and its neighbours
            if rng.random() < 0.3:
                b, g, z = 0.0511, 2.061, 603.192
            else:
                b, g = rng.uniform(-0.5, 0.5), rng.uniform(-5, 5)
                iv = reach_interval(math.radians(b), math.radians(g), PAPER)
                z = rng.uniform(iv[0] + 1, iv[1] - 1) if iv else 603.192
            modes = ("in",) * 4 if rng.random() < 0.7 else rng.choice(all_modes)
            th = ik_degrees(b, g, z, modes)
            # half at the stated precision of exact inputs, half at the CLI's default 0.01 deg
            # (where a distinct pose within 0.01 deg of the inputs is a right answer)
            tol = ["--tol", "1e-9"] if rng.random() < 0.5 else []
            out.append(case(["fk", *map(repr, th), *tol, *js], "fk-ill-conditioned", "ok",
                            pose=[b, g, z], modes=modes, drop=None, exact=bool(tol)))
        elif k < 0.5:  # near stretched / self-motion inputs
            b, g = rng.uniform(-30, 30), rng.uniform(-30, 30)
            if rng.random() < 0.5:
                iv = reach_interval(math.radians(b), math.radians(g), PAPER)
                z = iv[1] * (1 - rng.choice([0.0, 1e-12, 1e-8, 1e-4])) if iv else 600
                kind = "stretched"
            else:
                z, kind = self_motion_z0(math.radians(b)), "self-motion"
            try:
                th = ik_degrees(b, g, z)
            except ValueError:
                continue
            out.append(case(["fk", *map(repr, th), *js], "degenerate-pose", None, pose=[b, g, z],
                            modes=("out",) * 4, drop=None, exact=True, kind=kind))
        elif k < 0.62:  # special numbers
            vals = ["20", "120", "40", "39.22"]
            vals[rng.randrange(4)] = rng.choice(SPECIAL + MALFORMED + ["1000", "-720", "361"])
            out.append(case(["fk", *vals, *js], "special-number", None))
        elif k < 0.7:  # negatives
            vals = ["20", "120", "40", "39.22"]
            vals[rng.randrange(4)] = rng.choice(NEGATIVE_FORMS)
            out.append(case(["fk", *vals, *js], "negative-positional", None))
        elif k < 0.85:  # bad options
            opt = rng.choice([["--drop", "5"], ["--drop", "0"], ["--drop", "-1"], ["--drop", "x"],
                              ["--drop", "1.5"], ["--tol", "-1"], ["--tol", "0"],
                              ["--tol", "1e300"], ["--tol", "nan"], ["--tol", "1e-300"],
                              ["--tol", "-0"], ["--drop"], ["--tol", "inf"]])
            vals = ["20", "120", "40", "39.22"]
            if opt[0] == "--drop" and len(opt) > 1 and opt[1] in "1234":
                vals[int(opt[1]) - 1] = "-"
            if rng.random() < 0.3:
                vals[rng.randrange(4)] = "-"
            expect = "error" if opt[0] == "--drop" or opt[1] in ("-1", "nan", "inf") else None
            out.append(case(["fk", *vals, *opt, *js], "bad-option", expect))
        elif k < 0.92:
            out.append(absurd_design_case(rng, "fk", js))
        elif k < 0.96:
            out.append(scaled_design_case(rng, "fk"))
        else:
            mode = rng.choice(("epipe", "enospc", "ebadf"))
            vals = rng.choice([["20", "120", "40", "39.22"], ["20", "120", "40", "80"]])
            out.append(case(["fk", *vals, *js], "closed-stdout", None, stdout=mode))
    return out


def singularity_cases(rng, n):
    out = []
    while len(out) < n:
        k = rng.random()
        js = ["--json"] if rng.random() < 0.5 else []
        if k < 0.25:  # a whole number of steps in each range (search_box requires it)
            b = rng.choice([10, 20, 40, 50])
            sd = rng.choice([s for s in (5, 10, 20, 25) if (2 * b) % s == 0])
            sm = rng.choice([20, 40, 50, 100])
            lo = rng.choice([300, 400, 450])
            hi = lo + sm * rng.randrange(1, 5)
            modes = ["--modes", rng.choice(["out", "in", "out,in,out,in"])] if rng.random() < .3 \
                else []
            out.append(case(["singularity", "--beta", str(-b), str(b), "--gamma", str(-b), str(b),
                             "--z0", str(lo), str(hi), "--step-deg", str(sd), "--step-mm",
                             str(sm), *modes, *js], "valid", "ok"))
        elif k < 0.4:  # grid size: the default box with a fine step (unbounded grids)
            step = rng.choice(["0.01", "1e-9", "0.05", "1e-300", "0.001"])
            which = rng.choice(["--step-deg", "--step-mm"])
            out.append(case(["singularity", which, step, *js], "grid-size", None))
        elif k < 0.55:  # degenerate boxes
            opt = rng.choice([["--z0", "900", "910", "--step-mm", "5"],
                              ["--z0", "1e-300", "1e300"], ["--z0", "-5", "5"],
                              ["--beta", "10", "-10"], ["--beta", "-89", "89", "--step-deg", "89"],
                              ["--beta", "-90", "90", "--step-deg", "90"],
                              ["--z0", "785.8116822750856", "785.8116822750856"],
                              ["--beta", "0", "0", "--gamma", "0", "0", "--z0", "312.2498999199199",
                               "312.2498999199199"],
                              ["--beta", "-50", "50", "--step-deg", "7"],
                              ["--z0", "400", "401", "--step-mm", "0.3"],
                              ["--beta", "-20", "20", "--step-deg", "25"]])
            out.append(case(["singularity", *opt, *js], "degenerate-pose", None))
        elif k < 0.72:
            opt = rng.choice([["--step-deg", "0"], ["--step-deg", "-1"], ["--step-mm", "0"],
                              ["--step-deg", "nan"], ["--step-mm", "inf"], ["--modes", "foo"],
                              ["--beta", "1"], ["--beta", "nan", "5"], ["--z0", "-1e3", "5"],
                              ["--beta", "-1e1", "1e1", "--step-deg", "10"], ["--foo"],
                              ["extra"]])
            expect = "error" if opt[0] in ("--step-deg", "--step-mm", "--modes", "--foo",
                                           "extra") or "nan" in opt else None
            if opt == ["--beta", "-1e1", "1e1", "--step-deg", "10"]:
                expect = "ok"
            out.append(case(["singularity", *opt, *js], "bad-option", expect))
        elif k < 0.85:
            out.append(absurd_design_case(rng, "singularity", js))
        elif k < 0.93:
            out.append(scaled_design_case(rng, "singularity"))
        else:
            mode = rng.choice(("epipe", "enospc", "ebadf"))
            out.append(case(["singularity", "--beta", "-10", "10", "--gamma", "-10", "10",
                             "--z0", "400", "600", "--step-deg", "10", "--step-mm", "50", *js],
                            "closed-stdout", None, stdout=mode))
    return out


def workspace_cases(rng, n):
    out = []
    while len(out) < n:
        k = rng.random()
        js = ["--json"] if rng.random() < 0.5 else []
        if k < 0.25:
            argv = ["workspace", "--step-deg", str(rng.choice([5, 10, 12.5, 25])), "--step-mm",
                    str(rng.choice([10, 20, 50]))]
            if rng.random() < 0.3:
                argv += ["--limit-deg", str(rng.choice([30, 45, 50, 60]))]
            if rng.random() < 0.2:
                argv += ["--margin-deg", str(rng.choice([0, 1, 5, 20]))]
            out.append(case([*argv, *js], "valid", "ok"))
        elif k < 0.4:
            step = rng.choice([["--step-deg", "0.01"], ["--step-deg", "1e-9"],
                               ["--step-mm", "1e-6"], ["--step-deg", "0.15"],
                               ["--step-deg", "1e-300"], ["--box", "wide", "--step-deg", "0.5"],
                               ["--z0-max", "1e300"], ["--z0-min", "1e-300", "--step-mm", "1"]])
            out.append(case(["workspace", *step, *js], "grid-size", None))
        elif k < 0.6:
            opt = rng.choice([["--limit-deg", "90"], ["--limit-deg", "89.9999"],
                              ["--limit-deg", "1e-9"], ["--margin-deg", "90"],
                              ["--margin-deg", "89.99"], ["--margin-deg", "-1"],
                              ["--margin-deg", "1e9"], ["--z0-min", "785.8116822750856"],
                              ["--z0-min", "900"], ["--z0-max", "10"],
                              ["--z0-min", "600", "--z0-max", "500"], ["--box", "wide"],
                              ["--z0-min", "-5"], ["--z0-min", "0"]])
            expect = None
            if opt in (["--margin-deg", "-1"], ["--margin-deg", "1e9"], ["--margin-deg", "90"],
                       ["--z0-min", "-5"], ["--z0-min", "0"]):
                expect = "error"
            out.append(case(["workspace", "--step-deg", "10", "--step-mm", "20", *opt, *js],
                            "degenerate-pose", expect))
        elif k < 0.75:
            opt = rng.choice([["--step-deg", "0"], ["--step-deg", "-1"], ["--step-mm", "nan"],
                              ["--limit-deg", "0"], ["--limit-deg", "-5"], ["--limit-deg", "91"],
                              ["--limit-deg", "nan"], ["--box", "foo"], ["--modes", "in"],
                              ["--foo"], ["extra"], ["--limit-deg", "-1e1"],
                              ["--z0-min", "-1e3"]])
            expect = "error"
            out.append(case(["workspace", "--step-deg", "10", "--step-mm", "20", *opt, *js],
                            "bad-option", expect))
        elif k < 0.86:
            out.append(absurd_design_case(rng, "workspace", js))
        elif k < 0.94:
            out.append(scaled_design_case(rng, "workspace"))
        else:
            mode = rng.choice(("epipe", "enospc", "ebadf"))
            out.append(case(["workspace", "--step-deg", "10", "--step-mm", "20", *js],
                            "closed-stdout", None, stdout=mode))
    return out


def design_cases(rng, cmd, n):
    """The design commands: coarse grids (a whole workspace per design), grid sizes, bad
    options, absurd designs (``design`` only: ``atlas`` takes ratios of its own box)."""
    coarse = ["--angle-step-deg", "10", "--length-step", "0.2"]
    out = []
    while len(out) < n:
        k = rng.random()
        js = ["--json"] if rng.random() < 0.5 else []
        size = ["--n", str(rng.choice([1, 2]))] if cmd == "atlas" else []
        if k < 0.3:
            argv = [cmd, "--angle-step-deg", str(rng.choice([8, 10])), "--length-step",
                    str(rng.choice([0.15, 0.2])), *size]
            if rng.random() < 0.3:
                argv += ["--limit-deg", str(rng.choice([40, 50, 70]))]
            if rng.random() < 0.3:
                argv += ["--reading", rng.choice(["ends", "base", "ujoint", "middle"])]
            out.append(case([*argv, *js], "valid", "ok"))
        elif k < 0.45:
            step = rng.choice([["--angle-step-deg", "1e-9"], ["--length-step", "1e-9"],
                               ["--angle-step-deg", "0.01", "--length-step", "0.001"],
                               ["--max-poses", "10", *coarse]])
            out.append(case([cmd, *step, *size, *js], "grid-size", None))
        elif k < 0.7:
            opt = rng.choice([["--angle-step-deg", "0"], ["--angle-step-deg", "-5"],
                              ["--length-step", "nan"], ["--length-step", "5"],
                              ["--limit-deg", "0"], ["--limit-deg", "91"], ["--reading", "x"],
                              ["--foo"], ["extra"], ["--max-poses", "0"]]
                             + ([["--n", "0"], ["--n", "-2"], ["--n", "1000000000"],
                                 ["--n", "x"], ["--workers", "0"], ["--front-reading", "x"]]
                                if cmd == "atlas" else []))
            out.append(case([cmd, *coarse, *size, *opt, *js], "bad-option", "error"))
        elif k < 0.88 and cmd == "design":
            out.append(absurd_design_case(rng, cmd, [*coarse, *js]))
        else:
            mode = rng.choice(("epipe", "enospc", "ebadf"))
            out.append(case([cmd, *coarse, *size, *js], "closed-stdout", None, stdout=mode))
    return out


def simple_cases(rng, cmd, n):
    out = []
    variants = [([cmd], "valid", "ok"), ([cmd, "--json"], "valid", "ok"),
                ([cmd, "extra"], "usage", "error"), ([cmd, "--foo"], "usage", "error"),
                ([cmd, "--json", "--json"], "usage", None), ([cmd, "-5"], "usage", "error"),
                ([cmd, "-h"], "usage", None)]
    while len(out) < n:
        argv, family, expect = rng.choice(variants)
        mode = "ok"
        if rng.random() < 0.3:
            mode, family = rng.choice(("epipe", "enospc", "ebadf")), "closed-stdout"
        out.append(case(argv, family, expect, stdout=mode))
    return out


def export_cases(rng, n):
    """export --mjcf: valid poses, special numbers, an unreachable pose, an absurd design,
    a missing format flag, -o into a temporary directory or somewhere unwritable, closed
    stdouts."""
    out = []
    where = tempfile.mkdtemp(prefix="urr2rru-fuzz-export-")
    while len(out) < n:
        b, g, z = valid_pose(rng)
        pose = ["--pose", fmt(rng, b), fmt(rng, g), fmt(rng, z)]
        k = rng.random()
        if k < 0.3:
            argv, family, expect = ["export", "--mjcf", *pose], "valid", "ok"
        elif k < 0.45:
            pose[rng.randrange(1, 4)] = rng.choice(SPECIAL + MALFORMED)
            argv, family, expect = ["export", "--mjcf", *pose], "special-number", None
        elif k < 0.55:
            argv, family, expect = ["export", "--mjcf", "--pose", "0", "0", "2000"], \
                "degenerate-pose", "error"
        elif k < 0.75:
            target, expect = rng.choice(((os.path.join(where, f"m{len(out)}.xml"), "ok"),
                                         ("/nonexistent-directory/m.xml", "error"),
                                         ("/", "error")))
            argv, family = ["export", "--mjcf", *pose, "-o", target], "valid"
        elif k < 0.85:
            argv, family, expect = ["export", *pose], "usage", "error"
        else:
            argv, family, expect = ["export", "--mjcf", "--e1", "1300"], "absurd-design", "error"
        mode = "ok"
        if "-o" not in argv and rng.random() < 0.2:
            mode, family = rng.choice(("epipe", "enospc", "ebadf")), "closed-stdout"
        out.append(case(argv, family, expect, stdout=mode))
    return out


def top_level_cases():
    return [case(a, "usage", e) for a, e in [
        ([], "error"), (["--help"], None), (["-h"], None), (["bogus"], "error"),
        (["--version"], None), (["--json"], "error"), (["IK", "0", "0", "500"], "error"),
        (["ik", "-h"], None), (["fk", "--help"], None), (["workspace", "-h"], None),
        (["ik"], "error"), (["fk", "1", "2", "3"], "error"), (["-5"], "error"), ([""], "error"),
        (["ik", "0", "0", "500", "--modes=in"], "ok"), (["ik", "--", "-5", "-5", "500"], None),
        (["lti", "0", "0", "500", "--reading", "best-combination"], "ok"),
        (["ik", "0", "0", "500", "--json", "--l=1e150"], None),
        (["singularity", "--step-deg"], "error"), (["workspace", "--box"], "error")]]


BAD_THREADS = ["", "abc", "1.5", "1e3", "0", "-1", " "]


def edge_cases(rng, n):
    """Issue 23's families: rounded FK inputs of well-conditioned poses (must be found at
    the default 0.01 deg), exact inputs of near-folded poses (a design with e1 > e2, r/2l
    1e-4..1e-8) and near the self-motion (never an empty answer: exit 0, or 1 with the
    self-motion line), a bad URR2RRU_THREADS (one line, status 2), steps below 1e-300 and
    values near the largest double (one line, no warning)."""
    out = []
    all_modes = [tuple(m) for m in __import__("itertools").product(("out", "in"), repeat=4)]
    fold = {"l": 400.0, "e1": 300.0, "e2": 250.0, "H": 50.0}
    fold_args = ["--l", "400", "--e1", "300", "--e2", "250"]
    while len(out) < n:
        k = rng.random()
        if k < 0.3:
            b, g, z = valid_pose(rng, angle=40, inner=0.1)
            modes = rng.choice(all_modes)
            try:
                th = ik_degrees(b, g, z, modes)
            except ValueError:
                continue
            out.append(case(["fk", *(f"{v:.2f}" for v in th), "--json"], "fk-rounded", "ok",
                            pose=[b, g, z], modes=modes, drop=None, exact=False))
        elif k < 0.45:
            rel = 10.0 ** rng.uniform(-8, -4)
            ang = rng.uniform(0, 2 * math.pi)
            h, v = rel * 800 * math.cos(ang), rel * 800 * math.sin(ang)
            g = math.acos((fold["e2"] - h) / fold["e1"])
            w = v + fold["e1"] * math.sin(g)
            b = rng.uniform(-0.4, 0.4)
            modes = rng.choice(all_modes)
            try:
                th = ik_degrees(math.degrees(b), math.degrees(g), w * math.cos(b), modes, fold)
            except ValueError:
                continue
            out.append(case(["fk", *map(repr, th), "--tol", "1e-9", *fold_args, "--json"],
                            "fk-near-fold", "ok"))
        elif k < 0.55:
            b = rng.uniform(-30, 30)
            z = self_motion_z0(math.radians(b)) + 10.0 ** rng.uniform(-9, -6)
            modes = rng.choice([("in", "out", "out", "out"), ("out",) * 4])
            th = ik_degrees(b, 0.0, z, modes)
            argv = ["fk", *map(repr, th), "--tol", "1e-9", "--json"]
            if rng.random() < 0.3:
                argv[1] = "-"
                argv += ["--drop", "1"]
            out.append(case(argv, "fk-near-self-motion", None, nonempty=True))
        elif k < 0.7:
            cmd = rng.choice([["ik", "5", "-10", "550"], ["singularity", "--step-deg", "10",
                                                          "--step-mm", "100"],
                              ["workspace", "--step-deg", "10", "--step-mm", "100"],
                              ["fk", "20", "120", "40", "39.22"], ["claims"]])
            out.append(case(cmd, "environment", "error", env={
                "URR2RRU_THREADS": rng.choice(BAD_THREADS)}))
        elif k < 0.85:
            tiny = rng.choice(["5e-324", "1e-310", "1e-308", "2.2e-308"])
            argv = rng.choice([["design", "--length-step", tiny],
                               ["design", "--angle-step-deg", tiny],
                               ["atlas", "--angle-step-deg", tiny],
                               ["workspace", "--step-mm", tiny],
                               ["workspace", "--limit-deg", tiny],
                               ["singularity", "--step-deg", tiny],
                               ["ik", "5", "-10", tiny]])
            out.append(case(argv, "denormal", "error"))
        else:
            huge = rng.choice(["1.7976931348623157e308", "1e308", "8.98846567431158e307"])
            argv = rng.choice([["ik", "5", "-10", huge], ["lti", "5", "-10", huge],
                               ["jacobian", "5", "-10", huge], ["mobility", "5", "-10", huge],
                               ["design", "--max-poses", huge, "--angle-step-deg", "10",
                                "--length-step", "0.2"],
                               ["fk", "20", "120", "40", "39.22", "--l", huge]])
            out.append(case(argv, "huge", None))
    return out


def generate(seed=12, total=2350):
    """Every subcommand, every family; about ``total`` cases, deterministic for a seed."""
    rng = random.Random(seed)
    share = {"ik": 0.15, "fk": 0.16, "lti": 0.13, "jacobian": 0.13, "mobility": 0.13,
             "stiffness": 0.04, "accuracy": 0.04, "singularity": 0.1, "workspace": 0.1,
             "design": 0.02, "atlas": 0.01, "errata": 0.02, "claims": 0.02, "export": 0.02}
    cases = []
    for cmd, frac in share.items():
        n = max(20, int(total * frac))
        if cmd in POSE_COMMANDS:
            cases += pose_cases(rng, cmd, n)
        elif cmd == "fk":
            cases += fk_cases(rng, n)
        elif cmd == "singularity":
            cases += singularity_cases(rng, n)
        elif cmd == "workspace":
            cases += workspace_cases(rng, n)
        elif cmd in ("design", "atlas"):
            cases += design_cases(rng, cmd, n)
        elif cmd == "export":
            cases += export_cases(rng, n)
        else:
            cases += simple_cases(rng, cmd, n)
    cases += top_level_cases()
    cases += edge_cases(rng, max(40, int(total * 0.06)))
    for i, c in enumerate(cases):
        c["id"] = i
    return cases


# ---------------------------------------------------------------------------
# Oracles for "wrong answer"
# ---------------------------------------------------------------------------

FK_BOUND = 12
"""Most solutions of the forward problem: three inputs give a degree-6 resultant in the
shared angle and two values of the other angle per root (6 x 2 = 12); four inputs give a
subset of the solutions of any three of them (<= 12; generically 1)."""


def _fk_checks(meta):
    def check(outcome):
        if meta.get("nonempty") and outcome.status == 1 and "no pose" in outcome.stderr:
            return "an empty answer near the self-motion (neither the pose nor its error)"
        doc = H.json_document(outcome)
        if doc is None:
            return None
        sols = doc.get("solutions", [])
        if len(sols) > FK_BOUND:
            return f"{len(sols)} solutions > the bound {FK_BOUND}"
        tol = doc.get("tol_deg")
        # a near-folded branch's input is lost in the round-off of the pose: such a
        # solution is certified by its closed loops (closure at round-off), not its residual
        loose = [s for s in sols if tol is not None and s.get("residual_deg") is not None
                 and s["residual_deg"] > tol * (1 + 1e-9)
                 and not (s.get("closure_mm") is not None and s["closure_mm"] <= 1e-9)]
        if loose:
            return f"a solution reproduces the inputs to {loose[0]['residual_deg']:.3g} deg " \
                   f"> the stated precision {tol:g} deg"
        if meta.get("exact") and meta.get("kind") is None:
            b, g, z = meta["pose"]
            near = [s for s in sols if abs(s["beta_deg"] - b) < 1e-5
                    and abs(s["gamma_deg"] - g) < 1e-5 and abs(s["z0_mm"] - z) < 1e-4]
            if not near:
                return f"the generating pose {meta['pose']} is not among the {len(sols)} solutions"
            worst = max(s["closure_mm"] for s in sols if s.get("closure_mm") is not None)
            if worst > 1e-6:
                return f"a returned solution does not close its loops: closure {worst:.3g} mm " \
                       f"(exact inputs)"
        return None
    return check


def _same(a, b, tol):
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k], tol) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y, tol) for x, y in zip(a, b, strict=True))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if not (math.isfinite(a) and math.isfinite(b)):
            return (a != a and b != b) or a == b
        return abs(a - b) <= tol * max(1.0, abs(a), abs(b))
    return a == b


SCALE_FREE = {"ik": ("theta_deg", "proximal_deg", "joint_deg"),
              "lti": ("lambda", "eta", "Gamma", "subsets", "oci", "theta", "best_subset"),
              "mobility": ("dof", "common_constraints", "redundant_constraints",
                           "claimed_motions_allowed"),
              "jacobian": ("theta_deg", "joint_deg"),
              "fk": ("solutions:beta_deg", "solutions:gamma_deg", "solutions:modes"),
              "singularity": ("reachable_poses",),
              "workspace": ("variants:*:points",)}


def _scale_free_values(cmd, doc):
    values = {}
    for key in SCALE_FREE.get(cmd, ()):
        if ":" in key:
            head, *rest = key.split(":")
            part = doc.get(head)
            if isinstance(part, list):
                values[key] = [s.get(rest[0]) for s in part]
            elif isinstance(part, dict):
                values[key] = {k: v.get(rest[-1]) for k, v in part.items()}
        else:
            values[key] = doc.get(key)
    return values


def _scale_checks(meta, reference):
    def check(outcome):
        cmd = outcome.argv[0]
        if not reference.returned or reference.status != 0:
            return None  # the unscaled run failed: judged on its own
        doc, ref = H.json_document(outcome), H.json_document(reference)
        if doc is None or ref is None:
            return None
        got, want = _scale_free_values(cmd, doc), _scale_free_values(cmd, ref)
        if not _same(got, want, 1e-6):
            bad = [k for k in want if not _same(got.get(k), want[k], 1e-6)]
            return f"scale {meta['scale']:g} changes {', '.join(bad)}: " \
                   f"{str(got.get(bad[0]))[:80]} vs {str(want[bad[0]])[:80]} unscaled"
        return None
    return check


def _dof_check(outcome):
    doc = H.json_document(outcome)
    if doc is not None and doc.get("dof") != 3:
        return f"dof = {doc.get('dof')} at a regular pose (3 expected, eq 7)"
    return None


def checks_for(c, run_reference):
    meta = c["meta"]
    argv = c["argv"]
    out = []
    if "scaled_from" in meta:
        out.append(_scale_checks(meta, run_reference(meta["scaled_from"])))
    if argv and argv[0] == "fk":
        out.append(_fk_checks(meta))
    if meta.get("dof") == 3:
        out.append(_dof_check)
    return out


def in_design_domain(scale):
    """Is the paper's design scaled by ``scale`` inside the documented design domain
    (urr2rru.geometry.DESIGN_LENGTH_RANGE; the ratios do not change with the scale)?"""
    try:
        from urr2rru.geometry import DESIGN_LENGTH_RANGE
    except ImportError:  # a version without a stated domain: every scale must work
        return True
    low, high = DESIGN_LENGTH_RANGE
    return low <= PAPER["l"] * scale <= high


def judge_case(c, outcome, run_reference):
    """Failure classes of one case."""
    checks = checks_for(c, run_reference)
    if "scaled_from" in c["meta"] and not in_design_domain(c["meta"]["scale"]):
        # outside the documented domain the design must be refused, naming the domain
        found = H.judge(outcome, "error")
        if outcome.returned and outcome.status == 2 and "design domain" not in outcome.stderr:
            found["misleading message"] = ("scale outside the design domain refused without "
                                           f"naming it: {outcome.stderr.strip()[:160]}")
        return found
    if "scaled_from" in c["meta"]:
        ref = run_reference(c["meta"]["scaled_from"])
        # a scaled design is the same mechanism: it must succeed where the paper's does
        if ref.returned and ref.status == 0 and "--json" in c["argv"]:
            found = H.judge(outcome, "ok", checks)
            if "wrong exit code" in found:
                found["wrong answer"] = (f"scale {c['meta']['scale']:g}: refused (exit "
                                         f"{outcome.status}) where the unscaled design answers: "
                                         f"{outcome.stderr.strip()[:160]}")
                del found["wrong exit code"]
            return found
    return H.judge(outcome, c["expect"], checks)


# ---------------------------------------------------------------------------
# Running: a forked worker, supervised
# ---------------------------------------------------------------------------

def _worker(cases, start, timeout, wfd):
    refs = {}

    def run_reference(argv):
        key = tuple(argv)
        if key not in refs:
            refs[key] = H.run_main(argv, timeout=timeout)
        return refs[key]

    with os.fdopen(wfd, "w", buffering=1) as pipe:
        for c in cases[start:]:
            pipe.write(json.dumps({"start": c["id"]}) + "\n")
            env = c["meta"].get("env") or {}
            saved = {k: os.environ.get(k) for k in env}
            os.environ.update(env)
            try:
                o = H.run_main(c["argv"], stdout=c["stdout"], timeout=timeout)
            finally:
                for key, value in saved.items():
                    if value is None:
                        os.environ.pop(key, None)
                    else:
                        os.environ[key] = value
            try:
                found = judge_case(c, o, run_reference)
            except Exception:  # a bug of this tool, not of urr2rru: stop loudly
                import traceback
                pipe.write(json.dumps({"harness_error": traceback.format_exc(),
                                       "id": c["id"]}) + "\n")
                break
            pipe.write(json.dumps({
                "id": c["id"], "status": o.status, "seconds": round(o.seconds, 4),
                "failures": found, "exception": o.exception,
                "where": o.where, "stderr": o.stderr[:300], "stdout_head": o.stdout[:160],
            }) + "\n")
    os._exit(0)


def run_all(cases, timeout, log=sys.stderr):
    """Run every case; returns {id: result}. Hangs past the in-process timer and dead
    workers are recorded as "hang" and the worker is replaced."""
    results = {}
    start = 0
    t0 = time.perf_counter()
    while start < len(cases):
        rfd, wfd = os.pipe()
        pid = os.fork()
        if pid == 0:  # worker
            os.close(rfd)
            try:
                _worker(cases, start, timeout, wfd)
            finally:
                os._exit(3)
        os.close(wfd)
        buf, current = b"", None
        with os.fdopen(rfd, "rb", buffering=0) as pipe:
            while True:
                ready, _, _ = select.select([pipe], [], [], timeout + 30)
                if not ready:  # stalled beyond the in-process timer
                    os.kill(pid, 9)
                    break
                chunk = pipe.read(65536)
                if not chunk:
                    break
                buf += chunk
                *lines, buf = buf.split(b"\n")
                for line in lines:
                    msg = json.loads(line)
                    if "harness_error" in msg:
                        os.waitpid(pid, 0)
                        raise RuntimeError(f"fuzz_cli: judging case {msg['id']} failed:\n"
                                           + msg["harness_error"])
                    if "start" in msg:
                        current = msg["start"]
                        if current % 200 == 0:
                            print(f"  {current}/{len(cases)} cases, "
                                  f"{time.perf_counter() - t0:.0f} s", file=log)
                    else:
                        results[msg["id"]] = msg
                        current = None
        _, wstatus = os.waitpid(pid, 0)
        if current is None:
            break  # the worker finished every case
        results[current] = {"id": current, "status": None, "seconds": None,
                            "failures": {"hang": f"worker stalled or died (wait status "
                                                 f"{wstatus})"},
                            "exception": None, "where": None, "stderr": "", "stdout_head": ""}
        start = current + 1
    return results


def signature(cls, r):
    """What distinguishes one failure from another of the same class: the exception type
    and where it was raised, or the first words of the detail."""
    detail = r["failures"][cls]
    if cls in ("traceback", "non-package exception") and r.get("exception"):
        exc = r["exception"].split(":")[0]
        return f"{exc} at {r.get('where')}"
    words = "".join(ch if not ch.isdigit() else "#" for ch in detail)
    return " ".join(words.split()[:7])


def summarise(cases, results, seconds):
    by_id = {c["id"]: c for c in cases}
    classes = Counter()
    per_command = defaultdict(lambda: {"cases": 0, "failing": 0, "classes": Counter()})
    per_family = defaultdict(lambda: {"cases": 0, "failing": 0})
    reproducer = {}
    signatures = defaultdict(lambda: {"count": 0, "argv": None, "stdout": None, "detail": None})
    for i, r in results.items():
        c = by_id[i]
        cmd = c["argv"][0] if c["argv"] and c["argv"][0] in COMMANDS else "(top level)"
        pc, pf = per_command[cmd], per_family[c["family"]]
        pc["cases"] += 1
        pf["cases"] += 1
        if not r["failures"]:
            continue
        pc["failing"] += 1
        pf["failing"] += 1
        for cls in r["failures"]:
            classes[cls] += 1
            pc["classes"][cls] += 1
            key = (len(c["argv"]), len(" ".join(c["argv"])), c["stdout"] != "ok")
            if cls not in reproducer or key < reproducer[cls][0]:
                reproducer[cls] = (key, c, r)
            s = signatures[(cls, signature(cls, r))]
            s["count"] += 1
            if s["argv"] is None or key < s["key"]:
                s.update(argv=c["argv"], stdout=c["stdout"], detail=r["failures"][cls], key=key)
    failing = sum(1 for r in results.values() if r["failures"])
    return {
        "cases": len(results), "failing_cases": failing, "seconds": round(seconds, 1),
        "classes": {k: {"count": classes.get(k, 0), "meaning": H.CLASSES[k]} for k in H.CLASSES},
        "per_command": {k: {"cases": v["cases"], "failing": v["failing"],
                            "classes": dict(v["classes"])} for k, v in sorted(per_command.items())},
        "per_family": {k: dict(v) for k, v in sorted(per_family.items())},
        "reproducers": {cls: {"argv": c["argv"], "stdout": c["stdout"],
                              "command": "urr2rru " + " ".join(c["argv"]),
                              "detail": r["failures"][cls], "stderr": r.get("stderr", "")[:300]}
                        for cls, (_, c, r) in sorted(reproducer.items(),
                                                     key=lambda kv: list(H.CLASSES).index(kv[0]))},
        "signatures": sorted(({"class": cls, "signature": sig, "count": s["count"],
                               "command": "urr2rru " + " ".join(s["argv"]), "stdout": s["stdout"],
                               "detail": s["detail"]}
                              for (cls, sig), s in signatures.items()),
                             key=lambda s: (list(H.CLASSES).index(s["class"]), -s["count"])),
    }


def print_summary(summary, file=sys.stdout):
    p = lambda *a: print(*a, file=file)  # noqa: E731
    p(f"{summary['cases']} command lines, {summary['failing_cases']} failing, "
      f"{summary['seconds']} s")
    p("\nfailures per class (a run may be in several):")
    for k, v in summary["classes"].items():
        p(f"  {v['count']:5d}  {k}")
    p("\nper subcommand: cases / failing / by class")
    for k, v in summary["per_command"].items():
        cls = ", ".join(f"{c} {n}" for c, n in sorted(v["classes"].items(), key=lambda x: -x[1]))
        p(f"  {k:12s} {v['cases']:5d} {v['failing']:5d}  {cls}")
    p("\nper input family: cases / failing")
    for k, v in summary["per_family"].items():
        p(f"  {k:20s} {v['cases']:5d} {v['failing']:5d}")
    p("\nminimal reproducer per class:")
    for cls, r in summary["reproducers"].items():
        tail = "" if r["stdout"] == "ok" else f"   [stdout: {r['stdout']}]"
        p(f"  {cls}: {r['command']}{tail}\n      {r['detail'][:200]}")


def _report_text(report):
    """The report as JSON: the summary indented, one compact line per run."""
    head = {k: v for k, v in report.items() if k != "runs"}
    text = json.dumps(head, indent=1, ensure_ascii=False)[:-2]
    runs = ",\n  ".join(json.dumps(r, ensure_ascii=False, separators=(",", ":"))
                        for r in report["runs"])
    return f'{text},\n "runs": [\n  {runs}\n ]\n}}\n'


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=12)
    ap.add_argument("--cases", type=int, default=2350, help="about this many command lines")
    ap.add_argument("--timeout", type=float, default=30.0,
                    help="per run [s] (the largest grid the fuzz lets through, 8e6 poses, "
                         "takes about 10 s on a loaded 2-core machine)")
    ap.add_argument("--out", default=str(ROOT / "build" / "fuzz_report.json"))
    args = ap.parse_args(argv)
    cases = generate(args.seed, args.cases)
    print(f"{len(cases)} command lines (seed {args.seed}); warming up (errata registry) ...",
          file=sys.stderr)
    H.run_main(["errata"], timeout=600)  # the registry's sympy derivations: once, untimed
    t0 = time.perf_counter()
    results = run_all(cases, args.timeout)
    summary = summarise(cases, results, time.perf_counter() - t0)
    report = {"tool": "tools/fuzz_cli.py", "seed": args.seed, "timeout_s": args.timeout,
              "memory_headroom_bytes": H.MEMORY_HEADROOM, "summary": summary,
              "runs": [{"argv": c["argv"], "stdout": c["stdout"], "family": c["family"],
                        "expect": c["expect"], "status": results[c["id"]]["status"],
                        "seconds": results[c["id"]]["seconds"],
                        "failures": results[c["id"]]["failures"]}
                       for c in cases if c["id"] in results]}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(_report_text(report))
    print_summary(summary)
    print(f"\nreport: {out}")
    return 1 if summary["failing_cases"] else 0


if __name__ == "__main__":
    sys.exit(main())
