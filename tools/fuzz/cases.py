"""Command lines for the CLI fuzz (``tools/fuzz_cli.py``): every subcommand and every
class of hostile input of issue 12, deterministic for a seed (:func:`generate`)."""

from __future__ import annotations

import itertools
import math
import os
import random
import tempfile

import numpy as np

import cli_harness as H

PAPER = H.PAPER
COMMANDS = ("ik", "fk", "lti", "jacobian", "mobility", "stiffness", "accuracy", "statics",
            "singularity", "workspace", "design", "atlas", "indices", "optimize", "errata",
            "claims", "export", "(top level)")
POSE_COMMANDS = ("ik", "lti", "jacobian", "mobility", "stiffness", "accuracy", "statics")
MODE_COMMANDS = ("ik", "jacobian", "singularity", "mobility", "statics")
FAMILIES = ("valid", "special-number", "negative-positional", "degenerate-pose",
            "fk-ill-conditioned", "absurd-design", "scaled-design", "bad-option", "grid-size",
            "closed-stdout", "usage", "fk-rounded", "fk-near-fold", "fk-near-self-motion",
            "environment", "denormal", "huge", "fk-certify", "statics-load", "optimize")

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


def certify_cases(rng, n):
    """``fk --certify`` (issue 27): exact inputs of random poses (any modes, four inputs or a
    drop), poses next to the fold (beta ~ 0, z0 ~ 643 mm: not certified or certified), and
    the hostile inputs of ``fk`` (NaN and malformed inputs, a dropped input still given, a
    missing input without --drop, unassemblable sets, bad options), JSON or not."""
    all_modes = list(itertools.product(("out", "in"), repeat=4))
    out = []
    while len(out) < n:
        k = rng.random()
        js = ["--json"] if rng.random() < 0.7 else []
        if k < 0.4:  # exact inputs: the generating pose in exactly one box where certified
            b, g, z = valid_pose(rng, angle=40, inner=0.05)
            modes = rng.choice(all_modes)
            try:
                th = ik_degrees(b, g, z, modes)
            except ValueError:
                continue
            argv, drop = ["fk", *map(repr, th)], None
            if rng.random() < 0.5:
                drop = rng.randrange(1, 5)
                argv[drop] = "-" if rng.random() < 0.7 else argv[drop]  # or still given
                argv += ["--drop", str(drop)]
            out.append(case([*argv, "--tol", "1e-9", "--certify", *js], "fk-certify", "ok",
                            pose=[b, g, z], modes=modes, drop=drop, exact=True, certify=True))
        elif k < 0.55:  # next to the forward-singular line
            b = rng.choice([0.0, 1e-10, 1e-6, 1e-3]) * rng.choice([-1, 1])
            z = 643.0079125171119 + rng.choice([0.0, 1e-9, 1e-6, 1e-3, 0.1]) * rng.choice([-1, 1])
            th = ik_degrees(b, rng.uniform(-15, 15), z)
            argv = ["fk", *map(repr, th)]
            drop = rng.choice([None, 1, 2, 3, 4])
            if drop:
                argv[drop] = "-"
                argv += ["--drop", str(drop)]
            out.append(case([*argv, "--certify", *js], "fk-certify", "ok", certify=True,
                            near_fold=True))
        elif k < 0.7:  # special numbers and malformed inputs: refused as fk refuses them
            vals = ["20", "120", "40", "39.22"]
            vals[rng.randrange(4)] = rng.choice(SPECIAL[:8] + MALFORMED + ["400", "-720"])
            out.append(case(["fk", *vals, "--certify", *js], "fk-certify", None, certify=True))
        elif k < 0.8:  # a dropped input given anyway (ignored), or NaN where it is dropped
            drop = rng.randrange(1, 5)
            vals = ["20", "120", "40", "39.22"]
            vals[drop - 1] = rng.choice(["77", "nan", "-", "1e300"])
            out.append(case(["fk", *vals, "--drop", str(drop), "--certify", *js], "fk-certify",
                            None, certify=True))
        elif k < 0.9:  # unassemblable sets: exit 1, certified zero
            vals = rng.choice([["20", "120", "40", "80"], ["0", "180", "0", "90"],
                               ["89", "91", "-89", "-89"]])
            out.append(case(["fk", *vals, "--certify", *js], "fk-certify", None, certify=True))
        else:  # bad options and a missing input without --drop
            opt = rng.choice([["--drop", "5"], ["--tol", "-1"], ["--tol", "nan"], [],
                              ["--drop", "0"]])
            vals = ["20", "-", "40", "80"] if not opt else ["20", "120", "40", "39.22"]
            out.append(case(["fk", *vals, *opt, "--certify", *js], "fk-certify", "error",
                            certify=True))
    return out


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
    from fuzz.beyond import optimize_cases  # beyond.py imports this module's helpers
    from fuzz.beyond import statics_load_cases
    rng = random.Random(seed)
    share = {"ik": 0.15, "fk": 0.16, "lti": 0.13, "jacobian": 0.13, "mobility": 0.13,
             "stiffness": 0.04, "accuracy": 0.04, "statics": 0.04, "singularity": 0.1,
             "workspace": 0.1, "design": 0.02, "atlas": 0.01, "indices": 0.01,
             "optimize": 0.01, "errata": 0.02, "claims": 0.02, "export": 0.02}
    cases = []
    for cmd, frac in share.items():
        n = max(20, int(total * frac))
        if cmd in POSE_COMMANDS:
            cases += pose_cases(rng, cmd, n)
            if cmd == "statics":
                cases += statics_load_cases(rng, n)
        elif cmd == "optimize":
            cases += optimize_cases(rng, n)
        elif cmd == "fk":
            cases += fk_cases(rng, n)
            cases += certify_cases(rng, max(20, n // 3))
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


