"""Command lines of the commands beyond the paper's sections for the CLI fuzz: the load
options of ``statics``, the index list (``indices``) and the optimizer (``optimize``), with
the pose families of :func:`fuzz.cases.pose_cases` for ``statics`` (see :func:`generate`
there)."""

from __future__ import annotations

from fuzz.cases import SPECIAL
from fuzz.cases import case
from fuzz.cases import fmt
from fuzz.cases import valid_pose

LOADS = [
    # (options, expect): None where either answer is right (only the contract is judged)
    (["--force", "0", "0", "-98.066"], "ok"), (["--force", "10", "-20", "5"], "ok"),
    (["--force", "0", "0", "0"], "ok"), (["--moment", "0", "0", "1e3"], "ok"),
    (["--at", "o"], "ok"), (["--at", "tip", "--moment", "1", "2", "3"], "ok"),
    (["--tau-max", "1e4"], "ok"), (["--tau-max", "1"], "error"),
    (["--tau-max", "1", "--preload-min", "0.5"], "ok"), (["--preload-min", "0"], None),
    (["--preload-min", "4e4"], None), (["--tau-max", "1000", "--preload-min", "2000"], None),
    (["--force", "nan", "0", "0"], "error"), (["--force", "inf", "0", "0"], "error"),
    (["--force", "1e308", "0", "0"], "error"), (["--moment", "0", "-inf", "0"], "error"),
    (["--force", "1", "2"], "error"), (["--force", "x", "0", "0"], "error"),
    (["--tau-max", "0"], "error"), (["--tau-max", "-5"], "error"),
    (["--tau-max", "1e200"], "error"), (["--tau-max", "nan"], "error"),
    (["--preload-min", "-1"], "error"), (["--preload-min", "nan"], "error"),
    (["--at", "D"], "error"), (["--at"], "error"),
]

COARSE = ["--angle-step-deg", "10", "--length-step", "0.2"]
SMALL_RUN = ["--pop", "4", "--gen", "2", "--grid-n", "0", *COARSE]
OPTIMIZE_OPTIONS = [
    ([], "ok"), (["--vary", "e1,H"], "ok"), (["--vary", "limit_deg"], "ok"),
    (["--objectives", "gti.paper:max,tool_tip_volume"], "ok"),
    (["--objectives", "statics_isotropic_min"], None), (["--offspring", "2"], "ok"),
    (["--seed", "7"], "ok"), (["--grid-n", "2"], "ok"),
    (["--pop", "0"], "error"), (["--pop", "-3"], "error"), (["--pop", "x"], "error"),
    (["--gen", "0"], "error"), (["--offspring", "0"], "error"), (["--offspring", "-1"], "error"),
    (["--vary", "foo"], "error"), (["--vary", ""], "error"), (["--vary", "e1,e1"], None),
    (["--objectives", "nope"], "error"), (["--objectives", "gtw_share.x"], "error"),
    (["--objectives", "gtw_share:up"], "error"), (["--objectives", ""], "error"),
    (["--grid-n", "-1"], "error"), (["--workers", "0"], "error"),
    (["--max-poses", "0"], "error"), (["--reading", "x"], "error"),
    (["--angle-step-deg", "nan"], "error"), (["--length-step", "-1"], "error"),
    (["--checkpoint", "/nonexistent/dir/run.json"], "error"), (["--checkpoint", "/"], "error"),
    (["extra"], "error"), (["--foo"], "error"),
]


def statics_load_cases(rng, n):
    """``statics`` at valid poses with load, torque-limit and preload options, hostile and
    not, and on a closed stdout."""
    out = []
    while len(out) < n:
        b, g, z = valid_pose(rng)
        js = ["--json"] if rng.random() < 0.6 else []
        opts, expect = rng.choice(LOADS)
        if rng.random() < 0.15:  # a special number in one component of the force
            values = ["0", "0", "-98.066"]
            values[rng.randrange(3)] = rng.choice(SPECIAL)
            bad = any(v.lower().lstrip("+-") in ("nan", "inf", "infinity") or v in ("1e308",
                      "1e309", "1e300", "-1e300") for v in values)
            opts, expect = ["--force", *values], "error" if bad else None
        stdout = "ok"
        if rng.random() < 0.1:
            stdout = rng.choice(("epipe", "enospc", "ebadf"))
        out.append(case(["statics", fmt(rng, b), fmt(rng, g), fmt(rng, z), *opts, *js],
                        "statics-load" if stdout == "ok" else "closed-stdout", expect,
                        stdout=stdout))
    return out


def optimize_cases(rng, n):
    """``optimize`` on small runs (4 designs, 2 generations, a coarse pose grid, no
    comparison grid): valid variables and objectives, and every bad option."""
    out = []
    while len(out) < n:
        opts, expect = rng.choice(OPTIMIZE_OPTIONS)
        js = ["--json"] if rng.random() < 0.5 else []
        stdout = "ok"
        if expect == "ok" and rng.random() < 0.15:
            stdout = rng.choice(("epipe", "enospc", "ebadf"))
        out.append(case(["optimize", *SMALL_RUN, *opts, *js],
                        "optimize" if stdout == "ok" else "closed-stdout", expect,
                        stdout=stdout))
    return out
